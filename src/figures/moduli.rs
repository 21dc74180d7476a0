//! Moduli figures from one grid of solves per pack: bridging α ∈ [0.06, 0.6] at several h0,
//! and coating Δ/R ∈ [10⁻³, 0.055], fit bonds, hydrate cement, c0 = 1.
//! Fig. 12 (Kd/⟨k_n⟩, Gd/⟨k_n⟩ vs zΦ), Fig. 13 (G/K vs z*), Fig. 15 (K/K^V, G/G^V vs z*),
//! Fig. 17 (K^R/K vs z*). Error bars: standard deviation over a state's samples.

use super::plot::{Figure, Panel, Series};
use super::{PackSet, mean_std};
use crate::error::Result;
use crate::network::Morphology;
use crate::scenario::{References, Samples, Scenario};
use crate::sweep::eval::evaluate_sample;
use rayon::prelude::*;
use serde_json::{Map, Value};

/// Figure ids of this family.
pub const IDS: [&str; 4] = ["fig12", "fig13", "fig15", "fig17"];

/// One family of points: a pack, a cementation series (e.g. "h0/d=0.01"), and per grid
/// value the reports of every sample.
pub struct Family {
    pub label: String,
    pub reports: Vec<Vec<Map<String, Value>>>,
}

/// The grid: (family label, morphologies).
pub fn grid(quick: bool) -> Vec<(String, Vec<Morphology>)> {
    let alphas: Vec<f64> = if quick {
        vec![0.1, 0.4]
    } else {
        vec![0.06, 0.1, 0.2, 0.3, 0.45, 0.6]
    };
    let h0s: &[f64] = if quick { &[0.01] } else { &[0.0, 0.01, 0.05] };
    let deltas: Vec<f64> = if quick {
        vec![0.01, 0.03]
    } else {
        vec![0.001, 0.003, 0.01, 0.02, 0.035, 0.055]
    };
    let mut g: Vec<(String, Vec<Morphology>)> = h0s
        .iter()
        .map(|&h| {
            let ms = alphas
                .iter()
                .map(|&alpha| Morphology::Bridging { alpha, h0_d: h });
            (format!("bridging h0/d={h}"), ms.collect())
        })
        .collect();
    let ms = deltas.iter().map(|&delta| Morphology::Coating { delta });
    g.push(("coating".into(), ms.collect()));
    g
}

/// Solve the grid on every pack and sample (in parallel).
pub fn compute(sets: &[PackSet], quick: bool) -> Result<Vec<Family>> {
    let mut jobs = Vec::new();
    for set in sets {
        for (fam, ms) in grid(quick) {
            for (k, m) in ms.iter().enumerate() {
                for &smp in &set.samples {
                    let s = Scenario {
                        source: set.source.clone(),
                        samples: Samples::One(smp),
                        morphology: *m,
                        references: References {
                            uncemented: false,
                            ..References::default()
                        },
                        tol: 1e-6,
                        ..Scenario::default()
                    };
                    jobs.push((format!("{} {fam}", set.label), k, s, smp));
                }
            }
        }
    }
    let out: Vec<Result<Map<String, Value>>> = jobs
        .par_iter()
        .map(|(_, _, s, smp)| evaluate_sample(s, *smp))
        .collect();
    let mut fams: Vec<Family> = Vec::new();
    for ((label, k, _, _), r) in jobs.iter().zip(out) {
        let r = r?;
        let f = match fams.iter_mut().position(|f| &f.label == label) {
            Some(i) => &mut fams[i],
            None => {
                fams.push(Family {
                    label: label.clone(),
                    reports: Vec::new(),
                });
                fams.last_mut().expect("just pushed")
            }
        };
        if f.reports.len() <= *k {
            f.reports.resize(*k + 1, Vec::new());
        }
        f.reports[*k].push(r);
    }
    Ok(fams)
}

fn get(m: &Map<String, Value>, k: &str) -> f64 {
    m.get(k).and_then(Value::as_f64).unwrap_or(f64::NAN)
}

/// Points (mean x, mean y ± std y) of `fam` with x, y functions of one sample's report.
fn series(
    fam: &Family,
    x: &dyn Fn(&Map<String, Value>) -> f64,
    y: &dyn Fn(&Map<String, Value>) -> f64,
) -> Series {
    let mut pts = Vec::new();
    let mut err = Vec::new();
    for rs in &fam.reports {
        let xs: Vec<f64> = rs.iter().map(x).collect();
        let ys: Vec<f64> = rs.iter().map(y).collect();
        let (ym, ys) = mean_std(&ys);
        pts.push((mean_std(&xs).0, ym));
        err.push(ys);
    }
    Series {
        label: fam.label.clone(),
        points: pts,
        err: err.iter().any(|&e| e > 0.0).then_some(err),
        markers: true,
        color: None,
    }
}

fn panel(
    t: &str,
    x: &str,
    y: &str,
    fams: &[Family],
    fx: &dyn Fn(&Map<String, Value>) -> f64,
    fy: &dyn Fn(&Map<String, Value>) -> f64,
) -> Panel {
    Panel {
        title: t.into(),
        x_label: x.into(),
        y_label: y.into(),
        series: fams.iter().map(|f| series(f, fx, fy)).collect(),
        log_x: false,
    }
}

/// The moduli figures among `ids`.
pub fn figures(ids: &[&str], sets: &[PackSet], quick: bool) -> Result<Vec<Figure>> {
    if ids.is_empty() {
        return Ok(Vec::new());
    }
    let fams = compute(sets, quick)?;
    let egt = crate::material::Materials::HYDRATE.grain.e_tilde_pa();
    // Kd/<k_n>: K in Ẽ_g, <k_n> in Ẽ_g R, d = 2R.
    let kd = |m: &Map<String, Value>| 2.0 * get(m, "bulk_pa") / egt / get(m, "kn_mean_egr");
    let gd = |m: &Map<String, Value>| 2.0 * get(m, "shear_pa") / egt / get(m, "kn_mean_egr");
    let zphi = |m: &Map<String, Value>| get(m, "z") * get(m, "phi");
    let zs = |m: &Map<String, Value>| get(m, "z_star");
    let ratio =
        |a: &'static str, b: &'static str| move |m: &Map<String, Value>| get(m, a) / get(m, b);
    let cap = "hydrate cement, Appendix A fit bonds, c0 = 1";
    let mut v = Vec::new();
    for &id in ids {
        let fig = match id {
            "fig12" => Figure {
                id: id.into(),
                caption: format!("Fig. 12 — {cap}; d = 2R."),
                panels: vec![
                    panel("(a) bulk", "z Φ", "K d / <k_n>", &fams, &zphi, &kd),
                    panel("(b) shear", "z Φ", "G d / <k_n>", &fams, &zphi, &gd),
                ],
            },
            "fig13" => Figure {
                id: id.into(),
                caption: format!("Fig. 13 — {cap}."),
                panels: vec![panel(
                    "G/K",
                    "z*",
                    "G / K",
                    &fams,
                    &zs,
                    &ratio("shear_pa", "bulk_pa"),
                )],
            },
            "fig15" => Figure {
                id: id.into(),
                caption: format!("Fig. 15 — {cap} (with angular stiffness)."),
                panels: vec![
                    panel(
                        "(a) bulk",
                        "z*",
                        "K / K^V",
                        &fams,
                        &zs,
                        &ratio("bulk_pa", "bulk_voigt_pa"),
                    ),
                    panel(
                        "(b) shear",
                        "z*",
                        "G / G^V",
                        &fams,
                        &zs,
                        &ratio("shear_pa", "shear_voigt_pa"),
                    ),
                ],
            },
            "fig17" => Figure {
                id: id.into(),
                caption: format!(
                    "Fig. 17 — {cap}; Reuss K^R from pre-cementation forces (eq. 20, corrected)."
                ),
                panels: vec![panel(
                    "Reuss / numerical",
                    "z*",
                    "K^R / K",
                    &fams,
                    &zs,
                    &ratio("bulk_reuss_pa", "bulk_pa"),
                )],
            },
            _ => continue,
        };
        v.push(fig);
    }
    Ok(v)
}
