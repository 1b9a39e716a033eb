#!/bin/sh
# Particle-steps per second of a DEM bed on one rank and on two (mpirun),
# in interleaved rounds (1, 2, 1, 2, ...) so that a change in the machine's
# load hits both alike; for the runs on two ranks, each rank's
# communication time and bytes per step and the imbalance (busiest rank's
# particles over the mean), all from summary.json.
#
#   bench/ranks/ranks_bench.sh [--rounds N] BUILD [RUNFILE] [--set k=v ...]
#
# RUNFILE defaults to sims/bench/plastic-ellipsoids.ini with end_time 0.1 s
# (the first 2,700 steps of its pour of 2,400 ellipsoids); e.g.
#      bench/ranks/ranks_bench.sh build
#      bench/ranks/ranks_bench.sh build sims/bench/plastic-ellipsoids.ini --set run.end_time=0.5
set -eu
rounds=2
if [ "${1:-}" = "--rounds" ]; then rounds="$2"; shift 2; fi
if [ $# -lt 1 ]; then
  echo "usage: $0 [--rounds N] BUILD [RUNFILE] [--set k=v ...]" >&2
  exit 2
fi
build="$1"; shift
runfile="sims/bench/plastic-ellipsoids.ini"
sets="--set run.end_time=0.1"
if [ $# -gt 0 ] && [ "${1#--}" = "$1" ]; then runfile="$1"; shift; sets=""; fi
ovoid="$build/bin/ovoid"
[ -x "$ovoid" ] || { echo "$0: no $ovoid (build ovoid_cli first)" >&2; exit 2; }
[ -f "$runfile" ] || { echo "$0: no run file $runfile" >&2; exit 2; }
command -v mpirun >/dev/null || { echo "$0: no mpirun (scripts/install-deps.sh installs Open MPI)" >&2; exit 2; }
if [ "$(id -u)" = 0 ]; then export OMPI_ALLOW_RUN_AS_ROOT=1 OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1; fi
out=$(mktemp -d)
trap 'rm -rf "$out"' EXIT INT TERM
report() {  # summary.json -> one line
  python3 - "$1" "$2" <<'PY'
import json, sys
s = json.load(open(sys.argv[1]))
line = "%s rank(s): %.3g particle-steps/s, %d particles, %d steps, wall %.2f s" % (
    sys.argv[2], s["particle_steps_per_second"], s["particles"], s["steps"], s["wall_seconds"])
r = s.get("ranks")
if r:
    steps = max(1, s["steps"])
    line += "\n    per rank: particles %s, ghosts %s" % (r["particles"], r["ghosts"])
    line += "\n    communication per step: %s ms, %s bytes" % (
        [round(1e3 * t / steps, 3) for t in r["communication_seconds"]],
        [round(b) for b in r["communication_bytes_per_step"]])
    line += "\n    imbalance %.3f at the end, worst %.3f at a list build (recut above %.2f: %d recuts)" % (
        r["imbalance"], r["worst_imbalance_at_builds"], r["recut_above_imbalance"], r["recuts"])
print(line)
PY
}
r=1
while [ "$r" -le "$rounds" ]; do
  for n in 1 2; do
    dir="$out/r$r-n$n"
    # shellcheck disable=SC2086
    if [ "$n" = 1 ]; then
      "$ovoid" run "$runfile" --quiet --force --out "$dir" $sets "$@" >/dev/null 2>&1
    else
      mpirun --oversubscribe -np "$n" "$ovoid" run "$runfile" --quiet --force --out "$dir" $sets "$@" >/dev/null 2>&1
    fi
    echo "round $r, $(report "$dir/summary.json" "$n")   (load $(cut -d' ' -f1 /proc/loadavg))"
  done
  r=$((r + 1))
done
