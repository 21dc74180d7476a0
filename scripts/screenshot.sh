#!/usr/bin/env bash
# Make docs/screenshot.svg from a real run of the application: start `cempack` in a detached
# tmux session of fixed size, wait until every result row is computed at full fidelity,
# capture the pane with its colours and turn it into SVG (scripts/ansi2svg.py).
#
# Usage: scripts/screenshot.sh [--out FILE] [--cols N] [--rows N] [-- cempack args…]
# Needs tmux and python3. Uses target/release/cempack (built if missing; CEMPACK_BIN overrides).
set -euo pipefail
cd "$(dirname "$0")/.."

OUT=docs/screenshot.svg COLS=110 ROWS=34
while [ $# -gt 0 ]; do
  case "$1" in
    --out) OUT=$2; shift ;;
    --cols) COLS=$2; shift ;;
    --rows) ROWS=$2; shift ;;
    --) shift; break ;;
    *) echo "error: scripts/screenshot.sh: unknown argument '$1'" >&2; exit 2 ;;
  esac
  shift
done
command -v tmux >/dev/null || { echo "error: scripts/screenshot.sh: tmux not found (apt-get install tmux)" >&2; exit 1; }

BIN=${CEMPACK_BIN:-${CARGO_TARGET_DIR:-target}/release/cempack}
[ -x "$BIN" ] || cargo build --release --quiet
BIN=$(realpath "$BIN")

SOCK="cempack-shot-$$"  # a tmux server of our own: nothing else is touched
cleanup() { tmux -L "$SOCK" kill-server 2>/dev/null || true; }
trap cleanup EXIT
tmux -L "$SOCK" -f /dev/null new-session -d -s shot -x "$COLS" -y "$ROWS" \
  "env TERM=xterm-256color COLORTERM=truecolor $(printf '%q ' "$BIN" "$@")"

# Ready when the full level is done ("full ✓"), no result row is still refining (tags
# `~inst`, `~1smp`, `~full`) and the screen has stopped changing for 2 s (the picture's
# background points are done).
prev="" stable=0
for _ in $(seq 1 240); do
  sleep 0.5
  cur=$(tmux -L "$SOCK" capture-pane -p -t shot)
  if [ "$cur" = "$prev" ] && grep -q "full ✓" <<<"$cur" && ! grep -qE "~(inst|1smp|full)" <<<"$cur"; then
    stable=$((stable + 1))
    [ $stable -ge 4 ] && break
  else
    stable=0
  fi
  prev=$cur
done
[ $stable -ge 4 ] || echo "warning: scripts/screenshot.sh: screen still changing after 120 s" >&2

tmux -L "$SOCK" capture-pane -p -e -t shot > "$OUT.ansi"
tmux -L "$SOCK" send-keys -t shot q
python3 scripts/ansi2svg.py "$COLS" "$ROWS" < "$OUT.ansi" > "$OUT"
rm -f "$OUT.ansi"
echo "wrote $OUT (${COLS}×${ROWS})" >&2
