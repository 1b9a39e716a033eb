ovoid_add_plugin(haider-levenspiel SOURCES haider_levenspiel.cpp LIBRARIES ovoid_drag_common)
if(OVOID_TESTS)
  ovoid_add_test(test_drag_haider-levenspiel SOURCES test_haider_levenspiel.cpp LABELS unit PLUGINS haider-levenspiel LIBRARIES ovoid_drag_common)
endif()
