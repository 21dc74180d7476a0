//! What `x` writes for slides and handouts: an SVG of every picture with data (the slice
//! and the tornado too) whose title names the state and the values, histograms as bars,
//! axes from zero, CSVs that say their level and samples after the provenance block of
//! the command line's CSVs, and the handout's values table; and what `c` copies.

use crate::tui_compare::fill;
use crate::tui_support::*;
use cempack::tui::io::export::ExportJob;
use cempack::tui::state::app::{App, Picture};
use cempack::tui::state::controls::Control;
use cempack::tui::update::export::job;
use cempack::tui::update::{Effect, resubmit};
use ratatui::crossterm::event::KeyCode;
use std::path::Path;

/// A final app with a/R moved off its default, every picture's data and the
/// sensitivities delivered.
fn exported_app() -> App {
    let mut app = app_in(Path::new("presets"));
    select(&mut app, Control::Alpha);
    press(&mut app, KeyCode::Right);
    resubmit(&mut app);
    fill(&mut app, 1.0);
    fill_sensitivity(&mut app);
    app
}

/// The text of the first `<tag>…</tag>` of `svg`, XML entities of `&` `<` `>` undone.
fn element(svg: &str, tag: &str) -> Option<String> {
    let start = svg.find(&format!("<{tag}>"))? + tag.len() + 2;
    let end = start + svg[start..].find(&format!("</{tag}>"))?;
    Some(
        svg[start..end]
            .replace("&lt;", "<")
            .replace("&gt;", ">")
            .replace("&quot;", "\"")
            .replace("&apos;", "'")
            .replace("&amp;", "&"),
    )
}

fn picture<'a>(j: &'a ExportJob, name: &str) -> &'a cempack::figures::plot::Figure {
    &j.pictures
        .iter()
        .find(|(n, _)| n == name)
        .unwrap_or_else(|| {
            let names: Vec<&String> = j.pictures.iter().map(|(n, _)| n).collect();
            panic!("{name} in {names:?}")
        })
        .1
}

#[test]
fn every_picture_with_data_is_an_svg_whose_title_names_the_state_and_the_values() {
    let app = exported_app();
    let a = Control::Alpha.display(&app.edit.scenario);
    let j = job(&app, Path::new("out"));
    for name in [
        "curve.svg",
        "z_of_h.svg",
        "kn_histogram.svg",
        "slice.svg",
        "sensitivity.svg",
    ] {
        let svg = cempack::figures::plot::svg_text(picture(&j, name)).unwrap();
        let title = element(&svg, "title").unwrap_or_else(|| panic!("{name} has a <title>"));
        for want in [
            "embedded, bridging".to_string(),
            format!("a/R {a}"),
            "h0/d 0.010".into(),
            "G_c 3.55 GPa".into(),
            "sample 1".into(),
        ] {
            assert!(
                title.contains(&want),
                "{want} in the title of {name}: {title}"
            );
        }
    }
    // The slice draws its grains as circles and its bonds as segments, round on the page.
    let slice = &picture(&j, "slice.svg").panels[0];
    assert!(slice.equal_aspect);
    let labels: Vec<&str> = slice.series.iter().map(|s| s.label.as_str()).collect();
    assert!(labels.contains(&"grains cut by the plane") && labels.contains(&"bonds"));
    // The tornado: one pair of bars per solved slider, each named.
    let tornado = &picture(&j, "sensitivity.svg").panels[0];
    let n = app.results.sensitivity.as_ref().unwrap().entries.len();
    assert_eq!(tornado.texts.len(), n);
    let bars: usize = tornado.series.iter().map(|s| s.rects.len()).sum();
    assert_eq!(bars, 2 * n);
}

#[test]
fn the_histogram_is_bars_from_zero_and_the_axes_reach_zero() {
    let mut app = exported_app();
    app.view.picture = Picture::Histogram;
    let j = job(&app, Path::new("out"));
    let p = &j.figure.as_ref().expect("a figure").panels[0];
    let s = &p.series[0];
    assert!(s.points.is_empty() && !s.joined, "no line through the bins");
    assert_eq!(s.rects.len(), 8, "one bar per bin");
    assert!(s.rects.iter().all(|r| r[1] == 0.0 && r[3] > 0.0));
    assert!(p.y_zero && p.x_zero);
    // z(h) runs from z = 4.6: its y axis is drawn from 0, so the SVG has a tick at 0.
    app.view.picture = Picture::ZofH;
    let j = job(&app, Path::new("out"));
    let fig = j.figure.expect("a figure");
    assert!(fig.panels[0].y_zero);
    let svg = cempack::figures::plot::svg_text(&fig).unwrap();
    let texts: Vec<&str> = svg
        .split("</text>")
        .filter_map(|c| c.rsplit_once('>').map(|(_, t)| t.trim()))
        .collect();
    assert!(texts.contains(&"0"), "a 0 tick on the axes: {texts:?}");
}

/// `(key, value)` of the leading comment block of `text`.
fn block(text: &str) -> Vec<(String, String)> {
    let (lines, _) = cempack::provenance::split_comments(text);
    cempack::provenance::parse_comment_block(&lines)
        .into_iter()
        .map(|(k, v)| (k.to_string(), v.to_string()))
        .collect()
}

fn value<'a>(kv: &'a [(String, String)], key: &str) -> &'a str {
    kv.iter()
        .find(|(k, _)| k == key)
        .map(|(_, v)| v.as_str())
        .unwrap_or_else(|| panic!("{key} in {kv:?}"))
}

#[test]
fn the_csvs_start_with_the_provenance_then_say_their_level_and_samples() {
    let app = exported_app();
    let tmp = tempfile::tempdir().unwrap();
    let j = job(&app, tmp.path());
    let (dir, _) = cempack::tui::io::export::write(&j).unwrap();
    for name in ["curve.csv", "report.csv"] {
        let text = std::fs::read_to_string(dir.join(name)).unwrap();
        assert!(text.starts_with("# program: cempack\n"), "{name}:\n{text}");
        let kv = block(&text);
        assert_eq!(value(&kv, "version"), env!("CARGO_PKG_VERSION"));
        assert_eq!(value(&kv, "commit"), cempack::origin::COMMIT);
        let sc: cempack::scenario::Scenario = serde_json::from_str(value(&kv, "scenario")).unwrap();
        assert_eq!(sc, app.edit.scenario, "{name}");
        assert!(!value(&kv, "samples").is_empty(), "{name}");
        let data = cempack::provenance::strip_comments(&text);
        assert!(
            !data.starts_with('#'),
            "{name}: the header follows the block"
        );
    }
    let curve = std::fs::read_to_string(dir.join("curve.csv")).unwrap();
    let kv = block(&curve);
    assert!(
        value(&kv, "level").contains("one sample, loose tolerance"),
        "{kv:?}"
    );
    assert_eq!(value(&kv, "samples"), "sample 1");
    let report = std::fs::read_to_string(dir.join("report.csv")).unwrap();
    let kv = block(&report);
    assert_eq!(
        value(&kv, "level"),
        app.level_words(cempack::tui::worker::compute::Level::Full)
    );
    assert_eq!(value(&kv, "samples"), "mean of 5 samples");
    // Every SVG of the folder carries the same block in its <desc>.
    let svg = std::fs::read_to_string(dir.join("picture.svg")).unwrap();
    let desc = element(&svg, "desc").expect("a <desc>");
    assert_eq!(
        block(&desc)[..4],
        block(&curve)[..4],
        "program, version, commit, command"
    );
    assert!(dir.join("slice.svg").is_file() && dir.join("sensitivity.svg").is_file());
}

#[test]
fn the_handout_holds_the_values_table_and_the_pictures() {
    let app = exported_app();
    let tmp = tempfile::tempdir().unwrap();
    let (dir, _) = cempack::tui::io::export::write(&job(&app, tmp.path())).unwrap();
    let md = std::fs::read_to_string(dir.join("handout.md")).unwrap();
    assert!(md.starts_with("# cempack: embedded, bridging\n"), "{md}");
    assert!(md.contains("| symbol | value | unit | meaning |"), "{md}");
    let alpha = cempack::catalogue::entry("alpha").unwrap();
    let a = Control::Alpha.display(&app.edit.scenario);
    let row = md
        .lines()
        .find(|l| l.starts_with(&format!("| {} |", alpha.symbol)))
        .unwrap_or_else(|| panic!("a row for {} in\n{md}", alpha.symbol));
    assert!(
        row.contains(&format!("| {a} |")) && row.contains(alpha.definition),
        "{row}"
    );
    let k = cempack::catalogue::entry("bulk_pa").unwrap();
    let row = md
        .lines()
        .find(|l| l.starts_with("| K |"))
        .unwrap_or_else(|| panic!("a row for K in\n{md}"));
    assert!(
        row.contains("| MPa |") && row.contains(k.definition) && row.contains("5s 1e-8"),
        "{row}"
    );
    assert!(md.contains("](curve.svg)"), "the curve's picture: {md}");
    let html = std::fs::read_to_string(dir.join("handout.html")).unwrap();
    assert!(html.contains("<th>symbol</th><th>value</th><th>unit</th><th>meaning</th>"));
    assert!(
        html.contains(&format!("<td>{a}</td>")),
        "a/R in the HTML table"
    );
    assert!(html.contains("<svg"), "the pictures inline");
    assert!(
        html.contains("# program: cempack"),
        "the provenance at the foot"
    );
}

#[test]
fn c_copies_the_results_table_with_the_pinned_values_to_a_file_and_the_clipboard() {
    let mut app = app_in(Path::new("presets"));
    resubmit(&mut app);
    fill(&mut app, 1.0);
    press(&mut app, KeyCode::Char('p'));
    select(&mut app, Control::CementShear);
    press(&mut app, KeyCode::Right);
    resubmit(&mut app);
    fill(&mut app, 1.5);
    let tmp = tempfile::tempdir().unwrap();
    app.edit.export_dir = tmp.path().to_path_buf();
    let effects = press(&mut app, KeyCode::Char('c'));
    let [Effect::CopyResults { dir, text }] = &effects[..] else {
        panic!("one copy effect: {effects:?}")
    };
    assert_eq!(dir, tmp.path());
    // K now is 1.5 × the pinned K (1200 MPa): value, pinned value and change on K's row.
    let k_row = text
        .lines()
        .find(|l| l.starts_with("K "))
        .unwrap_or_else(|| panic!("K's row in\n{text}"));
    assert!(k_row.contains("(1200)") && k_row.contains("+50"), "{k_row}");
    assert!(text.contains("pinned"), "{text}");
    // The clipboard sequence carries the same text.
    let seq = cempack::tui::io::copy::osc52(text);
    assert!(seq.starts_with("\x1b]52;c;") && seq.ends_with('\x07'));
    assert_eq!(
        cempack::tui::io::copy::osc52_text(&seq).as_deref(),
        Some(&text[..])
    );
    // The file: a new one each time, nothing overwritten.
    let effect = effects.into_iter().next().unwrap();
    let answer = cempack::tui::run_file_effect(Path::new("presets"), effect);
    let cempack::tui::state::action::Action::Copied(path) = &answer else {
        panic!("{answer:?}")
    };
    assert_eq!(std::fs::read_to_string(path).unwrap(), *text_of(&app));
    let path = path.clone();
    cempack::tui::update(&mut app, answer);
    let status = app.view.status.as_ref().unwrap();
    assert!(
        status.text.contains("clipboard") && !status.error,
        "{}",
        status.text
    );
    let again = press(&mut app, KeyCode::Char('c'))
        .into_iter()
        .next()
        .unwrap();
    let cempack::tui::state::action::Action::Copied(second) =
        cempack::tui::run_file_effect(Path::new("presets"), again)
    else {
        panic!("a second file")
    };
    assert_ne!(second, path);
}

fn text_of(app: &App) -> String {
    cempack::tui::view::copy::results_text(app)
}
