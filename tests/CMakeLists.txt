find_package(nlohmann_json 3 REQUIRED)

add_library(ovoid_test_support STATIC support/ovoid_testing.cpp)
target_include_directories(ovoid_test_support PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/support
                           PRIVATE ${PROJECT_SOURCE_DIR}/kernel/src)
target_link_libraries(ovoid_test_support PUBLIC ovoid_kernel GTest::gtest nlohmann_json::nlohmann_json
                      PRIVATE Boost::filesystem)
target_compile_definitions(ovoid_test_support PRIVATE
  OVOID_TEST_PLUGIN_DIR="${OVOID_PLUGIN_OUTPUT_DIR}"
  OVOID_TEST_BINARY="$<TARGET_FILE:ovoid_cli>"
  OVOID_TEST_SOURCE_DIR="${PROJECT_SOURCE_DIR}")

# Every tests/<area>/CMakeLists.txt adds its own tests.
file(GLOB OVOID_TEST_AREAS "${CMAKE_CURRENT_SOURCE_DIR}/*/CMakeLists.txt")
list(SORT OVOID_TEST_AREAS)
foreach(listfile IN LISTS OVOID_TEST_AREAS)
  get_filename_component(dir "${listfile}" DIRECTORY)
  if(NOT dir MATCHES "/support$")
    add_subdirectory("${dir}")
  endif()
endforeach()
