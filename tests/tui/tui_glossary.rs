//! Every technical term on screen has a glossary entry (`g`): the terms are read off the
//! rendered screens at 120×40 — the title, the controls and results panels, the tabs and
//! each picture's header, for both morphologies, every sample count and every paper
//! state — and off every step of the shipped lessons, so that a new label without an
//! entry fails here.

use crate::tui_support::*;
use cempack::network::Morphology;
use cempack::scenario::{PackSource, Samples};
use cempack::tui::state::app::{App, Picture};
use cempack::tui::view::help::GLOSSARY;
use std::collections::BTreeMap;

/// The punctuation around a term that is not part of it.
const AROUND: &[char] = &[
    '(', ')', '[', ']', ',', ':', ';', '.', '·', '"', '\'', '?', '!',
];

/// A word of plain English (or a plain capitalised word in prose when `prose`): not a
/// term to look up.
fn ordinary(t: &str, prose: bool) -> bool {
    let plain = |c: char| c.is_ascii_lowercase() || c == '-' || c == '\'';
    let lower = t.chars().all(plain);
    let capital = prose && {
        let mut c = t.chars();
        c.next().is_some_and(|f| f.is_ascii_uppercase()) && c.clone().count() >= 1 && c.all(plain)
    };
    lower || capital
}

/// The terms of a text: its words without the punctuation around them, leaving out
/// numbers, words without a letter and ordinary words; "5s" (a level tag's sample count)
/// reads as "Ns".
fn terms(text: &str, prose: bool) -> Vec<String> {
    text.split(|c: char| c.is_whitespace() || c == ',')
        .map(|w| w.trim_matches(AROUND))
        .filter(|w| w.chars().any(char::is_alphabetic))
        .filter(|w| w.parse::<f64>().is_err())
        .filter(|w| !ordinary(w, prose))
        .map(normal)
        .collect()
}

/// A term as looked up: "5s" (a level tag's sample count) as "Ns", a number times a
/// symbol ("2Δ") as the symbol.
fn normal(t: &str) -> String {
    let digits = t.trim_end_matches('s');
    if t.ends_with('s') && !digits.is_empty() && digits.chars().all(|c| c.is_ascii_digit()) {
        return "Ns".into();
    }
    let rest = t.trim_start_matches(|c: char| c.is_ascii_digit());
    if rest.len() < t.len() && rest.chars().next().is_some_and(|c| !c.is_ascii()) {
        rest.to_string()
    } else {
        t.to_string()
    }
}

/// The glossary's terms, each as looked up: its words (ranges "A–D" read as A, B, C, D).
fn glossary_terms() -> Vec<String> {
    let mut out = Vec::new();
    for (term, _) in GLOSSARY {
        for t in terms(term, false).into_iter().chain(
            term.split([',', ' '])
                .map(|w| w.trim())
                .filter(|w| !w.is_empty())
                .map(normal),
        ) {
            let chars: Vec<char> = t.chars().collect();
            if let [a, '–', b] = chars[..] {
                out.extend((a..=b).map(String::from));
            }
            out.push(t);
        }
    }
    out
}

/// True when the glossary explains `t`: as a term, or each part of a ratio a/b.
fn covered(t: &str, known: &[String]) -> bool {
    known.iter().any(|k| k == t)
        || (t.contains('/')
            && t.split('/').all(|p| {
                p.is_empty() || ordinary(p, false) || covered(p.trim_matches(AROUND), known)
            }))
}

/// The lines of a 120×40 screen that carry labels: the title, the panels and the tabs
/// (the rows above the picture), and the picture's header line.
fn label_lines(app: &App) -> Vec<String> {
    let s = screen(app, 120, 40);
    let lines: Vec<&str> = s.lines().collect();
    let tabs = lines
        .iter()
        .position(|l| l.contains(Picture::Curve.title()) && l.contains(Picture::Slice.title()))
        .unwrap_or_else(|| panic!("no tab line:\n{s}"));
    lines[..=tabs + 1].iter().map(|l| l.to_string()).collect()
}

/// Every screen the test reads: each picture of the default bridging app, of a coating
/// one, of all samples, and of each paper state.
fn screens(dir: &std::path::Path) -> Vec<(String, App)> {
    let mut bases = vec![("bridging".to_string(), app_in(dir))];
    let mut coating = app_in(dir);
    coating.edit.scenario.morphology = Morphology::Coating { delta: 0.01 };
    bases.push(("coating".into(), coating));
    let mut all = app_in(dir);
    all.edit.scenario.samples = Samples::All;
    bases.push(("all samples".into(), all));
    for n in 1..=8u8 {
        let mut a = app_in(dir);
        a.edit.scenario.source = PackSource::State(n);
        bases.push((format!("state {n}"), a));
    }
    let mut out = Vec::new();
    for (name, app) in bases {
        let app = with_all_levels(app);
        for p in Picture::ALL {
            let mut a = app.clone();
            a.view.picture = p;
            out.push((format!("{name}, {}", p.title()), a));
        }
    }
    out
}

#[test]
fn every_term_on_screen_and_in_the_lessons_has_a_glossary_entry() {
    let d = tempfile::tempdir().unwrap();
    let known = glossary_terms();
    // term → where it was first seen
    let mut seen: BTreeMap<String, String> = BTreeMap::new();
    for (name, app) in screens(d.path()) {
        for line in label_lines(&app) {
            for t in terms(&line, false) {
                seen.entry(t)
                    .or_insert_with(|| format!("{name}: {}", line.trim()));
            }
        }
    }
    // The brief's examples are among the terms read off the screens: the reading works.
    for t in [
        "z*", "x1", "S", "K_u", "a/R", "h0/d", "DN", "Voigt", "ẼgR", "B", "z*c",
    ] {
        assert!(
            seen.contains_key(t),
            "{t} not read off the screens: {seen:?}"
        );
    }
    for l in cempack::tui::lessons::shipped() {
        for (k, s) in l.steps.iter().enumerate() {
            for text in [&s.text, &s.question, &s.answer] {
                for t in terms(text, true) {
                    seen.entry(t)
                        .or_insert_with(|| format!("lesson {:?} step {}: {text}", l.title, k + 1));
                }
            }
        }
    }
    let missing: Vec<String> = seen
        .iter()
        .filter(|(t, _)| !covered(t, &known))
        .map(|(t, at)| format!("{t:?} ({at})"))
        .collect();
    assert!(
        missing.is_empty(),
        "{} terms without a glossary entry:\n{}",
        missing.len(),
        missing.join("\n")
    );
}

#[test]
fn the_term_reader_finds_symbols_and_skips_words() {
    assert_eq!(
        terms("K/K_u 10.9  G/G_u 12.5  (bonds) 5s 1e-8 [1smp]", false),
        ["K/K_u", "G/G_u", "Ns", "1smp"]
    );
    assert_eq!(terms("The Hertz contact, z* and DN", true), ["z*", "DN"]);
    let known = glossary_terms();
    assert!(covered("K/K_u", &known) && covered("B", &known));
    assert!(!covered("Q_zz", &known));
}
