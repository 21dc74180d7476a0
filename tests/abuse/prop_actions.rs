//! The application under random abuse: sequences of keys, typed text with garbage, mouse
//! events at random cells, resizes from 1×1 to 400×120, lessons, pins, exports and pauses
//! (the real engine finishes the latest job) on ratatui's test backend. After every input:
//! no panic, the screen draws at the current size, the scenario is valid, no file lies
//! outside the preset and export folders, and a value the prompt accepted leaves no error
//! on the status line.

use crate::harness::{self, Harness};
use proptest::prelude::*;
use proptest::test_runner::{Config, RngSeed};
use ratatui::crossterm::event::{
    KeyCode, KeyEvent, KeyModifiers, MouseButton, MouseEvent, MouseEventKind,
};
use std::path::{Path, PathBuf};

/// One thing the user does.
#[derive(Clone, Debug)]
enum Input {
    Key(KeyCode, KeyModifiers),
    /// Characters typed one after another.
    Text(String),
    Mouse(MouseEventKind, u16, u16),
    Resize(u16, u16),
    /// The user waits: the worker finishes the latest job.
    Pause,
    /// To row `n` (as [`Input::Row`]), `e`, a value (well-formed or not), Enter.
    Value(u8, String),
    /// `L` and Enter: the first lesson of the list.
    Lesson,
    /// `p`: pin the current results.
    Pin,
    /// `x`, a folder inside the export folder, Enter.
    Export(u8),
    /// Back to the main screen, up to the first control, then down to row `n`.
    Row(u8),
}

fn key_code() -> impl Strategy<Value = KeyCode> {
    prop_oneof![
        4 => prop::sample::select(vec![
            KeyCode::Up, KeyCode::Down, KeyCode::Left, KeyCode::Right, KeyCode::Home,
            KeyCode::End, KeyCode::PageUp, KeyCode::PageDown, KeyCode::Tab, KeyCode::BackTab,
            KeyCode::Enter, KeyCode::Esc, KeyCode::Backspace, KeyCode::Delete, KeyCode::Insert,
            KeyCode::F(1), KeyCode::F(5), KeyCode::F(12), KeyCode::Null,
        ]),
        // Every key of the main screen except the ones that quit.
        6 => prop::sample::select(
            "?iehjklHJKL+-<>[]{}0123456789mMsSoOrRvpPyYfFxXLnNbBtTgGcCwWaAdDuUzZ ,.;:/\\'\"!@#$%^&*()_=|~`"
                .chars()
                .collect::<Vec<_>>()
        )
        .prop_map(KeyCode::Char),
        1 => any::<char>().prop_map(KeyCode::Char),
    ]
}

fn modifiers() -> impl Strategy<Value = KeyModifiers> {
    prop_oneof![
        8 => Just(KeyModifiers::NONE),
        1 => Just(KeyModifiers::SHIFT),
        1 => Just(KeyModifiers::ALT),
        // Ctrl with anything but c / d (which quit).
        1 => Just(KeyModifiers::CONTROL),
    ]
}

/// Text as a student types it: numbers in every spelling, words, and garbage.
fn text() -> impl Strategy<Value = String> {
    prop_oneof![
        prop::sample::select(vec![
            "0.25",
            "0,25",
            "1,5",
            "1.5",
            "1e-3",
            "1E9",
            "-2",
            "0",
            "",
            " ",
            "0.2.3",
            "1,2,3",
            "NaN",
            "inf",
            "-inf",
            "1e999",
            "٣",
            "0x10",
            "½",
            "3.55e9",
            "0.01",
            "0.6",
            "0.001",
            "7e10",
            "0.3",
            "0.49999",
            "200",
            "my-scenario",
            "../../etc/passwd",
            "a/b",
            "con",
            ".hidden",
            "名前",
            "\u{7f}",
            "\t",
            "é",
        ])
        .prop_map(String::from),
        "[ -~]{0,50}",
        any::<String>().prop_map(|s| s.chars().take(60).collect()),
    ]
}

fn input() -> impl Strategy<Value = Input> {
    prop_oneof![
        30 => (key_code(), modifiers())
            .prop_filter("not a quit key", |(k, m)| {
                !(matches!(k, KeyCode::Char('q' | 'Q'))
                    || (m.contains(KeyModifiers::CONTROL) && matches!(k, KeyCode::Char('c' | 'd'))))
            })
            .prop_map(|(k, m)| Input::Key(k, m)),
        4 => text().prop_map(Input::Text),
        8 => (
            prop::sample::select(vec![
                MouseEventKind::Down(MouseButton::Left),
                MouseEventKind::Up(MouseButton::Left),
                MouseEventKind::Drag(MouseButton::Left),
                MouseEventKind::Down(MouseButton::Right),
                MouseEventKind::Moved,
                MouseEventKind::ScrollUp,
                MouseEventKind::ScrollDown,
            ]),
            0u16..410,
            0u16..130,
        )
            .prop_map(|(k, x, y)| Input::Mouse(k, x, y)),
        3 => prop_oneof![
            (1u16..=400, 1u16..=120),
            (60u16..=140, 18u16..=50),
            Just((80u16, 24u16)),
        ]
        .prop_map(|(w, h)| Input::Resize(w, h)),
        3 => Just(Input::Pause),
        6 => (0u8..10, text()).prop_map(|(n, t)| Input::Value(n, t)),
        1 => Just(Input::Lesson),
        1 => Just(Input::Pin),
        1 => (0u8..3).prop_map(Input::Export),
        3 => (0u8..10).prop_map(Input::Row),
    ]
}

fn key(c: KeyCode) -> KeyEvent {
    KeyEvent::new(c, KeyModifiers::NONE)
}

fn type_text(h: &mut Harness, t: &str) {
    for c in t.chars() {
        h.key(key(KeyCode::Char(c)));
    }
}

/// Back to the main screen (Esc leaves an overlay, a list or a prompt), up to the first
/// control, then down to row `n`.
fn to_row(h: &mut Harness, n: u8) {
    h.key(key(KeyCode::Esc));
    h.key(key(KeyCode::Esc));
    for _ in 0..12 {
        h.key(key(KeyCode::Char('k')));
    }
    for _ in 0..n {
        h.key(key(KeyCode::Char('j')));
    }
}

/// Carry out one input and check the invariants after it.
fn apply(h: &mut Harness, i: &Input, own: &[PathBuf]) -> Result<(), TestCaseError> {
    let before = harness::editing(&h.app).map(|(c, b)| (c, b, harness::scenario(&h.app).clone()));
    let mut confirmed = false;
    match i {
        Input::Key(k, m) => {
            confirmed = *k == KeyCode::Enter && m.is_empty();
            h.key(KeyEvent::new(*k, *m));
        }
        Input::Text(t) => type_text(h, t),
        Input::Mouse(kind, x, y) => h.mouse(MouseEvent {
            kind: *kind,
            column: *x,
            row: *y,
            modifiers: KeyModifiers::NONE,
        }),
        Input::Resize(w, hh) => h.event(&ratatui::crossterm::event::Event::Resize(*w, *hh)),
        Input::Pause => h.pause(),
        Input::Value(n, t) => {
            to_row(h, *n);
            h.key(key(KeyCode::Char('e')));
            type_text(h, t);
            let before =
                harness::editing(&h.app).map(|(c, b)| (c, b, harness::scenario(&h.app).clone()));
            h.key(key(KeyCode::Enter));
            check_accepted(h, before)?;
        }
        Input::Lesson => {
            h.key(key(KeyCode::Char('L')));
            h.key(key(KeyCode::Enter));
        }
        Input::Pin => h.key(key(KeyCode::Char('p'))),
        Input::Row(n) => to_row(h, *n),
        Input::Export(n) => {
            h.key(key(KeyCode::Char('x')));
            let dir = h.exports.join(format!("run{n}"));
            std::fs::create_dir_all(&dir).unwrap();
            type_text(h, &dir.display().to_string());
            h.key(key(KeyCode::Enter));
        }
    }
    if confirmed {
        check_accepted(h, before)?;
    }
    if harness::quit(&h.app) {
        return Ok(());
    }
    let s = harness::scenario(&h.app);
    prop_assert!(s.validate().is_ok(), "invalid scenario after {i:?}: {s:?}");
    let _ = h.screen();
    let stray = h.stray_files(own);
    prop_assert!(
        stray.is_empty(),
        "files outside the preset and export folders: {stray:?}"
    );
    Ok(())
}

/// After Enter in the value prompt: a value the prompt accepted (the scenario now holds it)
/// leaves no error on the status line.
fn check_accepted(
    h: &Harness,
    before: Option<(
        cempack::tui::state::controls::Control,
        String,
        cempack::scenario::Scenario,
    )>,
) -> Result<(), TestCaseError> {
    let Some((control, typed, scenario)) = before else {
        return Ok(());
    };
    if let Ok(v) = cempack::tui::update::typed_value(control, &typed, &scenario) {
        let now = control.value(harness::scenario(&h.app));
        if now.is_some_and(|x| (x - v).abs() <= 1e-12 * v.abs().max(1e-300)) || now == Some(v) {
            let st = harness::status(&h.app);
            prop_assert!(
                !st.as_ref().is_some_and(|(_, e)| *e),
                "{} = {typed:?} was accepted, the status line says {st:?}",
                control.label()
            );
        }
    }
    Ok(())
}

/// A small pack (32 grains) so that every pause solves in milliseconds.
fn small_pack(dir: &Path) -> PathBuf {
    use cempack::pack::lattice::{Lattice, lattice_pack};
    let p = lattice_pack(Lattice::Fcc, 2, 1.9995, [0.3, 0.2, 0.1]).unwrap();
    let path = dir.join("small.cpk");
    cempack::pack::save(&p, &path).unwrap();
    path
}

fn config(cases: u32) -> Config {
    let seed = std::env::var("PROPTEST_RNG_SEED")
        .ok()
        .and_then(|s| s.parse().ok())
        .unwrap_or(0xab05e);
    let cases = std::env::var("PROPTEST_CASES")
        .ok()
        .and_then(|s| s.parse().ok())
        .unwrap_or(cases);
    Config {
        cases,
        rng_seed: RngSeed::Fixed(seed),
        failure_persistence: None,
        max_shrink_iters: 200,
        ..Config::default()
    }
}

proptest! {
    #![proptest_config(config(12))]

    #[test]
    fn random_use_never_panics_breaks_the_scenario_or_writes_elsewhere(
        inputs in prop::collection::vec(input(), 1..30),
    ) {
        let root = tempfile::tempdir().unwrap();
        let pack = small_pack(root.path());
        // A user lesson folder with one good and one broken lesson.
        let lessons = root.path().join("lessons");
        std::fs::create_dir_all(&lessons).unwrap();
        let good = lessons.join("mine.ron");
        std::fs::write(&good, include_str!("../../lessons/voigt.ron").replace("title: \"", "title: \"My ")).unwrap();
        let bad = lessons.join("broken.ron");
        std::fs::write(&bad, "(title: \"x\", cites: \"\", steps: [(text: \"\"").unwrap();
        let own = vec![pack.clone(), good, bad];
        let scenario = cempack::scenario::Scenario {
            source: cempack::scenario::PackSource::File(pack),
            ..Default::default()
        };
        let mut h = Harness::new(root.path(), scenario);
        for i in &inputs {
            apply(&mut h, i, &own)?;
            if harness::quit(&h.app) {
                break;
            }
        }
        h.pause();
        let s = harness::scenario(&h.app);
        prop_assert!(s.validate().is_ok());
        prop_assert!(h.stray_files(&own).is_empty());
    }
}

#[test]
fn an_accepted_value_clears_the_refusal_of_the_one_before() {
    // The sequence students type: a value out of range, then one in range.
    let root = tempfile::tempdir().unwrap();
    let pack = small_pack(root.path());
    let scenario = cempack::scenario::Scenario {
        source: cempack::scenario::PackSource::File(pack),
        ..Default::default()
    };
    let mut h = Harness::new(root.path(), scenario);
    // a/R is the fourth row.
    for _ in 0..3 {
        h.key(key(KeyCode::Char('j')));
    }
    h.key(key(KeyCode::Char('e')));
    type_text(&mut h, "1,5");
    h.key(key(KeyCode::Enter));
    assert!(
        harness::status(&h.app).is_some_and(|(_, e)| e),
        "1,5 is refused"
    );
    h.key(key(KeyCode::Char('e')));
    type_text(&mut h, "0,25");
    h.key(key(KeyCode::Enter));
    let st = harness::status(&h.app);
    assert!(
        !st.as_ref().is_some_and(|(_, e)| *e),
        "0,25 was accepted, yet: {st:?}"
    );
}
