ovoid_add_plugin(series SOURCES series.cpp series_writer.cpp LIBRARIES ovoid_output_common)

if(OVOID_TESTS)
  ovoid_add_test(test_output_series SOURCES test_series.cpp series_writer.cpp LABELS unit
                 PLUGINS series LIBRARIES ovoid_output_common)
endif()
