# Quick variants of the seed paper's scenes (sims/quick/seed-*.ini) run by the
# build's `ovoid` and checked for physical outcomes (label verify). Two
# executables so that ctest -j2 runs the plastic and chocolate families side by
# side; each runs its scenes once (about 10 s of CPU per scene).
set(OVOID_SEED_PLUGINS none hertz-mindlin fvm holzer-sommerfeld ergun series orientation vtk report)
foreach(t plastic chocolate)
  ovoid_add_test(test_seed_${t} SOURCES test_seed_${t}.cpp seed_quick_support.cpp LABELS verify
                 TIMEOUT 300 PLUGINS ${OVOID_SEED_PLUGINS})
endforeach()
ovoid_add_test(test_quick_files SOURCES test_quick_files.cpp LABELS unit)
