//! The lesson mode (`L`): a list of the shipped lessons, then one step at a time in the
//! controls' place, with next / previous keys. Each step sets its scenario (the lesson's
//! changes up to that step over the scenario the lesson started from) and shows its
//! picture; Esc leaves with the step's scenario kept for exploring.

use super::action::Action;
use super::app::{App, Mode, Picture};
use super::lessons::{self, Lesson};
use super::update::{Effect, resubmit, say};
use super::view::Theme;
use crate::scenario::Scenario;
use ratatui::Frame;
use ratatui::layout::Rect;
use ratatui::style::{Modifier, Style};
use ratatui::text::{Line, Span};
use ratatui::widgets::{Block, Borders, Clear, Paragraph, Wrap};

/// Where the student is: the lessons offered, the one selected, the step (`None` while
/// choosing) and the scenario the lesson started from.
#[derive(Clone, Debug, PartialEq)]
pub struct LessonState {
    pub lessons: Vec<Lesson>,
    pub cursor: usize,
    pub step: Option<usize>,
    pub base: Scenario,
}

impl LessonState {
    /// The selected lesson.
    pub fn lesson(&self) -> &Lesson {
        &self.lessons[self.cursor.min(self.lessons.len() - 1)]
    }
}

/// `L`: the list of shipped lessons.
pub fn open(app: &mut App) -> Vec<Effect> {
    let lessons = lessons::shipped();
    if lessons.is_empty() {
        say(app, "no lessons are shipped in this build".into(), true);
        return vec![];
    }
    app.mode = Mode::Lesson(Box::new(LessonState {
        lessons,
        cursor: 0,
        step: None,
        base: app.scenario.clone(),
    }));
    vec![]
}

/// An action in the lesson mode.
pub fn update(app: &mut App, action: Action) -> Vec<Effect> {
    let Mode::Lesson(st) = &mut app.mode else {
        return vec![];
    };
    let n_lessons = st.lessons.len();
    let n_steps = st.lesson().steps.len();
    match (action, st.step) {
        (Action::Cancel, Some(_)) => {
            app.mode = Mode::Normal;
            say(app, "left the lesson: its scenario stays".into(), false);
        }
        (Action::Cancel, None) => app.mode = Mode::Normal,
        (Action::LessonNext, None) => st.cursor = (st.cursor + 1).min(n_lessons - 1),
        (Action::LessonPrev, None) => st.cursor = st.cursor.saturating_sub(1),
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
        app.picture = p.picture();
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
        parts.push(format!("picture {}", p.picture().title()));
    }
    parts.join(", ")
}

/// Draw the lesson pane over `area` (the controls panel).
pub fn draw(st: &LessonState, frame: &mut Frame, area: Rect, th: Theme) {
    frame.render_widget(Clear, area);
    let bold = Style::new().add_modifier(Modifier::BOLD);
    let (title, lines) = match st.step {
        None => {
            let lines: Vec<Line> = st
                .lessons
                .iter()
                .enumerate()
                .map(|(i, l)| {
                    let mark = if i == st.cursor { "▶ " } else { "  " };
                    let style = if i == st.cursor {
                        th.selected()
                    } else {
                        Style::new()
                    };
                    Line::styled(format!("{mark}{}", l.title), style)
                })
                .chain([
                    Line::styled(st.lesson().cites.clone(), th.dim()),
                    Line::styled("Enter starts, Esc closes", th.dim()),
                ])
                .collect();
            (" lessons ".to_string(), lines)
        }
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
