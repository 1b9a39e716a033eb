ovoid_add_test(test_shape SOURCES test_shape.cpp LABELS unit)
ovoid_add_test(test_svg SOURCES test_svg.cpp LABELS unit)
ovoid_add_test(test_fluidization SOURCES test_fluidization.cpp LABELS unit)
ovoid_add_test(test_fluidization_run SOURCES test_fluidization_run.cpp LABELS integration
               PLUGINS hertz-mindlin plug-flow holzer-sommerfeld series checkpoint)
target_link_libraries(test_fluidization_run PRIVATE nlohmann_json::nlohmann_json)
