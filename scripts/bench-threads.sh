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
# With --sizes, the crossover instead: the same alternation between explicit counts
# (--threads <cores> against --threads 1) on packs of several sizes (assets/bench, the
# default pack, the LAMMPS pack and that pack replicated 2×2×2), the solver time's medians
# and their ratio per size: where more threads start to pay (solver::GRAINS_PER_THREAD).
#
#
# With --worker, the application's engine instead: examples/worker_moves (a run of slider
# moves, the three levels on the 5 samples of state 4, in one process as the application's
# worker does) with the worker's tuned thread count, with 1 thread and with <cores>,
# the order turning each run; the wall time of each process and the ratios of the medians.
#
# Usage: scripts/bench-threads.sh [--runs 10] [--exe BIN] [--no-load] [--only-load] [--sizes]
#                                 [--worker [--moves 10]]
#   --runs N      runs of each variant in each set (default 10), alternating ABAB / BABA
#   --exe BIN     the binary (default: target/release/cempack, built if missing)
#   --no-load     the quiet set only;  --only-load  the loaded set only
#   --sizes       the thread-count crossover over pack sizes (quiet and loaded sets)
#   --worker      the application worker's thread choice; --moves N slider moves a run
set -euo pipefail
cd "$(dirname "$0")/.."
RUNS=10 EXE="" SETS="quiet loaded" SIZES=0 WORKER=0 MOVES=10
while [ $# -gt 0 ]; do
  case "$1" in
    --runs) RUNS=$2; shift ;;
    --exe) EXE=$2; shift ;;
    --no-load) SETS="quiet" ;;
    --only-load) SETS="loaded" ;;
    --sizes) SIZES=1 ;;
    --worker) WORKER=1 ;;
    --moves) MOVES=$2; shift ;;
    -h|--help) sed -n '2,30p' "$0" | sed 's/^# \{0,1\}//'; exit 0 ;;
    *) echo "error: scripts/bench-threads.sh: unknown argument '$1' (see --help)" >&2; exit 2 ;;
  esac
  shift
done
CORES=$(nproc)
OUT=$(mktemp -d)
trap 'rm -rf "$OUT"' EXIT
load_set() { # set: a CPU-bound process beside for "loaded"; its pid in $hog
  hog=""
  if [ "$1" = loaded ]; then
    sh -c 'while :; do :; done' &
    hog=$!
    sleep 1
  fi
  echo "$1: load average before $(cut -d' ' -f1-3 /proc/loadavg)" >&2
  echo "$1 $(cut -d' ' -f1 /proc/loadavg)" >> "$OUT/load-before"
}
end_set() { # set
  echo "$1 $(cut -d' ' -f1 /proc/loadavg)" >> "$OUT/load-after"
  echo "$1: load average after $(cut -d' ' -f1-3 /proc/loadavg)" >&2
  if [ -n "$hog" ]; then kill "$hog"; fi
}

if [ $WORKER = 1 ]; then
  if [ -z "$EXE" ]; then
    EXE=${CARGO_TARGET_DIR:-target}/release/examples/worker_moves
    cargo build --release --quiet --example worker_moves
  fi
  variants=(tuned 1 "$CORES")
  for set in $SETS; do
    load_set "$set"
    for k in $(seq "$RUNS"); do
      for v in 0 1 2; do
        var=${variants[$(( (k + v) % 3 ))]}
        t0=$(date +%s%N)
        "$EXE" all "$MOVES" "$var"
        t1=$(date +%s%N)
        echo $(( (t1 - t0) / 1000000 )) >> "$OUT/$set-$var"
      done
    done
    end_set "$set"
  done
  python3 - "$OUT" "$RUNS" "$CORES" "$MOVES" <<'PY'
import os, statistics, sys
out, runs, cores, moves = sys.argv[1], int(sys.argv[2]), sys.argv[3], sys.argv[4]
load = lambda f: dict(l.split() for l in open(os.path.join(out, f)))
before, after = load("load-before"), load("load-after")
where = {"quiet": "machine as it is", "loaded": "one CPU-bound process beside"}
print(f"The application's worker: {moves} slider moves (the three levels on the 5 samples of "
      f"state 4, `examples/worker_moves.rs`), {runs} runs of each thread choice in turn; "
      "wall time of the process.")
print()
print(f"| measure | median s | range s | tuned / 1 thread | tuned / {cores} threads | load before, after |")
print("|---|---|---|---|---|---|")
for s in ["quiet", "loaded"]:
    if s not in before:
        continue
    t = {v: [int(l) / 1000 for l in open(os.path.join(out, f"{s}-{v}"))] for v in ("tuned", "1", cores)}
    med = {v: statistics.median(x) for v, x in t.items()}
    for v, label in (("tuned", "tuned (the application)"), ("1", "1 thread"), (cores, f"{cores} threads")):
        r1 = f"{med['tuned'] / med['1']:.3f}" if v == "tuned" else ""
        rc = f"{med['tuned'] / med[cores]:.3f}" if v == "tuned" else ""
        print(f"| worker threads, {label} ({where[s]}) | {med[v]:.2f} | {min(t[v]):.2f}–{max(t[v]):.2f} | "
              f"{r1} | {rc} | {before[s]}, {after[s]} |")
PY
  exit 0
fi

if [ -z "$EXE" ]; then
  EXE=${CARGO_TARGET_DIR:-target}/release/cempack
  [ -x "$EXE" ] || cargo build --release --quiet
fi
PACK=tests/data/lammps-direct-4000-seed12345.dump

# The cases: name and the solve's pack arguments.
if [ $SIZES = 1 ]; then
  # The LAMMPS pack replicated 2×2×2 (31 576 grains): its dump with the copies appended.
  python3 - "$PACK" "$OUT/lammps-x8.dump" <<'PY'
import sys
lines = open(sys.argv[1]).read().splitlines()
n = int(lines[3]); lo, hi = map(float, lines[5].split()); side = hi - lo
atoms = [l.split() for l in lines[9:9 + n]]
out = lines[:3] + [str(8 * n), lines[4]] + [f"{lo!r} {lo + 2 * side!r}"] * 3 + [lines[8]]
k = 0
for a in range(2):
    for b in range(2):
        for c in range(2):
            for at in atoms:
                k += 1
                x = [float(at[1 + d]) + s * side for d, s in enumerate((a, b, c))]
                out.append(" ".join([str(k)] + [repr(v) for v in x] + at[4:]))
open(sys.argv[2], "w").write("\n".join(out) + "\n")
PY
  CASES="d500 d1000 d2000 default lammps lammps8"
  VARIANTS="many one"
else
  CASES="default lammps"
  VARIANTS="default one"
fi
args_of() { # case -> pack arguments
  case $1 in
    d500|d1000|d2000) echo "--pack assets/bench/${1}_s1.cpk" ;;
    lammps) echo "--pack $PACK" ;;
    lammps8) echo "--pack $OUT/lammps-x8.dump" ;;
    *) echo "" ;;
  esac
}
threads_of() { # variant -> thread arguments
  case $1 in
    one) echo "--threads 1" ;;
    many) echo "--threads $CORES" ;;
    *) echo "" ;;
  esac
}

# One run: solver time and wall time in ms, kept grains, appended to $OUT/<set>-<case>-<variant>.
one() { # set case variant
  local f="$OUT/$1-$2-$3" t0 t1 ms
  t0=$(date +%s%N)
  # shellcheck disable=SC2046
  ms=$("$EXE" solve --no-uncemented --json $(threads_of "$3") $(args_of "$2") |
    python3 -c 'import json,sys; s=json.load(sys.stdin)["solver"]; print(s["time_ms"], s["n_grains"])')
  t1=$(date +%s%N)
  echo "$ms $(( (t1 - t0) / 1000 ))" >> "$f"
}

set -- $VARIANTS
A=$1 B=$2
for set in $SETS; do
  load_set "$set"
  for k in $(seq "$RUNS"); do
    for case in $CASES; do
      if [ $((k % 2)) = 1 ]; then
        one "$set" "$case" "$A"; one "$set" "$case" "$B"
      else
        one "$set" "$case" "$B"; one "$set" "$case" "$A"
      fi
    done
  done
  end_set "$set"
done

python3 - "$OUT" "$RUNS" "$CORES" "$SIZES" "$CASES" <<'PY'
import os, statistics, sys
out, runs, cores, sizes, cases = sys.argv[1], int(sys.argv[2]), sys.argv[3], sys.argv[4] == "1", sys.argv[5].split()
load = lambda f: dict(l.split() for l in open(os.path.join(out, f)))
before, after = load("load-before"), load("load-after")
names = {"default": "default scenario", "lammps": "LAMMPS pack (3 947 grains)",
         "lammps8": "LAMMPS pack replicated 2×2×2", "d500": "DEM pack of 500",
         "d1000": "DEM pack of 1000", "d2000": "DEM pack of 2000"}
where = {"quiet": "machine as it is", "loaded": "one CPU-bound process beside"}
if sizes:
    print(f"--threads {cores} against --threads 1 by pack size, {runs} alternating fresh "
          "processes each; solver time of the report.")
    print()
    print(f"| measure | {cores} / 1 thread | spread ms | kept grains | median ms, {cores} threads | "
          "median ms, 1 thread | load before, after |")
    print("|---|---|---|---|---|---|---|")
else:
    print(f"Default threads ({cores} cores) against --threads 1, {runs} alternating fresh "
          "processes each; solver time of the report and wall time of the process.")
    print()
    print("| measure | median ms | range ms | wall median ms | default / 1 thread | load before, after |")
    print("|---|---|---|---|---|---|")
for s in ["quiet", "loaded"]:
    if s not in before:
        continue
    for case in cases:
        rows = {}
        for var in (["many", "one"] if sizes else ["default", "one"]):
            rows[var] = [tuple(map(float, l.split())) for l in open(os.path.join(out, f"{s}-{case}-{var}"))]
        med = {v: statistics.median(r[0] for r in rs) for v, rs in rows.items()}
        if sizes:
            t = [r[0] for rs in rows.values() for r in rs]
            kept = int(rows["one"][0][1])
            print(f"| thread crossover, {names[case]} ({where[s]}) | {med['many'] / med['one']:.3f} | "
                  f"{min(t):.1f}–{max(t):.1f} | {kept} | {med['many']:.1f} | {med['one']:.1f} | "
                  f"{before[s]}, {after[s]} |")
            continue
        for var in ["default", "one"]:
            t = [r[0] for r in rows[var]]; w = [r[2] / 1000 for r in rows[var]]
            label = "default threads" if var == "default" else "1 thread"
            ratio = f"{med['default'] / med['one']:.3f}" if var == "one" else ""
            print(f"| cempack solve, {names[case]}, {label} ({where[s]}) | {med[var]:.1f} | "
                  f"{min(t):.1f}–{max(t):.1f} | {statistics.median(w):.1f} | {ratio} | "
                  f"{before[s]}, {after[s]} |")
PY
