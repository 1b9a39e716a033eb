# Cost of the contact geometry per pair (prints figures; not a test).
# Reuses the geometry tests' pair placement (tests/geometry/random_pairs.hpp).
add_executable(bench_contact_geometry bench_contact.cpp
               ${PROJECT_SOURCE_DIR}/tests/geometry/brute_force.cpp)
target_include_directories(bench_contact_geometry PRIVATE ${PROJECT_SOURCE_DIR}/tests/geometry)
target_link_libraries(bench_contact_geometry PRIVATE ovoid_kernel)
set_target_properties(bench_contact_geometry PROPERTIES
                      RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/bin)
