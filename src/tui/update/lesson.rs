//! The lesson mode (`L`): a list of the shipped lessons, the user's (`lessons/` beside the
//! user's preset folder, listed as "user") and an entry that opens a lesson file by path
//! (checked as `cempack lesson check`; a bad file's one-line error goes to the status
//! line), then one step at a time in the controls' place, with next / previous keys. Each step sets its scenario (the lesson's
//! changes up to that step over the scenario the lesson started from) and shows its
//! picture; Esc leaves with the step's scenario kept for exploring. The pane is drawn by
//! `crate::tui::view::lesson`.

use crate::tui::lessons::{self, Lesson};
use crate::tui::state::action::Action;
use crate::tui::state::app::{App, Mode, Picture};
use crate::tui::state::lesson::LessonState;
use crate::tui::update::{Effect, resubmit};

/// `L`: the list of shipped lessons; the runtime adds the user's.
pub fn open(app: &mut App) -> Vec<Effect> {
    let lessons = lessons::shipped();
    if lessons.is_empty() {
        app.say("no lessons are shipped in this build".into(), true);
        return vec![];
    }
    app.view.mode = Mode::Lesson(Box::new(LessonState {
        origins: vec![""; lessons.len()],
        lessons,
        cursor: 0,
        step: None,
        base: app.edit.scenario.clone(),
        prompt: None,
    }));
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
    let n_lessons = st.lessons.len();
    let n_steps = st.lesson().steps.len();
    match (action, st.step) {
        (Action::Cancel, Some(_)) => {
            app.view.mode = Mode::Normal;
            app.say("left the lesson: its scenario stays".into(), false);
        }
        (Action::Cancel, None) => app.view.mode = Mode::Normal,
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
            app.say("last step: Esc leaves the lesson".into(), false);
        }
        (Action::LessonPrev, Some(k)) if k > 0 => return go(app, k - 1),
        (Action::NextPicture, _) => {
            let all = Picture::ALL;
            let i = all.iter().position(|p| *p == app.view.picture).unwrap_or(0);
            app.view.picture = all[(i + 1) % all.len()];
        }
        _ => {}
    }
    vec![]
}

/// Open step `k` of the selected lesson: its scenario (solved when it changed) and its
/// picture.
fn go(app: &mut App, k: usize) -> Vec<Effect> {
    let Mode::Lesson(st) = &mut app.view.mode else {
        return vec![];
    };
    st.step = Some(k);
    let lesson = st.lesson();
    let scenario = lesson.scenario_at(&st.base, k);
    if let Some(p) = lesson.steps[k].look.picture {
        app.view.picture = p;
    }
    if scenario == app.edit.scenario {
        return vec![];
    }
    app.edit.scenario = scenario;
    app.view.selected = app.view.selected.min(app.controls().len() - 1);
    vec![resubmit(app)]
}
