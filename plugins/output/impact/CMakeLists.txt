ovoid_add_plugin(impact SOURCES impact.cpp impact_writer.cpp LIBRARIES ovoid_output_common)

if(OVOID_TESTS)
  ovoid_add_test(test_output_impact SOURCES test_impact.cpp impact_writer.cpp LABELS unit
                 PLUGINS impact LIBRARIES ovoid_output_common)
endif()
