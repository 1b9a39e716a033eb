set(OVOID_VTK_SOURCES vtk_writer.cpp vtk_frames.cpp vtk_pvd.cpp)
ovoid_add_plugin(vtk SOURCES vtk.cpp ${OVOID_VTK_SOURCES} LIBRARIES ovoid_output_common)

if(OVOID_TESTS)
  ovoid_add_test(test_output_vtk SOURCES test_vtk.cpp ${OVOID_VTK_SOURCES} LABELS unit
                 PLUGINS vtk LIBRARIES ovoid_output_common)
endif()
