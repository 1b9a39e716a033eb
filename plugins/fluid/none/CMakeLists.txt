ovoid_add_plugin(none SOURCES none.cpp)
if(OVOID_TESTS)
  ovoid_add_test(test_fluid_none SOURCES test_none.cpp LABELS unit PLUGINS none)
endif()
