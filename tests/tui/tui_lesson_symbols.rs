//! The shipped lessons write the results panel's symbols: a step that names K₁/K₀ or
//! Kᴿ/K writes it as the row beside it does, not in a plain-text spelling of it.

use cempack::tui::state::quantities::ROWS;

/// A label's plain-text spelling: subscripts and superscripts as plain characters.
fn plain(label: &str) -> String {
    label
        .chars()
        .map(|c| match c {
            '₀' => '0',
            '₁' => '1',
            'ᵛ' => 'v',
            'ᴿ' => 'R',
            other => other,
        })
        .collect()
}

#[test]
fn shipped_lessons_write_the_symbols_the_results_panel_writes() {
    let spelled: Vec<(&str, String)> = ROWS
        .iter()
        .flat_map(|r| r.iter())
        .map(|q| (q.label, plain(q.label)))
        .filter(|(l, p)| l != p)
        .collect();
    assert!(spelled.iter().any(|(l, _)| *l == "G₁/G₀"), "{spelled:?}");
    for lesson in cempack::tui::lessons::shipped() {
        for (k, step) in lesson.steps.iter().enumerate() {
            for text in [&step.text, &step.question, &step.answer] {
                for (label, p) in &spelled {
                    assert!(
                        !text.contains(p.as_str()),
                        "{} step {}: writes {p} where the screen writes {label}: {text}",
                        lesson.title,
                        k + 1
                    );
                }
            }
        }
    }
}
