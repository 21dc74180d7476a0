//! The one-page handout of an export (`handout.md`, `handout.html`): the scenario, the
//! values table (symbol, value, unit, meaning, from the catalogue) and the pictures a
//! lecturer puts on a slide — the one on screen and the curve — with their captions, and
//! the provenance block at the foot. The HTML embeds its pictures (one file to hand out);
//! the Markdown links the SVGs written beside it.

use crate::Result;
use crate::figures::plot::{Figure, svg_text_with, xml_escape};
use crate::tui::io::export::ExportJob;

/// The pictures of the handout: the one on screen, and the curve when another is shown
/// (two fit one page beside the table).
fn shown(job: &ExportJob) -> Vec<&(String, Figure)> {
    let current = job.figure.as_ref().map(|f| format!("{}.svg", f.id));
    let mut v: Vec<&(String, Figure)> = job
        .pictures
        .iter()
        .filter(|(n, _)| Some(n) == current.as_ref())
        .collect();
    v.extend(
        job.pictures
            .iter()
            .filter(|(n, _)| n == "curve.svg" && Some(n) != current.as_ref()),
    );
    v
}

/// A Markdown table cell: no line break, `|` escaped.
fn md_cell(s: &str) -> String {
    s.replace('|', "\\|").replace('\n', " ")
}

/// The handout as Markdown.
pub fn markdown(job: &ExportJob, block: &str) -> String {
    let mut s = format!("# cempack: {}\n\n", job.headline);
    s.push_str("| symbol | value | unit | meaning |\n|---|---|---|---|\n");
    for r in &job.values {
        let cells: Vec<String> = r.iter().map(|c| md_cell(c)).collect();
        s.push_str(&format!("| {} |\n", cells.join(" | ")));
    }
    for (name, f) in shown(job) {
        s.push_str(&format!(
            "\n![{}]({name})\n\n{}\n",
            md_cell(&f.panels.first().map_or(String::new(), |p| p.title.clone())),
            f.caption
        ));
    }
    s.push_str("\n```\n");
    s.push_str(block);
    s.push_str("```\n");
    s
}

/// The handout as one HTML page with its pictures inline.
pub fn html(job: &ExportJob, block: &str) -> Result<String> {
    let e = xml_escape;
    let mut s =
        String::from("<!DOCTYPE html>\n<html lang=\"en\">\n<head>\n<meta charset=\"utf-8\">\n");
    s.push_str(&format!("<title>cempack: {}</title>\n", e(&job.headline)));
    s.push_str(
        "<style>\n@page { size: A4; margin: 12mm; }\n\
         body { font-family: sans-serif; font-size: 10pt; margin: 0 auto; max-width: 190mm; }\n\
         table { border-collapse: collapse; width: 100%; }\n\
         th, td { border-bottom: 1px solid #ccc; padding: 1px 6px; text-align: left; }\n\
         .pictures { display: flex; gap: 4mm; }\n\
         figure { flex: 1; margin: 2mm 0; }\n\
         figure svg { width: 100%; height: auto; }\n\
         figcaption, pre { font-size: 7pt; color: #333333; white-space: pre-wrap; }\n\
         </style>\n</head>\n<body>\n",
    );
    s.push_str(&format!("<h1>cempack: {}</h1>\n", e(&job.headline)));
    s.push_str(
        "<table>\n<thead><tr><th>symbol</th><th>value</th><th>unit</th><th>meaning</th></tr></thead>\n<tbody>\n",
    );
    for r in &job.values {
        let cells: Vec<String> = r.iter().map(|c| format!("<td>{}</td>", e(c))).collect();
        s.push_str(&format!("<tr>{}</tr>\n", cells.concat()));
    }
    s.push_str("</tbody>\n</table>\n<div class=\"pictures\">\n");
    for (_, f) in shown(job) {
        let svg = svg_text_with(f, block)?;
        // The SVG element itself, without an XML declaration a page cannot hold.
        let body = svg.find("<svg").map_or(&svg[..], |i| &svg[i..]);
        s.push_str(&format!(
            "<figure>\n{body}\n<figcaption>{}</figcaption>\n</figure>\n",
            e(&f.caption)
        ));
    }
    s.push_str(&format!(
        "</div>\n<pre>{}</pre>\n</body>\n</html>\n",
        e(block)
    ));
    Ok(s)
}
