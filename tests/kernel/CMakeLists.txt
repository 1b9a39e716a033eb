# Deliberately broken plugins, in their own folder so no run ever finds them.
set(OVOID_BAD_PLUGIN_DIR "${PROJECT_BINARY_DIR}/tests/bad_plugins")
foreach(bad wrong_api no_factory unresolved misnamed)
  string(REPLACE "_" "-" file_name "${bad}")
  add_library(ovoid_bad_${bad} MODULE bad_plugins/${bad}.cpp)
  target_link_libraries(ovoid_bad_${bad} PRIVATE ovoid_kernel)
  set_target_properties(ovoid_bad_${bad} PROPERTIES PREFIX "" OUTPUT_NAME "ovoid-${file_name}"
                        LIBRARY_OUTPUT_DIRECTORY "${OVOID_BAD_PLUGIN_DIR}")
  list(APPEND OVOID_BAD_TARGETS ovoid_bad_${bad})
endforeach()
file(MAKE_DIRECTORY "${OVOID_BAD_PLUGIN_DIR}")
file(WRITE "${OVOID_BAD_PLUGIN_DIR}/ovoid-not-a-library.so" "this is text, not a shared library\n")

ovoid_add_test(test_kernel_plugins SOURCES test_plugins.cpp LABELS unit
               PLUGINS none hertz-mindlin)
add_dependencies(test_kernel_plugins ${OVOID_BAD_TARGETS})
target_compile_definitions(test_kernel_plugins PRIVATE OVOID_BAD_PLUGIN_DIR="${OVOID_BAD_PLUGIN_DIR}")

ovoid_add_test(test_kernel_plugin_lifetime SOURCES test_plugin_lifetime.cpp LABELS unit PLUGINS wen-yu)
ovoid_add_test(test_kernel_cli_safety SOURCES test_cli_safety.cpp LABELS integration
               PLUGINS hertz-mindlin series vtk checkpoint)
ovoid_add_test(test_kernel_runfile SOURCES test_runfile.cpp LABELS unit PLUGINS none hertz-mindlin)
ovoid_add_test(test_kernel_materials SOURCES test_materials.cpp LABELS unit
               PLUGINS none hertz-mindlin linear-spring-dashpot)
ovoid_add_test(test_kernel_params SOURCES test_params.cpp LABELS unit)
ovoid_add_test(test_kernel_periodic SOURCES test_periodic.cpp LABELS unit PLUGINS hertz-mindlin none)
ovoid_add_test(test_kernel_mixed_pair SOURCES test_mixed_pair.cpp LABELS unit PLUGINS hertz-mindlin none)
ovoid_add_test(test_kernel_unlike_spheres SOURCES test_unlike_spheres.cpp LABELS unit PLUGINS hertz-mindlin none)
ovoid_add_test(test_kernel_cli SOURCES test_cli.cpp LABELS integration PLUGINS none hertz-mindlin series)
target_link_libraries(test_kernel_cli PRIVATE nlohmann_json::nlohmann_json)
ovoid_add_test(test_kernel_integrator SOURCES test_integrator.cpp LABELS unit LIBRARIES OpenMP::OpenMP_CXX)
ovoid_add_test(test_kernel_float_mode SOURCES test_float_mode.cpp LABELS unit LIBRARIES OpenMP::OpenMP_CXX)
ovoid_add_test(test_kernel_thread_binding SOURCES test_thread_binding.cpp LABELS unit LIBRARIES OpenMP::OpenMP_CXX)
ovoid_add_test(test_kernel_spin_barrier SOURCES test_spin_barrier.cpp LABELS unit LIBRARIES OpenMP::OpenMP_CXX)
ovoid_add_test(test_kernel_executor SOURCES test_executor.cpp LABELS unit LIBRARIES OpenMP::OpenMP_CXX TIMEOUT 60)
ovoid_add_test(test_kernel_team_governor SOURCES test_team_governor.cpp LABELS unit)
