//! `view(&App, &mut Frame)`: the screen as a pure function of the state. Layout, the
//! title and footer lines, the too-small guard and prompts live here (the help overlay in
//! `help`, the lesson pane in `lesson`, the explain pane's text in `explain`); the panels
//! are in `panels`, the pictures in `crate::tui::pictures`.

pub mod cells;
pub mod compare;
pub mod copy;
pub mod explain;
pub mod help;
pub mod lesson;
pub mod panels;
pub mod plain;
pub mod welcome;

use crate::tui::format::fit;
use crate::tui::pictures as charts;
use crate::tui::state::app::{App, Discard, Mode, Stage};
use crate::tui::state::app::{MIN_HEIGHT, MIN_WIDTH};
use crate::tui::state::keymap;
use crate::tui::theme::Theme;
pub use crate::tui::view::compare::{PINNED_RESULTS_W, controls_width};
pub use crate::tui::view::explain::explain_lines;
use crate::tui::worker::compute::Level;
use ratatui::Frame;
use ratatui::layout::{Constraint, Layout, Rect};
use ratatui::style::{Modifier, Style};
use ratatui::text::{Line, Span};
use ratatui::widgets::{Block, Clear, List, ListItem, ListState, Paragraph, Wrap};
/// Rows of the controls and results panels (title rule + 12 lines).
pub const TOP_ROWS: u16 = 13;

/// Rows of the panels as drawn: [`TOP_ROWS`], one more while the c0 ratio's row is shown
/// (the picture gives up that line), none in full screen.
pub fn top_rows(app: &App) -> u16 {
    if app.view.full_picture {
        0
    } else {
        TOP_ROWS + u16::from(app.row_shown(crate::tui::state::quantities::C0_ROW))
    }
}

/// Spinner frames while refining.
const SPINNER: [&str; 4] = ["|", "/", "-", "\\"];

/// A value to show as an example of typing, inside the slider's range [min, max]: its
/// middle (geometric for a wide positive range) to two significant digits.
pub fn example(min: f64, max: f64) -> String {
    let mid = if min > 0.0 && max / min > 100.0 {
        (min * max).sqrt()
    } else {
        0.5 * (min + max)
    };
    let digits = if mid == 0.0 {
        1
    } else {
        (1 - mid.abs().log10().floor() as i32).max(1) as usize
    };
    let text = format!("{mid:.digits$}");
    // Rounding must not leave the range; if it does, its upper end is the example.
    match text.parse::<f64>() {
        Ok(v) if (min..=max).contains(&v) => text,
        _ => format!("{max}"),
    }
}

/// Draw the whole screen.
pub fn view(app: &App, frame: &mut Frame) {
    let area = frame.area();
    let th = Theme {
        colour: app.view.colour,
    };
    if area.width < MIN_WIDTH || area.height < MIN_HEIGHT {
        too_small(frame, area, th);
        return;
    }
    // The panels have a title rule but no box, so that the picture keeps most of the
    // height at 80×24; full screen (`f`) the picture takes the panels' rows too.
    let [title, top, pictures, status, footer] = Layout::vertical([
        Constraint::Length(1),
        Constraint::Length(top_rows(app)),
        Constraint::Min(7),
        Constraint::Length(1),
        Constraint::Length(1),
    ])
    .areas(area);
    let left_w = controls_width(app, area.width);
    let [controls, _, results] = Layout::horizontal([
        Constraint::Length(left_w),
        Constraint::Length(1),
        Constraint::Min(40),
    ])
    .areas(top);
    title_line(app, frame, title, th);
    if !app.view.full_picture {
        panels::controls(app, frame, controls, th);
        panels::results(app, frame, results, th);
    }
    charts::pictures(app, frame, pictures, th);
    status_line(app, frame, status, th);
    footer_line(app, frame, footer, th);
    overlay(app, frame, area, controls, th);
    if app.view.welcome.is_some() {
        welcome::draw(frame, area, th);
    }
}

/// What the mode draws over the screen: help, explain pane, a prompt, the preset list or
/// the lesson pane (over the controls, `controls`).
fn overlay(app: &App, frame: &mut Frame, area: Rect, controls: Rect, th: Theme) {
    match &app.view.mode {
        Mode::Help => help::draw(frame, area, th, app.view.help_scroll),
        Mode::Explain => explain::draw(app, frame, area, th),
        Mode::Edit {
            control,
            buffer,
            fresh,
        } => prompt(
            frame,
            area,
            th,
            &format!("{} = ", control.label()),
            (buffer, *fresh),
            &control
                .range()
                .map(|r| {
                    let e = example(r.min, r.max);
                    format!(
                        "slider {} – {}; {e} or {}; typing replaces",
                        r.min,
                        r.max,
                        e.replace('.', ",")
                    )
                })
                .unwrap_or_default(),
        ),
        Mode::SaveAs { buffer, fresh } => prompt(
            frame,
            area,
            th,
            "save as ",
            (buffer, *fresh),
            &format!(
                "in {}; letters, digits, - _ .",
                fit(&app.edit.presets_dir.display().to_string(), 30)
            ),
        ),
        Mode::ExportTo { buffer, fresh } => prompt(
            frame,
            area,
            th,
            "export into ",
            (buffer, *fresh),
            "a new cempack-export-<n> folder is made there; Esc cancels",
        ),
        Mode::OpenPack { buffer, fresh } => prompt(
            frame,
            area,
            th,
            "open packs ",
            (buffer, *fresh),
            "a pack file, a folder or a pattern (dir/*.cpk); Esc cancels",
        ),
        Mode::ConfirmOverwrite { name } => prompt(
            frame,
            area,
            th,
            &format!("{name}.ron exists: replace it? "),
            ("y/n", false),
            "y replaces it, n or Esc goes back to the name",
        ),
        Mode::ConfirmDiscard { then } => prompt(
            frame,
            area,
            th,
            match then {
                Discard::Quit => "scenario changed, not saved: quit? ",
                Discard::Open => "scenario changed, not saved: open another? ",
                Discard::Lesson => "scenario changed, not saved: start a lesson? ",
            },
            ("y/n", false),
            match then {
                Discard::Quit => "y quits (the next start restores it); n or Esc stays",
                _ => "y replaces it; n or Esc keeps it (s saves it first)",
            },
        ),
        Mode::Open { items, cursor } => open_list(app, frame, area, th, items.as_deref(), *cursor),
        Mode::Lesson(st) => lesson::draw(app, st, frame, controls, th),
        Mode::Normal => {}
    }
}

fn too_small(frame: &mut Frame, area: Rect, th: Theme) {
    let msg = vec![
        Line::styled("Terminal too small", th.error()),
        Line::raw(format!(
            "{}×{} — cempack needs at least {MIN_WIDTH}×{MIN_HEIGHT}",
            area.width, area.height
        )),
        Line::raw("enlarge the window (keys wait until then), or press q to quit"),
    ];
    frame.render_widget(Paragraph::new(msg).wrap(Wrap { trim: true }), area);
}

fn title_line(app: &App, frame: &mut Frame, area: Rect, th: Theme) {
    let preset = app.edit.preset_name.as_deref().unwrap_or("(unsaved)");
    let state = if app.results.refining {
        Span::styled(
            format!(
                " {} {}",
                SPINNER[app.view.spinner % SPINNER.len()],
                progress(app)
            ),
            th.accent(),
        )
    } else if !app.results.failures.is_empty() {
        Span::styled(" error", th.error())
    } else if app.is_final() {
        Span::styled(" final", th.good())
    } else {
        Span::styled(" idle", th.dim())
    };
    let modified = if app.modified() { " (modified)" } else { "" };
    // In a lesson the scenario is the lesson's: the header names it.
    let named = match &app.view.mode {
        Mode::Lesson(st) if st.step.is_some() => format!(
            "  lesson: {} · {}  ",
            fit(&st.lesson().title, 34),
            crate::tui::state::controls::Control::State.display(&app.edit.scenario)
        ),
        _ => format!("  preset {preset}{modified}  "),
    };
    let mut spans = vec![
        Span::styled("cempack", th.accent()),
        Span::raw(named),
        state,
    ];
    if let Some(b) = app.results.baseline() {
        let used: usize = spans.iter().map(|s| s.content.chars().count()).sum();
        let diff = crate::tui::state::compare::differences(&app.edit.scenario, &b.scenario);
        let room = (area.width as usize).saturating_sub(used + 2);
        // Several pins: the Δ are against the first (the picture's legend names them all).
        let text = match app.results.pins.len() {
            1 => format!("pinned: {diff}"),
            n => format!(
                "{n} pinned, Δ vs {}: {diff}",
                crate::tui::state::compare::PIN_MARKS[0]
            ),
        };
        spans.push(Span::styled(format!("  {}", fit(&text, room)), th.bulk()));
    }
    let line = Line::from(spans);
    frame.render_widget(Paragraph::new(line), area);
}

/// What the worker is doing: the stage, the bond model of that stage when it is not the
/// fit ([`crate::tui::worker::engine::bond_model_at`]: a slab scenario runs table bonds below the full
/// level), how long.
pub fn progress(app: &App) -> String {
    let Some(r) = &app.results.running else {
        return "refining".into();
    };
    let secs = r.since.elapsed().as_secs();
    let model = |l| match crate::tui::worker::engine::bond_model_at(app.edit.scenario.model, l) {
        crate::bond::BondModelKind::Fit => String::new(),
        m => format!(" ({} bonds)", m.name()),
    };
    let stage = match r.stage {
        Stage::Level(l) => format!(
            "level {}/3 {}{}",
            Level::ALL.iter().position(|x| *x == l).unwrap_or(0) + 1,
            app.level_tag(l),
            model(l)
        ),
        Stage::Curve(i, n) => format!("curve point {}/{n}{}", i + 1, model(Level::OneSample)),
        // The sensitivity points of a slab scenario use its table, as the curve does.
        Stage::Sensitivity(i, n) => {
            format!("sensitivity point {}/{n}{}", i + 1, model(Level::OneSample))
        }
        Stage::Forces => format!("bond forces ({})", app.view.force_load.name()),
    };
    if secs >= 1 {
        format!("{stage}, {secs} s")
    } else {
        stage
    }
}

fn status_line(app: &App, frame: &mut Frame, area: Rect, th: Theme) {
    let w = area.width as usize;
    let line = match &app.view.status {
        Some(s) if s.error => Line::styled(fit(&s.text, w), th.error()),
        Some(s) => Line::raw(fit(&s.text, w)),
        // The results cursor's cell against every pin (the cells hold the first's Δ), or
        // the selected control's value in every pin where one differs.
        None => match compare::cursor_against_pins(app).or_else(|| {
            matches!(app.view.mode, Mode::Normal)
                .then(|| compare::control_against_pins(app))
                .flatten()
        }) {
            Some(t) => Line::raw(fit(&t, w)),
            None => Line::styled(
                app.best()
                    .map(|(_, o, _)| fit(&o.note, w))
                    .unwrap_or_default(),
                th.dim(),
            ),
        },
    };
    frame.render_widget(Paragraph::new(line), area);
}

fn footer_line(app: &App, frame: &mut Frame, area: Rect, th: Theme) {
    let mut spans = Vec::new();
    for (keys, hint) in keymap::footer(app.view.mode.context()) {
        spans.push(Span::styled(keys, th.selected()));
        spans.push(Span::raw(format!(" {hint} ")));
    }
    frame.render_widget(Paragraph::new(Line::from(spans)), area);
}

/// A one-line prompt: `label`, the typed text (reverse video when it is selected: the
/// next key replaces it) and a hint.
fn prompt(
    frame: &mut Frame,
    area: Rect,
    th: Theme,
    label: &str,
    (buffer, selected): (&str, bool),
    hint: &str,
) {
    let rect = area.centered(Constraint::Length(60), Constraint::Length(4));
    // A long text (a path) shows its end, where the typing happens.
    let room = 57usize.saturating_sub(label.chars().count());
    let n = buffer.chars().count();
    let shown: String = if n > room {
        std::iter::once('…')
            .chain(buffer.chars().skip(n + 1 - room))
            .collect()
    } else {
        buffer.to_string()
    };
    let buffer = shown.as_str();
    let text = if selected {
        Span::styled(buffer.to_string(), th.selected())
    } else {
        Span::styled(
            format!("{buffer}_"),
            Style::new().add_modifier(Modifier::BOLD),
        )
    };
    let lines = vec![
        Line::from(vec![Span::raw(label.to_string()), text]),
        Line::styled(hint.to_string(), th.dim()),
    ];
    frame.render_widget(Clear, rect);
    frame.render_widget(Paragraph::new(lines).block(Block::bordered()), rect);
}

fn open_list(
    app: &App,
    frame: &mut Frame,
    area: Rect,
    th: Theme,
    items: Option<&[crate::tui::io::presets::Item]>,
    cursor: usize,
) {
    let rect = area.centered(Constraint::Length(60), Constraint::Length(16));
    frame.render_widget(Clear, rect);
    let dir = fit(&app.edit.presets_dir.display().to_string(), 40);
    let block = Block::bordered()
        .title(" open a preset ")
        .title_bottom(format!(" yours: {dir} "));
    match items {
        None => frame.render_widget(Paragraph::new("listing…").block(block), rect),
        Some([]) => frame.render_widget(
            Paragraph::new(Line::styled("no presets", th.dim())).block(block),
            rect,
        ),
        Some(items) => {
            let list = List::new(items.iter().map(|it| {
                if it.shipped {
                    ListItem::new(Line::from(vec![
                        Span::raw(it.name.clone()),
                        Span::styled("  shipped, read-only", th.dim()),
                    ]))
                } else {
                    ListItem::new(it.name.clone())
                }
            }))
            .block(block)
            .highlight_style(th.selected())
            .highlight_symbol("> ");
            let mut st = ListState::default().with_selected(Some(cursor));
            frame.render_stateful_widget(list, rect, &mut st);
        }
    }
}
