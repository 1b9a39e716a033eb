# Verification scenes of sims/verify against analytic and published
# references (label verify). Each executable runs its scenes in seconds.
add_library(ovoid_verify_support STATIC verify_support.cpp)
# The tests step a Simulation: kernel internals (kernel/src) are part of the interface.
target_include_directories(ovoid_verify_support PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}
                           ${PROJECT_SOURCE_DIR}/kernel/src)
target_link_libraries(ovoid_verify_support PUBLIC ovoid_kernel ovoid_test_support GTest::gtest
                      nlohmann_json::nlohmann_json
                      PRIVATE OpenMP::OpenMP_CXX)

set(OVOID_VERIFY_PLUGINS none hertz-mindlin impact)
foreach(t chung_ooi_normal chung_ooi_oblique free_rotation ellipsoid_rest)
  ovoid_add_test(test_verify_${t} SOURCES test_${t}.cpp LABELS verify TIMEOUT 120
                 PLUGINS ${OVOID_VERIFY_PLUGINS} LIBRARIES ovoid_verify_support)
endforeach()
