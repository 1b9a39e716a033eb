ovoid_add_plugin(wen-yu SOURCES wen_yu.cpp LIBRARIES ovoid_drag_common)
if(OVOID_TESTS)
  ovoid_add_test(test_drag_wen-yu SOURCES test_wen_yu.cpp LABELS unit PLUGINS wen-yu LIBRARIES ovoid_drag_common)
endif()
