ovoid_add_plugin(gidaspow SOURCES gidaspow.cpp LIBRARIES ovoid_drag_common)
if(OVOID_TESTS)
  ovoid_add_test(test_drag_gidaspow SOURCES test_gidaspow.cpp LABELS unit PLUGINS gidaspow LIBRARIES ovoid_drag_common)
endif()
