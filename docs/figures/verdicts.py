"""The verdict table of REPRODUCTION.md, printed by `summarise.py` (standard library only).

Every row is one claim of the paper: its words, the rule it is judged by (the rules of
REPRODUCTION.md, "How we judge", stated once and applied the same way to every row), our
numbers and the verdict the rule gives. REPRODUCTION.md holds these rows verbatim and
`tests/cli/reproduction_numbers.rs` fails if a row of the page differs from the row printed
here. Rows are printed as markdown, with `V:<id>` in the last column.

The few numbers that need solves of their own (seconds to a minute each) are not computed
here but read from `runs.json` beside this file, written by

    CEMPACK=target/release/cempack python3 docs/figures/summarise.py --run

which runs the commands of `RUNS` below and stores the keys it needs of their output.
"""
import json
import math
import os
import subprocess
from collections import defaultdict

# --- the rules (REPRODUCTION.md, "How we judge") -------------------------------------------

ORDER = {"no": 0, "partly": 1, "yes": 2}
EPS = 1e-9  # a value on a boundary (10 % written as 1.1/1.0 − 1) belongs to the better side


def worst(*words):
    return min(words, key=lambda w: ORDER[w])


def approx(x, target):
    """"about x", "≈ x", "close to x": yes within 10 %, partly within 25 %."""
    d = abs(x / target - 1)
    return ("yes" if d <= 0.10 + EPS else "partly" if d <= 0.25 + EPS else "no"), d


def near_zero(d):
    """A relative difference said to be small or to vanish: yes ≤ 10 %, partly ≤ 25 %."""
    d = abs(d)
    return "yes" if d <= 0.10 + EPS else "partly" if d <= 0.25 + EPS else "no"


def in_range(x, lo, hi):
    """A value said to lie in lo–hi: yes inside, partly outside by ≤ 10 % of the nearer end."""
    if lo <= x <= hi:
        return "yes", 0.0
    d = (lo - x) / lo if x < lo else (x - hi) / hi
    return ("partly" if d <= 0.10 + EPS else "no"), d


def of_order(x, target):
    """"of order x": yes within a factor 2, partly within a factor 4."""
    f = max(x / target, target / x)
    return ("yes" if f <= 2 + EPS else "partly" if f <= 4 + EPS else "no"), f


def sigmas(k):
    """Difference in combined sample standard deviations: yes ≤ 2, partly ≤ 4."""
    return "yes" if k <= 2 + EPS else "partly" if k <= 4 + EPS else "no"


def digits(x, printed):
    """A number the paper computes from a formula: ours rounds to the digits it prints."""
    dec = len(printed.split(".")[1]) if "." in printed else 0
    return "yes" if abs(x - float(printed)) <= 0.5 * 10 ** -dec + 1e-12 else "no"


def everywhere(n_ok, n):
    """A statement over a set of points: yes at all, partly at half or more, no below."""
    return "yes" if n_ok == n else "partly" if 2 * n_ok >= n else "no"


def pct(x):
    return "%.1f %%" % (100 * x)


def bold(w):
    return w if w == "yes" else "**%s**" % w


def row(vid, claim, paper, rule, ours, word, why):
    verdict = bold(word) + (": " + why if why else "")
    cells_ok(claim, paper, rule, ours, verdict)
    print("| %s | %s | %s | %s | %s | `V:%s` |" % (claim, paper, rule, ours, verdict, vid))


def cells_ok(*cells):
    """A '|' would split a markdown cell."""
    for c in cells:
        assert "|" not in c, c


def readings(*words):
    """Two readings of an ambiguous text: their verdict if they agree, else partly."""
    return words[0] if len(set(words)) == 1 else "partly"


def sig(k):
    """k in standard deviations, with enough digits to show which side of 2 or 4 it is."""
    t = "%.2f" % k
    return "%.4f" % k if t in ("2.00", "4.00") else t


def row_fixed(vid, claim, paper, rule, ours, verdict):
    """A row whose verdict is not a rule's output (not tested, not a check)."""
    cells_ok(claim, paper, rule, ours, verdict)
    print("| %s | %s | %s | %s | %s | `V:%s` |" % (claim, paper, rule, ours, verdict, vid))


# --- commands whose output is stored in runs.json ------------------------------------------

STIFF = ["--cement-g", repr(70e9 / 2.6), "--cement-nu", "0.125"]


def fig14_solve(alpha, h0, extra):
    return (["solve", "--state", "3", "--sample", "0", "--bridging", "--alpha", alpha, "--h0",
             h0, "--tol", "1e-6", "--no-uncemented", "--json"] + extra,
            ["bulk_pa", "shear_pa"])


RUNS = {
    "state6-alpha-0.4": (["solve", "--state", "6", "--samples", "all", "--bridging",
                          "--alpha", "0.4", "--h0", "0", "--tol", "1e-6", "--c0-sensitivity",
                          "--no-uncemented", "--json"],
                         ["g1_over_g0c", "g1_over_g0c_std", "k1_over_k0c", "n_samples"]),
    "state4-h0-0.2": (["solve", "--state", "4", "--samples", "all", "--bridging", "--alpha",
                       "0.6", "--h0", "0.2", "--tol", "1e-6", "--json"],
                      ["k_over_k0", "k_over_k0_std", "g_over_g0", "g_over_g0_std", "z",
                       "n_samples"]),
    "union-0.5-0.1": (["solve", "--bridging", "--alpha", "0.5", "--h0", "0.1",
                       "--saturation-union", "--instant", "--json"],
                      ["saturation", "saturation_union", "saturation_union_error"]),
    "union-0.6-0.1": (["solve", "--bridging", "--alpha", "0.6", "--h0", "0.1",
                       "--saturation-union", "--instant", "--json"],
                      ["saturation", "saturation_union", "saturation_union_error"]),
    "union-0.45-0.1": (["solve", "--bridging", "--alpha", "0.45", "--h0", "0.1",
                        "--saturation-union", "--instant", "--json"],
                       ["saturation", "saturation_union", "saturation_union_error"]),
    "fig14-0.6-0.1-hydrate": fig14_solve("0.6", "0.1", []),
    "fig14-0.6-0.1-stiff": fig14_solve("0.6", "0.1", STIFF),
    "fig14-0.6-0.1-stiff-nu": fig14_solve("0.6", "0.1", STIFF[:3] + ["0.3"]),
    "fig14-0.2-0.01-hydrate": fig14_solve("0.2", "0.01", []),
    "fig14-0.2-0.01-stiff": fig14_solve("0.2", "0.01", STIFF),
    "fig14-0.2-0.01-stiff-nu": fig14_solve("0.2", "0.01", STIFF[:3] + ["0.3"]),
}

# Appendix A against the slab: the points of docs/bond-model.md's tables (β, shape).
SCAN_BETA_GAP = [0, 0.5, 1, 2, 5, 10, 17, 30]
SCAN_BETA_CONTACT = [0, 0.5, 1, 2, 5, 10, 17, 30, 35]
SCAN_GAMMA = [0, 0.01, 0.1, 1, 10, 100, 750]
SCAN_DELTA = [0, 0.1, 0.3, 0.5, 0.7, 0.9, 1]
LAMBDA_N, LAMBDA_T = 0.10283000873167357, 0.035675717315070424  # hydrate, `cempack bond`


def scan_points():
    """(family, β, shape, direction, bond arguments): α = β Λ so that β_n or β_t is β."""
    out = []
    for fam, betas, shapes, flag in (("g1", SCAN_BETA_GAP, SCAN_GAMMA, "--gamma"),
                                     ("g2", SCAN_BETA_CONTACT, SCAN_DELTA, "--b-over-a")):
        for b in betas:
            for s in shapes:
                for d, lam in (("n", LAMBDA_N), ("t", LAMBDA_T)):
                    alpha = max(b * lam, 1e-6)
                    out.append((fam, b, s, d, ["--alpha", repr(alpha), flag, repr(s)]))
    return out


def cempack_json(cempack, args):
    return json.loads(subprocess.run([cempack] + args, capture_output=True, text=True,
                                     check=True).stdout)


def run_commands(cempack, directory):
    """Run RUNS and the Appendix A scan, write runs.json (the `--run` mode)."""
    out = {"runs": {}, "scan": []}
    for vid, (args, keys) in RUNS.items():
        o = cempack_json(cempack, args)
        out["runs"][vid] = {"command": "cempack " + " ".join(args),
                            "output": {k: o.get(k) for k in keys}}
        print("ran %s" % out["runs"][vid]["command"])
    for fam, b, s, d, args in scan_points():
        v = {}
        for model in ("fit", "slab"):
            o = cempack_json(cempack, ["bond"] + args + ["--model", model, "--json"])
            v[model] = o["kn_over_knr"] if d == "n" else o["kt_over_ktr"]
        out["scan"].append([fam, b, s, d, v["fit"], v["slab"]])
    print("ran %d bond points (fit and slab) for Appendix A" % len(out["scan"]))
    path = os.path.join(directory, "runs.json")
    with open(path + ".tmp", "w") as f:
        json.dump(out, f, indent=1, sort_keys=True)
        f.write("\n")
    os.replace(path + ".tmp", path)
    print("wrote %s" % path)


def load_runs(directory):
    """runs.json, checked against RUNS and the scan (None with the reason if stale)."""
    path = os.path.join(directory, "runs.json")
    try:
        with open(path) as f:
            d = json.load(f)
    except (OSError, ValueError) as e:
        return None, "runs.json unreadable (%s)" % e
    for vid, (args, keys) in RUNS.items():
        got = d["runs"].get(vid)
        if got is None or got["command"] != "cempack " + " ".join(args) \
                or sorted(got["output"]) != sorted(keys):
            return None, "runs.json is stale at %s: rerun summarise.py --run" % vid
    want = [(fam, b, s, dd) for fam, b, s, dd, _ in scan_points()]
    if [tuple(x[:4]) for x in d["scan"]] != want:
        return None, "runs.json's Appendix A scan is stale: rerun summarise.py --run"
    return d, None


# --- helpers over grid.csv -----------------------------------------------------------------

def point_means(S, rows, f):
    """{(pack, series, value): (mean, std, n)} of f over the samples of each grid point."""
    g = defaultdict(list)
    for r in rows:
        x = f(r)
        if x is not None:
            g[(r["pack"], r["series"], r["value"])].append(x)
    return {k: S.mean_std(v) + (len(v),) for k, v in g.items()}


def lo_hi(means):
    """The smallest and largest sample mean of point_means' output."""
    return min(v[0] for v in means.values()), max(v[0] for v in means.values())


def h0_of(series):
    return float(series.split("=")[1]) if series.startswith("bridging") else None


def spearman(xs, ys):
    def ranks(v):
        order = sorted(range(len(v)), key=lambda i: v[i])
        r = [0.0] * len(v)
        i = 0
        while i < len(v):
            j = i
            while j + 1 < len(v) and v[order[j + 1]] == v[order[i]]:
                j += 1
            for k in range(i, j + 1):
                r[order[k]] = (i + j) / 2.0
            i = j + 1
        return r
    rx, ry = ranks(xs), ranks(ys)
    n = len(xs)
    mx, my = sum(rx) / n, sum(ry) / n
    sxy = sum((a - mx) * (b - my) for a, b in zip(rx, ry))
    sxx = sum((a - mx) ** 2 for a in rx)
    syy = sum((b - my) ** 2 for b in ry)
    return sxy / math.sqrt(sxx * syy)


def loglog_slope(pts):
    xs = [math.log(x) for x, _ in pts]
    ys = [math.log(y) for _, y in pts]
    n = len(xs)
    mx, my = sum(xs) / n, sum(ys) / n
    return sum((a - mx) * (b - my) for a, b in zip(xs, ys)) / sum((a - mx) ** 2 for a in xs)


# --- the table -----------------------------------------------------------------------------

PAPER_STATES = {  # Tables 1, 2 as printed: (Φ, ±), (z*, ±), (x0 %, ±)
    1: (("0.577", "0.002"), ("4.75", "0.03"), ("7.4", "1.3")),
    2: (("0.594", "0.001"), ("4.79", "0.03"), ("8.6", "0.5")),
    3: (("0.635", "0.001"), ("4.82", "0.02"), ("12.3", "1.9")),
    4: (("0.627", "0.001"), ("5.86", "0.01"), ("1.4", "0.4")),
    5: (("0.638", "0.001"), ("6.17", "0.005"), ("1.11", "0.002")),
    6: (("0.593", "0.001"), ("4.55", "0.02"), ("11.1", "0.6")),
    7: (("0.596", "0.001"), ("5.03", "0.04"), ("6.2", "0.4")),
    8: (("0.606", "0.001"), ("5.48", "0.04"), ("3.0", "0.3")),
}
PAPER_PRESSURE = {1: "80 kPa", 2: "100 kPa", 3: "100 kPa", 4: "100 kPa", 5: "100 kPa",
                  6: "1 kPa", 7: "1 MPa", 8: "10 MPa"}


def table(S, rows, directory, dn_k, dn_ii):
    runs, why = load_runs(directory)
    print()
    print("Verdict table (REPRODUCTION.md holds these rows verbatim):")
    print()
    print("| claim (paper section) | paper | rule | ours | verdict | source |")
    print("|---|---|---|---|---|---|")
    if runs is None:
        print("verdicts skipped (%s)" % why)
        return
    states(S)
    bonds(S, runs)
    network(S, rows, directory)
    moduli(S, rows, directory, runs)
    estimates(S, rows, directory)
    dvorkin_nur(S, rows, dn_k, dn_ii)
    print()
    single_runs(runs)


def states(S):
    try:
        st = cempack_json(S.CEMPACK, ["states", "--json"])
    except (OSError, subprocess.CalledProcessError, ValueError) as e:
        print("verdict states skipped (%s: %s)" % (S.CEMPACK, e))
        return
    for r in st:
        n = r["state"]
        printed = PAPER_STATES[n]
        (pp, pps), (pz, pzs), (px, pxs) = [(float(a), float(b)) for a, b in printed]
        parts = []
        for name, ours, sd, paper, psd, fmt in (
                ("Φ", r["phi"], r["phi_std"], pp, pps, "%.4f"),
                ("z*", r["z_star"], r["z_star_std"], pz, pzs, "%.3f"),
                ("x0", r["x0"], r["x0_std"], px, pxs, "%.2f")):
            k = abs(ours - paper) / math.hypot(sd, psd)
            parts.append((name, ours, sd, fmt, k, sigmas(k)))
        word = worst(*[p[5] for p in parts])
        claim = ("**Initial states (Tables 1, 2)**: Φ / z* / x0 of state 1 (L, 80 kPa)"
                 if n == 1 else "state %d (%s, %s)" % (n, r["protocol"], PAPER_PRESSURE[n]))
        paper = " / ".join("%s ± %s" % ab for ab in printed) + " %"
        ours = " / ".join(("%s ± %s" % (f, f)) % (o, s) for _, o, s, f, _, _ in parts) + " %"
        why = ", ".join("%s %s σ%s" % (nm, sig(k), "" if w == "yes" else " (%s)" % w)
                        for nm, _, _, _, k, w in parts)
        row("state-%d" % n, claim, paper, "σ", ours, word, why)


def bond(S, *args):
    return cempack_json(S.CEMPACK, ["bond"] + list(args) + ["--json"])


def bonds(S, runs):
    h6 = bond(S, "--alpha", "0.06", "--gamma", "0")
    h60 = bond(S, "--alpha", "0.6", "--gamma", "0")
    w = [digits(h6["lambda_n"], "0.103"), digits(h6["lambda_t_eff"], "0.0357")]
    row("lambda-hydrate", "**Bond level (section 3.3, Appendix A)**: Λ_n, Λ_t(1−ν_g/2), "
        "hydrate", "0.103, 3.57 × 10⁻²", "digits",
        "%.5f, %.6f" % (h6["lambda_n"], h6["lambda_t_eff"]), worst(*w),
        "both to the digits printed")
    bn = (h6["beta_n"], h60["beta_n"], h6["beta_t"], h60["beta_t"])
    w = [digits(x, p) for x, p in zip(bn, ("0.58", "5.8", "1.68", "16.8"))]
    row("beta-hydrate", "β_n, β_t for α 0.06–0.6, hydrate", "0.58–5.8, 1.68–16.8", "digits",
        "%.4f–%.4f, %.4f–%.4f" % bn, worst(*w), "all four ends to the digits printed")
    s6 = bond(S, "--alpha", "0.06", "--gamma", "0", *STIFF)
    s60 = bond(S, "--alpha", "0.6", "--gamma", "0", *STIFF)
    nu = bond(S, "--alpha", "0.06", "--gamma", "0", *(STIFF[:3] + ["0.3"]))
    row_fixed("stiff-lambda-n", "stiff cement G_c = G_g: Λ_n, β_n", "0.52, 0.115–1.15",
              "—", "%.5f, %.4f–%.4f with ν_c = 0.125; %.5f with ν_c = ν_g" % (
                  s6["lambda_n"], s6["beta_n"], s60["beta_n"], nu["lambda_n"]),
              "not a check: ν_c = 0.125 was chosen to give Λ_n = 0.52 (the paper does not "
              "state ν_c; docs/bond-model.md)")
    w = [digits(s6["lambda_t_eff"], "0.27"), digits(s6["beta_t"], "0.222"),
         digits(s60["beta_t"], "2.22")]
    row("stiff-lambda-t", "stiff cement: Λ_t(1−ν_g/2), β_t (independent of ν_c)",
        "0.27, 0.222–2.22", "digits", "%.6f, %.4f–%.4f" % (
            s6["lambda_t_eff"], s6["beta_t"], s60["beta_t"]), worst(*w),
        "to the digits printed; the one stiff-cement check of section 3.3 that ν_c cannot "
        "tune")
    g2 = bond(S, "--alpha", "0.6", "--b-over-a", "0", *STIFF)
    sl = bond(S, "--alpha", "0.6", "--gamma", "0", "--model", "slab", *STIFF)
    w2 = worst(approx(g2["kn_over_knr"], 1.0)[0], approx(g2["kt_over_ktr"], 1.0)[0])
    w1 = worst(approx(s60["kn_over_knr"], 1.0)[0], approx(s60["kt_over_ktr"], 1.0)[0])
    row("stiff-close", "stiff cement: stiffnesses close to the rigid punch (eqs. 7, 11)",
        "close", "≈ (k/k^R against 1 at α 0.6, the largest β; touching grains read as g₁ at "
        "γ = 0 or g₂ at δ = 0, which the paper takes as one case)",
        "α 0.6, touching: k_n/k_n^R %.4f (g₁), %.4f (g₂), %.4f (slab); k_t/k_t^R %.4f (g₁), "
        "%.4f (g₂), %.4f (slab)" % (s60["kn_over_knr"], g2["kn_over_knr"], sl["kn_over_knr"],
                                     s60["kt_over_ktr"], g2["kt_over_ktr"], sl["kt_over_ktr"]),
        readings(w1, w2), "%s with g₁ (k_t %s below), %s with g₂ (k_t %s below)" % (
            w1, pct(1 - s60["kt_over_ktr"]), w2, pct(1 - g2["kt_over_ktr"])))
    g2h = bond(S, "--alpha", "0.6", "--b-over-a", "0")
    slh = bond(S, "--alpha", "0.6", "--gamma", "0", "--model", "slab")
    d2, d1, ds = (1 - g2h["kn_over_knr"], 1 - h60["kn_over_knr"], 1 - slh["kn_over_knr"])
    w2, o2 = approx(d2, 0.30)
    w1, o1 = approx(d1, 0.30)
    row("hydrate-30", "hydrate k_n about 30 % below k_n^R at α = 0.6, barely touching grains",
        "−30 %", "≈ (on the 30 %; touching read as g₁ at γ = 0 or g₂ at δ = 0, the fit a "
        "network uses for a contact)",
        "−%s (g₁, γ = 0), −%s (g₂, δ = 0), −%s (slab)" % (pct(d1), pct(d2), pct(ds)),
        readings(w1, w2), "%s with g₁ (%s off), %s with g₂ (%s off); the slab sides with g₂"
        % (w1, pct(o1), w2, pct(o2)))
    diffs = []
    for dl in ("0.25", "0.5", "0.75"):
        for model in ("fit", "slab"):
            o = bond(S, "--alpha", "0.6", "--b-over-a", dl, "--model", model)
            diffs.append((dl, model, 1 - o["kn_over_knr"]))
    ok = sum(1 for _, m, d in diffs if d < (d2 if m == "fit" else ds))
    row("prestressed", "smaller difference for prestressed contacts (b > 0)", "smaller",
        "all (δ = b/a 0.25, 0.5, 0.75 against δ = 0, fit and slab)",
        "α 0.6: " + "; ".join("δ %s: −%s (fit), −%s (slab)" % (
            dl, pct(diffs[2 * i][2]), pct(diffs[2 * i + 1][2]))
            for i, dl in enumerate(("0.25", "0.5", "0.75"))),
        everywhere(ok, len(diffs)), "smaller at %d of %d" % (ok, len(diffs)))
    gaps = []
    for hm in ("0.01", "0.03", "0.05", "0.1"):  # h_m/d; γ = h_m R/a² = 2 (h_m/d)/α²
        gamma = repr(2 * float(hm) / 0.36)
        f = bond(S, "--alpha", "0.6", "--gamma", gamma)
        s = bond(S, "--alpha", "0.6", "--gamma", gamma, "--model", "slab")
        gaps.append((hm, 1 - f["kn_over_knr"], 1 - s["kn_over_knr"]))
    w03, o03 = approx(gaps[1][1], 0.5)
    w1, o1 = approx(gaps[-1][1], 0.5)
    row("gaps-50", "difference approaching 50 % for the largest gaps h_m", "≈ −50 %",
        "≈ (on the 50 %, fit g₁, α 0.6); the paper gives no gap values: read at h_m = 0.03 d "
        "(its Fig. 14 range) or 0.1 d (the largest range it names)",
        "α 0.6: " + "; ".join("h_m %s d: −%s (fit), −%s (slab)" % (h, pct(a), pct(b))
                              for h, a, b in gaps),
        readings(w03, w1), "%s at 0.03 d (%s off), %s at 0.1 d (%s off)" % (
            w03, pct(o03), w1, pct(o1)))
    rl = bond(S, "--alpha", "1e-6", "--b-over-a", "0", "--model", "slab")
    rf = bond(S, "--alpha", "1e-6", "--b-over-a", "0")
    row("rigid-kt-kn", "rigid-limit k_t/k_n = (2 − 2ν_g)/(2 − ν_g)", "0.824", "digits (slab)",
        "slab %.4f, fit %.4f (α 10⁻⁶, δ = 0)" % (rl["kt_over_kn"], rf["kt_over_kn"]),
        digits(rl["kt_over_kn"], "0.824"), "the fit's own limit is %s off" % pct(
            abs(rf["kt_over_kn"] / rl["kt_over_kn"] - 1)))
    # Appendix A's error bounds, at the points of docs/bond-model.md's tables.
    parts = []
    for fam, d, bound in (("g1", "n", 0.05), ("g1", "t", 0.05), ("g2", "n", 0.04),
                          ("g2", "t", 0.03)):
        pts = [abs(x[4] / x[5] - 1) for x in runs["scan"] if x[0] == fam and x[3] == d]
        ok = sum(1 for e in pts if e < bound)
        parts.append((fam, d, bound, ok, len(pts), max(pts), everywhere(ok, len(pts))))
    names = {"g1": "g₁", "g2": "g₂"}
    row("appendix-a", "Appendix A accuracy of the fits (β ≤ 30, γ ≤ 750; β ≤ 35, δ ≤ 1)",
        "g₁ < 5 %, g₂ < 4 % (normal) / 3 % (tangential)",
        "all (docs/bond-model.md's table points, against our slab, not the paper's solver)",
        "; ".join("%s%s within %d %% at %d of %d points, worst %s" % (
            names[f], "ⁿ" if d == "n" else "ᵗ", round(100 * b), ok, n, pct(m))
            for f, d, b, ok, n, m, _ in parts),
        worst(*[p[6] for p in parts]),
        ", ".join("%s%s %s" % (names[f], "ⁿ" if d == "n" else "ᵗ", w)
                  for f, d, _, _, _, _, w in parts) + " (g₁ as if fitted for a gap 2h_m)")


def network(S, rows, directory):
    f5 = S.fig_csv(directory, "fig5")
    z = defaultdict(dict)
    x1 = defaultdict(dict)
    for pnl, sr, x, y, e in f5:
        (z if pnl.startswith("(a)") else x1)[sr][round(x, 6)] = (y, e)
    states_ = sorted(z)
    steps = ok = 0
    for sr in states_:
        hs = sorted(z[sr])
        for a, b in zip(hs, hs[1:]):
            steps += 1
            ok += z[sr][b][0] > z[sr][a][0]
    show = "; ".join("%s %s" % (sr, ", ".join("%.2f ± %.2f" % z[sr][h] for h in (0.0, 0.05, 0.1)))
                     for sr in ("state 3", "state 4"))
    row("fig5-z", "**Network (section 3.2, Appendix B)**: z grows with h0 (Fig. 5)", "grows",
        "all (every 0.005 d step of Fig. 5, 8 states)",
        "z at h0 = 0, 0.05, 0.1 d: " + show, everywhere(ok, steps),
        "z rises at %d of %d steps" % (ok, steps))
    hs = sorted(set(z["state 3"]) & set(z["state 4"]) & set(z["state 5"]))
    cross = next(h for h in hs if h > 0 and all(z["state 3"][k][0] >= z["state 4"][k][0]
                                                 for k in hs if k >= h))
    wc, oc = approx(cross, 0.05)
    dev = max(abs(z["state 3"][h][0] / z["state 5"][h][0] - 1) for h in hs if h >= 0.05 - 1e-9)
    wd = near_zero(dev)
    row("fig5-phi", "above h0 ≈ 0.05 d z follows Φ: state 3 more bonds than state 4, as "
        "many as state 5", "from ≈ 0.05 d", "≈ (the crossing h0 against 0.05 d; z3/z5 − 1 "
        "for h0 ≥ 0.05 d against 0)",
        "z(state 3) ≥ z(state 4) from h0 = %.3f d on (grid step 0.005 d); z3/z5 − 1 within ±%s "
        "for h0 ≥ 0.05 d" % (cross, pct(dev)), worst(wc, wd),
        "crossing %s from 0.05 d (%s); state 3 within %s of state 5 (%s)" % (
            pct(oc), wc, pct(dev), wd))
    steps = ok = 0
    for sr in sorted(x1):
        hs1 = sorted(x1[sr])
        for a, b in zip(hs1, hs1[1:]):
            steps += 1
            ok += x1[sr][b][0] <= x1[sr][a][0]
    row("fig5-x1", "x₁ falls as h0 grows (Fig. 5b)", "falls",
        "all (every step, 8 states; flat counts)",
        "state 3: x₁ %s at h0 = 0, 0.01, 0.05 d" % ", ".join(
            "%.1f %%" % (100 * x1["state 3"][h][0]) for h in (0.0, 0.01, 0.05)),
        everywhere(ok, steps), "x₁ does not rise at %d of %d steps" % (ok, steps))
    ms = defaultdict(dict)
    for r in rows:
        if S.num(r, "power_law_m") is not None:
            ms[r["pack"]].setdefault(r["sample"], S.num(r, "power_law_m"))
    m = {p: S.mean_std(list(v.values()))[0] for p, v in sorted(ms.items())}
    inside = [p for p, x in m.items() if in_range(x, 0.4, 0.6)[0] == "yes"]
    row("power-m", "exponent m of z − z_c ∝ h^m, depending on the state (B.3)", "0.4–0.6",
        "all (each state's m in 0.4–0.6)",
        ", ".join("%s %.2f" % (p, x) for p, x in m.items()), everywhere(len(inside), len(m)),
        "inside for %d of %d states" % (len(inside), len(m)))
    zm = point_means(S, rows, lambda r: S.num(r, "z"))
    z10 = max((v[0], k) for k, v in zm.items() if k[1].startswith("bridging")
              and h0_of(k[1]) <= 0.1)
    z15 = max((v[0], k) for k, v in zm.items() if k[1].startswith("bridging"))
    zc = max((v[0], k) for k, v in zm.items() if k[1] == "coating")
    w10, w15, wco = (in_range(z10[0], 8, 9)[0], in_range(z15[0], 8, 9)[0],
                     in_range(zc[0], 8, 9)[0])
    row("z-8-9", "largest z of the study, for the largest h0 or Δ (section 4.3)", "8–9",
        "range, read with the largest h0 at 0.1 d (the largest the paper names) or 0.15 d "
        "(the grid's)", "h0 ≤ 0.1 d: %.2f (%s); h0 0.15 d: %.2f (%s); coating Δ 0.055 R: %.2f "
        "(%s)" % (z10[0], z10[1][0], z15[0], z15[1][0], zc[0], zc[1][0]),
        "partly" if len({w10, w15, wco}) > 1 else w10,
        "%s at 0.1 d, %s at 0.15 d (%s above 9), %s for coating" % (
            w10, w15, pct(in_range(z15[0], 8, 9)[1]), wco))
    e = max(max(abs(S.num(r, "kn_r2_ratio") - 1), abs(S.num(r, "kt_r2_ratio") - 1))
            for r in rows if S.num(r, "kn_r2_ratio") is not None)
    en = max(abs(S.num(r, "kn_r2_ratio") - 1) for r in rows if S.num(r, "kn_r2_ratio"))
    et = max(abs(S.num(r, "kt_r2_ratio") - 1) for r in rows if S.num(r, "kt_r2_ratio"))
    w, off = approx(e, 0.04)
    row("kr2", "largest error of ⟨k r²⟩ ≈ 4R²⟨k⟩ (section 4.1)", "about 4 %",
        "≈ (largest over k_n and k_t, every row)",
        "k_n %s, k_t %s" % (pct(en), pct(et)), w, "%s off 4 %%" % pct(off))
    deltas = sorted({r["value"] for r in rows if r["series"] == "coating"})
    a0 = [math.sqrt(2 * d + d * d) for d in (deltas[0], deltas[-1])]
    row("a0", "coating a₀ (eq. 15) over Δ/R 10⁻³–0.055", "0.0447–0.336 R", "digits",
        "%.4f–%.3f R" % tuple(a0), worst(digits(a0[0], "0.0447"), digits(a0[1], "0.336")),
        "both ends")
    bs = defaultdict(list)
    for r in rows:
        if r["series"] == "bridging h0/d=0" and r["value"] == 0.06 and S.num(r, "z_c"):
            bs[r["pack"]].append(S.b_eq18(r, r["pack"]))
    b = {p: S.mean_std(v)[0] for p, v in sorted(bs.items())}
    low = [p for p in b if p in ("state 1", "state 2", "state 3", "state 4", "state 5")]
    wl = worst(*[of_order(b[p], 0.02)[0] for p in low])
    w8, o8 = approx(b["state 8"], 0.07)
    row("b-eq18", "⟨b³⟩^(1/3)/R from eq. (18)", "of order 0.02 (κ ≈ 8400), ~0.07 (state 8)",
        "order (80, 100 kPa states); ≈ (state 8)",
        ", ".join("%s %.4f" % (p, b[p]) for p in low + ["state 8"]), worst(wl, w8),
        "0.015–0.016 is of order 0.02; state 8 %s off 0.07" % pct(o8))
    coat = [r for r in rows if r["series"] == "coating"]
    s0 = point_means(S, coat, lambda r: S.ratio(r, "saturation_appendix_b", "saturation") - 1)
    ok = sum(1 for v in s0.values() if v[0] <= 0.03)
    lo = max(d for d in deltas if all(v[0] <= 0.03 for k, v in s0.items() if k[2] == d))
    row("s0", "coating: S ≈ S₀, relative error never above 3 % (Appendix B)", "< 3 %",
        "all (every state and Δ)", "S₀/S − 1 from %.4f to %.4f (state 8, Δ 0.055 R)" % (
            min(v[0] for v in s0.values()), max(v[0] for v in s0.values())),
        everywhere(ok, len(s0)), "below 3 %% at %d of %d points (every state up to Δ = %g R); "
        "S₁/S₀ ≈ zΔ/(4R) (docs/saturation.md)" % (ok, len(s0), lo))

    def second(r):
        mm, zz, zc_ = S.num(r, "power_law_m"), S.num(r, "z_unpruned"), S.num(r, "z_c")
        h = h0_of(r["series"])
        if None in (mm, zz, zc_) or not h:
            return None
        return 2 * mm / (mm + 1) * (zz - zc_) / zz * 2 * h / r["value"] ** 2

    sec = point_means(S, [r for r in rows if r["series"].startswith("bridging")], second)
    small = sum(1 for v in sec.values() if v[0] <= 0.1)
    sec10 = {k: v for k, v in sec.items() if h0_of(k[1]) <= 0.1}
    small10 = sum(1 for v in sec10.values() if v[0] <= 0.1)
    wa = "yes" if 2 * small >= len(sec) else "no"
    wb = "yes" if 2 * small10 >= len(sec10) else "no"
    row("b4-second", "second term of (B.4) \"often (but not always) small\"", "often small",
        "small: at most 0.1 of the first term; often: at half of the points or more",
        "ratio %.3f to %.3f; at most 0.1 at %d of %d grid points with h0 > 0 (%d of %d with "
        "h0 ≤ 0.1 d)" % (min(v[0] for v in sec.values()), max(v[0] for v in sec.values()),
                         small, len(sec), small10, len(sec10)),
        readings(wa, wb), "small at fewer than half of the points, over every h0 and over "
        "h0 ≤ 0.1 d")
    f8 = S.fig_csv(directory, "fig8")
    v8 = {}
    for _, sr, x, y, e in f8:
        if not sr.endswith("slab"):
            st, h = sr.rsplit(" h0/d=", 1)
            v8[(st, float(h), round(x, 6))] = (y, e)
    ok = n = 0
    for (st, h, x) in v8:
        if h == 0:
            a, b_, c = v8[(st, 0.0, x)][0], v8[(st, 0.01, x)][0], v8[(st, 0.05, x)][0]
            n += 2
            ok += (b_ < a) + (c < b_)
    at = [(v8[(st, 0.0, 0.03)], st) for st, h, x in v8 if h == 0 and x == 0.03]
    spread = max(a[0][0] for a in at) / min(a[0][0] for a in at) - 1
    sd = max(a[0][1] for a in at)
    row("fig8", "⟨k_t⟩/⟨k_n⟩ smaller for larger h0, varies with the state (Fig. 8)", "yes",
        "all (h0 0 → 0.01 → 0.05 d at every a/d, 8 states); the states differ by more than "
        "the sample std", "state 4 at a/d 0.03, 0.3: h0 0: %.3f, %.3f; h0 0.05 d: %.3f, %.3f; "
        "states at a/d 0.03, h0 0: %.3f–%.3f (std ≤ %.4f)" % (
            v8[("state 4", 0.0, 0.03)][0], v8[("state 4", 0.0, 0.3)][0],
            v8[("state 4", 0.05, 0.03)][0], v8[("state 4", 0.05, 0.3)][0],
            min(a[0][0] for a in at), max(a[0][0] for a in at), sd),
        worst(everywhere(ok, n), "yes" if spread * min(a[0][0] for a in at) > sd else "no"),
        "smaller at %d of %d steps; the states spread by %s" % (ok, n, pct(spread)))
    f7 = S.fig_csv(directory, "fig7")
    k = defaultdict(list)
    for pnl, sr, x, y, e in f7:
        if not sr.endswith("slab"):
            k[(pnl[:3], sr)].append((x, y))
    pn = {sr: loglog_slope(v) for (p, sr), v in k.items() if p == "(a)"}
    pt = {sr: loglog_slope(v) for (p, sr), v in k.items() if p == "(b)"}
    wn = worst(*[approx(x, 1.0)[0] for x in pn.values()])
    p0 = [x for sr, x in pn.items() if sr.endswith("h0/d=0")]
    p5 = [x for sr, x in pn.items() if sr.endswith("h0/d=0.05")]
    row("fig7-linear", "⟨k_n⟩ grows almost linearly with a (Fig. 7a)", "almost linear",
        "≈ (exponent p of ⟨k_n⟩ ∝ a^p over a/d 0.03–0.3 against 1, each state and h0)",
        "p %.3f–%.3f at h0 = 0, %.3f–%.3f at h0 = 0.05 d (%d series)" % (
            min(p0), max(p0), min(p5), max(p5), len(pn)),
        wn, "within 10 %% of 1 in %d of %d series; %s below 1 at the lowest" % (
            sum(1 for x in pn.values() if approx(x, 1.0)[0] == "yes"), len(pn),
            pct(1 - min(pn.values()))))
    ok = sum(1 for sr in pn if pt[sr] < pn[sr])
    row("fig7-sublinear", "⟨k_t⟩ more conspicuously sublinear than ⟨k_n⟩ (Fig. 7b)",
        "slower", "all (exponent of ⟨k_t⟩ below that of ⟨k_n⟩, each series)",
        "exponent of ⟨k_t⟩ %.3f–%.3f" % (min(pt.values()), max(pt.values())),
        everywhere(ok, len(pn)), "lower in %d of %d series" % (ok, len(pn)))
    kk = {}
    for (p, sr), v in k.items():
        if p == "(a)":
            st, h = sr.rsplit(" h0/d=", 1)
            for x, y in v:
                kk[(st, float(h), round(x, 6))] = y
    ok = n = 0
    for (st, h, x), y in kk.items():
        if h == 0:
            n += 2
            ok += (kk[(st, 0.01, x)] < y) + (kk[(st, 0.05, x)] < kk[(st, 0.01, x)])
    row("fig7-softer", "bonds softer on average for larger h0 (Fig. 7)", "softer",
        "all (⟨k_n⟩ at h0 0 → 0.01 → 0.05 d, every a/d, 8 states)",
        "state 4 at a/d 0.15: ⟨k_n⟩/(Ẽ_g R) %.4f, %.4f, %.4f" % tuple(
            kk[("state 4", h, 0.15)] for h in (0.0, 0.01, 0.05)),
        everywhere(ok, n), "lower at %d of %d steps" % (ok, n))


def series_interp(points, s):
    pts = sorted(points)
    return next((y0 + (y1 - y0) * (s - x0) / (x1 - x0) for (x0, y0), (x1, y1)
                 in zip(pts, pts[1:]) if x0 <= s <= x1 and x1 > x0), None)


def moduli(S, rows, directory, runs):
    br = [r for r in rows if r["series"].startswith("bridging")]
    coat = [r for r in rows if r["series"] == "coating"]
    g1 = point_means(S, br, lambda r: S.ratio(r, "shear_pa", "c0_0.shear_pa"))
    k1 = point_means(S, br, lambda r: S.ratio(r, "bulk_pa", "c0_0.bulk_pa"))
    zs = point_means(S, br, lambda r: S.num(r, "z_star"))
    dom = [key for key in g1 if zs[key][0] >= 5.5 or key[2] < 0.1]
    ok = sum(1 for key in dom if g1[key][0] <= 1.06 and k1[key][0] <= 1.01)
    hi55 = max((g1[key][0], key) for key in dom if zs[key][0] >= 5.5)
    hia = max((g1[key][0], key) for key in dom if key[2] < 0.1)
    row("fig9-negligible", "**Moduli (sections 3.4, 4)**: angular stiffness negligible for "
        "well-connected networks and/or small a (Fig. 9)", "negligible",
        "all (negligible: K1/K0 ≤ 1.01 and G1/G0 ≤ 1.06, the paper's own figures for coating; "
        "well connected: z* ≥ 5.5, small a: α < 0.1, the Conclusions' bounds)",
        "z* ≥ 5.5: G1/G0 up to %.3f (%s, α %g, z* %.2f); α < 0.1: up to %.3f (%s, z* %.2f)" % (
            hi55[0], hi55[1][0], hi55[1][2], zs[hi55[1]][0], hia[0], hia[1][0],
            zs[hia[1]][0]), everywhere(ok, len(dom)),
        "negligible at %d of %d bridging points" % (ok, len(dom)))
    dom2 = [key for key in g1 if zs[key][0] < 5.5 and key[2] >= 0.1]
    ok2 = sum(1 for key in dom2 if g1[key][0] > 1.06)
    row("concl-c0", "… it influences the moduli provided z < 5.5 and a ≳ R/10 (Conclusions)",
        "z < 5.5, a ≳ 0.1 R", "all (G1/G0 > 1.06 at z* < 5.5 and α ≥ 0.1)",
        "G1/G0 %.3f–%.3f there" % (min(g1[key][0] for key in dom2),
                                   max(g1[key][0] for key in dom2)),
        everywhere(ok2, len(dom2)), "above 1.06 at %d of %d points" % (ok2, len(dom2)))
    s6 = {key[2]: v for key, v in g1.items() if key[:2] == ("state 6", "bridging h0/d=0")}
    r04 = runs["runs"]["state6-alpha-0.4"]["output"]
    wa = "yes" if s6[0.2][0] > 2 else "no"
    wb = "yes" if r04["g1_over_g0c"] > 2 else "no"
    row("g-doubled", "G of poorly coordinated networks more than doubled for a/R = 0.2",
        "> 2", "the bound, on the least coordinated state (6, h0 = 0, z* 4.52), read as "
        "a/R = 0.2 or as a/d = 0.2 (α 0.4, the paper's Fig. 9 colours a/d)",
        "G1/G0 %.3f ± %.3f at α 0.2, %.3f ± %.3f at α 0.4, %.3f ± %.3f at α 0.45" % (
            s6[0.2][0], s6[0.2][1], r04["g1_over_g0c"], r04["g1_over_g0c_std"],
            s6[0.45][0], s6[0.45][1]),
        readings(wa, wb), "%s as printed, %s read as a/d%s" % (
            wa, wb, " (2 is within one sample standard deviation)"
            if abs(r04["g1_over_g0c"] - 2) < r04["g1_over_g0c_std"] else ""))
    ok = sum(1 for key in k1 if k1[key][0] - 1 < g1[key][0] - 1)
    top = max((v[0], key) for key, v in k1.items())
    at_small = zs[top[1]][0] < 5.5 and top[1][2] >= 0.1
    row("k-slight", "K slightly c0-dependent, at small z* and large a", "small",
        "all (K1/K0 − 1 below G1/G0 − 1 at every bridging point; the largest K1/K0 at "
        "z* < 5.5, α ≥ 0.1)", "K1/K0 up to %.3f ± %.3f (%s, α %g, z* %.2f)" % (
            top[0], k1[top[1]][1], top[1][0], top[1][2], zs[top[1]][0]),
        worst(everywhere(ok, len(k1)), "yes" if at_small else "no"),
        "below G's at %d of %d points" % (ok, len(k1)))
    k1c = point_means(S, coat, lambda r: S.ratio(r, "bulk_pa", "c0_0.bulk_pa"))
    g1c = point_means(S, coat, lambda r: S.ratio(r, "shear_pa", "c0_0.shear_pa"))
    s3 = [key for key in k1c if key[0] == "state 3"]
    okk = sum(1 for key in s3 if k1c[key][0] < 1.01)
    okg = sum(1 for key in s3 if g1c[key][0] <= 1.06)
    row("coating-s3", "coating, state 3: K1/K0 below 1.01, G1/G0 not above 1.06 over the "
        "whole range of Δ", "< 1.01, ≤ 1.06", "all (the 6 values of Δ)",
        "K1/K0 %.4f–%.4f, G1/G0 %.4f–%.4f" % (
            min(k1c[key][0] for key in s3), max(k1c[key][0] for key in s3),
            min(g1c[key][0] for key in s3), max(g1c[key][0] for key in s3)),
        worst(everywhere(okk, len(s3)), everywhere(okg, len(s3))),
        "K1/K0 below 1.01 at %d of %d Δ, G1/G0 at most 1.06 at %d of %d" % (
            okk, len(s3), okg, len(s3)))
    ok = sum(1 for key in k1c if k1c[key][0] < 1.01 and g1c[key][0] <= 1.06)
    by = {p: max(g1c[key][0] for key in g1c if key[0] == p) for p in {k[0] for k in g1c}}
    row("coating-c0", "angular stiffness does not affect coating (Abstract, Conclusions)",
        "does not affect", "all (K1/K0 < 1.01 and G1/G0 ≤ 1.06 as for state 3, every state "
        "and Δ)", "G1/G0 up to " + ", ".join("%.3f (%s)" % (by[p], p) for p in sorted(by)),
        everywhere(ok, len(k1c)), "within both bounds at %d of %d points" % (ok, len(k1c)))
    kk0 = point_means(S, rows, lambda r: S.num(r, "k_over_k0"))
    gg0 = point_means(S, rows, lambda r: S.num(r, "g_over_g0"))
    k4 = max((v[0], key) for key, v in kk0.items() if key[0] == "state 4")
    g4 = max((v[0], key) for key, v in gg0.items() if key[0] == "state 4")
    k3 = max((v[0], key) for key, v in kk0.items() if key[0] == "state 3")
    r4 = runs["runs"]["state4-h0-0.2"]["output"]
    w = "yes" if max(k4[0], g4[0], r4["k_over_k0"], r4["g_over_g0"]) > 50 else "no"
    row("fig10-50", "K/K0, G/G0 (to the uncemented pack, 100 kPa) rise to more than 50 "
        "(Fig. 10, state 4)", "> 50", "the bound, on state 4 (the figure's state)",
        "state 4: K/K0 up to %.1f, G/G0 up to %.1f (α 0.6, h0 0.15 d); at h0 0.2 d, the "
        "largest cempack accepts: %.1f ± %.1f, %.1f ± %.1f; state 3: K/K0 up to %.1f" % (
            k4[0], g4[0], r4["k_over_k0"], r4["k_over_k0_std"], r4["g_over_g0"],
            r4["g_over_g0_std"], k3[0]), w,
        "state 4 stays below 50; only state 3 passes it")
    h00 = [r for r in rows if r["series"] == "bridging h0/d=0" and r["value"] == 0.06]
    words = []
    cells = []
    hyd_off = []
    for p in sorted({r["pack"] for r in h00}):
        pr = [r for r in h00 if r["pack"] == p]
        b = S.mean_std([S.b_eq18(r, p) for r in pr])[0]
        punch = [S.ratio(r, "bulk_rigid_punch_pa", "bulk_uncemented_pa") for r in pr]
        hyd = S.mean_std([S.num(r, "k_over_k0") for r in pr])[0]
        hyd_off.append(hyd / (0.06 / b))
        if all(x is not None for x in punch):
            kp = S.mean_std(punch)[0]
            wp, op = approx(kp, 0.06 / b)
            words.append(wp)
            cells.append("%s: a/b %.2f, K^punch/K0 %.2f (%s off), K/K0 %.2f" % (
                p, 0.06 / b, kp, pct(op), hyd))
        else:
            cells.append("%s: a/b %.2f, K/K0 %.2f" % (p, 0.06 / b, hyd))
    row("k-ab", "K/K0 ≈ a/b at fixed z with rigid-punch bonds (Conclusions)", "≈ a/b",
        "≈ (K with rigid-punch bonds over K0 at α 0.06, h0 0 (z = z_c), b of eq. 18; the "
        "states with rigid-punch solves)", "; ".join(cells), worst(*words),
        "with rigid-punch bonds; with hydrate bonds (K/K0)/(a/b) is %.2f to %.2f" % (
            min(hyd_off), max(hyd_off)))
    f10 = S.fig_csv(directory, "fig10")
    ser = defaultdict(list)
    for pnl, sr, x, y, e in f10:
        if not sr.endswith("slab"):
            ser[(pnl[:3], sr)].append((x, y))
    cs = sorted(x for x, _ in ser[("(a)", "coating")])
    bridges = sorted(sr for p, sr in ser if p == "(a)" and sr != "coating")
    spreads = []
    for pnl in ("(a)", "(b)"):
        for s in cs:
            v = [series_interp(ser[(pnl, sr)], s) for sr in bridges]
            v = [x for x in v if x is not None]
            if len(v) >= 2:
                spreads.append((pnl, s, max(v) / min(v) - 1))
    ok = sum(1 for _, _, d in spreads if d > 0.10)
    kt = {sr: series_interp(ser[("(a)", sr)], cs[-1]) for sr in bridges}
    row("fig10-sat", "saturation alone does not fix the moduli: they depend on a and h0 "
        "(Fig. 10)", "depend", "all (at each S of the coating series, K and G of the "
        "bridging series differ by more than 10 %)",
        "K at S %.3f: %s GPa" % (cs[-1], ", ".join("%.2f (h0 %s d)" % (kt[sr], sr.split("=")[1])
                                                    for sr in bridges if kt[sr] is not None)),
        everywhere(ok, len(spreads)), "spread %s–%s over %d (S, modulus) points" % (
            pct(min(d for _, _, d in spreads)), pct(max(d for _, _, d in spreads)),
            len(spreads)))
    ch = []
    for pnl in ("(a)", "(b)"):
        for s in [0.05, 0.1, 0.15, 0.2] + cs[-1:]:
            a = series_interp(ser[(pnl, "bridging h0/d=0.05")], s)
            b = series_interp(ser[(pnl, "bridging h0/d=0.1")], s)
            c = series_interp(ser[(pnl, "bridging h0/d=0.15")], s)
            if None not in (a, b, c):
                ch.append((pnl, s, c / b - 1, b / a - 1))
    ok = sum(1 for _, _, d, _ in ch if abs(d) <= 0.10)
    row("fig10-h0", "… except perhaps for large bonding distances, h0 > 0.1 d (Fig. 10)",
        "little h0 dependence above 0.1 d", "all (K and G at S 0.05, 0.1, 0.15, 0.2 and "
        "the coating's largest S: from h0 0.1 to 0.15 d within 10 %)",
        "from h0 0.1 to 0.15 d: K %+.1f to %+.1f %%, G %+.1f to %+.1f %%; from 0.05 to "
        "0.1 d: K %+.1f to %+.1f %%, G %+.1f to %+.1f %%" % tuple(
            100 * f(d[i] for d in ch if d[0] == p) for i in (2, 3) for p in ("(a)", "(b)")
            for f in (min, max)),
        everywhere(ok, len(ch)), "within 10 %% at %d of %d points" % (ok, len(ch)))
    pairs = []
    for pnl in ("(a)", "(b)"):
        for s, y in sorted(ser[(pnl, "coating")]):
            for sr in bridges:
                b = series_interp(ser[(pnl, sr)], s)
                if b is not None:
                    pairs.append(y / b - 1)
    ok = sum(1 for d in pairs if d < -0.10)
    row("fig10-coating", "coating gives much smaller moduli at a given S (Fig. 10)",
        "much smaller", "all (coating K, G more than 10 % below every bridging series at "
        "the same S)", "coating over bridging at the same S: %s to %s" % (
            "%+.1f %%" % (100 * min(pairs)), "%+.1f %%" % (100 * max(pairs))),
        everywhere(ok, len(pairs)), "more than 10 %% below at %d of %d (S, series) pairs" % (
            ok, len(pairs)))
    km = point_means(S, br, lambda r: S.num(r, "bulk_pa"))
    gm = point_means(S, br, lambda r: S.num(r, "shear_pa"))

    def over2(p, pred):
        out = []
        for (pk, sr, v), (k, _, _) in km.items():
            if pk == p and pred(sr, v) and ("state 2", sr, v) in km:
                out.append((sr, v, k / km[("state 2", sr, v)][0],
                            gm[(pk, sr, v)][0] / gm[("state 2", sr, v)][0]))
        return out

    r8 = over2("state 8", lambda sr, v: True)
    ok = sum(1 for _, _, a, b in r8 if a >= 1.1 and b >= 1.1)
    low = min(r8, key=lambda t: t[2])
    row("fig11-10mpa", "pre-cementation pressure stiffens: notable at 10 MPa whatever the "
        "parameters (Fig. 11)", "notable", "all (state 8 over state 2, K and G, at least "
        "× 1.1 at every bridging point)", "K × %.2f–%.2f, G × %.2f–%.2f (lowest at %s, α %g)"
        % (min(t[2] for t in r8), max(t[2] for t in r8), min(t[3] for t in r8),
           max(t[3] for t in r8), low[0], low[1]),
        everywhere(ok, len(r8)), "at least × 1.1 at %d of %d points" % (ok, len(r8)))
    r7 = over2("state 7", lambda sr, v: h0_of(sr) == 0 or v <= 0.1)
    ok = sum(1 for _, _, a, b in r7 if a >= 1.1 and b >= 1.1)
    r7b = [t for t in r7 if h0_of(t[0]) == 0 and t[1] <= 0.1]
    okb = sum(1 for _, _, a, b in r7b if a >= 1.1 and b >= 1.1)
    wa, wb = everywhere(ok, len(r7)), everywhere(okb, len(r7b))
    row("fig11-1mpa", "… and at lower pressure (1 MPa) for small S and/or small range",
        "notable", "all (state 7 over state 2, K and G at least × 1.1), \"and/or\" read as "
        "h0 = 0 or α ≤ 0.1, or as h0 = 0 and α ≤ 0.1",
        "K × %.2f–%.2f, G × %.2f–%.2f (or); K × %.2f–%.2f, G × %.2f–%.2f (and)" % (
            min(t[2] for t in r7), max(t[2] for t in r7), min(t[3] for t in r7),
            max(t[3] for t in r7), min(t[2] for t in r7b), max(t[2] for t in r7b),
            min(t[3] for t in r7b), max(t[3] for t in r7b)),
        readings(wa, wb), "at least × 1.1 at %d of %d points (or), %d of %d (and)" % (
            ok, len(r7), okb, len(r7b)))
    egt = 70e9 / (1 - 0.3 ** 2)
    fits = {}
    for key, name in (("bulk_pa", "K"), ("shear_pa", "G")):
        pts = [(S.num(r, "z") * S.num(r, "phi"), 2 * S.num(r, key) / egt / S.num(r, "kn_mean_egr"))
               for r in rows]
        n = len(pts)
        mx = sum(x for x, _ in pts) / n
        my = sum(y for _, y in pts) / n
        b = sum((x - mx) * (y - my) for x, y in pts) / sum((x - mx) ** 2 for x, _ in pts)
        a = my - b * mx
        res = [abs(y - (a + b * x)) / (a + b * x) for x, y in pts]
        fits[name] = (math.sqrt(sum(e * e for e in res) / n), max(res))
    row("fig12-line", "all data near one nearly linear curve, K d/⟨k_n⟩ against zΦ (Fig. 12)",
        "one curve", "≈ (rms relative scatter about one least-squares line, every row, "
        "against 0)", "rms %s, max %s" % (pct(fits["K"][0]), pct(fits["K"][1])),
        near_zero(fits["K"][0]), "")
    row("fig12-g", "more scatter for G (Fig. 12)", "more", "the comparison",
        "G d/⟨k_n⟩: rms %s, max %s" % (pct(fits["G"][0]), pct(fits["G"][1])),
        "yes" if fits["G"][0] > fits["K"][0] else "no", "")
    gd = point_means(S, br, lambda r: 2 * S.num(r, "shear_pa") / egt / S.num(r, "kn_mean_egr"))
    steps = ok = 0
    for (p, sr) in {(k[0], k[1]) for k in gd}:
        keys = sorted(k for k in gd if k[:2] == (p, sr))
        if zs[keys[0]][0] >= 5.5:
            continue
        for a, b in zip(keys, keys[1:]):
            steps += 1
            ok += gd[b][0] > gd[a][0]
    row("fig12-large-a", "G d/⟨k_n⟩ systematically larger for larger a at small zΦ (Fig. 12)",
        "larger", "all (G d/⟨k_n⟩ rises with α at each step, bridging series with z* < 5.5)",
        "rises at %d of %d steps" % (ok, steps), everywhere(ok, steps), "")
    lo_, hi_ = lo_hi(point_means(S, rows, lambda r: S.num(r, "g_over_k")))
    wl, ol = approx(lo_, 0.6)
    wh, oh = in_range(hi_, 1.1, 1.15)
    row("gk", "G/K from about 0.6 to 1.1 or 1.15 (Fig. 13)", "≈ 0.6 – 1.1–1.15",
        "≈ (low end); range (top)", "c0 = 1: %.3f to %.3f" % (lo_, hi_), worst(wl, wh),
        "low end %s off 0.6; top %s below 1.1" % (pct(ol), pct(oh)))
    lo_, hi_ = lo_hi(point_means(S, rows, lambda r: S.num(r, "poisson")))
    wh, oh = approx(hi_, 0.25)
    wl, ol = in_range(lo_, 0.08, 0.1)
    row("nu", "ν* from about 0.25 down to 0.08–0.1 (Fig. 13)", "≈ 0.25 – 0.08–0.1",
        "≈ (top); range (low end)", "%.3f down to %.3f" % (hi_, lo_), worst(wl, wh),
        "top %s off 0.25; low end %s above 0.1, the same points as G/K's top" % (
            pct(oh), pct(ol)))
    gk1 = point_means(S, br, lambda r: S.ratio(r, "shear_pa", "bulk_pa"))
    gk0 = point_means(S, br, lambda r: S.ratio(r, "c0_0.shear_pa", "c0_0.bulk_pa"))
    cells, words = [], []
    for p in sorted({k[0] for k in gk0}):
        keys = sorted(k for k in gk0 if k[:2] == (p, "bridging h0/d=0"))
        if zs[keys[0]][0] >= 5.5:
            continue
        d1 = gk1[keys[-1]][0] / gk1[keys[0]][0] - 1
        d0 = gk0[keys[-1]][0] / gk0[keys[0]][0] - 1
        words.append(near_zero(d0))
        cells.append("%s %+.1f %% → %+.1f %%" % (p, 100 * d1, 100 * d0))
    row("gk-c0", "at small zΦ the spread of G/K with a vanishes with c0 = 0 (Fig. 13b)",
        "vanishes", "≈ 0 (G/K at α 0.6 over α 0.06 − 1, h0 = 0, states with z* < 5.5)",
        "c0 = 1 → c0 = 0: " + "; ".join(cells), worst(*words),
        "the rise with a goes; a fall of 10–12 % with a is left")
    kv0 = point_means(S, br, lambda r: S.ratio(r, "c0_0.bulk_pa", "bulk_voigt_pa"))
    gv0 = point_means(S, br, lambda r: S.ratio(r, "c0_0.shear_pa", "shear_voigt_pa"))
    spread = {}
    for name, m in (("K", kv0), ("G", gv0)):
        for (p, sr) in {k[:2] for k in m}:
            v = [m[k][0] for k in m if k[:2] == (p, sr)]
            spread[(name, p, sr)] = (max(v) / min(v) - 1, min(v), max(v))
    wk = worst(*[near_zero(v[0]) for k, v in spread.items() if k[0] == "K"])
    wg = worst(*[near_zero(v[0]) for k, v in spread.items() if k[0] == "G"])
    nk = sum(1 for k, v in spread.items() if k[0] == "K" and v[0] <= 0.10)
    ng = sum(1 for k, v in spread.items() if k[0] == "G" and v[0] <= 0.10)
    ns = sum(1 for k in spread if k[0] == "K")
    tk = max((v, k) for k, v in spread.items() if k[0] == "K")
    tg = max((v, k) for k, v in spread.items() if k[0] == "G")
    g6 = spread[("G", "state 6", "bridging h0/d=0")]
    row("fig16", "with c0 = 0, moduli at the same z* and ⟨k_n⟩ close together: common "
        "K/K^V, G/G^V whatever a (Fig. 16)", "common values", "≈ 0 (max/min − 1 over α "
        "of K/K^V and G/G^V, c0 = 0, each bridging state and h0)",
        "G/G^V %.3f–%.3f over α on state 6, h0 0; largest spread G %s (%s, %s), K %s (%s, %s)"
        % (g6[1], g6[2], pct(tg[0][0]), tg[1][1], tg[1][2], pct(tk[0][0]), tk[1][1],
           tk[1][2]), worst(wk, wg), "within 10 %% for K in %d, for G in %d of %d series" % (
               nk, ng, ns))


def estimates(S, rows, directory):
    br = [r for r in rows if r["series"].startswith("bridging")]
    zs = point_means(S, rows, lambda r: S.num(r, "z_star"))
    parts = []
    for ref, label in (("stiff_cement", "rigid"), ("rigid_punch", "punch")):
        for key, name in (("bulk", "K"), ("shear", "G")):
            m = point_means(S, br, lambda r, key=key, ref=ref: S.ratio(
                r, key + "_pa", "%s_%s_pa" % (key, ref)))
            parts.append((ref, name, label, m))
    cells, words = [], []
    for ref, name, label, m in parts:
        ok = sum(1 for v in m.values() if 0.6 <= v[0] <= 0.9)
        w = everywhere(ok, len(m))
        if ref == "stiff_cement":
            words.append("%s %s" % (name, w))
        cells.append("%s/%s^%s %.3f–%.3f (in the band at %d of %d)" % (
            name, name, label, min(v[0] for v in m.values()), max(v[0] for v in m.values()),
            ok, len(m)))
    row("fig14", "moduli 10–40 % below the stiff-cement reference (Fig. 14, states 1, 3, 5)",
        "10–40 %", "all (every α and h0: the ratio in 0.6–0.9; judged on the stiff cement, "
        "the paper's Fig. 14; the rigid punch of eqs. 7, 11 beside it)", "; ".join(cells),
        worst(*[w.split()[1] for w in words]), "stiff cement: " + ", ".join(words))
    cells, words = [], []
    for ref, name, label, m in parts:
        sub = {k: v for k, v in m.items() if k[2] <= 0.2 and h0_of(k[1]) <= 0.03}
        ok = sum(1 for v in sub.values() if v[0] >= 0.75)
        if ref == "stiff_cement":
            words.append("%s %s" % (name, everywhere(ok, len(sub))))
        low = min(sub.items(), key=lambda kv: kv[1][0])
        cells.append("%s/%s^%s ≥ %.3f (%s, α %g, %s); within 25 %% at %d of %d" % (
            name, name, label, low[1][0], low[0][0], low[0][2], low[0][1], ok, len(sub)))
    row("fig14-small", "… within 20 or 25 % for a/R ≤ 0.2, h0/d ≤ 0.03 (Fig. 14)", "20–25 %",
        "all (ratio ≥ 0.75 at every α ≤ 0.2, h0 ≤ 0.03 d; stiff cement judged)",
        "; ".join(cells), worst(*[w.split()[1] for w in words]),
        "stiff cement: " + ", ".join(words))
    kv = point_means(S, rows, lambda r: S.num(r, "k_over_kv"))
    gv = point_means(S, rows, lambda r: S.num(r, "g_over_gv"))
    keys = sorted(kv)
    rk = spearman([zs[k][0] for k in keys], [kv[k][0] for k in keys])
    rg = spearman([zs[k][0] for k in keys], [gv[k][0] for k in keys])

    def rho(x):
        return "yes" if x >= 0.9 else "partly" if x >= 0.7 else "no"
    row("fig15", "K/K^V, G/G^V set mainly by z*, farther from 1 at small z* (Fig. 15)",
        "yes", "rank correlation with z* over every grid point: yes ≥ 0.9, partly ≥ 0.7",
        "K/K^V %.3f–%.3f, ρ = %.3f; G/G^V %.3f–%.3f, ρ = %.3f" % (
            min(v[0] for v in kv.values()), max(v[0] for v in kv.values()), rk,
            min(v[0] for v in gv.values()), max(v[0] for v in gv.values()), rg),
        worst(rho(rk), rho(rg)), "K %s, G %s: at small z* G/G^V also depends on a (angular "
        "stiffness; row V:fig16 sets c0 = 0)" % (rho(rk), rho(rg)))
    lowk = min(kv.items(), key=lambda kv_: kv_[1][0])
    w, o = approx(1 / lowk[1][0] - 1, 0.25)
    row("kv-25", "K^V overestimates K by about 25 % at small z* (section 4.1)", "≈ 25 %", "≈",
        "K^V/K − 1 up to %s (K/K^V %.3f ± %.3f, %s, z* %.2f)" % (
            pct(1 / lowk[1][0] - 1), lowk[1][0], lowk[1][1], lowk[0][0], zs[lowk[0]][0]), w,
        "%s off" % pct(o))
    lowg = min(gv.items(), key=lambda kv_: kv_[1][0])
    gv0 = point_means(S, rows, lambda r: S.ratio(r, "c0_0.shear_pa", "shear_voigt_pa"))
    low0 = min(gv0.items(), key=lambda kv_: kv_[1][0])
    w, o = approx(1 / lowg[1][0], 3.0)
    w0, o0 = approx(1 / low0[1][0], 3.0)
    row("gv-3", "G^V overestimates G by a factor as large as 3 (section 4.1)", "3×",
        "≈ (largest G^V/G, c0 = 1 as in Fig. 15; c0 = 0 beside)",
        "G^V/G up to %.2f (c0 = 1, G/G^V %.3f ± %.3f), %.2f (c0 = 0, %.3f ± %.3f)" % (
            1 / lowg[1][0], lowg[1][0], lowg[1][1], 1 / low0[1][0], low0[1][0], low0[1][1]),
        w, "%s off with c0 = 1; %s with c0 = 0 (%s off)" % (pct(o), w0, pct(o0)))
    h00 = [r for r in rows if r["series"] == "bridging h0/d=0"]
    zt = point_means(S, h00, lambda r: 1 / (S.num(r, "kr_over_k") * S.num(r, "k_over_kv"))
                     if S.num(r, "kr_over_k") and S.num(r, "k_over_kv") else None)
    by = defaultdict(list)
    for k, v in zt.items():
        by[k[0]].append(v[0])
    row("z-tilde", "Z̃ ≈ ⟨F_N²⟩/⟨F_N⟩², typically of order 1.5 (section 4.2)", "of order 1.5",
        "order (K^V/K^R at h0 = 0, i.e. Z̃ when z = z_c, each state)",
        ", ".join("%s %.3f–%.3f" % (p, min(v), max(v)) for p, v in sorted(by.items())),
        worst(*[of_order(x, 1.5)[0] for v in by.values() for x in v]), "")
    d = point_means(S, h00, lambda r: 1 - S.num(r, "kr_over_k") * S.num(r, "k_over_kv")
                    if S.num(r, "kr_over_k") and S.num(r, "k_over_kv") else None)
    ws = [("yes" if 0.15 <= v[0] <= 0.8 else "partly" if 0.075 <= v[0] <= 1.6 else "no")
          for v in d.values()]
    row("kr-kv", "K^R and K^V differ by of order 30–40 % at h0 = 0 (section 4.2)",
        "of order 30–40 %", "order (1 − K^R/K^V at every h0 = 0 point within a factor 2 of "
        "30–40 %)", "1 − K^R/K^V %s–%s" % (pct(min(v[0] for v in d.values())),
                                           pct(max(v[0] for v in d.values()))), worst(*ws),
        "within a factor 2 at %d of %d points; the smallest %s (%s)" % (
            ws.count("yes"), len(ws), pct(min(v[0] for v in d.values())),
            min(d.items(), key=lambda kv_: kv_[1][0])[0][0]))
    kr = point_means(S, h00, lambda r: S.num(r, "kr_over_k"))
    small = {k: v for k, v in kr.items() if zs[k][0] < 5.5}
    ws = [approx(v[0], 1.0)[0] for v in small.values()]
    by = defaultdict(list)
    for k, v in small.items():
        by[k[0]].append(v[0])
    row("kr-close", "K^R close to K at small z*, where Voigt's error is largest (Fig. 17)",
        "close", "≈ (K^R/K against 1, h0 = 0 on the states with z* < 5.5)",
        ", ".join("%s %.3f–%.3f" % (p, min(v), max(v)) for p, v in sorted(by.items())),
        worst(*ws), "close (within 10 %%) at %d of %d points (%s)" % (
            sum(1 for w in ws if w == "yes"), len(ws), ", ".join(sorted(
                {k[0] for k, v in small.items() if approx(v[0], 1.0)[0] == "yes"})) or "none"))
    zz = point_means(S, rows, lambda r: S.num(r, "z"))
    krall = point_means(S, rows, lambda r: S.num(r, "kr_over_k"))
    big = [k for k in krall if zz[k][0] >= 8]
    ok = sum(1 for k in big if krall[k][0] <= 0.75)
    row("kr-below", "K^R well below K at large S and large z (Fig. 17)", "well below",
        "all (K^R/K ≤ 0.75 wherever z ≥ 8, the paper's largest z)",
        "K^R/K %.3f–%.3f where z ≥ 8" % (min(krall[k][0] for k in big),
                                         max(krall[k][0] for k in big)),
        everywhere(ok, len(big)), "at %d of %d points" % (ok, len(big)))
    rel = []
    for key in ("bulk_pa", "shear_pa"):
        for k, v in point_means(S, rows, lambda r, key=key: S.num(r, key)).items():
            if v[2] > 1:
                rel.append((v[1] / v[0], key, k))
    top = max(rel)
    w = "yes" if top[0] <= 0.05 else "partly" if top[0] <= 0.10 else "no"
    row("fluct", "relative sample-to-sample fluctuations at most a few 10⁻² (section 3.1)",
        "a few 10⁻²", "at most 5 × 10⁻² (partly 10 × 10⁻²), the largest over K and G",
        "std/mean up to %.4f (%s, %s, %s %g)" % (
            top[0], "K" if top[1] == "bulk_pa" else "G", top[2][0], top[2][1], top[2][2]),
        w, "")


def dvorkin_nur(S, rows, dn_k, dn_ii):
    """Fig. 18 in two readings: (i) DN fed a₀ of the actual Δ (S₀), as the grid's keys;
    (ii) DN fed the measured S, inverted for a through eq. (B.6) and eq. (15)
    (`cempack dn --eq15`)."""
    res = {}
    for p in ("state 4", "state 3"):
        pc = [r for r in rows if r["pack"] == p and r["series"] == "coating"]
        vals = sorted({r["value"] for r in pc})
        at = lambda v: [r for r in pc if r["value"] == v]
        zmin = S.mean_std([S.num(r, "z_c") / (1 - S.num(r, "x0")) for r in at(vals[0])])[0]
        zmax = S.mean_std([S.num(r, "z_star") for r in at(vals[-1])])[0]
        for v in vals:
            rs = at(v)
            s = S.mean_std([S.num(r, "saturation") for r in rs])[0]
            ki = [S.num(r, "bulk_dn_zc_pa") / S.num(r, "z_c") / S.num(r, "bulk_pa") for r in rs]
            gi = [S.num(r, "shear_dn_zc_pa") / S.num(r, "z_c") / S.num(r, "shear_pa") for r in rs]
            kii, gii, aii = dn_ii[(p, v)]  # summarise.fig18_table's reading (ii)
            m = lambda x: S.mean_std(x)[0]
            res[(p, v)] = dict(s=s, zmin=zmin, zmax=zmax, ki=m(ki), gi=m(gi), kii=kii,
                               gii=gii, a_i=S.mean_std([S.num(r, "dn_alpha") for r in rs])[0],
                               a_ii=aii)
    pts = sorted(res.items(), key=lambda kv: (kv[0][0] != "state 4", kv[0][1]))
    big = [(k, v) for k, v in pts if v["s"] >= 0.15]
    oki = sum(1 for _, v in big if v["ki"] * v["zmin"] < 1)
    okii = sum(1 for _, v in big if v["kii"] * v["zmin"] < 1)
    wi, wii = everywhere(oki, len(big)), everywhere(okii, len(big))
    t3 = res[("state 3", max(v for p, v in res if p == "state 3"))]
    row("dn-zmin", "DN with z_min: K too small for S ≥ 0.15 (Fig. 18)", "< 1",
        "all (states 3, 4, S ≥ 0.15); two readings of DN's bond radius (below)",
        "K_DN(z_min)/K there: (i) a₀ of Δ %.3f–%.3f, (ii) a from the measured S %.3f–%.3f; "
        "state 3, Δ 0.055 R: a %.4f (i), %.4f (ii), K_DN(z_min)/K %.3f (i), %.3f (ii)" % (
            min(v["ki"] * v["zmin"] for _, v in big), max(v["ki"] * v["zmin"] for _, v in big),
            min(v["kii"] * v["zmin"] for _, v in big), max(v["kii"] * v["zmin"] for _, v in big),
            t3["a_i"], t3["a_ii"], t3["ki"] * t3["zmin"], t3["kii"] * t3["zmin"]),
        "partly" if wi != wii else wi, "below 1 at %d of %d (i), %d of %d (ii)" % (
            oki, len(big), okii, len(big)))
    oki = sum(1 for _, v in pts if v["ki"] * v["zmax"] > 1)
    okii = sum(1 for _, v in pts if v["kii"] * v["zmax"] > 1)
    wi, wii = everywhere(oki, len(pts)), everywhere(okii, len(pts))
    row("dn-zmax", "DN with z_max overestimates K in all cases (Fig. 18)", "> 1",
        "all (states 3, 4, every Δ), both readings",
        "K_DN(z_max)/K %.3f–%.3f (i), %.3f–%.3f (ii)" % (
            min(v["ki"] * v["zmax"] for _, v in pts), max(v["ki"] * v["zmax"] for _, v in pts),
            min(v["kii"] * v["zmax"] for _, v in pts), max(v["kii"] * v["zmax"] for _, v in pts)),
        "partly" if wi != wii else wi, "above 1 at %d of %d (i), %d of %d (ii)" % (
            oki, len(pts), okii, len(pts)))

    def expect(k, g):
        below = k[0] == "state 3" and res[k]["s"] >= 0.2
        return (g < 1) if below else (g > 1)

    oki = sum(1 for k, v in pts if expect(k, v["gi"] * v["zmin"]))
    okii = sum(1 for k, v in pts if expect(k, v["gii"] * v["zmin"]))
    wi, wii = everywhere(oki, len(pts)), everywhere(okii, len(pts))
    s4 = res[("state 4", max(v for p, v in res if p == "state 4"))]
    row("dn-g", "DN's G overestimated even with z_min, except state 3 at S ≥ 0.2 (Fig. 18)",
        "> 1, except", "all (states 3, 4, every Δ: above 1, below 1 on state 3 at S ≥ 0.2), "
        "both readings", "G_DN(z_min)/G at the largest S: state 4 %.3f (i), %.3f (ii); "
        "state 3 %.3f (i), %.3f (ii)" % (s4["gi"] * s4["zmin"], s4["gii"] * s4["zmin"],
                                         t3["gi"] * t3["zmin"], t3["gii"] * t3["zmin"]),
        "partly" if wi != wii else wi, "as stated at %d of %d (i), %d of %d (ii)" % (
            oki, len(pts), okii, len(pts)))
    coat = [r for r in rows if r["series"] == "coating"]
    gdn = point_means(S, coat, lambda r: S.ratio(r, "shear_dn_pa", "shear_pa"))
    ok = sum(1 for v in gdn.values() if v[0] > 1)
    row("dn-g-network", "DN overestimates G (section 4.3, Conclusions)", "> 1",
        "all (coating, every state and Δ, C = the network's z*)", "G_DN/G %.3f–%.3f" % (
            min(v[0] for v in gdn.values()), max(v[0] for v in gdn.values())),
        everywhere(ok, len(gdn)), "above 1 at %d of %d points" % (ok, len(gdn)))
    if dn_k:
        kn = [t[0] for t in dn_k]
        kt = [t[1] for t in dn_k]
        dev = max(max(abs(x - 1) for x in kn), max(abs(x - 1) for x in kt))
        w, o = approx(dev, 0.5)
        row("dn-k", "DN's ⟨k_n⟩, ⟨k_t⟩ differ from ours by as much as 50 % (section 4.3)",
            "≤ 50 %", "≈ (the largest deviation of k^DN/k from 1, coating rows, DN at each row's z*, S₀)",
            "k^DN over our mean: k_n %.2f–%.2f, k_t %.2f–%.2f" % (
                min(kn), max(kn), min(kt), max(kt)), w, "largest %s, %s off 50 %%" % (
                pct(dev), pct(o)))
    zmin = {p: res[(p, min(v for q, v in res if q == p))]["zmin"] for p in ("state 3", "state 4")}
    zmax = {p: res[(p, max(v for q, v in res if q == p))]["zmax"] for p in ("state 3", "state 4")}
    ws = [approx(zmin["state 3"], 4.83), approx(zmin["state 4"], 5.86),
          approx(zmax["state 3"], 8.0), approx(zmax["state 4"], 8.0)]
    row("zmin-zmax", "z_min 4.83 (state 3), 5.86 (state 4); z_max close to 8 (section 4.3)",
        "4.83, 5.86; ≈ 8", "≈", "z_min %.2f, %.2f; z_max %.2f, %.2f" % (
            zmin["state 3"], zmin["state 4"], zmax["state 3"], zmax["state 4"]),
        worst(*[w for w, _ in ws]), "z_min of state 3 %s low (Table 1's rule: state 3 row)" % (
            pct(ws[0][1])))
    row_fixed("c0-footnote", "c0 between 0.8 and 1 (footnote 2)", "0.8–1", "—",
              "not computed (no pivoting-stiffness solver)", "not tested")


def single_runs(runs):
    """The stored single commands, as REPRODUCTION.md quotes them."""
    print("Single commands (runs.json, written by `summarise.py --run`; also %d Appendix A "
          "bond points, each with fit and slab):" % len(runs["scan"]))
    for vid, r in sorted(runs["runs"].items()):
        o = r["output"]
        print("  [%s] %s: %s" % (vid, r["command"], ", ".join(
            "%s %s" % (k, ("%.6g" % v) if isinstance(v, float) else v)
            for k, v in sorted(o.items()))))
    for a in ("0.45", "0.5", "0.6"):
        o = runs["runs"]["union-%s-0.1" % a]["output"]
        print("  default pack, α %s, h0 0.1 d: S %.4f, union %.4f ± %.5f, S/union − 1 %.2f %%"
              % (a, o["saturation"], o["saturation_union"], o["saturation_union_error"],
                 100 * (o["saturation"] / o["saturation_union"] - 1)))
    for a, h in (("0.6", "0.1"), ("0.2", "0.01")):
        base = runs["runs"]["fig14-%s-%s-hydrate" % (a, h)]["output"]
        st = runs["runs"]["fig14-%s-%s-stiff" % (a, h)]["output"]
        nu = runs["runs"]["fig14-%s-%s-stiff-nu" % (a, h)]["output"]
        print("  state 3 sample 0, α %s, h0 %s d: K/K^rigid %.3f (ν_c 0.125) → %.3f (ν_c 0.3), "
              "G/G^rigid %.3f → %.3f" % (a, h, base["bulk_pa"] / st["bulk_pa"],
                                         base["bulk_pa"] / nu["bulk_pa"],
                                         base["shear_pa"] / st["shear_pa"],
                                         base["shear_pa"] / nu["shear_pa"]))


def selftest():
    """The rules at their boundaries (run by tests/cli/reproduction_numbers.rs)."""
    assert approx(1.10, 1.0)[0] == "yes" and approx(1.1001, 1.0)[0] == "partly"
    assert approx(0.75, 1.0)[0] == "partly" and approx(0.7499, 1.0)[0] == "no"
    assert approx(-0.5, -0.5)[0] == "yes"
    assert near_zero(-0.10) == "yes" and near_zero(0.1001) == "partly"
    assert near_zero(0.25) == "partly" and near_zero(0.2501) == "no"
    assert in_range(0.1, 0.08, 0.1) == ("yes", 0.0)
    assert in_range(0.11, 0.08, 0.1)[0] == "partly" and in_range(0.1101, 0.08, 0.1)[0] == "no"
    assert in_range(0.072, 0.08, 0.1)[0] == "partly" and in_range(0.0719, 0.08, 0.1)[0] == "no"
    assert of_order(0.04, 0.02)[0] == "yes" and of_order(0.0099, 0.02)[0] == "partly"
    assert of_order(0.0049, 0.02)[0] == "no"
    assert of_order(0.06, 0.02)[0] == "partly"
    assert sigmas(2.0) == "yes" and sigmas(2.0003) == "partly" and sigmas(4.01) == "no"
    assert digits(0.10283, "0.103") == "yes" and digits(0.10249, "0.103") == "no"
    assert digits(0.8235, "0.824") == "yes" and digits(0.8234, "0.824") == "no"
    assert everywhere(5, 5) == "yes" and everywhere(3, 6) == "partly"
    assert everywhere(2, 6) == "no" and everywhere(0, 1) == "no"
    assert worst("yes", "partly", "yes") == "partly" and worst("no", "yes") == "no"
    assert readings("yes", "yes") == "yes" and readings("no", "no") == "no"
    assert readings("yes", "no") == "partly" and readings("partly", "no") == "partly"
    assert sig(2.0003) == "2.0003" and sig(1.46) == "1.46"
    assert abs(spearman([1, 2, 3, 4], [10, 20, 30, 40]) - 1) < 1e-12
    assert abs(spearman([1, 2, 3, 4], [4, 3, 2, 1]) + 1) < 1e-12
    assert abs(loglog_slope([(1, 2), (10, 20), (100, 200)]) - 1) < 1e-12
    print("verdicts selftest: ok")


if __name__ == "__main__":
    import sys
    if sys.argv[1:] == ["--selftest"]:
        selftest()
    else:
        sys.exit("usage: python3 docs/figures/verdicts.py --selftest "
                 "(the table is printed by summarise.py)")
