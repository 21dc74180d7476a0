#!/usr/bin/env bash
# Run every cargo-fuzz target of cempack for SECONDS each (default 600), one after another,
# at low priority; logs go to fuzz/logs/<target>.log and crashes to fuzz/artifacts/<target>/.
# Works on a stable toolchain (RUSTC_BOOTSTRAP=1, no sanitizer); needs `cargo install cargo-fuzz`.
# Usage: fuzz/run-all.sh [SECONDS] [TARGET…]
set -uo pipefail
cd "$(dirname "$0")"
secs=${1:-600}
shift || true
targets=("$@")
[ ${#targets[@]} -eq 0 ] && targets=(preset cpk lammps lesson)
mkdir -p logs
export RUSTC_BOOTSTRAP=1
nice -n 19 cargo fuzz build -s none || exit 1
status=0
for t in "${targets[@]}"; do
  mkdir -p "corpus/$t" "seeds/$t"
  start=$(date +%s)
  nice -n 19 cargo fuzz run -s none "$t" "corpus/$t" "seeds/$t" -- \
    -max_total_time="$secs" -rss_limit_mb=2048 -max_len=65536 >"logs/$t.log" 2>&1
  rc=$?
  end=$(date +%s)
  crashes=$(find "artifacts/$t" -type f 2>/dev/null | wc -l)
  echo "$t: exit $rc, $(( (end - start) / 60 )) min $(( (end - start) % 60 )) s, $crashes artifact(s), $(grep -o 'Done [0-9]* runs' "logs/$t.log" | tail -1)"
  [ "$rc" -ne 0 ] && status=1
done
exit $status
