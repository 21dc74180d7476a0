//! `view(&App, &mut Frame)`: the screen as a pure function of the state. Layout, the
//! title and footer lines, the too-small guard, prompts and the help overlay live here;
//! the panels are in `panels`, the pictures in `charts` and `slice`.

use super::app::{App, Mode};
use super::compute::Level;
use super::keymap::{self, BINDINGS, Context};
use super::{charts, panels};
use ratatui::Frame;
use ratatui::layout::{Constraint, Layout, Rect};
use ratatui::style::{Color, Modifier, Style};
use ratatui::text::{Line, Span};
use ratatui::widgets::{Block, Clear, List, ListItem, ListState, Paragraph, Wrap};

/// Smallest terminal the layout supports.
pub const MIN_WIDTH: u16 = 80;
pub const MIN_HEIGHT: u16 = 24;

/// Styles, with colour only when allowed (NO_COLOR): selection is always reverse + bold.
#[derive(Clone, Copy, Debug)]
pub struct Theme {
    pub colour: bool,
}

impl Theme {
    pub fn of(app: &App) -> Theme {
        Theme { colour: app.colour }
    }
    fn fg(self, c: Color) -> Style {
        if self.colour {
            Style::new().fg(c)
        } else {
            Style::new()
        }
    }
    /// The selected row or tab.
    pub fn selected(self) -> Style {
        Style::new().add_modifier(Modifier::REVERSED | Modifier::BOLD)
    }
    /// Titles and labels worth seeing first.
    pub fn accent(self) -> Style {
        self.fg(Color::Cyan).add_modifier(Modifier::BOLD)
    }
    /// Secondary or stale text.
    pub fn dim(self) -> Style {
        if self.colour {
            Style::new().fg(Color::DarkGray)
        } else {
            Style::new().add_modifier(Modifier::DIM)
        }
    }
    /// Errors.
    pub fn error(self) -> Style {
        self.fg(Color::Red).add_modifier(Modifier::BOLD)
    }
    /// Final numbers.
    pub fn good(self) -> Style {
        self.fg(Color::Green)
    }
    /// Bulk modulus series.
    pub fn bulk(self) -> Style {
        self.fg(Color::Yellow)
    }
    /// Shear modulus series.
    pub fn shear(self) -> Style {
        self.fg(Color::Magenta)
    }
}

/// Spinner frames while refining.
const SPINNER: [&str; 4] = ["|", "/", "-", "\\"];

/// Draw the whole screen.
pub fn view(app: &App, frame: &mut Frame) {
    let area = frame.area();
    let th = Theme::of(app);
    if area.width < MIN_WIDTH || area.height < MIN_HEIGHT {
        too_small(frame, area, th);
        return;
    }
    let [title, top, pictures, status, footer] = Layout::vertical([
        Constraint::Length(1),
        Constraint::Length(13),
        Constraint::Min(8),
        Constraint::Length(1),
        Constraint::Length(1),
    ])
    .areas(area);
    let left_w = (area.width / 3).clamp(34, 48);
    let [controls, results] =
        Layout::horizontal([Constraint::Length(left_w), Constraint::Min(40)]).areas(top);
    title_line(app, frame, title, th);
    panels::controls(app, frame, controls, th);
    panels::results(app, frame, results, th);
    charts::pictures(app, frame, pictures, th);
    status_line(app, frame, status, th);
    footer_line(app, frame, footer, th);
    match &app.mode {
        Mode::Help => help(frame, area, th),
        Mode::Edit { control, buffer } => prompt(
            frame,
            area,
            th,
            &format!("{} = ", control.label()),
            buffer,
            &control
                .range()
                .map(|r| format!("range {} – {}", r.min, r.max))
                .unwrap_or_default(),
        ),
        Mode::SaveAs { buffer } => prompt(
            frame,
            area,
            th,
            "save as presets/",
            buffer,
            "name.ron (letters, digits, - _)",
        ),
        Mode::Open { items, cursor } => open_list(app, frame, area, th, items.as_deref(), *cursor),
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
        Line::raw("enlarge the window, or press q to quit"),
    ];
    frame.render_widget(Paragraph::new(msg).wrap(Wrap { trim: true }), area);
}

fn title_line(app: &App, frame: &mut Frame, area: Rect, th: Theme) {
    let preset = app.preset_name.as_deref().unwrap_or("(unsaved)");
    let state = if app.refining {
        Span::styled(
            format!(" {} refining", SPINNER[app.spinner % SPINNER.len()]),
            th.accent(),
        )
    } else if !app.failures.is_empty() {
        Span::styled(" error", th.error())
    } else if app.is_final() {
        Span::styled(" final", th.good())
    } else {
        Span::styled(" idle", th.dim())
    };
    let line = Line::from(vec![
        Span::styled("cempack", th.accent()),
        Span::raw(format!("  preset {preset}  ")),
        state,
    ]);
    frame.render_widget(Paragraph::new(line), area);
}

fn status_line(app: &App, frame: &mut Frame, area: Rect, th: Theme) {
    let line = match &app.status {
        Some(s) if s.error => Line::styled(s.text.clone(), th.error()),
        Some(s) => Line::raw(s.text.clone()),
        None => Line::styled(
            app.best()
                .map(|(_, o, _)| o.note.clone())
                .unwrap_or_default(),
            th.dim(),
        ),
    };
    frame.render_widget(Paragraph::new(line), area);
}

fn footer_line(app: &App, frame: &mut Frame, area: Rect, th: Theme) {
    let mut spans = Vec::new();
    for (keys, hint) in keymap::footer(app.mode.context()) {
        spans.push(Span::styled(keys, th.selected()));
        spans.push(Span::raw(format!(" {hint} ")));
    }
    frame.render_widget(Paragraph::new(Line::from(spans)), area);
}

/// The help overlay: every binding of the keymap table, by context, in two columns
/// (fits 80×24).
fn help(frame: &mut Frame, area: Rect, th: Theme) {
    let rect = area.centered(Constraint::Length(78), Constraint::Length(22));
    let rows = |ctxs: &[(Context, &'static str)]| {
        let mut lines = Vec::new();
        for &(ctx, name) in ctxs {
            lines.push(Line::styled(name, th.accent()));
            for bd in BINDINGS.iter().filter(|b| b.context == ctx) {
                lines.push(Line::from(vec![
                    Span::styled(
                        format!("  {:<10}", bd.keys_label()),
                        Style::new().add_modifier(Modifier::BOLD),
                    ),
                    Span::raw(bd.help),
                ]));
            }
        }
        lines
    };
    let left = rows(&[(Context::Main, "main screen")]);
    let mut right = rows(&[
        (Context::Global, "everywhere"),
        (Context::Prompt, "prompts"),
        (Context::List, "preset list"),
    ]);
    right.push(Line::styled("result tags", th.accent()));
    for l in Level::ALL {
        right.push(Line::raw(format!("  {:<5} {}", l.tag(), l.brief())));
    }
    right.push(Line::raw("  ~tag  previous scenario (refining)"));
    frame.render_widget(Clear, rect);
    let block = Block::bordered().title(" help — ? or Esc to close ");
    let inner = block.inner(rect);
    frame.render_widget(block, rect);
    let [l, r] = Layout::horizontal([Constraint::Length(38), Constraint::Min(1)]).areas(inner);
    frame.render_widget(Paragraph::new(left), l);
    frame.render_widget(Paragraph::new(right), r);
}

fn prompt(frame: &mut Frame, area: Rect, th: Theme, label: &str, buffer: &str, hint: &str) {
    let rect = area.centered(Constraint::Length(50), Constraint::Length(4));
    let lines = vec![
        Line::from(vec![
            Span::raw(label.to_string()),
            Span::styled(format!("{buffer}_"), th.selected()),
        ]),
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
    items: Option<&[String]>,
    cursor: usize,
) {
    let rect = area.centered(Constraint::Length(50), Constraint::Length(14));
    frame.render_widget(Clear, rect);
    let block = Block::bordered().title(format!(" open {}/ ", app.presets_dir.display()));
    match items {
        None => frame.render_widget(Paragraph::new("listing…").block(block), rect),
        Some([]) => frame.render_widget(
            Paragraph::new(Line::styled("no presets (*.ron) here yet", th.dim())).block(block),
            rect,
        ),
        Some(items) => {
            let list = List::new(items.iter().map(|s| ListItem::new(s.as_str())))
                .block(block)
                .highlight_style(th.selected())
                .highlight_symbol("> ");
            let mut st = ListState::default().with_selected(Some(cursor));
            frame.render_stateful_widget(list, rect, &mut st);
        }
    }
}
