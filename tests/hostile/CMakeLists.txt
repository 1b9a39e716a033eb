# The hostile-input corpus (label stability): malformed run files, bad values
# of every kernel section, bad command lines, each replayed through bin/ovoid
# (manifests *.manifest, scenes in cases/). See docs/stability.md.
ovoid_add_test(test_hostile_corpus SOURCES test_hostile_corpus.cpp LABELS stability TIMEOUT 300
               PLUGINS none hertz-mindlin plug-flow fvm gidaspow di-felice ergun series vtk impact orientation
               LIBRARIES Boost::filesystem)
