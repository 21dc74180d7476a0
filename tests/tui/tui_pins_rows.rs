//! At 80×24 with pins, every results row keeps each cell's value beside its change
//! against the first pin (the rows of three ratios included: the sliders' bars give the
//! results their columns), and the results cursor's cell is spelled out against every
//! pin on the status line. Snapshots at 80×24 with one and three pins.

use crate::tui_pins::{pinned_along, three_pins};
use crate::tui_support::*;
use cempack::tui::format::{pm, sig};
use cempack::tui::state::app::{App, STATUS_TTL};
use cempack::tui::state::compare::{PIN_MARKS, delta, delta_short};
use cempack::tui::state::controls::Control;
use cempack::tui::state::quantities::ROWS;
use cempack::tui::update::expire_status;
use ratatui::crossterm::event::KeyCode;

/// One pin, and the current scenario three controls away from it with K and G 30 %
/// higher.
fn one_pin() -> App {
    pinned_along(&[(&[Control::Alpha, Control::H0, Control::CementShear], 1.3)])
}

/// The results panel's part of each screen line (right of the controls panel).
fn results_lines(app: &App, s: &str) -> Vec<String> {
    let left = cempack::tui::view::controls_width(app, 80) as usize + 1;
    s.lines()
        .map(|l| l.chars().skip(left).collect::<String>())
        .collect()
}

/// Every cell of every shown row is on one results line as `label value change`, in one
/// of the forms the panel prints (compact, value and Δ, or with the pinned value).
fn assert_every_row_holds_value_and_change(app: &App) {
    let s = render(app, 80, 24);
    assert!(s.lines().all(|l| l.chars().count() <= 80), "{s}");
    let lines = results_lines(app, &s);
    let b = app.results.baseline().expect("pinned");
    let mut cells = 0;
    for (r, row) in ROWS.iter().enumerate() {
        if !app.row_shown(r) {
            continue;
        }
        // The line of this row: the one holding its first shown cell's label and value.
        let shown: Vec<_> = row.iter().filter(|q| app.cell_shown(q)).collect();
        for q in shown {
            let (v, level, fresh) = app.value_of(q).expect("a value");
            assert!(fresh, "{}: a current value", q.label);
            let bv = b.value(q, level).expect("a pinned value");
            let forms = [
                format!("{} {} {}", q.label, sig(v.v), delta_short(v.v, bv.v)),
                format!("{} {} {}", q.label, sig(v.v), delta(v.v, bv.v)),
                format!(
                    "{} {} ({}) {}",
                    q.label,
                    pm(v.v, v.std),
                    sig(bv.v),
                    delta(v.v, bv.v)
                ),
            ];
            assert!(
                lines.iter().any(|l| forms.iter().any(|f| l.contains(f))),
                "row {r}: {} holds its value and change ({forms:?}):\n{s}",
                q.label
            );
            cells += 1;
        }
    }
    assert!(cells >= 20, "{cells} cells checked");
}

#[test]
fn every_row_holds_its_value_and_change_at_80x24_with_one_pin() {
    let app = one_pin();
    assert_every_row_holds_value_and_change(&app);
    insta::assert_snapshot!(render(&app, 80, 24));
}

#[test]
fn every_row_holds_its_value_and_change_at_80x24_with_three_pins() {
    let app = three_pins();
    assert_every_row_holds_value_and_change(&app);
}

#[test]
fn the_voigt_ratio_row_keeps_its_values_at_80_columns() {
    let app = three_pins();
    let s = render(&app, 80, 24);
    let b = app.results.baseline().expect("pinned");
    let row = ROWS
        .iter()
        .find(|r| r[0].label == "K/Kᵛ")
        .expect("the Voigt-ratio row");
    let want: Vec<String> = row
        .iter()
        .map(|q| {
            let (v, l, _) = app.value_of(q).expect("a value");
            let bv = b.value(q, l).expect("a pinned value");
            format!("{} {} {}", q.label, sig(v.v), delta_short(v.v, bv.v))
        })
        .collect();
    let line = want.join(" ");
    assert!(s.contains(&line), "{line}:\n{s}");
}

#[test]
fn the_results_cursor_spells_its_cell_out_against_every_pin() {
    let mut app = three_pins();
    press(&mut app, KeyCode::Char('v'));
    // The cell Kᴿ/K of the Voigt-ratio row: ↓ walks every cell in reading order.
    let target = ROWS
        .iter()
        .enumerate()
        .find_map(|(r, row)| row.iter().position(|q| q.label == "Kᴿ/K").map(|c| (r, c)))
        .expect("Kᴿ/K is a results cell");
    for _ in 0..40 {
        if app.view.result_cursor == Some(target) {
            break;
        }
        press(&mut app, KeyCode::Down);
    }
    assert_eq!(app.view.result_cursor, Some(target));
    // A message holds the status line for a while; after it, the cursor's comparison.
    expire_status(&mut app, std::time::Instant::now() + STATUS_TTL);
    let s = render(&app, 80, 24);
    let status = s.lines().nth(22).expect("the status line");
    let q = &ROWS[target.0][target.1];
    let (v, level, _) = app.value_of(q).expect("a value");
    assert!(
        status.starts_with(&format!("Kᴿ/K {}", sig(v.v))),
        "{status}"
    );
    for (i, p) in app.results.pins.iter().enumerate() {
        let bv = p.value(q, level).expect("a pinned value");
        let want = format!("{} {} {}", PIN_MARKS[i], sig(bv.v), delta(v.v, bv.v));
        assert!(status.contains(&want), "{want}: {status}");
    }
    // The pins differ from one another: three different changes.
    let deltas: std::collections::BTreeSet<String> = app
        .results
        .pins
        .iter()
        .map(|p| delta(v.v, p.value(q, level).unwrap().v))
        .collect();
    assert_eq!(deltas.len(), 3, "{deltas:?}");
    // Leaving the results gives the line back.
    press(&mut app, KeyCode::Esc);
    assert_eq!(app.view.result_cursor, None);
    let s = render(&app, 80, 24);
    let status = s.lines().nth(22).expect("the status line");
    assert!(!status.starts_with("Kᴿ/K"), "{status}");
}
