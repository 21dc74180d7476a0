//! Mouse handling at the update level: synthesized crossterm mouse events go through
//! `tui::mouse::action_for` (the layout's geometry) and `update`.

use crate::tui_support;

use cempack::tui::state::app::{App, Picture};
use cempack::tui::state::controls::Control;
use cempack::tui::update::mouse::{self, BAR_X, control_rows, controls_width, tab_spans};
use cempack::tui::update::{Effect, update};
use ratatui::crossterm::event::{KeyModifiers, MouseButton, MouseEvent, MouseEventKind};
use tui_support::*;

fn ev(kind: MouseEventKind, column: u16, row: u16) -> MouseEvent {
    MouseEvent {
        kind,
        column,
        row,
        modifiers: KeyModifiers::NONE,
    }
}

fn mouse(app: &mut App, kind: MouseEventKind, x: u16, y: u16) -> Vec<Effect> {
    match mouse::action_for(app, &ev(kind, x, y)) {
        Some(a) => update(app, a),
        None => vec![],
    }
}

fn app80() -> App {
    let mut app = app_in(std::path::Path::new("unused"));
    app.view.size = Some((80, 24));
    app
}

fn row_of(app: &App, c: Control) -> u16 {
    control_rows(app)
        .into_iter()
        .find(|(x, _)| *x == c)
        .unwrap()
        .1
}

const LEFT: MouseEventKind = MouseEventKind::Down(MouseButton::Left);

#[test]
fn a_click_selects_the_control_under_it() {
    let mut app = app80();
    let y = row_of(&app, Control::C0);
    let e = mouse(&mut app, LEFT, 3, y);
    // Selecting c0 asks for its ratio K₁/K₀, G₁/G₀ (shown while c0 is selected).
    let jobs = solve_jobs(&e);
    assert_eq!(e.len(), jobs.len(), "{e:?}");
    assert!(jobs.iter().all(|j| j.scenario.references.c0_sensitivity));
    assert_eq!(app.selected_control(), Control::C0);
    // The grain row sits below the "advanced" rule.
    let y = row_of(&app, Control::Grain);
    assert_eq!(y, row_of(&app, Control::C0) + 2);
    mouse(&mut app, LEFT, 3, y);
    assert_eq!(app.selected_control(), Control::Grain);
    // The rule itself selects nothing.
    mouse(&mut app, LEFT, 3, y - 1);
    assert_eq!(app.selected_control(), Control::Grain);
}

#[test]
fn click_and_drag_on_a_bar_set_the_slider() {
    let mut app = app80();
    let y = row_of(&app, Control::C0);
    let bar_w = cempack::tui::view::panels::bar_width(controls_width(&app, 80).into()) as u16;
    // The bar's last cell is the top of the range (c0 = 2).
    let e = mouse(&mut app, LEFT, BAR_X + bar_w - 1, y);
    assert_eq!(app.selected_control(), Control::C0);
    assert_eq!(app.edit.scenario.c0, 2.0);
    assert_eq!(e.len(), 1);
    // Dragging to the first cell: c0 = 0, on the step grid.
    mouse(&mut app, MouseEventKind::Drag(MouseButton::Left), BAR_X, y);
    assert_eq!(app.edit.scenario.c0, 0.0);
    mouse(
        &mut app,
        MouseEventKind::Drag(MouseButton::Left),
        BAR_X + bar_w / 2,
        y,
    );
    let c0 = app.edit.scenario.c0;
    assert!((0.8..=1.2).contains(&c0), "{c0}");
    assert!(
        ((c0 / 0.05).round() * 0.05 - c0).abs() < 1e-12,
        "on the grid: {c0}"
    );
}

#[test]
fn the_wheel_adjusts_the_selected_control() {
    let mut app = app80();
    let y = row_of(&app, Control::C0);
    mouse(&mut app, LEFT, 3, y);
    mouse(&mut app, MouseEventKind::ScrollUp, 40, 10);
    assert!(
        (app.edit.scenario.c0 - 1.05).abs() < 1e-12,
        "{}",
        app.edit.scenario.c0
    );
    mouse(&mut app, MouseEventKind::ScrollDown, 40, 10);
    mouse(&mut app, MouseEventKind::ScrollDown, 40, 10);
    assert!(
        (app.edit.scenario.c0 - 0.95).abs() < 1e-12,
        "{}",
        app.edit.scenario.c0
    );
}

#[test]
fn a_click_on_a_tab_shows_that_picture() {
    let mut app = app80();
    for (p, x0, x1) in tab_spans(&app) {
        // The tabs: the title line, the panels, then the picture panel's top line.
        let tabs_y = 1 + cempack::tui::view::TOP_ROWS;
        mouse(&mut app, LEFT, (x0 + x1) / 2, tabs_y);
        assert_eq!(app.view.picture, p);
    }
    assert_eq!(app.view.picture, Picture::Collapse);
}

#[test]
fn every_tab_stays_on_the_80_column_line_with_the_longest_curve_title() {
    use cempack::tui::state::curve::{CurveX, CurveY, tab_title};
    let mut app = app80();
    app.view.curve_y = CurveY::Uncemented;
    app.view.curve_x = CurveX::H0;
    assert_eq!(tab_title(&app, Picture::Curve), "K/K_u,G/G_u vs h0/d");
    let s = render(&app, 80, 24);
    let tabs_y = 1 + cempack::tui::view::TOP_ROWS;
    let line = s.lines().nth(usize::from(tabs_y)).expect("the tab line");
    for title in [" vs h0/d ", " sensitivity ", " zΦ "] {
        assert!(line.contains(title), "{title}: {line}");
    }
    // The mouse's tabs are the drawn ones: each inside the line, each click shows it.
    for (p, x0, x1) in tab_spans(&app) {
        assert!(x1 <= 80, "{p:?} at {x0}–{x1}");
        mouse(&mut app, LEFT, (x0 + x1) / 2, tabs_y);
        assert_eq!(app.view.picture, p);
    }
    // Wide enough, the curve's tab keeps its full title.
    app.view.size = Some((120, 40));
    assert!(
        render(&app, 120, 40).contains(" K/K_u,G/G_u vs h0/d "),
        "{}",
        render(&app, 120, 40)
    );
}

#[test]
fn the_mouse_does_nothing_while_too_small_or_in_a_prompt() {
    let mut app = app80();
    app.view.size = Some((60, 20));
    let y = row_of(&app, Control::C0);
    mouse(&mut app, LEFT, 3, y);
    assert_eq!(app.view.selected, 0);
    app.view.size = Some((80, 24));
    app.view.mode = cempack::tui::state::app::Mode::Help;
    mouse(&mut app, MouseEventKind::ScrollUp, 3, 3);
    assert_eq!(app.edit.scenario, cempack::scenario::Scenario::default());
}

/// The screen column of the first `needle` on screen row `y` at 80×24.
fn column_of(app: &App, y: u16, needle: &str) -> u16 {
    let s = render(app, 80, 24);
    let line = s.lines().nth(y as usize).unwrap();
    let at = line
        .find(needle)
        .unwrap_or_else(|| panic!("{needle:?} not on row {y}:\n{s}"));
    line[..at].chars().count() as u16
}

/// An 80×24 app with every level of the synthetic outcome.
fn app80_with_results() -> App {
    let mut app = app80();
    cempack::tui::update::resubmit(&mut app);
    for l in cempack::tui::worker::compute::Level::ALL {
        deliver(
            &mut app,
            cempack::tui::worker::Reply::Level(l, Box::new(outcome(l))),
        );
    }
    app
}

#[test]
fn a_click_on_a_result_selects_it_and_i_explains_it() {
    use cempack::tui::state::app::Mode;
    use cempack::tui::update::mouse::RESULTS_Y;
    let mut app = app80_with_results();
    // Row 3 of the table is K, G (MPa): a click on the G cell's value.
    let y = RESULTS_Y + 3;
    let x = column_of(&app, y, "G 750") + 3;
    let e = mouse(&mut app, LEFT, x, y);
    assert!(e.is_empty());
    assert_eq!(app.view.result_cursor, Some((3, 1)));
    // The same selection `v` and the arrows give: the cell is marked, no control is.
    let mut by_keys = app80_with_results();
    update(&mut by_keys, cempack::tui::Action::FocusResults);
    // ↓ walks the cells in reading order: z*, x1, S, ⟨kn⟩, ⟨kt⟩, K.
    for _ in 0..6 {
        update(&mut by_keys, cempack::tui::Action::SelectNext);
    }
    update(
        &mut by_keys,
        cempack::tui::Action::Adjust(cempack::tui::state::action::Step::Fine(1)),
    );
    assert_eq!(by_keys.view.result_cursor, app.view.result_cursor);
    assert!(!render(&app, 80, 24).contains("▶ "));
    // The label's first letter of the row's first cell selects that cell.
    let x = column_of(&app, y, "K 1200");
    mouse(&mut app, LEFT, x, y);
    assert_eq!(app.view.result_cursor, Some((3, 0)));
    // A third-column cell: ν* on the velocities row.
    let y5 = RESULTS_Y + 6;
    let x5 = column_of(&app, y5, "ν*") + 1;
    mouse(&mut app, LEFT, x5, y5);
    assert_eq!(app.view.result_cursor, Some((6, 2)));
    // `i` explains the cell clicked.
    let a = act(&app, ratatui::crossterm::event::KeyCode::Char('i'));
    update(&mut app, a);
    assert_eq!(app.view.mode, Mode::Explain);
    let s = render(&app, 80, 24);
    assert!(s.contains("ν* — i or Esc to close"), "{s}");
    update(&mut app, cempack::tui::Action::Cancel);
    // Blank space between cells, the level tag and the pack line select nothing.
    let before = app.view.result_cursor;
    mouse(&mut app, LEFT, 79, y);
    mouse(&mut app, LEFT, 40, RESULTS_Y - 1);
    assert_eq!(app.view.result_cursor, before);
    // A click on a control gives the cursor back to the controls.
    let c0 = row_of(&app, Control::C0);
    mouse(&mut app, LEFT, 3, c0);
    assert_eq!(app.view.result_cursor, None);
    assert_eq!(app.selected_control(), Control::C0);
}

#[test]
fn a_click_on_a_result_does_nothing_in_a_prompt_or_too_small() {
    use cempack::tui::state::app::Mode;
    use cempack::tui::update::mouse::RESULTS_Y;
    let mut app = app80_with_results();
    let y = RESULTS_Y + 3;
    let x = column_of(&app, y, "G 750") + 3;
    app.view.mode = Mode::Edit {
        control: Control::C0,
        buffer: "1".into(),
        fresh: true,
    };
    mouse(&mut app, LEFT, x, y);
    assert_eq!(app.view.result_cursor, None);
    app.view.mode = Mode::Normal;
    app.view.size = Some((79, 24));
    mouse(&mut app, LEFT, x, y);
    assert_eq!(app.view.result_cursor, None);
    // Back at 80×24 the same click selects the cell.
    app.view.size = Some((80, 24));
    mouse(&mut app, LEFT, x, y);
    assert_eq!(app.view.result_cursor, Some((3, 1)));
}

/// In the help overlay the wheel scrolls the overlay, as ↓ and ↑ do, and changes no value.
#[test]
fn the_wheel_scrolls_the_help_overlay() {
    let mut app = app80();
    let before = app.edit.scenario.clone();
    update(&mut app, cempack::tui::state::action::Action::ToggleHelp);
    assert_eq!(app.view.mode, cempack::tui::state::app::Mode::Help);
    mouse(&mut app, MouseEventKind::ScrollDown, 40, 12);
    mouse(&mut app, MouseEventKind::ScrollDown, 40, 12);
    assert_eq!(app.view.help_scroll, 2);
    mouse(&mut app, MouseEventKind::ScrollUp, 40, 12);
    assert_eq!(app.view.help_scroll, 1);
    assert!(mouse(&mut app, LEFT, 40, 12).is_empty());
    assert_eq!(app.view.mode, cempack::tui::state::app::Mode::Help);
    assert_eq!(app.edit.scenario, before);
}
