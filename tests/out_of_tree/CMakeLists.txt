# The out-of-tree plugin test (see run_test.sh). Not a plugin folder of ovoid.
add_test(NAME test_out_of_tree_plugin
         COMMAND bash "${CMAKE_CURRENT_SOURCE_DIR}/run_test.sh" "${PROJECT_BINARY_DIR}" "${PROJECT_SOURCE_DIR}")
set_tests_properties(test_out_of_tree_plugin PROPERTIES LABELS integration TIMEOUT 600 RUN_SERIAL TRUE)
