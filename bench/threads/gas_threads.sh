#!/bin/sh
# Wall time of a scene on one thread against two, in interleaved rounds
# (1, 2, 1, 2, ...), so that a change in the machine's load hits both alike.
# Prints each run's wall_seconds (from summary.json) and the medians; with
# --busy, another process keeps the last CPU of the set busy throughout
# (the case "two threads must not lose while the machine is shared").
#
#   bench/threads/gas_threads.sh [--busy] [--rounds N] BUILD RUNFILE [--set k=v ...]
#
# e.g. bench/threads/gas_threads.sh build sims/quick/fluidize-plastic.ini
#      bench/threads/gas_threads.sh --busy build sims/seed/reduced/chocolate-case5-2000.ini \
#          --set run.end_time=2.5
set -eu
busy=0
rounds=3
while [ $# -gt 0 ]; do
  case "$1" in
    --busy) busy=1; shift ;;
    --rounds) rounds="$2"; shift 2 ;;
    *) break ;;
  esac
done
if [ $# -lt 2 ]; then
  echo "usage: $0 [--busy] [--rounds N] BUILD RUNFILE [--set k=v ...]" >&2
  exit 2
fi
build="$1"; runfile="$2"; shift 2
ovoid="$build/bin/ovoid"
[ -x "$ovoid" ] || { echo "$0: no $ovoid (build ovoid_cli first)" >&2; exit 2; }
[ -f "$runfile" ] || { echo "$0: no run file $runfile" >&2; exit 2; }
out=$(mktemp -d)
hog=""
cleanup() {
  [ -n "$hog" ] && kill "$hog" 2>/dev/null || true
  rm -rf "$out"
}
trap cleanup EXIT INT TERM
if [ "$busy" = 1 ]; then
  cpu=$(taskset -pc $$ | sed 's/.*: //; s/.*[,-]//')
  taskset -c "$cpu" sh -c 'while :; do :; done' &
  hog=$!
  echo "busy loop on CPU $cpu (pid $hog)"
fi
wall() { sed -n 's/.*"wall_seconds": *\([0-9.eE+-]*\).*/\1/p' "$1/summary.json"; }
median() { sort -g | awk '{v[NR] = $1} END {print (NR % 2) ? v[(NR + 1) / 2] : (v[NR / 2] + v[NR / 2 + 1]) / 2}'; }
r=1
while [ "$r" -le "$rounds" ]; do
  for t in 1 2; do
    "$ovoid" run "$runfile" --threads "$t" --quiet --force --out "$out/r$r-t$t" "$@" >/dev/null 2>&1
    echo "round $r, $t thread(s): $(wall "$out/r$r-t$t") s   (load $(cut -d' ' -f1 /proc/loadavg))"
  done
  r=$((r + 1))
done
m1=$(for d in "$out"/r*-t1; do wall "$d"; done | median)
m2=$(for d in "$out"/r*-t2; do wall "$d"; done | median)
echo "median: 1 thread $m1 s, 2 threads $m2 s, speed-up $(awk -v a="$m1" -v b="$m2" 'BEGIN {printf "%.2f", a / b}')"
