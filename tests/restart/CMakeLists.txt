ovoid_add_test(test_restart SOURCES test_restart.cpp LABELS integration
               PLUGINS hertz-mindlin none checkpoint series)
ovoid_add_test(test_resume SOURCES test_resume.cpp LABELS integration
               PLUGINS hertz-mindlin none checkpoint series vtk report)
