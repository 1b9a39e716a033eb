# ovoid_add_test(NAME SOURCES src... [LABELS l...] [LIBRARIES lib...] [PLUGINS name...])
# PLUGINS: plugins the test loads by name (built before the test runs).
# One GoogleTest executable registered with ctest. Tests run with the build's
# own bin/ovoid and plugin folder (OVOID_BINARY, OVOID_PLUGIN_DIR, OVOID_SOURCE_DIR
# are compiled in).
function(ovoid_add_test name)
  cmake_parse_arguments(ARG "" "TIMEOUT" "SOURCES;LABELS;LIBRARIES;PLUGINS" ${ARGN})
  add_executable(${name} ${ARG_SOURCES})
  target_link_libraries(${name} PRIVATE ovoid_kernel ovoid_test_support GTest::gtest_main ${ARG_LIBRARIES})
  # tests may look at kernel internals (kernel/src); plugins may not
  target_include_directories(${name} PRIVATE ${PROJECT_SOURCE_DIR}/kernel/src)
  set_target_properties(${name} PROPERTIES RUNTIME_OUTPUT_DIRECTORY "${PROJECT_BINARY_DIR}/tests")
  foreach(p IN LISTS ARG_PLUGINS)
    add_dependencies(${name} ovoid_plugin_${p})
  endforeach()
  add_dependencies(${name} ovoid_cli)
  add_test(NAME ${name} COMMAND ${name})
  if(NOT ARG_TIMEOUT)
    set(ARG_TIMEOUT 300)
  endif()
  set_tests_properties(${name} PROPERTIES TIMEOUT ${ARG_TIMEOUT})
  if(ARG_LABELS)
    set_tests_properties(${name} PROPERTIES LABELS "${ARG_LABELS}")
  endif()
  foreach(label IN LISTS ARG_LABELS)
    set_property(GLOBAL APPEND PROPERTY OVOID_TESTS_LABELLED_${label} ${name})
  endforeach()
endfunction()

# ovoid_tests_target(TARGET label...): a target that builds the test
# executables with any of these labels (and, through them, the plugins and
# the CLI they use), so a build for those tests alone skips the rest.
function(ovoid_tests_target target)
  set(tests "")
  foreach(label IN LISTS ARGN)
    get_property(named GLOBAL PROPERTY OVOID_TESTS_LABELLED_${label})
    list(APPEND tests ${named})
  endforeach()
  list(REMOVE_DUPLICATES tests)
  add_custom_target(${target})
  if(tests)
    add_dependencies(${target} ${tests})
  endif()
endfunction()
