#!/usr/bin/env python3
"""Tabulate cargo-mutants results by physics module (docs/mutation.md).

Usage: scripts/mutants_summary.py [DIR ...]   (default: mutants.out)
Reads every <DIR>/**/mutants.out/outcomes.json; a mutant seen in several runs counts once,
by its best outcome (caught > timeout > missed > unviable), so a shard rerun after new tests
replaces the earlier verdict. Prints the per-module table and the surviving mutants.
"""

import json
import sys
from pathlib import Path

MODULES = [
    ("bond: fit", ["crates/engine/src/bond/fit.rs"]),
    ("bond: elliptic integrals", ["crates/engine/src/bond/elliptic.rs"]),
    ("bond: slab", ["crates/engine/src/bond/slab.rs"]),
    ("bond: stiffness, radii", ["crates/engine/src/bond/mod.rs"]),
    ("estimates: Voigt, Reuss", ["crates/engine/src/estimates.rs"]),
    ("estimates: Dvorkin-Nur", ["crates/engine/src/estimates/dvorkin_nur.rs"]),
    ("network: cementation", ["crates/engine/src/network/cementation.rs",
                              "crates/engine/src/network/cementation/", "crates/engine/src/network/mod.rs",
                              "crates/engine/src/network/reference.rs"]),
    ("network: saturation", ["crates/engine/src/network/saturation.rs"]),
    ("network: saturation union", ["crates/engine/src/network/saturation/"]),
    ("network: pruning", ["crates/engine/src/network/prune.rs"]),
    ("network: statistics", ["crates/engine/src/network/stats.rs"]),
    ("solver: tensor", ["crates/engine/src/solver/tensor.rs"]),
    ("material", ["crates/engine/src/material.rs"]),
    ("catalogue: validation", ["crates/engine/src/catalogue/mod.rs"]),
]

RANK = {"CaughtMutant": 3, "Timeout": 2, "MissedMutant": 1, "Unviable": 0}


def module_of(path):
    for name, prefixes in MODULES:
        if any(path == p or (p.endswith("/") and path.startswith(p)) for p in prefixes):
            return name
    return None


def main(dirs):
    best = {}
    for d in dirs:
        for f in sorted(Path(d).glob("**/mutants.out/outcomes.json")):
            for o in json.loads(f.read_text())["outcomes"]:
                m = o["scenario"]
                if not isinstance(m, dict) or "Mutant" not in m:
                    continue
                name = m["Mutant"]["name"]
                s = o["summary"]
                if name not in best or RANK[s] > RANK[best[name][1]]:
                    best[name] = (m["Mutant"]["file"], s)
    print("| module | caught | timeout | missed | viable | caught / viable | unviable |")
    print("|---|---|---|---|---|---|---|")
    missed = []
    for name, _ in MODULES:
        rows = [(n, s) for n, (f, s) in best.items() if module_of(f) == name]
        if not rows:
            continue
        c = sum(s == "CaughtMutant" for _, s in rows)
        t = sum(s == "Timeout" for _, s in rows)
        m = sum(s == "MissedMutant" for _, s in rows)
        u = sum(s == "Unviable" for _, s in rows)
        viable = c + t + m
        pct = f"{100.0 * (c + t) / viable:.1f} %" if viable else "—"
        print(f"| {name} | {c} | {t} | {m} | {viable} | {pct} | {u} |")
        missed += sorted(n for n, s in rows if s == "MissedMutant")
    print()
    print(f"{len(missed)} missed:")
    for n in missed:
        print(f"- {n}")


if __name__ == "__main__":
    main(sys.argv[1:] or ["mutants.out"])
