#!/usr/bin/env bash
# A solve on the default thread count against one thread: alternating fresh processes of
# `cempack solve --no-uncemented --json` with no --threads (the default: the machine's
# cores) and with --threads 1, on the default scenario and on the held-out LAMMPS pack
# (tests/data/lammps-direct-4000-seed12345.dump), first on the machine as it is, then with
# a CPU-bound process running beside them (one core's worth of load, as a neighbour's
# compiler). Prints the load before and after each set and a markdown table of the
# solver's own time (the report's solver time_ms) and the process's wall time: medians,
# ranges, and the ratio of the medians default / 1 thread.
#
# Usage: scripts/bench-threads.sh [--runs 10] [--exe BIN] [--no-load] [--only-load]
#   --runs N      runs of each variant in each set (default 10), alternating ABAB / BABA
#   --exe BIN     the binary (default: target/release/cempack, built if missing)
#   --no-load     the quiet set only;  --only-load  the loaded set only
set -euo pipefail
cd "$(dirname "$0")/.."
RUNS=10 EXE="" SETS="quiet loaded"
while [ $# -gt 0 ]; do
  case "$1" in
    --runs) RUNS=$2; shift ;;
    --exe) EXE=$2; shift ;;
    --no-load) SETS="quiet" ;;
    --only-load) SETS="loaded" ;;
    -h|--help) sed -n '2,16p' "$0" | sed 's/^# \{0,1\}//'; exit 0 ;;
    *) echo "error: scripts/bench-threads.sh: unknown argument '$1' (see --help)" >&2; exit 2 ;;
  esac
  shift
done
if [ -z "$EXE" ]; then
  EXE=${CARGO_TARGET_DIR:-target}/release/cempack
  [ -x "$EXE" ] || cargo build --release --quiet
fi
PACK=tests/data/lammps-direct-4000-seed12345.dump
OUT=$(mktemp -d)
trap 'rm -rf "$OUT"' EXIT

# One run: solver time and wall time in ms, appended to $OUT/<set>-<case>-<variant>.
one() { # set case variant args...
  local f="$OUT/$1-$2-$3"; shift 3
  local t0 t1 ms
  t0=$(date +%s%N)
  ms=$("$EXE" solve --no-uncemented --json "$@" |
    python3 -c 'import json,sys; print(json.load(sys.stdin)["solver"]["time_ms"])')
  t1=$(date +%s%N)
  echo "$ms $(( (t1 - t0) / 1000 ))" >> "$f"
}

for set in $SETS; do
  hog=""
  if [ "$set" = loaded ]; then
    sh -c 'while :; do :; done' &
    hog=$!
    sleep 1
  fi
  echo "$set: load average before $(cut -d' ' -f1-3 /proc/loadavg)" >&2
  echo "$set $(cut -d' ' -f1 /proc/loadavg)" >> "$OUT/load-before"
  for k in $(seq "$RUNS"); do
    for case in default lammps; do
      args=(); [ $case = lammps ] && args=(--pack "$PACK")
      if [ $((k % 2)) = 1 ]; then
        one "$set" $case default "${args[@]}"; one "$set" $case one --threads 1 "${args[@]}"
      else
        one "$set" $case one --threads 1 "${args[@]}"; one "$set" $case default "${args[@]}"
      fi
    done
  done
  echo "$set $(cut -d' ' -f1 /proc/loadavg)" >> "$OUT/load-after"
  echo "$set: load average after $(cut -d' ' -f1-3 /proc/loadavg)" >&2
  [ -n "$hog" ] && kill "$hog"
done

python3 - "$OUT" "$RUNS" "$(nproc)" <<'PY'
import os, statistics, sys
out, runs, cores = sys.argv[1], int(sys.argv[2]), sys.argv[3]
load = lambda f: dict(l.split() for l in open(os.path.join(out, f)))
before, after = load("load-before"), load("load-after")
print(f"Default threads ({cores} cores) against --threads 1, {runs} alternating fresh "
      "processes each; solver time of the report and wall time of the process.")
print()
print("| measure | median ms | range ms | wall median ms | default / 1 thread | load before, after |")
print("|---|---|---|---|---|---|")
names = {"default": "default scenario", "lammps": "LAMMPS pack (3 947 grains)"}
for s in ["quiet", "loaded"]:
    if s not in before:
        continue
    for case in ["default", "lammps"]:
        med = {}
        for var in ["default", "one"]:
            rows = [tuple(map(float, l.split())) for l in open(os.path.join(out, f"{s}-{case}-{var}"))]
            t = [r[0] for r in rows]; w = [r[1] / 1000 for r in rows]
            med[var] = statistics.median(t)
            label = "default threads" if var == "default" else "1 thread"
            where = "machine as it is" if s == "quiet" else "one CPU-bound process beside"
            ratio = f"{med['default'] / med['one']:.3f}" if var == "one" else ""
            print(f"| cempack solve, {names[case]}, {label} ({where}) | {statistics.median(t):.1f} | "
                  f"{min(t):.1f}–{max(t):.1f} | {statistics.median(w):.1f} | {ratio} | "
                  f"{before[s]}, {after[s]} |")
PY
