//! The lesson mode (`L`): a list of the shipped lessons, the user's (`lessons/` beside the
//! user's preset folder, listed as "user") and an entry that opens a lesson file by path
//! (checked as `cempack lesson check`; a bad file's one-line error goes to the status
//! line), then one step at a time in the controls' place, with next / previous keys. Each step sets its scenario (the lesson's
//! changes up to that step over the scenario the lesson started from) and shows its
//! picture; Esc leaves with the step's scenario kept for exploring.

use crate::scenario::Scenario;
use crate::tui::lessons::{self, Lesson};
use crate::tui::state::action::Action;
use crate::tui::state::app::{App, Mode, Picture};
use crate::tui::update::{Effect, resubmit, say};
use crate::tui::view::Theme;
use ratatui::Frame;
use ratatui::layout::Rect;
use ratatui::style::{Modifier, Style};
use ratatui::text::{Line, Span};
use ratatui::widgets::{Block, Borders, Clear, Paragraph, Wrap};

/// Where the student is: the lessons offered (with where each comes from: "" shipped,
/// "user" from the user's lesson folder, "file" opened by path), the one selected (one
/// past the last: the "open a file…" entry), the step (`None` while choosing), the scenario
/// the lesson started from, and the path being typed (text, selected) when asking for one.
#[derive(Clone, Debug, PartialEq)]
pub struct LessonState {
    pub lessons: Vec<Lesson>,
    pub origins: Vec<&'static str>,
    pub cursor: usize,
    pub step: Option<usize>,
    pub base: Scenario,
    pub prompt: Option<(String, bool)>,
}

impl LessonState {
    /// The selected lesson (the last one while "open a file…" is selected).
    pub fn lesson(&self) -> &Lesson {
        &self.lessons[self.cursor.min(self.lessons.len() - 1)]
    }

    /// True when the cursor is on the "open a file…" entry.
    pub fn on_file_entry(&self) -> bool {
        self.cursor >= self.lessons.len()
    }

    fn add(&mut self, lesson: Lesson, origin: &'static str) {
        self.lessons.push(lesson);
        self.origins.push(origin);
    }
}

/// The label of the list's last entry.
pub const OPEN_FILE: &str = "open a lesson file…";

/// `L`: the list of shipped lessons; the runtime adds the user's.
pub fn open(app: &mut App) -> Vec<Effect> {
    let lessons = lessons::shipped();
    if lessons.is_empty() {
        say(app, "no lessons are shipped in this build".into(), true);
        return vec![];
    }
    app.mode = Mode::Lesson(Box::new(LessonState {
        origins: vec![""; lessons.len()],
        lessons,
        cursor: 0,
        step: None,
        base: app.scenario.clone(),
        prompt: None,
    }));
    vec![Effect::ListLessons(lessons::user_dir(&app.presets_dir))]
}

/// The user's lessons arrived: listed after the shipped ones; files that failed the check
/// are named in the status line.
pub fn listed(app: &mut App, found: Vec<(String, Lesson)>, errors: Vec<String>) -> Vec<Effect> {
    let Mode::Lesson(st) = &mut app.mode else {
        return vec![];
    };
    for (_, l) in found {
        st.add(l, "user");
    }
    if let Some(first) = errors.first() {
        let more = match errors.len() {
            1 => String::new(),
            n => format!(" (and {} more)", n - 1),
        };
        say(app, format!("{first}{more}"), true);
    }
    vec![]
}

/// A lesson file passed the check: it joins the list, selected, ready to start.
pub fn loaded(app: &mut App, path: std::path::PathBuf, lesson: Lesson) -> Vec<Effect> {
    let Mode::Lesson(st) = &mut app.mode else {
        return vec![];
    };
    let title = lesson.title.clone();
    st.add(lesson, "file");
    st.cursor = st.lessons.len() - 1;
    say(
        app,
        format!("opened {}: \"{title}\", Enter starts", path.display()),
        false,
    );
    vec![]
}

/// Typing the path of a lesson file: Enter reads and checks it, Esc goes back to the list.
fn path_prompt(st: &mut LessonState, action: Action) -> Result<Vec<Effect>, String> {
    let Some((buffer, fresh)) = &mut st.prompt else {
        return Ok(vec![]);
    };
    if crate::tui::update::edit_text(buffer, fresh, &action, crate::tui::update::MAX_PATH) {
        return Ok(vec![]);
    }
    match action {
        Action::Cancel => st.prompt = None,
        Action::Confirm => {
            let path = buffer.trim().to_string();
            if path.is_empty() {
                return Err("lesson file: type the path of a lesson (.ron)".into());
            }
            st.prompt = None;
            return Ok(vec![Effect::LoadLesson(path.into())]);
        }
        _ => {}
    }
    Ok(vec![])
}

/// An action in the lesson mode.
pub fn update(app: &mut App, action: Action) -> Vec<Effect> {
    let user_dir = lessons::user_dir(&app.presets_dir);
    let Mode::Lesson(st) = &mut app.mode else {
        return vec![];
    };
    if st.prompt.is_some() {
        return path_prompt(st, action).unwrap_or_else(|m| {
            say(app, m, true);
            vec![]
        });
    }
    let n_lessons = st.lessons.len();
    let n_steps = st.lesson().steps.len();
    match (action, st.step) {
        (Action::Cancel, Some(_)) => {
            app.mode = Mode::Normal;
            say(app, "left the lesson: its scenario stays".into(), false);
        }
        (Action::Cancel, None) => app.mode = Mode::Normal,
        (Action::LessonNext, None) => st.cursor = (st.cursor + 1).min(n_lessons),
        (Action::LessonPrev, None) => st.cursor = st.cursor.saturating_sub(1),
        (Action::Confirm, None) if st.on_file_entry() => {
            let mut dir = user_dir.display().to_string();
            dir.push(std::path::MAIN_SEPARATOR);
            st.prompt = Some((dir, true));
        }
        (Action::Confirm, None) => return go(app, 0),
        (Action::LessonNext | Action::Confirm, Some(k)) if k + 1 < n_steps => {
            return go(app, k + 1);
        }
        (Action::LessonNext | Action::Confirm, Some(_)) => {
            say(app, "last step: Esc leaves the lesson".into(), false);
        }
        (Action::LessonPrev, Some(k)) if k > 0 => return go(app, k - 1),
        (Action::NextPicture, _) => {
            let all = Picture::ALL;
            let i = all.iter().position(|p| *p == app.picture).unwrap_or(0);
            app.picture = all[(i + 1) % all.len()];
        }
        _ => {}
    }
    vec![]
}

/// Open step `k` of the selected lesson: its scenario (solved when it changed) and its
/// picture.
fn go(app: &mut App, k: usize) -> Vec<Effect> {
    let Mode::Lesson(st) = &mut app.mode else {
        return vec![];
    };
    st.step = Some(k);
    let lesson = st.lesson();
    let scenario = lesson.scenario_at(&st.base, k);
    if let Some(p) = lesson.steps[k].look.picture {
        app.picture = p;
    }
    if scenario == app.scenario {
        return vec![];
    }
    app.scenario = scenario;
    app.selected = app.selected.min(app.controls().len() - 1);
    vec![resubmit(app)]
}

/// The symbols of the rows to look at (catalogue symbols).
pub fn look_text(lesson: &Lesson, k: usize) -> String {
    let look = &lesson.steps[k].look;
    let mut parts: Vec<String> = look
        .rows
        .iter()
        .map(|id| {
            crate::catalogue::entry(id)
                .map_or(id.as_str(), |e| e.symbol)
                .to_string()
        })
        .collect();
    if let Some(p) = look.picture {
        parts.push(format!("picture {}", p.title()));
    }
    parts.join(", ")
}

/// The list of lessons: titles (with their origin unless shipped), the "open a file…"
/// entry, then the selection's reference, or the path prompt.
/// The list's `lines` cut to the pane `area` (below its title rule): the first `entries`
/// lines are the entries, the rest the selected entry's details, which always show; the
/// entries scroll so that the one at `cursor` is in view.
fn window(
    mut lines: Vec<Line<'static>>,
    entries: usize,
    cursor: usize,
    area: Rect,
) -> Vec<Line<'static>> {
    let width = usize::from(area.width.max(1));
    let details = lines.split_off(entries.min(lines.len()));
    // Rows the details take once wrapped.
    let detail_rows: usize = details
        .iter()
        .map(|l| l.width().max(1).div_ceil(width))
        .sum();
    let room = usize::from(area.height)
        .saturating_sub(1 + detail_rows)
        .max(1);
    let start = (cursor + 1)
        .saturating_sub(room)
        .min(entries.saturating_sub(room));
    let mut out: Vec<Line<'static>> = lines.into_iter().skip(start).take(room).collect();
    out.extend(details);
    out
}

fn list_lines(st: &LessonState, th: Theme) -> Vec<Line<'static>> {
    let entry = |i: usize, text: String, origin: &str| {
        let here = i == st.cursor;
        let mark = if here { "▶ " } else { "  " };
        let style = if here { th.selected() } else { Style::new() };
        let mut spans = vec![Span::styled(format!("{mark}{text}"), style)];
        if !origin.is_empty() {
            spans.push(Span::styled(format!("  {origin}"), th.dim()));
        }
        Line::from(spans)
    };
    let mut lines: Vec<Line> = st
        .lessons
        .iter()
        .zip(&st.origins)
        .enumerate()
        .map(|(i, (l, o))| entry(i, l.title.clone(), o))
        .collect();
    lines.push(entry(st.lessons.len(), OPEN_FILE.into(), ""));
    match &st.prompt {
        Some((buffer, fresh)) => {
            let text = if *fresh {
                Span::styled(buffer.clone(), th.selected())
            } else {
                Span::styled(
                    format!("{buffer}_"),
                    Style::new().add_modifier(Modifier::BOLD),
                )
            };
            lines.push(Line::from(vec![Span::raw("file: "), text]));
            lines.push(Line::styled(
                "checked as `cempack lesson check`; Enter opens, Esc back",
                th.dim(),
            ));
        }
        None if st.on_file_entry() => {
            lines.push(Line::styled("a lesson (.ron) of yours, by path", th.dim()));
            lines.push(Line::styled(
                "Enter asks for the path, Esc closes",
                th.dim(),
            ));
        }
        None => {
            lines.push(Line::styled(st.lesson().cites.clone(), th.dim()));
            lines.push(Line::styled("Enter starts, Esc closes", th.dim()));
        }
    }
    lines
}

/// Draw the lesson pane over `area` (the controls panel).
pub fn draw(st: &LessonState, frame: &mut Frame, area: Rect, th: Theme) {
    frame.render_widget(Clear, area);
    let bold = Style::new().add_modifier(Modifier::BOLD);
    let (title, lines) = match st.step {
        None => (
            " lessons ".to_string(),
            window(list_lines(st, th), st.lessons.len() + 1, st.cursor, area),
        ),
        Some(k) => {
            let l = st.lesson();
            let step = &l.steps[k];
            let lines = vec![
                Line::styled(format!("{} ({})", l.title, l.cites), th.accent()),
                Line::raw(step.text.clone()),
                Line::styled(format!("? {}", step.question), bold),
                Line::from(vec![
                    Span::styled("look: ", th.dim()),
                    Span::raw(look_text(l, k)),
                ]),
            ];
            (
                format!(" step {}/{} · Esc leaves ", k + 1, l.steps.len()),
                lines,
            )
        }
    };
    let block = Block::new()
        .borders(Borders::TOP)
        .title(Span::styled(title, th.accent()));
    frame.render_widget(
        Paragraph::new(lines).wrap(Wrap { trim: true }).block(block),
        area,
    );
}
