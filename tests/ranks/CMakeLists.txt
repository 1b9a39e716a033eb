# Runs on several MPI ranks (mpirun from CMake's FindMPI, oversubscribed).
if(OVOID_MPI)
  add_executable(ovoid_ranks_probe ranks_probe.cpp)
  target_link_libraries(ovoid_ranks_probe PRIVATE ovoid_kernel MPI::MPI_CXX nlohmann_json::nlohmann_json)
  target_include_directories(ovoid_ranks_probe PRIVATE ${PROJECT_SOURCE_DIR}/kernel/src)
  set_target_properties(ovoid_ranks_probe PROPERTIES RUNTIME_OUTPUT_DIRECTORY "${PROJECT_BINARY_DIR}/tests")
  ovoid_add_test(test_ranks SOURCES test_ranks.cpp LABELS integration PLUGINS none hertz-mindlin series fvm holzer-sommerfeld report TIMEOUT 600)
  add_dependencies(test_ranks ovoid_ranks_probe)
  if(TARGET ovoid_fluid_fvm_core)  # the pressure solve on several ranks
    add_executable(ovoid_ksp_probe ksp_probe.cpp)
    target_link_libraries(ovoid_ksp_probe PRIVATE ovoid_fluid_fvm_core MPI::MPI_CXX nlohmann_json::nlohmann_json)
    target_include_directories(ovoid_ksp_probe PRIVATE ${PROJECT_SOURCE_DIR}/plugins/fluid/fvm)
    set_target_properties(ovoid_ksp_probe PROPERTIES RUNTIME_OUTPUT_DIRECTORY "${PROJECT_BINARY_DIR}/tests")
    add_dependencies(test_ranks ovoid_ksp_probe)
    target_compile_definitions(test_ranks PRIVATE OVOID_KSP_PROBE="$<TARGET_FILE:ovoid_ksp_probe>")
  endif()
  target_link_libraries(test_ranks PRIVATE nlohmann_json::nlohmann_json)
  target_compile_definitions(test_ranks PRIVATE
    OVOID_MPIEXEC="${MPIEXEC_EXECUTABLE}" OVOID_MPIEXEC_NUMPROC_FLAG="${MPIEXEC_NUMPROC_FLAG}"
    OVOID_RANKS_PROBE="$<TARGET_FILE:ovoid_ranks_probe>"
    OVOID_RANKS_SCENES="${CMAKE_CURRENT_SOURCE_DIR}")
endif()
