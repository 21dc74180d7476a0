#!/usr/bin/env bash
# The time to make one paper state with `cempack generate`, by the paper's route and by the
# direct route, alternating fresh processes:
#
#   paper route   protocol D from the gas to 1 kPa, then quasi-statically up the compression
#                 curve to the state's pressure (`--pressure 1e3 --path ... --gas-factor 10`,
#                 as the shipped states 2, 7, 8 were made: assets/README.md)
#   direct route  protocol D from the gas straight to the state's pressure (`--pressure P`)
#
# Prints the load before and after and a markdown table per route: the median wall time of
# the whole run (assembly and every level to the state's), its range, the DEM steps, and the
# Φ, z* and x0 of the pack it ends with (the direct route's is looser: assets/README.md).
#
# Usage: scripts/bench-states.sh [--state 2] [--n 4000] [--seed 25] [--runs 1] [--exe BIN]
#   --state S   paper state on the protocol D curve: 2 (100 kPa), 7 (1 MPa) or 8 (10 MPa)
#   --n N       grains (the paper's states have 4000)
#   --seed K    RNG seed of the gas (25: sample 0 of the shipped states 2, 7, 8)
#   --runs R    runs of each route, alternating (default 1: a 4000-grain run takes minutes)
#   --exe BIN   the binary (default: target/release/cempack, built if missing)
set -euo pipefail
cd "$(dirname "$0")/.."
STATE=2 N=4000 SEED=25 RUNS=1 EXE=""
while [ $# -gt 0 ]; do
  case "$1" in
    --state) STATE=$2; shift ;;
    --n) N=$2; shift ;;
    --seed) SEED=$2; shift ;;
    --runs) RUNS=$2; shift ;;
    --exe) EXE=$2; shift ;;
    -h|--help) sed -n '2,20p' "$0" | sed 's/^# \{0,1\}//'; exit 0 ;;
    *) echo "error: scripts/bench-states.sh: unknown argument '$1' (see --help)" >&2; exit 2 ;;
  esac
  shift
done
case $STATE in
  2) P=1e5 PATH_P=1e5 ;;
  7) P=1e6 PATH_P=1e5,1e6 ;;
  8) P=1e7 PATH_P=1e5,1e6,1e7 ;;
  *) echo "error: scripts/bench-states.sh: --state $STATE: must be 2, 7 or 8 (the states on the protocol D curve above 1 kPa)" >&2; exit 2 ;;
esac
if [ -z "$EXE" ]; then
  EXE=${CARGO_TARGET_DIR:-target}/release/cempack
  [ -x "$EXE" ] || cargo build --release --quiet
fi
OUT=$(mktemp -d)
trap 'rm -rf "$OUT"' EXIT

# One run of a route: wall s, steps, Φ, z*, x0 % of its last level, appended to $OUT/<route>.
one() { # route
  local args t0 t1
  if [ "$1" = paper ]; then
    args=(--pressure 1e3 --path "$PATH_P" --gas-factor 10)
  else
    args=(--pressure "$P")
  fi
  t0=$(date +%s%N)
  "$EXE" generate --protocol D --n "$N" --seed "$SEED" --quiet --checkpoint-every 1e9 \
    "${args[@]}" --out "$OUT/$1.cpk" 2> "$OUT/$1.log"
  t1=$(date +%s%N)
  python3 - "$OUT/$1.log" "$(( (t1 - t0) / 1000000 ))" >> "$OUT/$1" <<'PY'
import re, sys
text = open(sys.argv[1]).read()
last = re.findall(r"saved .*?Φ ([0-9.]+) z [0-9.]+ z\* ([0-9.]+) x0 ([0-9.]+) %", text)[-1]
steps = re.findall(r"done: (\d+) steps", text)[-1]
print(int(sys.argv[2]) / 1000, steps, *last)
PY
}

echo "load average before $(cut -d' ' -f1-3 /proc/loadavg)" >&2
LOAD0=$(cut -d' ' -f1 /proc/loadavg)
for k in $(seq "$RUNS"); do
  if [ $((k % 2)) = 1 ]; then one paper; one direct; else one direct; one paper; fi
done
LOAD1=$(cut -d' ' -f1 /proc/loadavg)
echo "load average after $(cut -d' ' -f1-3 /proc/loadavg)" >&2

python3 - "$OUT" "$STATE" "$N" "$SEED" "$P" "$PATH_P" "$LOAD0" "$LOAD1" <<'PY'
import os, statistics, sys
out, state, n, seed, p, path, l0, l1 = sys.argv[1:]
pa = lambda x: f"{float(x) / 1e3:g} kPa" if float(x) < 1e6 else f"{float(x) / 1e6:g} MPa"
print(f"Paper state {state} ({pa(p)}, protocol D), N = {n}, seed {seed}: `cempack generate` "
      "by the paper's route and by the direct route, alternating fresh processes.")
print()
print("| measure | wall s | range (s) | DEM steps | Φ | z* | x0 % | load before, after |")
print("|---|---|---|---|---|---|---|---|")
routes = {"paper": f"paper's route (gas → 1 kPa, then {', '.join(pa(x) for x in path.split(','))})",
          "direct": f"direct route (gas → {pa(p)})"}
for r, label in routes.items():
    rows = [l.split() for l in open(os.path.join(out, r))]
    w = [float(x[0]) for x in rows]
    last = rows[-1]
    print(f"| state {state} by the {label}, N = {n} | {statistics.median(w):.1f} | "
          f"{min(w):.1f}–{max(w):.1f} | {last[1]} | {last[2]} | {last[3]} | {last[4]} | {l0}, {l1} |")
PY
