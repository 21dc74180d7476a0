//! `--merge`: sweep outputs written by separate jobs joined into one table in sweep
//! order, with the provenance of every input.

use super::SweepArgs;
use super::output::{Table, write_rows_with};
use crate::error::{Error, Result};
use crate::scenario::Scenario;
use crate::sweep::{rows, tidy};
use std::path::PathBuf;

/// `--merge`: the rows of the inputs in sweep order. A CSV output starts with the
/// provenance block of the merge (this command), the scenarios and packs the inputs
/// record, and one `input` line per file (its SHA-256 and the commit it was written by).
pub(super) fn run_merge(a: &SweepArgs) -> Result<()> {
    let mut block = crate::cli::provenance::of(Vec::new(), &[]);
    let mut inputs = Vec::with_capacity(a.merge.len());
    let mut input_lines = String::new();
    let mut seen: Vec<(PathBuf, String, &PathBuf)> = Vec::new();
    for path in &a.merge {
        let input = rows::read_input(path)?;
        let canon = std::fs::canonicalize(path).map_err(|e| Error::io(path.display(), e))?;
        if let Some((_, _, first)) = seen
            .iter()
            .find(|(c, h, _)| *c == canon || *h == input.sha256)
        {
            return Err(Error::param(
                "merge",
                path.display(),
                &format!(
                    "is given twice: it is {} (same file or same contents); each input once",
                    first.display()
                ),
            ));
        }
        seen.push((canon, input.sha256.clone(), path));
        let mut commit = "unknown".to_string();
        let block_of_csv = crate::provenance::parse_comment_block(
            &input
                .comments
                .iter()
                .map(String::as_str)
                .collect::<Vec<_>>(),
        );
        for (k, v) in block_of_csv {
            match k {
                "commit" => commit = v.to_string(),
                "scenario" => {
                    let sc: Scenario = serde_json::from_str(v).map_err(|e| {
                        Error::format(path.display(), format!("provenance scenario: {e}"))
                    })?;
                    block.scenarios.push(sc);
                }
                "pack" => block.add_packs(&[pack_line(v, path)?]),
                _ => {}
            }
        }
        for row in &input.rows {
            if let Some(p) = row.get("provenance") {
                let p: crate::provenance::Provenance = serde_json::from_value(p.clone())
                    .map_err(|e| Error::format(path.display(), format!("provenance: {e}")))?;
                commit = p.commit.clone();
                block.scenarios.extend(p.scenarios);
                block.add_packs(&p.packs);
            }
        }
        input_lines.push_str(&format!(
            "# input: sha256 {} commit {commit} {}\n",
            input.sha256,
            path.display()
        ));
        inputs.push(input);
    }
    let table = merged_table(inputs);
    write_rows_with(&table, &block, &input_lines, a)
}

/// The inputs' rows in sweep order under their columns: the inputs' own header when they
/// all have the same one, else the union of their columns in the tidy order (or the wide
/// table's), each header cell as an input wrote it.
fn merged_table(inputs: Vec<rows::Input>) -> Table {
    let same = inputs.windows(2).all(|w| w[0].header == w[1].header);
    let mut written = std::collections::HashMap::new();
    for i in &inputs {
        for h in &i.header {
            let name = h.rfind(" [").map_or(h.as_str(), |k| &h[..k]).to_string();
            written.entry(name).or_insert_with(|| h.clone());
        }
    }
    let first_header = inputs.first().map(|i| i.header.clone()).unwrap_or_default();
    let rows = rows::merge_inputs(inputs);
    if same && !first_header.is_empty() {
        let cols = first_header
            .iter()
            .map(|h| h.rfind(" [").map_or(h.as_str(), |k| &h[..k]).to_string())
            .collect();
        return Table {
            rows,
            cols,
            header: first_header,
        };
    }
    let plain: Vec<rows::Row> = rows
        .iter()
        .map(|r| {
            let mut r = r.clone();
            r.remove("provenance");
            r
        })
        .collect();
    let mut cols = rows::columns(&plain);
    let tidy = tidy::is_tidy(&cols);
    if tidy {
        tidy::order(&mut cols);
    }
    let header = cols
        .iter()
        .map(|c| match written.get(c) {
            Some(h) => h.clone(),
            None if tidy => tidy::header(c),
            None => rows::wide_header(&plain, c),
        })
        .collect();
    Table { rows, cols, header }
}

/// A `# pack: sample K sha256 HEX FILE` value read back.
fn pack_line(v: &str, path: &std::path::Path) -> Result<crate::provenance::PackDigest> {
    let bad = || Error::format(path.display(), format!("provenance pack line `{v}`"));
    let mut w = v.splitn(5, ' ');
    let (Some("sample"), Some(k), Some("sha256"), Some(h), Some(f)) =
        (w.next(), w.next(), w.next(), w.next(), w.next())
    else {
        return Err(bad());
    };
    Ok(crate::provenance::PackDigest {
        sample: k.parse().map_err(|_| bad())?,
        file: f.to_string(),
        sha256: h.to_string(),
    })
}
