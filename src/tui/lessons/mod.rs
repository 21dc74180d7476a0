//! Lessons: shipped RON files (`lessons/`, embedded in the binary) that walk a student
//! through the paper's findings. A lesson is a sequence of steps; each step changes some
//! scenario fields over the scenario the lesson started from (the changes of steps
//! 1..=k accumulate, so going back is exact), says a short text, asks a question and
//! names what to look at (a picture, result rows). A step may carry claims, trends the
//! engine must show (rises, falls, a ratio range, one value below another); the tests
//! check every shipped claim on the engine.
//!
//! Here: the lesson files (the shipped ones, the user's folder, a file by path) and their
//! check; the lesson as data is `crate::tui::state::lesson`'s, the lesson mode is the
//! update's and the view's.
//!
//! ```ron
//! (
//!     title: "Bonds raise the coordination",
//!     cites: "section 3.2, Figs. 5 and 10",
//!     steps: [
//!         (
//!             change: (source: State(4), morphology: Bridging(alpha: 0.2, h0_d: 0.0)),
//!             text: "Only the contacts are bonded.",
//!             question: "What is z*?",
//!             answer: "Near 5.9: the contacts of state 4.",
//!             look: (picture: ZofH, rows: ["z_star"]),
//!         ),
//!     ],
//! )
//! ```

use crate::scenario::Scenario;
pub use crate::tui::state::lesson::{Change, Claim, Lesson, LessonStep, Look};
use crate::{Error, Result};

/// The shipped lessons, in the order the `L` key offers them: (file name, text).
pub const SHIPPED: &[(&str, &str)] = &[
    (
        "coordination.ron",
        include_str!("../../../lessons/coordination.ron"),
    ),
    (
        "angular-stiffness.ron",
        include_str!("../../../lessons/angular-stiffness.ron"),
    ),
    ("voigt.ron", include_str!("../../../lessons/voigt.ron")),
    (
        "fit-vs-bond-problem.ron",
        include_str!("../../../lessons/fit-vs-bond-problem.ron"),
    ),
    (
        "pressure-history.ron",
        include_str!("../../../lessons/pressure-history.ron"),
    ),
    (
        "sensitivity.ron",
        include_str!("../../../lessons/sensitivity.ron"),
    ),
    (
        "why-cement-stiffens.ron",
        include_str!("../../../lessons/why-cement-stiffens.ron"),
    ),
    (
        "dvorkin-nur.ron",
        include_str!("../../../lessons/dvorkin-nur.ron"),
    ),
    (
        "stiff-cement.ron",
        include_str!("../../../lessons/stiff-cement.ron"),
    ),
    (
        "bond-forces.ron",
        include_str!("../../../lessons/bond-forces.ron"),
    ),
];

/// Longest step text, question and answer, in characters: a step, the previous step's
/// answer and the values it refers to fit the lesson pane at 80×24 together.
pub const MAX_TEXT: usize = 125;
pub const MAX_QUESTION: usize = 66;
pub const MAX_ANSWER: usize = 72;

/// The lesson field a validation error's parameter comes from.
fn field_of(param: &str) -> &'static str {
    match param {
        "alpha" => "change.morphology.alpha",
        "h0" => "change.morphology.h0_d",
        "delta" => "change.morphology.delta",
        "c0" => "change.c0",
        "state" => "change.source",
        "cement-g" => "change.cement_shear_pa",
        "cement-nu" => "change.cement_poisson",
        _ => "change",
    }
}

/// Parse and check a lesson; `origin` names the source in errors (`origin:line:col` for
/// bad RON, `origin: step N, field F: …` for a value out of range, an unknown key, a
/// text too long). Steps are validated from the default scenario.
pub fn parse(text: &str, origin: &str) -> Result<Lesson> {
    let opts =
        ron::Options::default().with_default_extension(ron::extensions::Extensions::IMPLICIT_SOME);
    let l: Lesson = opts.from_str(text).map_err(|e| {
        Error::format(
            format!("{origin}:{}:{}", e.span.start.line, e.span.start.col),
            e.code,
        )
    })?;
    let bad = |k: usize, field: &str, why: String| {
        Error::format(
            origin,
            format!(
                "step {} (of {}), field {field}: {why}",
                k + 1,
                l.steps.len()
            ),
        )
    };
    if l.steps.is_empty() {
        return Err(Error::format(origin, "a lesson needs at least one step"));
    }
    let base = Scenario::default();
    for (k, st) in l.steps.iter().enumerate() {
        l.scenario_at(&base, k).validate().map_err(|e| {
            let field = match &e {
                Error::Param { name, .. } => field_of(name),
                _ => "change",
            };
            bad(k, field, e.to_string())
        })?;
        for (field, t, max) in [
            ("text", &st.text, MAX_TEXT),
            ("question", &st.question, MAX_QUESTION),
        ] {
            let n = t.chars().count();
            if t.trim().is_empty() || n > max {
                return Err(bad(k, field, format!("{n} characters: must be 1–{max}")));
            }
        }
        // The answer may be left out (a user's lesson), not be too long to show.
        let n = st.answer.chars().count();
        if n > MAX_ANSWER {
            return Err(bad(
                k,
                "answer",
                format!("{n} characters: must be at most {MAX_ANSWER}"),
            ));
        }
        let keys = st
            .look
            .rows
            .iter()
            .map(String::as_str)
            .chain(st.claims.iter().flat_map(Claim::keys));
        for key in keys {
            if crate::catalogue::entry(key).is_none() {
                return Err(bad(
                    k,
                    "look/claims",
                    format!("{key:?} is not a quantity of the catalogue"),
                ));
            }
        }
        // A bound that is not a number would make the claim fail (or hold) whatever the
        // engine computes.
        for c in &st.claims {
            if let Claim::Ratio(_, lo, hi) | Claim::Between(_, lo, hi) = c
                && !(lo.is_finite() && hi.is_finite() && lo <= hi)
            {
                return Err(bad(
                    k,
                    "claims",
                    format!("{c:?}: the bounds must be finite numbers, the first ≤ the second"),
                ));
            }
        }
        if k == 0 && st.claims.iter().any(Claim::needs_previous) {
            return Err(bad(
                k,
                "claims",
                "the first step has no previous step to compare with".into(),
            ));
        }
    }
    Ok(l)
}

/// Read and check a lesson file.
pub fn load(path: &std::path::Path) -> Result<Lesson> {
    let text = std::fs::read_to_string(path).map_err(|e| Error::io(path.display(), e))?;
    parse(&text, &path.display().to_string())
}

/// The user's lesson folder: `lessons/` beside the user's preset folder (for the default
/// `$XDG_DATA_HOME/cempack/presets`, `$XDG_DATA_HOME/cempack/lessons`).
pub fn user_dir(presets_dir: &std::path::Path) -> std::path::PathBuf {
    presets_dir
        .parent()
        .unwrap_or(std::path::Path::new(""))
        .join("lessons")
}

/// The lessons in `dir` (none when it does not exist): every `*.ron` file by name, each
/// checked as `cempack lesson check` does; a copy of a shipped lesson is left out. Returns
/// the lessons that pass, with their file names, and the one-line errors of the others.
pub fn user(dir: &std::path::Path) -> (Vec<(String, Lesson)>, Vec<String>) {
    let Ok(entries) = std::fs::read_dir(dir) else {
        return (Vec::new(), Vec::new());
    };
    let mut paths: Vec<_> = entries
        .flatten()
        .map(|e| e.path())
        .filter(|p| p.extension().is_some_and(|x| x == "ron") && p.is_file())
        .collect();
    paths.sort();
    let shipped = shipped();
    let (mut good, mut bad) = (Vec::new(), Vec::new());
    for p in paths {
        match load(&p) {
            Ok(l) if shipped.contains(&l) => {}
            Ok(l) => good.push((
                p.file_name()
                    .unwrap_or_default()
                    .to_string_lossy()
                    .into_owned(),
                l,
            )),
            Err(e) => bad.push(e.to_string()),
        }
    }
    (good, bad)
}

/// The shipped lessons, parsed (a shipped lesson that does not parse is a build defect the
/// tests catch; it is skipped here).
pub fn shipped() -> Vec<Lesson> {
    SHIPPED
        .iter()
        .filter_map(|(n, t)| parse(t, n).ok())
        .collect()
}
