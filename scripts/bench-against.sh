#!/usr/bin/env bash
# The application's and the solver's benches of earlier commits beside this checkout, in one
# run: `cargo bench --bench tui` and `--bench solver` are built at each COMMIT (a detached git
# worktree with its own target directory under $BENCH_AGAINST_DIR, default
# $CARGO_TARGET_DIR/against, reused by later runs) and here, then run in turn, ROUNDS times
# (commit 1, commit 2, …, this checkout; again, the order turned by one), so every build
# sees the same load.
#
# Usage: scripts/bench-against.sh [--rounds N] [--full] [--bench NAME] [--out DIR] COMMIT...
#   --rounds N  rounds of alternation (default 3)
#   --full      the benches' full repetitions (default: `-- --quick`)
#   --bench B   only this bench (tui or solver; repeatable; default both)
#   --out DIR   raw outputs (default $CARGO_TARGET_DIR/benchmarks/against): DIR/commits.txt
#               (label, commit, subject per line; label `head` is this checkout) and
#               DIR/<label>-<bench>-<round>.txt; scripts/benchmarks_render.py renders them
set -euo pipefail
cd "$(dirname "$0")/.."
ROOT=$(pwd)
TARGET=${CARGO_TARGET_DIR:-$ROOT/target}
ROUNDS=3 QFLAG=--quick OUT=$TARGET/benchmarks/against
COMMITS=() ONLY=()
while [ $# -gt 0 ]; do
  case "$1" in
    --rounds) ROUNDS=$2; shift ;;
    --full) QFLAG="" ;;
    --bench) case "$2" in tui|solver) ONLY+=("$2") ;; *) echo "error: scripts/bench-against.sh: --bench '$2' must be tui or solver" >&2; exit 2 ;; esac; shift ;;
    --out) OUT=$2; shift ;;
    -h|--help) sed -n '2,15p' "$0" | sed 's/^# \{0,1\}//'; exit 0 ;;
    -*) echo "error: scripts/bench-against.sh: unknown argument '$1' (see --help)" >&2; exit 2 ;;
    *) COMMITS+=("$1") ;;
  esac
  shift
done
[ ${#COMMITS[@]} -gt 0 ] || { echo "error: scripts/bench-against.sh: no commit given (see --help)" >&2; exit 2; }
case "$ROUNDS" in ''|*[!0-9]*|0) echo "error: scripts/bench-against.sh: --rounds '$ROUNDS' must be a positive integer" >&2; exit 2 ;; esac

BENCHES=(tui solver)
[ ${#ONLY[@]} -eq 0 ] || BENCHES=("${ONLY[@]}")
# shellcheck source=scripts/against-trees.sh
. scripts/against-trees.sh
against_trees scripts/bench-against.sh "${COMMITS[@]}"

rm -rf "$OUT" && mkdir -p "$OUT"
echo "load_start=$(cut -d' ' -f1-3 /proc/loadavg 2>/dev/null || echo unknown)" > "$OUT/commits.txt.meta"
for k in "${!labels[@]}"; do
  t=${trees[$k]}
  echo "${labels[$k]} $(git -C "$t" rev-parse --short=7 HEAD) $(git -C "$t" log -1 --format=%s)" >> "$OUT/commits.txt"
  echo "bench-against: building the benches of ${labels[$k]}" >&2
  target=${targets[$k]}
  args=(); for b in "${BENCHES[@]}"; do args+=(--bench "$b"); done
  (cd "$t" && CARGO_TARGET_DIR=$target cargo bench --quiet --no-run "${args[@]}") >&2
done
n=${#labels[@]}
for r in $(seq 1 "$ROUNDS"); do
  # The order turns by one build each round, so that a load rising (or falling) through the
  # run does not always meet the same build last.
  for i in $(seq 0 $((n - 1))); do
    k=$(( (i + r - 1) % n ))
    t=${trees[$k]} target=${targets[$k]}
    for b in "${BENCHES[@]}"; do
      echo "bench-against: round $r/$ROUNDS, ${labels[$k]}, --bench $b" >&2
      # shellcheck disable=SC2086
      (cd "$t" && CARGO_TARGET_DIR=$target cargo bench --quiet --bench "$b" -- $QFLAG) \
        > "$OUT/${labels[$k]}-$b-$r.txt" 2>&1 \
        || { echo "error: scripts/bench-against.sh: --bench $b of ${labels[$k]} failed (see $OUT/${labels[$k]}-$b-$r.txt)" >&2; exit 1; }
    done
  done
done
echo "rounds=$ROUNDS" >> "$OUT/commits.txt.meta"
echo "flags=${QFLAG:-(full)}" >> "$OUT/commits.txt.meta"
echo "benches=${BENCHES[*]}" >> "$OUT/commits.txt.meta"
echo "load_end=$(cut -d' ' -f1-3 /proc/loadavg 2>/dev/null || echo unknown)" >> "$OUT/commits.txt.meta"
echo "bench-against: wrote $OUT" >&2
