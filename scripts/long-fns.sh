#!/bin/sh
# List the functions longer than a limit (default 80 lines, signature to closing brace) in
# the sources, tests and benches of every crate, longest first: `scripts/long-fns.sh [LIMIT]`.
# Relies on rustfmt's layout (a function's closing brace alone on a line at the indentation
# of its `fn`).
limit=${1:-80}
cd "$(dirname "$0")/.." || exit 1
find src/ crates/*/src/ tests/ benches/ fuzz/ -name '*.rs' | sort | while read -r f; do
    awk -v file="$f" -v limit="$limit" '
        function indent(s) { match(s, /^ */); return RLENGTH }
        {
            if (depth_fn == "" && $0 ~ /^ *(pub(\([a-z]+\))? )?(const )?(unsafe )?(async )?fn [A-Za-z_0-9]+/) {
                name = $0; sub(/^ *(pub(\([a-z]+\))? )?(const )?(unsafe )?(async )?fn /, "", name)
                sub(/[^A-Za-z_0-9].*/, "", name)
                depth_fn = indent($0); start = NR
                if ($0 ~ /;$/ || $0 ~ /\}$/) { depth_fn = "" }
                next
            }
            if (depth_fn != "" && indent($0) == depth_fn && $0 ~ /^ *\}$/) {
                n = NR - start + 1
                if (n > limit) printf "%5d %s:%d %s\n", n, file, start, name
                depth_fn = ""
            }
        }' "$f"
done | sort -rn
