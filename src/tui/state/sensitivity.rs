//! Local sensitivities of the moduli to each slider at the current point:
//! d ln K / d ln x and d ln G / d ln x, the elasticities (dimensionless) that say which
//! parameter matters most here. They are the central differences of
//! `cempack sweep --sensitivity` ([`crate::sweep::sensitivity`]): the same perturbed
//! scenarios x₀(1 ± h), the same formula, on the first sample at the scenario's own
//! tolerance (what `cempack solve` runs for one sample), so the two agree.
//!
//! The worker solves the points after the refinement levels and the curve, so they arrive
//! once the user stops moving; a move cancels them with the rest of the job. With slab
//! bonds the points use the table of the slab problem (a slab solve per point would take
//! seconds each); the picture says so.

use crate::bond::BondModelKind;
use crate::scenario::{Samples, Scenario};
use crate::sweep::sensitivity::{self as sens, Slope};
use crate::sweep::{self, Param};
use crate::tui::state::controls::Control;

/// Relative step h of the central differences, percent (x₀(1 ± h)).
pub const STEP_PCT: f64 = 5.0;

/// The sweep parameter a slider moves, if it is a continuous one (its catalogue entry's).
pub fn param_of(c: Control) -> Option<Param> {
    c.param()
}

/// One slider's two points and what became of them.
#[derive(Clone, Debug, PartialEq)]
pub struct Entry {
    pub control: Control,
    /// x₀(1 − h) and x₀(1 + h), in the parameter's unit ([`Param::unit`]).
    pub xs: [f64; 2],
    /// (K, G) in Pa at each point once solved.
    pub moduli: [Option<(f64, f64)>; 2],
    /// Why this slider has no slope (a base value of 0, a step outside the range, a
    /// failed solve).
    pub error: Option<String>,
    /// The slope of the previous scenario, shown dimmed until this one's arrives.
    pub stale: Option<Slope>,
}

/// What one entry shows.
#[derive(Clone, Debug, PartialEq)]
pub enum State {
    /// Both points solved.
    Done(Slope),
    /// Points still to come; the previous scenario's slope if there was one.
    Pending(Option<Slope>),
    /// No slope here, and why.
    Failed(String),
}

impl Entry {
    pub fn state(&self) -> State {
        if let Some(e) = &self.error {
            return State::Failed(e.clone());
        }
        match self.moduli {
            [Some(lo), Some(hi)] => match sens::slope(STEP_PCT, self.xs[0], self.xs[1], lo, hi) {
                Ok(s) => State::Done(s),
                Err(e) => State::Failed(e.to_string()),
            },
            _ => State::Pending(self.stale.clone()),
        }
    }
}

/// The sensitivities of one scenario, filled as the worker's points arrive.
#[derive(Clone, Debug, PartialEq)]
pub struct Sensitivity {
    /// Generation of the job solving the points.
    pub generation: u64,
    /// The scenario the slopes are of (first sample; slab bonds replaced by the table).
    pub key: Scenario,
    pub entries: Vec<Entry>,
    /// True when the scenario asks for slab bonds and the points use the table.
    pub table_for_slab: bool,
}

impl Sensitivity {
    /// The sensitivities of `s` for the sliders among `controls`, and the points to solve:
    /// (index, scenario) with index = 2 × entry + side (0 for x₀(1 − h), 1 for x₀(1 + h)).
    /// The previous sensitivities' slopes are carried as stale values.
    pub fn plan(
        s: &Scenario,
        controls: &[Control],
        generation: u64,
        previous: Option<&Sensitivity>,
    ) -> (Sensitivity, Vec<(usize, Scenario)>) {
        let table_for_slab = s.model == BondModelKind::Slab;
        let key = Scenario {
            samples: Samples::One(s.first_sample()),
            model: if table_for_slab {
                BondModelKind::Table
            } else {
                s.model
            },
            ..s.clone()
        };
        let mut entries = Vec::new();
        let mut points = Vec::new();
        for &c in controls {
            let Some(param) = param_of(c) else { continue };
            let stale = previous
                .and_then(|p| p.entries.iter().find(|e| e.control == c))
                .and_then(|e| match e.state() {
                    State::Done(s) => Some(s),
                    State::Pending(s) => s,
                    State::Failed(_) => None,
                });
            let mut entry = Entry {
                control: c,
                xs: [f64::NAN; 2],
                moduli: [None, None],
                error: None,
                stale,
            };
            match points_of(&key, param) {
                Ok((xs, scenarios)) => {
                    entry.xs = xs;
                    let i = entries.len();
                    points.extend(
                        scenarios
                            .into_iter()
                            .enumerate()
                            .map(|(side, sc)| (2 * i + side, sc)),
                    );
                }
                Err(e) => entry.error = Some(e.to_string()),
            }
            entries.push(entry);
        }
        let plan = Sensitivity {
            generation,
            key,
            entries,
            table_for_slab,
        };
        (plan, points)
    }

    /// Record point `index` (as in [`Sensitivity::plan`]): (K, G) in Pa, or why it failed.
    pub fn on_point(&mut self, index: usize, result: Result<(f64, f64), String>) {
        let Some(e) = self.entries.get_mut(index / 2) else {
            return;
        };
        match result {
            Ok(kg) => e.moduli[index % 2] = Some(kg),
            Err(m) => e.error = Some(m),
        }
    }

    /// The entry of slider `c`, if it is one of the sensitivities.
    pub fn entry(&self, c: Control) -> Option<&Entry> {
        self.entries.iter().find(|e| e.control == c)
    }

    /// (done or failed, all) entries.
    pub fn progress(&self) -> (usize, usize) {
        let done = self
            .entries
            .iter()
            .filter(|e| !matches!(e.state(), State::Pending(_)))
            .count();
        (done, self.entries.len())
    }
}

/// The two perturbed values of `param` around its value in `s` and their scenarios
/// (validated: a step that leaves the parameter's range is an error naming it).
fn points_of(s: &Scenario, param: Param) -> crate::Result<([f64; 2], Vec<Scenario>)> {
    let x0 = sens::base_value(param, s)?;
    let v = sens::values(x0, STEP_PCT)?;
    let xs = [v[0], v[1]];
    let jobs = sweep::jobs(s, param, &xs)?;
    Ok((xs, jobs.into_iter().map(|j| j.scenario).collect()))
}

/// A pinned scenario's solved slope of slider `c`, if it has one.
pub fn pinned_slope(s: Option<&Sensitivity>, c: Control) -> Option<Slope> {
    match s?.entry(c)?.state() {
        State::Done(s) => Some(s),
        _ => None,
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn a_slider_at_zero_has_no_slope_and_says_why() {
        let s = Scenario {
            c0: 0.0,
            ..Scenario::default()
        };
        let (plan, points) = Sensitivity::plan(&s, &Control::visible(&s), 1, None);
        let c0 = plan.entry(Control::C0).unwrap();
        match c0.state() {
            State::Failed(m) => assert!(m.contains("base value > 0"), "{m}"),
            other => panic!("{other:?}"),
        }
        // Every other slider has its two points.
        assert_eq!(points.len(), 2 * (plan.entries.len() - 1));
    }
}
