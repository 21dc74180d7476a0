//! Lessons: shipped RON files (`lessons/`, embedded in the binary) that walk a student
//! through the paper's findings. A lesson is a sequence of steps; each step changes some
//! scenario fields over the scenario the lesson started from (the changes of steps
//! 1..=k accumulate, so going back is exact), says a short text, asks a question and
//! names what to look at (a picture, result rows). A step may carry claims, trends the
//! engine must show (rises, falls, a ratio range, one value below another); the tests
//! check every shipped claim on the engine.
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
//!             look: (picture: ZofH, rows: ["z_star"]),
//!         ),
//!     ],
//! )
//! ```

pub mod mode;

use crate::bond::BondModelKind;
use crate::network::Morphology;
use crate::scenario::{PackSource, Samples, Scenario};
use crate::{Error, Result};
use serde::{Deserialize, Serialize};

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
];

/// Longest step text and question, in characters: a step fits the lesson pane at 80×24.
pub const MAX_TEXT: usize = 190;
pub const MAX_QUESTION: usize = 100;

/// One lesson.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Lesson {
    /// Shown in the pane's title.
    pub title: String,
    /// Where the paper shows the finding (section, figure).
    pub cites: String,
    pub steps: Vec<LessonStep>,
}

/// One step of a lesson.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct LessonStep {
    /// Scenario fields set by this step (on top of the previous steps' changes).
    #[serde(default)]
    pub change: Change,
    /// What happens, in a sentence or two.
    pub text: String,
    /// A question for the student.
    pub question: String,
    /// Where to look.
    #[serde(default)]
    pub look: Look,
    /// Trends the engine must show at this step (checked by the tests).
    #[serde(default)]
    pub claims: Vec<Claim>,
}

/// Partial scenario: every field given replaces the scenario's.
#[derive(Clone, Debug, Default, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields, default)]
pub struct Change {
    pub source: Option<PackSource>,
    pub samples: Option<Samples>,
    pub morphology: Option<Morphology>,
    pub model: Option<BondModelKind>,
    /// Angular stiffness coefficient c0 (eq. 13), dimensionless.
    pub c0: Option<f64>,
    /// Cement shear modulus G_c, Pa.
    pub cement_shear_pa: Option<f64>,
    /// Cement Poisson ratio ν_c, dimensionless.
    pub cement_poisson: Option<f64>,
}

/// What to look at: a picture (shown when the step opens) and result rows, by their
/// catalogue id (the JSON key of `cempack solve --json`).
#[derive(Clone, Debug, Default, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields, default)]
pub struct Look {
    pub picture: Option<crate::tui::state::app::Picture>,
    pub rows: Vec<String>,
}

/// A trend at one step, by report key (`cempack solve --json`).
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub enum Claim {
    /// The value is larger than at the previous step.
    Rises(String),
    /// The value is smaller than at the previous step.
    Falls(String),
    /// value / previous step's value lies in [lo, hi].
    Ratio(String, f64, f64),
    /// At this step, the first value is below the second.
    Below(String, String),
}

impl Claim {
    /// The report keys the claim reads.
    pub fn keys(&self) -> Vec<&str> {
        match self {
            Claim::Rises(k) | Claim::Falls(k) | Claim::Ratio(k, _, _) => vec![k],
            Claim::Below(a, b) => vec![a, b],
        }
    }

    /// Whether the claim compares with the previous step.
    pub fn needs_previous(&self) -> bool {
        !matches!(self, Claim::Below(..))
    }

    /// Check the claim on values read by `get` (this step) and `prev` (the previous step):
    /// `None` if it holds, else why not.
    pub fn fails(
        &self,
        get: impl Fn(&str) -> Option<f64>,
        prev: impl Fn(&str) -> Option<f64>,
    ) -> Option<String> {
        let val = |f: &dyn Fn(&str) -> Option<f64>, k: &str| f(k).filter(|v| v.is_finite());
        let pair = |k: &str| Some((val(&get, k)?, val(&prev, k)?));
        let holds = match self {
            Claim::Rises(k) => pair(k).map(|(v, p)| v > p),
            Claim::Falls(k) => pair(k).map(|(v, p)| v < p),
            Claim::Ratio(k, lo, hi) => {
                pair(k).map(|(v, p)| p != 0.0 && (*lo..=*hi).contains(&(v / p)))
            }
            Claim::Below(a, b) => val(&get, a).zip(val(&get, b)).map(|(x, y)| x < y),
        };
        match holds {
            Some(true) => None,
            Some(false) => Some(format!("{self:?} does not hold")),
            None => Some(format!("{self:?}: a value is not available")),
        }
    }
}

impl Change {
    /// Apply the change to `s`.
    pub fn apply(&self, s: &mut Scenario) {
        if let Some(v) = &self.source {
            s.source = v.clone();
        }
        if let Some(v) = self.samples {
            s.samples = v;
        }
        if let Some(v) = self.morphology {
            s.morphology = v;
        }
        if let Some(v) = self.model {
            s.model = v;
        }
        if let Some(v) = self.c0 {
            s.c0 = v;
        }
        if let Some(v) = self.cement_shear_pa {
            s.materials.cement.shear_pa = v;
        }
        if let Some(v) = self.cement_poisson {
            s.materials.cement.poisson = v;
        }
    }
}

impl Lesson {
    /// The scenario of step `k` (0-based): `base` with the changes of steps 0..=k.
    pub fn scenario_at(&self, base: &Scenario, k: usize) -> Scenario {
        let mut s = base.clone();
        for st in self.steps.iter().take(k + 1) {
            st.change.apply(&mut s);
        }
        s
    }
}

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
