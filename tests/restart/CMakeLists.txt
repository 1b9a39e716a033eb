ovoid_add_test(test_restart SOURCES test_restart.cpp LABELS integration
               PLUGINS hertz-mindlin none checkpoint series)
ovoid_add_test(test_resume SOURCES test_resume.cpp LABELS integration
               PLUGINS hertz-mindlin none checkpoint series vtk report)
ovoid_add_test(test_stop_signals SOURCES test_signals.cpp LABELS integration
               PLUGINS hertz-mindlin checkpoint series)
target_link_libraries(test_stop_signals PRIVATE nlohmann_json::nlohmann_json)
ovoid_add_test(test_checkpoint_checks SOURCES test_checkpoint_checks.cpp LABELS integration
               PLUGINS hertz-mindlin none checkpoint)
