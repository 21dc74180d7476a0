//! What a sweep writes: the tidy table (default columns, chosen columns, or one row per
//! sample) or the wide table, as CSV after the provenance block or as JSON lines.

use super::SweepArgs;
use crate::error::{Error, Result};
use crate::scenario::Report;
use crate::sweep::{Job, rows, tidy};
use std::io::Write;

/// Rows to write and, for CSV, their columns and header cells (one per column).
pub(super) struct Table {
    pub rows: Vec<rows::Row>,
    pub cols: Vec<String>,
    pub header: Vec<String>,
}

/// The table of `jobs` and their reports as the flags ask: tidy (the default columns
/// that some row fills, or `--columns` as given, one row per sample with
/// `--per-sample`) or `--wide`. JSON lines rows each carry the `provenance` of their job
/// (its scenario, its packs).
pub(super) fn write_job_rows(jobs: &[Job], reports: &[Report], a: &SweepArgs) -> Result<()> {
    let scenarios = jobs.iter().map(|j| j.scenario.clone()).collect();
    let mut all = crate::cli::provenance::of(scenarios, &[]);
    let mut out = Vec::with_capacity(jobs.len());
    for (j, r) in jobs.iter().zip(reports) {
        all.add_packs(&r.packs);
        let rs = if a.wide {
            vec![rows::row(j, r)]
        } else {
            tidy::rows_of(j, r, a.per_sample)
        };
        out.extend(rs.into_iter().map(|row| (j, r, row)));
    }
    let plain: Vec<rows::Row> = out.iter().map(|(_, _, row)| row.clone()).collect();
    let (cols, header) = if a.wide {
        let cols = rows::columns(&plain);
        let header = cols.iter().map(|c| rows::wide_header(&plain, c)).collect();
        (cols, header)
    } else {
        let cols = match &a.columns {
            Some(c) => c.clone(),
            None => tidy::default_columns(&plain),
        };
        let header = cols.iter().map(|c| tidy::header(c)).collect();
        (cols, header)
    };
    let mut rows_out = Vec::with_capacity(out.len());
    for (j, r, row) in out {
        let mut row = if a.wide {
            row
        } else {
            tidy::select(std::slice::from_ref(&row), &cols).remove(0)
        };
        if a.jsonl {
            let p = crate::cli::provenance::of(vec![j.scenario.clone()], &r.packs);
            row.insert("provenance".into(), to_json(&p)?);
        }
        rows_out.push(row);
    }
    let table = Table {
        rows: rows_out,
        cols,
        header,
    };
    write_rows_with(&table, &all, "", a)
}

pub(super) fn to_json<T: serde::Serialize>(v: &T) -> Result<serde_json::Value> {
    serde_json::to_value(v).map_err(|e| Error::Numerical(format!("cannot serialise: {e}")))
}

/// Write `t` as JSON lines (the rows as they are) or as CSV after the comment block of
/// `prov` and the `extra` comment lines (the rows' own `provenance` objects left out).
pub(super) fn write_rows_with(
    t: &Table,
    prov: &crate::provenance::Provenance,
    extra: &str,
    a: &SweepArgs,
) -> Result<()> {
    let mut buf = Vec::new();
    let res = if a.jsonl {
        rows::write_jsonl(&t.rows, &mut buf)
    } else {
        buf.extend_from_slice(prov.comment_block().as_bytes());
        buf.extend_from_slice(extra.as_bytes());
        rows::write_table(&t.rows, &t.cols, &t.header, &mut buf)
    };
    res.map_err(|e| Error::io("<buffer>", e))?;
    match &a.out {
        // Atomically: a killed or failed sweep leaves the previous table whole.
        Some(p) => crate::atomic::write(p, &buf),
        None => std::io::stdout()
            .write_all(&buf)
            .map_err(|e| Error::io("<stdout>", e)),
    }
}
