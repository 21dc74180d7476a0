//! Flat rows of sweep results: flattening nested JSON, CSV (header `key [unit]`) and JSON
//! lines, reading both back, and merging files written by separate jobs.

use crate::error::{Error, Result};
use serde_json::{Map, Value};
use std::io::Write;
use std::path::Path;

/// A flat row: column name → scalar JSON value (number, string, bool or null).
pub type Row = Map<String, Value>;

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

/// Column order over `rows`: first-seen order.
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
    cols
}

fn cell(v: Option<&Value>) -> String {
    match v {
        None | Some(Value::Null) => String::new(),
        Some(Value::String(s)) => {
            if s.contains([',', '"', '\n']) {
                format!("\"{}\"", s.replace('"', "\"\"").replace('\n', " "))
            } else {
                s.clone()
            }
        }
        Some(x) => x.to_string(),
    }
}

/// Write `rows` as CSV: header `key [unit]`, empty cells for null or missing values.
pub fn write_csv(rows: &[Row], w: &mut dyn Write) -> std::io::Result<()> {
    let cols = columns(rows);
    let is_text = |c: &str| {
        rows.iter()
            .filter_map(|r| r.get(c))
            .any(|v| v.is_string() || v.is_boolean())
    };
    let header: Vec<String> = cols
        .iter()
        .map(|c| format!("{c} [{}]", if is_text(c) { "-" } else { unit_of(c) }))
        .collect();
    writeln!(w, "{}", header.join(","))?;
    for r in rows {
        let cells: Vec<String> = cols.iter().map(|c| cell(r.get(c))).collect();
        writeln!(w, "{}", cells.join(","))?;
    }
    Ok(())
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
    let mut out = Vec::new();
    let mut cur = String::new();
    let mut quoted = false;
    let mut chars = line.chars().peekable();
    while let Some(c) = chars.next() {
        match (c, quoted) {
            ('"', true) if chars.peek() == Some(&'"') => {
                cur.push('"');
                chars.next();
            }
            ('"', _) => quoted = !quoted,
            (',', false) => out.push(std::mem::take(&mut cur)),
            (c, _) => cur.push(c),
        }
    }
    out.push(cur);
    out
}

/// Parse CSV text written by [`write_csv`]: numbers become numbers, empty cells null,
/// the unit is stripped from the header names.
pub fn parse_csv(text: &str, origin: &str) -> Result<Vec<Row>> {
    let mut lines = text.lines().filter(|l| !l.trim().is_empty());
    let Some(header) = lines.next() else {
        return Ok(Vec::new());
    };
    let cols: Vec<String> = split_csv_line(header)
        .into_iter()
        .map(|h| match h.rfind(" [") {
            Some(i) => h[..i].to_string(),
            None => h,
        })
        .collect();
    lines
        .enumerate()
        .map(|(n, l)| {
            let cells = split_csv_line(l);
            if cells.len() != cols.len() {
                return Err(Error::format(
                    format!("{origin}:{}", n + 2),
                    format!("{} cells, the header has {}", cells.len(), cols.len()),
                ));
            }
            Ok(cols
                .iter()
                .zip(cells)
                .map(|(c, x)| {
                    let v = if x.is_empty() {
                        Value::Null
                    } else if let Ok(f) = x.parse::<f64>() {
                        serde_json::to_value(f).unwrap_or(Value::Null)
                    } else if x == "true" || x == "false" {
                        Value::Bool(x == "true")
                    } else {
                        Value::String(x)
                    };
                    (c.clone(), v)
                })
                .collect())
        })
        .collect()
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

/// Read a sweep output file; JSON lines if its first non-blank character is `{`, else CSV.
pub fn read(path: &Path) -> Result<Vec<Row>> {
    let text = std::fs::read_to_string(path).map_err(|e| Error::io(path.display(), e))?;
    let origin = path.display().to_string();
    if text.trim_start().starts_with('{') {
        parse_jsonl(&text, &origin)
    } else {
        parse_csv(&text, &origin)
    }
}

/// Join the rows of several outputs (CSV and JSON lines may be mixed), sorted by
/// (`sweep_param`, `sweep_value`) when present so split jobs come back in sweep order.
pub fn merge(paths: &[&Path]) -> Result<Vec<Row>> {
    let mut rows = Vec::new();
    for p in paths {
        rows.extend(read(p)?);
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
    Ok(rows)
}
