//! The tidy sweep table: one row per sweep point (means and their spreads over the
//! samples) or, on request, one row per point and sample, in the catalogue's names and
//! units. The columns a study uses come by default ([`DEFAULT`]); any column of the
//! vocabulary ([`names`]) can be chosen instead. The wide table of every report key is
//! [`super::rows::row`].

use super::Job;
use super::rows::Row;
use crate::catalogue::{self, Param};
use crate::error::{Error, Result};
use crate::network::Morphology;
use crate::scenario::{PackSource, Report, SampleValues};
use serde_json::Value;

/// The default columns, in order: where the point sits (its number, state or pack,
/// morphology, parameters, bond model, tolerance), how many samples it averages (or which
/// sample a per-sample row is), K and G with their spreads, z, z*, S, the uncemented
/// references and the Voigt, Reuss and Dvorkin-Nur estimates. Columns empty in every
/// row of a table (the other morphology's parameters, a spread over one sample) are left
/// out.
pub const DEFAULT: &[&str] = &[
    "point",
    "state",
    "pack",
    "morphology",
    "alpha",
    "h0",
    "delta",
    "cement-g",
    "cement-nu",
    "c0",
    "grain-e",
    "grain-nu",
    "model",
    "tol",
    "n_samples",
    "sample",
    "bulk_pa",
    "bulk_pa_std",
    "shear_pa",
    "shear_pa_std",
    "z",
    "z_std",
    "z_star",
    "z_star_std",
    "saturation",
    "saturation_std",
    "bulk_uncemented_pa",
    "shear_uncemented_pa",
    "bulk_voigt_pa",
    "shear_voigt_pa",
    "bulk_reuss_pa",
    "bulk_dn_pa",
    "shear_dn_pa",
    "dn_saturation",
];

/// Report keys kept out of the vocabulary: deprecated aliases of other keys (their values
/// are the same numbers under a second name).
const DEPRECATED: &[&str] = &["bulk_rigid_pa", "shear_rigid_pa"];

/// The columns that are not report quantities: text columns have the unit `-`.
const TEXT: &[&str] = &["pack", "morphology", "model", "dn_saturation"];

/// The scalar report quantities of one sample, in catalogue order (tensor, stiffness
/// distributions and deprecated aliases aside).
fn quantities() -> Vec<String> {
    let keys = scalars(&SampleValues::default());
    let mut q: Vec<String> = catalogue::QUANTITIES
        .iter()
        .map(|e| e.id.to_string())
        .filter(|id| keys.contains_key(id))
        .collect();
    for k in keys.keys() {
        if !q.contains(k) {
            q.push(k.clone());
        }
    }
    q
}

/// Every column a tidy table can have, in their order: the inputs, `n_samples`, `sample`,
/// then each quantity followed by its spread `<id>_std`.
pub fn names() -> Vec<String> {
    let mut n: Vec<String> = ["point", "state", "pack", "morphology"]
        .iter()
        .map(|s| s.to_string())
        .collect();
    n.extend(inputs().iter().map(|p| p.id().to_string()));
    n.extend(["model", "n_samples", "sample"].map(String::from));
    for q in quantities() {
        let text = TEXT.contains(&q.as_str());
        n.push(q.clone());
        if !text {
            n.push(format!("{q}_std"));
        }
    }
    n
}

/// The parameters a row records as inputs (the state has its own column).
fn inputs() -> Vec<Param> {
    Param::ALL
        .into_iter()
        .filter(|p| *p != Param::State)
        .collect()
}

/// Check `--columns` names against the vocabulary: an unknown name is refused with the
/// list of valid ones; a name given twice is refused.
pub fn check_columns(cols: &[String]) -> Result<()> {
    let valid = names();
    for (k, c) in cols.iter().enumerate() {
        if !valid.contains(c) {
            return Err(Error::param(
                "columns",
                c,
                &format!("is not a column; the columns are {}", valid.join(", ")),
            ));
        }
        if cols[..k].contains(c) {
            return Err(Error::param("columns", c, "is named twice"));
        }
    }
    if cols.is_empty() {
        return Err(Error::param("columns", "", "names no column"));
    }
    Ok(())
}

/// The header cell of a tidy column: `name [unit]` with the catalogue's unit (`-` for
/// text, `1` for counts and numbers without a catalogue entry).
pub fn header(c: &str) -> String {
    let base = c.strip_suffix("_std").unwrap_or(c);
    let unit = if TEXT.contains(&c) {
        "-"
    } else {
        match catalogue::entry(base) {
            Some(e) if !e.unit.is_empty() => e.unit,
            _ => "1",
        }
    };
    format!("{c} [{unit}]")
}

/// The scalar values of one sample by report key (numbers keep their type: a count of one
/// sample stays an integer).
fn scalars(v: &SampleValues) -> Row {
    let mut out = Row::new();
    if let Ok(Value::Object(m)) = serde_json::to_value(v) {
        for (k, x) in m {
            let scalar = !(x.is_object() || x.is_array()) && k != "elastic_tensor_pa";
            if scalar && !DEPRECATED.contains(&k.as_str()) {
                out.insert(k, x);
            }
        }
    }
    out
}

/// The input columns of a job: its number, state or pack, morphology, every parameter
/// its scenario has (integers as integers), the bond model.
fn input_cells(job: &Job) -> Row {
    let s = &job.scenario;
    let mut m = Row::new();
    m.insert("point".into(), Value::from(job.point));
    match &s.source {
        PackSource::State(n) => m.insert("state".into(), Value::from(*n)),
        PackSource::Embedded => m.insert("pack".into(), Value::from("embedded")),
        PackSource::File(p) => m.insert("pack".into(), Value::from(p.display().to_string())),
        // A sample set: its files joined by `;`, as in the wide table's `in_source`.
        PackSource::Files(ps) => {
            let names: Vec<String> = ps.iter().map(|p| p.display().to_string()).collect();
            m.insert("pack".into(), Value::from(names.join(";")))
        }
    };
    let morph = match s.morphology {
        Morphology::Bridging { .. } => "bridging",
        Morphology::Coating { .. } => "coating",
    };
    m.insert("morphology".into(), Value::from(morph));
    for p in inputs() {
        if let Some(v) = p.get(s) {
            let v = if p.def().integer {
                Value::from(v as i64)
            } else {
                serde_json::to_value(v).unwrap_or(Value::Null)
            };
            m.insert(p.id().into(), v);
        }
    }
    m.insert("model".into(), Value::from(s.model.name()));
    m
}

/// The tidy rows of one job: one row of means and spreads, or with `per_sample` one row
/// per sample evaluated (a report of one sample gives that sample's row).
pub fn rows_of(job: &Job, report: &Report, per_sample: bool) -> Vec<Row> {
    let inputs = input_cells(job);
    if per_sample {
        let samples: Vec<&SampleValues> = if report.per_sample.is_empty() {
            vec![&report.values]
        } else {
            report.per_sample.iter().collect()
        };
        return samples
            .into_iter()
            .zip(&report.samples)
            .map(|(v, &k)| {
                let mut r = inputs.clone();
                r.insert("sample".into(), Value::from(k));
                r.extend(scalars(v));
                r
            })
            .collect();
    }
    let mut r = inputs;
    r.insert("n_samples".into(), Value::from(report.n_samples));
    if let [k] = report.samples[..] {
        r.insert("sample".into(), Value::from(k));
    }
    r.extend(scalars(&report.values));
    for (k, st) in &report.std.0 {
        r.insert(
            format!("{k}_std"),
            serde_json::to_value(st.std).unwrap_or(Value::Null),
        );
    }
    vec![r]
}

/// Keep the `columns` of each row (a column a row lacks stays missing: an empty cell).
pub fn select(rows: &[Row], columns: &[String]) -> Vec<Row> {
    rows.iter()
        .map(|r| {
            columns
                .iter()
                .filter_map(|c| r.get(c).map(|v| (c.clone(), v.clone())))
                .collect()
        })
        .collect()
}

/// The default columns that some row fills (null in every row: left out).
pub fn default_columns(rows: &[Row]) -> Vec<String> {
    DEFAULT
        .iter()
        .filter(|c| {
            rows.iter()
                .any(|r| r.get(**c).is_some_and(|v| !v.is_null()))
        })
        .map(|c| c.to_string())
        .collect()
}

/// The order of tidy columns gathered from several tables: the default columns first in
/// their order, then the vocabulary's order.
pub fn order(cols: &mut [String]) {
    let vocab = names();
    let rank = |c: &String| {
        (
            DEFAULT.iter().position(|d| d == c).unwrap_or(usize::MAX),
            vocab.iter().position(|d| d == c).unwrap_or(usize::MAX),
        )
    };
    cols.sort_by_key(rank);
}

/// Whether every column is a tidy column (a table written by [`rows_of`]).
pub fn is_tidy(cols: &[String]) -> bool {
    let vocab = names();
    cols.iter().all(|c| vocab.contains(c))
}
