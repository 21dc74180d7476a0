#!/usr/bin/env python3
"""The moduli solve of cempack side by side with PETSc CG + GAMG and pyamg SA + CG.

`cempack solve --export-matrix DIR` writes the stiffness matrix K, the 6 right-hand sides and
the rigid-body near-nullspace of a scenario; this script solves that system with

- PETSc: CG + GAMG (smoothed aggregation, the 6 rigid-body modes as near-nullspace, block
  size 6, the 3 translations as the null space; options printed), one set-up, 6 solves;
- pyamg: smoothed aggregation on 6×6 blocks with the rigid-body modes as B, CG accelerated;
- cempack: `cempack solve --json` on the same scenario (its solver time: set-up and the 6
  strains solved together, from the network's bond list), on the default thread count (no
  `--threads`: the machine's cores) and on one (`--threads 1`);

all to the relative residual ||b - K x|| / ||b|| ≤ 1e-8 per strain, repeats alternating
between the three, and prints the median times, their ratio to cempack and the iterations,
with K and G from each solution (they must agree). `--markdown` prints the table for
docs/benchmarks.md. PETSc and pyamg run on one process with one thread, as a PETSc user
on this machine would run them without MPI; ratios are to cempack on the default threads, and the
last lines give cempack's time over PETSc's for both thread counts.

    scripts/install-bench-deps.sh                       # once: Debian's petsc4py, pyamg
    /usr/bin/python3 scripts/bench-solver-vs-petsc.py   # default scenario, 5 repeats
    /usr/bin/python3 scripts/bench-solver-vs-petsc.py --repeats 3 --markdown \\
        -- --state 6 --h0 0 --c0 0                      # arguments after -- go to cempack solve

Without petsc4py and pyamg it says so and exits 0 (scripts/benchmarks.sh calls it).
"""

import argparse
import glob
import json
import os
import shutil
import statistics
import subprocess
import sys
import tempfile
import time

for var in ("OMP_NUM_THREADS", "OPENBLAS_NUM_THREADS", "MKL_NUM_THREADS"):
    os.environ.setdefault(var, "1")
# Debian installs petsc4py under /usr/lib/petscdir only.
sys.path += glob.glob("/usr/lib/petscdir/*/*/lib/python3/dist-packages")

TOL = 1e-8

PETSC_OPTIONS = {
    "ksp_type": "cg",
    "ksp_norm_type": "unpreconditioned",
    "ksp_rtol": str(TOL),
    "ksp_max_it": "2000",
    "pc_type": "gamg",
    "pc_gamg_type": "agg",
    "pc_gamg_agg_nsmooths": "1",
    "pc_gamg_threshold": "0.01",
    "mg_levels_ksp_type": "chebyshev",
    "mg_levels_pc_type": "jacobi",
    "mg_coarse_pc_type": "svd",
}


def missing_modules():
    out = []
    try:
        import numpy  # noqa: F401
        import scipy  # noqa: F401
    except ImportError:
        return ["numpy/scipy"]
    try:
        import petsc4py

        petsc4py.init([])
        from petsc4py import PETSc  # noqa: F401
    except Exception as e:  # ImportError, or a numpy ABI mismatch
        out.append(f"petsc4py ({type(e).__name__}: {e})".splitlines()[0])
    try:
        import pyamg  # noqa: F401
    except Exception as e:
        out.append(f"pyamg ({type(e).__name__}: {e})".splitlines()[0])
    return out


def find_cempack(given):
    if given:
        return given
    cands = []
    if os.environ.get("CARGO_TARGET_DIR"):
        cands.append(os.path.join(os.environ["CARGO_TARGET_DIR"], "release", "cempack"))
    here = os.path.dirname(os.path.abspath(__file__))
    cands.append(os.path.join(here, "..", "target", "release", "cempack"))
    for c in cands:
        if os.path.isfile(c) and os.access(c, os.X_OK):
            return c
    return shutil.which("cempack")


def load_problem(d):
    import numpy as np
    import scipy.io
    import scipy.sparse as sp

    meta = json.load(open(os.path.join(d, "meta.json")))
    f = meta["files"]
    k = sp.csr_matrix(scipy.io.mmread(os.path.join(d, f["matrix"])))
    b = np.asarray(scipy.io.mmread(os.path.join(d, f["rhs"])))
    rbm = np.asarray(scipy.io.mmread(os.path.join(d, f["near_nullspace"])))
    return meta, k, b, rbm


def moduli(meta, b, x):
    """K, G in Pa from the solutions x (columns) by meta.json's formula."""
    import numpy as np

    c = np.array(meta["affine_tensor"]) - (b.T @ x) / meta["volume_r3"]
    c = 0.5 * (c + c.T)
    d, o, s = np.trace(c[:3, :3]), c[0, 1] + c[0, 2] + c[1, 2], np.trace(c[3:, 3:])
    e = meta["units"]["e_tilde_pa"]
    return e * (d + 2 * o) / 9, e * (d - o + 3 * s) / 15


def rel_residual(k, b, x):
    import numpy as np

    return max(np.linalg.norm(b[:, m] - k @ x[:, m]) / np.linalg.norm(b[:, m]) for m in range(6))


def run_petsc(meta, k, b, rbm):
    import numpy as np
    from petsc4py import PETSc

    opts = PETSc.Options()
    for key, v in PETSC_OPTIONS.items():
        opts[key] = v
    n = k.shape[0]
    t0 = time.perf_counter()
    a = PETSc.Mat().createAIJ(size=(n, n), bsize=6, csr=(k.indptr, k.indices, k.data))
    a.assemble()
    # Near-nullspace: the 6 rigid-body modes, orthonormalised (PETSc requires it).
    q, _ = np.linalg.qr(rbm)
    near = PETSc.NullSpace().create(vectors=[PETSc.Vec().createWithArray(q[:, i].copy()) for i in range(6)])
    a.setNearNullSpace(near)
    # Null space: the 3 translations (exact; the cell is periodic).
    qt, _ = np.linalg.qr(rbm[:, :3])
    null = PETSc.NullSpace().create(vectors=[PETSc.Vec().createWithArray(qt[:, i].copy()) for i in range(3)])
    a.setNullSpace(null)
    ksp = PETSc.KSP().create()
    ksp.setOperators(a)
    ksp.setFromOptions()
    ksp.setUp()
    t_setup = time.perf_counter() - t0
    x = np.zeros_like(b)
    its = []
    xv, bv = a.createVecRight(), a.createVecLeft()
    for m in range(6):
        bv.setArray(b[:, m].copy())
        null.remove(bv)
        xv.set(0.0)
        ksp.solve(bv, xv)
        if ksp.getConvergedReason() <= 0:
            raise RuntimeError(f"PETSc did not converge on strain {m}: reason {ksp.getConvergedReason()}")
        its.append(ksp.getIterationNumber())
        x[:, m] = xv.getArray()
    t = time.perf_counter() - t0
    ksp.destroy()
    a.destroy()
    return {"time_s": t, "setup_s": t_setup, "iterations": its, "x": x}


def run_pyamg(meta, k, b, rbm):
    import numpy as np
    import pyamg

    t0 = time.perf_counter()
    ml = pyamg.smoothed_aggregation_solver(k.tobsr(blocksize=(6, 6)), B=rbm, symmetry="hermitian",
                                           strength=("symmetric", {"theta": 0.0}), max_coarse=300)
    t_setup = time.perf_counter() - t0
    x = np.zeros_like(b)
    its = []
    for m in range(6):
        res = []
        bn = np.linalg.norm(b[:, m])
        # pyamg's tol is on the residual norm relative to ||b||.
        x[:, m] = ml.solve(b[:, m], tol=TOL, accel="cg", maxiter=2000, residuals=res)
        if np.linalg.norm(b[:, m] - k @ x[:, m]) > 10 * TOL * bn:
            raise RuntimeError(f"pyamg did not converge on strain {m}")
        its.append(len(res) - 1)
    return {"time_s": time.perf_counter() - t0, "setup_s": t_setup, "iterations": its, "x": x}


def run_cempack(exe, args, threads):
    """One fresh `cempack solve --json`, on `threads` threads (None: the default)."""
    flag = [] if threads is None else ["--threads", str(threads)]
    t0 = time.perf_counter()
    out = subprocess.run([exe, "solve", "--json", "--no-uncemented", *flag, *args],
                         check=True,
                         capture_output=True, text=True).stdout
    wall = time.perf_counter() - t0
    r = json.loads(out)
    s = r["solver"]
    v = r.get("values", r)  # the report's values are flattened into its top level
    return {"time_s": s["time_ms"] * 1e-3, "wall_s": wall, "iterations": [s["iterations"]],
            "method": s["method"], "rel_residual": s["rel_residual"],
            "bulk_pa": v["bulk_pa"], "shear_pa": v["shear_pa"]}


def main():
    p = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    p.add_argument("--repeats", type=int, default=5)
    p.add_argument("--cempack", help="cempack binary (default: $CARGO_TARGET_DIR/release, target/release, PATH)")
    p.add_argument("--markdown", action="store_true", help="print the table for docs/benchmarks.md")
    p.add_argument("--keep", help="export into this directory and keep it")
    p.add_argument("--check-deps", action="store_true",
                   help="exit 0 when PETSc and pyamg import with this interpreter, 1 otherwise")
    p.add_argument("solve_args", nargs="*", help="arguments of cempack solve (after --)")
    a = p.parse_args()
    missing = missing_modules()
    if a.check_deps:
        print("missing: " + "; ".join(missing) if missing else "PETSc and pyamg found")
        return 1 if missing else 0
    if "numpy/scipy" in missing or len(missing) == 2:
        print("bench-solver-vs-petsc: skipped, not installed: " + "; ".join(missing)
              + " (scripts/install-bench-deps.sh installs them; run with /usr/bin/python3)")
        return 0
    exe = find_cempack(a.cempack)
    if not exe:
        print("bench-solver-vs-petsc: no cempack binary (cargo build --release, or --cempack PATH)",
              file=sys.stderr)
        return 2
    d = a.keep or tempfile.mkdtemp(prefix="cempack-export-")
    subprocess.run([exe, "solve", "--no-uncemented", "--export-matrix", d, *a.solve_args], check=True,
                   capture_output=True)
    meta, k, b, rbm = load_problem(d)
    runners = {"cempack": lambda: run_cempack(exe, a.solve_args, None),
               "cempack-1": lambda: run_cempack(exe, a.solve_args, 1)}
    if not any(m.startswith("petsc4py") for m in missing):
        runners["petsc"] = lambda: run_petsc(meta, k, b, rbm)
    if not any(m.startswith("pyamg") for m in missing):
        runners["pyamg"] = lambda: run_pyamg(meta, k, b, rbm)
    results = {name: [] for name in runners}
    for _ in range(a.repeats):
        for name, run in runners.items():
            results[name].append(run())
    if not a.keep:
        shutil.rmtree(d, ignore_errors=True)
    report(a, meta, k, b, results, missing)
    return 0


def summary(meta, k, b, name, rs):
    last = rs[-1]
    if name.startswith("cempack"):
        kg, res = (last["bulk_pa"], last["shear_pa"]), last["rel_residual"]
    else:
        kg, res = moduli(meta, b, last["x"]), rel_residual(k, b, last["x"])
    return {
        "time": statistics.median(r["time_s"] for r in rs),
        "times": [r["time_s"] for r in rs],
        "setup": statistics.median(r.get("setup_s", float("nan")) for r in rs),
        "iterations": last["iterations"],
        "kg": kg,
        "res": res,
    }


LABELS = {
    "cempack": "cempack `solve` (6 strains together; solver time), default threads ({cores} cores)",
    "cempack-1": "cempack `solve --threads 1`",
    "petsc": "PETSc {v} CG + GAMG (options below)",
    "pyamg": "pyamg {v} smoothed aggregation + CG, rigid-body B, 6×6 blocks",
}


def label(name):
    v = ""
    if name == "petsc":
        from petsc4py import PETSc

        v = "%d.%d.%d" % PETSc.Sys.getVersion()
    elif name == "pyamg":
        import pyamg

        v = pyamg.__version__
    return LABELS[name].format(v=v, cores=os.cpu_count())


def report(a, meta, k, b, results, missing):
    s = {n: summary(meta, k, b, n, rs) for n, rs in results.items()}
    ref = s["cempack"]["time"]
    load = os.getloadavg()[0]
    sc = meta["scenario"]
    head = (f"{meta['n_grains']} grains, {meta['n_bonds']} bonds, {meta['n_dofs']} unknowns, "
            f"{meta['nnz_lower']} entries (lower triangle); source {sc['source']}, sample "
            f"{sc['sample']}, {sc['morphology']}, model {sc['model']}, c0 {sc['c0']}; "
            f"relative residual {TOL:g}; {a.repeats} alternating repeats, medians; "
            f"load average {load:.2f} at the end; cempack on the default threads and on 1, PETSc and pyamg "
            f"on one process with one thread")
    if a.markdown:
        print(head + "\n")
        print("| solver | set-up + solve (s) | set-up (s) | time / cempack | iterations | K (GPa) | G (GPa) | rel. residual |")
        print("|---|---|---|---|---|---|---|---|")
    else:
        print(head)
    for n, v in s.items():
        its = "/".join(str(i) for i in v["iterations"])
        setup = "—" if v["setup"] != v["setup"] else f"{v['setup']:.3f}"
        row = (label(n), f"{v['time']:.3f}", setup, f"{v['time'] / ref:.2f}", its,
               f"{v['kg'][0] * 1e-9:.6f}", f"{v['kg'][1] * 1e-9:.6f}", f"{v['res']:.1e}")
        if a.markdown:
            print("| " + " | ".join(row) + " |")
        else:
            print(f"{row[0]}: {row[1]} s (set-up {row[2]} s), ×{row[3]} cempack, iterations {row[4]}, "
                  f"K {row[5]} GPa, G {row[6]} GPa, residual {row[7]}; times "
                  + ", ".join(f"{t:.3f}" for t in v["times"]))
    if "petsc" in s:
        for n, t in (("cempack", "default threads"), ("cempack-1", "1 thread")):
            print(("\n" if a.markdown else "") + f"cempack ({t}) / PETSc time: "
                  f"{s[n]['time'] / s['petsc']['time']:.3f}")
        opts = " ".join(f"-{key} {v}" for key, v in PETSC_OPTIONS.items())
        print(("\n" if a.markdown else "") + f"PETSc options: {opts}; block size 6, "
              "near-nullspace = the 6 rigid-body modes (orthonormalised), null space = the 3 translations")
    for m in missing:
        print(f"not run: {m}")


if __name__ == "__main__":
    sys.exit(main())
