#!/usr/bin/env bash
# The unit and integration tests under AddressSanitizer and
# UndefinedBehaviorSanitizer, in build-asan/. Only those tests' targets are
# built, at -O1 (what the sanitizers are meant for; -O2 took twice as long
# to compile). The out-of-tree plugin test installs the whole build, so it
# runs in the regular test suite only.
set -euo pipefail
cd "$(dirname "$0")/.."
cmake -S . -B build-asan -DCMAKE_BUILD_TYPE=RelWithDebInfo -DCMAKE_CXX_FLAGS_RELWITHDEBINFO="-O1 -g -DNDEBUG" \
  -DOVOID_SANITIZE=address,undefined >/dev/null
cmake --build build-asan -j2 --target ovoid_unit_integration_tests
ASAN_OPTIONS=detect_leaks=0 ctest --test-dir build-asan --output-on-failure -j2 -L 'unit|integration' \
  -E '^test_out_of_tree_plugin$'
