#!/usr/bin/env bash
# Regenerate docs/benchmarks.md: every measured figure of cempack in one table, with the
# machine, the load at the start and the command that reproduces each number.
#
# Usage: scripts/benchmarks.sh [--quick] [--test-time] [--ci-time] [--against COMMIT]...
#                              [--suites-only] [--only SECTION,...] [--out FILE]
#   --quick      short runs (fewer repetitions, no slab or size rows): minutes, not tens
#   --test-time  also time `cargo test` in a clean clone with an empty target directory
#                (compiles everything: 10–20 min on 2 cores)
#   --ci-time    also time `.ci/run` in a clean clone with an empty target directory
#   --against COMMIT  also the tui and solver benches of an earlier commit beside this
#                checkout's, in turn (scripts/bench-against.sh; repeatable), and the
#                instructions per slider move at both (scripts/bench-moves.sh)
#   --suites-only  only the --test-time / --ci-time / --against runs, added to the raw outputs of the
#                last run (kept in $CARGO_TARGET_DIR/benchmarks/), then the page is re-rendered
#   --only SECTION,...  re-measure only these sources (ladder, criterion, tables, dem, petsc,
#                threads, worker, sizes, states, python) into the raw outputs of the last run; the
#                page's machine table says which were re-measured, at which commit and load
#   --out FILE   write the page there (default: docs/benchmarks.md)
#
# Sources, each skipped with a note on the page when it cannot run:
#   cempack bench --json                     (release binary, built here)
#   cargo bench --bench bond / network       (criterion: median and 95 % interval)
#   cargo bench --bench solver / tui         (medians with p5–p95, printed as tables)
#   scripts/bench-dem-vs-lammps.py           (only if its LAMMPS venv and pack exist)
#   scripts/bench-solver-vs-petsc.py         (only if the script exists and PETSc is found)
#   scripts/bench-threads.sh                 (default threads against one, quiet and loaded)
#   scripts/bench-threads.sh --worker        (the application worker's tuned threads)
#   scripts/bench-states.sh                  (one paper state: the paper's and the direct route)
#   python/bench/solve_vs_cli.py             (the Python package, installed into a venv here)
# Raw outputs are kept in $CARGO_TARGET_DIR/benchmarks/ (default target/benchmarks/).
set -euo pipefail
cd "$(dirname "$0")/.."
ROOT=$(pwd)

QUICK=0 TEST_TIME=0 CI_TIME=0 SUITES_ONLY=0 OUT=docs/benchmarks.md AGAINST=() ONLY=""
SECTIONS="ladder criterion tables dem petsc threads worker sizes states python"
while [ $# -gt 0 ]; do
  case "$1" in
    --quick) QUICK=1 ;;
    --test-time) TEST_TIME=1 ;;
    --ci-time) CI_TIME=1 ;;
    --against) AGAINST+=("$2"); shift ;;
    --suites-only) SUITES_ONLY=1 ;;
    --only)
      ONLY=" ${2//,/ } "
      for x in $ONLY; do
        case " $SECTIONS " in *" $x "*) ;; *) echo "error: scripts/benchmarks.sh: --only: unknown source '$x' (one of: $SECTIONS)" >&2; exit 2 ;; esac
      done
      shift ;;
    --out) OUT=$2; shift ;;
    -h|--help) sed -n '2,26p' "$0" | sed 's/^# \{0,1\}//'; exit 0 ;;
    *) echo "error: scripts/benchmarks.sh: unknown argument '$1' (see --help)" >&2; exit 2 ;;
  esac
  shift
done

TARGET=${CARGO_TARGET_DIR:-$ROOT/target}
RAW=$TARGET/benchmarks
BIN=$TARGET/release/cempack
if [ $SUITES_ONLY = 1 ] || [ -n "$ONLY" ]; then
  [ -f "$RAW/machine.env" ] || { echo "error: scripts/benchmarks.sh: --suites-only and --only need the raw outputs of a full run in $RAW" >&2; exit 2; }
fi
# Whether source $1 runs: every source in a full run, the named ones with --only.
want() { [ -z "$ONLY" ] || [[ "$ONLY" == *" $1 "* ]]; }

# A fixed CPU-bound reference (10^7 float additions in Python), in seconds: the load
# average misses a host whose cores are shared with other machines, this does not.
host_loop() {
  python3 -c 'import time
t = time.perf_counter(); s = 0.0
for i in range(10**7): s += i * 1e-9
print(f"{time.perf_counter() - t:.2f}")' 2>/dev/null || echo unknown
}

if [ -n "$ONLY" ]; then
  [ $SUITES_ONLY = 0 ] || { echo "error: scripts/benchmarks.sh: --only and --suites-only exclude each other" >&2; exit 2; }
  [ "$(sed -n 's/^quick=//p' "$RAW/machine.env")" = $QUICK ] \
    || { echo "error: scripts/benchmarks.sh: --only must use the last run's mode (--quick or not)" >&2; exit 2; }
  ONLY_LOAD=$(cut -d' ' -f1 /proc/loadavg 2>/dev/null || echo unknown)
fi
note() { echo "$1" >> "$RAW/notes.txt"; echo "benchmarks: $1" >&2; }

if [ $SUITES_ONLY = 0 ]; then
if [ -z "$ONLY" ]; then
rm -rf "$RAW" && mkdir -p "$RAW"
# The machine and the load before anything runs.
{
  echo "date=$(date -u +%Y-%m-%d)"
  echo "cpu=$(grep -m1 'model name' /proc/cpuinfo 2>/dev/null | cut -d: -f2- | sed 's/^ *//' || uname -m)"
  echo "cores=$(nproc)"
  echo "simd=$(grep -m1 '^flags' /proc/cpuinfo 2>/dev/null | tr ' ' '\n' | grep -E '^(sse2|sse4_2|avx|avx2|fma|avx512[a-z_0-9]*)$' | tr '\n' ' ' | sed 's/ $//')"
  echo "load=$(cut -d' ' -f1-3 /proc/loadavg 2>/dev/null || echo unknown)"
  echo "host_loop=$(host_loop)"
  echo "rustc=$(rustc --version)"
  echo "commit=$(git rev-parse --short HEAD 2>/dev/null || echo unknown)$(git diff --quiet 2>/dev/null || echo ' (with uncommitted changes)')"
  echo "quick=$QUICK"
} > "$RAW/machine.env"
touch "$RAW/notes.txt"
fi

echo "benchmarks: cargo build --release" >&2
cargo build --release --quiet

# 1. The moduli engine's speed-against-error ladder.
if want ladder; then
if [ $QUICK = 1 ]; then BENCH_FLAGS="--no-slab --no-sizes --replicate 1"; else BENCH_FLAGS=""; fi
echo "benchmarks: cempack bench $BENCH_FLAGS --json" >&2
# shellcheck disable=SC2086
if "$BIN" bench $BENCH_FLAGS --json > "$RAW/cempack-bench.json" 2> "$RAW/cempack-bench.err"; then
  echo "cempack bench${BENCH_FLAGS:+ $BENCH_FLAGS} --json" > "$RAW/cempack-bench.cmd"
else
  note "cempack bench failed: $(tail -1 "$RAW/cempack-bench.err")"; rm -f "$RAW/cempack-bench.json"
fi
fi

# 2. criterion benches (their estimates are read from target/criterion after the run).
QFLAG=""; [ $QUICK = 1 ] && QFLAG="--quick"
if want criterion; then
touch "$RAW/criterion.start"
for b in bond network; do
  echo "benchmarks: cargo bench --bench $b -- $QFLAG" >&2
  # shellcheck disable=SC2086
  if ! cargo bench --quiet --bench $b -- $QFLAG > "$RAW/bench-$b.txt" 2>&1; then
    note "cargo bench --bench $b failed: $(tail -1 "$RAW/bench-$b.txt")"
  fi
done
fi

# 3. Benches that print their own tables (medians with p5–p95).
want tables && for b in solver tui; do
  echo "benchmarks: cargo bench --bench $b -- $QFLAG" >&2
  # shellcheck disable=SC2086
  if ! cargo bench --quiet --bench $b -- $QFLAG > "$RAW/table-$b.txt" 2>&1; then
    note "cargo bench --bench $b failed: $(tail -1 "$RAW/table-$b.txt")"
  fi
done

# 4. DEM against LAMMPS, only where its environment already exists (never installs it).
LMP_VENV=${LAMMPS_VENV:-/work/venv-lammps}
if ! want dem; then :
elif [ -x "$LMP_VENV/bin/lmp" ]; then
  REPEATS=3; [ $QUICK = 1 ] && REPEATS=1
  echo "benchmarks: scripts/bench-dem-vs-lammps.py --repeats $REPEATS" >&2
  if python3 scripts/bench-dem-vs-lammps.py --repeats $REPEATS --no-build --exe "$BIN" \
      --json "$RAW/dem-vs-lammps.json" > "$RAW/dem-vs-lammps.txt" 2>&1; then
    echo "scripts/bench-dem-vs-lammps.py --repeats $REPEATS" > "$RAW/dem-vs-lammps.cmd"
  else
    note "scripts/bench-dem-vs-lammps.py failed: $(tail -1 "$RAW/dem-vs-lammps.txt")"
  fi
else
  note "DEM against LAMMPS not measured: no LAMMPS venv at $LMP_VENV (scripts/bench-dem-vs-lammps.py creates it)"
fi

# 5. The moduli solver against PETSc, if that comparison exists here. Debian's petsc4py is
# installed for the system interpreter, which may not be the first python3 on PATH.
PETSC_PY=python3
for py in /usr/bin/python3 python3; do
  if "$py" scripts/bench-solver-vs-petsc.py --check-deps > /dev/null 2>&1; then PETSC_PY=$py; break; fi
done
if want petsc && [ -f scripts/bench-solver-vs-petsc.py ]; then
  echo "benchmarks: scripts/bench-solver-vs-petsc.py --markdown" >&2
  if "$PETSC_PY" scripts/bench-solver-vs-petsc.py --markdown > "$RAW/table-petsc.txt" 2> "$RAW/petsc.err"; then
    echo "scripts/bench-solver-vs-petsc.py --markdown" > "$RAW/table-petsc.cmd"
  else
    note "scripts/bench-solver-vs-petsc.py not measured: $(tail -1 "$RAW/petsc.err")"; rm -f "$RAW/table-petsc.txt"
  fi
fi

# 6. The default thread count against one thread, quiet and beside a CPU-bound process.
RUNS=10; [ $QUICK = 1 ] && RUNS=3
if ! want threads; then :
elif echo "benchmarks: scripts/bench-threads.sh --runs $RUNS" >&2; scripts/bench-threads.sh --runs $RUNS --exe "$BIN" > "$RAW/table-threads.txt" 2> "$RAW/threads.err"; then
  echo "scripts/bench-threads.sh --runs $RUNS" > "$RAW/table-threads.cmd"
else
  note "scripts/bench-threads.sh failed: $(tail -1 "$RAW/threads.err")"; rm -f "$RAW/table-threads.txt"
fi

# 6. (cont.) The application worker's tuned thread count against fixed counts.
if ! want worker; then :
elif echo "benchmarks: scripts/bench-threads.sh --worker --runs $RUNS" >&2; scripts/bench-threads.sh --worker --runs $RUNS > "$RAW/table-threads-worker.txt" 2> "$RAW/threads-worker.err"; then
  echo "scripts/bench-threads.sh --worker --runs $RUNS" > "$RAW/table-threads-worker.cmd"
else
  note "scripts/bench-threads.sh --worker failed: $(tail -1 "$RAW/threads-worker.err")"; rm -f "$RAW/table-threads-worker.txt"
fi

# 6a. Where more threads start to pay: explicit counts by pack size (not in --quick).
if [ $QUICK = 0 ] && want sizes; then
  echo "benchmarks: scripts/bench-threads.sh --sizes --runs 5" >&2
  if scripts/bench-threads.sh --sizes --runs 5 --exe "$BIN" > "$RAW/table-threads-sizes.txt" 2> "$RAW/threads-sizes.err"; then
    echo "scripts/bench-threads.sh --sizes --runs 5" > "$RAW/table-threads-sizes.cmd"
  else
    note "scripts/bench-threads.sh --sizes failed: $(tail -1 "$RAW/threads-sizes.err")"; rm -f "$RAW/table-threads-sizes.txt"
  fi
fi

# 6b. The time to make one paper state (state 2) by the paper's route and by the direct
# route: minutes per run at N = 4000; the quick mode makes 500-grain packs instead.
STATE_N=4000; [ $QUICK = 1 ] && STATE_N=500
if ! want states; then :
elif echo "benchmarks: scripts/bench-states.sh --n $STATE_N" >&2; scripts/bench-states.sh --n $STATE_N --exe "$BIN" > "$RAW/table-states.txt" 2> "$RAW/states.err"; then
  echo "scripts/bench-states.sh --n $STATE_N" > "$RAW/table-states.cmd"
else
  note "scripts/bench-states.sh failed: $(tail -1 "$RAW/states.err")"; rm -f "$RAW/table-states.txt"
fi

# 7. cempack.solve from Python beside the release binary: the package built into a venv
# under the target directory (pip install ./python builds the engine in release).
PY_VENV=$TARGET/python-venv
if ! want python; then :
elif echo "benchmarks: python/bench/solve_vs_cli.py (pip install ./python into $PY_VENV)" >&2; { [ -x "$PY_VENV/bin/python" ] || python3 -m venv "$PY_VENV"; } \
    && "$PY_VENV/bin/python" -m pip install --quiet ./python > "$RAW/python.err" 2>&1 \
    && "$PY_VENV/bin/python" python/bench/solve_vs_cli.py --cli "$BIN" > "$RAW/table-python.txt" 2>> "$RAW/python.err"; then
  echo "python/bench/solve_vs_cli.py --cli target/release/cempack" > "$RAW/table-python.cmd"
else
  note "python/bench/solve_vs_cli.py not measured: $(tail -1 "$RAW/python.err")"; rm -f "$RAW/table-python.txt"
fi
fi

# 8. Test-suite wall times from a clean clone (committed HEAD, empty target directory).
clean_clone_time() { # $1 = name, $2... = command
  local name=$1; shift
  local dir; dir=$(mktemp -d)
  git clone --quiet "$ROOT" "$dir/cempack"
  echo "benchmarks: $* in a clean clone ($dir)" >&2
  local t0 t1 rc=0 load0
  load0=$(cut -d' ' -f1 /proc/loadavg)
  t0=$(date +%s)
  (cd "$dir/cempack" && CARGO_TARGET_DIR="$dir/target" "$@") > "$RAW/$name.log" 2>&1 || rc=$?
  t1=$(date +%s)
  echo "$((t1 - t0)) $rc $load0 $(cut -d' ' -f1 /proc/loadavg) $(git -C "$dir/cempack" rev-parse --short HEAD)" \
    > "$RAW/$name.time"
  rm -rf "$dir"
}
# 9. Earlier commits' tui and solver benches beside this checkout's, in turn.
if [ ${#AGAINST[@]} -gt 0 ]; then
  ROUNDS=3; [ $QUICK = 1 ] && ROUNDS=2
  scripts/bench-against.sh --rounds $ROUNDS --out "$RAW/against" "${AGAINST[@]}" \
    || note "scripts/bench-against.sh failed: see its output above"
  scripts/bench-moves.sh --out "$RAW/against" "${AGAINST[@]}" \
    || note "scripts/bench-moves.sh failed: see its output above"
fi
[ $TEST_TIME = 1 ] && clean_clone_time test-time cargo test
[ $CI_TIME = 1 ] && clean_clone_time ci-time .ci/run

if [ -n "$ONLY" ]; then
  # The sources re-measured leave the earlier lines' lists (their rows are this run's); a
  # line left with none goes.
  list=$(echo $ONLY | tr ' ' ',')
  if [ -f "$RAW/rerun.txt" ]; then
    python3 - "$RAW/rerun.txt" "$list" <<'PY'
import sys
path, now = sys.argv[1], set(sys.argv[2].split(","))
kept = []
for line in open(path):
    head, sep, rest = line.partition(": ")
    left = [s for s in head.split(",") if s not in now]
    if not sep:
        kept.append(line)
    elif left:
        kept.append(",".join(left) + sep + rest)
open(path, "w").writelines(kept)
PY
  fi
  echo "$list: \`scripts/benchmarks.sh --only $list$([ $QUICK = 1 ] && echo ' --quick')\`, source $(git rev-parse --short HEAD)$(git diff --quiet || echo ' (with uncommitted changes)'), $(date -u +%Y-%m-%d), load $ONLY_LOAD → $(cut -d' ' -f1 /proc/loadavg)" >> "$RAW/rerun.txt"
elif [ $SUITES_ONLY = 0 ]; then
  echo "load_end=$(cut -d' ' -f1-3 /proc/loadavg 2>/dev/null || echo unknown)" >> "$RAW/machine.env"
  echo "host_loop_end=$(host_loop)" >> "$RAW/machine.env"
fi
python3 scripts/benchmarks_render.py "$RAW" "$TARGET/criterion" > "$OUT.tmp"
mv "$OUT.tmp" "$OUT"
echo "benchmarks: wrote $OUT" >&2
