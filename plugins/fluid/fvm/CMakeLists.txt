# The solver classes go into one static library shared by the plugin, its
# tests and the benchmark, so they are compiled once.
add_library(ovoid_fluid_fvm_core STATIC
  fvm_solver.cpp mac_grid.cpp momentum.cpp pressure_correction.cpp cell_coupling.cpp k_epsilon.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/../common/fluid_common.cpp)
target_link_libraries(ovoid_fluid_fvm_core PUBLIC ovoid_kernel Eigen3::Eigen)
if(TARGET ovoid::petsc)  # OVOID_MPI: the pressure solve by PETSc's KSP
  target_sources(ovoid_fluid_fvm_core PRIVATE petsc_runtime.cpp pressure_ksp.cpp)
  target_link_libraries(ovoid_fluid_fvm_core PUBLIC ovoid::petsc)
endif()
set_target_properties(ovoid_fluid_fvm_core PROPERTIES CXX_VISIBILITY_PRESET hidden)
ovoid_add_plugin(fvm SOURCES fvm.cpp LIBRARIES ovoid_fluid_fvm_core)
if(OVOID_TESTS)
  # The plugins besides fvm: test_fvm_ksp runs the scene of tests/hostile/cases/fvm.ini.
  ovoid_add_test(test_fluid_fvm SOURCES test_fvm_beds.cpp test_fvm_flow.cpp test_fvm_restart.cpp
    test_fvm_ksp.cpp LABELS unit PLUGINS fvm hertz-mindlin di-felice series LIBRARIES ovoid_fluid_fvm_core)
  # Cost of one fluid step on the seed's grid and on 3-D grids (prints; not a test).
  add_executable(bench_fluid_fvm bench_fvm.cpp)
  target_link_libraries(bench_fluid_fvm PRIVATE ovoid_fluid_fvm_core)
  set_target_properties(bench_fluid_fvm PROPERTIES RUNTIME_OUTPUT_DIRECTORY "${PROJECT_BINARY_DIR}/bin")
endif()
