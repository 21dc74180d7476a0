//! The results table as plain text, what `c` copies: the panel's lines without styles,
//! every row at full detail so that a pinned scenario's values and the changes are all
//! there whatever the terminal's width.

use crate::tui::state::app::App;
use crate::tui::state::quantities::ROWS;
use crate::tui::theme::Theme;
use crate::tui::view::panels::{Detail, levels_line, pack_line, table_row};
use ratatui::text::Line;

fn text_of(line: &Line<'_>) -> String {
    let s: String = line.spans.iter().map(|s| s.content.as_ref()).collect();
    s.trim_end().to_string()
}

/// The results table as lines of plain text: a heading, the pack line, each row of
/// numbers with its level tag (with a pinned scenario: value, pinned value in brackets,
/// Δ %), the levels line.
pub fn results_text(app: &App) -> String {
    let th = Theme { colour: false };
    let pinned = app.results.baseline().is_some();
    let detail = if pinned { Detail::Full } else { Detail::Plain };
    // Room for the widest row and its level tag, so that no tag gives way.
    let width = (0..ROWS.len())
        .map(|r| table_row(app, r, detail, th).used())
        .max()
        .unwrap_or(0)
        + 16;
    let mut lines = vec![
        if pinned {
            "cempack results: value (pinned value) Δ %".to_string()
        } else {
            "cempack results".to_string()
        },
        pack_line(app),
    ];
    for r in (0..ROWS.len()).filter(|&r| app.row_shown(r)) {
        lines.push(text_of(&table_row(app, r, detail, th).line(width, th)));
    }
    lines.push(text_of(&levels_line(app, th, width)));
    let mut s = lines.join("\n");
    s.push('\n');
    s
}
