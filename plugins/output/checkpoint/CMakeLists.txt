ovoid_add_plugin(checkpoint SOURCES checkpoint.cpp LIBRARIES ovoid_output_common)
# Its tests (restart equality, a run killed mid-write) live in tests/restart/.
