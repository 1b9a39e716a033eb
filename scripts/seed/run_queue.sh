#!/usr/bin/env bash
# Runs seed cases one after another (one long run at a time, one thread each).
#   OVOID=build/bin/ovoid OUT=/work/seed-runs scripts/seed/run_queue.sh FILE...
# Each FILE runs into $OUT/<stem>/ with its log in $OUT/<stem>.log; a case
# whose summary.json already exists is skipped.
set -u
OVOID=${OVOID:-build/bin/ovoid}
OUT=${OUT:-/work/seed-runs}
mkdir -p "$OUT"
for f in "$@"; do
  stem=$(basename "$f" .ini)
  if [ -f "$OUT/$stem/summary.json" ]; then echo "skip $stem"; continue; fi
  echo "run $stem $(date -u +%FT%TZ)"
  "$OVOID" run "$f" --out "$OUT/$stem" --force --threads 1 --quiet > "$OUT/$stem.log" 2>&1
  echo "done $stem rc=$? $(date -u +%FT%TZ)"
done
