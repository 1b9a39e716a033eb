#!/usr/bin/env bash
# Installs this ovoid build into a temporary prefix, builds the stokes plugin
# out of tree with find_package(ovoid), and checks the installed ovoid loads it
# by name from --plugin-path and from OVOID_PLUGIN_PATH.
set -euo pipefail
build_dir=$1
src_dir=$2
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
cmake --install "$build_dir" --prefix "$work/prefix" >/dev/null
cmake -S "$src_dir/tests/out_of_tree/stokes" -B "$work/build" -DCMAKE_PREFIX_PATH="$work/prefix" \
      -DCMAKE_BUILD_TYPE=Release >/dev/null
cmake --build "$work/build" >/dev/null
ovoid="$work/prefix/bin/ovoid"
# (outputs captured first: grep -q closing a pipe early would fail it under pipefail)
# the installed ovoid finds its own plugins without flags
listing=$("$ovoid" plugins)
grep -q "hertz-mindlin" <<<"$listing"
# and the third-party plugin by name
description=$("$ovoid" describe stokes --plugin-path "$work/build")
grep -q "factor" <<<"$description"
listing=$(OVOID_PLUGIN_PATH="$work/build" "$ovoid" plugins --json)
grep -q '"name": "stokes"' <<<"$listing"
# never from the current directory implicitly
(cd "$work/build" && ! "$ovoid" describe stokes >/dev/null 2>&1)
echo "out-of-tree plugin: built, found and described"
