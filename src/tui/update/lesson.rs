//! The lesson mode (`L`): a list of the shipped lessons, the user's (`lessons/` beside the
//! user's preset folder, listed as "user") and an entry that opens a lesson file by path
//! (checked as `cempack lesson check`; a bad file's one-line error goes to the status
//! line), then one step at a time in the controls' place, with next / previous keys. Each step sets its scenario (the lesson's
//! changes up to that step over the scenario the lesson started from) and shows its
//! picture; `?`, `i`, `x` open their overlay over the lesson and come back to it, `p`
//! pins and `y` changes the curve's y quantity; Esc asks whether to restore the scenario
//! the lesson started from or keep the step's for exploring. The pane is drawn by
//! `crate::tui::view::lesson`.

use crate::tui::lessons::{self, Lesson};
use crate::tui::state::action::Action;
use crate::tui::state::app::{App, Mode, Picture};
use crate::tui::state::lesson::{LessonState, cell_of};
use crate::tui::update::{Effect, resubmit};

/// `L`: the list of shipped lessons; the runtime adds the user's.
pub fn open(app: &mut App) -> Vec<Effect> {
    let lessons = lessons::shipped();
    if lessons.is_empty() {
        app.say("no lessons are shipped in this build".into(), true);
        return vec![];
    }
    app.view.mode = Mode::Lesson(Box::new(LessonState::new(
        lessons,
        app.edit.scenario.clone(),
    )));
    vec![Effect::ListLessons(lessons::user_dir(
        &app.edit.presets_dir,
    ))]
}

/// The user's lessons arrived: listed after the shipped ones; files that failed the check
/// are named in the status line.
pub fn listed(app: &mut App, found: Vec<(String, Lesson)>, errors: Vec<String>) -> Vec<Effect> {
    let Mode::Lesson(st) = &mut app.view.mode else {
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
        app.say(format!("{first}{more}"), true);
    }
    vec![]
}

/// A lesson file passed the check: it joins the list, selected, ready to start.
pub fn loaded(app: &mut App, path: std::path::PathBuf, lesson: Lesson) -> Vec<Effect> {
    let Mode::Lesson(st) = &mut app.view.mode else {
        return vec![];
    };
    let title = lesson.title.clone();
    st.add(lesson, "file");
    st.cursor = st.lessons.len() - 1;
    app.say(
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
    let user_dir = lessons::user_dir(&app.edit.presets_dir);
    let Mode::Lesson(st) = &mut app.view.mode else {
        return vec![];
    };
    if st.prompt.is_some() {
        return path_prompt(st, action).unwrap_or_else(|m| {
            app.say(m, true);
            vec![]
        });
    }
    if st.leaving {
        return leave(app, action);
    }
    let n_lessons = st.lessons.len();
    let n_steps = st.lesson().steps.len();
    match (action, st.step) {
        // Leaving a step asks whether to restore the scenario the lesson started from.
        (Action::Cancel, Some(_)) => st.leaving = true,
        (Action::Cancel, None) => app.view.mode = Mode::Normal,
        (Action::LessonNext, None) => st.cursor = (st.cursor + 1).min(n_lessons),
        (Action::LessonPrev, None) => st.cursor = st.cursor.saturating_sub(1),
        (Action::Confirm, None) if st.on_file_entry() => {
            let mut dir = user_dir.display().to_string();
            dir.push(std::path::MAIN_SEPARATOR);
            st.prompt = Some((dir, true));
        }
        (Action::Confirm, None) => {
            st.seen = vec![Default::default(); n_steps];
            st.answered = false;
            return go(app, 0);
        }
        (Action::LessonNext | Action::Confirm, Some(k)) if k + 1 < n_steps => {
            return go(app, k + 1);
        }
        (Action::LessonNext | Action::Confirm, Some(_)) => {
            st.answered = true;
            app.say("last step: Esc leaves the lesson".into(), false);
        }
        (Action::LessonPrev, Some(k)) if k > 0 => return go(app, k - 1),
        (Action::NextPicture, _) => {
            let all = Picture::ALL;
            let i = all.iter().position(|p| *p == app.view.picture).unwrap_or(0);
            app.view.picture = all[(i + 1) % all.len()];
        }
        (Action::Pin, Some(_)) => crate::tui::state::compare::pin(app),
        (Action::CycleCurveY, _) => app.view.curve_y = app.view.curve_y.next(),
        (Action::ToggleHelp, _) => {
            suspend(app, Mode::Help);
            app.view.help_scroll = 0;
        }
        (Action::Glossary, _) => {
            suspend(app, Mode::Help);
            crate::tui::update::help::glossary(app);
        }
        // `i` explains the first row the step looks at (else the selected control).
        (Action::ToggleExplain, Some(k)) => {
            let first = st.lesson().steps[k].look.rows.first().cloned();
            app.view.result_cursor = first.and_then(|id| cell_of(&id));
            suspend(app, Mode::Explain);
        }
        (Action::Export, Some(_)) => {
            let buffer = app.edit.export_dir.display().to_string();
            suspend(
                app,
                Mode::ExportTo {
                    buffer,
                    fresh: true,
                },
            );
        }
        _ => {}
    }
    vec![]
}

/// Open `overlay` over the lesson; closing it (the mode back to the main screen) returns
/// to the lesson ([`resume`]).
fn suspend(app: &mut App, overlay: Mode) {
    if let Mode::Lesson(st) = std::mem::replace(&mut app.view.mode, overlay) {
        app.view.lesson_behind = Some(st);
    }
}

/// Back to the lesson an overlay was opened from, once that overlay has closed.
pub fn resume(app: &mut App) {
    if app.view.mode == Mode::Normal
        && let Some(st) = app.view.lesson_behind.take()
    {
        app.view.result_cursor = None;
        app.view.mode = Mode::Lesson(st);
    }
}

/// The answer to "restore the scenario you had?": `y` restores it, `n` or Esc keeps the
/// step's scenario.
fn leave(app: &mut App, action: Action) -> Vec<Effect> {
    let Mode::Lesson(st) = &mut app.view.mode else {
        return vec![];
    };
    match action {
        Action::Yes => {
            let base = st.base.clone();
            app.view.mode = Mode::Normal;
            app.say("left the lesson: your scenario is back".into(), false);
            if base != app.edit.scenario {
                app.edit.scenario = base;
                app.view.selected = app.view.selected.min(app.controls().len() - 1);
                return vec![resubmit(app)];
            }
        }
        Action::No => {
            app.view.mode = Mode::Normal;
            app.say("left the lesson: its scenario stays".into(), false);
        }
        _ => {}
    }
    vec![]
}

/// Note the values the results panel shows now as those of the current step (called
/// after each worker reply): the next step's then → now reads them.
pub fn record(app: &mut App) {
    let Mode::Lesson(st) = &app.view.mode else {
        return;
    };
    let Some(k) = st.step else { return };
    let ids: Vec<String> = st
        .lesson()
        .steps
        .iter()
        .flat_map(|s| s.look.rows.iter().cloned())
        .collect();
    let values: Vec<(String, f64)> = ids
        .into_iter()
        .filter_map(|id| {
            let (r, c) = cell_of(&id)?;
            let (_, _, q) = crate::tui::state::quantities::cell(r, c);
            app.value_of(q).map(|(v, _, _)| (id, v.v))
        })
        .collect();
    let Mode::Lesson(st) = &mut app.view.mode else {
        return;
    };
    if let Some(m) = st.seen.get_mut(k) {
        m.extend(values);
    }
}

/// Open step `k` of the selected lesson: its scenario (solved when it changed) and its
/// picture; the status of an earlier step goes.
fn go(app: &mut App, k: usize) -> Vec<Effect> {
    let Mode::Lesson(st) = &mut app.view.mode else {
        return vec![];
    };
    st.step = Some(k);
    st.answered = false;
    let lesson = st.lesson();
    let scenario = lesson.scenario_at(&st.base, k);
    if let Some(p) = lesson.steps[k].look.picture {
        app.view.picture = p;
    }
    app.view.status = None;
    if scenario == app.edit.scenario {
        return vec![];
    }
    app.edit.scenario = scenario;
    app.view.selected = app.view.selected.min(app.controls().len() - 1);
    vec![resubmit(app)]
}
