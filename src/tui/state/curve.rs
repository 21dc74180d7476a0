//! The K, G vs S curve's axes, as the picture, the tab title and export read them: the x
//! quantity picked with `a` (S, a/R, h0/d, Δ/R) and its scale, and the y quantities
//! cycled with `y`.

use crate::scenario::{SampleValues, Scenario};
use crate::tui::state::app::{App, Curve, Picture};
use crate::tui::state::controls::Control;

/// What the curve runs along, picked with `a` (and only then): the saturation S along
/// the morphology's geometric slider (a/R for bridging, Δ/R for coating), or a/R, h0/d,
/// Δ/R themselves.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Default)]
pub enum CurveX {
    /// S, dimensionless (eq. 3), along a/R (bridging) or Δ/R (coating).
    #[default]
    S,
    /// α = a/R, dimensionless.
    Alpha,
    /// h0/d, dimensionless.
    H0,
    /// Δ/R, dimensionless.
    Delta,
}

impl CurveX {
    pub const ALL: [CurveX; 4] = [CurveX::S, CurveX::Alpha, CurveX::H0, CurveX::Delta];

    /// The next one (`a`), whether or not the scenario's morphology has it.
    pub fn next(self) -> CurveX {
        let i = CurveX::ALL.iter().position(|x| *x == self).unwrap_or(0);
        CurveX::ALL[(i + 1) % CurveX::ALL.len()]
    }

    /// The axis name (tab title, header, export).
    pub fn name(self) -> &'static str {
        match self {
            CurveX::S => "S",
            CurveX::Alpha => Control::Alpha.short_label(),
            CurveX::H0 => Control::H0.short_label(),
            CurveX::Delta => Control::Delta.short_label(),
        }
    }

    /// The slider the curve's points run along in `scenario`, or `None` when its
    /// morphology has no such parameter (a/R and h0/d for coating, Δ/R for bridging):
    /// the picture then says so instead of drawing another quantity.
    pub fn control(self, scenario: &Scenario) -> Option<Control> {
        let visible = Control::visible(scenario);
        let c = match self {
            CurveX::S => *visible
                .iter()
                .find(|c| matches!(c, Control::Alpha | Control::Delta))?,
            CurveX::Alpha => Control::Alpha,
            CurveX::H0 => Control::H0,
            CurveX::Delta => Control::Delta,
        };
        visible.contains(&c).then_some(c)
    }
}

/// The x axis of the curve: the quantity, and whether it is drawn on a log scale.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct CurveAxis {
    pub name: &'static str,
    /// True: x is S (else the slider value).
    pub along_s: bool,
    pub log: bool,
}

/// The axis the user picked (`a`): S, log when the solved points span more than two
/// decades, or the slider itself, log when the slider is.
pub fn curve_axis(app: &App) -> CurveAxis {
    let x = app.view.curve_x;
    let Some(c) = &app.results.curve else {
        return CurveAxis {
            name: x.name(),
            along_s: x == CurveX::S,
            log: false,
        };
    };
    if c.x == CurveX::S {
        let (lo, hi) = c
            .points
            .iter()
            .flatten()
            .map(|n| n.network.saturation)
            .filter(|s| s.is_finite())
            .fold((f64::INFINITY, f64::NEG_INFINITY), |(a, b), x| {
                (a.min(x), b.max(x))
            });
        CurveAxis {
            name: "S",
            along_s: true,
            log: lo > 0.0 && hi / lo > 100.0,
        }
    } else {
        CurveAxis {
            name: c.x.name(),
            along_s: false,
            log: c.control.range().is_some_and(|r| r.log),
        }
    }
}

/// The y quantities of the curve picture, cycled with `y`.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum CurveY {
    /// K and G, MPa.
    Moduli,
    /// K/K_u and G/G_u: against the uncemented pack.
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
            CurveY::Uncemented => ("K/K_u", "G/G_u"),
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

/// The tab titles of every picture on a tab line `width` columns wide (` title ` each,
/// one column before and between): [`tab_title`]'s, except the curve's, which keeps only
/// its x quantity (`vs h0/d`) when the full titles would push the last tabs off the line
/// (the picture's header names its y quantity).
pub fn tab_titles(app: &App, width: usize) -> Vec<(Picture, String)> {
    let mut titles: Vec<(Picture, String)> = Picture::ALL
        .iter()
        .map(|&p| (p, tab_title(app, p)))
        .collect();
    // One column before the first tab, ` title ` each, one between two (none after the
    // last: the rule that follows it may be cut).
    let line = |t: &[(Picture, String)]| -> usize {
        t.iter().map(|(_, s)| s.chars().count() + 3).sum::<usize>()
    };
    if line(&titles) > width {
        for (p, t) in &mut titles {
            if *p == Picture::Curve {
                *t = format!("vs {}", curve_axis(app).name);
            }
        }
    }
    titles
}

/// The pinned baseline's curve when it can be drawn on the current curve's axes
/// ([`pinned_curves`] of the first pin); `None` without a pinned curve.
pub fn pinned_curve(app: &App) -> Option<Result<&Curve, &'static str>> {
    pinned_curves(app)
        .into_iter()
        .find(|(i, _)| *i == 0)
        .map(|(_, c)| c)
}

/// Each pin's curve (by pin index) when it can be drawn on the current curve's axes: both
/// have the same x quantity (along S, the x of each point is its saturation, whatever
/// slider moved it). `Err` names the pinned curve's x quantity otherwise. Pins without a
/// curve are left out.
pub fn pinned_curves(app: &App) -> Vec<(usize, Result<&Curve, &'static str>)> {
    let Some(c) = app.results.curve.as_ref() else {
        return vec![];
    };
    app.results
        .pins
        .iter()
        .enumerate()
        .filter_map(|(i, p)| {
            let b = p.curve.as_ref()?;
            Some((i, if b.x == c.x { Ok(b) } else { Err(b.x.name()) }))
        })
        .collect()
}
