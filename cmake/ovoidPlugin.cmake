# ovoid_add_plugin(NAME SOURCES src... [LIBRARIES lib...])
# Builds one plugin: a shared library loaded by name at run time. Inside the
# ovoid tree it lands in the build's plugin folder; out of tree it lands in
# the caller's build folder (point --plugin-path or OVOID_PLUGIN_PATH at it)
# and installs into <prefix>/lib/ovoid/plugins.
function(ovoid_add_plugin name)
  cmake_parse_arguments(ARG "" "" "SOURCES;LIBRARIES" ${ARGN})
  set(target "ovoid_plugin_${name}")
  add_library(${target} MODULE ${ARG_SOURCES})
  if(TARGET ovoid_kernel)
    target_link_libraries(${target} PRIVATE ovoid_kernel ${ARG_LIBRARIES})
  else()
    target_link_libraries(${target} PRIVATE ovoid::ovoid ${ARG_LIBRARIES})
  endif()
  # No RUNPATH: ovoid, which loads the plugin, has libovoid loaded already,
  # and the rest comes from the system's folders (an out-of-tree build would
  # otherwise get CMake's padded one, whose empty entries mean the current
  # folder).
  set_target_properties(${target} PROPERTIES PREFIX "" OUTPUT_NAME "ovoid-${name}"
                        CXX_VISIBILITY_PRESET hidden SKIP_BUILD_RPATH ON)
  # as ovoid's own code: std::sqrt without errno, so a branch-free force law
  # runs its contacts in vector lanes
  target_compile_options(${target} PRIVATE -fno-math-errno)
  if(DEFINED OVOID_PLUGIN_OUTPUT_DIR)
    set_target_properties(${target} PROPERTIES LIBRARY_OUTPUT_DIRECTORY "${OVOID_PLUGIN_OUTPUT_DIR}")
  endif()
  if(NOT DEFINED OVOID_PLUGIN_SUBDIR)
    set(OVOID_PLUGIN_SUBDIR "lib/ovoid/plugins")
  endif()
  install(TARGETS ${target} LIBRARY DESTINATION "${OVOID_PLUGIN_SUBDIR}")
endfunction()
