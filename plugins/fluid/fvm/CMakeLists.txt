set(OVOID_FVM_SOURCES
  fvm_solver.cpp mac_grid.cpp momentum.cpp pressure_correction.cpp cell_coupling.cpp k_epsilon.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/../common/fluid_common.cpp)
ovoid_add_plugin(fvm SOURCES fvm.cpp ${OVOID_FVM_SOURCES} LIBRARIES Eigen3::Eigen)
if(OVOID_TESTS)
  # The solver sources are compiled in directly: the tests drive the class.
  ovoid_add_test(test_fluid_fvm
    SOURCES test_fvm_beds.cpp test_fvm_flow.cpp ${OVOID_FVM_SOURCES}
    LABELS unit PLUGINS fvm LIBRARIES Eigen3::Eigen)
  # Cost of one fluid step on the seed's grid (prints; not a test).
  add_executable(bench_fluid_fvm bench_fvm.cpp ${OVOID_FVM_SOURCES})
  target_link_libraries(bench_fluid_fvm PRIVATE ovoid_kernel Eigen3::Eigen)
  set_target_properties(bench_fluid_fvm PROPERTIES RUNTIME_OUTPUT_DIRECTORY "${PROJECT_BINARY_DIR}/bin")
endif()
