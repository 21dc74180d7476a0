#!/usr/bin/env python3
"""Side-by-side DEM step cost: cempack vs LAMMPS on the same dense 4000-bead pack.

Both engines start from the LAMMPS pack tests/data/lammps-direct-4000-seed12345.dump
(direct compression, mu = 0.3, 100 kPa), grains at rest, fixed periodic cell, and run the
same number of steps with the same contact law and parameters:

  Hertz normal force (E 70 GPa, nu 0.3), Mindlin tangential stiffness, Coulomb mu = 0.3,
  LAMMPS's Tsuji damping for e = 0.05 (normal) with the same coefficient in the tangential
  direction (x_gamma_t = 1) -- cempack: `dem-bench --restitution 0.05
  --tangential-damping 1`, i.e. zeta = 0.4425 -- dt = 1e-8 s, Verlet skin 0.1 d.

Differences that remain (the cost per step is not affected): LAMMPS's plain `mindlin` stores
the shear displacement (force = k_t a xi), cempack stores the elastic force and rescales it
only when the contact shrinks; LAMMPS caps the tangential force with the total normal force,
cempack with the elastic one.

The runs alternate (cempack, LAMMPS, cempack, ...) `--repeats` times for each thread count,
so both see the same machine load; the report gives the median and range of each and the
ratio of medians. LAMMPS's time is its "Loop time" (setup excluded), cempack's the timed loop.

Usage:  scripts/bench-dem-vs-lammps.py [--steps 2000] [--repeats 3] [--threads 1,2]
                                       [--json FILE]
It creates the LAMMPS venv (/work/venv-lammps, or $LAMMPS_VENV) with `pip install
'lammps[mpi]'` if missing, and builds cempack with `cargo build --release`.
"""

import argparse
import json
import os
import re
import statistics
import subprocess
import sys
import tempfile

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
DUMP = os.path.join(ROOT, "tests", "data", "lammps-direct-4000-seed12345.dump")
VENV = os.environ.get("LAMMPS_VENV", "/work/venv-lammps")

LAMMPS_IN = """\
units           si
atom_style      sphere
atom_modify     map array
boundary        p p p
newton          off
comm_modify     vel yes
read_data       {data}
pair_style      granular
pair_coeff      * * hertz/material 70.0e9 0.05 0.3 &
                tangential mindlin NULL 1.0 0.3 damping tsuji limit_damping
neighbor        1.0e-5 bin
neigh_modify    delay 0 every 1 check yes
timestep        1.0e-8
fix             integ all nve/sphere
thermo          {steps}
run             {warmup}
run             {steps}
"""


def ensure_venv():
    lmp = os.path.join(VENV, "bin", "lmp")
    if not os.path.exists(lmp):
        print(f"creating {VENV} (pip install 'lammps[mpi]')", file=sys.stderr)
        subprocess.run([sys.executable, "-m", "venv", VENV], check=True)
        subprocess.run([os.path.join(VENV, "bin", "pip"), "install", "-q", "lammps[mpi]"], check=True)
    return lmp


def write_data(dump, path):
    """LAMMPS data file (atom_style sphere: id type diameter density x y z) from the dump."""
    with open(dump) as f:
        lines = f.read().splitlines()
    n = int(lines[3])
    bounds = [tuple(map(float, lines[5 + k].split())) for k in range(3)]
    atoms = [l.split() for l in lines[9:9 + n]]
    with open(path, "w") as g:
        g.write("cempack bench: LAMMPS dump converted\n\n%d atoms\n1 atom types\n\n" % n)
        for (lo, hi), ax in zip(bounds, "xyz"):
            g.write(f"{lo!r} {hi!r} {ax}lo {ax}hi\n")
        g.write("\nAtoms # sphere\n\n")
        for a in atoms:
            g.write(f"{a[0]} 1 {2 * float(a[4])!r} 2500.0 {a[1]} {a[2]} {a[3]}\n")


def run_lammps(lmp, data, steps, warmup, ranks, workdir):
    inp = os.path.join(workdir, "bench.in")
    with open(inp, "w") as f:
        f.write(LAMMPS_IN.format(data=data, steps=steps, warmup=warmup))
    cmd = [lmp, "-in", inp, "-log", "none"]
    if ranks > 1:
        cmd = [os.path.join(VENV, "bin", "mpirun"), "-np", str(ranks)] + cmd
    env = dict(os.environ, OMP_NUM_THREADS="1")
    out = subprocess.run(cmd, cwd=workdir, capture_output=True, text=True, env=env)
    if out.returncode != 0:
        sys.exit(f"LAMMPS failed:\n{out.stdout[-2000:]}\n{out.stderr[-2000:]}")
    loops = re.findall(r"Loop time of ([0-9.eE+-]+) on (\d+) procs for (\d+) steps with (\d+) atoms",
                       out.stdout)
    t, procs, nsteps, natoms = loops[-1]
    assert int(nsteps) == steps and int(procs) == ranks
    return float(t) * 1e6 / (steps * int(natoms))


def run_cempack(exe, steps, warmup, threads):
    env = dict(os.environ, RAYON_NUM_THREADS=str(threads))
    out = subprocess.run([exe, "dem-bench", "--pack", DUMP, "--steps", str(steps), "--warmup",
                          str(warmup), "--restitution", "0.05", "--tangential-damping", "1",
                          "--json"], capture_output=True, text=True, env=env, check=True)
    r = json.loads(out.stdout)
    assert r["threads"] == threads
    return r["us_per_particle_step"], r


def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("--steps", type=int, default=2000)
    ap.add_argument("--warmup", type=int, default=100)
    ap.add_argument("--repeats", type=int, default=3)
    ap.add_argument("--threads", default="1,2")
    ap.add_argument("--exe", default=os.path.join(ROOT, "target", "release", "cempack"),
                    help="cempack binary (default: build target/release/cempack)")
    ap.add_argument("--no-build", action="store_true")
    ap.add_argument("--json", help="also write the results to this file")
    a = ap.parse_args()
    lmp = ensure_venv()
    if not a.no_build:
        subprocess.run(["cargo", "build", "--release", "--quiet"], cwd=ROOT, check=True)
    load = os.getloadavg()
    rows = []
    with tempfile.TemporaryDirectory() as wd:
        data = os.path.join(wd, "pack.data")
        write_data(DUMP, data)
        for th in [int(x) for x in a.threads.split(",")]:
            c, l, info = [], [], None
            for _ in range(a.repeats):
                us, info = run_cempack(a.exe, a.steps, a.warmup, th)
                c.append(us)
                l.append(run_lammps(lmp, data, a.steps, a.warmup, th, wd))
            rows.append({
                "threads": th, "cempack_us": c, "lammps_us": l,
                "cempack_median": statistics.median(c), "lammps_median": statistics.median(l),
                "ratio": statistics.median(c) / statistics.median(l),
                "contacts": info["contacts"], "pairs": info["pairs"],
            })
    load_after = os.getloadavg()
    print(f"DEM step cost, 4000 grains, {a.steps} steps, {a.repeats} alternating repeats; "
          f"load average {load[0]:.1f} before, {load_after[0]:.1f} after (2 cores)")
    print("threads/ranks | cempack µs/particle-step median [min-max] | LAMMPS | ratio cempack/LAMMPS")
    for r in rows:
        print(f"{r['threads']:>13} | {r['cempack_median']:.4f} [{min(r['cempack_us']):.4f}-"
              f"{max(r['cempack_us']):.4f}] | {r['lammps_median']:.4f} [{min(r['lammps_us']):.4f}-"
              f"{max(r['lammps_us']):.4f}] | {r['ratio']:.3f}")
    if a.json:
        with open(a.json, "w") as f:
            json.dump({"steps": a.steps, "load": [load[0], load_after[0]], "rows": rows}, f, indent=1)


if __name__ == "__main__":
    main()
