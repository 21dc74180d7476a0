#!/usr/bin/env python3
"""Render docs/benchmarks.md from the raw outputs collected by scripts/benchmarks.sh.

Usage: scripts/benchmarks_render.py RAW_DIR CRITERION_DIR > docs/benchmarks.md

Every figure becomes one row: what, value, spread, the command that reproduces it.
Nothing is typed in by hand: a source that did not run is listed under "Not measured".
"""

import json
import os
import sys

import benchmarks_against
from benchmarks_tables import table_rows


def esc(s):
    return str(s).replace("|", "\\|").replace("\n", " ").strip()


def read(path):
    with open(path, encoding="utf-8") as f:
        return f.read()


def machine(raw):
    env = {}
    for line in read(os.path.join(raw, "machine.env")).splitlines():
        k, _, v = line.partition("=")
        env[k] = v
    return env


def fmt_time_ns(ns):
    for unit, scale in (("s", 1e9), ("ms", 1e6), ("µs", 1e3)):
        if ns >= scale:
            return f"{ns / scale:.3g} {unit}"
    return f"{ns:.3g} ns"


def cempack_bench(raw):
    path = os.path.join(raw, "cempack-bench.json")
    if not os.path.exists(path):
        return []
    cmd = read(os.path.join(raw, "cempack-bench.cmd")).strip()
    rows = []
    for r in json.loads(read(path)):
        what = f"moduli engine: {r['level']} (N = {r['n_grains']})"
        value = (f"{r['time_ms']:.1f} ms, {r['iterations']} it.; K {r['bulk_pa'] / 1e9:.4f} GPa, "
                 f"G {r['shear_pa'] / 1e9:.4f} GPa; error K {r['err_bulk']:.1e}, G {r['err_shear']:.1e}")
        rows.append((what, value, "1 run", cmd))
    return rows


def criterion(raw, crit_dir, qflag):
    start = os.path.join(raw, "criterion.start")
    if not os.path.isdir(crit_dir) or not os.path.exists(start):
        return []
    t0 = os.path.getmtime(start)
    rows = []
    for dirpath, _dirs, files in sorted(os.walk(crit_dir)):
        if os.path.basename(dirpath) != "new" or "estimates.json" not in files:
            continue
        est = os.path.join(dirpath, "estimates.json")
        if os.path.getmtime(est) < t0:
            continue  # left by an earlier run
        meta = json.loads(read(os.path.join(dirpath, "benchmark.json")))
        e = json.loads(read(est))["median"]
        ci = e["confidence_interval"]
        bench = bench_of(raw, meta["full_id"])
        rows.append((meta["full_id"], fmt_time_ns(e["point_estimate"]) + " (median)",
                     f"95 % CI {fmt_time_ns(ci['lower_bound'])}–{fmt_time_ns(ci['upper_bound'])}",
                     f"cargo bench --bench {bench}{qflag}"))
    return rows


def bench_of(raw, full_id):
    """Which criterion bench printed `full_id` (its name appears in that bench's output)."""
    for b in ("bond", "network"):
        p = os.path.join(raw, f"bench-{b}.txt")
        if os.path.exists(p) and full_id in read(p):
            return b
    return "bond network"


def criterion_printed(raw, crit_names, qflag):
    """Figures a criterion bench prints itself (`what: value` lines beside criterion's own
    report), e.g. the table model's error against the slab."""
    rows = []
    for b in crit_names:
        p = os.path.join(raw, f"bench-{b}.txt")
        if not os.path.exists(p):
            continue
        for line in read(p).splitlines():
            if not line or line[0].isspace() or line.startswith(("Benchmarking", "Found", "Warning")):
                continue
            what, sep, value = line.rpartition(": ")
            if sep and any(c.isdigit() for c in value):
                rows.append((f"{b}: {what}", value, "1 run", f"cargo bench --bench {b}{qflag}"))
    return rows


def printed_tables(raw, name, cmd):
    """Rows of the markdown tables a bench printed: first column what, second value, third
    spread, the others as notes (with their header names)."""
    path = os.path.join(raw, f"table-{name}.txt")
    if not os.path.exists(path):
        return []
    rows = []
    for header, cells in table_rows(read(path)):
        what = cells[0]
        value = cells[1] if len(cells) > 1 else ""
        h1 = header[1] if len(header) > 1 else ""
        unit = next((u for u in ("ms", "µs", "ns", "s") if h1.endswith(" " + u)), "")
        if unit and value and value[-1].isdigit():
            value += " " + unit
        if h1 and not unit and h1 not in ("p50", "value"):
            value = f"{h1}: {value}"
        spread = cells[2] if len(cells) > 2 else ""
        h2 = header[2] if len(header) > 2 else ""
        if spread and h2:
            spread = f"{h2.replace(' ms', '')}: {spread}" + (" ms" if h2.endswith(" ms") else "")
        extra = "; ".join(f"{h}: {c}" for h, c in zip(header[3:], cells[3:]) if c)
        if extra:
            what = f"{what} ({extra})"
        context = header[0] if header and header[0] not in ("measure", "what") else ""
        rows.append((f"{name}: {context + ' — ' if context else ''}{what}", value, spread, cmd))
    return rows


def solver_kernel(raw):
    """The SIMD kernel `cargo bench --bench solver` reports for this CPU, if it ran."""
    path = os.path.join(raw, "table-solver.txt")
    if not os.path.exists(path):
        return None
    for line in read(path).splitlines():
        if line.startswith("best kernel on this CPU:"):
            return line.split(":", 1)[1].strip()
    return None


def dem_vs_lammps(raw):
    path = os.path.join(raw, "dem-vs-lammps.json")
    if not os.path.exists(path):
        return []
    cmd = read(os.path.join(raw, "dem-vs-lammps.cmd")).strip()
    d = json.loads(read(path))
    rows = []
    for r in d["rows"]:
        th = r["threads"]
        for who, key in (("cempack", "cempack_us"), ("LAMMPS", "lammps_us")):
            v = r[key]
            rows.append((f"DEM step cost, {who}, {th} thread(s)/rank(s), {d['steps']} steps",
                         f"{sorted(v)[len(v) // 2]:.4f} µs per particle-step (median)",
                         f"{min(v):.4f}–{max(v):.4f} over {len(v)} runs", cmd))
        rows.append((f"DEM step cost ratio cempack / LAMMPS, {th} thread(s)", f"{r['ratio']:.3f}",
                     "ratio of medians", cmd))
    return rows


def suite_time(raw, name, cmd):
    path = os.path.join(raw, f"{name}.time")
    if not os.path.exists(path):
        return []
    fields = read(path).split()
    secs, rc = fields[0], fields[1]
    load = f"{fields[2]} at the start, {fields[3]} at the end" if len(fields) > 3 else f"{fields[2]} at the end"
    if len(fields) > 4:
        load += f"; source {fields[4]}"
    status = "passed" if rc == "0" else f"FAILED (exit {rc})"
    return [(f"`{cmd}` from a clean clone, empty target directory ({status})",
             f"{int(secs) // 60} min {int(secs) % 60} s wall", f"1 run; load {load}",
             f"scripts/benchmarks.sh --{name}")]


def main():
    raw, crit = sys.argv[1], sys.argv[2]
    m = machine(raw)
    quick = m.get("quick") == "1"
    qflag = " -- --quick" if quick else ""
    rows = []
    rows += cempack_bench(raw)
    rows += criterion_printed(raw, ("bond", "network"), qflag)
    rows += criterion(raw, crit, qflag)
    rows += printed_tables(raw, "solver", f"cargo bench --bench solver{qflag}")
    rows += printed_tables(raw, "tui", f"cargo bench --bench tui{qflag}")
    rows += printed_tables(raw, "petsc", "scripts/bench-solver-vs-petsc.py --markdown")
    for name, script in (("threads", "threads"), ("threads-worker", "threads"),
                         ("threads-sizes", "threads"), ("states", "states")):
        cmd_file = os.path.join(raw, f"table-{name}.cmd")
        rows += printed_tables(raw, name, read(cmd_file).strip()
                               if os.path.exists(cmd_file) else f"scripts/bench-{script}.sh")
    rows += printed_tables(raw, "python", "python/bench/solve_vs_cli.py --cli target/release/cempack")
    rows += dem_vs_lammps(raw)
    rows += suite_time(raw, "test-time", "cargo test")
    rows += suite_time(raw, "ci-time", ".ci/run")

    out = []
    out.append("# Benchmarks")
    out.append("")
    out.append("Generated by `scripts/benchmarks.sh"
               + (" --quick" if quick else "") + "`; do not edit by hand. "
               "Re-measure with the same command; each row's command reproduces that row alone.")
    out.append("")
    out.append("| machine | |")
    out.append("|---|---|")
    out.append(f"| date | {esc(m.get('date', '?'))} |")
    out.append(f"| CPU | {esc(m.get('cpu', '?'))} |")
    out.append(f"| cores | {esc(m.get('cores', '?'))} |")
    if m.get("simd"):
        out.append(f"| CPU vector extensions | {esc(m['simd'])} |")
    out.append(f"| load average (1, 5, 15 min) at the start | {esc(m.get('load', '?'))} |")
    out.append(f"| load average at the end | {esc(m.get('load_end', '?'))} |")
    if "host_loop" in m:
        out.append("| reference loop (10⁷ Python float additions; slower when the host's cores are"
                   f" shared), start / end | {esc(m.get('host_loop', '?'))} s / "
                   f"{esc(m.get('host_loop_end', '?'))} s |")
    out.append(f"| toolchain | {esc(m.get('rustc', '?'))} |")
    kernel = solver_kernel(raw)
    if kernel:
        out.append(f"| solver kernel chosen at run time | {esc(kernel)} |")
    out.append(f"| source | {esc(m.get('commit', '?'))} |")
    # Sources re-measured after the run (one line each: what, its command, the source and
    # the load then), written by hand-run commands into RAW/rerun.txt.
    rerun = os.path.join(raw, "rerun.txt")
    if os.path.exists(rerun):
        for line in read(rerun).splitlines():
            if line.strip():
                out.append(f"| re-measured after the run | {esc(line)} |")
    out.append(f"| mode | {'quick (short runs: fewer repetitions, no slab or size rows)' if quick else 'full'} |")
    out.append("")
    out.append("Times are wall-clock unless a row says otherwise. On a shared or loaded machine "
               "they are upper bounds of the unloaded cost; compare rows measured together.")
    out.append("")
    out.append("| what | value | spread | command |")
    out.append("|---|---|---|---|")
    for what, value, spread, cmd in rows:
        out.append(f"| {esc(what)} | {esc(value)} | {esc(spread)} | `{esc(cmd)}` |")
    # The PETSc comparison's own text: the problem solved and the options of each solver.
    petsc = os.path.join(raw, "table-petsc.txt")
    if os.path.exists(petsc):
        prose = [l for l in read(petsc).splitlines() if l.strip() and not l.startswith("|")]
        if prose:
            out.append("")
            out.append("## The moduli solver against PETSc and pyamg")
            out.append("")
            out.append("The problem and the options of the rows above marked `petsc:` "
                       "(`scripts/bench-solver-vs-petsc.py --markdown`):")
            out.append("")
            for l in prose:
                out.append(f"- {l}")
    out += benchmarks_against.section(raw, esc)
    notes = [n for n in read(os.path.join(raw, "notes.txt")).splitlines() if n.strip()]
    if not (os.path.exists(os.path.join(raw, "test-time.time"))):
        notes.append("`cargo test` wall time from a clean clone not measured in this run "
                     "(`scripts/benchmarks.sh --test-time`)")
    if not (os.path.exists(os.path.join(raw, "ci-time.time"))):
        notes.append("`.ci/run` wall time from a clean clone not measured in this run "
                     "(`scripts/benchmarks.sh --ci-time`)")
    if notes:
        out.append("")
        out.append("## Not measured in this run")
        out.append("")
        for n in notes:
            out.append(f"- {n}")
    print("\n".join(out))


if __name__ == "__main__":
    main()
