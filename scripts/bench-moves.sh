#!/usr/bin/env bash
# Instructions per slider move of the application's engine work (examples/worker_moves.rs)
# at earlier commits and at this checkout, under callgrind: a count that the machine's load
# does not change, beside the wall-clock rows of scripts/bench-against.sh. Each commit is
# built in the detached worktree scripts/bench-against.sh uses ($BENCH_AGAINST_DIR, default
# $CARGO_TARGET_DIR/against); the example is copied into it (with the module paths of
# the application before its folders were grouped, where the tree has those) and removed
# after the build. Per move = (count of 2 + MOVES moves − count of 2 moves) / MOVES, so the
# start (packs, tables, both states' first visits) is left out.
#
# Usage: scripts/bench-moves.sh [--moves N] [--out DIR] COMMIT...
#   --moves N  moves counted (default 10)
#   --out DIR  where moves.txt goes (default $CARGO_TARGET_DIR/benchmarks/against):
#              one line per commit and mode: label commit mode instructions-per-move
# Needs valgrind.
set -euo pipefail
cd "$(dirname "$0")/.."
ROOT=$(pwd)
TARGET=${CARGO_TARGET_DIR:-$ROOT/target}
MOVES=10 OUT=$TARGET/benchmarks/against
COMMITS=()
while [ $# -gt 0 ]; do
  case "$1" in
    --moves) MOVES=$2; shift ;;
    --out) OUT=$2; shift ;;
    -h|--help) sed -n '2,16p' "$0" | sed 's/^# \{0,1\}//'; exit 0 ;;
    -*) echo "error: scripts/bench-moves.sh: unknown argument '$1' (see --help)" >&2; exit 2 ;;
    *) COMMITS+=("$1") ;;
  esac
  shift
done
case "$MOVES" in ''|*[!0-9]*|0) echo "error: scripts/bench-moves.sh: --moves '$MOVES' must be a positive integer" >&2; exit 2 ;; esac
command -v valgrind >/dev/null || { echo "error: scripts/bench-moves.sh: valgrind is not installed" >&2; exit 2; }
EXAMPLE=$ROOT/examples/worker_moves.rs
# shellcheck source=scripts/against-trees.sh
. scripts/against-trees.sh
against_trees scripts/bench-moves.sh "${COMMITS[@]}"

mkdir -p "$OUT"
: > "$OUT/moves.txt.new"
for k in "${!labels[@]}"; do
  t=${trees[$k]} target=${targets[$k]} label=${labels[$k]}
  if [ "$label" != head ]; then
    [ -e "$t/examples/worker_moves.rs" ] && { echo "error: scripts/bench-moves.sh: $t has its own worker_moves.rs" >&2; exit 2; }
    mkdir -p "$t/examples"
    if [ -e "$t/src/tui/worker/compute.rs" ]; then
      cp "$EXAMPLE" "$t/examples/worker_moves.rs"
    else
      sed -e 's/tui::worker::compute/tui::compute/; s/tui::worker::engine/tui::engine/' \
          -e 's/cempack::alloc::ProgramAllocator/cempack::scenario::ProgramAllocator/' \
          "$EXAMPLE" > "$t/examples/worker_moves.rs"
    fi
  fi
  echo "bench-moves: building examples/worker_moves.rs at $label" >&2
  status=0
  (cd "$t" && CARGO_TARGET_DIR=$target cargo build --release --quiet --example worker_moves) >&2 || status=$?
  [ "$label" = head ] || rm -f "$t/examples/worker_moves.rs"
  [ $status -eq 0 ] || { echo "error: scripts/bench-moves.sh: the example does not build at $label" >&2; exit 1; }
  bin=$target/release/examples/worker_moves
  sha=$(git -C "$t" rev-parse --short=7 HEAD)
  count() {
    (cd "$t" && valgrind --tool=callgrind --callgrind-out-file=/dev/null "$bin" "$@" 2>&1) \
      | sed -n 's/.*Collected : \([0-9]*\).*/\1/p'
  }
  for mode in inst one state full all; do
    echo "bench-moves: $label $mode" >&2
    a=$(count "$mode" 2) b=$(count "$mode" $((MOVES + 2)))
    [ -n "$a" ] && [ -n "$b" ] || { echo "error: scripts/bench-moves.sh: callgrind gave no count at $label ($mode)" >&2; exit 1; }
    echo "$label $sha $mode $(( (b - a) / MOVES ))" >> "$OUT/moves.txt.new"
  done
done
echo "moves=$MOVES" >> "$OUT/moves.txt.new"
mv "$OUT/moves.txt.new" "$OUT/moves.txt"
echo "bench-moves: wrote $OUT/moves.txt" >&2
