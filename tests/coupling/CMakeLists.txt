ovoid_add_test(test_coupling SOURCES test_coupling.cpp LABELS unit PLUGINS di-felice ergun
               LIBRARIES OpenMP::OpenMP_CXX)
ovoid_add_test(test_gas_particle SOURCES test_gas_particle.cpp scene_helpers.cpp LABELS verify
               PLUGINS hertz-mindlin plug-flow fvm di-felice ergun gidaspow holzer-sommerfeld TIMEOUT 600
               LIBRARIES OpenMP::OpenMP_CXX)
ovoid_add_test(test_bed_porosity SOURCES test_bed_porosity.cpp scene_helpers.cpp LABELS verify
               PLUGINS hertz-mindlin plug-flow di-felice LIBRARIES OpenMP::OpenMP_CXX)
