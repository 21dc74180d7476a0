//! Regression tests of the terminal application's defects, one test (or more) each, at
//! the update level (pure: key → Action → update) or on the rendered screen
//! (ratatui TestBackend). Numbers are synthetic test data (tui_support::outcome).

use crate::tui_support;

use cempack::network::Morphology;
use cempack::scenario::{PackSource, Samples, Scenario};
use cempack::tui::io::presets::{self, Item, Origin};
use cempack::tui::run_file_effect;
use cempack::tui::state::action::Action;
use cempack::tui::state::app::{App, Mode, Picture, STATUS_TTL, Stage};
use cempack::tui::state::controls::Control;
use cempack::tui::update::{Effect, expire_status, resubmit, update};
use cempack::tui::worker::Reply;
use cempack::tui::worker::compute::Level;
use ratatui::crossterm::event::KeyCode;
use tui_support::*;

fn press(app: &mut App, code: KeyCode) -> Vec<Effect> {
    let a = act(app, code);
    update(app, a)
}

fn typed(app: &mut App, text: &str) {
    for c in text.chars() {
        press(app, KeyCode::Char(c));
    }
}

fn select(app: &mut App, c: Control) {
    app.view.selected = app.controls().iter().position(|x| *x == c).unwrap();
}

fn solves(e: &[Effect]) -> usize {
    e.iter().filter(|e| matches!(e, Effect::Solve(_))).count()
}

fn with_all_levels(mut app: App) -> App {
    resubmit(&mut app);
    for l in Level::ALL {
        let o = outcome_for(&app.edit.scenario, l);
        deliver(&mut app, Reply::Level(l, Box::new(o)));
    }
    deliver(&mut app, Reply::Done);
    app
}

// 1. Presets: shipped ones embedded, listed read-only from anywhere, never overwritten;
// user presets 0666 & !umask, replacing asks, comment headers kept.

#[test]
fn shipped_presets_are_listed_read_only_from_any_directory() {
    let d = tempfile::tempdir().unwrap();
    let items = presets::list(&d.path().join("none-yet")).unwrap();
    assert!(items.len() >= 13, "{items:?}");
    assert!(items.iter().all(|i| i.shipped));
    assert!(items.iter().any(|i| i.name == "default.ron"));
    let s = presets::open(&Origin::Shipped("default.ron".into())).unwrap();
    assert_eq!(s, Scenario::default());
    // The open list marks them.
    let mut app = app_in(d.path());
    press(&mut app, KeyCode::Char('o'));
    update(&mut app, Action::PresetsListed(items));
    let scr = screen(&app, 80, 24);
    assert!(scr.contains("default.ron  shipped, read-only"), "{scr}");
    let e = press(&mut app, KeyCode::Enter);
    assert!(
        matches!(&e[..], [Effect::LoadPreset(Origin::Shipped(n))] if n == "c0-zero-state4.ron" || n == "default.ron"),
        "{e:?}"
    );
}

#[test]
fn saving_under_a_shipped_name_is_refused() {
    let d = tempfile::tempdir().unwrap();
    let mut app = app_in(d.path());
    update(
        &mut app,
        Action::PresetLoaded("default.ron (shipped)".into(), Box::default()),
    );
    press(&mut app, KeyCode::Char('s'));
    let Mode::SaveAs { buffer, fresh } = &app.view.mode else {
        panic!("{:?}", app.view.mode)
    };
    assert_eq!(buffer, "my-default", "a shipped name is offered as a copy");
    assert!(*fresh);
    typed(&mut app, "default");
    let e = press(&mut app, KeyCode::Enter);
    assert!(e.is_empty(), "{e:?}");
    let st = app.view.status.clone().unwrap();
    assert!(st.error && st.text.contains("shipped"), "{st:?}");
}

#[test]
fn user_presets_get_the_umask_mode_and_replacing_asks() {
    use std::os::unix::fs::PermissionsExt;
    let d = tempfile::tempdir().unwrap();
    let dir = d.path().join("user/presets");
    let mut app = app_in(&dir);
    press(&mut app, KeyCode::Char('s'));
    typed(&mut app, "mine");
    let mut e = press(&mut app, KeyCode::Enter);
    let first = run_file_effect(&dir, e.pop().unwrap());
    assert!(matches!(first, Action::PresetSaved(_)), "{first:?}");
    update(&mut app, first);
    let path = dir.join("mine.ron");
    let mode_of = |p: &std::path::Path| std::fs::metadata(p).unwrap().permissions().mode() & 0o777;
    // The mode of a file made by open(2) here: 0666 minus the umask.
    let probe = d.path().join("probe");
    std::fs::File::create(&probe).unwrap();
    assert_eq!(mode_of(&path), mode_of(&probe), "mode {:o}", mode_of(&path));
    // A comment header written by hand survives a save over the file.
    let text = std::fs::read_to_string(&path).unwrap();
    std::fs::write(&path, format!("// my notes\n// second line\n{text}")).unwrap();
    press(&mut app, KeyCode::Right);
    press(&mut app, KeyCode::Char('s'));
    assert!(matches!(&app.view.mode, Mode::SaveAs { buffer, .. } if buffer == "mine"));
    let mut e = press(&mut app, KeyCode::Enter);
    let ask = run_file_effect(&dir, e.pop().unwrap());
    assert!(
        matches!(&ask, Action::AskOverwrite(n) if n == "mine"),
        "{ask:?}"
    );
    update(&mut app, ask);
    assert!(screen(&app, 80, 24).contains("mine.ron exists: replace it?"));
    // n goes back to the name; y replaces.
    press(&mut app, KeyCode::Char('n'));
    assert!(matches!(app.view.mode, Mode::SaveAs { .. }));
    let mut e = press(&mut app, KeyCode::Enter);
    update(&mut app, run_file_effect(&dir, e.pop().unwrap()));
    let mut e = press(&mut app, KeyCode::Char('y'));
    let done = run_file_effect(&dir, e.pop().unwrap());
    assert!(matches!(done, Action::PresetSaved(_)), "{done:?}");
    let after = std::fs::read_to_string(&path).unwrap();
    assert!(
        after.starts_with("// my notes\n// second line\n"),
        "{after}"
    );
    assert_eq!(presets::load(&path).unwrap(), app.edit.scenario);
}

#[test]
fn the_user_preset_directory_follows_xdg() {
    assert_eq!(
        presets::dir_from(Some("/x/data".into()), Some("/home/u".into())),
        std::path::PathBuf::from("/x/data/cempack/presets")
    );
    assert_eq!(
        presets::dir_from(Some("".into()), Some("/home/u".into())),
        std::path::PathBuf::from("/home/u/.local/share/cempack/presets")
    );
}

#[test]
fn the_shipped_default_keeps_its_comment_header() {
    let text = presets::shipped_text("default").unwrap();
    assert!(presets::comment_header(text).contains("cempack preset"));
}

// 2. Status messages expire and the solver line comes back.

#[test]
fn status_messages_expire_and_the_solver_line_returns() {
    let d = tempfile::tempdir().unwrap();
    let mut app = with_all_levels(app_in(d.path()));
    select(&mut app, Control::Alpha);
    press(&mut app, KeyCode::Enter);
    typed(&mut app, "7");
    press(&mut app, KeyCode::Enter);
    assert!(app.view.status.is_some());
    assert!(!screen(&app, 80, 24).contains("synthetic full"));
    let said = app.view.status.as_ref().unwrap().at;
    expire_status(&mut app, said + STATUS_TTL / 2);
    assert!(app.view.status.is_some(), "kept for a while");
    expire_status(&mut app, said + STATUS_TTL);
    assert!(app.view.status.is_none());
    assert!(screen(&app, 80, 24).contains("synthetic full"));
}

// 3. Typed values.

#[test]
fn typing_replaces_the_selected_text_and_a_comma_is_a_decimal_mark() {
    let d = tempfile::tempdir().unwrap();
    let mut app = app_in(d.path());
    select(&mut app, Control::CementShear);
    press(&mut app, KeyCode::Char('e'));
    typed(&mut app, "1,5");
    let e = press(&mut app, KeyCode::Enter);
    assert_eq!(solves(&e), 1);
    assert_eq!(app.edit.scenario.materials.cement.shear_pa, 1.5e9);
    // Backspace on the selected text clears it.
    press(&mut app, KeyCode::Char('e'));
    press(&mut app, KeyCode::Backspace);
    assert!(matches!(&app.view.mode, Mode::Edit { buffer, .. } if buffer.is_empty()));
}

#[test]
fn non_numbers_are_refused_showing_what_was_typed() {
    let d = tempfile::tempdir().unwrap();
    let mut app = app_in(d.path());
    select(&mut app, Control::C0);
    for bad in ["NaN", "abc", "1,000.5", "inf"] {
        press(&mut app, KeyCode::Char('e'));
        typed(&mut app, bad);
        let e = press(&mut app, KeyCode::Enter);
        assert_eq!(solves(&e), 0, "{bad}");
        let st = app.view.status.clone().unwrap();
        assert!(st.error && st.text.contains(bad), "{bad}: {st:?}");
        assert_eq!(app.edit.scenario.c0, 1.0);
    }
}

#[test]
fn huge_values_get_the_engines_range_message_within_80_columns() {
    let d = tempfile::tempdir().unwrap();
    let mut app = with_all_levels(app_in(d.path()));
    select(&mut app, Control::H0);
    press(&mut app, KeyCode::Enter);
    typed(&mut app, "1e308");
    let e = press(&mut app, KeyCode::Enter);
    assert_eq!(solves(&e), 0);
    let st = app.view.status.clone().unwrap();
    assert!(
        st.text.contains("out of range") && st.text.contains("1e308"),
        "{st:?}"
    );
    assert!(st.text.chars().count() <= 80, "{}", st.text);
    let scr = screen(&app, 80, 24);
    assert!(scr.contains("h0/d = 1e308: out of range"), "{scr}");
    // The engine's validator decides: h0 = 0.3 d is refused by it as well.
    let s = Scenario {
        morphology: Morphology::Bridging {
            alpha: 0.2,
            h0_d: 0.3,
        },
        ..Scenario::default()
    };
    assert_eq!(
        cempack::tui::update::typed_value(Control::H0, "0.3", &Scenario::default()).is_ok(),
        s.validate().is_ok()
    );
}

// 4. e/Enter on a choice does not change it; ↑/↓ do not wrap.

#[test]
fn enter_on_a_choice_does_not_cycle_it_and_selection_does_not_wrap() {
    let d = tempfile::tempdir().unwrap();
    let mut app = app_in(d.path());
    for c in [
        Control::State,
        Control::Model,
        Control::Samples,
        Control::Grain,
    ] {
        select(&mut app, c);
        let before = app.edit.scenario.clone();
        for k in [KeyCode::Enter, KeyCode::Char('e')] {
            let e = press(&mut app, k);
            assert!(e.is_empty(), "{c:?}");
            assert_eq!(app.edit.scenario, before, "{c:?}");
            assert_eq!(app.view.mode, Mode::Normal);
        }
        assert!(app.view.status.as_ref().unwrap().text.contains("choice"));
    }
    app.view.selected = 0;
    press(&mut app, KeyCode::Up);
    assert_eq!(app.view.selected, 0);
    let last = app.controls().len() - 1;
    app.view.selected = last;
    press(&mut app, KeyCode::Down);
    assert_eq!(app.view.selected, last);
}

// 5. m keeps the selected control (or moves to the geometric slider).

#[test]
fn morphology_switch_keeps_the_selected_control() {
    let d = tempfile::tempdir().unwrap();
    let mut app = app_in(d.path());
    select(&mut app, Control::C0);
    press(&mut app, KeyCode::Char('m'));
    assert_eq!(app.selected_control(), Control::C0);
    let grain = app.edit.scenario.materials.grain;
    press(&mut app, KeyCode::Right);
    assert_eq!(
        app.edit.scenario.materials.grain, grain,
        "→ must not change the grain"
    );
    press(&mut app, KeyCode::Char('m'));
    select(&mut app, Control::H0);
    press(&mut app, KeyCode::Char('m'));
    assert_eq!(app.selected_control(), Control::Delta);
}

// 6. No truncation at 80×24.

#[test]
fn all_samples_rows_fit_80_columns() {
    let d = tempfile::tempdir().unwrap();
    let mut app = app_in(d.path());
    resubmit(&mut app);
    let mut o = outcome(Level::Full);
    set(&mut o, 0.004, Some(7.2e-4), |s, x| s.network.x1 = x);
    set(&mut o, 0.0313, Some(0.0021), |s, x| {
        s.network.saturation = x
    });
    set(&mut o, 0.121, Some(0.0123), |s, x| s.poisson = Some(x));
    set(&mut o, 0.0912, Some(0.0011), |s, x| {
        s.network.kn_mean_egr = x
    });
    set(&mut o, 0.0311, Some(0.0005), |s, x| {
        s.network.kt_mean_egr = x
    });
    o.note =
        "pcg 42 it · 1 bond lies outside the bond model's validity range (extrapolated)".into();
    deliver(&mut app, Reply::Level(Level::Full, Box::new(o)));
    let scr = screen(&app, 80, 24);
    for want in [
        "x1 0.00400±0.00072",
        "S 0.0313±0.0021",
        "ν* 0.121±0.012",
        "⟨kt⟩ 0.0311±0.0005",
        "1 bond lies outside",
    ] {
        assert!(scr.contains(want), "{want}:\n{scr}");
    }
    insta::assert_snapshot!(scr);
}

#[test]
fn the_state_8_header_fits() {
    let d = tempfile::tempdir().unwrap();
    let mut app = App::new(Scenario::default(), vec![8], d.path().to_path_buf());
    app.edit.scenario.source = PackSource::State(8);
    let scr = screen(&app, 80, 24);
    assert!(
        scr.contains("state 8 (D, 10.0 MPa) paper Φ 0.606, z*c 5.48"),
        "{scr}"
    );
}

// 7. Ratios never mix generations.

#[test]
fn a_ratio_never_mixes_two_scenarios() {
    let d = tempfile::tempdir().unwrap();
    let mut app = with_all_levels(app_in(d.path()));
    // New scenario: only its instant level (new Voigt value, no K yet) has arrived.
    press(&mut app, KeyCode::Down);
    press(&mut app, KeyCode::Down);
    press(&mut app, KeyCode::Down);
    press(&mut app, KeyCode::Right);
    let mut inst = outcome(Level::Instant);
    inst.report.values.bulk_voigt_pa = Some(4.0e9);
    deliver(&mut app, Reply::Level(Level::Instant, Box::new(inst)));
    let scr = screen(&app, 80, 24);
    // Old K 1200 over old Voigt 1900 = 0.632 (stale), never 1200/4000 = 0.300.
    assert!(scr.contains("K/Kᵛ 0.632"), "{scr}");
    assert!(!scr.contains("K/Kᵛ 0.300"), "{scr}");
}

// 8. Dvorkin-Nur marked outside its validity.

#[test]
fn dvorkin_nur_is_marked_outside_its_validity() {
    let d = tempfile::tempdir().unwrap();
    let app = with_all_levels(app_in(d.path()));
    assert!(
        screen(&app, 80, 24).contains("outside validity"),
        "h0 = 0.01 d"
    );
    let mut app = app_in(d.path());
    app.edit.scenario.morphology = Morphology::Bridging {
        alpha: 0.2,
        h0_d: 0.0,
    };
    let app = with_all_levels(app);
    assert!(!screen(&app, 80, 24).contains("outside validity"));
}

// 10. Charts.

#[test]
fn the_curve_tab_follows_the_x_quantity_and_log_axes() {
    let d = tempfile::tempdir().unwrap();
    let mut app = app_in(d.path());
    select(&mut app, Control::CementShear);
    resubmit(&mut app);
    let n = app.results.curve.as_ref().unwrap().points.len();
    for i in 0..n {
        let mut o = outcome(Level::OneSample);
        o.report.values.bulk_pa = Some((0.5 + i as f64) * 1e8);
        deliver(&mut app, Reply::CurvePoint(i, Box::new(o)));
    }
    let scr = screen(&app, 80, 24);
    assert!(
        scr.contains("K,G vs G_c") && !scr.contains("K,G vs S"),
        "{scr}"
    );
    assert!(scr.contains("G_c (log)"), "{scr}");
    // S spanning more than two decades: log S.
    let mut app = app_in(d.path());
    select(&mut app, Control::Alpha);
    resubmit(&mut app);
    for i in 0..n {
        let mut o = outcome(Level::OneSample);
        o.report.values.network.saturation = 3e-5 * 10f64.powf(i as f64 * 0.5);
        deliver(&mut app, Reply::CurvePoint(i, Box::new(o)));
    }
    let scr = screen(&app, 80, 24);
    assert!(scr.contains("S (log)") && scr.contains("3.00e-5"), "{scr}");
}

#[test]
fn k_and_g_sharing_a_cell_get_one_mark_and_the_legend_is_outside() {
    let d = tempfile::tempdir().unwrap();
    let mut app = app_in(d.path());
    resubmit(&mut app);
    let n = app.results.curve.as_ref().unwrap().points.len();
    for i in 0..n {
        let mut o = outcome(Level::OneSample);
        let v = &mut o.report.values;
        v.network.saturation = 0.01 * (i + 1) as f64;
        v.bulk_pa = Some(1e9);
        v.shear_pa = Some(if i == 0 { 1e9 } else { 0.3e9 });
        deliver(&mut app, Reply::CurvePoint(i, Box::new(o)));
    }
    let scr = screen(&app, 120, 40);
    assert!(
        scr.contains('◆') && scr.contains('•') && scr.contains('▪'),
        "{scr}"
    );
    // No legend box inside the picture (the legend is the header line).
    let pic: String = scr.lines().skip(14).collect::<Vec<_>>().join("\n");
    assert!(!pic.contains('┌'), "{pic}");
}

#[test]
fn the_picture_keeps_its_height_at_80x24() {
    let d = tempfile::tempdir().unwrap();
    let mut app = with_all_levels(app_in(d.path()));
    app.view.picture = Picture::ZofH;
    let scr = screen(&app, 80, 24);
    // Rows with a y axis bar: the plot's height.
    let rows = scr
        .lines()
        .filter(|l| l.contains('│') && !l.contains("└"))
        .count();
    assert!(rows >= 5, "{rows} plot rows:\n{scr}");
    // z(h) does not start at 0: synthetic z spans 4.6–7.6.
    assert!(!scr.lines().any(|l| l.starts_with("0 ")), "{scr}");
}

#[test]
fn the_histogram_has_axes_and_counts() {
    let d = tempfile::tempdir().unwrap();
    let mut app = with_all_levels(app_in(d.path()));
    app.view.picture = Picture::Histogram;
    let scr = screen(&app, 80, 24);
    for want in ["135 bonds", "tallest 40", "count", "k_n/(ẼgR)", "0.160"] {
        assert!(scr.contains(want), "{want}:\n{scr}");
    }
}

// 12. Keys are ignored while "terminal too small" is shown.

#[test]
fn keys_do_nothing_while_the_terminal_is_too_small() {
    let d = tempfile::tempdir().unwrap();
    let mut app = app_in(d.path());
    select(&mut app, Control::C0);
    update(&mut app, Action::Resize(60, 20));
    for k in [KeyCode::Right, KeyCode::Char('m'), KeyCode::Char('s')] {
        let e = press(&mut app, k);
        assert!(e.is_empty(), "{k:?}");
    }
    assert_eq!(app.edit.scenario, Scenario::default());
    assert_eq!(app.view.mode, Mode::Normal);
    update(&mut app, Action::Resize(80, 24));
    assert_eq!(solves(&press(&mut app, KeyCode::Right)), 1);
    // q still quits.
    update(&mut app, Action::Resize(60, 20));
    press(&mut app, KeyCode::Char('q'));
    assert!(app.view.quit);
}

// 13. Progress of slow stages.

#[test]
fn the_title_says_which_stage_is_running() {
    let d = tempfile::tempdir().unwrap();
    let mut app = app_in(d.path());
    app.edit.scenario.model = cempack::bond::BondModelKind::Slab;
    resubmit(&mut app);
    // Below the full level (and on the curve) a slab scenario runs the slab's table.
    deliver(&mut app, Reply::Started(Stage::Level(Level::OneSample)));
    let scr = screen(&app, 80, 24);
    assert!(scr.contains("level 2/3 1smp (table bonds)"), "{scr}");
    deliver(&mut app, Reply::Started(Stage::Level(Level::Full)));
    let scr = screen(&app, 80, 24);
    assert!(scr.contains("level 3/3 full (slab bonds)"), "{scr}");
    deliver(&mut app, Reply::Started(Stage::Curve(3, 9)));
    assert!(screen(&app, 80, 24).contains("curve point 4/9 (table bonds)"));
    deliver(&mut app, Reply::Done);
    assert!(app.results.running.is_none());
}

// 14. Smaller items.

#[test]
fn samples_offer_each_shipped_sample_then_all() {
    let d = tempfile::tempdir().unwrap();
    let mut app = App::new(Scenario::default(), vec![4], d.path().to_path_buf());
    app.edit.sample_sets = vec![(4, vec![0, 1, 2])];
    app.edit.scenario.source = PackSource::State(4);
    select(&mut app, Control::Samples);
    let mut seen = vec![app.edit.scenario.samples];
    for _ in 0..4 {
        press(&mut app, KeyCode::Right);
        seen.push(app.edit.scenario.samples);
    }
    assert_eq!(
        seen,
        vec![
            Samples::One(0),
            Samples::One(1),
            Samples::One(2),
            Samples::All,
            Samples::All
        ]
    );
    press(&mut app, KeyCode::Left);
    assert_eq!(app.edit.scenario.samples, Samples::One(2));
}

#[test]
fn a_changed_preset_is_marked_modified() {
    let d = tempfile::tempdir().unwrap();
    let mut app = app_in(d.path());
    update(
        &mut app,
        Action::PresetLoaded("default.ron (shipped)".into(), Box::default()),
    );
    assert!(!screen(&app, 80, 24).contains("(modified)"));
    select(&mut app, Control::C0);
    press(&mut app, KeyCode::Right);
    assert!(screen(&app, 80, 24).contains("preset default (modified)"));
}

#[test]
fn the_save_prompt_says_what_it_accepts_and_refuses_the_rest() {
    let d = tempfile::tempdir().unwrap();
    let mut app = app_in(d.path());
    press(&mut app, KeyCode::Char('s'));
    assert!(screen(&app, 80, 24).contains("letters, digits, - _ ."));
    typed(&mut app, "my run");
    let e = press(&mut app, KeyCode::Enter);
    assert!(e.is_empty());
    assert!(
        app.view
            .status
            .clone()
            .unwrap()
            .text
            .contains("' ' not allowed")
    );
    let _ = Item {
        name: String::new(),
        shipped: false,
    };
}
