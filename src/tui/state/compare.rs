//! Pin and compare: `p` keeps the current scenario's results (its curve and its
//! sensitivities), up to [`MAX_PINS`] scenarios side by side, `P` forgets them. The
//! results panel then shows each value beside the first pin's (the baseline) and their
//! difference Δ %, the pictures overlay every pin's curves (each with its mark, named in
//! a legend by what differs from the current scenario), and the title says what differs
//! from the baseline ("state 4 vs state 1", "slab vs fit", "a/R 0.35 vs 0.20").
//!
//! Both sides of a Δ come from one generation each: the current value from one outcome
//! (as every number on screen), the baseline's from the outcomes of the pinned generation
//! only, at the same level when the baseline has it.

use crate::scenario::Report;
use crate::scenario::Scenario;
use crate::tui::state::app::{App, Curve};
use crate::tui::state::controls::Control;
use crate::tui::state::quantities::Quantity;
use crate::tui::state::quantities::Val;
use crate::tui::state::sensitivity::Sensitivity;
use crate::tui::worker::Reply;
use crate::tui::worker::compute::{ForcePictures, Level, Outcome, Pictures, Slice};

/// The pinned scenario and what was computed for it.
#[derive(Clone, Debug)]
pub struct Baseline {
    pub scenario: Scenario,
    /// The generation whose results these are; later results of it are taken too.
    pub generation: u64,
    /// Outcome per level (of `generation` only).
    pub results: [Option<Box<Outcome>>; 3],
    /// The curve as it was (points still arriving for it are added).
    pub curve: Option<Curve>,
    /// The sliders' sensitivities of the pinned generation (points still arriving for it
    /// are added).
    pub sensitivity: Option<Sensitivity>,
    /// The bond forces of the pinned generation, when they were asked for it (the forces
    /// picture shown while it was current); of the load they were asked for.
    pub forces: Option<Box<ForcePictures>>,
}

impl Baseline {
    /// The baseline of `app`'s current scenario: the current generation's results only
    /// (a stale result belongs to another scenario).
    pub fn of(app: &App) -> Baseline {
        let mut results: [Option<Box<Outcome>>; 3] = [None, None, None];
        for (i, r) in app.results.levels.iter().enumerate() {
            if let Some((g, o)) = r
                && *g == app.results.generation
            {
                results[i] = Some(o.clone());
            }
        }
        Baseline {
            scenario: app.edit.scenario.clone(),
            generation: app.results.generation,
            results,
            curve: app.results.curve.clone(),
            sensitivity: app
                .results
                .sensitivity
                .clone()
                .filter(|s| s.generation == app.results.generation),
            forces: app
                .results
                .forces
                .as_ref()
                .filter(|f| f.generation == app.results.generation)
                .and_then(|f| f.outcome.clone()?.ok()),
        }
    }

    /// Take a worker reply that belongs to the pinned generation, or a curve point of the
    /// same curve (`current` is the app's curve, which the point belongs to).
    pub fn on_reply(&mut self, generation: u64, reply: &Reply, current: Option<&Curve>) {
        match reply {
            Reply::Level(l, out) if generation == self.generation => {
                self.results[*l as usize] = Some(out.clone());
            }
            Reply::Forces(Ok(fp)) if generation == self.generation => {
                self.forces = Some(fp.clone());
            }
            Reply::SensitivityPoint(i, r) if generation == self.generation => {
                if let Some(s) = &mut self.sensitivity {
                    s.on_point(*i, r.clone());
                }
            }
            Reply::CurvePoint(i, out) => {
                if let (Some(b), Some(c)) = (&mut self.curve, current)
                    && c.generation == generation
                    && b.control == c.control
                    && b.key == c.key
                    && *i < b.points.len()
                {
                    b.points[*i] = Some(out.report.values.clone());
                }
            }
            _ => {}
        }
    }

    /// The baseline's report at `level` if it has one, else its best level's that holds
    /// what `want` needs.
    pub fn report(&self, level: Level, want: impl Fn(&Report) -> bool) -> Option<&Report> {
        let at = self.results[level as usize]
            .as_ref()
            .map(|o| &o.report)
            .filter(|r| want(r));
        at.or_else(|| {
            self.results
                .iter()
                .rev()
                .flatten()
                .map(|o| &o.report)
                .find(|r| want(r))
        })
    }

    /// The first of the baseline's outcomes that holds a picture.
    pub fn picture<T>(&self, f: impl Fn(&Pictures) -> Option<&T>) -> Option<&T> {
        self.results.iter().flatten().find_map(|o| f(&o.pictures))
    }

    /// The baseline's value of cell `q` (printed unit), preferring `level`.
    pub fn value(&self, q: &Quantity, level: Level) -> Option<Val> {
        self.report(level, |r| q.present(r)).and_then(|r| q.of(r))
    }
}

/// How many scenarios can be pinned at once (Fig. 11 puts several states on one plot).
pub const MAX_PINS: usize = 3;

/// The mark of each pin, in pinning order: its points in the pictures and its name in
/// the legend (glyphs, not colour alone).
pub const PIN_MARKS: [&str; MAX_PINS] = ["∘", "×", "+"];

/// `p`: pin the current scenario beside the others; refused (with the way out) when
/// [`MAX_PINS`] are pinned already.
pub fn pin(app: &mut App) {
    let n = app.results.pins.len();
    if n >= MAX_PINS {
        app.say(
            format!("{MAX_PINS} scenarios are pinned already: P clears them"),
            true,
        );
        return;
    }
    app.results.pins.push(Baseline::of(app));
    let text = if n == 0 {
        "pinned: P clears it".to_string()
    } else {
        format!(
            "pinned {} ({} of {MAX_PINS}): P clears the pins",
            PIN_MARKS[n],
            n + 1
        )
    };
    app.say(text, false);
}

/// `P`: forget every pin.
pub fn unpin(app: &mut App) {
    if !app.results.pins.is_empty() {
        app.results.pins.clear();
        app.say("baseline cleared".into(), false);
    }
}

/// The pinned scenario `base` named by its values where it differs from the current one
/// `cur` ("state 4, a/R 0.35, slab"); "same scenario", or "other settings" when only a
/// setting without a control differs.
pub fn pin_name(cur: &Scenario, base: &Scenario) -> String {
    if cur == base {
        return "same scenario".into();
    }
    let parts = differing(cur, base)
        .into_iter()
        .map(|(c, _, b)| named(c, &b))
        .collect::<Vec<_>>();
    if parts.is_empty() {
        "other settings".into()
    } else {
        parts.join(", ")
    }
}

/// The controls in which `cur` and `base` differ, with the value of each (screen text);
/// a morphology's own sliders are left out when the morphology itself differs.
fn differing(cur: &Scenario, base: &Scenario) -> Vec<(Control, String, String)> {
    Control::visible(cur)
        .into_iter()
        .filter(|&c| differs_in(cur, base, c))
        .map(|c| (c, c.display(cur), c.display(base)))
        .collect()
}

/// True when `base` differs from `cur` in control `c` as a pin's name counts it: a
/// morphology's own sliders (a/R, h0/d, Δ/R) do not count when the morphology itself
/// differs (the other morphology has no value there).
pub fn differs_in(cur: &Scenario, base: &Scenario, c: Control) -> bool {
    let morph_differs = Control::Morphology.display(cur) != Control::Morphology.display(base);
    !(morph_differs && matches!(c, Control::Alpha | Control::H0 | Control::Delta))
        && c.display(cur) != c.display(base)
}

/// True for the controls whose values name themselves ("state 4", "all", "coating",
/// "slab"): no label before them.
fn self_named(c: Control) -> bool {
    matches!(
        c,
        Control::State | Control::Samples | Control::Morphology | Control::Model | Control::Grain
    )
}

/// The value `v` of control `c` as a name: "state 4", "a/R 0.35".
fn named(c: Control, v: &str) -> String {
    if self_named(c) {
        v.to_string()
    } else {
        format!("{} {v}", c.short_label())
    }
}

/// Δ % of `cur` against `base`, signed (`+5.3%`, `−12%`); "Δ –" without a finite one.
pub fn delta(cur: f64, base: f64) -> String {
    if base == 0.0 || !cur.is_finite() || !base.is_finite() {
        return if cur == base {
            "+0%".into()
        } else {
            "Δ –".into()
        };
    }
    let d = 100.0 * (cur - base) / base.abs();
    let text = if d.abs() >= 99.95 {
        format!("{:.0}%", d.abs())
    } else {
        format!("{:.1}%", d.abs())
    };
    let sign = if text.trim_end_matches('%').parse::<f64>() == Ok(0.0) {
        "±"
    } else if d < 0.0 {
        "−"
    } else {
        "+"
    };
    format!("{sign}{text}")
}

/// [`delta`] to two digits where it has more (`+30%` for +30.4 %, `+5.3%` stays, `±0%`
/// for no change): the narrow results rows.
pub fn delta_short(cur: f64, base: f64) -> String {
    let d = delta(cur, base);
    let digits: String = d
        .chars()
        .filter(|c| c.is_ascii_digit() || *c == '.')
        .collect();
    match digits.parse::<f64>() {
        Ok(0.0) => "±0%".into(),
        Ok(x) if x >= 9.95 && d.contains('.') => {
            let sign: String = d.chars().take(1).collect();
            format!("{sign}{x:.0}%")
        }
        _ => d,
    }
}

/// What differs between the current scenario `cur` and the baseline `base`, control by
/// control ("state 4 vs state 1, a/R 0.35 vs 0.20"); "same scenario" when nothing does.
pub fn differences(cur: &Scenario, base: &Scenario) -> String {
    if cur == base {
        return "same scenario".into();
    }
    let parts: Vec<String> = differing(cur, base)
        .into_iter()
        .map(|(c, a, b)| {
            if self_named(c) {
                format!("{a} vs {b}")
            } else {
                format!("{} {a} vs {b}", c.short_label())
            }
        })
        .collect();
    if parts.is_empty() {
        "other settings differ".into()
    } else {
        parts.join(", ")
    }
}

/// The glyph of the pinned baseline's bonds when it is the only pin.
pub const PINNED_BOND: &str = "·";

/// Each pin's slice, by pin index, with the glyph its bonds are drawn with.
pub fn pinned_slices(app: &App) -> Vec<(usize, &'static str, &Slice)> {
    let pins = &app.results.pins;
    pins.iter()
        .enumerate()
        .filter_map(|(i, b)| {
            let glyph = if pins.len() == 1 {
                PINNED_BOND
            } else {
                PIN_MARKS[i]
            };
            Some((i, glyph, b.picture(|p| p.slice.as_ref())?))
        })
        .collect()
}

/// The bonds of `pinned` that `now` does not have.
pub fn differing_bonds(now: &Slice, pinned: &Slice) -> Vec<[f64; 4]> {
    pinned
        .bonds
        .iter()
        .filter(|b| !now.bonds.contains(b))
        .copied()
        .collect()
}

#[cfg(test)]
mod tests {
    #[test]
    fn the_short_delta_keeps_two_digits() {
        assert_eq!(delta_short(1.304, 1.0), "+30%");
        assert_eq!(delta_short(1.053, 1.0), "+5.3%");
        assert_eq!(delta_short(0.769, 1.0), "−23%");
        assert_eq!(delta_short(1.0, 1.0), "±0%");
        assert_eq!(delta_short(3.0, 1.0), "+200%");
    }

    use super::*;

    #[test]
    fn deltas_are_signed_percentages() {
        assert_eq!(delta(105.0, 100.0), "+5.0%");
        assert_eq!(delta(88.0, 100.0), "−12.0%");
        assert_eq!(delta(300.0, 100.0), "+200%");
        assert_eq!(delta(100.0, 100.0), "±0.0%");
        assert_eq!(delta(1.0, 0.0), "Δ –");
    }

    #[test]
    fn differences_name_the_changed_controls() {
        let base = Scenario::default();
        let mut cur = base.clone();
        assert_eq!(differences(&cur, &base), "same scenario");
        cur.source = crate::scenario::PackSource::State(4);
        cur.model = crate::bond::BondModelKind::Slab;
        let d = differences(&cur, &base);
        assert!(
            d.contains("state 4 vs embedded") && d.contains("slab vs fit"),
            "{d}"
        );
        cur.tol = base.tol * 0.5;
        cur.source = base.source.clone();
        cur.model = base.model;
        assert_eq!(differences(&cur, &base), "other settings differ");
    }
}
