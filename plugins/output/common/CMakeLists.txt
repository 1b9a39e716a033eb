# Helpers shared by the writer plugins. Not a plugin itself.
# ovoid_output_common (header-only): base64, atomic file replacement, number
# text, output file names (SVG: ovoid/svg.hpp of the kernel).
add_library(ovoid_output_common INTERFACE)
target_include_directories(ovoid_output_common INTERFACE ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(ovoid_output_common INTERFACE ovoid_kernel)

# ovoid_output_plots (compiled, linked into each plugin that uses it): the
# orientation histogram and its rose plots (orientation and report writers),
# drawn with the kernel's SVG helper (ovoid/svg.hpp).
add_library(ovoid_output_plots STATIC src/orientation_stats.cpp src/orientation_svg.cpp)
target_link_libraries(ovoid_output_plots PUBLIC ovoid_output_common PRIVATE Eigen3::Eigen)
set_target_properties(ovoid_output_plots PROPERTIES POSITION_INDEPENDENT_CODE ON
                      CXX_VISIBILITY_PRESET hidden VISIBILITY_INLINES_HIDDEN ON)

if(OVOID_TESTS)
  ovoid_add_test(test_output_common SOURCES test_common.cpp LABELS unit
                 LIBRARIES ovoid_output_plots)
endif()
