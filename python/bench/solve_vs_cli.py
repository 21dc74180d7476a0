"""cempack.solve from Python beside `cempack solve --json` on the same scenario: the cost
of the binding (the report converted to Python objects) against that of a process (start,
pack loaded, JSON printed and parsed). Runs alternate, one of each per repetition, so both
see the same load; prints medians with their range and the ratio, as a markdown table.

Usage: python python/bench/solve_vs_cli.py --cli target/release/cempack [--repeats 7]
The package must be installed in this interpreter (`pip install ./python`, release build).
"""

import argparse
import json
import statistics
import subprocess
import sys
import time

import cempack

CASES = [
    ("embedded pack, bridging α = 0.2, h0 = 0.01 d", {}, []),
    ("state 4 sample 0, coating Δ = 0.02 R", {"state": 4, "delta": 0.02},
     ["--state", "4", "--delta", "0.02"]),
]


def timed(f):
    t0 = time.perf_counter()
    out = f()
    return time.perf_counter() - t0, out


def main() -> int:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--cli", required=True, help="the cempack binary (a release build)")
    ap.add_argument("--repeats", type=int, default=7)
    a = ap.parse_args()
    print("| what | p50 ms | min–max ms | runs |")
    print("|---|---|---|---|")
    ratios = []
    for name, kw, flags in CASES:
        s = cempack.Scenario(**kw)
        cempack.solve(s)  # the first call loads and decompresses the shipped pack
        py, cli = [], []
        for _ in range(a.repeats):
            t, r = timed(lambda: cempack.solve(s))
            py.append(t * 1e3)
            t, p = timed(lambda: subprocess.run([a.cli, "solve", "--json", *flags],
                                                capture_output=True, text=True, check=True))
            cli.append(t * 1e3)
            want = json.loads(p.stdout)
            if abs(r.bulk_pa - want["bulk_pa"]) > 1e-12 * abs(want["bulk_pa"]):
                print(f"error: {name}: K differs: {r.bulk_pa} vs {want['bulk_pa']}", file=sys.stderr)
                return 1
        for who, v in (("cempack.solve (Python)", py), ("cempack solve --json (process)", cli)):
            print(f"| {name} — {who} | {statistics.median(v):.1f} | "
                  f"{min(v):.1f}–{max(v):.1f} | {len(v)} |")
        ratios.append((name, statistics.median(py) / statistics.median(cli), len(py)))
    print()
    print("| what | value | spread | runs |")
    print("|---|---|---|---|")
    for name, ratio, n in ratios:
        print(f"| {name} — time ratio Python / process | {ratio:.3f} | ratio of medians | {n} |")
    return 0


if __name__ == "__main__":
    sys.exit(main())
