# Stiff and extreme cases (label stability): each either runs stably with
# bounded energy and physical results, or stops with a message naming the
# cause and the setting to change. See docs/stability.md.
add_library(ovoid_stability_support STATIC stability_support.cpp)
target_include_directories(ovoid_stability_support PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}
                           ${PROJECT_SOURCE_DIR}/kernel/src)
target_link_libraries(ovoid_stability_support PUBLIC ovoid_kernel ovoid_test_support GTest::gtest
                      nlohmann_json::nlohmann_json PRIVATE OpenMP::OpenMP_CXX)

set(OVOID_STABILITY_PLUGINS none hertz-mindlin plug-flow fvm di-felice holzer-sommerfeld)
foreach(t stiffness aspect_ratio impact_speed auto_time_step fine_particles gas_extremes gas_input guards long_run outflow)
  ovoid_add_test(test_stability_${t} SOURCES test_${t}.cpp LABELS stability TIMEOUT 120
                 PLUGINS ${OVOID_STABILITY_PLUGINS} LIBRARIES ovoid_stability_support)
endforeach()
ovoid_add_test(test_step_batches SOURCES test_step_batches.cpp LABELS integration TIMEOUT 120
               PLUGINS ${OVOID_STABILITY_PLUGINS} LIBRARIES ovoid_stability_support)
ovoid_add_test(test_step_regions SOURCES test_step_regions.cpp LABELS integration TIMEOUT 120
               PLUGINS none hertz-mindlin fvm holzer-sommerfeld LIBRARIES ovoid_stability_support)
ovoid_add_test(test_team_sizes SOURCES test_team_sizes.cpp LABELS integration TIMEOUT 120
               PLUGINS none hertz-mindlin fvm holzer-sommerfeld LIBRARIES ovoid_stability_support)
ovoid_add_test(test_threads SOURCES test_threads.cpp LABELS integration TIMEOUT 120
               PLUGINS none hertz-mindlin LIBRARIES ovoid_stability_support)
ovoid_add_test(test_range_borders SOURCES test_range_borders.cpp LABELS integration TIMEOUT 120
               PLUGINS none hertz-mindlin LIBRARIES ovoid_stability_support)
