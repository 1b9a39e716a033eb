ovoid_add_test(test_study SOURCES test_study_units.cpp test_study_cli.cpp LABELS integration
               PLUGINS none hertz-mindlin TIMEOUT 120)
target_link_libraries(test_study PRIVATE nlohmann_json::nlohmann_json)
