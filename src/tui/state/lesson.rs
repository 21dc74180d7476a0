//! A lesson as data: its steps, what each changes in the scenario, what to look at and
//! the trends it claims (the file format of `lessons/`, read and checked by
//! `crate::tui::lessons`), and where the student is in the lesson mode.

use crate::bond::BondModelKind;
use crate::network::Morphology;
use crate::scenario::{PackSource, Samples, Scenario};
use crate::tui::state::app::Picture;
use serde::{Deserialize, Serialize};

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
    /// The answer to the question, shown on the next step (on the last step, when the
    /// student asks for the next one).
    #[serde(default)]
    pub answer: String,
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
    pub picture: Option<Picture>,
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
    /// At this step, the value lies in [lo, hi].
    Between(String, f64, f64),
    /// At this step, a statistic of the bond forces (a field of the report's
    /// `bond_forces`, under the load the forces picture shows) is smaller for the cemented
    /// bonds than for the uncemented contacts of the same pack; read as `key` and
    /// `uncemented.key`.
    BelowUncemented(String),
}

impl Claim {
    /// The report keys the claim reads.
    pub fn keys(&self) -> Vec<&str> {
        match self {
            Claim::Rises(k)
            | Claim::Falls(k)
            | Claim::Ratio(k, _, _)
            | Claim::Between(k, _, _)
            | Claim::BelowUncemented(k) => {
                vec![k]
            }
            Claim::Below(a, b) => vec![a, b],
        }
    }

    /// Whether the claim compares with the previous step.
    pub fn needs_previous(&self) -> bool {
        !matches!(
            self,
            Claim::Below(..) | Claim::Between(..) | Claim::BelowUncemented(_)
        )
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
            Claim::Between(k, lo, hi) => val(&get, k).map(|v| (*lo..=*hi).contains(&v)),
            Claim::BelowUncemented(k) => val(&get, k)
                .zip(val(&get, &format!("uncemented.{k}")))
                .map(|(x, y)| x < y),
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

/// Where the student is: the lessons offered (with where each comes from: "" shipped,
/// "user" from the user's lesson folder, "file" opened by path), the one selected (one
/// past the last: the "open a file…" entry), the step (`None` while choosing), the scenario
/// the lesson started from, and the path being typed (text, selected) when asking for one.
#[derive(Clone, Debug, PartialEq)]
pub struct LessonState {
    pub lessons: Vec<Lesson>,
    pub origins: Vec<&'static str>,
    pub cursor: usize,
    pub step: Option<usize>,
    pub base: Scenario,
    pub prompt: Option<(String, bool)>,
    /// The values seen at each step (catalogue id → value in the results panel's unit,
    /// the latest the worker delivered there): the "then" of the next step's then → now.
    pub seen: Vec<std::collections::BTreeMap<String, f64>>,
    /// The last step's answer is shown (the student asked for a next step).
    pub answered: bool,
    /// Leaving the lesson: asking whether to restore the scenario it started from.
    pub leaving: bool,
}

impl LessonState {
    /// The selected lesson (the last one while "open a file…" is selected).
    pub fn lesson(&self) -> &Lesson {
        &self.lessons[self.cursor.min(self.lessons.len() - 1)]
    }

    /// True when the cursor is on the "open a file…" entry.
    pub fn on_file_entry(&self) -> bool {
        self.cursor >= self.lessons.len()
    }

    /// A fresh lesson list over `base` (the scenario the lesson starts from).
    pub fn new(lessons: Vec<Lesson>, base: Scenario) -> LessonState {
        LessonState {
            origins: vec![""; lessons.len()],
            lessons,
            cursor: 0,
            step: None,
            base,
            prompt: None,
            seen: Vec::new(),
            answered: false,
            leaving: false,
        }
    }

    /// The value of `id` seen at step `k`, if it was delivered there.
    pub fn seen_at(&self, k: usize, id: &str) -> Option<f64> {
        self.seen.get(k).and_then(|m| m.get(id)).copied()
    }

    pub fn add(&mut self, lesson: Lesson, origin: &'static str) {
        self.lessons.push(lesson);
        self.origins.push(origin);
    }
}

/// The results cell (row, column) of catalogue id `id`, if the panel shows it.
pub fn cell_of(id: &str) -> Option<(usize, usize)> {
    use crate::tui::state::quantities::ROWS;
    ROWS.iter()
        .enumerate()
        .find_map(|(r, row)| row.iter().position(|q| q.id == id).map(|c| (r, c)))
}
