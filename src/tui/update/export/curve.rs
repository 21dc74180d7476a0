//! The curve's export: the points the picture shows (slider value, S, the y pair shown),
//! and the pinned scenario's curve as a second series and file when the picture draws it.

use super::{col, csv, panel};
use crate::figures::plot::{Panel, Series};
use crate::scenario::Scenario;
use crate::tui::state::app::{App, Curve, Picture};
use crate::tui::state::controls::Control;
use crate::tui::state::curve::{CurveY, curve_axis, pinned_curves, tab_title};

/// The catalogue ids of the two y quantities of the curve, and the factor from the
/// picture's unit ([`CurveY::values`]: MPa for the moduli) to the file's SI unit.
fn y_ids(y: CurveY) -> ([&'static str; 2], f64) {
    match y {
        CurveY::Moduli => (["bulk_pa", "shear_pa"], 1e6),
        CurveY::Uncemented => (["k_over_k0", "g_over_g0"], 1.0),
        CurveY::Voigt => (["k_over_kv", "g_over_gv"], 1.0),
        CurveY::Velocities => (["vp_m_s", "vs_m_s"], 1.0),
    }
}

/// One curve's solved points: (slider value in SI, S, first y, second y), the y pair the
/// picture shows, in SI.
fn solved_points(c: &Curve, y: CurveY) -> Vec<[f64; 4]> {
    let to_si = slider_to_si(c.control);
    let (_, scale) = y_ids(y);
    c.points
        .iter()
        .zip(&c.xs)
        .filter_map(|(p, &x)| {
            let n = p.as_ref()?;
            let s = Some(n.network.saturation).filter(|v| v.is_finite())?;
            let (a, b) = y.values(n)?;
            Some([x * to_si, s, a * scale, b * scale])
        })
        .collect()
}

/// The factor from a slider's screen unit to SI: the slider shows G_c in GPa.
fn slider_to_si(c: Control) -> f64 {
    if c == Control::CementShear { 1e9 } else { 1.0 }
}

/// The names of the current and the pinned scenario in a legend: the values of the
/// controls in which they differ ("now: state 4, a/R 0.35", "pinned: state 1, a/R 0.20").
pub fn scenario_names(cur: &Scenario, base: &Scenario) -> (String, String) {
    let mut a = Vec::new();
    let mut b = Vec::new();
    for c in Control::visible(cur) {
        let (x, y) = (c.display(cur), c.display(base));
        if x == y {
            continue;
        }
        let named = |v: &str| match c {
            // Their values name themselves: "state 4", "all", "coating", "slab".
            Control::State
            | Control::Samples
            | Control::Morphology
            | Control::Model
            | Control::Grain => v.to_string(),
            _ => format!("{} {v}", c.short_label()),
        };
        a.push(named(&x));
        b.push(named(&y));
    }
    if a.is_empty() {
        return ("now".into(), "pinned".into());
    }
    (
        format!("now: {}", a.join(", ")),
        format!("pinned: {}", b.join(", ")),
    )
}

/// The curve as the picture shows it: the slider value (catalogue unit), S and the y pair
/// shown (`y`), with catalogue ids and units in the header; the pinned scenario's curve,
/// when the picture draws it (same axes), as a second file and a second pair of series
/// whose legend names each scenario.
pub(super) fn curve(app: &App) -> (Vec<(String, String)>, Option<Panel>) {
    let Some(c) = &app.results.curve else {
        return (vec![], None);
    };
    let ax = curve_axis(app);
    let y = app.view.curve_y;
    let id = c.control.catalogue_id();
    let ([ya, yb], _) = y_ids(y);
    // A curve's own slider column (the pinned curve's may differ when both run along S).
    let header_of = |id: &str| {
        [
            col(id, id),
            col("saturation", "saturation"),
            col(ya, ya),
            col(yb, yb),
        ]
    };
    let header = header_of(id);
    let solved = solved_points(c, y);
    let mut files = vec![(
        "curve.csv".to_string(),
        csv(&header, solved.iter().map(|p| p.to_vec())),
    )];
    let (_, scale) = y_ids(y);
    // Points on the picture's axes: S or the slider (screen unit), y in the picture's unit.
    let xy = |pts: &[[f64; 4]], k: usize, control: Control| -> Vec<(f64, f64)> {
        let to_si = slider_to_si(control);
        pts.iter()
            .map(|p| (if ax.along_s { p[1] } else { p[0] / to_si }, p[k] / scale))
            .collect()
    };
    let (na, nb) = y.names();
    // Every pin whose curve the picture draws (same x quantity), with its scenario.
    let pinned: Vec<(usize, &Curve, &Scenario)> = pinned_curves(app)
        .into_iter()
        .filter_map(|(i, b)| Some((i, b.ok()?, &app.results.pins[i].scenario)))
        .collect();
    let mut series = Vec::new();
    if pinned.is_empty() {
        series.push(Series::markers(na, xy(&solved, 2, c.control)).colored(0));
        series.push(Series::markers(nb, xy(&solved, 3, c.control)).colored(1));
    } else {
        // One pin: the legend names both by what differs; several: the current one is
        // "now" and each pin is named by its mark and what differs from "now".
        let now = match pinned.as_slice() {
            [(_, _, base)] if app.results.pins.len() == 1 => {
                scenario_names(&app.edit.scenario, base).0
            }
            _ => "now".to_string(),
        };
        let cc = c.control;
        series.push(Series::markers(format!("{na}, {now}"), xy(&solved, 2, cc)).colored(0));
        series.push(Series::markers(format!("{nb}, {now}"), xy(&solved, 3, cc)).colored(1));
        for (k, (i, b, _)) in pinned.iter().enumerate() {
            let was = super::pin_label(app, *i);
            let bsolved = solved_points(b, y);
            let bc = b.control;
            let colour = 2 + 2 * k;
            series
                .push(Series::markers(format!("{na}, {was}"), xy(&bsolved, 2, bc)).colored(colour));
            series.push(
                Series::markers(format!("{nb}, {was}"), xy(&bsolved, 3, bc)).colored(colour + 1),
            );
            files.push((
                super::pinned_file("curve", *i),
                csv(
                    &header_of(bc.catalogue_id()),
                    bsolved.iter().map(|p| p.to_vec()),
                ),
            ));
        }
    }
    let x_label = if ax.along_s {
        "S".to_string()
    } else {
        c.control.label().to_string()
    };
    let y_label = format!("{na}, {nb} ({})", y.unit());
    let p = panel(
        &tab_title(app, Picture::Curve),
        &x_label,
        &y_label,
        series,
        ax.log,
    );
    (files, Some(p))
}
