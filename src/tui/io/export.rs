//! Export (`x`): the current scenario's report (JSON as `cempack solve --json`, and CSV with
//! the catalogue's units in the header), the current picture's data (CSV with units), an
//! SVG of the picture drawn by the plotting code of `cempack figures` (`picture.svg`), an
//! SVG of every picture that has data, a one-page handout (`handout.md`, `handout.html`:
//! the values table and the pictures) and the scenario as a preset, all in one new folder
//! `cempack-export-<n>` (never an existing one) in the folder the user confirms at the
//! prompt (pre-filled with `--export-dir`, default `.`).
//!
//! Every CSV starts with the provenance block of the command line's CSVs (`# key: value`
//! lines from [`crate::origin`]), then the level and samples of its numbers; every SVG
//! carries the same block in its `<desc>`.
//!
//! The update gathers everything from the application state into an [`ExportJob`] (pure,
//! `crate::tui::update::export`); [`write`](fn@write) does the I/O for the runtime.

use crate::figures::plot::Figure;
use crate::provenance::Provenance;
use crate::scenario::{Report, Scenario};
use crate::{Error, Result};
use serde_json::Value;
use std::path::{Path, PathBuf};

/// Prefix of the export folders.
pub const FOLDER_PREFIX: &str = "cempack-export-";

/// Everything one export writes, gathered from the application state.
#[derive(Clone, Debug, Default)]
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
    /// The picture as a figure, when it has data.
    pub figure: Option<Figure>,
    /// Comment lines of the picture's data files (`# key: value` after the provenance):
    /// the picture, the level of its numbers, the samples.
    pub notes: Vec<(String, String)>,
    /// The same for `report.csv`.
    pub report_notes: Vec<(String, String)>,
    /// Every picture that has data: (SVG file name, figure), for the handout.
    pub pictures: Vec<(String, Figure)>,
    /// The handout's heading: the pack and the morphology.
    pub headline: String,
    /// The handout's values table: symbol, value, unit, meaning.
    pub values: Vec<[String; 4]>,
}

impl ExportJob {
    /// The provenance of this export: this program, the scenario, the packs of its report.
    pub fn provenance(&self) -> Provenance {
        let packs = self.report.as_ref().map_or(&[][..], |r| &r.packs[..]);
        crate::origin::of(vec![self.scenario.clone()], packs)
    }
}

/// `text` (a CSV) after the provenance block and `notes` as `# key: value` lines.
pub fn with_block(block: &str, notes: &[(String, String)], text: &str) -> String {
    let mut out = block.to_string();
    for (k, v) in notes {
        out.push_str(&format!("# {k}: {}\n", v.replace(['\n', '\r'], " ")));
    }
    out.push_str(text);
    out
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

/// Write `dir/name` atomically ([`crate::atomic::write`]): a killed export leaves each of
/// its files whole or absent.
fn put(dir: &Path, name: &str, text: &str) -> Result<()> {
    crate::atomic::write(&dir.join(name), text.as_bytes())
}

/// Write the export: the folder's path and what it lacks (empty when complete).
pub fn write(job: &ExportJob) -> Result<(PathBuf, String)> {
    let dir = new_folder(&job.parent)?;
    let block = job.provenance().comment_block();
    let mut missing = Vec::new();
    match &job.report {
        Some(r) => {
            let json = serde_json::to_string_pretty(r)
                .map_err(|e| Error::Numerical(format!("cannot write JSON: {e}")))?;
            put(&dir, "report.json", &format!("{json}\n"))?;
            let csv = with_block(&block, &job.report_notes, &report_csv(r)?);
            put(&dir, "report.csv", &csv)?;
        }
        None => missing.push("no report yet".to_string()),
    }
    if job.data.is_empty() {
        missing.push(format!("no {} data yet", job.picture));
    }
    for (name, text) in &job.data {
        put(&dir, name, &with_block(&block, &job.notes, text))?;
    }
    let svg = |f: &Figure| crate::figures::plot::svg_text_with(f, &block);
    match &job.figure {
        Some(f) => put(&dir, "picture.svg", &svg(f)?)?,
        None if !job.data.is_empty() => missing.push(format!("no SVG of the {}", job.picture)),
        None => {}
    }
    for (name, f) in &job.pictures {
        put(&dir, name, &svg(f)?)?;
    }
    put(&dir, "handout.md", &super::handout::markdown(job, &block))?;
    put(&dir, "handout.html", &super::handout::html(job, &block)?)?;
    crate::tui::io::presets::save(&dir.join("preset.ron"), &job.scenario, &job.description)?;
    Ok((dir, missing.join(", ")))
}
