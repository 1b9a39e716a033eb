ovoid_add_plugin(di-felice SOURCES di_felice.cpp LIBRARIES ovoid_drag_common)
if(OVOID_TESTS)
  ovoid_add_test(test_drag_di-felice SOURCES test_di_felice.cpp LABELS unit PLUGINS di-felice LIBRARIES ovoid_drag_common)
endif()
