//! The sensitivity picture: every slider ranked by how strongly the moduli respond to it
//! at the current point, d ln K/d ln x and d ln G/d ln x drawn as bars either side of a
//! zero axis (a tornado chart). K is the upper half of a row's cells (▀), G the lower
//! half (▄), so both read without colour. Each pinned scenario's slopes follow the
//! numbers: in brackets for one pin, after each pin's mark for several.

use crate::sweep::sensitivity::Slope;
use crate::tui::pictures::{header, unavailable};
use crate::tui::state::app::App;
use crate::tui::state::compare::PIN_MARKS;
use crate::tui::state::sensitivity::{self as sens, Entry, State, pinned_slope};
use crate::tui::theme::Theme;
use ratatui::Frame;
use ratatui::layout::Rect;
use ratatui::style::Style;
use ratatui::text::{Line, Span};
use ratatui::widgets::Paragraph;

/// Columns of a row's label.
const LABEL_W: usize = 8;

/// Draw the sensitivity picture into `head` (its caption) and `body`.
pub fn draw(app: &App, frame: &mut Frame, head: Rect, body: Rect, th: Theme) {
    let Some(s) = &app.results.sensitivity else {
        header(frame, head, th, "sensitivity".into(), None);
        return unavailable(frame, body, th, "not computed yet");
    };
    let (done, n) = s.progress();
    let mut caption = format!(
        "d lnK (▀) and d lnG (▄) per d ln x, ±{} % · sample {}",
        sens::STEP_PCT,
        s.key.first_sample() + 1
    );
    if s.table_for_slab {
        caption.push_str(" · table bonds for slab");
    }
    if done < n {
        caption.push_str(&format!(" · {done}/{n}"));
    }
    let pins = &app.results.pins;
    if pins.len() == 1 {
        caption.push_str(" · (pinned)");
    } else if !pins.is_empty() {
        let marks: String = PIN_MARKS[..pins.len()].concat();
        caption.push_str(&format!(" · pinned {marks}"));
    }
    header(frame, head, th, caption, None);
    let rows = ranked(&s.entries);
    let w = body.width as usize;
    let scale = rows
        .iter()
        .filter_map(|(_, sl, _)| sl.as_ref())
        .flat_map(|sl| [sl.dlnk_dlnx.abs(), sl.dlng_dlnx.abs()])
        .filter(|v| v.is_finite())
        .fold(0.0_f64, f64::max);
    let lines: Vec<Line> = rows
        .iter()
        .map(|(e, slope, fresh)| {
            let base: Vec<Option<Slope>> = pins
                .iter()
                .map(|b| pinned_slope(b.sensitivity.as_ref(), e.control))
                .collect();
            row(e, (slope.as_ref(), *fresh), &base, scale, w, th)
        })
        .collect();
    frame.render_widget(Paragraph::new(lines), body);
}

/// The entries with the slope each shows and whether it is of the current scenario,
/// strongest first; rows without a slope last.
fn ranked(entries: &[Entry]) -> Vec<(&Entry, Option<Slope>, bool)> {
    let mut v: Vec<_> = entries
        .iter()
        .map(|e| match e.state() {
            State::Done(s) => (e, Some(s), true),
            State::Pending(s) => (e, s, false),
            State::Failed(_) => (e, None, true),
        })
        .collect();
    let size = |s: &Option<Slope>| s.as_ref().map_or(-1.0, Slope::magnitude);
    v.sort_by(|a, b| size(&b.1).total_cmp(&size(&a.1)));
    v
}

/// One row: label, bars, numbers (or why there are none), and the pinned scenarios'
/// numbers (one pin: in brackets; several: each after its mark, – where it has none).
fn row<'a>(
    e: &Entry,
    (slope, fresh): (Option<&Slope>, bool),
    pinned: &[Option<Slope>],
    scale: f64,
    width: usize,
    th: Theme,
) -> Line<'a> {
    let label = Span::raw(format!("{:<LABEL_W$}", e.control.label()));
    let Some(sl) = slope else {
        let why = match e.state() {
            State::Failed(m) => format!("– {m}"),
            _ => "… solving".into(),
        };
        let room = width.saturating_sub(LABEL_W);
        return Line::from(vec![
            label,
            Span::styled(crate::tui::format::fit(&why, room), th.dim()),
        ]);
    };
    let (k, g) = (sl.dlnk_dlnx, sl.dlng_dlnx);
    let mut numbers = format!(
        "  K {} G {}",
        crate::tui::format::slope(k),
        crate::tui::format::slope(g)
    );
    let f = crate::tui::format::slope;
    match pinned {
        [Some(b)] => numbers.push_str(&format!(" ({} {})", f(b.dlnk_dlnx), f(b.dlng_dlnx))),
        [_] | [] => {}
        several => {
            for (i, b) in several.iter().enumerate() {
                let m = PIN_MARKS[i];
                match b {
                    Some(b) => {
                        numbers.push_str(&format!(" {m}{}/{}", f(b.dlnk_dlnx), f(b.dlng_dlnx)))
                    }
                    None => numbers.push_str(&format!(" {m}{:^11}", "–")),
                }
            }
        }
    }
    let bar_w = width.saturating_sub(LABEL_W + numbers.chars().count());
    let mut spans = vec![label];
    spans.extend(bars(k, g, scale, bar_w, th));
    spans.push(Span::raw(numbers));
    if !fresh {
        for s in &mut spans {
            s.style = th.dim();
        }
    }
    Line::from(spans)
}

/// The bar cells of one row: an axis in the middle, K (upper half) and G (lower half)
/// from it, to the right when positive, lengths relative to `scale`.
fn bars<'a>(k: f64, g: f64, scale: f64, width: usize, th: Theme) -> Vec<Span<'a>> {
    if width < 3 {
        return vec![Span::raw(" ".repeat(width))];
    }
    let half = (width - 1) / 2;
    let axis = half;
    // Cells covered by a slope v: the `len` cells beside the axis on v's side.
    let covers = |v: f64, i: usize| -> bool {
        if !(v.is_finite() && scale > 0.0) || i == axis {
            return false;
        }
        let len = ((v.abs() / scale) * half as f64).round().max(1.0) as usize;
        if v > 0.0 {
            i > axis && i - axis <= len
        } else {
            i < axis && axis - i <= len
        }
    };
    (0..width)
        .map(|i| {
            let (ck, cg) = (covers(k, i), covers(g, i));
            let (ch, style) = match (ck, cg) {
                (true, true) if th.colour => ("▀", th.bulk().bg(shear_colour(th))),
                (true, true) => ("█", Style::new()),
                (true, false) => ("▀", th.bulk()),
                (false, true) => ("▄", th.shear()),
                (false, false) if i == axis => ("│", th.dim()),
                (false, false) => (" ", Style::new()),
            };
            Span::styled(ch, style)
        })
        .collect()
}

fn shear_colour(th: Theme) -> ratatui::style::Color {
    th.shear().fg.unwrap_or(ratatui::style::Color::Reset)
}
