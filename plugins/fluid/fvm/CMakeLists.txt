set(OVOID_FVM_SOURCES
  fvm_solver.cpp mac_grid.cpp momentum.cpp pressure_correction.cpp cell_coupling.cpp k_epsilon.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/../common/fluid_common.cpp)
ovoid_add_plugin(fvm SOURCES fvm.cpp ${OVOID_FVM_SOURCES} LIBRARIES Eigen3::Eigen)
if(OVOID_TESTS)
  # The solver sources are compiled in directly: the tests drive the class.
  ovoid_add_test(test_fluid_fvm
    SOURCES test_fvm_beds.cpp ${OVOID_FVM_SOURCES}
    LABELS unit PLUGINS fvm LIBRARIES Eigen3::Eigen)
endif()
