//! The K, G vs S curve's axes, as the picture, the tab title and export read them: the x
//! quantity (S, or the slider itself) and its scale, and the y quantities cycled with `y`.

use crate::scenario::SampleValues;
use crate::tui::state::app::{App, Curve, Picture};

/// The x axis of the curve: the quantity, and whether it is drawn on a log scale.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct CurveAxis {
    pub name: &'static str,
    /// True: x is S (else the slider value).
    pub along_s: bool,
    pub log: bool,
}

/// S when the curve's slider changes the saturation, else the slider itself (G_c, ν_c,
/// c0 leave S unchanged). Log when the slider is log, or for S when the solved points
/// span more than two decades.
pub fn curve_axis(app: &App) -> CurveAxis {
    let Some(c) = &app.results.curve else {
        return CurveAxis {
            name: "S",
            along_s: true,
            log: false,
        };
    };
    let ss: Vec<f64> = c
        .points
        .iter()
        .flatten()
        .map(|n| n.network.saturation)
        .filter(|s| s.is_finite())
        .collect();
    let (lo, hi) = ss
        .iter()
        .fold((f64::INFINITY, f64::NEG_INFINITY), |(a, b), &x| {
            (a.min(x), b.max(x))
        });
    let moves_s = c.control.moves_saturation();
    let along_s = moves_s && (ss.len() < 2 || hi - lo > 1e-9 * hi.abs().max(1e-12));
    if along_s {
        CurveAxis {
            name: "S",
            along_s,
            log: lo > 0.0 && hi / lo > 100.0,
        }
    } else {
        CurveAxis {
            name: c.control.short_label(),
            along_s,
            log: c.control.range().is_some_and(|r| r.log),
        }
    }
}

/// The y quantities of the curve picture, cycled with `y`.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum CurveY {
    /// K and G, MPa.
    Moduli,
    /// K/K0 and G/G0: against the uncemented pack.
    Uncemented,
    /// K/Kᵛ and G/Gᵛ: against the Voigt (affine) estimate, eq. 19.
    Voigt,
    /// P- and S-wave velocities, m/s.
    Velocities,
}

impl CurveY {
    /// The next one (`y`).
    pub fn next(self) -> CurveY {
        match self {
            CurveY::Moduli => CurveY::Uncemented,
            CurveY::Uncemented => CurveY::Voigt,
            CurveY::Voigt => CurveY::Velocities,
            CurveY::Velocities => CurveY::Moduli,
        }
    }
    /// Names of the two series.
    pub fn names(self) -> (&'static str, &'static str) {
        match self {
            CurveY::Moduli => ("K", "G"),
            CurveY::Uncemented => ("K/K0", "G/G0"),
            CurveY::Voigt => ("K/Kᵛ", "G/Gᵛ"),
            CurveY::Velocities => ("Vp", "Vs"),
        }
    }
    /// The y axis title (unit, or "ratio").
    pub fn unit(self) -> &'static str {
        match self {
            CurveY::Moduli => "MPa",
            CurveY::Uncemented | CurveY::Voigt => "ratio",
            CurveY::Velocities => "m/s",
        }
    }
    /// The tab title's y part.
    pub fn tab(self) -> String {
        let (a, b) = self.names();
        format!("{a},{b}")
    }
    /// The two values of one point, both from its one outcome.
    pub fn values(self, n: &SampleValues) -> Option<(f64, f64)> {
        let v = |x: Option<f64>| x.filter(|x| x.is_finite());
        let r = |a: Option<f64>, b: Option<f64>| match (v(a), v(b)) {
            (Some(a), Some(b)) if b != 0.0 => Some(a / b),
            _ => None,
        };
        match self {
            CurveY::Moduli => Some((v(n.bulk_pa)? / 1e6, v(n.shear_pa)? / 1e6)),
            CurveY::Uncemented => Some((
                r(n.bulk_pa, n.bulk_uncemented_pa)?,
                r(n.shear_pa, n.shear_uncemented_pa)?,
            )),
            CurveY::Voigt => Some((
                r(n.bulk_pa, n.bulk_voigt_pa)?,
                r(n.shear_pa, n.shear_voigt_pa)?,
            )),
            CurveY::Velocities => Some((v(n.vp_m_s)?, v(n.vs_m_s)?)),
        }
    }
}

/// A curve's solved points: (x on the axis, first y, second y); x is log10 on a log axis.
pub fn curve_points(c: &Curve, ax: CurveAxis, y: CurveY) -> Vec<(f64, f64, f64)> {
    c.points
        .iter()
        .zip(&c.xs)
        .filter_map(|(p, &x)| {
            let n = p.as_ref()?;
            let x = if ax.along_s {
                Some(n.network.saturation).filter(|s| s.is_finite())?
            } else {
                x
            };
            let (a, b) = y.values(n)?;
            Some((x, a, b))
        })
        .filter(|(x, _, _)| !ax.log || *x > 0.0)
        .map(|(x, a, b)| (if ax.log { x.log10() } else { x }, a, b))
        .collect()
}

/// The tab title of picture `p`: the curve's follows its x quantity.
pub fn tab_title(app: &App, p: Picture) -> String {
    match p {
        Picture::Curve => format!("{} vs {}", app.view.curve_y.tab(), curve_axis(app).name),
        other => other.title().to_string(),
    }
}
