# The histogram and the rose plots live in plugins/output/common (ovoid_output_plots),
# shared with the report writer.
ovoid_add_plugin(orientation SOURCES orientation.cpp orientation_writer.cpp LIBRARIES ovoid_output_plots)

if(OVOID_TESTS)
  ovoid_add_test(test_output_orientation SOURCES test_orientation.cpp orientation_writer.cpp
                 LABELS unit PLUGINS orientation LIBRARIES ovoid_output_plots)
endif()
