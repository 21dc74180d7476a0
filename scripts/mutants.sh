#!/usr/bin/env bash
# Mutation testing of the engine's physics modules with cargo-mutants (docs/mutation.md).
#
# Each mutant is built and judged by the engine's own physics tests alone
# (crates/engine/tests/physics, `cargo test -p cempack-engine --test physics`), so a
# module's score says how well those tests pin it. Runs at the lowest priority.
#
# Usage: scripts/mutants.sh MODULE [SHARD] [cargo-mutants options…]
#   MODULE: bond | estimates | network | tensor | material | catalogue | list
#   SHARD:  k/n (e.g. 0/4: the first quarter of the module's mutants), default 0/1
# Results: mutants.out/<module>-<k>of<n>/mutants.out/{caught,missed,timeout,unviable}.txt
# Environment: CEMPACK_MUTANTS_IN_PLACE=1 mutates this tree in place instead of a copy
#   (faster: no copy of target/; use a checkout you are not editing). Needs
#   `cargo install cargo-mutants --locked`.
set -euo pipefail
cd "$(dirname "$0")/.."

module=${1:-list}
shard=${2:-0/1}
shift $(( $# > 2 ? 2 : $# ))

e=crates/engine/src
files=()
exclude=()
case "$module" in
  bond) files=("$e/bond/fit.rs" "$e/bond/elliptic.rs" "$e/bond/mod.rs" "$e/bond/slab.rs") ;;
  estimates) files=("$e/estimates.rs" "$e/estimates/dvorkin_nur.rs") ;;
  network) files=("$e/network/*.rs" "$e/network/*/*.rs") ;;
  tensor) files=("$e/solver/tensor.rs") ;;
  material) files=("$e/material.rs") ;;
  # The validation only: the markdown page, --help text and CSV headers are text.
  catalogue)
    files=("$e/catalogue/mod.rs")
    exclude=(-E 'markdown|replace row |in row|help|header') ;;
  list)
    echo "modules: bond estimates network tensor material catalogue"
    exit 0 ;;
  *) echo "unknown module $module (try: scripts/mutants.sh list)" >&2; exit 2 ;;
esac

args=(-p cempack-engine --cargo-arg=--test=physics --shard "$shard" --sharding slice
      --timeout 300 --build-timeout 900 -o "mutants.out/$module-${shard/\//of}")
for f in "${files[@]}"; do args+=(-f "$f"); done
if [ "${CEMPACK_MUTANTS_IN_PLACE:-0}" = 1 ]; then
  args+=(--in-place)
else
  args+=(--copy-target=true)
fi
mkdir -p mutants.out
start=$(date +%s)
status=0
nice -n 19 cargo mutants "${args[@]}" "${exclude[@]}" "$@" || status=$?
echo "$module $shard: $(( ($(date +%s) - start) / 60 )) min (cargo-mutants exit $status)"
# cargo-mutants exits 2 when some mutants were missed, 3 on timeouts: a result, not a failure.
[ "$status" -le 3 ] || exit "$status"
