set(OVOID_ORIENTATION_SOURCES orientation_writer.cpp orientation_stats.cpp orientation_svg.cpp)
ovoid_add_plugin(orientation SOURCES orientation.cpp ${OVOID_ORIENTATION_SOURCES}
                 LIBRARIES ovoid_output_common Eigen3::Eigen)

if(OVOID_TESTS)
  ovoid_add_test(test_output_orientation SOURCES test_orientation.cpp ${OVOID_ORIENTATION_SOURCES}
                 LABELS unit PLUGINS orientation LIBRARIES ovoid_output_common Eigen3::Eigen)
endif()
