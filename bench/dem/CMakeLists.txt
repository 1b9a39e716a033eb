add_executable(bench_dem bench_dem.cpp)
target_include_directories(bench_dem PRIVATE ${PROJECT_SOURCE_DIR}/kernel/src)
target_link_libraries(bench_dem PRIVATE ovoid_kernel OpenMP::OpenMP_CXX)
set_target_properties(bench_dem PROPERTIES RUNTIME_OUTPUT_DIRECTORY "${PROJECT_BINARY_DIR}/bin")
