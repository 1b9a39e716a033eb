# Helpers shared by the writer plugins (header-only): base64, atomic file
# replacement, number text, output file names. Not a plugin itself.
add_library(ovoid_output_common INTERFACE)
target_include_directories(ovoid_output_common INTERFACE ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(ovoid_output_common INTERFACE ovoid_kernel)

if(OVOID_TESTS)
  ovoid_add_test(test_output_common SOURCES test_common.cpp LABELS unit
                 LIBRARIES ovoid_output_common)
endif()
