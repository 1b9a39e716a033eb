ovoid_add_plugin(holzer-sommerfeld SOURCES holzer_sommerfeld.cpp LIBRARIES ovoid_drag_common)
if(OVOID_TESTS)
  ovoid_add_test(test_drag_holzer-sommerfeld SOURCES test_holzer_sommerfeld.cpp LABELS unit PLUGINS holzer-sommerfeld LIBRARIES ovoid_drag_common)
endif()
