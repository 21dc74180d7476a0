//! Single-bond figures (no pack needed): Fig. 3 (k_n/k_n^R vs β_n) and Fig. 6 (k_t/k_n vs
//! a/d). Both show the Appendix A fit (lines) and the slab model of section 4 (markers).

use super::plot::{Figure, LegendEntry, Panel, Series};
use crate::bond::{BondGeometry, BondModel, BondModelKind, Shape, bond_stiffness};
use crate::material::Materials;

/// Values of b/a in Fig. 3a and Fig. 6a (b = 0: dotted curve of the paper, the
/// rigid-punch-on-a-point case).
pub const B_OVER_A: [f64; 5] = [0.0, 0.25, 0.5, 0.75, 0.9];
/// Values of h_m R/a² in Fig. 3b.
pub const GAMMA: [f64; 5] = [0.0, 0.05, 0.1, 0.2, 0.5];
/// Gaps h_m/d in Fig. 6b.
pub const GAP_D: [f64; 4] = [0.0, 0.0025, 0.005, 0.01];

fn lin(a: f64, b: f64, n: usize) -> Vec<f64> {
    (0..n)
        .map(|k| a + (b - a) * k as f64 / (n - 1) as f64)
        .collect()
}

/// Fig. 3: k_n/k_n^R vs β_n ∈ [0, 10], (a) contacts for [`B_OVER_A`], (b) gaps for
/// [`GAMMA`]. `n_slab` slab points per curve (0: fit only).
pub fn fig3(n_slab: usize) -> Figure {
    let fit = BondModelKind::Fit.build();
    let slab = BondModelKind::Slab.build();
    let betas = lin(0.0, 10.0, 41);
    let sb = if n_slab > 1 {
        lin(0.5, 10.0, n_slab)
    } else {
        Vec::new()
    };
    let curve = |m: &dyn BondModel, bs: &[f64], shape: Shape| -> Vec<(f64, f64)> {
        bs.iter()
            .map(|&b| (b, m.normal_ratio(b, shape).value))
            .collect()
    };
    let mut pa = Panel {
        title: "(a) precompressed contacts".into(),
        x_label: "β_n = α/Λ_n".into(),
        y_label: "k_n / k_n^R".into(),
        ..Panel::default()
    };
    for d in B_OVER_A {
        pa.series.push(Series::line(
            format!("fit b/a={d}"),
            curve(fit.as_ref(), &betas, Shape::Delta(d)),
        ));
    }
    let mut pb = Panel {
        title: "(b) initially distant grains".into(),
        x_label: "β_n = α/Λ_n".into(),
        y_label: "k_n / k_n^R".into(),
        ..Panel::default()
    };
    for g in GAMMA {
        pb.series.push(Series::line(
            format!("fit hR/a²={g}"),
            curve(fit.as_ref(), &betas, Shape::Gamma(g)),
        ));
    }
    if !sb.is_empty() {
        // The dots share the colour (and the legend) of their fit line; the CSV names them.
        let dots = |name: String, pts: Vec<(f64, f64)>, k: usize| Series {
            columns: vec![("series".into(), vec![name])],
            ..Series::markers("", pts).colored(k)
        };
        for (k, d) in B_OVER_A.into_iter().enumerate() {
            let pts = curve(slab.as_ref(), &sb, Shape::Delta(d));
            pa.series.push(dots(format!("slab b/a={d}"), pts, k));
        }
        for (k, g) in GAMMA.into_iter().enumerate() {
            let pts = curve(slab.as_ref(), &sb, Shape::Gamma(g));
            pb.series.push(dots(format!("slab hR/a²={g}"), pts, k));
        }
    }
    // One key per panel: the colours mean b/a in (a) and h_m R/a² in (b).
    let key = |head: &str, vals: &[f64]| {
        let mut v = vec![LegendEntry::heading(head)];
        v.extend(vals.iter().enumerate().map(|(k, x)| LegendEntry {
            label: format!("{x}"),
            color: Some(k),
            shape: None,
            line: true,
        }));
        v
    };
    let mut legend = key("(a) colour = b/a:", &B_OVER_A);
    legend.extend(key("(b) colour = h_m R/a²:", &GAMMA));
    Figure {
        id: "fig3".into(),
        caption: "Fig. 3 — lines: Appendix A fit; dots: slab model (section 4), same colour \
                  = same b/a (a) or h_m R/a² (b). No pack."
            .into(),
        panels: vec![pa, pb],
        legend,
        ..Figure::default()
    }
}

/// k_t/k_n of one bond of radius α (in R) with `geometry`, hydrate materials.
pub fn kt_over_kn(model: &dyn BondModel, m: &Materials, alpha: f64, geometry: BondGeometry) -> f64 {
    let s = bond_stiffness(model, m, alpha, geometry, 1.0);
    s.kt / s.kn
}

/// Fig. 6: k_t/k_n vs a/d ∈ [0.03, 0.3] (α 0.06–0.6), hydrate cement: (a) contacts for
/// [`B_OVER_A`], (b) gaps [`GAP_D`]. `n_slab` slab points per curve (0: fit only).
pub fn fig6(n_slab: usize) -> Figure {
    let m = Materials::HYDRATE;
    let fit = BondModelKind::Fit.build();
    let slab = BondModelKind::Slab.build();
    let ad = lin(0.03, 0.3, 28);
    let sd = if n_slab > 1 {
        lin(0.03, 0.3, n_slab)
    } else {
        Vec::new()
    };
    let curve =
        |model: &dyn BondModel, xs: &[f64], geo: &dyn Fn(f64) -> BondGeometry| -> Vec<(f64, f64)> {
            xs.iter()
                .map(|&x| (x, kt_over_kn(model, &m, 2.0 * x, geo(2.0 * x))))
                .collect()
        };
    let mut pa = Panel {
        title: "(a) precompressed contacts".into(),
        x_label: "a/d".into(),
        y_label: "k_t / k_n".into(),
        ..Panel::default()
    };
    let mut pb = Panel {
        title: "(b) distant grains".into(),
        x_label: "a/d".into(),
        y_label: "k_t / k_n".into(),
        ..Panel::default()
    };
    for pass in 0..2 {
        let (model, xs) = if pass == 0 {
            (fit.as_ref(), &ad)
        } else {
            (slab.as_ref(), &sd)
        };
        if xs.is_empty() {
            continue;
        }
        for (k, d) in B_OVER_A.into_iter().enumerate() {
            let geo = move |alpha: f64| BondGeometry::Contact { b: d * alpha };
            let pts = curve(model, xs, &geo);
            pa.series.push(if pass == 0 {
                Series::line(format!("fit b/a={d}"), pts)
            } else {
                Series::markers("", pts).colored(k)
            });
        }
        for (k, h) in GAP_D.into_iter().enumerate() {
            let geo = move |_: f64| BondGeometry::Gap { h_m: 2.0 * h };
            let pts = curve(model, xs, &geo);
            pb.series.push(if pass == 0 {
                Series::line(format!("fit h_m/d={h}"), pts)
            } else {
                Series::markers("", pts).colored(k)
            });
        }
    }
    Figure {
        id: "fig6".into(),
        caption:
            "Fig. 6 — hydrate cement (Λ_n≈0.103); lines: Appendix A fit; dots: slab model. No pack."
                .into(),
        panels: vec![pa, pb],
        ..Figure::default()
    }
}
