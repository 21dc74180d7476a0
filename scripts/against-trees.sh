# Sourced by scripts/bench-against.sh and scripts/bench-moves.sh: one detached git worktree
# per earlier commit, under $BENCH_AGAINST_DIR (default $CARGO_TARGET_DIR/against), made on
# first use and reused; each builds into its own target directory, so that an older
# Cargo.lock does not evict this checkout's builds.
#
# against_trees NAME COMMIT... sets the arrays labels (the short commit, then `head`),
# trees and targets (this checkout last, with $TARGET); NAME is the calling script's name
# for its error messages. Needs $ROOT and $TARGET.
against_trees() {
  local name=$1 dir=${BENCH_AGAINST_DIR:-$TARGET/against} c sha label tree
  shift
  labels=() trees=() targets=()
  for c in "$@"; do
    sha=$(git rev-parse --verify --quiet "$c^{commit}") \
      || { echo "error: $name: '$c' is not a commit of this repository" >&2; exit 2; }
    label=$(git rev-parse --short=7 "$sha")
    tree=$dir/$label
    [ -d "$tree" ] || { mkdir -p "$dir"; git worktree add --quiet --detach "$tree" "$sha"; }
    [ "$(git -C "$tree" rev-parse HEAD)" = "$sha" ] \
      || { echo "error: $name: $tree is not at $sha" >&2; exit 2; }
    labels+=("$label") trees+=("$tree") targets+=("$tree/target")
  done
  labels+=(head) trees+=("$ROOT") targets+=("$TARGET")
}
