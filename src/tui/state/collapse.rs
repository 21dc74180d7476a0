//! Fig. 12's collapse: the moduli made dimensionless by the mean normal bond stiffness,
//! K d/⟨k_n⟩ and G d/⟨k_n⟩, against the bond density z Φ. The paper finds every state and
//! both morphologies near one nearly linear curve in these coordinates (section 3.4), so a
//! scenario's point says whether its moduli are what its bonds and their number predict.
//! The numbers are the engine report's own fields (K, G, ⟨k_n⟩, z, Φ) and the scenario's
//! grain modulus Ẽ_g; nothing else enters.

use crate::scenario::{Report, SampleValues, Scenario};
use crate::tui::state::app::App;
use crate::tui::worker::compute::Level;

/// One scenario's point on Fig. 12's axes.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Point {
    /// Bond density z Φ: coordination of the pruned network times the solid fraction,
    /// dimensionless (Fig. 12's abscissa).
    pub z_phi: f64,
    /// K d/⟨k_n⟩: bulk modulus times the grain diameter d = 2R over the mean normal bond
    /// stiffness, dimensionless (Fig. 12a).
    pub k: f64,
    /// G d/⟨k_n⟩, dimensionless (Fig. 12b).
    pub g: f64,
}

/// The point of one set of values (a report's means, or one sample's) of a scenario with
/// grain modulus `e_tilde_pa` (Ẽ_g = E_g/(1 − ν_g²), Pa, eq. 4). ⟨k_n⟩ is stored in Ẽ_g R,
/// so K d/⟨k_n⟩ = 2 K/(Ẽ_g ⟨k_n⟩/(Ẽ_g R)): the radius cancels. `None` without solved
/// moduli or with no bond stiffness to divide by.
pub fn of_values(v: &SampleValues, e_tilde_pa: f64) -> Option<Point> {
    let (k, g) = (v.bulk_pa?, v.shear_pa?);
    let kn = v.network.kn_mean_egr * e_tilde_pa / 2.0;
    let z_phi = v.network.z * v.network.phi;
    let p = Point {
        z_phi,
        k: k / kn,
        g: g / kn,
    };
    (kn > 0.0 && [p.z_phi, p.k, p.g].iter().all(|x| x.is_finite())).then_some(p)
}

/// The point of a report of scenario `sc`: its means over the samples (K and ⟨k_n⟩
/// averaged first, then divided, as the report's other ratios of means).
pub fn of_report(r: &Report, sc: &Scenario) -> Option<Point> {
    of_values(&r.values, sc.materials.grain.e_tilde_pa())
}

/// What the collapse picture draws: the current scenario's point (with the level it was
/// solved at), each pin's, and the current curve's points (one sample each, along its
/// slider) as the path the scenario takes in these coordinates.
#[derive(Clone, Debug, Default, PartialEq)]
pub struct Drawn {
    pub now: Option<(Point, Level)>,
    /// (pin index, its point).
    pub pins: Vec<(usize, Point)>,
    pub path: Vec<Point>,
}

/// The collapse picture's points. The current point is of the current generation only: a
/// stale report may be of another grain, whose Ẽ_g is not the current one.
pub fn drawn(app: &App) -> Drawn {
    let sc = &app.edit.scenario;
    let now = app
        .results
        .pick(|o| o.report.values.bulk_pa.is_some())
        .filter(|(_, _, fresh)| *fresh)
        .and_then(|(l, o, _)| Some((of_report(&o.report, sc)?, l)));
    let level = now.map_or(Level::Full, |(_, l)| l);
    let pins = app
        .results
        .pins
        .iter()
        .enumerate()
        .filter_map(|(i, b)| {
            let r = b.report(level, |r| r.values.bulk_pa.is_some())?;
            Some((i, of_report(r, &b.scenario)?))
        })
        .collect();
    let e = sc.materials.grain.e_tilde_pa();
    let path = app
        .results
        .curve
        .as_ref()
        .filter(|c| c.key.materials == sc.materials)
        .map(|c| {
            c.points
                .iter()
                .flatten()
                .filter_map(|v| of_values(v, e))
                .collect()
        })
        .unwrap_or_default();
    Drawn { now, pins, path }
}
