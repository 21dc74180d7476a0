//! Moduli figures drawn from the [`grid`](super::grid) of solves, as scatter plots over every
//! pack: colour = pack, marker = cementation series (legend below the panels).
//! Fig. 9 (K1/K0, G1/G0 vs z*), Fig. 12 (Kd/⟨k_n⟩, Gd/⟨k_n⟩ vs zΦ), Fig. 13 (G/K vs zΦ,
//! c0 = 1 and 0), Fig. 14 (K/K^rigid, G/G^rigid vs a/d), Figs. 15–16 (K/K^V, G/G^V vs z*,
//! c0 = 1 and 0), Fig. 17 (K^R/K vs z*). Error bars: standard deviation over a pack's
//! samples (none with one sample).

use super::grid::{Family, Kind, Pick, Point, get, net, series_values, val};
use super::mean_std;
use super::plot::{LegendEntry, Marker, Panel, Series};
use crate::scenario::Report;

/// A value of one sample's point.
pub type Fx<'a> = &'a dyn Fn(&Point) -> f64;
type BoxFx = Box<dyn Fn(&Point) -> f64>;

/// The series of `fam`: per grid value (mean x, mean y ± std y) over the samples; points
/// where y is not finite (e.g. a variant not computed) are dropped.
pub fn series(fam: &Family, fx: Fx, fy: Fx, joined: bool) -> Series {
    let mut points = Vec::new();
    let mut err = Vec::new();
    let mut kept = Vec::new();
    for (i, pts) in fam.points.iter().enumerate() {
        let xs: Vec<f64> = pts.iter().map(fx).collect();
        let ys: Vec<f64> = pts.iter().map(fy).collect();
        if ys.iter().chain(&xs).any(|v| !v.is_finite()) || ys.is_empty() {
            continue;
        }
        kept.push(i);
        let (ym, ysd) = mean_std(&ys);
        points.push((mean_std(&xs).0, ym));
        err.push(ysd);
    }
    Series {
        label: fam.label(),
        err: err.iter().any(|&e| e > 0.0).then_some(err),
        points,
        markers: true,
        joined,
        shape: Marker::nth(fam.series),
        color: Some(fam.color),
        columns: family_columns(fam, &kept),
        ..Series::default()
    }
}

/// The scenario values of the grid points `kept` of `fam`, as CSV columns: the series, the
/// pack, the cementation, h0/d (bridging), α or Δ/R, a/d and the number of samples
/// averaged.
pub fn family_columns(fam: &Family, kept: &[usize]) -> Vec<(String, Vec<String>)> {
    let each = |f: &dyn Fn(usize) -> String| kept.iter().map(|&i| f(i)).collect::<Vec<_>>();
    let mut v = vec![
        ("series".to_string(), vec![fam.label()]),
        ("pack".to_string(), vec![fam.pack_label.clone()]),
        ("cementation".to_string(), vec![fam.kind.label()]),
    ];
    let param = match fam.kind {
        Kind::Bridging { h0_d } => {
            v.push(("h0_d".into(), vec![h0_d.to_string()]));
            "alpha"
        }
        Kind::Coating => "delta_r",
    };
    v.push((param.into(), each(&|i| fam.values[i].to_string())));
    v.push((
        "a_over_d".into(),
        each(&|i| format!("{:.6}", a_over_d(fam.kind, fam.values[i]))),
    ));
    v.push(("samples".into(), each(&|i| fam.points[i].len().to_string())));
    v
}

/// A panel of `fams` (colour = pack, marker = series).
pub fn panel(t: &str, x: &str, y: &str, fams: &[&Family], fx: Fx, fy: Fx, joined: bool) -> Panel {
    Panel {
        title: t.into(),
        x_label: x.into(),
        y_label: y.into(),
        series: fams.iter().map(|f| series(f, fx, fy, joined)).collect(),
        ..Panel::default()
    }
}

/// The packs present in `fams`, once each in pack order: (pack, colour, label).
fn packs_of(fams: &[&Family]) -> Vec<(usize, usize, String)> {
    let mut packs: Vec<(usize, usize, String)> = fams
        .iter()
        .map(|f| (f.pack, f.color, f.pack_label.clone()))
        .collect();
    packs.sort_by_key(|p| p.0);
    packs.dedup_by_key(|p| p.0);
    packs
}

/// Legend of colour = pack, marker = series, for the packs and series present in `fams`.
pub fn legend(fams: &[&Family], quick: bool) -> Vec<LegendEntry> {
    let mut v: Vec<LegendEntry> = Vec::new();
    let packs = packs_of(fams);
    for (_, p, l) in packs {
        v.push(LegendEntry {
            label: l,
            color: Some(p),
            shape: None,
            line: true,
        });
    }
    for (si, (kind, _)) in series_values(quick).iter().enumerate() {
        if fams.iter().any(|f| f.series == si) {
            v.push(LegendEntry {
                label: kind.label(),
                color: None,
                shape: Some(Marker::nth(si)),
                line: false,
            });
        }
    }
    v
}

/// c0 = 1 value of `key`.
pub fn b(key: Pick) -> impl Fn(&Point) -> f64 {
    move |p: &Point| get(&p.base, key)
}

/// c0 = 0 value of `key` (NaN if not computed).
pub fn z0(key: Pick) -> impl Fn(&Point) -> f64 {
    move |p: &Point| p.c0_zero.as_ref().map_or(f64::NAN, |m| get(m, key))
}

/// Slab-bond value of `key` (NaN if not computed).
pub fn sl(key: Pick) -> impl Fn(&Point) -> f64 {
    move |p: &Point| p.slab.as_ref().map_or(f64::NAN, |m| get(m, key))
}

/// `f(key_a) / g(key_b)`.
pub fn ratio(f: impl Fn(&Point) -> f64, g: impl Fn(&Point) -> f64) -> impl Fn(&Point) -> f64 {
    move |p: &Point| f(p) / g(p)
}

fn kd(m: &Report) -> (f64, f64) {
    // K d/<k_n>: K in Pa → Ẽ_g units of the grid's grain, <k_n> in Ẽ_g R, d = 2R.
    let scales = super::grid::grid_scales();
    let kn = get(m, net!(kn_mean_egr));
    (
        2.0 * scales.stress_internal(get(m, val!(bulk_pa))) / kn,
        2.0 * scales.stress_internal(get(m, val!(shear_pa))) / kn,
    )
}

/// The caption's material part.
pub const HYDRATE: &str = "hydrate cement (G_c 3.55 GPa, ν_c 0.3)";
/// The caption's common part.
pub const CAP: &str = "hydrate cement (G_c 3.55 GPa, ν_c 0.3), Appendix A fit bonds";

/// Largest a/d of the colour scale of Fig. 9 (the grid's largest α = 0.6).
pub const AD_SCALE_MAX: f64 = 0.3;

/// a/d of a grid point: α/2 for bridging, a₀/d = √(2Δ + Δ²)/2 (eq. 15) for coating.
pub fn a_over_d(kind: Kind, value: f64) -> f64 {
    match kind {
        Kind::Bridging { .. } => value / 2.0,
        Kind::Coating => crate::bond::coating_radius_contact(value) / 2.0,
    }
}

/// One single-point series per grid point of `fams`, coloured by a/d on the continuous
/// scale and marked by pack (as the paper's Fig. 9: colour = a/d).
pub fn points_by_ad(fams: &[&Family], fx: Fx, fy: Fx) -> Vec<Series> {
    let mut out = Vec::new();
    for f in fams {
        let s = series(f, fx, fy, false);
        let kept: Vec<usize> = (0..f.points.len())
            .filter(|&i| {
                let ok = |g: Fx| f.points[i].iter().all(|p| g(p).is_finite());
                !f.points[i].is_empty() && ok(fx) && ok(fy)
            })
            .collect();
        for (k, &i) in kept.iter().enumerate() {
            let ad = a_over_d(f.kind, f.values[i]);
            let columns = family_columns(f, &[i]);
            out.push(Series {
                columns,
                label: String::new(),
                points: vec![s.points[k]],
                err: s.err.as_ref().map(|e| vec![e[k]]),
                markers: true,
                joined: false,
                shape: Marker::nth(f.color),
                color: Some(super::plot::scale_index(ad / AD_SCALE_MAX)),
                ..Series::default()
            });
        }
    }
    out
}

/// Legend of [`points_by_ad`]: the a/d values of the points drawn (`drawn`, the series of
/// the figure's panels) on the colour scale, then one marker per pack drawn.
pub fn legend_by_ad(fams: &[&Family], drawn: &[&Series]) -> Vec<LegendEntry> {
    let mut ads: Vec<f64> = drawn
        .iter()
        .filter(|s| !s.points.is_empty())
        .flat_map(|s| s.columns.iter().filter(|(k, _)| k == "a_over_d"))
        .flat_map(|(_, v)| v.iter().filter_map(|x| x.parse::<f64>().ok()))
        .collect();
    ads.sort_by(f64::total_cmp);
    ads.dedup_by(|a, b| (*a - *b).abs() < 5e-4);
    let mut v = vec![LegendEntry::heading("all panels, colour a/d:")];
    for ad in ads {
        v.push(LegendEntry {
            label: format!("{}", (ad * 1000.0).round() / 1000.0),
            color: Some(super::plot::scale_index(ad / AD_SCALE_MAX)),
            shape: Some(Marker::Circle),
            line: false,
        });
    }
    v.push(LegendEntry::heading("marker:"));
    let packs = packs_of(fams);
    for (_, c, l) in packs {
        v.push(LegendEntry {
            label: l,
            color: None,
            shape: Some(Marker::nth(c)),
            line: false,
        });
    }
    v
}

/// Fig. 9: K1/K0 and G1/G0 (c0 = 1 over c0 = 0) vs z*, coloured by a/d as in the paper.
pub fn fig9(fams: &[&Family], _quick: bool) -> super::plot::Figure {
    let zs = b(net!(z_star));
    let k = ratio(b(val!(bulk_pa)), z0(val!(bulk_pa)));
    let g = ratio(b(val!(shear_pa)), z0(val!(shear_pa)));
    let pan = |t: &str, y: &str, fy: Fx| Panel {
        title: t.into(),
        x_label: "z*".into(),
        y_label: y.into(),
        series: points_by_ad(fams, &zs, fy),
        ..Panel::default()
    };
    let panels = vec![
        pan("(a) bulk", "K1 / K0", &k),
        pan("(b) shear", "G1 / G0", &g),
    ];
    let drawn: Vec<&Series> = panels.iter().flat_map(|p| &p.series).collect();
    let legend = legend_by_ad(fams, &drawn);
    super::plot::Figure {
        id: "fig9".into(),
        caption: format!(
            "Fig. 9 — {CAP}; K1, G1 with c0 = 1, K0, G0 with c0 = 0 on the same network. \
             Colour: a/d (bridging α/2; coating a₀/d of eq. 15); marker: pack. Every bridging \
             h0 and the coating series are drawn; z* separates them."
        ),
        panels,
        cols: 0,
        legend,
    }
}

/// Fig. 12: Kd/⟨k_n⟩ and Gd/⟨k_n⟩ vs zΦ.
pub fn fig12(fams: &[&Family], quick: bool) -> super::plot::Figure {
    let zphi = |p: &Point| get(&p.base, net!(z)) * get(&p.base, net!(phi));
    let k = |p: &Point| kd(&p.base).0;
    let g = |p: &Point| kd(&p.base).1;
    super::plot::Figure {
        id: "fig12".into(),
        caption: format!("Fig. 12 — {CAP}, c0 = 1; d = 2R, <k_n> the mean bond stiffness."),
        panels: vec![
            panel("(a) bulk", "z Φ", "K d / <k_n>", fams, &zphi, &k, false),
            panel("(b) shear", "z Φ", "G d / <k_n>", fams, &zphi, &g, false),
        ],
        cols: 0,
        legend: legend(fams, quick),
    }
}

/// Fig. 13: G/K vs zΦ with c0 = 1 (a) and c0 = 0 (b).
pub fn fig13(fams: &[&Family], quick: bool) -> super::plot::Figure {
    let zphi = |p: &Point| get(&p.base, net!(z)) * get(&p.base, net!(phi));
    let g1 = ratio(b(val!(shear_pa)), b(val!(bulk_pa)));
    let g0 = ratio(z0(val!(shear_pa)), z0(val!(bulk_pa)));
    super::plot::Figure {
        id: "fig13".into(),
        caption: format!("Fig. 13 — {CAP}."),
        panels: vec![
            panel("(a) c0 = 1", "z Φ", "G / K", fams, &zphi, &g1, false),
            panel("(b) c0 = 0", "z Φ", "G / K", fams, &zphi, &g0, false),
        ],
        cols: 0,
        legend: legend(fams, quick),
    }
}

/// Fig. 14: K/K^rigid and G/G^rigid vs a/d, bridging, on `fams` (the packs with the
/// references); `note` names the packs used. Top row: the paper's reference, the same bond
/// model with the stiff cement (G_c = G_g, ν_c = 0.125); bottom row: the rigid-punch laws
/// (eqs. 7, 11) as the second reference.
pub fn fig14(fams: &[&Family], quick: bool, note: &str) -> super::plot::Figure {
    let ad = |p: &Point| p.value / 2.0;
    let k = ratio(b(val!(bulk_pa)), b(val!(bulk_stiff_cement_pa)));
    let g = ratio(b(val!(shear_pa)), b(val!(shear_stiff_cement_pa)));
    let kp = ratio(b(val!(bulk_pa)), b(val!(bulk_rigid_punch_pa)));
    let gp = ratio(b(val!(shear_pa)), b(val!(shear_rigid_punch_pa)));
    let br: Vec<&Family> = fams
        .iter()
        .copied()
        .filter(|f| matches!(f.kind, Kind::Bridging { .. }))
        .collect();
    super::plot::Figure {
        id: "fig14".into(),
        caption: format!(
            "Fig. 14 — {CAP}, c0 = 1, bridging. (a), (b): K^rigid, G^rigid as in the paper, \
             the same network and fit bonds with a cement as stiff as the grain (G_c = G_g = \
             26.9 GPa, ν_c = 0.125: Λ_n = 0.52, Λ_t(1 − ν_g/2) = 0.27). (c), (d): the \
             rigid-punch laws k_n = Ẽ_g a, k_t = E*_g a (eqs. 7, 11) instead. {note}"
        ),
        panels: vec![
            panel(
                "(a) bulk, stiff cement",
                "a / d",
                "K / K^rigid",
                &br,
                &ad,
                &k,
                true,
            ),
            panel(
                "(b) shear, stiff cement",
                "a / d",
                "G / G^rigid",
                &br,
                &ad,
                &g,
                true,
            ),
            panel(
                "(c) bulk, rigid punch",
                "a / d",
                "K / K^punch",
                &br,
                &ad,
                &kp,
                true,
            ),
            panel(
                "(d) shear, rigid punch",
                "a / d",
                "G / G^punch",
                &br,
                &ad,
                &gp,
                true,
            ),
        ],
        cols: 2,
        legend: legend(&br, quick),
    }
}

/// Figs. 15 (c0 = 1) and 16 (c0 = 0): K/K^V and G/G^V vs z* (the Voigt estimate, eq. 19,
/// does not depend on c0).
pub fn fig15_16(fams: &[&Family], quick: bool, c0_zero: bool) -> super::plot::Figure {
    let zs = b(net!(z_star));
    let (id, what) = if c0_zero {
        ("fig16", "c0 = 0 (no angular stiffness)")
    } else {
        ("fig15", "c0 = 1 (with angular stiffness)")
    };
    let (k, g): (BoxFx, BoxFx) = if c0_zero {
        (
            Box::new(ratio(z0(val!(bulk_pa)), b(val!(bulk_voigt_pa)))),
            Box::new(ratio(z0(val!(shear_pa)), b(val!(shear_voigt_pa)))),
        )
    } else {
        (
            Box::new(ratio(b(val!(bulk_pa)), b(val!(bulk_voigt_pa)))),
            Box::new(ratio(b(val!(shear_pa)), b(val!(shear_voigt_pa)))),
        )
    };
    super::plot::Figure {
        id: id.into(),
        caption: format!(
            "Fig. {} — {CAP}, {what}; Voigt K^V, G^V from eq. (19) with <k r²>.",
            &id[3..]
        ),
        panels: vec![
            panel("(a) bulk", "z*", "K / K^V", fams, &zs, &*k, false),
            panel("(b) shear", "z*", "G / G^V", fams, &zs, &*g, false),
        ],
        cols: 0,
        legend: legend(fams, quick),
    }
}

/// Fig. 17: K^R/K vs z*.
pub fn fig17(fams: &[&Family], quick: bool) -> super::plot::Figure {
    let zs = b(net!(z_star));
    let r = ratio(b(val!(bulk_reuss_pa)), b(val!(bulk_pa)));
    super::plot::Figure {
        id: "fig17".into(),
        caption: format!(
            "Fig. 17 — {CAP}, c0 = 1; Reuss K^R from the pre-cementation forces (eq. 20 with \
             the bracket [1 + (k_n/k_t) F_T²/F_N²], docs/bond-model.md). Along one pack's \
             markers z* grows with h0 (bonding range), not with the initial state: the trend \
             with z* is the effect of h0, K^R staying that of the contact network."
        ),
        panels: vec![panel(
            "Reuss / numerical",
            "z*",
            "K^R / K",
            fams,
            &zs,
            &r,
            false,
        )],
        cols: 0,
        legend: legend(fams, quick),
    }
}
