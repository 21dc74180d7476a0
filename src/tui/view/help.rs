//! The `?` overlay: every binding of the keymap table by context, then the result tags,
//! flowed top to bottom into as many 39-column columns (two blank columns between them) as the terminal holds. When even
//! that is too little (80×24 with every context), the overlay scrolls (↑↓ a line, PgUp/PgDn
//! a column) and "more ↑" / "more ↓" lines say what is hidden.

use crate::tui::state::keymap::{BINDINGS, Context, MOUSE, context_name};
use crate::tui::theme::Theme;
use crate::tui::view::panels::WARNING_MARK;
use crate::tui::worker::compute::Level;
use ratatui::Frame;
use ratatui::layout::{Constraint, Layout, Rect};
use ratatui::style::{Modifier, Style};
use ratatui::text::{Line, Span};
use ratatui::widgets::{Block, Clear, Paragraph};

/// Width of one column of the overlay.
const COLUMN: u16 = 39;

/// Contexts in the order the overlay lists them.
const ORDER: [Context; 7] = [
    Context::Main,
    Context::Global,
    Context::Help,
    Context::Prompt,
    Context::List,
    Context::Confirm,
    Context::Lesson,
];

/// Every line of the overlay, in order.
pub fn lines(th: Theme) -> Vec<Line<'static>> {
    let mut out = Vec::new();
    for ctx in ORDER {
        out.push(Line::styled(context_name(ctx), th.accent()));
        for bd in BINDINGS.iter().filter(|b| b.context == ctx) {
            push_wrapped(&mut out, &bd.keys_label(), bd.help);
        }
    }
    out.push(Line::styled("mouse", th.accent()));
    for (gesture, effect) in MOUSE {
        push_wrapped(&mut out, gesture, effect);
    }
    out.push(Line::styled("result tags", th.accent()));
    push_wrapped(&mut out, "inst", Level::Instant.brief());
    push_wrapped(&mut out, "1s 1e-4", "1 sample, solver tolerance 1e-4");
    push_wrapped(&mut out, "5s 1e-8", "mean of 5 samples, tolerance 1e-8");
    push_wrapped(&mut out, "~tag", "previous scenario (refining)");
    push_wrapped(
        &mut out,
        WARNING_MARK,
        "outside the paper's range or a model's validity, or not physical: i says why",
    );
    out.push(Line::styled(GLOSSARY_TITLE, th.accent()));
    for (term, meaning) in GLOSSARY {
        push_wrapped(&mut out, term, meaning);
    }
    out
}

/// The heading of the glossary section (`g` opens the overlay there).
pub const GLOSSARY_TITLE: &str = "glossary";

/// The terms the screens use, in plain words: (term, meaning).
pub const GLOSSARY: &[(&str, &str)] = &[
    (
        "bond",
        "cement joining two grains: a disk of radius a (bridge) or a coat's neck",
    ),
    ("a, a/R", "bond radius; over grain radius"),
    ("R, d", "grain radius and diameter: the unit of lengths"),
    (
        "b",
        "radius of the Hertz contact disk where pressed grains touch",
    ),
    (
        "h0, h0/d",
        "largest gap a bridge spans, over the grain diameter",
    ),
    ("Δ, Δ/R", "coating thickness; over grain radius"),
    ("S", "saturation: cement volume over pore volume"),
    ("S∪", "S counting overlapping bridges once"),
    (
        "rattler",
        "a grain with too few bonds to carry load, left out",
    ),
    ("pruning", "removing rattlers and their bonds, repeatedly"),
    ("z, z*", "bonds per grain; z* after pruning the rattlers"),
    ("z*c", "z* of the uncemented contacts of a paper state"),
    ("x1", "fraction of grains left out as rattlers"),
    (
        "⟨kn⟩ ẼgR",
        "mean bond stiffness in units of the grain's Ẽ_g R",
    ),
    ("Ẽ_g", "grain modulus E_g/(1−ν_g²), the Hertz contact's"),
    (
        "K, G",
        "bulk and shear modulus: resistance to squeezing, to shearing",
    ),
    ("K_u, G_u", "moduli of the same pack without cement"),
    (
        "K₁/K₀, G₁/G₀, G1/G0",
        "moduli with c0 = 1 over those with c0 = 0 (Fig. 9)",
    ),
    ("Vp, Vs", "speeds of compression and shear waves"),
    (
        "ν*",
        "the pack's Poisson ratio: sideways bulge under a squeeze",
    ),
    (
        "Kᵛ, Gᵛ, Kᴿ",
        "the Voigt estimates of K, G; the Reuss one of K (eq. 21)",
    ),
    ("K^rigid", "K with a cement as stiff as the grain (Fig. 14)"),
    ("⟨kt⟩", "mean tangential (sliding) bond stiffness"),
    ("k_n, k_t", "normal and tangential stiffness of one bond"),
    (
        "h_m R/a²",
        "gap parameter of a bond across a gap h_m (Fig. 3)",
    ),
    ("P(f/⟨f⟩)", "how many bonds carry f times the mean force"),
    (
        "G_c, ν_c, G_g",
        "cement shear modulus, Poisson ratio; grain's G",
    ),
    ("Φ", "solid fraction: grain volume over total volume"),
    (
        "zΦ",
        "z times Φ: bonds per unit volume; Fig. 12 plots K d/⟨kn⟩ against it",
    ),
    ("N", "number of grains in the pack"),
    (
        "kPa, MPa, GPa",
        "pressure and modulus units: 10³, 10⁶, 10⁹ Pa",
    ),
    (
        "inst, 1s, 5s",
        "level tags: no solve; 1 or 5 samples solved (then the tolerance)",
    ),
    ("1smp", "drawn from one sample"),
    ("z(h)", "bonds per grain against the bonding range h"),
    (
        "p(r)",
        "pressure the cement puts on a grain, against radius",
    ),
    (
        "dlnK/dlnx, d lnK, d lnG",
        "sensitivity: % change of K (G) per % of the slider",
    ),
    ("Fig., eq.", "a figure, an equation of the paper"),
    (
        "Voigt",
        "estimate if every grain followed the mean strain: an upper bound",
    ),
    ("Reuss", "estimate under uniform stress: a lower bound"),
    ("DN, Dvorkin-Nur", "Dvorkin-Nur's cemented-sand formula"),
    ("c0", "how much bonds resist rolling and twist (eq. 13)"),
    (
        "A–D, L",
        "the paper's protocols that made the states (Tables 1-2)",
    ),
    (
        "pcg",
        "the iterative solver (preconditioned conjugate gradient)",
    ),
    (
        "deflated",
        "with a coarse correction for floppy grain groups",
    ),
    ("sgs", "symmetric Gauss-Seidel preconditioner"),
    ("17 it", "iterations the solver took"),
    ("direct", "a factorised solve, no iterations"),
];

/// Columns of a line's description: a line never comes nearer the next column than two
/// blank columns.
const TEXT: usize = COLUMN as usize - 15;

/// `  keys       description` lines, the description wrapped at word boundaries into
/// [`TEXT`] columns (continuation lines indented under it).
fn push_wrapped(out: &mut Vec<Line<'static>>, keys: &str, text: &str) {
    let mut rows: Vec<String> = vec![String::new()];
    for word in text.split(' ') {
        let last = rows.last_mut().expect("one row");
        if !last.is_empty() && last.chars().count() + 1 + word.chars().count() > TEXT {
            rows.push(word.to_string());
        } else {
            if !last.is_empty() {
                last.push(' ');
            }
            last.push_str(word);
        }
    }
    // Keys too long for their column get a line of their own.
    let mut keys = keys;
    if keys.chars().count() > 10 {
        out.push(Line::styled(
            format!("  {keys}"),
            Style::new().add_modifier(Modifier::BOLD),
        ));
        keys = "";
    }
    for (i, row) in rows.into_iter().enumerate() {
        let head = if i == 0 { keys } else { "" };
        out.push(Line::from(vec![
            Span::styled(
                format!("  {head:<10} "),
                Style::new().add_modifier(Modifier::BOLD),
            ),
            Span::raw(row),
        ]));
    }
}

/// The overlay's box in `area` and its layout: (box, columns, lines per column).
pub fn layout(area: Rect, n: usize) -> (Rect, u16, usize) {
    let cols = (area.width.saturating_sub(2) / COLUMN).clamp(1, 4);
    let per = n.div_ceil(cols as usize) as u16;
    let w = (cols * COLUMN + 2).min(area.width);
    let h = (per + 2).min(area.height);
    let rect = area.centered(Constraint::Length(w), Constraint::Length(h));
    (rect, cols, h.saturating_sub(2).max(1) as usize)
}

/// The largest useful scroll offset for `n` lines in `slots` places: from there on the
/// rest fits below the "more ↑" line.
pub fn max_offset(n: usize, slots: usize) -> usize {
    if n <= slots { 0 } else { n + 1 - slots.max(2) }
}

/// The lines shown from line `offset` in `slots` places, with a marker line where lines
/// are hidden above or below.
fn window(all: Vec<Line<'static>>, offset: usize, slots: usize, th: Theme) -> Vec<Line<'static>> {
    if all.len() <= slots {
        return all;
    }
    let off = offset.min(max_offset(all.len(), slots));
    let mut out = Vec::new();
    let mut room = slots;
    if off > 0 {
        out.push(Line::styled("  more ↑ (↑ or PgUp)", th.dim()));
        room -= 1;
    }
    let rest = &all[off..];
    if rest.len() > room {
        out.extend_from_slice(&rest[..room - 1]);
        out.push(Line::styled("  more ↓ (↓ or PgDn)", th.dim()));
    } else {
        out.extend_from_slice(rest);
    }
    out
}

/// Draw the overlay over `area`, scrolled to line `offset`.
pub fn draw(frame: &mut Frame, area: Rect, th: Theme, offset: usize) {
    let all = lines(th);
    let (rect, cols, rows) = layout(area, all.len());
    let all = window(all, offset, rows * cols as usize, th);
    frame.render_widget(Clear, rect);
    let block = Block::bordered().title(" help — ? or Esc to close ");
    let inner = block.inner(rect);
    frame.render_widget(block, rect);
    let areas = Layout::horizontal(vec![Constraint::Length(COLUMN); cols as usize]).split(inner);
    for (chunk, a) in all.chunks(rows).zip(areas.iter()) {
        frame.render_widget(Paragraph::new(chunk.to_vec()), *a);
    }
}
