//! The grid of moduli solves behind Figs. 9–18: on every pack sample, bridging with
//! α ∈ [0.06, 0.6] at several h0, and coating with Δ/R ∈ [10⁻³, 0.055] (the paper's ranges,
//! section 3.2); hydrate cement, Appendix A fit bonds. Each point is solved with c0 = 1
//! (the paper's default, eq. 13) and, when a figure needs it, again with c0 = 0 (Figs. 9,
//! 13b, 16), with rigid-punch bonds (Fig. 14, eqs. 7 and 11) and with the slab bond model
//! (section 4, through its table; Fig. 10). On the slab pack the slab solves come with
//! their own c0 = 0 solve and (bridging) rigid-punch reference, so that every fit-bond ratio
//! of Figs. 9 and 12–18 can be put beside its slab-bond value on one state
//! (REPRODUCTION.md, "Bond model per figure").
//!
//! One [`Engine`] per pack sample evaluates that sample's points in sequence, so the pack,
//! its topology and the uncemented reference K0, G0 are computed once and each solve starts
//! from the previous solution; samples run in parallel (rayon).

use super::PackSet;
use crate::bond::BondModelKind;
use crate::error::Result;
use crate::network::Morphology;
use crate::scenario::{
    Engine, Fidelity, PackSource, References, Report, SampleValues, Samples, Scenario,
};
use rayon::prelude::*;

/// Relative residual of the grid's solves: moduli to about this relative accuracy (the
/// energy norm error is quadratic in the residual), well below the 1 % effects plotted.
pub const GRID_TOL: f64 = 1e-6;

/// A cementation series: one morphology parameter varied, the other fixed.
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum Kind {
    /// Bridging at range h0 (units of d), α varied.
    Bridging { h0_d: f64 },
    /// Coating, Δ/R varied.
    Coating,
}

impl Kind {
    /// Legend text.
    pub fn label(self) -> String {
        match self {
            Kind::Bridging { h0_d } => format!("bridging h0/d={h0_d}"),
            Kind::Coating => "coating".into(),
        }
    }
    fn morphology(self, v: f64) -> Morphology {
        match self {
            Kind::Bridging { h0_d } => Morphology::Bridging { alpha: v, h0_d },
            Kind::Coating => Morphology::Coating { delta: v },
        }
    }
}

/// The grid's parameter values: (series, values of α or Δ/R).
pub fn series_values(quick: bool) -> Vec<(Kind, Vec<f64>)> {
    let alphas: Vec<f64> = if quick {
        vec![0.1, 0.4]
    } else {
        vec![0.06, 0.1, 0.2, 0.3, 0.45, 0.6]
    };
    let h0s: &[f64] = if quick {
        &[0.01]
    } else {
        // The paper's: h0 ≤ 0.03 d (Fig. 14's claim) and beyond 0.1 d (Fig. 10's remark).
        &[0.0, 0.01, 0.03, 0.05, 0.1, 0.15]
    };
    let deltas: Vec<f64> = if quick {
        vec![0.01, 0.03]
    } else {
        vec![0.001, 0.003, 0.01, 0.02, 0.035, 0.055]
    };
    let mut g: Vec<(Kind, Vec<f64>)> = h0s
        .iter()
        .map(|&h0_d| (Kind::Bridging { h0_d }, alphas.clone()))
        .collect();
    g.push((Kind::Coating, deltas));
    g
}

/// What to solve besides the c0 = 1 point.
#[derive(Clone, Debug, Default)]
pub struct Needs {
    /// The c0 = 0 solve of every point.
    pub c0_zero: bool,
    /// The rigid-punch reference of the bridging points on these pack indices.
    pub rigid_packs: Vec<usize>,
    /// The slab-bond solves (`BondModelKind::Table`) on these pack indices: c0 = 1 with the
    /// uncemented and (bridging) rigid references, and c0 = 0.
    pub slab_packs: Vec<usize>,
}

/// One sample's results at one grid point, as typed reports: with c0 = 1 (with the
/// uncemented reference, and the rigid references when asked), with c0 = 0, and with slab
/// bonds (c0 = 1 with the uncemented and, bridging, the rigid reference; and c0 = 0).
#[derive(Clone, Debug)]
pub struct Point {
    /// The grid value: α (bridging) or Δ/R (coating).
    pub value: f64,
    pub base: Report,
    pub c0_zero: Option<Report>,
    pub slab: Option<Report>,
    pub slab_c0_zero: Option<Report>,
}

/// A value of a report, by field: a renamed field fails to compile instead of blanking a
/// figure's points. Made with `val!` (a report value) or `net!` (a network statistic).
pub type Pick = fn(&SampleValues) -> Option<f64>;

/// The [`Pick`] of the report value `field` (an `Option<f64>` field of [`SampleValues`]).
macro_rules! val {
    ($field:ident) => {
        |v: &$crate::scenario::SampleValues| v.$field
    };
}
pub(crate) use val;

/// The [`Pick`] of the network statistic `field` (an `f64` field of the report's network).
macro_rules! net {
    ($field:ident) => {
        |v: &$crate::scenario::SampleValues| Some(v.network.$field)
    };
}
pub(crate) use net;

/// One series of one pack: per grid value, one [`Point`] per sample.
#[derive(Clone, Debug)]
pub struct Family {
    /// Index into the pack sets.
    pub pack: usize,
    pub pack_label: String,
    /// Palette colour of the pack: state s → s − 1, the embedded pack → 9, a file → 8, so
    /// a state keeps its colour in every figure.
    pub color: usize,
    /// Index of the series in [`series_values`].
    pub series: usize,
    pub kind: Kind,
    pub values: Vec<f64>,
    pub points: Vec<Vec<Point>>,
}

impl Family {
    /// "state 4 | bridging h0/d=0.01".
    pub fn label(&self) -> String {
        format!("{} | {}", self.pack_label, self.kind.label())
    }
}

/// Grain and cement of every grid scenario.
pub const GRID_MATERIALS: crate::material::Materials = crate::material::Materials::HYDRATE;

/// The modulus scale of the grid's reports (Ẽ_g of [`GRID_MATERIALS`]; lengths in R).
pub fn grid_scales() -> crate::units::Scales {
    crate::units::Scales {
        radius_m: 1.0,
        e_tilde_pa: GRID_MATERIALS.grain.e_tilde_pa(),
    }
}

fn scenario(set: &PackSet, sample: usize, m: Morphology, c0: f64, rigid: bool) -> Scenario {
    Scenario {
        materials: GRID_MATERIALS,
        source: set.source.clone(),
        samples: Samples::One(sample),
        morphology: m,
        model: BondModelKind::Fit,
        c0,
        tol: GRID_TOL,
        references: References {
            uncemented: c0 == 1.0,
            rigid,
            rigid_punch: rigid,
            c0_sensitivity: false,
            saturation_union: c0 == 1.0,
        },
    }
}

/// Solve the grid on every sample of every pack in `sets`.
pub fn compute(sets: &[PackSet], quick: bool, needs: &Needs) -> Result<Vec<Family>> {
    let sv = series_values(quick);
    let work: Vec<(usize, usize)> = sets
        .iter()
        .enumerate()
        .flat_map(|(p, s)| s.samples.iter().map(move |&k| (p, k)))
        .collect();
    // Per (pack, sample): per series, per value, a Point.
    let solved: Vec<Result<Vec<Vec<Point>>>> = work
        .par_iter()
        .map(|&(p, sample)| solve_sample(&sets[p], p, sample, &sv, needs))
        .collect();
    families(sets, &work, solved, &sv)
}

/// Every point of the grid `sv` on one sample of one pack (`p`, its index in the grid's
/// sets): the base solve, then the c0 = 0 and slab-bond solves `needs` asks for, in that
/// order on one engine (each solve warm-starts from the previous one).
fn solve_sample(
    set: &PackSet,
    p: usize,
    sample: usize,
    sv: &[(Kind, Vec<f64>)],
    needs: &Needs,
) -> Result<Vec<Vec<Point>>> {
    let rigid = needs.rigid_packs.contains(&p);
    let mut engine = Engine::new();
    let level = Fidelity::OneSample { tol: GRID_TOL };
    let mut out = Vec::new();
    for (kind, values) in sv {
        let mut row = Vec::new();
        for &v in values {
            let r = rigid && matches!(kind, Kind::Bridging { .. });
            let s = scenario(set, sample, kind.morphology(v), 1.0, r);
            let base = engine.evaluate(&s, level, None)?;
            row.push(Point {
                value: v,
                base,
                c0_zero: None,
                slab: None,
                slab_c0_zero: None,
            });
        }
        out.push(row);
    }
    if needs.c0_zero {
        for ((kind, values), row) in sv.iter().zip(out.iter_mut()) {
            for (&v, pt) in values.iter().zip(row.iter_mut()) {
                let s = scenario(set, sample, kind.morphology(v), 0.0, false);
                pt.c0_zero = Some(engine.evaluate(&s, level, None)?);
            }
        }
    }
    if needs.slab_packs.contains(&p) {
        let slab = |m, c0, rigid| Scenario {
            model: BondModelKind::Table,
            ..scenario(set, sample, m, c0, rigid)
        };
        for ((kind, values), row) in sv.iter().zip(out.iter_mut()) {
            let r = matches!(kind, Kind::Bridging { .. });
            for (&v, pt) in values.iter().zip(row.iter_mut()) {
                let s = slab(kind.morphology(v), 1.0, r);
                pt.slab = Some(engine.evaluate(&s, level, None)?);
            }
        }
        for ((kind, values), row) in sv.iter().zip(out.iter_mut()) {
            for (&v, pt) in values.iter().zip(row.iter_mut()) {
                let s = slab(kind.morphology(v), 0.0, false);
                pt.slab_c0_zero = Some(engine.evaluate(&s, level, None)?);
            }
        }
    }
    Ok(out)
}

/// The solved points of each (pack, sample) of `work` gathered into one family per pack and
/// series, the samples of a point side by side.
fn families(
    sets: &[PackSet],
    work: &[(usize, usize)],
    solved: Vec<Result<Vec<Vec<Point>>>>,
    sv: &[(Kind, Vec<f64>)],
) -> Result<Vec<Family>> {
    let mut fams: Vec<Family> = Vec::new();
    for (&(p, _), res) in work.iter().zip(solved) {
        let per_series = res?;
        for (si, ((kind, values), pts)) in sv.iter().zip(per_series).enumerate() {
            let i = match fams.iter().position(|f| f.pack == p && f.series == si) {
                Some(i) => i,
                None => {
                    fams.push(Family {
                        pack: p,
                        pack_label: sets[p].label.clone(),
                        color: match sets[p].source {
                            PackSource::State(s) => s as usize - 1,
                            PackSource::Embedded => 9,
                            PackSource::File(_) | PackSource::Files(_) => 8,
                        },
                        series: si,
                        kind: *kind,
                        values: values.clone(),
                        points: vec![Vec::new(); values.len()],
                    });
                    fams.len() - 1
                }
            };
            for (slot, pt) in fams[i].points.iter_mut().zip(pts) {
                slot.push(pt);
            }
        }
    }
    Ok(fams)
}

/// `pick` of a report as a number (NaN when not computed).
pub fn get(r: &Report, pick: Pick) -> f64 {
    pick(&r.values).unwrap_or(f64::NAN)
}
