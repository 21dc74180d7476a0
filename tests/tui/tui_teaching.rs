//! The application as a teaching instrument: the paper's symbols (the uncemented moduli
//! K_u, G_u beside K, G, and the figures `i` cites), the warnings of the report as marks on
//! the rows and controls they concern, level tags that say how many samples at which
//! tolerance, a status line that forgets an answered error, the help overlay at 80×24
//! (no two columns touch, a mouse section), values that show what was typed, and the keys
//! people expect (Esc, PgDn, Home/End, the results cursor, prompt examples). Numbers are
//! synthetic test data (tui_support::outcome); the warnings are the engine's rules applied
//! to them.

use crate::tui_support::*;
use cempack::network::Morphology;
use cempack::scenario::{PackSource, Samples, Scenario};
use cempack::tui::state::app::{App, Mode};
use cempack::tui::state::controls::Control;
use cempack::tui::state::quantities::{self, Quantity};
use cempack::tui::update::resubmit;
use cempack::tui::view::explain::quantity_lines;
use cempack::tui::worker::Reply;
use cempack::tui::worker::compute::Level;
use ratatui::crossterm::event::KeyCode;

fn quantity(id: &str) -> &'static Quantity {
    quantities::ROWS
        .iter()
        .flat_map(|r| r.iter())
        .find(|q| q.id == id)
        .unwrap_or_else(|| panic!("no cell {id}"))
}

/// The explain pane's rows for cell `id`, joined.
fn explained(app: &App, id: &str) -> String {
    quantity_lines(app, quantity(id))
        .into_iter()
        .map(|(k, v)| format!("{k}: {v}\n"))
        .collect()
}

#[test]
fn the_uncemented_moduli_have_their_own_symbol_beside_k_and_g() {
    let d = tempfile::tempdir().unwrap();
    let app = with_all_levels(app_in(d.path()));
    let scr = screen(&app, 80, 24);
    for want in [
        "K_u 110  G_u 60.0  MPa (uncemented)",
        "K/K_u 10.9",
        "G/G_u 12.5",
    ] {
        assert!(scr.contains(want), "{want}:\n{scr}");
    }
    assert!(!scr.contains("K/K0") && !scr.contains("G/G0"), "{scr}");
    insta::assert_snapshot!(scr);
}

#[test]
fn explain_cites_the_papers_section_and_equation_of_each_ratio() {
    let d = tempfile::tempdir().unwrap();
    let app = with_all_levels(app_in(d.path()));
    let k = explained(&app, "k_over_k0");
    assert!(
        k.contains("K/K_u") && k.contains("section 3.4.2") && k.contains("a/b"),
        "{k}"
    );
    assert!(!k.contains("Figs. 9–12"), "{k}");
    let ku = explained(&app, "bulk_uncemented_pa");
    assert!(
        ku.contains("K_u") && ku.contains("not the paper's K0"),
        "{ku}"
    );
    let kr = explained(&app, "kr_over_k");
    assert!(kr.contains("eq. 21"), "{kr}");
    let c0 = cempack::catalogue::entry("k1_over_k0c").unwrap();
    assert!(c0.reference.contains("Fig. 9a") && c0.symbol == "K₁/K₀");
}

#[test]
fn level_tags_say_how_many_samples_and_which_tolerance() {
    let d = tempfile::tempdir().unwrap();
    // Five samples at the full level, tolerance 1e-8.
    let app = with_all_levels(app_in(d.path()));
    let scr = screen(&app, 80, 24);
    let k_row = scr.lines().find(|l| l.contains("K 1200±24")).unwrap();
    assert!(k_row.trim_end().ends_with("5s 1e-8"), "{scr}");
    assert!(
        scr.contains("inst ✓ 1s 1e-4 ✓ 5s 1e-8 ✓"),
        "levels line:\n{scr}"
    );
    // One sample: the full level is one sample at the full tolerance, not "all samples".
    let mut one = app_in(d.path());
    one.edit.scenario.samples = Samples::One(0);
    resubmit(&mut one);
    for l in Level::ALL {
        let mut o = outcome_for(&one.edit.scenario, l);
        o.report.per_sample.clear();
        o.report.n_samples = 1;
        deliver(&mut one, Reply::Level(l, Box::new(o)));
    }
    let scr = screen(&one, 80, 24);
    let k_row = scr.lines().find(|l| l.contains("K 1200")).unwrap();
    assert!(k_row.trim_end().ends_with("1s 1e-8"), "{scr}");
    // Before the full level: the loose tolerance of the one-sample level.
    let mut early = app_in(d.path());
    resubmit(&mut early);
    let o = outcome_for(&early.edit.scenario, Level::OneSample);
    deliver(&mut early, Reply::Level(Level::OneSample, Box::new(o)));
    let scr = screen(&early, 80, 24);
    let k_row = scr.lines().find(|l| l.contains("K 1200")).unwrap();
    assert!(k_row.trim_end().ends_with("1s 1e-4"), "{scr}");
    let pane = explained(&early, "bulk_pa");
    assert!(
        pane.contains("1 sample solved to relative residual 1e-4"),
        "{pane}"
    );
    let help: String =
        cempack::tui::view::help::lines(cempack::tui::theme::Theme { colour: false })
            .iter()
            .map(|l| format!("{l}\n"))
            .collect();
    assert!(!help.contains("all samples"), "{help}");
}

/// Bridges at a/R 0.9 of a cement at G_c 0.001 GPa: S > 1 with its union saturation, the
/// cemented K below the uncemented K_u, a/R and G_c outside the paper's ranges.
fn impossible_app(dir: &std::path::Path) -> App {
    let mut app = app_in(dir);
    app.edit.scenario.morphology = Morphology::Bridging {
        alpha: 0.9,
        h0_d: 0.01,
    };
    app.edit.scenario.materials.cement.shear_pa = 1e6;
    resubmit(&mut app);
    let s = app.edit.scenario.clone();
    for l in Level::ALL {
        let mut o = outcome_for(&s, l);
        set(&mut o, 1.63, None, |v, x| v.network.saturation = x);
        set(&mut o, 0.83, None, |v, x| v.saturation_union = Some(x));
        if l >= Level::OneSample {
            set(&mut o, 0.023e9, None, |v, x| v.bulk_pa = Some(x));
        }
        warn(&mut o, &s);
        deliver(&mut app, Reply::Level(l, Box::new(o)));
    }
    deliver(&mut app, Reply::Done);
    app
}

#[test]
fn each_warning_is_a_mark_on_the_row_it_concerns_and_i_says_why() {
    let d = tempfile::tempdir().unwrap();
    let app = impossible_app(d.path());
    let scr = screen(&app, 80, 24);
    for want in [
        "S 1.63!",
        "S∪ 0.830!",
        "K 23.0!",
        "K/K_u 0.209!",
        "a/R     0.90!",
        "G_c GPa 0.00100!",
    ] {
        assert!(scr.contains(want), "{want}:\n{scr}");
    }
    // G is above G_u: not marked; z is no rule's.
    assert!(
        scr.contains("G 750±15  MPa") && !scr.contains("z 5.10!"),
        "{scr}"
    );
    let s = explained(&app, "saturation");
    assert!(
        s.contains("cannot be physical") && s.contains("S∪ = 0.830"),
        "{s}"
    );
    let k = explained(&app, "k_over_k0");
    assert!(k.contains("cement softer than the uncemented pack"), "{k}");
    insta::assert_snapshot!(scr);
    // Inside the paper's ranges, with a stiffer cemented pack: no mark at all.
    let plain = with_all_levels(app_in(d.path()));
    let scr = screen(&plain, 80, 24);
    let marked: Vec<&str> = scr
        .lines()
        .skip(2)
        .take(12)
        .filter(|l| l.contains('!') && !l.contains("DN K"))
        .collect();
    assert!(marked.is_empty(), "{marked:?}\n{scr}");
}

#[test]
fn an_accepted_value_clears_the_earlier_refusal() {
    let d = tempfile::tempdir().unwrap();
    let mut app = app_in(d.path());
    select(&mut app, Control::Alpha);
    press(&mut app, KeyCode::Char('e'));
    typed(&mut app, "1,5");
    press(&mut app, KeyCode::Enter);
    assert!(
        app.view.status.as_ref().is_some_and(|s| s.error),
        "{:?}",
        app.view.status
    );
    assert!(screen(&app, 80, 24).contains("out of range"));
    press(&mut app, KeyCode::Char('e'));
    typed(&mut app, "0,25");
    press(&mut app, KeyCode::Enter);
    let scr = screen(&app, 80, 24);
    assert!(!scr.contains("out of range"), "{scr}");
    assert!(scr.contains("a/R     0.25"), "{scr}");
}

#[test]
fn q_and_o_on_a_changed_scenario_ask_first() {
    let d = tempfile::tempdir().unwrap();
    // Unchanged: q quits at once.
    let mut app = app_in(d.path());
    press(&mut app, KeyCode::Char('q'));
    assert!(app.view.quit);
    let mut app = app_in(d.path());
    select(&mut app, Control::Alpha);
    press(&mut app, KeyCode::Right);
    press(&mut app, KeyCode::Char('q'));
    assert!(!app.view.quit, "asked first");
    let scr = screen(&app, 80, 24);
    assert!(scr.contains("scenario changed, not saved: quit?"), "{scr}");
    insta::assert_snapshot!(scr);
    press(&mut app, KeyCode::Char('n'));
    assert!(!app.view.quit && matches!(app.view.mode, Mode::Normal));
    assert!(screen(&app, 80, 24).contains("a/R     0.21"));
    press(&mut app, KeyCode::Char('q'));
    press(&mut app, KeyCode::Char('y'));
    assert!(app.view.quit);
    // `o` asks too; yes lists the presets, Esc keeps the scenario.
    let mut app = app_in(d.path());
    select(&mut app, Control::Alpha);
    press(&mut app, KeyCode::Right);
    let effects = press(&mut app, KeyCode::Char('o'));
    assert!(effects.is_empty(), "nothing listed before the answer");
    assert!(screen(&app, 80, 24).contains("open another?"));
    press(&mut app, KeyCode::Esc);
    assert!(matches!(app.view.mode, Mode::Normal));
    press(&mut app, KeyCode::Char('o'));
    let effects = press(&mut app, KeyCode::Char('y'));
    assert!(
        matches!(app.view.mode, Mode::Open { .. }),
        "{:?}",
        app.view.mode
    );
    assert!(matches!(
        effects.as_slice(),
        [cempack::tui::update::Effect::ListPresets]
    ));
    // A saved scenario is not "changed": `o` lists at once.
    let mut app = app_in(d.path());
    app.edit.saved = Some(app.edit.scenario.clone());
    let effects = press(&mut app, KeyCode::Char('o'));
    assert_eq!(effects.len(), 1);
    // A lesson would replace the scenario: `L` asks as well.
    let mut app = app_in(d.path());
    select(&mut app, Control::Alpha);
    press(&mut app, KeyCode::Right);
    press(&mut app, KeyCode::Char('L'));
    assert!(screen(&app, 80, 24).contains("start a lesson?"));
}

#[test]
fn the_last_scenario_is_kept_whole_and_read_back() {
    use cempack::tui::io::last;
    use std::ffi::OsString;
    let d = tempfile::tempdir().unwrap();
    assert_eq!(
        last::path_from(Some(OsString::from("/x")), Some(OsString::from("/h"))),
        std::path::Path::new("/x/cempack/last.ron")
    );
    assert_eq!(
        last::path_from(Some(OsString::new()), Some(OsString::from("/h"))),
        std::path::Path::new("/h/.local/state/cempack/last.ron")
    );
    let p = d.path().join("state/cempack/last.ron");
    assert!(last::load(&p).unwrap().is_none());
    let s = Scenario {
        morphology: Morphology::Bridging {
            alpha: 0.35,
            h0_d: 0.02,
        },
        source: PackSource::State(4),
        ..Scenario::default()
    };
    last::save(&p, &s).unwrap();
    assert_eq!(last::load(&p).unwrap(), Some(s));
    std::fs::write(&p, "(version: 1, scenario: (nope: 1))").unwrap();
    let e = last::load(&p).unwrap_err().to_string();
    assert!(e.contains("last.ron:1:"), "{e}");
}

#[test]
fn keys_as_people_expect() {
    let d = tempfile::tempdir().unwrap();
    // Esc leaves the full-screen picture.
    let mut app = with_all_levels(app_in(d.path()));
    press(&mut app, KeyCode::Char('f'));
    assert!(app.view.full_picture);
    press(&mut app, KeyCode::Esc);
    assert!(!app.view.full_picture);
    // The results cursor walks every cell: from ⟨kt⟩ the next is K, then G, then K_u.
    press(&mut app, KeyCode::Char('v'));
    let mut seen = vec![app.view.result_cursor.unwrap()];
    for _ in 0..40 {
        press(&mut app, KeyCode::Down);
        seen.push(app.view.result_cursor.unwrap());
    }
    // Every cell but the union saturation, which is not shown without overlapping bridges.
    let cells: usize = quantities::ROWS
        .iter()
        .flat_map(|r| r.iter())
        .filter(|q| app.cell_shown(q))
        .count();
    seen.dedup();
    assert_eq!(seen.len(), cells, "{seen:?}");
    let kt = seen.iter().position(|c| *c == (2, 1)).unwrap();
    assert_eq!(seen[kt + 1], (3, 0), "K follows ⟨kt⟩");
    press(&mut app, KeyCode::Esc);
    // The state control does not wrap; Home and End reach its ends.
    let mut app = app_in(d.path());
    select(&mut app, Control::State);
    press(&mut app, KeyCode::Left);
    assert_eq!(app.edit.scenario.source, PackSource::Embedded);
    press(&mut app, KeyCode::End);
    assert_eq!(app.edit.scenario.source, PackSource::State(8));
    press(&mut app, KeyCode::Right);
    assert_eq!(app.edit.scenario.source, PackSource::State(8));
    press(&mut app, KeyCode::Home);
    assert_eq!(app.edit.scenario.source, PackSource::Embedded);
    // PgDn in the help overlay turns a page, not a line.
    let mut app = app_in(d.path());
    app.view.size = Some((80, 24));
    press(&mut app, KeyCode::Char('?'));
    press(&mut app, KeyCode::PageDown);
    assert!(app.view.help_scroll > 20, "{}", app.view.help_scroll);
    press(&mut app, KeyCode::PageUp);
    assert_eq!(app.view.help_scroll, 0);
}

#[test]
fn prompt_examples_lie_inside_the_fields_range() {
    let d = tempfile::tempdir().unwrap();
    let mut app = app_in(d.path());
    for c in app.controls() {
        let Some(r) = c.range() else { continue };
        let e = cempack::tui::view::example(r.min, r.max);
        let v: f64 = e.parse().unwrap();
        assert!(r.min <= v && v <= r.max, "{c:?}: {e} outside {r:?}");
    }
    select(&mut app, Control::H0);
    press(&mut app, KeyCode::Char('e'));
    let scr = screen(&app, 80, 24);
    assert!(scr.contains("0.10 or 0,10"), "{scr}");
    assert!(!scr.contains("1.5 or 1,5"), "{scr}");
}

#[test]
fn typed_values_are_shown_to_their_significant_digits() {
    let mut s = Scenario::default();
    assert_eq!(Control::Alpha.display(&s), "0.20");
    assert_eq!(Control::H0.display(&s), "0.010");
    assert_eq!(Control::CementShear.display(&s), "3.55");
    s.materials.cement.poisson = 0.4999;
    assert_eq!(Control::CementPoisson.display(&s), "0.4999");
    s.morphology = Morphology::Bridging {
        alpha: 1e-7,
        h0_d: 0.01,
    };
    assert_eq!(Control::Alpha.display(&s), "1.00e-7");
    s.c0 = 1e9;
    let c0 = Control::C0.display(&s);
    assert_eq!(c0, "1.00e9");
    assert!(c0.chars().count() <= 10);
}

#[test]
fn help_columns_never_touch_and_the_mouse_has_a_section() {
    let lines = cempack::tui::view::help::lines(cempack::tui::theme::Theme { colour: false });
    for l in &lines {
        let t = l.to_string();
        assert!(
            t.chars().count() <= 37,
            "{t:?} comes too near the next column"
        );
    }
    let all: String = lines.iter().map(|l| format!("{l}\n")).collect();
    assert!(
        all.contains("\nmouse\n") && all.contains("click a tab"),
        "{all}"
    );
    let d = tempfile::tempdir().unwrap();
    let mut app = app_in(d.path());
    press(&mut app, KeyCode::Char('?'));
    insta::assert_snapshot!(screen(&app, 80, 24));
}
