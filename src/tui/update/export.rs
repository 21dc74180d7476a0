//! What an export (`x`) writes, gathered from the application state (pure): the current
//! scenario's report, the current picture's data as CSV with the catalogue's units in the
//! header, and the picture as a figure for the plotting code of `cempack figures`. The
//! runtime writes it (`crate::tui::io::export::write`).

use crate::figures::plot::{Figure, Panel, Series};
use crate::scenario::Scenario;
use crate::tui::io::export::ExportJob;
use crate::tui::state::app::Curve;
use crate::tui::state::app::{App, Picture};
use crate::tui::state::controls::Control;
use crate::tui::state::curve::{CurveY, curve_axis, pinned_curves, tab_title};
use crate::tui::worker::compute::Level;
use std::path::Path;

/// The export of the current state into a new folder under `parent`.
pub fn job(app: &App, parent: &Path) -> ExportJob {
    // Only a report of the current scenario: never one of a previous generation.
    let report = app
        .best()
        .filter(|(_, _, fresh)| *fresh)
        .map(|(_, o, _)| o.report.clone());
    let (data, figure) = picture_data(app);
    ExportJob {
        parent: parent.to_path_buf(),
        scenario: app.edit.scenario.clone(),
        description: app.edit.description.clone(),
        report,
        picture: tab_title(app, app.view.picture),
        data,
        figure,
    }
}

/// A CSV text from a header and rows of numbers.
fn csv(header: &[String], rows: impl Iterator<Item = Vec<f64>>) -> String {
    let mut out = header.join(",");
    out.push('\n');
    for r in rows {
        let cells: Vec<String> = r.iter().map(|x| format!("{x:e}")).collect();
        out.push_str(&cells.join(","));
        out.push('\n');
    }
    out
}

/// `id [unit]` with the catalogue's unit of `unit_of`.
fn col(id: &str, unit_of: &str) -> String {
    let unit = crate::catalogue::entry(unit_of).map_or("1", |e| e.unit);
    format!("{id} [{unit}]")
}

fn panel(title: &str, x: &str, y: &str, series: Vec<Series>, log_x: bool) -> Panel {
    Panel {
        title: title.into(),
        x_label: x.into(),
        y_label: y.into(),
        series,
        log_x,
    }
}

/// The picture's data files and figure (empty while the picture has no data).
fn picture_data(app: &App) -> (Vec<(String, String)>, Option<Figure>) {
    let title = tab_title(app, app.view.picture);
    let (data, panel) = match app.view.picture {
        Picture::Curve => curve(app),
        Picture::ZofH => match app.picture_data(|p| p.z_of_h.as_ref()) {
            Some((pts, _, _)) => (
                vec![(
                    "z_of_h.csv".into(),
                    csv(
                        &[col("h", "h0"), col("z", "z")],
                        pts.iter().map(|p| vec![p.0, p.1]),
                    ),
                )],
                Some(panel(
                    &title,
                    "h (d)",
                    "z",
                    vec![Series::line("z(h)", pts.clone())],
                    false,
                )),
            ),
            None => (vec![], None),
        },
        Picture::Histogram => histogram(app, &title),
        Picture::Slice => (slice(app), None),
        Picture::Forces => forces(app, &title),
        Picture::Sensitivity => (sensitivity(app), None),
        Picture::Pressure => match app.picture_data(|p| p.pressure.as_ref()) {
            Some((pts, _, _)) => (
                vec![(
                    "pressure.csv".into(),
                    csv(
                        &[String::from("rho [1]"), String::from("p [1]")],
                        pts.iter().map(|p| vec![p.0, p.1]),
                    ),
                )],
                Some(panel(
                    &title,
                    "ρ = r/a",
                    "p / (Ẽ_g δ/a)",
                    vec![Series::line("p(ρ)", pts.clone())],
                    false,
                )),
            ),
            None => (vec![], None),
        },
    };
    let sc = &app.edit.scenario;
    let figure = panel.map(|mut p| {
        // The title names the pack and the morphology, the caption every value.
        p.title = format!(
            "{} · {}, {}",
            p.title,
            Control::State.display(sc),
            Control::Morphology.display(sc)
        );
        Figure {
            id: "picture".into(),
            caption: format!(
                "cempack: {title} · {} · {}",
                scenario_line(sc),
                level_note(app)
            ),
            panels: vec![p],
            cols: 1,
            legend: Vec::new(),
        }
    });
    (data, figure)
}

/// The scenario in one line, every visible control with its value: "embedded, sample 1,
/// bridging, a/R 0.20, h0/d 0.010, G_c 3.55 GPa, ν_c 0.30, c0 1.00, glass grains, fit bonds".
pub fn scenario_line(s: &Scenario) -> String {
    Control::visible(s)
        .into_iter()
        .map(|c| {
            let v = c.display(s);
            match c {
                Control::State | Control::Morphology => v,
                Control::Samples if v == "all" => "all samples".into(),
                Control::Samples => v,
                Control::Grain => format!("{v} grains"),
                Control::Model => format!("{v} bonds"),
                Control::CementShear => format!("G_c {v} GPa"),
                _ => format!("{} {v}", c.short_label()),
            }
        })
        .collect::<Vec<_>>()
        .join(", ")
}

/// How the exported picture's numbers were obtained: the level of its points.
fn level_note(app: &App) -> String {
    match app.view.picture {
        Picture::Curve => format!("each point: {}", Level::OneSample.describe()),
        Picture::Forces => format!(
            "bond forces of sample {}, {}",
            app.edit.scenario.first_sample() + 1,
            "scenario tolerance"
        ),
        _ => format!("network of sample {}", app.edit.scenario.first_sample() + 1),
    }
}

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
fn curve(app: &App) -> (Vec<(String, String)>, Option<Panel>) {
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
        for (k, (i, b, base)) in pinned.iter().enumerate() {
            let was = if app.results.pins.len() == 1 {
                scenario_names(&app.edit.scenario, base).1
            } else {
                format!(
                    "pinned {}: {}",
                    crate::tui::state::compare::PIN_MARKS[*i],
                    crate::tui::state::compare::pin_name(&app.edit.scenario, base)
                )
            };
            let bsolved = solved_points(b, y);
            let bc = b.control;
            let colour = 2 + 2 * k;
            series
                .push(Series::markers(format!("{na}, {was}"), xy(&bsolved, 2, bc)).colored(colour));
            series.push(
                Series::markers(format!("{nb}, {was}"), xy(&bsolved, 3, bc)).colored(colour + 1),
            );
            // The first pin's file keeps its name; the others are numbered by pin.
            let name = if *i == 0 {
                "curve_pinned.csv".to_string()
            } else {
                format!("curve_pinned_{}.csv", i + 1)
            };
            files.push((
                name,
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

fn histogram(app: &App, title: &str) -> (Vec<(String, String)>, Option<Panel>) {
    let Some((h, _, _)) = app.picture_data(|p| p.kn_hist.as_ref()) else {
        return (vec![], None);
    };
    let rows = h
        .counts
        .iter()
        .enumerate()
        .map(|(i, &c)| vec![h.edges[i], h.edges[i + 1], c as f64]);
    let text = csv(
        &[
            col("kn_low", "kn"),
            col("kn_high", "kn"),
            "count [1]".into(),
        ],
        rows,
    );
    let centres = h
        .counts
        .iter()
        .enumerate()
        .map(|(i, &c)| (0.5 * (h.edges[i] + h.edges[i + 1]), c as f64))
        .collect();
    let mut s = Series::markers("bonds per bin", centres);
    s.joined = true;
    let p = panel(title, "k_n (Ẽ_g R)", "bonds", vec![s], false);
    (vec![("kn_histogram.csv".into(), text)], Some(p))
}

/// The slice as two tables (no figure function draws circles).
fn slice(app: &App) -> Vec<(String, String)> {
    let Some((s, _, _)) = app.picture_data(|p| p.slice.as_ref()) else {
        return vec![];
    };
    let r = |n: &str| format!("{n} [R]");
    vec![
        (
            "slice_grains.csv".into(),
            csv(
                &[r("x"), r("y"), r("radius")],
                s.grains.iter().map(|g| g.to_vec()),
            ),
        ),
        (
            "slice_bonds.csv".into(),
            csv(
                &[r("x1"), r("y1"), r("x2"), r("y2")],
                s.bonds.iter().map(|b| b.to_vec()),
            ),
        ),
    ]
}

/// The bond forces of the forces picture: P(f/⟨f⟩) of the cemented bonds and the
/// uncemented contacts (the engine's densities, one row per bin centre) and the force
/// slice's bonds; the figure plots log10 P against f/⟨f⟩.
fn forces(app: &App, title: &str) -> (Vec<(String, String)>, Option<Panel>) {
    let Some(Some(Ok(fp))) = app
        .results
        .forces
        .as_ref()
        .filter(|f| f.generation == app.results.generation)
        .map(|f| f.outcome.as_ref())
    else {
        return (vec![], None);
    };
    let cem = fp.report.cemented.density();
    let unc = fp
        .report
        .uncemented
        .as_ref()
        .map(|u| u.density())
        .unwrap_or_default();
    let mut xs: Vec<f64> = cem.iter().chain(&unc).map(|p| p.0).collect();
    xs.sort_by(f64::total_cmp);
    xs.dedup();
    let at = |v: &[(f64, f64)], x: f64| v.iter().find(|p| p.0 == x).map_or(0.0, |p| p.1);
    let load = &fp.report.load;
    let dist = csv(
        &[
            "f_over_mean [1]".into(),
            format!("p_cemented_{load} [1]"),
            format!("p_uncemented_{load} [1]"),
        ],
        xs.iter().map(|&x| vec![x, at(&cem, x), at(&unc, x)]),
    );
    let r = |n: &str| format!("{n} [R]");
    let bonds = csv(
        &[r("x1"), r("y1"), r("x2"), r("y2"), "f_over_mean [1]".into()],
        fp.slice.bonds.iter().map(|b| {
            let mut row = b.segment.to_vec();
            row.push(b.f);
            row
        }),
    );
    let log = |v: &[(f64, f64)]| v.iter().map(|&(x, p)| (x, p.log10())).collect();
    let mut series = vec![Series::markers("cemented bonds", log(&cem)).colored(0)];
    if !unc.is_empty() {
        series.push(Series::markers("uncemented contacts", log(&unc)).colored(1));
    }
    let p = panel(
        &format!("{title}: P(f/⟨f⟩), {load} load"),
        "f/⟨f⟩ (< 0 tension)",
        "log10 P(f/⟨f⟩)",
        series,
        false,
    );
    (
        vec![
            ("force_distribution.csv".into(), dist),
            ("force_slice.csv".into(), bonds),
        ],
        Some(p),
    )
}

/// The solved sensitivities: one row per slider (the catalogue id of its parameter, the
/// two values in the catalogue's unit, the slopes), as `cempack sweep --sensitivity`
/// computes them.
fn sensitivity(app: &App) -> Vec<(String, String)> {
    let Some(s) = &app.results.sensitivity else {
        return vec![];
    };
    let mut rows = Vec::new();
    for e in &s.entries {
        if let crate::tui::state::sensitivity::State::Done(sl) = e.state() {
            let id = e.control.catalogue_id();
            let unit = crate::catalogue::entry(id).map_or("1", |e| e.unit);
            rows.push(format!(
                "{id},{unit},{:e},{:e},{:e},{:e}",
                sl.x_lo, sl.x_hi, sl.dlnk_dlnx, sl.dlng_dlnx
            ));
        }
    }
    if rows.is_empty() {
        return vec![];
    }
    let mut text = String::from("param,unit,x_lo,x_hi,dlnK_dlnx [1],dlnG_dlnx [1]\n");
    for r in rows {
        text.push_str(&r);
        text.push('\n');
    }
    vec![("sensitivity.csv".into(), text)]
}
