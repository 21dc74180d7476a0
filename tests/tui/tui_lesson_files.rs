//! Lesson files of the user's: opened from the list by name, a bad one refused with its
//! place, the user's lessons listed beside the shipped ones, and a long list scrolled.

use crate::tui_lessons::SMALL;
use crate::tui_support::*;
use cempack::tui::lessons::{self, SHIPPED};
use cempack::tui::state::action::Action;
use cempack::tui::state::app::Mode;
use cempack::tui::update::{Effect, update};
use ratatui::crossterm::event::KeyCode;

/// The lesson list with the runtime's answers applied (the user's lesson folder listed).
fn open_lessons(app: &mut cempack::tui::App) {
    let mut e = press(app, KeyCode::Char('L'));
    // A changed scenario: `L` asks first.
    if matches!(app.view.mode, Mode::ConfirmDiscard { .. }) {
        e = press(app, KeyCode::Char('y'));
    }
    for eff in e {
        let a = cempack::tui::run_file_effect(&app.edit.presets_dir.clone(), eff);
        update(app, a);
    }
}

fn lesson_state(app: &cempack::tui::App) -> &cempack::tui::state::lesson::LessonState {
    let Mode::Lesson(st) = &app.view.mode else {
        panic!("{:?}", app.view.mode)
    };
    st
}

/// Type `path` into the lesson file prompt (from the list) and answer its effect.
fn open_lesson_file(app: &mut cempack::tui::App, path: &std::path::Path) -> Action {
    let n = lesson_state(app).lessons.len();
    while lesson_state(app).cursor < n {
        press(app, KeyCode::Down);
    }
    assert!(press(app, KeyCode::Enter).is_empty());
    let (buf, fresh) = lesson_state(app).prompt.clone().expect("path prompt");
    assert!(fresh, "the pre-filled path is selected");
    assert!(buf.ends_with(std::path::MAIN_SEPARATOR), "{buf}");
    assert_eq!(
        app.view.mode.context(),
        cempack::tui::state::keymap::Context::Prompt
    );
    for c in path.display().to_string().chars() {
        press(app, KeyCode::Char(c));
    }
    let mut e = press(app, KeyCode::Enter);
    assert!(
        matches!(e.as_slice(), [Effect::LoadLesson(p)] if p == path),
        "{e:?}"
    );
    let answer = cempack::tui::run_file_effect(&app.edit.presets_dir.clone(), e.pop().unwrap());
    update(app, answer);
    let st = app.view.status.clone().unwrap();
    if st.error {
        Action::FileError(st.text)
    } else {
        Action::Tick
    }
}

#[test]
fn a_lesson_file_opens_from_the_list_and_a_bad_one_says_where() {
    let d = tempfile::tempdir().unwrap();
    let presets = d.path().join("presets");
    let mut app = app_in(&presets);
    open_lessons(&mut app);
    let n = SHIPPED.len();
    assert_eq!(lesson_state(&app).lessons.len(), n);
    // The list scrolls at 80×24: at its end, the file entry shows.
    for _ in 0..n {
        press(&mut app, KeyCode::Down);
    }
    let s = render(&app, 80, 24);
    assert!(s.contains("open a lesson file…"), "{s}");
    // A good file: checked, added to the list, selected; Enter starts it.
    let good = d.path().join("mine.ron");
    std::fs::write(&good, SMALL).unwrap();
    assert!(matches!(open_lesson_file(&mut app, &good), Action::Tick));
    let st = lesson_state(&app);
    assert_eq!((st.lessons.len(), st.cursor), (n + 1, n));
    assert_eq!(st.origins[n], "file");
    let e = press(&mut app, KeyCode::Enter);
    assert!(matches!(e.as_slice(), [Effect::Solve(_)]), "{e:?}");
    assert_eq!(app.edit.scenario.c0, 0.5);
    press(&mut app, KeyCode::Esc);
    press(&mut app, KeyCode::Char('n'));
    // A bad file: the checker's one-line error with the place; the app goes on, in the list.
    open_lessons(&mut app);
    let bad = d.path().join("bad.ron");
    std::fs::write(&bad, SMALL.replace("c0: 0.5", "c0: -1.0")).unwrap();
    let Action::FileError(m) = open_lesson_file(&mut app, &bad) else {
        panic!("bad lesson accepted")
    };
    let want = lessons::load(&bad).unwrap_err().to_string();
    assert_eq!(m, want);
    assert!(
        m.contains("bad.ron") && m.contains("step 1") && m.contains("c0"),
        "{m}"
    );
    assert_eq!(lesson_state(&app).lessons.len(), n);
    assert!(render(&app, 80, 24).contains("open a lesson file…"));
    // A file that does not exist: the same, with its path.
    let Action::FileError(m) = open_lesson_file(&mut app, &d.path().join("none.ron")) else {
        panic!()
    };
    assert!(m.contains("none.ron"), "{m}");
    // Esc in the prompt goes back to the list.
    press(&mut app, KeyCode::Enter);
    press(&mut app, KeyCode::Esc);
    assert!(lesson_state(&app).prompt.is_none());
}

#[test]
fn lessons_beside_the_user_presets_are_listed_as_user() {
    let d = tempfile::tempdir().unwrap();
    let presets = d.path().join("presets");
    let dir = d.path().join("lessons");
    std::fs::create_dir(&dir).unwrap();
    assert_eq!(lessons::user_dir(&presets), dir);
    std::fs::write(dir.join("a.ron"), SMALL).unwrap();
    std::fs::write(dir.join("b.ron"), "(title: ").unwrap();
    std::fs::write(dir.join("notes.txt"), "not a lesson").unwrap();
    // A copy of a shipped lesson is not listed twice.
    std::fs::write(dir.join("c.ron"), SHIPPED[0].1).unwrap();
    let mut app = app_in(&presets);
    open_lessons(&mut app);
    let st = lesson_state(&app);
    assert_eq!(st.lessons.len(), SHIPPED.len() + 1);
    assert_eq!(st.lessons.last().unwrap().title, "t");
    assert_eq!(st.origins.last(), Some(&"user"));
    for _ in 0..SHIPPED.len() {
        press(&mut app, KeyCode::Down);
    }
    let s = render(&app, 80, 24);
    assert!(s.contains("t  user"), "{s}");
    // The broken one is named in the status line, with its place.
    let status = app.view.status.clone().unwrap();
    assert!(status.error && status.text.contains("b.ron:"), "{status:?}");
}

#[test]
fn a_long_lesson_list_scrolls_to_keep_the_cursor_in_view() {
    let d = tempfile::tempdir().unwrap();
    let presets = d.path().join("presets");
    let dir = d.path().join("lessons");
    std::fs::create_dir(&dir).unwrap();
    for i in 0..8 {
        let text = SMALL.replace("title: \"t\"", &format!("title: \"mine {i}\""));
        std::fs::write(dir.join(format!("m{i}.ron")), text).unwrap();
    }
    let mut app = app_in(&presets);
    open_lessons(&mut app);
    let n = lesson_state(&app).lessons.len();
    assert_eq!(n, SHIPPED.len() + 8);
    // At the top: the first lesson shows, the last user lesson does not fit.
    let s = render(&app, 80, 24);
    assert!(
        s.contains(&format!("▶ {}", lesson_state(&app).lessons[0].title)),
        "{s}"
    );
    assert!(!s.contains("mine 7"), "{s}");
    // Down to "open a lesson file…": it and its hint are in view, the first lesson is not.
    for _ in 0..n {
        press(&mut app, KeyCode::Down);
    }
    let s = render(&app, 80, 24);
    assert!(
        s.contains("▶ open a lesson file…") && s.contains("mine 7"),
        "{s}"
    );
    assert!(s.contains("Enter asks for the path"), "{s}");
    assert!(!s.contains(&lesson_state(&app).lessons[0].title), "{s}");
}
