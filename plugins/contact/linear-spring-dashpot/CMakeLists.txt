ovoid_add_plugin(linear-spring-dashpot SOURCES linear-spring-dashpot.cpp LIBRARIES ovoid_contact_common)

if(OVOID_TESTS)
  ovoid_add_test(test_contact_linear-spring-dashpot SOURCES test_linear-spring-dashpot.cpp LABELS unit
                 PLUGINS linear-spring-dashpot LIBRARIES ovoid_contact_common)
endif()
