//! The explain pane (`i`): for a control, a results cell or a picture, plain words first
//! (what it is, why it matters, the physical picture: `crate::tui::view::plain`), then
//! the paper's terms: its catalogue entry (the definition, the formula, the paper's
//! equation or figure, the unit), the current value with the level and the samples
//! behind it, each pinned scenario's value and the change against it, and where the value
//! stands against its validity (Dvorkin-Nur's calibration, pruned grains, extrapolated
//! bonds). The pane is 78×16 (it fits 80×24); what does not fit scrolls with ↑↓ and
//! PgUp/PgDn.

use crate::scenario::Rule;
use crate::scenario::validity::DN_QUANTITIES;
use crate::tui::format::{pm, sig};
use crate::tui::state::app::{App, Picture};
use crate::tui::state::controls::Control;
use crate::tui::state::quantities::Quantity;
use crate::tui::state::sensitivity::{STEP_PCT, Sensitivity, State, param_of};
use crate::tui::theme::Theme;
use crate::tui::view::plain;
use crate::tui::worker::compute::Level;
use ratatui::Frame;
use ratatui::layout::{Constraint, Rect};
use ratatui::text::{Line, Span};
use ratatui::widgets::{Block, Clear, Paragraph};

/// Rows (key, text) of the pane for results cell `q`.
pub fn quantity_lines(app: &App, q: &Quantity) -> Vec<(String, String)> {
    let e = crate::catalogue::entry(q.id);
    let mut rows = vec![(
        String::new(),
        format!("{} ({})", e.map_or(q.label, |e| e.symbol), q.id),
    )];
    // Plain words first: what it is, why it matters, the physical picture; the paper's
    // terms (definition, formula, equation) after the value.
    rows.extend(
        plain::of_quantity(q.id)
            .map(plain::rows)
            .unwrap_or_default(),
    );
    rows.push(("value".into(), value_text(app, q)));
    // Each pin's value and the change against it (the panel's Δ is against the first).
    let pins = &app.results.pins;
    for (i, b) in pins.iter().enumerate() {
        let level = app.value_of(q).map_or(Level::Full, |(_, l, _)| l);
        let text = match (b.value(q, level), app.value_of(q)) {
            (Some(bv), Some((v, _, fresh))) => format!(
                "{}{} · Δ {}",
                pm(bv.v, bv.std),
                unit_suffix(q),
                // A stale value is of an earlier scenario, not the one compared.
                if fresh {
                    crate::tui::state::compare::delta(v.v, bv.v)
                } else {
                    "… (waiting for this scenario's value)".into()
                }
            ),
            (Some(bv), None) => {
                format!("{}{}", sig(bv.v), unit_suffix(q))
            }
            (None, _) => "– (not computed for the pinned scenario)".into(),
        };
        let key = match pins.len() {
            1 => "pinned".to_string(),
            _ => format!("pinned {}", crate::tui::state::compare::PIN_MARKS[i]),
        };
        rows.push((key, text));
    }
    if let Some(e) = e {
        let unit = match (e.unit, q.unit) {
            ("1" | "", _) => "dimensionless".to_string(),
            (u, s) if s.is_empty() || s == u => u.to_string(),
            (u, s) => format!("{u} (shown in {s})"),
        };
        for (k, v) in [
            ("what", e.definition.to_string()),
            ("formula", e.formula.to_string()),
            ("paper", e.reference.to_string()),
            ("unit", unit),
        ] {
            if !v.is_empty() {
                rows.push((k.into(), v));
            }
        }
    }
    let validity = validity_text(app, q, e.map_or("", |e| e.validity));
    if !validity.is_empty() {
        rows.push(("validity".into(), validity));
    }
    rows
}

fn unit_suffix(q: &Quantity) -> String {
    if q.unit.is_empty() {
        String::new()
    } else {
        format!(" {}", q.unit)
    }
}

/// `1200±24 MPa · full level, 5 samples`, or why there is no value yet.
fn value_text(app: &App, q: &Quantity) -> String {
    let Some((v, level, fresh)) = app.value_of(q) else {
        return "– (not computed yet)".into();
    };
    let spread = if v.std.is_some() {
        ", ± = spread over the samples"
    } else {
        ""
    };
    format!(
        "{}{} · {} ({}){}{}",
        pm(v.v, v.std),
        unit_suffix(q),
        app.level_words(level),
        app.level_tag(level),
        spread,
        if fresh { "" } else { " (previous scenario)" }
    )
}

/// The catalogue's validity note with what applies here: the warnings of the report the
/// value comes from (the engine's rules of validity, `crate::scenario::validity`), and
/// what x1 means for the pack.
fn validity_text(app: &App, q: &Quantity, note: &str) -> String {
    let mut parts: Vec<String> = Vec::new();
    let report = app.report_of(q);
    if DN_QUANTITIES.contains(&q.id)
        && let Some(r) = report
    {
        parts.push(match q.warnings(r).find(|w| w.rule == Rule::DvorkinNur) {
            Some(w) => format!("OUTSIDE its calibration here: {}", w.reason),
            None => "inside its calibration here (cement at contacts, Λn ≥ 0.05)".into(),
        });
    }
    if q.id == "x1"
        && let Some(x) = report
            .map(|r| r.values.network.x1)
            .filter(|x| x.is_finite())
    {
        parts.push(format!(
            "x1 = fraction of grains pruned: {} % of the grains carry no load",
            sig(100.0 * x)
        ));
    }
    if let Some(r) = report {
        parts.extend(
            q.warnings(r)
                .filter(|w| w.rule != Rule::DvorkinNur)
                .map(|w| w.reason.clone()),
        );
    }
    if !note.is_empty() {
        parts.push(note.to_string());
    }
    parts.join("; ")
}

/// The explain pane's line for slider `c`: its slopes with the step and the command that
/// gives the same numbers, or why there are none; `None` for a control without one.
pub fn slope_line(s: Option<&Sensitivity>, c: Control) -> Option<String> {
    let param = param_of(c)?;
    let s = s?;
    let e = s.entry(c)?;
    let cmd = format!(
        "`cempack sweep --param {} --sensitivity {STEP_PCT}`",
        param.name()
    );
    Some(match e.state() {
        State::Done(sl) => format!(
            "d lnK/d lnx {}, d lnG/d lnx {} (central difference x {} → {} {}, sample {}{}; \
             as {cmd})",
            sig(sl.dlnk_dlnx),
            sig(sl.dlng_dlnx),
            sig(sl.x_lo),
            sig(sl.x_hi),
            param.unit(),
            s.key.first_sample() + 1,
            if s.table_for_slab {
                ", table bonds for slab"
            } else {
                ""
            }
        ),
        State::Pending(_) => format!("being solved (d lnK/d lnx, d lnG/d lnx as {cmd})"),
        State::Failed(m) => format!("none here: {m}"),
    })
}

/// The lines of the explain pane for `control`: its catalogue entry (what it is, formula,
/// the paper's reference, unit, allowed range, validity), its current value and its
/// slopes (the sensitivity column's numbers).
pub fn explain_lines(
    app: &App,
    control: crate::tui::state::controls::Control,
) -> Vec<(String, String)> {
    let mut rows = vec![("value".to_string(), control.display(&app.edit.scenario))];
    // The slope comes last: its text is long, and on a small terminal the catalogue's
    // facts (what, allowed range) must not be pushed out of the pane by it.
    let slope =
        slope_line(app.results.sensitivity.as_ref(), control).map(|t| ("slope".to_string(), t));
    let Some(e) = crate::catalogue::entry(control.catalogue_id()) else {
        let mut rows = [plain::rows(plain::of_control(control)), rows].concat();
        rows.extend(slope);
        return rows;
    };
    let unit = match e.unit {
        "" => "—".to_string(),
        "1" => "dimensionless".to_string(),
        u => u.to_string(),
    };
    let range = match crate::catalogue::range_text(e) {
        r if r.is_empty() => "—".to_string(),
        r => r,
    };
    for (k, v) in [
        ("what", e.definition.to_string()),
        ("formula", e.formula.to_string()),
        ("paper", e.reference.to_string()),
        ("unit", unit),
        ("allowed", range),
        ("validity", e.validity.to_string()),
    ] {
        if !v.is_empty() {
            rows.push((k.to_string(), v));
        }
    }
    rows.extend(slope);
    rows.insert(0, ("".to_string(), format!("{} ({})", e.symbol, e.id)));
    // Plain words first, under the heading: what it is, why it matters, the picture.
    rows.splice(1..1, plain::rows(plain::of_control(control)));
    rows
}

/// The pane's size: it fits 80×24.
pub const PANE: (u16, u16) = (78, 16);

/// Width of the key column.
const KEY_W: usize = 9;

/// What `i` explains now: the pane's label and its rows (key, text).
pub fn subject(app: &App) -> (&'static str, Vec<(String, String)>) {
    let picture = |name: &'static str, mut rows: Vec<(String, String)>| {
        let at = usize::from(rows.first().is_some_and(|(k, _)| k.is_empty()));
        rows.splice(
            at..at,
            plain::of_picture(name).map(plain::rows).unwrap_or_default(),
        );
        (name, rows)
    };
    match app.view.result_cursor {
        Some((r, c)) => {
            let (_, _, q) = crate::tui::state::quantities::cell(r, c);
            (q.label, quantity_lines(app, q))
        }
        // With the forces picture on the whole screen, `i` explains the picture.
        None if app.view.full_picture && app.view.picture == Picture::Forces => {
            picture("forces", crate::tui::pictures::forces::explain_rows(app))
        }
        None if app.view.full_picture && app.view.picture == Picture::Collapse => {
            picture("zΦ", crate::tui::pictures::collapse::explain_rows(app))
        }
        None if app.view.full_picture && app.view.picture == Picture::Pressure => {
            picture("bond", crate::tui::pictures::dist::bond_explain_rows(app))
        }
        None => {
            let control = app.selected_control();
            (control.label(), explain_lines(app, control))
        }
    }
}

/// The rows as the pane's screen lines, `width` columns wide: each row's key, then its
/// text wrapped at word boundaries beside the key column (a word longer than the room is
/// cut into pieces, so that nothing is lost).
pub fn wrapped(rows: &[(String, String)], width: usize) -> Vec<(String, String)> {
    let room = width.saturating_sub(KEY_W).max(1);
    let mut out = Vec::new();
    for (k, v) in rows {
        let mut pieces: Vec<String> = vec![String::new()];
        for word in v.split_whitespace() {
            let mut word: Vec<char> = word.chars().collect();
            while word.len() > room {
                let rest = word.split_off(room);
                pieces.push(word.iter().collect());
                word = rest;
            }
            let last = pieces.last_mut().expect("one piece at least");
            let n = last.chars().count();
            if n > 0 && n + 1 + word.len() <= room {
                last.push(' ');
                last.extend(word.iter());
            } else if n == 0 {
                last.extend(word.iter());
            } else {
                pieces.push(word.iter().collect());
            }
        }
        for (i, piece) in pieces.into_iter().enumerate() {
            if i > 0 && piece.is_empty() {
                continue;
            }
            out.push((if i == 0 { k.clone() } else { String::new() }, piece));
        }
    }
    out
}

/// The pane's text area: (columns, rows) inside its border.
fn inner() -> (usize, usize) {
    (usize::from(PANE.0 - 2), usize::from(PANE.1 - 2))
}

/// How far the pane scrolls: the lines that do not fit below its first screen.
pub fn max_scroll(app: &App) -> usize {
    let (w, h) = inner();
    wrapped(&subject(app).1, w).len().saturating_sub(h)
}

/// The explain pane over the screen, scrolled to `app.view.explain_scroll`.
pub fn draw(app: &App, frame: &mut Frame, area: Rect, th: Theme) {
    let rect = area.centered(Constraint::Length(PANE.0), Constraint::Length(PANE.1));
    let (label, rows) = subject(app);
    let (w, h) = inner();
    let all = wrapped(&rows, w);
    let max = all.len().saturating_sub(h);
    let at = app.view.explain_scroll.min(max);
    let lines: Vec<Line> = all
        .into_iter()
        .skip(at)
        .take(h)
        .map(|(k, v)| {
            Line::from(vec![
                Span::styled(format!("{k:<KEY_W$}"), th.accent()),
                Span::raw(v),
            ])
        })
        .collect();
    frame.render_widget(Clear, rect);
    let mut block = Block::bordered().title(format!(" {label} — i or Esc to close "));
    // What is hidden, and the keys that show it, on the lower border.
    let more = match (at > 0, at < max) {
        (true, true) => " ↑ more above · ↑↓ PgUp PgDn scroll · more below ↓ ",
        (false, true) => " ↑↓ PgUp PgDn scroll · more below ↓ ",
        (true, false) => " ↑ more above · ↑↓ PgUp PgDn scroll ",
        (false, false) => "",
    };
    if !more.is_empty() {
        block = block.title_bottom(Line::from(more).right_aligned());
    }
    let inner = block.inner(rect);
    frame.render_widget(block, rect);
    frame.render_widget(Paragraph::new(lines), inner);
}
