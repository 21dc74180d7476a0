//! The sweep's file edge: a job and its typed report flattened into one row ([`row`]), CSV
//! (header `key [unit]`, written and read with the `csv` crate) and JSON lines, reading both
//! back, and merging files written by separate jobs. Rows exist only here, at the files.

use super::Job;
use crate::error::{Error, Result};
use crate::material::Materials;
use crate::network::Morphology;
use crate::scenario::{PackSource, Report};
use serde_json::{Map, Value};
use std::io::Write;
use std::path::Path;

/// A flat row: column name → scalar JSON value (number, string, bool or null).
pub type Row = Map<String, Value>;

/// One row of the wide table: the sweep columns (the point's number, `param`, `value`,
/// the grid's other values, the scenario's morphology and materials) followed by the
/// flattened report ([`flatten_into`]).
pub fn row(job: &Job, report: &Report) -> Row {
    let mut m = Map::new();
    m.insert("point".into(), Value::from(job.point));
    for (p, v) in &job.grid {
        m.insert(format!("sweep_grid.{}", p.id()), Value::from(*v));
    }
    m.insert("sweep_param".into(), Value::from(job.param.name()));
    m.insert("sweep_value".into(), Value::from(job.value));
    let (alpha, h0, delta) = match job.scenario.morphology {
        Morphology::Bridging { alpha, h0_d } => (Some(alpha), Some(h0_d), None),
        Morphology::Coating { delta } => (None, None, Some(delta)),
    };
    m.insert("in_alpha".into(), alpha.into());
    m.insert("in_h0_d".into(), h0.into());
    m.insert("in_delta".into(), delta.into());
    let Materials { cement, .. } = job.scenario.materials;
    m.insert("in_gc_pa".into(), cement.shear_pa.into());
    m.insert("in_nuc".into(), cement.poisson.into());
    m.insert("in_c0".into(), job.scenario.c0.into());
    m.insert("in_model".into(), job.scenario.model.name().into());
    let state = match &job.scenario.source {
        PackSource::State(s) => Value::from(*s),
        PackSource::Embedded => Value::from("embedded"),
        PackSource::File(p) => Value::from(p.display().to_string()),
        // A sample set: its files, each named (the provenance block has their checksums).
        PackSource::Files(v) => Value::from(
            v.iter()
                .map(|p| p.display().to_string())
                .collect::<Vec<_>>()
                .join(";"),
        ),
    };
    m.insert("in_source".into(), state);
    // A report always serialises (numbers, strings, arrays); the fallback is never taken.
    let report = serde_json::to_value(report).unwrap_or(Value::Null);
    flatten_into("", &report, &mut m);
    m
}

/// Flatten `v` into `out`: objects join keys with `.`, arrays use the index
/// (`elastic_tensor_pa.0.1`, `per_sample.2.bulk_pa`).
pub fn flatten_into(prefix: &str, v: &Value, out: &mut Row) {
    let key = |k: &str| {
        if prefix.is_empty() {
            k.to_string()
        } else {
            format!("{prefix}.{k}")
        }
    };
    match v {
        Value::Object(m) => {
            for (k, x) in m {
                flatten_into(&key(k), x, out);
            }
        }
        Value::Array(a) => {
            for (i, x) in a.iter().enumerate() {
                flatten_into(&key(&i.to_string()), x, out);
            }
        }
        x => {
            out.insert(prefix.to_string(), x.clone());
        }
    }
}

/// Unit of a column, from the key naming convention of the reports: `_pa` Pa, `_m_s` m/s,
/// `_egr` Ẽ_g R, `_ms` ms, `_kg_m3` kg/m³, `_d` d (grain diameters); everything else is
/// dimensionless ("1") or a label ("-" for strings, decided by the caller).
pub fn unit_of(key: &str) -> &'static str {
    let last = key
        .rsplit('.')
        .find(|s| s.parse::<usize>().is_err())
        .unwrap_or(key);
    let base = last.strip_suffix("_std").unwrap_or(last);
    let table = [
        ("_pa", "Pa"),
        ("_m_s", "m/s"),
        ("_egr", "Eg~ R"),
        ("_ms", "ms"),
        ("_kg_m3", "kg/m3"),
        ("_h0_d", "d"),
        ("_delta", "R"),
        ("_alpha", "R"),
    ];
    if key.contains("elastic_tensor_pa") {
        return "Pa";
    }
    if key.starts_with("kn.") || key.starts_with("kt.") {
        return if key.contains(".counts.") {
            "1"
        } else {
            "Eg~ R"
        };
    }
    if base == "a_mean" {
        return "R";
    }
    for (suffix, unit) in table {
        if base.ends_with(suffix) {
            return unit;
        }
    }
    "1"
}

/// Column order over `rows`: the keys of every row, sorted by name with array indices in
/// numeric order (`counts.2` before `counts.10`, `per_sample.9` before `per_sample.10`).
pub fn columns(rows: &[Row]) -> Vec<String> {
    let mut cols: Vec<String> = Vec::new();
    let mut seen = std::collections::HashSet::new();
    for r in rows {
        for k in r.keys() {
            if seen.insert(k.clone()) {
                cols.push(k.clone());
            }
        }
    }
    cols.sort_by(|a, b| natural_key(a).cmp(&natural_key(b)));
    cols
}

/// One `.`-separated segment of a column name: array indices sort as numbers, before names.
#[derive(PartialEq, Eq, PartialOrd, Ord)]
enum Segment<'a> {
    Index(u64),
    Name(&'a str),
}

/// The sort key of a column name: its segments, indices as numbers (the text order of the
/// report's keys otherwise).
fn natural_key(c: &str) -> Vec<Segment<'_>> {
    c.split('.')
        .map(|s| s.parse().map_or(Segment::Name(s), Segment::Index))
        .collect()
}

/// The CSV text of a cell: empty for null or missing, strings as they are (the writer
/// quotes them when needed), numbers in their shortest round-trip form.
fn cell(v: Option<&Value>) -> String {
    match v {
        None | Some(Value::Null) => String::new(),
        Some(Value::String(s)) => s.clone(),
        Some(x) => x.to_string(),
    }
}

fn csv_error(e: csv::Error) -> std::io::Error {
    std::io::Error::other(e.to_string())
}

/// The header cell of a wide column: `key [unit]`, `-` for text.
pub fn wide_header(rows: &[Row], c: &str) -> String {
    let is_text = rows
        .iter()
        .filter_map(|r| r.get(c))
        .any(|v| v.is_string() || v.is_boolean());
    format!("{c} [{}]", if is_text { "-" } else { unit_of(c) })
}

/// Write `rows` as CSV: header `key [unit]`, empty cells for null or missing values.
pub fn write_csv(rows: &[Row], w: &mut dyn Write) -> std::io::Result<()> {
    let cols = columns(rows);
    let header: Vec<String> = cols.iter().map(|c| wide_header(rows, c)).collect();
    write_table(rows, &cols, &header, w)
}

/// Write the `cols` of `rows` as CSV under the `header` cells (one per column), empty
/// cells for null or missing values.
pub fn write_table(
    rows: &[Row],
    cols: &[String],
    header: &[String],
    w: &mut dyn Write,
) -> std::io::Result<()> {
    let mut out = csv::Writer::from_writer(w);
    out.write_record(header).map_err(csv_error)?;
    for r in rows {
        out.write_record(cols.iter().map(|c| cell(r.get(c))))
            .map_err(csv_error)?;
    }
    out.flush()
}

/// Write `rows` as JSON lines (one object per line).
pub fn write_jsonl(rows: &[Row], w: &mut dyn Write) -> std::io::Result<()> {
    for r in rows {
        writeln!(w, "{}", Value::Object(r.clone()))?;
    }
    Ok(())
}

/// Split one CSV line (double-quoted cells may contain commas, `""` is a quote).
pub fn split_csv_line(line: &str) -> Vec<String> {
    let mut r = csv::ReaderBuilder::new()
        .has_headers(false)
        .flexible(true)
        .from_reader(line.as_bytes());
    match r.records().next() {
        Some(Ok(rec)) => rec.iter().map(String::from).collect(),
        _ => vec![String::new()],
    }
}

/// A CSV cell read back: empty is null, an integer an integer (written from one: a float
/// always prints with a `.` or an exponent), another number a float, `true`/`false` a
/// boolean, the rest text.
fn value_of(x: &str) -> Value {
    if x.is_empty() {
        Value::Null
    } else if let Ok(i) = x.parse::<i64>() {
        Value::from(i)
    } else if let Ok(u) = x.parse::<u64>() {
        Value::from(u)
    } else if let Ok(f) = x.parse::<f64>() {
        serde_json::to_value(f).unwrap_or(Value::Null)
    } else if x == "true" || x == "false" {
        Value::Bool(x == "true")
    } else {
        Value::String(x.to_string())
    }
}

/// Parse CSV text written by [`write_csv`]: numbers become numbers, empty cells null,
/// the unit is stripped from the header names. Errors name `origin:line`.
pub fn parse_csv(text: &str, origin: &str) -> Result<Vec<Row>> {
    parse_csv_table(text, origin).map(|t| t.1)
}

/// [`parse_csv`] with the header cells as written (names with their units).
pub fn parse_csv_table(text: &str, origin: &str) -> Result<(Vec<String>, Vec<Row>)> {
    let mut r = csv::ReaderBuilder::new()
        .has_headers(true)
        .flexible(true)
        // The provenance block (`# key: value` lines, [`crate::provenance`]).
        .comment(Some(b'#'))
        .from_reader(text.as_bytes());
    let at = |line: u64, why: String| Error::format(format!("{origin}:{line}"), why);
    let header: Vec<String> = match r.headers() {
        Ok(h) => h.iter().map(String::from).collect(),
        Err(e) => return Err(at(1, e.to_string())),
    };
    let cols: Vec<String> = match r.headers() {
        Ok(h) => h
            .iter()
            .map(|h| match h.rfind(" [") {
                Some(i) => h[..i].to_string(),
                None => h.to_string(),
            })
            .collect(),
        Err(e) => return Err(at(1, e.to_string())),
    };
    if cols.iter().all(String::is_empty) {
        return Ok((Vec::new(), Vec::new()));
    }
    let mut rows = Vec::new();
    for rec in r.records() {
        let rec = rec.map_err(|e| {
            let line = e.position().map_or(0, |p| p.line());
            at(line, e.to_string())
        })?;
        let line = rec.position().map_or(0, |p| p.line());
        if rec.iter().all(str::is_empty) && rec.len() <= 1 {
            continue;
        }
        if rec.len() != cols.len() {
            return Err(at(
                line,
                format!("{} cells, the header has {}", rec.len(), cols.len()),
            ));
        }
        rows.push(
            cols.iter()
                .zip(rec.iter())
                .map(|(c, x)| (c.clone(), value_of(x)))
                .collect(),
        );
    }
    Ok((header, rows))
}

/// Parse JSON-lines text.
pub fn parse_jsonl(text: &str, origin: &str) -> Result<Vec<Row>> {
    text.lines()
        .enumerate()
        .filter(|(_, l)| !l.trim().is_empty())
        .map(|(n, l)| match serde_json::from_str::<Value>(l) {
            Ok(Value::Object(m)) => Ok(m),
            Ok(_) => Err(Error::format(
                format!("{origin}:{}", n + 1),
                "not a JSON object",
            )),
            Err(e) => Err(Error::format(format!("{origin}:{}", n + 1), e)),
        })
        .collect()
}

/// Read a sweep output file; JSON lines if its first non-blank character is `{`, else CSV
/// (its leading `#` comment block skipped).
pub fn read(path: &Path) -> Result<Vec<Row>> {
    read_input(path).map(|i| i.rows)
}

/// A sweep output file as read: its rows, its leading comment block (the provenance of a
/// CSV file; JSON lines carry theirs in each row) and the SHA-256 of its bytes.
#[derive(Clone, Debug)]
pub struct Input {
    pub rows: Vec<Row>,
    /// The header cells of a CSV file as written (`name [unit]`); empty for JSON lines.
    pub header: Vec<String>,
    pub comments: Vec<String>,
    pub sha256: String,
}

/// Read a sweep output file ([`read`]) with its comment block and digest.
pub fn read_input(path: &Path) -> Result<Input> {
    let bytes = std::fs::read(path).map_err(|e| Error::io(path.display(), e))?;
    let origin = path.display().to_string();
    let text = std::str::from_utf8(&bytes).map_err(|e| Error::format(&origin, e))?;
    let (comments, _) = crate::provenance::split_comments(text);
    let (header, rows) = if text.trim_start().starts_with('{') {
        (Vec::new(), parse_jsonl(text, &origin)?)
    } else {
        parse_csv_table(text, &origin)?
    };
    Ok(Input {
        rows,
        header,
        comments: comments.into_iter().map(String::from).collect(),
        sha256: crate::provenance::sha256_hex(&bytes),
    })
}

/// Join the rows of several outputs (CSV and JSON lines may be mixed), sorted by
/// (`point`, `sample`) — or, in files without point numbers, by (`sweep_param`,
/// `sweep_value`) — so split jobs come back in sweep order.
pub fn merge(paths: &[&Path]) -> Result<Vec<Row>> {
    let inputs = paths
        .iter()
        .map(|p| read_input(p))
        .collect::<Result<Vec<_>>>()?;
    Ok(merge_inputs(inputs))
}

/// The rows of `inputs` joined and sorted as [`merge`] does.
pub fn merge_inputs(inputs: Vec<Input>) -> Vec<Row> {
    let mut rows = Vec::new();
    for i in inputs {
        rows.extend(i.rows);
    }
    let int = |r: &Row, k: &str| r.get(k).and_then(Value::as_u64).unwrap_or(0);
    if rows.iter().all(|r| r.contains_key("point")) {
        rows.sort_by_key(|r| (int(r, "point"), int(r, "sample")));
        return rows;
    }
    let key = |r: &Row| {
        (
            r.get("sweep_param")
                .and_then(|v| v.as_str())
                .unwrap_or("")
                .to_string(),
            r.get("sweep_value")
                .and_then(|v| v.as_f64())
                .unwrap_or(f64::NAN),
        )
    };
    rows.sort_by(|a, b| {
        let (ka, kb) = (key(a), key(b));
        ka.0.cmp(&kb.0).then(ka.1.total_cmp(&kb.1))
    });
    rows
}
