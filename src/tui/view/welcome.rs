//! The first-start overlay: what the screen shows, in a few lines, and the five keys to
//! start with. Drawn over everything until a key closes it (`crate::tui::io::welcome`
//! remembers that it was seen).

use crate::tui::theme::Theme;
use ratatui::Frame;
use ratatui::layout::{Constraint, Rect};
use ratatui::text::{Line, Span};
use ratatui::widgets::{Block, Clear, Paragraph};

/// The overlay's size: it fits 80×24.
pub const SIZE: (u16, u16) = (76, 15);

/// The title of the overlay.
pub const TITLE: &str = " what am I looking at — any key closes this ";

/// The parts of the screen: (where, what it shows).
const PARTS: [(&str, &str); 4] = [
    ("left", "the controls: the pack of grains and its cement"),
    (
        "right",
        "the results: stiffness K, G of the cemented pack beside K_u, G_u",
    ),
    ("", "uncemented; each row's tag says how it was computed"),
    (
        "below",
        "a picture of the pack or of the results (Tab: the next)",
    ),
];

/// The five keys to start with: (key, what it does).
pub const KEYS: [(&str, &str); 5] = [
    ("↑↓", "pick a control"),
    ("←→", "change it"),
    ("i", "explain it"),
    ("L", "lessons"),
    ("?", "help"),
];

/// The overlay's lines.
pub fn lines(th: Theme) -> Vec<Line<'static>> {
    let mut out = vec![
        Line::raw("cempack computes how cement bonds between grains stiffen a granular"),
        Line::raw("material (Theocharis, Roux and Langlois 2020), and shows why."),
        Line::raw(""),
    ];
    for (k, v) in PARTS {
        out.push(Line::from(vec![
            Span::styled(format!(" {k:<6} "), th.accent()),
            Span::raw(v),
        ]));
    }
    out.push(Line::raw(""));
    out.push(Line::raw("five keys to start:"));
    let mut keys = Vec::new();
    for (k, v) in KEYS {
        keys.push(Span::styled(format!(" {k} "), th.accent()));
        keys.push(Span::raw(format!("{v}  ")));
    }
    out.push(Line::from(keys));
    out.push(Line::raw(""));
    out.push(Line::raw(
        "Shown on the first start only; ? lists every key, g the terms.",
    ));
    out
}

/// Draw the overlay centred on `area`.
pub fn draw(frame: &mut Frame, area: Rect, th: Theme) {
    let rect = area.centered(Constraint::Length(SIZE.0), Constraint::Length(SIZE.1));
    frame.render_widget(Clear, rect);
    let block = Block::bordered().title(TITLE);
    let inner = block.inner(rect);
    frame.render_widget(block, rect);
    frame.render_widget(Paragraph::new(lines(th)), inner);
}
