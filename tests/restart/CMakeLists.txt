ovoid_add_test(test_restart SOURCES test_restart.cpp LABELS integration
               PLUGINS hertz-mindlin none checkpoint series)
