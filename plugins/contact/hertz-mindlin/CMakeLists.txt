ovoid_add_plugin(hertz-mindlin SOURCES hertz-mindlin.cpp LIBRARIES ovoid_contact_common)

if(OVOID_TESTS)
  ovoid_add_test(test_contact_hertz-mindlin
                 SOURCES test_hertz-mindlin.cpp test_hertz-mindlin_tangential.cpp test_hertz-mindlin_batch.cpp
                 LABELS unit
                 PLUGINS hertz-mindlin LIBRARIES ovoid_contact_common)
endif()
