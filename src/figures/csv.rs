//! The figures' file edge: the CSV of each figure's plotted points and `grid.csv` of every
//! grid solve, written with the `csv` crate from the typed figures and reports (the
//! reports are flattened to columns only here).

use super::PackSet;
use super::grid::Family;
use super::plot::Figure;
use crate::error::{Error, Result};
use crate::sweep::rows::{Row, flatten_into};
use serde_json::{Map, Value};

/// The plotted points as CSV: `panel,series,x_label,x,y_label,y,y_std` (units in the
/// axis labels; y_std empty without error bars), then the scenario columns of the series
/// ([`super::plot::Series::columns`]: pack, cementation, α or Δ/R, samples …; empty where
/// a series has none). Text fields are quoted, numbers are not.
pub fn data_csv(fig: &Figure) -> Result<String> {
    let err = |e: csv::Error| Error::Numerical(format!("cannot write the CSV of {}: {e}", fig.id));
    let mut extra: Vec<&str> = Vec::new();
    for s in fig.panels.iter().flat_map(|p| &p.series) {
        for (k, _) in &s.columns {
            if k != "series" && !extra.contains(&k.as_str()) {
                extra.push(k);
            }
        }
    }
    let mut head = csv::Writer::from_writer(Vec::new());
    let mut names = vec!["panel", "series", "x_label", "x", "y_label", "y", "y_std"];
    names.extend(&extra);
    head.write_record(&names).map_err(err)?;
    let buf = head.into_inner().map_err(|e| err(e.into_error().into()))?;
    let mut w = csv::WriterBuilder::new()
        .quote_style(csv::QuoteStyle::NonNumeric)
        .from_writer(buf);
    let column = |s: &super::plot::Series, k: &str, i: usize| -> String {
        s.columns
            .iter()
            .find(|(n, _)| n == k)
            .and_then(|(_, v)| if v.len() == 1 { v.first() } else { v.get(i) })
            .cloned()
            .unwrap_or_default()
    };
    for p in &fig.panels {
        for s in &p.series {
            for (i, (x, y)) in s.points.iter().enumerate() {
                let e = s
                    .err
                    .as_ref()
                    .and_then(|e| e.get(i))
                    .map(|e| format!("{e:e}"))
                    .unwrap_or_default();
                let (x, y) = (format!("{x:e}"), format!("{y:e}"));
                let label = if s.label.is_empty() {
                    column(s, "series", i)
                } else {
                    s.label.clone()
                };
                let mut rec = vec![p.title.clone(), label, p.x_label.clone(), x];
                rec.extend([p.y_label.clone(), y, e]);
                rec.extend(extra.iter().map(|k| column(s, k, i)));
                w.write_record(&rec).map_err(err)?;
            }
        }
    }
    let bytes = w.into_inner().map_err(|e| err(e.into_error().into()))?;
    String::from_utf8(bytes).map_err(|e| Error::Numerical(e.to_string()))
}

/// Every solve of the grid as flat rows (one per pack, sample, series and value): `pack`,
/// `sample`, `series`, `value` (α or Δ/R), the c0 = 1 report's keys, and the c0 = 0
/// report's keys prefixed `c0_0.`, the slab-bond reports' prefixed `slab.` (c0 = 1) and
/// `slab_c0_0.` when computed. The tensor is left out (it is in the `cempack solve --json`
/// of the same scenario). `sets` are the pack sets of `fams`.
pub fn grid_rows(fams: &[Family], sets: &[PackSet]) -> Vec<Row> {
    let mut out = Vec::new();
    for f in fams {
        for (value, per_sample) in f.values.iter().zip(&f.points) {
            for (pt, &sample) in per_sample.iter().zip(&sets[f.pack].samples) {
                let mut r = Map::new();
                r.insert("pack".into(), Value::from(f.pack_label.clone()));
                r.insert("sample".into(), Value::from(sample));
                r.insert("series".into(), Value::from(f.kind.label()));
                r.insert("value".into(), Value::from(*value));
                let strip = |rep: &crate::scenario::Report| {
                    // A report always serialises to an object (numbers, strings, arrays).
                    let mut v = serde_json::to_value(rep).unwrap_or(Value::Null);
                    if let Value::Object(m) = &mut v {
                        m.remove("elastic_tensor_pa");
                    }
                    v
                };
                flatten_into("", &strip(&pt.base), &mut r);
                if let Some(z) = &pt.c0_zero {
                    flatten_into("c0_0", &strip(z), &mut r);
                }
                if let Some(z) = &pt.slab {
                    flatten_into("slab", &strip(z), &mut r);
                }
                if let Some(z) = &pt.slab_c0_zero {
                    flatten_into("slab_c0_0", &strip(z), &mut r);
                }
                out.push(r);
            }
        }
    }
    out
}
