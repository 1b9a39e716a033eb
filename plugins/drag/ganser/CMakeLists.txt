ovoid_add_plugin(ganser SOURCES ganser.cpp LIBRARIES ovoid_drag_common)
if(OVOID_TESTS)
  ovoid_add_test(test_drag_ganser SOURCES test_ganser.cpp LABELS unit PLUGINS ganser LIBRARIES ovoid_drag_common)
endif()
