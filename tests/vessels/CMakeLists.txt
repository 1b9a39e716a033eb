# Vessels beyond the box: cylinder and plane walls in whole scenes.
ovoid_add_test(test_shaped_walls SOURCES test_shaped_walls.cpp LABELS integration TIMEOUT 180
               PLUGINS none hertz-mindlin LIBRARIES ovoid_stability_support)
