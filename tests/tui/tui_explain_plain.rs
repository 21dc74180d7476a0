//! The explain pane in plain words first: every entry `i` shows (each control of both
//! morphologies, each results cell, the forces and bond pictures) opens with what it is,
//! why it matters and the physical picture, before the paper's terms; at 80×24 the
//! pane scrolls so that every word of every row can be read.

use crate::tui_support::*;
use cempack::network::Morphology;
use cempack::tui::state::app::{App, Mode, Picture};
use cempack::tui::state::quantities::ROWS;
use cempack::tui::view::explain::{max_scroll, subject};
use cempack::tui::view::plain::KEYS;
use ratatui::crossterm::event::KeyCode;

/// Keys of the paper's terms: none may come before the plain words.
const JARGON: [&str; 4] = ["what", "formula", "paper", "value"];

/// Every entry `i` can show, each as a way to set the app up for it (and its name).
fn entries(dir: &std::path::Path) -> Vec<(String, App)> {
    let mut out = Vec::new();
    for m in [
        Morphology::Bridging {
            alpha: 0.2,
            h0_d: 0.01,
        },
        Morphology::Coating { delta: 0.01 },
    ] {
        let mut app = app_in(dir);
        app.edit.scenario.morphology = m;
        let app = with_all_levels(app);
        for (i, c) in app.controls().iter().enumerate() {
            let mut a = app.clone();
            a.view.selected = i;
            out.push((format!("control {c:?}"), a));
        }
    }
    let app = with_all_levels(app_in(dir));
    for (r, row) in ROWS.iter().enumerate() {
        for (c, q) in row.iter().enumerate() {
            let mut a = app.clone();
            a.view.result_cursor = Some((r, c));
            out.push((format!("result {}", q.id), a));
        }
    }
    for p in [Picture::Forces, Picture::Pressure] {
        let mut a = app.clone();
        a.view.full_picture = true;
        a.view.picture = p;
        out.push((format!("picture {p:?}"), a));
    }
    out
}

#[test]
fn every_explain_entry_starts_with_plain_words_then_the_terms() {
    let d = tempfile::tempdir().unwrap();
    let all = entries(d.path());
    assert!(all.len() >= 38, "{} entries", all.len());
    for (name, app) in &all {
        let (_, rows) = subject(app);
        // The heading (no key) first, then the three plain rows in order.
        let start = usize::from(rows[0].0.is_empty());
        let keys: Vec<&str> = rows.iter().map(|(k, _)| k.as_str()).collect();
        assert_eq!(
            keys[start..start + 3],
            KEYS,
            "{name}: plain words first: {rows:?}"
        );
        for (k, v) in &rows[start..start + 3] {
            assert!(v.split_whitespace().count() >= 5, "{name}: {k}: {v:?}");
            // Words, not symbols: no paper symbol, subscript or formula in them.
            assert!(
                !v.contains(['=', '₀', '₁', 'Ẽ', '⟨', '∪']),
                "{name}: {k} uses symbols: {v:?}"
            );
        }
        // The three are different texts and none repeats the catalogue's definition.
        let what = rows.iter().find(|(k, _)| k == "what").map(|(_, v)| v);
        for (_, v) in &rows[start..start + 3] {
            assert_ne!(Some(v), what, "{name}");
        }
        assert!(rows[start].1 != rows[start + 1].1 && rows[start + 1].1 != rows[start + 2].1);
        // The paper's terms come after them.
        if let Some(first) = keys.iter().position(|k| JARGON.contains(k)) {
            assert!(first >= start + 3, "{name}: {keys:?}");
        }
    }
}

#[test]
fn k_over_k_u_gives_the_a_over_b_argument() {
    let d = tempfile::tempdir().unwrap();
    let (_, mut app) = entries(d.path())
        .into_iter()
        .find(|(n, _)| n == "result k_over_k0")
        .unwrap();
    app.view.mode = Mode::Explain;
    let (_, rows) = subject(&app);
    let picture = &rows.iter().find(|(k, _)| k == "picture").unwrap().1;
    assert!(picture.contains("(a/b)"), "{picture}");
    assert!(picture.contains("radius"), "{picture}");
}

/// The pane's text lines on an 80×24 screen (inside its border, trailing blanks cut).
fn pane(screen: &str) -> Vec<String> {
    let (w, h) = cempack::tui::view::explain::PANE;
    let top = (24 - usize::from(h)) / 2;
    let left = (80 - usize::from(w)) / 2;
    screen
        .lines()
        .skip(top + 1)
        .take(usize::from(h) - 2)
        .map(|l| {
            l.chars()
                .skip(left + 1)
                .take(usize::from(w) - 2)
                .collect::<String>()
                .trim_end()
                .to_string()
        })
        .collect()
}

#[test]
fn at_80x24_every_word_of_every_entry_can_be_read() {
    let d = tempfile::tempdir().unwrap();
    let mut scrolled = 0;
    for (name, mut app) in entries(d.path()) {
        app.view.size = Some((80, 24));
        press(&mut app, KeyCode::Char('i'));
        assert!(matches!(app.view.mode, Mode::Explain), "{name}");
        let (_, rows) = subject(&app);
        let mut seen: Vec<String> = Vec::new();
        let max = max_scroll(&app);
        let first = screen(&app, 80, 24);
        if max > 0 {
            assert!(first.contains("more below ↓"), "{name}:\n{first}");
            scrolled += 1;
        }
        for _ in 0..=max {
            let s = screen(&app, 80, 24);
            seen.extend(pane(&s));
            press(&mut app, KeyCode::Down);
        }
        assert_eq!(app.view.explain_scroll, max, "{name}: stops at the end");
        let text = seen.join(" ");
        for (k, v) in &rows {
            for word in v.split_whitespace() {
                assert!(
                    text.contains(word),
                    "{name}: {k}: {word:?} never on screen:\n{}",
                    seen.join("\n")
                );
            }
        }
        // Esc closes it; the next `i` opens it at its top.
        press(&mut app, KeyCode::Esc);
        assert_eq!(app.view.explain_scroll, 0, "{name}");
    }
    assert!(
        scrolled > 0,
        "no entry needed scrolling: the test checks nothing of it"
    );
}
