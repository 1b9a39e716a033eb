set(OVOID_FLUID_COMMON ${CMAKE_CURRENT_SOURCE_DIR}/../common/fluid_common.cpp)
ovoid_add_plugin(plug-flow SOURCES plug-flow.cpp plug_flow_solver.cpp ${OVOID_FLUID_COMMON})
if(OVOID_TESTS)
  # The solver sources are compiled in directly: the test drives the class.
  ovoid_add_test(test_fluid_plug_flow
    SOURCES test_plug_flow.cpp plug_flow_solver.cpp ${OVOID_FLUID_COMMON}
    LABELS unit PLUGINS plug-flow)
endif()
