//! What an export (`x`) writes, gathered from the application state (pure): the current
//! scenario's report, the current picture's data as CSV with the catalogue's units in the
//! header, and the picture as a figure for the plotting code of `cempack figures`. The
//! runtime writes it (`crate::tui::io::export::write`).

use crate::figures::plot::{Figure, Panel, Series};
use crate::tui::io::export::ExportJob;
use crate::tui::state::app::{App, Picture};
use crate::tui::state::controls::Control;
use crate::tui::state::curve::{curve_axis, tab_title};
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
    let figure = panel.map(|p| Figure {
        id: "picture".into(),
        caption: format!("cempack application export: {title}"),
        panels: vec![p],
        cols: 1,
        legend: Vec::new(),
    });
    (data, figure)
}

/// K, G along the curve's slider: the slider value (catalogue unit), S, K and G.
fn curve(app: &App) -> (Vec<(String, String)>, Option<Panel>) {
    let Some(c) = &app.results.curve else {
        return (vec![], None);
    };
    let ax = curve_axis(app);
    let id = c.control.catalogue_id();
    // The slider shows G_c in GPa; files are SI.
    let to_si = if c.control == Control::CementShear {
        1e9
    } else {
        1.0
    };
    let solved: Vec<(f64, f64, f64, f64)> = c
        .points
        .iter()
        .zip(&c.xs)
        .filter_map(|(p, &x)| {
            let n = p.as_ref()?;
            let finite = |v: f64| Some(v).filter(|v| v.is_finite());
            Some((
                x * to_si,
                finite(n.network.saturation)?,
                finite(n.bulk_pa?)?,
                finite(n.shear_pa?)?,
            ))
        })
        .collect();
    let text = csv(
        &[
            col(id, id),
            col("saturation", "saturation"),
            col("bulk_pa", "bulk_pa"),
            col("shear_pa", "shear_pa"),
        ],
        solved.iter().map(|&(x, s, k, g)| vec![x, s, k, g]),
    );
    let xy = |f: fn(&(f64, f64, f64, f64)) -> f64| -> Vec<(f64, f64)> {
        solved
            .iter()
            .map(|p| (if ax.along_s { p.1 } else { p.0 / to_si }, f(p) / 1e6))
            .collect()
    };
    let x_label = if ax.along_s {
        "S".to_string()
    } else {
        c.control.label().to_string()
    };
    let p = panel(
        &tab_title(app, Picture::Curve),
        &x_label,
        "modulus (MPa)",
        vec![
            Series::markers("K", xy(|p| p.2)).colored(0),
            Series::markers("G", xy(|p| p.3)).colored(1),
        ],
        ax.log,
    );
    (vec![("curve.csv".into(), text)], Some(p))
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
            rows.push(format!(
                "{id},{:e},{:e},{:e},{:e}",
                sl.x_lo, sl.x_hi, sl.dlnk_dlnx, sl.dlng_dlnx
            ));
        }
    }
    if rows.is_empty() {
        return vec![];
    }
    let mut text =
        String::from("param,x_lo [param unit],x_hi [param unit],dlnK_dlnx [1],dlnG_dlnx [1]\n");
    for r in rows {
        text.push_str(&r);
        text.push('\n');
    }
    vec![("sensitivity.csv".into(), text)]
}
