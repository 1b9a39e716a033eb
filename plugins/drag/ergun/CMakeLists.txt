ovoid_add_plugin(ergun SOURCES ergun.cpp LIBRARIES ovoid_drag_common)
if(OVOID_TESTS)
  ovoid_add_test(test_drag_ergun SOURCES test_ergun.cpp LABELS unit PLUGINS ergun LIBRARIES ovoid_drag_common)
endif()
