"""Shared helpers: the command-line binary the Python results are compared with.

The binary is $CEMPACK_BIN, else the newer of target/release/cempack and
target/debug/cempack of this checkout (`cargo build` makes the latter); a test that needs
it fails without it.
"""

import json
import os
import subprocess
from pathlib import Path

import pytest

ROOT = Path(__file__).resolve().parents[2]


def cli_path() -> str:
    env = os.environ.get("CEMPACK_BIN")
    if env:
        return env
    built = [p for p in (ROOT / "target" / d / "cempack" for d in ("release", "debug")) if p.exists()]
    if not built:
        pytest.fail("no cempack binary: set CEMPACK_BIN or run `cargo build` at the top")
    return str(max(built, key=lambda p: p.stat().st_mtime))


def run_cli(*args: str, check: bool = True) -> subprocess.CompletedProcess:
    """Run the command line; with `check`, a non-zero exit fails the test."""
    p = subprocess.run([cli_path(), *args], capture_output=True, text=True, timeout=600)
    if check and p.returncode != 0:
        pytest.fail(f"cempack {' '.join(args)} exited {p.returncode}: {p.stderr}")
    return p


def without_provenance(v):
    """The command line's output without its `provenance` (how it was run: program, commit,
    command line, packs read); a Python report holds the results only. Outputs that are
    not objects (lists) carry none."""
    if isinstance(v, dict):
        v.pop("provenance", None)
    return v


def cli_json(*args: str):
    return without_provenance(json.loads(run_cli(*args).stdout))


def rel(a: float, b: float) -> float:
    """Relative difference of a and b (0 when both are 0)."""
    scale = max(abs(a), abs(b))
    return 0.0 if scale == 0 else abs(a - b) / scale
