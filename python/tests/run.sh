#!/usr/bin/env bash
# The Python package's tests, from the repository's own files: the wheel built by
# `pip install ./python` into a fresh virtual environment (the engine in release), the
# README's install check from an empty directory, what the tests need
# (python/tests/requirements.txt), pytest against the command-line binary, and the example
# notebook executed (examples/python/cemented-sand.ipynb).
#
#   python/tests/run.sh [--venv DIR] [--cli PATH]
#
#   --venv DIR   the virtual environment to create or reuse (default: a temporary one,
#                removed afterwards)
#   --cli PATH   the cempack binary the results are compared with (default: `cargo build`,
#                then target/debug/cempack)
set -euo pipefail
cd "$(dirname "$0")/../.."

venv="" cli=""
while [ $# -gt 0 ]; do
  case $1 in
    --venv) venv=$2; shift 2 ;;
    --cli) cli=$2; shift 2 ;;
    *) echo "python/tests/run.sh: unknown argument $1 (use --venv DIR, --cli PATH)" >&2; exit 2 ;;
  esac
done

tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
[ -n "$venv" ] || venv=$tmp/venv
if [ -z "$cli" ]; then
  cargo build --quiet --bin cempack
  cli=${CARGO_TARGET_DIR:-target}/debug/cempack
fi
cli=$(realpath "$cli")

echo "== Python package: pip install ./python into $venv"
[ -x "$venv/bin/python" ] || python3 -m venv "$venv"
py=$venv/bin/python
"$py" -m pip install --quiet --upgrade pip
"$py" -m pip install --quiet ./python
mkdir "$tmp/empty"
(
  cd "$tmp/empty"
  "$py" -c "import cempack; print(cempack.solve(cempack.Scenario()).bulk_pa)" > python.txt
  grep -Eq '^[0-9.e+]+$' python.txt || { cat python.txt; exit 1; }
)
"$py" -m pip install --quiet -r python/tests/requirements.txt
echo "== Python package: pytest (against $cli)"
CEMPACK_BIN=$cli "$py" -m pytest python/tests -q
echo "== Python package: the example notebook"
"$py" python/tests/run_notebook.py examples/python/cemented-sand.ipynb
