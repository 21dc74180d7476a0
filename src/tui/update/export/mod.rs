//! What an export (`x`) writes, gathered from the application state (pure): the current
//! scenario's report, the current picture's data as CSV with the catalogue's units in the
//! header and the level its numbers were obtained at, every picture that has data as a
//! figure for the plotting code of `cempack figures`, and the values table of the handout.
//! The runtime writes it (`crate::tui::io::export::write`), each file with the program's
//! provenance.

mod collapse;
mod curve;
mod pictures;

pub use curve::scenario_names;

use crate::figures::plot::{Figure, Panel, Series};
use crate::scenario::Scenario;
use crate::tui::io::export::ExportJob;
use crate::tui::state::app::{App, Picture};
use crate::tui::state::controls::Control;
use crate::tui::state::curve::tab_title;
use crate::tui::state::quantities::ROWS;
use crate::tui::worker::compute::Level;
use std::path::Path;

/// The export of the current state into a new folder under `parent`.
pub fn job(app: &App, parent: &Path) -> ExportJob {
    // Only a report of the current scenario: never one of a previous generation.
    let best = app.best().filter(|(_, _, fresh)| *fresh);
    let report = best.map(|(_, o, _)| o.report.clone());
    let report_notes = best
        .map(|(l, _, _)| {
            vec![
                ("level".to_string(), app.level_words(l)),
                ("samples".to_string(), samples_words(app, l)),
            ]
        })
        .unwrap_or_default();
    let (data, figure) = picture_data(app, app.view.picture);
    let pictures = Picture::ALL
        .into_iter()
        .filter_map(|p| {
            let fig = if p == app.view.picture {
                figure.clone()
            } else {
                picture_data(app, p).1
            }?;
            Some((format!("{}.svg", file_stem(p)), fig))
        })
        .collect();
    ExportJob {
        parent: parent.to_path_buf(),
        scenario: app.edit.scenario.clone(),
        description: app.edit.description.clone(),
        report,
        picture: tab_title(app, app.view.picture),
        notes: data_notes(app, app.view.picture),
        report_notes,
        data,
        figure,
        pictures,
        headline: headline(&app.edit.scenario),
        values: values_table(app),
    }
}

/// The file stem of a picture's SVG in the export folder.
fn file_stem(p: Picture) -> &'static str {
    match p {
        Picture::Curve => "curve",
        Picture::ZofH => "z_of_h",
        Picture::Histogram => "kn_histogram",
        Picture::Slice => "slice",
        Picture::Forces => "forces",
        Picture::Pressure => "pressure",
        Picture::Sensitivity => "sensitivity",
        Picture::Collapse => "collapse",
    }
}

/// The file of pin `i`'s data beside the current scenario's `stem.csv`: the first pin's
/// is `stem_pinned.csv`, the others are numbered by pin (`stem_pinned_2.csv`).
fn pinned_file(stem: &str, i: usize) -> String {
    if i == 0 {
        format!("{stem}_pinned.csv")
    } else {
        format!("{stem}_pinned_{}.csv", i + 1)
    }
}

/// Pin `i`'s name in a legend: with one pin, its values where it differs ("pinned: a/R
/// 0.20"); with several, its mark too ("pinned ×: a/R 0.20, fit").
fn pin_label(app: &App, i: usize) -> String {
    let base = &app.results.pins[i].scenario;
    if app.results.pins.len() == 1 {
        scenario_names(&app.edit.scenario, base).1
    } else {
        format!(
            "pinned {}: {}",
            crate::tui::state::compare::PIN_MARKS[i],
            crate::tui::state::compare::pin_name(&app.edit.scenario, base)
        )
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

/// A panel whose y axis reaches zero (a picture whose numbers cannot be negative starts
/// its axes there, so that no difference looks larger than it is); a log axis never does.
/// A linear axis that still leaves zero out (the curve's x, from its first point) carries
/// a break mark.
fn panel(title: &str, x: &str, y: &str, series: Vec<Series>, log_x: bool) -> Panel {
    Panel {
        title: title.into(),
        x_label: x.into(),
        y_label: y.into(),
        series,
        log_x,
        y_zero: true,
        mark_breaks: [true, true],
        ..Panel::default()
    }
}

/// The data files and figure of picture `pic` (empty while it has no data).
fn picture_data(app: &App, pic: Picture) -> (Vec<(String, String)>, Option<Figure>) {
    let title = tab_title(app, pic);
    if pic == Picture::Collapse {
        let (data, panels) = collapse::collapse(app, "Fig. 12 collapse");
        return (data, figure_of(app, pic, &title, panels));
    }
    let (data, panel) = match pic {
        Picture::Curve => curve::curve(app),
        Picture::ZofH => match app.picture_data(|p| p.z_of_h.as_ref()) {
            Some((pts, _, _)) => line_picture(
                &title,
                ["h (d)", "z", "z(h)"],
                ("z_of_h.csv", [col("h", "h0"), col("z", "z")]),
                pts,
            ),
            None => (vec![], None),
        },
        Picture::Histogram => pictures::histogram(app, &title),
        Picture::Slice => pictures::slice(app, &title),
        Picture::Forces => pictures::forces(app, &title),
        Picture::Sensitivity => pictures::sensitivity(app, &title),
        Picture::Collapse => unreachable!("drawn above"),
        Picture::Pressure => match app.picture_data(|p| p.pressure.as_ref()) {
            Some((pts, _, _)) => line_picture(
                &title,
                ["ρ = r/a", "p / (Ẽ_g δ/a)", "p(ρ)"],
                ("pressure.csv", ["rho [1]".into(), "p [1]".into()]),
                pts,
            ),
            None => (vec![], None),
        },
    };
    (
        data,
        figure_of(app, pic, &title, panel.into_iter().collect()),
    )
}

/// The figure of picture `pic` from its panels (none while it has no data): each panel's
/// title names the pack and the morphology, the caption every value and the level.
fn figure_of(app: &App, pic: Picture, title: &str, mut panels: Vec<Panel>) -> Option<Figure> {
    if panels.is_empty() {
        return None;
    }
    let sc = &app.edit.scenario;
    for p in &mut panels {
        p.title = format!("{} · {}", p.title, headline(sc));
    }
    Some(Figure {
        id: file_stem(pic).into(),
        caption: format!(
            "cempack: {title} · {} · {}",
            scenario_line(sc),
            level_note(app, pic)
        ),
        cols: panels.len(),
        panels,
        legend: Vec::new(),
    })
}

/// A picture of one line through `pts`: `[x label, y label, legend]`, its file `(name,
/// header)` of the points; both axes from zero.
fn line_picture(
    title: &str,
    [x, y, legend]: [&str; 3],
    (name, header): (&str, [String; 2]),
    pts: &[(f64, f64)],
) -> (Vec<(String, String)>, Option<Panel>) {
    let mut p = panel(title, x, y, vec![Series::line(legend, pts.to_vec())], false);
    p.x_zero = true;
    let text = csv(&header, pts.iter().map(|p| vec![p.0, p.1]));
    (vec![(name.to_string(), text)], Some(p))
}

/// The pack and the morphology: "state 4, coating".
fn headline(s: &Scenario) -> String {
    format!(
        "{}, {}",
        Control::State.display(s),
        Control::Morphology.display(s)
    )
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

/// The first sample, as the screen numbers it.
fn first_sample(app: &App) -> usize {
    app.edit.scenario.first_sample() + 1
}

/// How the exported picture's numbers were obtained: the level of its points.
fn level_note(app: &App, pic: Picture) -> String {
    let tol = app.edit.scenario.tol;
    match pic {
        Picture::Curve => format!(
            "each point: {} (sample {}, {})",
            Level::OneSample.describe(),
            first_sample(app),
            app.level_words(Level::OneSample)
        ),
        Picture::Forces => format!(
            "bond forces of sample {}, solved to relative residual {tol:.0e}",
            first_sample(app)
        ),
        Picture::Sensitivity => format!(
            "slopes on sample {}, each solved to relative residual {tol:.0e}",
            first_sample(app)
        ),
        Picture::Pressure => "one bond (slab model), no pack".into(),
        Picture::Collapse => collapse_note(app),
        _ => format!("network of sample {} (no solve)", first_sample(app)),
    }
}

/// The collapse picture's level: its current point's, and the curve's points'.
fn collapse_note(app: &App) -> String {
    let now = crate::tui::state::collapse::drawn(app).now;
    let mut s = match now {
        Some((_, l)) => format!("current point: {}", app.level_words(l)),
        None => "no current point".to_string(),
    };
    if app.results.curve.is_some() {
        s.push_str(&format!(
            "; curve points: sample {}, {}",
            first_sample(app),
            app.level_words(Level::OneSample)
        ));
    }
    s
}

/// Which samples a level's numbers are of, in words: "sample 1", "mean of samples 1–5".
fn samples_words(app: &App, l: Level) -> String {
    match app.level_basis(l) {
        (n, Some(_)) if n > 1 => format!("mean of {n} samples"),
        _ => format!("sample {}", first_sample(app)),
    }
}

/// The comment lines of the picture's data files: the picture, the level of its numbers
/// and the samples they are of.
fn data_notes(app: &App, pic: Picture) -> Vec<(String, String)> {
    let samples = match pic {
        Picture::Pressure => "none (one bond)".to_string(),
        Picture::Collapse => match crate::tui::state::collapse::drawn(app).now {
            Some((_, l)) => samples_words(app, l),
            None => format!("sample {}", first_sample(app)),
        },
        _ => format!("sample {}", first_sample(app)),
    };
    vec![
        ("picture".into(), tab_title(app, pic)),
        ("level".into(), level_note(app, pic)),
        ("samples".into(), samples),
    ]
}

/// The handout's values table: (symbol, value, unit, meaning) of every control shown and
/// every result of the current report, the meanings from the catalogue.
fn values_table(app: &App) -> Vec<[String; 4]> {
    let sc = &app.edit.scenario;
    let meaning = |id: &str| crate::catalogue::entry(id).map_or("", |e| e.definition);
    let mut rows = Vec::new();
    for c in Control::visible(sc) {
        let id = c.catalogue_id();
        let e = crate::catalogue::entry(id);
        let unit = match c {
            Control::CementShear => "GPa",
            _ => e.map_or("", |e| e.unit),
        };
        let symbol = e.map_or(c.short_label(), |e| e.symbol);
        rows.push([
            symbol.to_string(),
            c.display(sc),
            unit_text(unit),
            meaning(id).into(),
        ]);
    }
    if let Some((l, o, true)) = app.best() {
        for q in ROWS.iter().flat_map(|r| r.iter()) {
            let Some(v) = q.of(&o.report) else { continue };
            let value = format!(
                "{} ({})",
                crate::tui::format::pm(v.v, v.std),
                app.level_tag(l)
            );
            rows.push([
                q.label.to_string(),
                value,
                unit_text(q.unit),
                meaning(q.id).into(),
            ]);
        }
    }
    rows
}

/// A unit for the table: "1" and "" (dimensionless) as "–".
fn unit_text(u: &str) -> String {
    if u.is_empty() || u == "1" {
        "–".into()
    } else {
        u.into()
    }
}
