//! Export (`x`): the current scenario's report (JSON as `cempack solve --json`, and CSV with
//! the catalogue's units in the header), the current picture's data (CSV with units), an
//! SVG of the picture drawn by the plotting code of `cempack figures`, and the scenario as
//! a preset, all in one new folder `cempack-export-<n>` (never an existing one) in the
//! folder the user confirms at the prompt (pre-filled with `--export-dir`, default `.`).
//!
//! [`job`] gathers everything from the application state (pure); [`write`](fn@write) does the I/O
//! for the runtime.

use crate::figures::plot::{Figure, Panel, Series};
use crate::scenario::{Report, Scenario};
use crate::tui::pictures as charts;
use crate::tui::state::app::{App, Picture};
use crate::tui::state::controls::Control;
use crate::{Error, Result};
use serde_json::Value;
use std::path::{Path, PathBuf};

/// Prefix of the export folders.
pub const FOLDER_PREFIX: &str = "cempack-export-";

/// Everything one export writes, gathered from the application state.
#[derive(Clone, Debug)]
pub struct ExportJob {
    /// The directory the new folder is made in.
    pub parent: PathBuf,
    pub scenario: Scenario,
    /// Description written into the preset.
    pub description: String,
    /// The best report of the current scenario, if one has arrived.
    pub report: Option<Report>,
    /// The picture's title.
    pub picture: String,
    /// The picture's data files: (file name, CSV text).
    pub data: Vec<(String, String)>,
    /// The picture as a figure, when it has one (the slice has none).
    pub figure: Option<Figure>,
}

/// The export of the current state into a new folder under `parent`.
pub fn job(app: &App, parent: &Path) -> ExportJob {
    // Only a report of the current scenario: never one of a previous generation.
    let report = app
        .best()
        .filter(|(_, _, fresh)| *fresh)
        .and_then(|(_, o, _)| o.report.as_deref().cloned());
    let (data, figure) = picture_data(app);
    ExportJob {
        parent: parent.to_path_buf(),
        scenario: app.scenario.clone(),
        description: app.description.clone(),
        report,
        picture: charts::tab_title(app, app.picture),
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
    let title = charts::tab_title(app, app.picture);
    let (data, panel) = match app.picture {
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
    let Some(c) = &app.curve else {
        return (vec![], None);
    };
    let ax = charts::curve_axis(app);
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
            Some((x * to_si, n.saturation?.v, n.bulk_pa?.v, n.shear_pa?.v))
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
        &charts::tab_title(app, Picture::Curve),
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
    let Some(s) = &app.sensitivity else {
        return vec![];
    };
    let mut rows = Vec::new();
    for e in &s.entries {
        if let crate::tui::worker::sensitivity::State::Done(sl) = e.state() {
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

/// The report as one CSV row: every scalar of the JSON (nested objects joined with `.`,
/// arrays left out: the tensor and the per-sample values are in the JSON), headers with
/// the catalogue's units.
pub fn report_csv(r: &Report) -> Result<String> {
    let v = serde_json::to_value(r).map_err(|e| Error::Numerical(format!("report: {e}")))?;
    let mut cols: Vec<(String, String)> = Vec::new();
    flatten("", &v, &mut cols);
    let cell = |s: &str| {
        if s.contains([',', '"', '\n']) {
            format!("\"{}\"", s.replace('"', "\"\"").replace('\n', " "))
        } else {
            s.to_string()
        }
    };
    let header: Vec<String> = cols
        .iter()
        .map(|(k, _)| cell(&crate::catalogue::header(k)))
        .collect();
    let row: Vec<String> = cols.iter().map(|(_, x)| cell(x)).collect();
    Ok(format!("{}\n{}\n", header.join(","), row.join(",")))
}

fn flatten(prefix: &str, v: &Value, out: &mut Vec<(String, String)>) {
    match v {
        Value::Object(m) => {
            for (k, x) in m {
                let key = if prefix.is_empty() {
                    k.clone()
                } else {
                    format!("{prefix}.{k}")
                };
                flatten(&key, x, out);
            }
        }
        Value::Array(_) => {}
        Value::Null => out.push((prefix.to_string(), String::new())),
        Value::String(s) => out.push((prefix.to_string(), s.clone())),
        x => out.push((prefix.to_string(), x.to_string())),
    }
}

/// A new folder `parent/cempack-export-<n>` (the first free n from 1): made with
/// `create_dir`, which fails on an existing folder, so nothing is ever overwritten.
/// `parent` must be an existing folder: a mistyped path is refused, never created.
pub fn new_folder(parent: &Path) -> Result<PathBuf> {
    if !parent.is_dir() {
        let why = if parent.exists() {
            "not a folder: choose a folder to export into"
        } else {
            "no such folder: choose an existing folder to export into"
        };
        return Err(Error::io(parent.display(), why));
    }
    for n in 1..10_000 {
        let p = parent.join(format!("{FOLDER_PREFIX}{n}"));
        match std::fs::create_dir(&p) {
            Ok(()) => return Ok(p),
            Err(e) if e.kind() == std::io::ErrorKind::AlreadyExists => continue,
            Err(e) => return Err(Error::io(p.display(), e)),
        }
    }
    Err(Error::io(
        parent.display(),
        "no free cempack-export-<n> name",
    ))
}

fn put(dir: &Path, name: &str, text: &str) -> Result<()> {
    let p = dir.join(name);
    std::fs::write(&p, text).map_err(|e| Error::io(p.display(), e))
}

/// Write the export: the folder's path and what it lacks (empty when complete).
pub fn write(job: &ExportJob) -> Result<(PathBuf, String)> {
    let dir = new_folder(&job.parent)?;
    let mut missing = Vec::new();
    match &job.report {
        Some(r) => {
            let json = serde_json::to_string_pretty(r)
                .map_err(|e| Error::Numerical(format!("cannot write JSON: {e}")))?;
            put(&dir, "report.json", &format!("{json}\n"))?;
            put(&dir, "report.csv", &report_csv(r)?)?;
        }
        None => missing.push("no report yet".to_string()),
    }
    if job.data.is_empty() {
        missing.push(format!("no {} data yet", job.picture));
    }
    for (name, text) in &job.data {
        put(&dir, name, text)?;
    }
    match &job.figure {
        Some(f) => crate::figures::plot::render_svg(f, &dir.join("picture.svg"))?,
        None if !job.data.is_empty() => missing.push(format!("no SVG of the {}", job.picture)),
        None => {}
    }
    crate::tui::io::presets::save(&dir.join("preset.ron"), &job.scenario, &job.description)?;
    Ok((dir, missing.join(", ")))
}
