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
# no installed binary, nor the plugin built out of tree, searches the
# current folder for libraries: no empty RUNPATH entry, none relative
for f in "$ovoid" "$work"/prefix/lib*/libovoid.so* "$work"/prefix/lib*/ovoid/plugins/*.so "$work"/build/*.so; do
  paths=$(readelf -d "$f" | grep -E '\((RUNPATH|RPATH)\)' | sed 's/.*\[\(.*\)\]/\1/' || true)
  [ -z "$paths" ] && continue
  if [[ "$paths" == :* || "$paths" == *: || "$paths" == *::* ]]; then
    echo "$f: empty search path entry in '$paths'" >&2; exit 1
  fi
  IFS=: read -r -a entries <<<"$paths"
  for e in "${entries[@]}"; do
    case "$e" in /*|'$ORIGIN'*) ;; *) echo "$f: relative search path entry '$e'" >&2; exit 1 ;; esac
  done
done
# and a library planted in the current folder is not loaded
mkdir "$work/planted"
echo "planted, not a library" > "$work/planted/libfmt.so.9"
(cd "$work/planted" && "$ovoid" --version >/dev/null)
echo "out-of-tree plugin: built, found and described; no search path reaches the current folder"
