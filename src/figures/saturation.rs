//! Moduli against cement saturation S: Fig. 10 (state 4, bridging per h0 and coating),
//! Fig. 11 (states 6, 2, 7, 8, bridging per h0) and Fig. 18 (coating on states 4 and 3
//! against the Dvorkin-Nur scheme, docs/saturation.md). S is the pairwise cement volume over
//! the pore volume (network `saturation`, as the paper's Appendix B). K and G in GPa.

use super::grid::{Family, Kind, Pick, Point, get, net, val};
use super::mean_std;
use super::moduli::{CAP, HYDRATE, b, legend, panel, sl};
use super::plot::{Figure, LegendEntry, Marker, Panel, Series};
use crate::bond::coating_radius_contact;
use crate::estimates::dvorkin_nur::dvorkin_nur_at_alpha;
use crate::material::Materials;
use crate::network::saturation::appendix_b_coating;

fn gpa(key: Pick) -> impl Fn(&Point) -> f64 {
    move |p: &Point| get(&p.base, key) * 1e-9
}

/// A boxed value of one sample's point.
type BoxFx = Box<dyn Fn(&Point) -> f64>;

fn sl_gpa(key: Pick) -> BoxFx {
    Box::new(move |p: &Point| sl(key)(p) * 1e-9)
}

/// Range "lo–hi" of `f` over every sample point of `fams`.
fn range(fams: &[&Family], f: &dyn Fn(&Point) -> f64) -> (f64, f64) {
    let v: Vec<f64> = fams
        .iter()
        .flat_map(|fa| fa.points.iter().flatten().map(f))
        .filter(|x| x.is_finite())
        .collect();
    let lo = v.iter().copied().fold(f64::INFINITY, f64::min);
    let hi = v.iter().copied().fold(f64::NEG_INFINITY, f64::max);
    (lo, hi)
}

/// Fig. 10: K and G vs S on one pack (`fams` all of one pack), one curve per series (fit
/// bonds) and, where the grid has them, the slab-bond points; panels (c), (d) show K/K0 and
/// G/G0 (the paper's "from 1 to more than 50", section 3.4.2).
pub fn fig10(fams: &[&Family], note: &str) -> Figure {
    let s = b(net!(saturation));
    let (k, g) = (gpa(val!(bulk_pa)), gpa(val!(shear_pa)));
    let mut pk = panel("(a) bulk", "S", "K (GPa)", fams, &s, &k, true);
    let mut pg = panel("(b) shear", "S", "G (GPa)", fams, &s, &g, true);
    let mut rk = panel(
        "(c) bulk / uncemented",
        "S",
        "K / K0",
        fams,
        &s,
        &b(val!(k_over_k0)),
        true,
    );
    let mut rg = panel(
        "(d) shear / uncemented",
        "S",
        "G / G0",
        fams,
        &s,
        &b(val!(g_over_g0)),
        true,
    );
    // One pack: colour and legend by series; the slab-bond solves (when computed) as
    // unjoined markers in the series' colour.
    let slab: [(&mut Panel, BoxFx); 4] = [
        (&mut pk, sl_gpa(val!(bulk_pa))),
        (&mut pg, sl_gpa(val!(shear_pa))),
        (&mut rk, Box::new(sl(val!(k_over_k0)))),
        (&mut rg, Box::new(sl(val!(g_over_g0)))),
    ];
    for (p, fy) in slab {
        for (ser, f) in p.series.iter_mut().zip(fams) {
            ser.color = Some(f.series);
            ser.label = f.kind.label();
        }
        for f in fams {
            let mut ser = super::moduli::series(f, &s, &*fy, false);
            if ser.points.is_empty() {
                continue;
            }
            ser.color = Some(f.series);
            ser.label = format!("{} slab", f.kind.label());
            // Crosses, except for the series whose fit marker is already a cross.
            ser.shape = if Marker::nth(f.series) == Marker::Cross {
                Marker::Circle
            } else {
                Marker::Cross
            };
            p.series.push(ser);
        }
    }
    Figure {
        id: "fig10".into(),
        caption: fig10_caption(fams, note),
        panels: vec![pk, pg, rk, rg],
        cols: 2,
        legend: Vec::new(),
    }
}

/// The caption of Fig. 10: the bond models shown and the ranges of the moduli and ratios.
fn fig10_caption(fams: &[&Family], note: &str) -> String {
    let has_slab = fams
        .iter()
        .any(|f| f.points.iter().flatten().any(|p| p.slab.is_some()));
    let (sk0, sk1) = range(fams, &sl(val!(k_over_k0)));
    let models = if has_slab {
        format!(
            "Joined markers: Appendix A fit bonds; unjoined crosses (circles for coating): slab \
             bonds (section 4, tabulated), K/K0 \
             {sk0:.1}–{sk1:.1}."
        )
    } else {
        "Appendix A fit bonds.".into()
    };
    let (k0lo, k0hi) = range(fams, &gpa(val!(bulk_uncemented_pa)));
    let (g0lo, g0hi) = range(fams, &gpa(val!(shear_uncemented_pa)));
    let (rk0, rk1) = range(fams, &b(val!(k_over_k0)));
    let (rg0, rg1) = range(fams, &b(val!(g_over_g0)));
    format!(
        "Fig. 10 — {HYDRATE}, c0 = 1. {models} {note} Uncemented K0 {k0lo:.3}–{k0hi:.3} GPa, G0 \
         {g0lo:.3}–{g0hi:.3} GPa (Hertz-Mindlin contacts, same solver); K/K0 {rk0:.1}–{rk1:.1}, \
         G/G0 {rg0:.1}–{rg1:.1}."
    )
}

/// Fig. 11: K and G vs S, bridging, colour = pack, marker = h0.
pub fn fig11(fams: &[&Family], quick: bool, note: &str) -> Figure {
    let br: Vec<&Family> = fams
        .iter()
        .copied()
        .filter(|f| matches!(f.kind, Kind::Bridging { .. }))
        .collect();
    let s = b(net!(saturation));
    let (k, g) = (gpa(val!(bulk_pa)), gpa(val!(shear_pa)));
    Figure {
        id: "fig11".into(),
        caption: format!(
            "Fig. 11 — {CAP}, c0 = 1, bridging; α from 0.06 to 0.6 along each curve. {note}"
        ),
        panels: vec![
            panel("(a) bulk", "S", "K (GPa)", &br, &s, &k, true),
            panel("(b) shear", "S", "G (GPa)", &br, &s, &g, true),
        ],
        cols: 0,
        legend: legend(&br, quick),
    }
}

/// Points of each Dvorkin-Nur line of Fig. 18 (quadratic in Δ: dense at small S).
pub const DN_LINE_POINTS: usize = 200;

/// Linear interpolation in sorted (x, y) points, constant outside them.
fn interpolate(pts: &[(f64, f64)], x: f64) -> f64 {
    match pts.iter().position(|p| p.0 >= x) {
        None => pts.last().map_or(1.0, |p| p.1),
        Some(0) => pts[0].1,
        Some(k) => {
            let ((x0, y0), (x1, y1)) = (pts[k - 1], pts[k]);
            y0 + (y1 - y0) * (x - x0) / (x1 - x0)
        }
    }
}

/// Mean over samples of `f` at grid point `i` of `fam`.
fn mean_at(fam: &Family, i: usize, f: &dyn Fn(&Point) -> f64) -> f64 {
    let v: Vec<f64> = fam.points[i].iter().map(f).collect();
    mean_std(&v).0
}

/// Fig. 18: coating on each pack of `fams` (one row per pack): numerical K, G vs S against
/// Dvorkin-Nur (scheme 2, coating) with C = z_min (the contact z* before cementation,
/// z_c/(1 − x0)) and C = z_max (z* at the largest Δ), and DN with the network's own z*(S).
pub fn fig18(fams: &[&Family], note: &str) -> Figure {
    let panels = fams
        .iter()
        .filter(|f| f.kind == Kind::Coating && !f.points.is_empty())
        .flat_map(|fam| coating_panels(fam))
        .collect();
    let legend = fig18_legend();
    Figure {
        id: "fig18".into(),
        caption: format!(
            "Fig. 18 — grain coating, {CAP}, c0 = 1, against Dvorkin-Nur (1996) with porosity \
             1 − Φ of the pack and, as in the paper, S ≈ S₀ with the bond radius a₀ of eq. (15); \
             data and lines at the exact S. z_min = z_c/(1 − x0), z_max = z* at the largest Δ \
             (values in the panel titles). {note}"
        ),
        panels,
        cols: 2,
        legend,
    }
}

/// The bulk and shear panels of Fig. 18 on one coating family (not empty): the numerical
/// points, DN with C = z_max and C = z_min, DN with the network's z*(S).
fn coating_panels(fam: &Family) -> Vec<Panel> {
    let m = Materials::HYDRATE;
    let n = fam.points.len();
    let mut panels = Vec::new();
    let zmin = mean_at(fam, 0, &|p| {
        get(&p.base, net!(z_c)) / (1.0 - get(&p.base, net!(x0)))
    });
    let zmax = mean_at(fam, n - 1, &b(net!(z_star)));
    let phi = mean_at(fam, 0, &b(net!(phi)));
    // The paper's DN for coating (Appendix B, end): a₀ of eq. (15) from Δ, S ≈ S₀. The
    // lines run over a fine Δ grid and are drawn at the exact S of that Δ (S/S₀
    // interpolated between the grid's Δ, as the data points are drawn at the exact S).
    let s_over_s0: Vec<(f64, f64)> = (0..n)
        .map(|i| {
            let r = mean_at(fam, i, &|p| {
                get(&p.base, net!(saturation)) / get(&p.base, net!(saturation_appendix_b))
            });
            (fam.values[i], r)
        })
        .collect();
    let dmax = fam.values[n - 1];
    let dn_line = |z: f64, shear: bool| -> Vec<(f64, f64)> {
        (1..=DN_LINE_POINTS)
            .filter_map(|k| {
                let d = dmax * (k as f64 / DN_LINE_POINTS as f64).powi(2);
                let s = appendix_b_coating(phi, d) * interpolate(&s_over_s0, d);
                let a0 = coating_radius_contact(d);
                let r = dvorkin_nur_at_alpha(&m, 1.0 - phi, z, a0).ok()?;
                Some((s, 1e-9 * if shear { r.shear_pa } else { r.bulk_pa }))
            })
            .collect()
    };
    let bulk: (&str, Pick, Pick, bool) = ("bulk", val!(bulk_pa), val!(bulk_dn_pa), false);
    let shear: (&str, Pick, Pick, bool) = ("shear", val!(shear_pa), val!(shear_dn_pa), true);
    for (what, key, dn_key, shear) in [bulk, shear] {
        let mut num = super::moduli::series(fam, &b(net!(saturation)), &gpa(key), false);
        num.label = "numerical".into();
        num.color = Some(0);
        num.shape = Marker::Circle;
        let mut own = super::moduli::series(fam, &b(net!(saturation)), &gpa(dn_key), false);
        own.label = "DN, C = z*(S) of the network".into();
        own.color = Some(3);
        own.shape = Marker::Cross;
        own.err = None;
        panels.push(Panel {
            title: format!(
                "{} — {what} (z_min {zmin:.2}, z_max {zmax:.2})",
                fam.pack_label
            ),
            x_label: "S".into(),
            y_label: if shear { "G (GPa)" } else { "K (GPa)" }.into(),
            series: vec![
                num,
                Series::line(format!("DN, C = z_max = {zmax:.2}"), dn_line(zmax, shear)).colored(1),
                Series::line(format!("DN, C = z_min = {zmin:.2}"), dn_line(zmin, shear)).colored(2),
                own,
            ],
            ..Panel::default()
        });
    }
    panels
}

/// The legend of Fig. 18.
fn fig18_legend() -> Vec<LegendEntry> {
    vec![
        LegendEntry {
            label: "numerical (c0 = 1)".into(),
            color: Some(0),
            shape: Some(Marker::Circle),
            line: false,
        },
        LegendEntry {
            label: "DN, C = z_max".into(),
            color: Some(1),
            shape: None,
            line: true,
        },
        LegendEntry {
            label: "DN, C = z_min".into(),
            color: Some(2),
            shape: None,
            line: true,
        },
        LegendEntry {
            label: "DN, C = z*(S)".into(),
            color: Some(3),
            shape: Some(Marker::Cross),
            line: false,
        },
    ]
}
