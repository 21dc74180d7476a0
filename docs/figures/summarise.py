#!/usr/bin/env python3
"""Summarise docs/figures/grid.csv (written by `cempack figures`) into the numbers that
REPRODUCTION.md compares with the paper's text. Standard library only.

    python3 docs/figures/summarise.py docs/figures/grid.csv
    python3 docs/figures/summarise.py --run docs/figures/grid.csv   # refresh runs.json

grid.csv has one row per pack, sample, cementation series and α or Δ/R. Every number printed
is a min / max over grid points of a mean over samples (± the standard deviation over the
samples), or a fit over all rows; nothing is typed in by hand. Moduli in GPa. The last
part, the verdict table of REPRODUCTION.md, is printed by verdicts.py beside this file;
`--run` runs the few solves it needs beyond the grid and stores them in runs.json.
"""
import csv
import json
import math
import os
import subprocess
import sys
from collections import defaultdict

CEMPACK = os.environ.get("CEMPACK", "target/release/cempack")


def data_lines(f):
    """The lines of a CSV file after its provenance block (leading `# key: value` lines)."""
    lines = iter(f)
    for line in lines:
        if not line.startswith("#"):
            yield line
            break
    yield from lines


def load(path):
    with open(path, newline="") as f:
        r = csv.reader(data_lines(f))
        head = [h.split(" [")[0] for h in next(r)]
        rows = []
        for line in r:
            d = {}
            for k, v in zip(head, line):
                if v == "":
                    d[k] = None
                    continue
                try:
                    d[k] = float(v)
                except ValueError:
                    d[k] = v
            # A grid written before the rigid-punch keys had their own name carries them as
            # the (deprecated) bulk_rigid_pa, shear_rigid_pa.
            for pre in ("", "slab."):
                for m in ("bulk", "shear"):
                    old, new = pre + m + "_rigid_pa", pre + m + "_rigid_punch_pa"
                    if d.get(new) is None and d.get(old) is not None:
                        d[new] = d[old]
            rows.append(d)
    return rows


def num(r, k):
    v = r.get(k)
    return v if isinstance(v, float) and math.isfinite(v) else None


def ratio(r, a, b):
    x, y = num(r, a), num(r, b)
    return x / y if x is not None and y else None


def mean_std(v):
    n = len(v)
    m = sum(v) / n
    sd = math.sqrt(sum((x - m) ** 2 for x in v) / (n - 1)) if n > 1 else 0.0
    return m, sd


def groups(rows, f):
    """f over the samples of each grid point (pack, series, value): [(mean, std, n, row)]."""
    g = defaultdict(list)
    for r in rows:
        x = f(r)
        if x is not None:
            g[(r["pack"], r["series"], r["value"])].append((x, r))
    out = []
    for v in g.values():
        m, sd = mean_std([x for x, _ in v])
        out.append((m, sd, len(v), v[0][1]))
    return out


def where(r):
    return "%s, %s, %s = %g, z* %.2f" % (
        r["pack"], r["series"], "Δ/R" if r["series"] == "coating" else "α", r["value"],
        r.get("z_star") or float("nan"))


def show(title, rows, f, fmt="%.3f"):
    """min and max over the grid points of the sample mean of f, with the sample std."""
    v = groups(rows, f)
    if not v:
        print("| %s | — | — | — |" % title)
        return
    lo = min(v, key=lambda t: t[0])
    hi = max(v, key=lambda t: t[0])

    def cell(t):
        sd = (" ± " + fmt % t[1]) if t[2] > 1 else ""
        return "%s%s (n = %d; %s)" % (fmt % t[0], sd, t[2], where(t[3]))

    print("| %s | %d | %s | %s |" % (title, len(v), cell(lo), cell(hi)))


def side_by_side(title, rows, f_fit, f_slab, fmt="%.3f"):
    """Fit against slab bonds at the same grid points (sample means): the min–max of each
    and the smallest / largest relative difference slab/fit − 1, with where it is."""
    fit = {(t[3]["series"], t[3]["value"]): t for t in groups(rows, f_fit)}
    slab = {(t[3]["series"], t[3]["value"]): t for t in groups(rows, f_slab)}
    both = [k for k in fit if k in slab and fit[k][0]]
    if not both:
        print("| %s | — | — | — | — |" % title)
        return
    rng = lambda d: "%s–%s" % (fmt % min(d[k][0] for k in both), fmt % max(d[k][0] for k in both))
    d = sorted((slab[k][0] / fit[k][0] - 1, k) for k in both)

    def at(t):
        return "%+.1f %% (%s, %s = %g)" % (
            100 * t[0], t[1][0], "Δ/R" if t[1][0] == "coating" else "α", t[1][1])

    print("| %s | %d | %s | %s | %s … %s |" % (title, len(both), rng(fit), rng(slab),
                                                at(d[0]), at(d[-1])))


def fig18_table(rows):
    """Fig. 18: DN (scheme 2) with C = z_min (contact z* of the uncemented pack, z_c/(1 − x0)
    at the smallest Δ) and C = z_max (z* at the largest Δ) over our moduli, per Δ, states 3
    and 4. DN is linear in C, so K_DN(C) = bulk_dn_zc_pa · C / z_c. Means over samples; with
    slab bonds too where the grid has them. Reading (i) is DN fed a₀ of the actual Δ (S₀, the
    grid's keys); reading (ii) DN fed the measured S, inverted through eqs. (B.6) and (15)
    (`cempack dn --eq15` at each sample's porosity and S). Returns reading (ii) per point:
    {(pack, Δ): (K_DN/K, G_DN/G at C = 1, mean a)}, for verdicts.py."""
    second_reading = {}
    print()
    print("Fig. 18, DN over ours (K_DN/K with z_min and z_max, G_DN/G with z_min; (i) DN at a₀ "
          "of Δ, (ii) DN at a of the measured S; 'slab' = (i) with slab bonds):")
    print()
    print("| pack | Δ/R | S | (i) K_DN(z_min)/K | (i) K_DN(z_max)/K | (i) G_DN(z_min)/G | "
          "(ii) K z_min, K z_max, G z_min | slab: K z_min, K z_max, G z_min |")
    print("|---|---|---|---|---|---|---|---|")
    for p in ("state 4", "state 3"):
        pc = sorted((r for r in rows if r["pack"] == p and r["series"] == "coating"),
                    key=lambda r: r["value"])
        if not pc:
            continue
        vals = sorted({r["value"] for r in pc})
        at = lambda v: [r for r in pc if r["value"] == v]
        zmin = mean_std([num(r, "z_c") / (1 - num(r, "x0")) for r in at(vals[0])])[0]
        zmax = mean_std([num(r, "z_star") for r in at(vals[-1])])[0]
        for v in vals:
            rs = at(v)

            def m(f):
                x = [f(r) for r in rs]
                return mean_std(x)[0] if all(y is not None for y in x) else None

            def dn(pre, key, model_key, z):
                return m(lambda r: num(r, pre + key) * z / num(r, pre + "z_c") / num(r, pre + model_key)
                         if num(r, pre + model_key) else None)

            fit = (dn("", "bulk_dn_zc_pa", "bulk_pa", zmin), dn("", "bulk_dn_zc_pa", "bulk_pa", zmax),
                   dn("", "shear_dn_zc_pa", "shear_pa", zmin))
            ii = []
            for r in rs:
                try:
                    o = json.loads(subprocess.run(
                        [CEMPACK, "dn", "--porosity", repr(1 - r["phi"]), "--coordination", "1",
                         "--saturation", repr(r["saturation"]), "--scheme", "2", "--eq15",
                         "--json"], capture_output=True, text=True, check=True).stdout)
                except (OSError, subprocess.CalledProcessError, ValueError) as e:
                    print("Fig. 18 reading (ii) skipped (%s: %s)" % (CEMPACK, e))
                    return second_reading
                ii.append((o["bulk_pa"] / num(r, "bulk_pa"), o["shear_pa"] / num(r, "shear_pa"),
                           o["alpha"]))
            k_ii = mean_std([x[0] for x in ii])[0]
            g_ii = mean_std([x[1] for x in ii])[0]
            second_reading[(p, v)] = (k_ii, g_ii, mean_std([x[2] for x in ii])[0])
            second = "%.3f, %.3f, %.3f" % (k_ii * zmin, k_ii * zmax, g_ii * zmin)
            slab = "—"
            if num(rs[0], "slab.bulk_pa") is not None:
                slab = ", ".join("%.3f" % x for x in (
                    dn("slab.", "bulk_dn_zc_pa", "bulk_pa", zmin),
                    dn("slab.", "bulk_dn_zc_pa", "bulk_pa", zmax),
                    dn("slab.", "shear_dn_zc_pa", "shear_pa", zmin)))
            print("| %s (z_min %.2f, z_max %.2f, n = %d) | %g | %.3f | %.3f | %.3f | %.3f | %s | %s |"
                  % (p, zmin, zmax, len(rs), v, m(lambda r: num(r, "saturation")), *fit, second,
                     slab))
    return second_reading


def interp(pts, x):
    """Linear interpolation of sorted (x, y) points at x (None outside their range)."""
    for (x0, y0), (x1, y1) in zip(pts, pts[1:]):
        if x0 <= x <= x1 and x1 > x0:
            return y0 + (y1 - y0) * (x - x0) / (x1 - x0)
    return None


def fig10_table(directory, rows):
    """Fig. 10 (state 4, fit bonds): K at the coating's largest S and at S = 0.05 on every
    series (interpolated in S along the series; sample means as plotted), and K, S at the
    bridging series' largest α."""
    f10 = [t for t in fig_csv(directory, "fig10") if t[0] == "(a) bulk"]
    if not f10:
        return
    series = {}
    for _, sr, x, y, e in f10:
        series.setdefault(sr, []).append((x, y, e))
    coat = sorted(series.get("coating", []))
    if not coat:
        return
    s_top = coat[-1][0]
    print()
    print("Fig. 10, K (GPa) of the fit series: at the coating's largest S = %.3f, at S = 0.05, "
          "and the last point (α 0.6):" % s_top)
    for sr in sorted(k for k in series if not k.endswith("slab")):
        pts = sorted((x, y) for x, y, _ in series[sr])
        last = max(series[sr])
        a, b = interp(pts, s_top), interp(pts, 0.05)
        print("  %s: %s at S %.3f, %s at S 0.05; last S %.3f K %.2f ± %.2f" % (
            sr, "%.2f" % a if a is not None else "—", s_top,
            "%.2f" % b if b is not None else "—", last[0], last[1], last[2]))
    p4 = [r for r in rows if r["pack"] == "state 4" and r["series"] == "bridging h0/d=0.1"
          and r["value"] == 0.6]
    if p4:
        k = mean_std([num(r, "bulk_pa") for r in p4])[0]
        k0 = mean_std([num(r, "bulk_uncemented_pa") for r in p4])[0]
        print("  state 4, α 0.6, h0 0.1 d: K %.2f GPa, K0 %.3f GPa (n = %d): K/K0 = 50 needs "
              "K0 < %.3f GPa, %.0f %% below ours" % (k * 1e-9, k0 * 1e-9, len(p4), k / 50 * 1e-9,
                                                     100 * (1 - k / 50 / k0)))


def fig11_table(rows):
    """Fig. 11: the sample means of K and G of states 6, 7, 8 over state 2's at the same α and
    h0 (pre-cementation pressure 1 kPa, 1 MPa, 10 MPa against 100 kPa)."""
    def mean_of(p, series, v, key):
        x = [num(r, key) for r in rows
             if r["pack"] == p and r["series"] == series and r["value"] == v]
        x = [y for y in x if y is not None]
        return (mean_std(x)[0], len(x)) if x else (None, 0)

    print()
    print("Fig. 11, state over state 2 at the same point (sample means):")
    print()
    print("| point | state 6: K, G | state 7: K, G | state 8: K, G |")
    print("|---|---|---|---|")
    for series, v in (("bridging h0/d=0", 0.06), ("bridging h0/d=0", 0.6),
                      ("bridging h0/d=0.1", 0.06), ("bridging h0/d=0.1", 0.6)):
        k2, n2 = mean_of("state 2", series, v, "bulk_pa")
        g2, _ = mean_of("state 2", series, v, "shear_pa")
        if not k2:
            continue
        cells = []
        for p in ("state 6", "state 7", "state 8"):
            k, n = mean_of(p, series, v, "bulk_pa")
            g, _ = mean_of(p, series, v, "shear_pa")
            cells.append("× %.2f, × %.2f (n = %d)" % (k / k2, g / g2, n) if k else "—")
        print("| %s, α = %g (state 2: n = %d) | %s |" % (series, v, n2, " | ".join(cells)))


def fig_csv(directory, fid):
    """Rows (panel, series, x, y, y_std) of a figure's CSV beside grid.csv ([] if absent)."""
    path = os.path.join(directory, fid + ".csv")
    if not os.path.exists(path):
        return []
    with open(path, newline="") as f:
        # By header name: the rows also carry their scenario's columns.
        return [(t["panel"], t["series"], float(t["x"]), float(t["y"]),
                 float(t["y_std"]) if t["y_std"] else 0.0)
                for t in csv.DictReader(data_lines(f))]


def figure_csvs(directory, rows):
    """Numbers quoted from the figure CSVs (Figs. 5, 8) and per-sample ranges (Fig. 17)."""
    print()
    f5 = fig_csv(directory, "fig5")
    if f5:
        print("Fig. 5 z at h0/d = 0, 0.05, 0.1 (mean ± std over samples); x1 at 0, 0.01, 0.05:")
        packs = sorted({sr for p, sr, *_ in f5})
        for sr in packs:
            z = {round(x, 6): (y, e) for p, s2, x, y, e in f5
                 if s2 == sr and p.startswith("(a)")}
            x1 = {round(x, 6): y for p, s2, x, y, e in f5 if s2 == sr and p.startswith("(b)")}
            print("  %s: z %s; x1 %s" % (
                sr, ", ".join("%.2f ± %.2f" % z[h] for h in (0.0, 0.05, 0.1) if h in z),
                ", ".join("%.1f %%" % (100 * x1[h]) for h in (0.0, 0.01, 0.05) if h in x1)))
        print("  largest std of z: %.2f at h0 = 0, %.2f at h0 = 0.1 d" % (
            max(e for p, _, x, y, e in f5 if p.startswith("(a)") and x == 0.0),
            max(e for p, _, x, y, e in f5 if p.startswith("(a)") and abs(x - 0.1) < 1e-9)))
    ms = defaultdict(dict)
    for r in rows:
        if num(r, "power_law_m") is not None:
            ms[r["pack"]].setdefault(r["sample"], num(r, "power_law_m"))
    if ms:
        print("power_law_m (mean over samples): " + ", ".join(
            "%s %.2f" % (p, mean_std(list(v.values()))[0]) for p, v in sorted(ms.items())))
    f8 = fig_csv(directory, "fig8")
    if f8:
        amin = min(x for *_, x, y, e in [(a, b, c, d, e) for a, b, c, d, e in f8])
        print("Fig. 8 <k_t>/<k_n> (fit) at a/d = %g and 0.3:" % amin)
        for sr in sorted({sr for _, sr, *_ in f8 if not sr.endswith("slab")}):
            v = {round(x, 6): y for _, s2, x, y, _ in f8 if s2 == sr}
            print("  %s: %.3f, %.3f" % (sr, v.get(round(amin, 6), float("nan")),
                                        v.get(0.3, float("nan"))))
    h00 = [r for r in rows if r["series"] == "bridging h0/d=0"]
    for label, sub in (("states 7, 8", [r for r in h00 if r["pack"] in ("state 7", "state 8")]),
                       ("states 1-6", [r for r in h00 if r["pack"] not in ("state 7", "state 8")])):
        kr = [num(r, "kr_over_k") for r in sub if num(r, "kr_over_k") is not None]
        krv = [num(r, "kr_over_k") * num(r, "k_over_kv") for r in sub
               if num(r, "kr_over_k") is not None and num(r, "k_over_kv") is not None]
        if kr:
            print("Fig. 17, h0 = 0, every sample, %s: K^R/K %.3f–%.3f, K^R/K^V %.3f–%.3f" % (
                label, min(kr), max(kr), min(krv), max(krv)))
    h01 = [num(r, "kr_over_k") for r in rows if r["series"] == "bridging h0/d=0.1"
           and num(r, "kr_over_k") is not None]
    if h01:
        print("Fig. 17, h0 = 0.1 d, every sample: K^R/K down to %.3f" % min(h01))
    krv = [num(r, "kr_over_k") * num(r, "k_over_kv") for r in h00
           if num(r, "kr_over_k") is not None and num(r, "k_over_kv") is not None]
    if krv:
        print("Fig. 17, h0 = 0, every sample, all states: K^R/K^V %.3f–%.3f" % (min(krv), max(krv)))


def slab_tables(rows):
    """Every ratio of Figs. 9, 10, 12–18 with fit and with slab bonds, on the packs that
    have slab solves (Fig. 10's state)."""
    egt = 70e9 / (1 - 0.3 ** 2)

    def make(keys):
        """One key: its value; two: their ratio; "kd": 2 · modulus / (Ẽ_g ⟨k_n⟩) (Fig. 12)."""
        if len(keys) == 1:
            return lambda r: num(r, keys[0])
        if keys[0] == "kd":
            m, kn = keys[1], keys[2]
            return lambda r: (2 * num(r, m) / egt / num(r, kn)
                              if num(r, m) is not None and num(r, kn) else None)
        return lambda r: ratio(r, keys[0], keys[1])

    # (title, fit keys, slab keys, format)
    table = [
        ("Fig. 9 K1/K0 (c0 1 vs 0)", ("bulk_pa", "c0_0.bulk_pa"),
         ("slab.bulk_pa", "slab_c0_0.bulk_pa"), "%.4f"),
        ("Fig. 9 G1/G0 (c0 1 vs 0)", ("shear_pa", "c0_0.shear_pa"),
         ("slab.shear_pa", "slab_c0_0.shear_pa"), "%.4f"),
        ("Fig. 10 K/K0", ("k_over_k0",), ("slab.k_over_k0",), "%.1f"),
        ("Fig. 10 G/G0", ("g_over_g0",), ("slab.g_over_g0",), "%.1f"),
        ("Fig. 12 K d/<k_n>", ("kd", "bulk_pa", "kn_mean_egr"),
         ("kd", "slab.bulk_pa", "slab.kn_mean_egr"), "%.3f"),
        ("Fig. 12 G d/<k_n>", ("kd", "shear_pa", "kn_mean_egr"),
         ("kd", "slab.shear_pa", "slab.kn_mean_egr"), "%.3f"),
        ("Fig. 13 G/K (c0 1)", ("g_over_k",), ("slab.g_over_k",), "%.3f"),
        ("Fig. 13 G/K (c0 0)", ("c0_0.shear_pa", "c0_0.bulk_pa"),
         ("slab_c0_0.shear_pa", "slab_c0_0.bulk_pa"), "%.3f"),
        ("Fig. 14 K/K^rigid (stiff cement)", ("bulk_pa", "bulk_stiff_cement_pa"),
         ("slab.bulk_pa", "slab.bulk_stiff_cement_pa"), "%.3f"),
        ("Fig. 14 G/G^rigid (stiff cement)", ("shear_pa", "shear_stiff_cement_pa"),
         ("slab.shear_pa", "slab.shear_stiff_cement_pa"), "%.3f"),
        ("Fig. 14 K/K^punch", ("bulk_pa", "slab.bulk_rigid_punch_pa"),
         ("slab.bulk_pa", "slab.bulk_rigid_punch_pa"), "%.3f"),
        ("Fig. 14 G/G^punch", ("shear_pa", "slab.shear_rigid_punch_pa"),
         ("slab.shear_pa", "slab.shear_rigid_punch_pa"), "%.3f"),
        ("Fig. 15 K/K^V (c0 1)", ("k_over_kv",), ("slab.k_over_kv",), "%.3f"),
        ("Fig. 15 G/G^V (c0 1)", ("g_over_gv",), ("slab.g_over_gv",), "%.3f"),
        ("Fig. 16 G/G^V (c0 0)", ("c0_0.shear_pa", "shear_voigt_pa"),
         ("slab_c0_0.shear_pa", "slab.shear_voigt_pa"), "%.3f"),
        ("Fig. 17 K^R/K", ("kr_over_k",), ("slab.kr_over_k",), "%.3f"),
        ("Fig. 18 K_DN/K (C = z*)", ("bulk_dn_pa", "bulk_pa"),
         ("slab.bulk_dn_pa", "slab.bulk_pa"), "%.3f"),
        ("Fig. 18 G_DN/G (C = z*)", ("shear_dn_pa", "shear_pa"),
         ("slab.shear_dn_pa", "slab.shear_pa"), "%.3f"),
        ("Fig. 18 G_DN/G (C = z_c)", ("shear_dn_zc_pa", "shear_pa"),
         ("slab.shear_dn_zc_pa", "slab.shear_pa"), "%.3f"),
    ]
    specs = [(t, make(f), make(sl), fmt) for t, f, sl, fmt in table]
    for p in sorted({r["pack"] for r in rows if num(r, "slab.bulk_pa") is not None}):
        pr = [r for r in rows if r["pack"] == p and num(r, "slab.bulk_pa") is not None]
        n = len({r["sample"] for r in pr})
        print()
        print("Fit against slab bonds on %s (%d sample(s); sample means per grid point):" % (p, n))
        print()
        print("| quantity | grid points | fit min–max | slab min–max | slab/fit − 1: min … max |")
        print("|---|---|---|---|---|")
        for title, ff, fs, fmt in specs:
            # Fig. 18 is the coating series only.
            sub = [r for r in pr if r["series"] == "coating"] if "Fig. 18" in title else pr
            side_by_side(title, sub, ff, fs, fmt)


def main():
    rows = load(sys.argv[1] if len(sys.argv) > 1 else "docs/figures/grid.csv")
    packs = sorted({r["pack"] for r in rows})
    bridging = [r for r in rows if r["series"].startswith("bridging")]
    coating = [r for r in rows if r["series"] == "coating"]
    ns = defaultdict(set)
    for r in rows:
        ns[r["pack"]].add(r["sample"])
    print("grid.csv: %d rows; packs %s; samples per pack %s" % (
        len(rows), ", ".join(packs), ", ".join("%s: %d" % (p, len(ns[p])) for p in packs)))
    for pre, name in (("", "c0 = 1"), ("c0_0.", "c0 = 0"), ("slab.", "slab, c0 = 1"),
                      ("slab_c0_0.", "slab, c0 = 0")):
        conv = [r.get(pre + "solver.converged") for r in rows]
        conv = [c for c in conv if c is not None]
        res = [num(r, pre + "solver.rel_residual") for r in rows]
        res = [x for x in res if x is not None]
        if conv:
            print("solves %s: %d, converged %d, worst relative residual %.2g" % (
                name, len(conv), sum(1 for c in conv if str(c).lower() == "true"), max(res)))
    print()
    print("Each cell: mean ± standard deviation over the samples of one grid point (n samples),")
    print("at the grid point (pack, series, α or Δ/R) where that mean is smallest / largest.")
    print()
    print("| quantity | grid points | min (where) | max (where) |")
    print("|---|---|---|---|")
    for p in packs:
        pr = [r for r in rows if r["pack"] == p]
        show("%s: K/K0" % p, pr, lambda r: num(r, "k_over_k0"), "%.1f")
        show("%s: G/G0" % p, pr, lambda r: num(r, "g_over_g0"), "%.1f")
        show("%s: K/K0, slab bonds" % p, pr, lambda r: num(r, "slab.k_over_k0"), "%.1f")
        show("%s: G/G0, slab bonds" % p, pr, lambda r: num(r, "slab.g_over_g0"), "%.1f")
        show("%s: K slab / K fit" % p, pr, lambda r: ratio(r, "slab.bulk_pa", "bulk_pa"))
        show("%s: G slab / G fit" % p, pr, lambda r: ratio(r, "slab.shear_pa", "shear_pa"))
        # K0, G0 do not depend on the grid point: one point, all samples.
        p0 = [r for r in pr if (r["series"], r["value"]) == (pr[0]["series"], pr[0]["value"])]
        show("%s: K0 (GPa)" % p, p0, lambda r: num(r, "bulk_uncemented_pa") * 1e-9)
        show("%s: G0 (GPa)" % p, p0, lambda r: num(r, "shear_uncemented_pa") * 1e-9)
    k1 = lambda r: ratio(r, "bulk_pa", "c0_0.bulk_pa")
    g1 = lambda r: ratio(r, "shear_pa", "c0_0.shear_pa")
    show("bridging: K1/K0 (c0 1 vs 0)", bridging, k1)
    show("bridging: G1/G0 (c0 1 vs 0)", bridging, g1)
    show("bridging, α = 0.2: G1/G0", [r for r in bridging if r["value"] == 0.2], g1)
    show("z* ≥ 8: G1/G0", [r for r in rows if (num(r, "z_star") or 0) >= 8], g1)
    for p in packs:
        show("%s, h0 0, α = 0.2: G1/G0" % p, [r for r in bridging if r["pack"] == p and
             r["series"] == "bridging h0/d=0" and r["value"] == 0.2], g1)
        show("%s, h0 0, α = 0.45: G1/G0" % p, [r for r in bridging if r["pack"] == p and
             r["series"] == "bridging h0/d=0" and r["value"] == 0.45], g1)
    show("coating: K1/K0", coating, k1, "%.4f")
    show("coating: G1/G0", coating, g1, "%.4f")
    for p in packs:
        pc = [r for r in coating if r["pack"] == p]
        show("%s coating: K1/K0" % p, pc, k1, "%.4f")
        show("%s coating: G1/G0" % p, pc, g1, "%.4f")
    show("all: K/K^V (c0 1)", rows, lambda r: num(r, "k_over_kv"))
    show("all: G/G^V (c0 1)", rows, lambda r: num(r, "g_over_gv"))
    show("all: K/K^V (c0 0)", rows, lambda r: ratio(r, "c0_0.bulk_pa", "bulk_voigt_pa"))
    show("all: G/G^V (c0 0)", rows, lambda r: ratio(r, "c0_0.shear_pa", "shear_voigt_pa"))
    show("all: K^R/K (c0 1)", rows, lambda r: num(r, "kr_over_k"))
    h00 = [r for r in rows if r["series"] == "bridging h0/d=0"]
    show("bridging h0 = 0: K^R/K", h00, lambda r: num(r, "kr_over_k"))
    show("all: G/K (c0 1)", rows, lambda r: num(r, "g_over_k"))
    show("all: G/K (c0 0)", rows, lambda r: ratio(r, "c0_0.shear_pa", "c0_0.bulk_pa"))
    refs = (("stiff_cement", "K^rigid (stiff cement)", "G^rigid (stiff cement)"),
            ("rigid_punch", "rigid punch", "rigid punch"))
    for ref, kname, gname in refs:
        kk, gk = "bulk_%s_pa" % ref, "shear_%s_pa" % ref
        fk = lambda r, kk=kk: ratio(r, "bulk_pa", kk)
        fg = lambda r, gk=gk: ratio(r, "shear_pa", gk)
        show("bridging: K over %s" % kname, bridging, fk)
        show("bridging: G over %s" % gname, bridging, fg)
        for p in packs:
            pb = [r for r in bridging if r["pack"] == p and num(r, kk) is not None]
            if pb:
                show("%s: K over %s" % (p, kname), pb, fk)
                show("%s: G over %s" % (p, gname), pb, fg)
        for h0s, lab in ((("0", "0.01"), "h0 ≤ 0.01 d"), (("0", "0.01", "0.03"), "h0 ≤ 0.03 d")):
            small = [r for r in bridging if r["value"] <= 0.2 and
                     r["series"] in ["bridging h0/d=" + h for h in h0s]]
            show("α ≤ 0.2, %s: K over %s" % (lab, kname), small, fk)
            show("α ≤ 0.2, %s: G over %s" % (lab, gname), small, fg)
    show("coating: K_DN/K (C = z* of the network)", coating,
         lambda r: ratio(r, "bulk_dn_pa", "bulk_pa"))
    show("coating: G_DN/G (C = z* of the network)", coating,
         lambda r: ratio(r, "shear_dn_pa", "shear_pa"))
    show("coating: G_DN/G (C = z_c)", coating,
         lambda r: ratio(r, "shear_dn_zc_pa", "shear_pa"))
    show("bridging: G_DN/G (C = z*)", bridging, lambda r: ratio(r, "shear_dn_pa", "shear_pa"))
    show("all: z*", rows, lambda r: num(r, "z_star"), "%.2f")
    show("all: z", rows, lambda r: num(r, "z"), "%.2f")

    # Fig. 12: scatter about one straight line y = c (zΦ − x0), least squares on all rows.
    print()
    egt = 70e9 / (1 - 0.3 ** 2)

    def kd(r, key):
        m, kn = num(r, key), num(r, "kn_mean_egr")
        return 2 * m / egt / kn if m is not None and kn else None

    for key, name in (("bulk_pa", "K d/<k_n>"), ("shear_pa", "G d/<k_n>")):
        for label, sub in (("all rows", rows),
                           ("without c0-sensitive rows (G1/G0 > 1.1)",
                            [r for r in rows if (g1(r) or 1) <= 1.1])):
            pts = [(num(r, "z") * num(r, "phi"), kd(r, key)) for r in sub]
            pts = [(x, y) for x, y in pts if x is not None and y is not None]
            n = len(pts)
            if n < 3:
                continue
            mx = sum(x for x, _ in pts) / n
            my = sum(y for _, y in pts) / n
            sxx = sum((x - mx) ** 2 for x, _ in pts)
            b = sum((x - mx) * (y - my) for x, y in pts) / sxx
            a = my - b * mx
            res = [abs(y - (a + b * x)) / (a + b * x) for x, y in pts]
            rms = math.sqrt(sum(e * e for e in res) / n)
            print("Fig. 12 %s, %s: n = %d, line y = %.4f + %.4f zΦ, zΦ %.2f–%.2f; relative "
                  "residual rms %.1f %%, max %.1f %%" % (
                      name, label, n, a, b, min(x for x, _ in pts), max(x for x, _ in pts),
                      100 * rms, 100 * max(res)))
    print()
    dn_k = dn_bonds(rows)
    figure_csvs(os.path.dirname(os.path.abspath(sys.argv[1] if len(sys.argv) > 1
                                                else "docs/figures/grid.csv")), rows)
    fig10_table(os.path.dirname(os.path.abspath(sys.argv[1] if len(sys.argv) > 1
                                                else "docs/figures/grid.csv")), rows)
    fig11_table(rows)
    dn_ii = fig18_table(rows)
    slab_tables(rows)
    paper_claims(rows, os.path.dirname(os.path.abspath(sys.argv[1] if len(sys.argv) > 1
                                                      else "docs/figures/grid.csv")))
    bond_claims()
    states_claims()
    page_constants(rows, os.path.dirname(os.path.abspath(
        sys.argv[1] if len(sys.argv) > 1 else "docs/figures/grid.csv")))
    import verdicts
    verdicts.table(sys.modules[__name__], rows, os.path.dirname(os.path.abspath(
        sys.argv[1] if len(sys.argv) > 1 else "docs/figures/grid.csv")), dn_k, dn_ii)


def page_constants(rows, directory):
    """The inputs REPRODUCTION.md's prose quotes: the grid, the materials, the series of the
    bond figures (cempack's choice of b/a and h_m: the paper gives no values)."""
    print()
    print("Grid and inputs (for the page's prose):")
    for sr, name in (("bridging", "α"), ("coating", "Δ/R")):
        v = sorted({r["value"] for r in rows if r["series"].startswith(sr)})
        print("  %s %s: %s" % (sr, name, ", ".join("%g" % x for x in v)))
    h0 = sorted({float(r["series"].split("=")[1]) for r in rows
                 if r["series"].startswith("bridging")})
    print("  bridging h0/d: %s" % ", ".join("%g" % x for x in h0))
    gc, nuc, eg, nug = 3.55e9, 0.3, 70e9, 0.3
    lam_n = 2 * (2 * (1 - nuc) / (1 - 2 * nuc) * gc) / (math.pi * eg / (1 - nug ** 2))
    print("  hydrate cement G_c %g GPa, ν_c %g; glass grains E_g %g GPa, ν_g %g, G_g = "
          "E_g/(2(1 + ν_g)) = %.1f GPa" % (gc * 1e-9, nuc, eg * 1e-9, nug,
                                          eg / (2 * (1 + nug)) * 1e-9))
    print("  Fig. 7's normalisation in the paper: 2πRM_c = π²Λ_n Ẽ_g R = %.3f Ẽ_g R, "
          "%.1f %% from ours (Ẽ_g R)" % (math.pi ** 2 * lam_n, 100 * (math.pi ** 2 * lam_n - 1)))
    for fid in ("fig3", "fig6"):
        ser = []
        for _, sr, *_ in fig_csv(directory, fid):
            if sr and sr not in ser:
                ser.append(sr)
        print("  %s series: %s" % (fid, ", ".join(ser)))


# Pre-cementation pressure of each state (Tables 1, 2), Pa: κ = (Ẽ_g/P)^(2/3) of eq. (16).
PRESSURE = {"state 1": 80e3, "state 2": 1e5, "state 3": 1e5, "state 4": 1e5, "state 5": 1e5,
            "state 6": 1e3, "state 7": 1e6, "state 8": 1e7}
E_TILDE = 70e9 / (1 - 0.3 ** 2)


def b_eq18(r, pack):
    """<b³>^(1/3)/R of eq. (18): κ^(-1/2) (3π/(zΦ))^(1/3) with z = z_c/(1 − x0), Φ of the row."""
    kappa = (E_TILDE / PRESSURE[pack]) ** (2.0 / 3.0)
    z = num(r, "z_c") / (1 - num(r, "x0"))
    return kappa ** -0.5 * (3 * math.pi / (z * num(r, "phi"))) ** (1.0 / 3.0)


def paper_claims(rows, directory):
    """The numbers behind the claims of the verdict table that no figure table prints."""
    packs = sorted({r["pack"] for r in rows})
    bridging = [r for r in rows if r["series"].startswith("bridging")]
    coating = [r for r in rows if r["series"] == "coating"]
    g1 = lambda r: ratio(r, "shear_pa", "c0_0.shear_pa")
    print()
    print("Claims (each line is cited by its label in REPRODUCTION.md):")
    print()
    print("| quantity | grid points | min (where) | max (where) |")
    print("|---|---|---|---|")
    h00 = [r for r in bridging if r["series"] == "bridging h0/d=0"]
    for p in packs:
        pr = [r for r in h00 if r["pack"] == p]
        show("%s, h0 0: K^R/K" % p, pr, lambda r: num(r, "kr_over_k"))
        show("%s, h0 0: K/K^V" % p, pr, lambda r: num(r, "k_over_kv"))
        show("%s, h0 0: Z_eff = K^V/K^R" % p, pr,
             lambda r: 1 / (num(r, "kr_over_k") * num(r, "k_over_kv"))
             if num(r, "kr_over_k") and num(r, "k_over_kv") else None)
    show("z* ≥ 5.5: G1/G0", [r for r in rows if (num(r, "z_star") or 0) >= 5.5], g1)
    show("bridging α < 0.1: G1/G0", [r for r in bridging if r["value"] < 0.1], g1)
    show("z* < 5.5, α ≥ 0.1: G1/G0", [r for r in bridging if (num(r, "z_star") or 9) < 5.5
                                      and r["value"] >= 0.1], g1)
    show("all: ν* (c0 1)", rows, lambda r: num(r, "poisson"))
    show("coating: S0/S − 1", coating, lambda r: ratio(r, "saturation_appendix_b", "saturation")
         - 1 if ratio(r, "saturation_appendix_b", "saturation") else None, "%.4f")
    for d in sorted({r["value"] for r in coating}):
        show("coating Δ/R = %g: S0/S − 1" % d, [r for r in coating if r["value"] == d],
             lambda r: ratio(r, "saturation_appendix_b", "saturation") - 1, "%.4f")
    big = [r for r in bridging if (num(r, "saturation") or 0) > 1e-3]
    show("bridging (S > 1e-3): (B.4)/S − 1", big,
         lambda r: ratio(r, "saturation_appendix_b", "saturation") - 1, "%.3f")

    def second_term(r):
        """Ratio of the second term of (B.4) to its first: 2m/(m+1) (z_d/z) h0 R/a²."""
        m, z, zc = num(r, "power_law_m"), num(r, "z_unpruned"), num(r, "z_c")
        h0 = float(r["series"].split("=")[1]) * 2
        if None in (m, z, zc) or h0 == 0:
            return None
        return 2 * m / (m + 1) * (z - zc) / z * h0 / r["value"] ** 2

    gap = [r for r in bridging if r["series"] != "bridging h0/d=0"]
    show("bridging h0 > 0: (B.4) second/first term", gap, second_term, "%.3f")
    pts = groups(gap, second_term)
    if pts:
        print("(B.4) second/first term over %d grid points: > 0.1 at %d, > 1 at %d" % (
            len(pts), sum(1 for t in pts if t[0] > 0.1), sum(1 for t in pts if t[0] > 1)))
    print()
    for key, name in (("kn_r2_ratio", "k_n"), ("kt_r2_ratio", "k_t")):
        v = [abs(num(r, key) - 1) for r in rows if num(r, key) is not None]
        if v:
            print("<%s r²>/(4R² <%s>) − 1: largest |…| %.1f %% (%d rows)" % (
                name, name, 100 * max(v), len(v)))
    su = [(num(r, "saturation") / num(r, "saturation_union") - 1, num(r, "saturation_union_error")
           / num(r, "saturation_union"), r) for r in bridging
          if num(r, "saturation_union") and num(r, "saturation_union_error") is not None]
    if su:
        for a in sorted({r["value"] for _, _, r in su}):
            v = [(x, e, r) for x, e, r in su if r["value"] == a]
            hi = max(v, key=lambda t: t[0])
            print("saturation over saturation_union − 1 at α %g: %.2f–%.2f %% (%d rows; "
                  "largest at %s); largest relative MC error %.1e" % (
                      a, 100 * min(x for x, _, _ in v), 100 * hi[0], len(v), where(hi[2]),
                      max(e for _, e, _ in v)))
    deltas = sorted({r["value"] for r in coating})
    if deltas:
        a0 = [math.sqrt(2 * d + d * d) for d in (deltas[0], deltas[-1])]
        print("coating a0 = √(2Δ + Δ²) (eq. 15) from %.4f R (Δ %g R) to %.3f R (Δ %g R)" % (
            a0[0], deltas[0], a0[1], deltas[-1]))
    bs = {}
    for r in h00:
        if r["value"] == 0.06 and r["pack"] in PRESSURE and num(r, "z_c") is not None:
            bs.setdefault(r["pack"], []).append((b_eq18(r, r["pack"]), num(r, "k_over_k0"), r))
    for p, v in sorted(bs.items()):
        b = mean_std([x for x, _, _ in v])[0]
        k = mean_std([y for _, y, _ in v if y is not None])[0]
        print("%s: <b³>^(1/3)/R (eq. 18) %.4f; at α 0.06, h0 0: a/b = %.2f, K/K0 = %.2f "
              "(n = %d)" % (p, b, 0.06 / b, k, len(v)))
    if bs:
        allb = [mean_std([x for x, _, _ in v])[0] for v in bs.values()]
        print("eq. (18) over the states: <b³>^(1/3)/R from %.3f to %.3f" % (min(allb), max(allb)))
    f5 = fig_csv(directory, "fig5")
    z = defaultdict(dict)
    for pnl, sr, x, y, _ in f5:
        if pnl.startswith("(a)"):
            z[sr][round(x, 6)] = y
    for a, b in (("state 3", "state 4"), ("state 3", "state 5")):
        if a in z and b in z:
            hs = sorted(set(z[a]) & set(z[b]))
            cross = next((h for h in hs if h > 0 and z[a][h] >= z[b][h]), None)
            print("Fig. 5: z(%s) ≥ z(%s) from h0/d = %s on (grid step %.3f d)" % (
                a, b, "%.3f" % cross if cross is not None else "never", hs[1] - hs[0]))
    for p in packs:
        pts = [r for r in h00 if r["pack"] == p]
        vals = sorted({r["value"] for r in pts})
        if len(vals) < 2:
            continue
        at = lambda v, f: mean_std([f(r) for r in pts if r["value"] == v])[0]
        gk1 = lambda r: ratio(r, "shear_pa", "bulk_pa")
        gk0 = lambda r: ratio(r, "c0_0.shear_pa", "c0_0.bulk_pa")
        print("%s, h0 0: G/K over α %g → %g: %.3f → %.3f with c0 = 1, %.3f → %.3f with c0 = 0" % (
            p, vals[0], vals[-1], at(vals[0], gk1), at(vals[-1], gk1), at(vals[0], gk0),
            at(vals[-1], gk0)))
    dn_variants(rows)


def dn_variants(rows):
    """Coating, Dvorkin-Nur with the paper's S0 (default keys) against the exact-S variant."""
    coating = [r for r in rows if r["series"] == "coating"]
    for p in ("state 4", "state 3"):
        pc = [r for r in coating if r["pack"] == p and num(r, "bulk_dn_exact_s_pa") is not None]
        if not pc:
            continue
        d = max(r["value"] for r in pc)
        at = [r for r in pc if r["value"] == d]
        m = lambda k: mean_std([num(r, k) for r in at])[0] * 1e-9
        print("%s, Δ %g R: DN (C = z) K %.3f GPa with S0 (a0, eq. 15), %.3f with exact S; "
              "G %.3f, %.3f (n = %d)" % (p, d, m("bulk_dn_pa"), m("bulk_dn_exact_s_pa"),
                                         m("shear_dn_pa"), m("shear_dn_exact_s_pa"), len(at)))


def states_claims():
    """Tables 1 and 2: the shipped states from `cempack states --json` (skipped without it)."""
    try:
        st = json.loads(subprocess.run([CEMPACK, "states", "--json"], capture_output=True,
                                       text=True, check=True).stdout)
    except (OSError, subprocess.CalledProcessError, ValueError) as e:
        print("states skipped (%s: %s)" % (CEMPACK, e))
        return
    print()
    print("Initial states (`cempack states --json`; mean ± std over the samples):")
    for r in st:
        if not r["samples"]:
            continue
        sd = lambda k, f: (" ± " + f % r[k + "_std"]) if r[k + "_std"] is not None else ""
        print("[states] state %d (%s, %g Pa): Φ %.4f%s / z* %.3f%s / x0 %.2f%s %% (%d); "
              "paper %s / %s / %s %%" % (
                  r["state"], r["protocol"], r["pressure_pa"], r["phi"], sd("phi", "%.4f"),
                  r["z_star"], sd("z_star", "%.3f"), r["x0"], sd("x0", "%.2f"), r["samples"],
                  r["paper_phi"], r["paper_z_star"], r["paper_x0"]))


def bond_claims():
    """Section 3.3 and Appendix A numbers from `cempack bond --json` (skipped without it)."""
    stiff = ["--cement-g", repr(70e9 / 2.6), "--cement-nu", "0.125"]
    same_nu = ["--cement-g", repr(70e9 / 2.6), "--cement-nu", "0.3"]
    cases = [
        ("hydrate α 0.06", ["--alpha", "0.06", "--gamma", "0"]),
        ("hydrate α 0.6", ["--alpha", "0.6", "--gamma", "0"]),
        ("hydrate α 0.6 slab", ["--alpha", "0.6", "--gamma", "0", "--model", "slab"]),
        ("hydrate α 0.6, b/a 0.5", ["--alpha", "0.6", "--b-over-a", "0.5"]),
        ("hydrate α 0.6, b/a 0.5 slab", ["--alpha", "0.6", "--b-over-a", "0.5", "--model", "slab"]),
        ("hydrate α 0.6, h_m 0.01 d", ["--alpha", "0.6", "--gamma", "0.05556"]),
        ("hydrate α 0.6, h_m 0.01 d slab", ["--alpha", "0.6", "--gamma", "0.05556",
                                            "--model", "slab"]),
        ("hydrate α 0.6, h_m 0.1 d", ["--alpha", "0.6", "--gamma", "0.5556"]),
        ("hydrate α 0.6, h_m 0.1 d slab", ["--alpha", "0.6", "--gamma", "0.5556",
                                           "--model", "slab"]),
        ("rigid limit α 1e-6", ["--alpha", "1e-6", "--b-over-a", "0"]),
        ("rigid limit α 1e-6 slab", ["--alpha", "1e-6", "--b-over-a", "0", "--model", "slab"]),
        ("stiff α 0.06", ["--alpha", "0.06", "--gamma", "0"] + stiff),
        ("stiff α 0.6", ["--alpha", "0.6", "--gamma", "0"] + stiff),
        ("stiff α 0.6 slab", ["--alpha", "0.6", "--gamma", "0", "--model", "slab"] + stiff),
        ("stiff ν_c = ν_g α 0.06", ["--alpha", "0.06", "--gamma", "0"] + same_nu),
        ("stiff ν_c = ν_g α 0.6", ["--alpha", "0.6", "--gamma", "0"] + same_nu),
    ]
    print()
    print("Bond level (`cempack bond --json` with the arguments named):")
    for label, args in cases:
        try:
            o = json.loads(subprocess.run([CEMPACK, "bond"] + args + ["--json"],
                                          capture_output=True, text=True, check=True).stdout)
        except (OSError, subprocess.CalledProcessError, ValueError) as e:
            print("bond claims skipped (%s: %s)" % (CEMPACK, e))
            return
        print("[bond] %s (%s): Λ_n %.5f, Λ_t(1−ν_g/2) %.6f, β_n %.4f, β_t %.4f, k_n/k_n^R %.4f "
              "(%+.1f %%), k_t/k_t^R %.4f, k_t/k_n %.4f" % (
                  label, " ".join(args), o["lambda_n"], o["lambda_t_eff"], o["beta_n"],
                  o["beta_t"], o["kn_over_knr"], 100 * (o["kn_over_knr"] - 1), o["kt_over_ktr"],
                  o["kt_over_kn"]))


def dn_bonds(rows):
    """Section 4.3: Dvorkin-Nur's bond stiffnesses against our mean ones, coating rows.
    Equating DN's K, G with eq. (19) gives k_n^DN = pi R M_c S_n and k_t^DN = pi R G_c S_tau
    (docs/saturation.md); S_n, S_tau come from `cempack dn --eq15 --json` at the row's
    porosity, z* and S0 (scheme 2 as the paper applies it). Hydrate cement, glass grains."""
    gc, nuc, eg = 3.55e9, 0.3, 70e9 / (1 - 0.3 ** 2)
    mc = 2 * (1 - nuc) / (1 - 2 * nuc) * gc
    out = []
    for r in rows:
        if r["series"] != "coating":
            continue
        # The paper's route (S read as S0, a0 from eq. 15), as the grid's DN values.
        args = [CEMPACK, "dn", "--porosity", repr(1 - r["phi"]), "--coordination",
                repr(r["z_star"]), "--saturation", repr(r["saturation_appendix_b"]),
                "--scheme", "2", "--eq15", "--json"]
        try:
            o = json.loads(subprocess.run(args, capture_output=True, text=True,
                                          check=True).stdout)
        except (OSError, subprocess.CalledProcessError, ValueError) as e:
            print("DN bond stiffnesses skipped (%s: %s)" % (CEMPACK, e))
            return []
        kn = math.pi * mc * o["s_n"] / eg / r["kn_mean_egr"]
        kt = math.pi * gc * o["s_tau"] / eg / r["kt_mean_egr"]
        out.append((kn, kt, r))
    if not out:
        return out
    lo_n, hi_n = min(out, key=lambda t: t[0]), max(out, key=lambda t: t[0])
    lo_t, hi_t = min(out, key=lambda t: t[1]), max(out, key=lambda t: t[1])
    print("DN bond stiffness over ours, coating (%d rows): k_n %.2f (%s) to %.2f (%s); "
          "k_t %.2f (%s) to %.2f (%s)" % (
              len(out), lo_n[0], where(lo_n[2]), hi_n[0], where(hi_n[2]),
              lo_t[1], where(lo_t[2]), hi_t[1], where(hi_t[2])))
    return out


if __name__ == "__main__":
    if "--run" in sys.argv[1:]:
        sys.argv.remove("--run")
        import verdicts
        verdicts.run_commands(CEMPACK, os.path.dirname(os.path.abspath(
            sys.argv[1] if len(sys.argv) > 1 else "docs/figures/grid.csv")))
    else:
        main()
