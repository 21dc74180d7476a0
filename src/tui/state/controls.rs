//! The controls of the left panel: what each one changes in the [`Scenario`], its range,
//! unit, scale and steps. Values are read and written in the unit shown on screen
//! (GPa for G_c, d for h0, R for a and Δ).

use crate::bond::BondModelKind;
use crate::material::{Cement, Grain};
use crate::network::Morphology;
use crate::scenario::{PackSource, Samples, Scenario};
use crate::tui::state::action::Step;

/// One control of the panel.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub enum Control {
    /// Initial state: the embedded pack, or the paper's states 1–8 (Tables 1, 2).
    State,
    /// One sample or all samples of the state.
    Samples,
    /// Bridging or coating (Fig. 1).
    Morphology,
    /// Bond radius α = a/R (bridging), dimensionless, 0.06–0.6.
    Alpha,
    /// Bonding range h0/d (bridging), dimensionless, 0–0.2.
    H0,
    /// Coating thickness Δ/R (coating), dimensionless, 1e-3–0.055 (log scale).
    Delta,
    /// Cement shear modulus G_c, GPa (log scale).
    CementShear,
    /// Cement Poisson ratio ν_c, dimensionless.
    CementPoisson,
    /// Angular stiffness coefficient c0 (eq. 13), dimensionless.
    C0,
    /// Grain material (advanced).
    Grain,
    /// Bond stiffness model: fit / table / slab (advanced).
    Model,
}

/// How a slider moves.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Range {
    pub min: f64,
    pub max: f64,
    /// Fine step (additive), or steps per decade for a log slider.
    pub fine: f64,
    /// Coarse step (additive), or steps per decade for a log slider.
    pub coarse: f64,
    pub log: bool,
}

const fn lin(min: f64, max: f64, fine: f64, coarse: f64) -> Range {
    Range {
        min,
        max,
        fine,
        coarse,
        log: false,
    }
}
const fn log(min: f64, max: f64, fine_per_decade: f64, coarse_per_decade: f64) -> Range {
    Range {
        min,
        max,
        fine: fine_per_decade,
        coarse: coarse_per_decade,
        log: true,
    }
}

impl Range {
    /// Position of `v` along the slider, 0–1 (clamped; NaN → 0).
    pub fn fraction(&self, v: f64) -> f64 {
        let f = if self.log {
            (v / self.min).ln() / (self.max / self.min).ln()
        } else {
            (v - self.min) / (self.max - self.min)
        };
        if f.is_nan() { 0.0 } else { f.clamp(0.0, 1.0) }
    }
    /// The value at fraction `f` (0–1) of the slider.
    pub fn at(&self, f: f64) -> f64 {
        if self.log {
            self.min * (self.max / self.min).powf(f)
        } else {
            self.min + f * (self.max - self.min)
        }
    }
    /// `v` rounded to the fine step grid (log sliders: to their steps per decade),
    /// clamped to the range.
    pub fn snap(&self, v: f64) -> f64 {
        let out = if self.log {
            10f64.powf((v.log10() * self.fine).round() / self.fine)
        } else {
            (v / self.fine).round() * self.fine
        };
        out.clamp(self.min, self.max)
    }
    /// `v` moved by `step`, clamped to the range; rounding keeps values on the step grid.
    pub fn step(&self, v: f64, step: Step) -> f64 {
        let (size, dir) = match step {
            Step::Min => return self.min,
            Step::Max => return self.max,
            Step::Fine(d) => (self.fine, d),
            Step::Coarse(d) => (self.coarse, d),
        };
        let out = if self.log {
            let per = size;
            let k = (v.log10() * per).round() + f64::from(dir);
            10f64.powf(k / per)
        } else {
            let k = (v / size).round() + f64::from(dir);
            k * size
        };
        out.clamp(self.min, self.max)
    }
}

/// Grain materials offered in the advanced section: the engine's named grains.
pub const GRAINS: &[(&str, Grain)] = &Grain::NAMED;

/// Name of the grain material of `g` (or "custom").
pub fn grain_name(g: &Grain) -> &'static str {
    g.name().unwrap_or("custom")
}

impl Control {
    /// Controls shown for `scenario`, in panel order (the morphology decides which
    /// geometric sliders appear).
    pub fn visible(scenario: &Scenario) -> Vec<Control> {
        let mut v = vec![Control::State, Control::Samples, Control::Morphology];
        match scenario.morphology {
            Morphology::Bridging { .. } => v.extend([Control::Alpha, Control::H0]),
            Morphology::Coating { .. } => v.push(Control::Delta),
        }
        v.extend([
            Control::CementShear,
            Control::CementPoisson,
            Control::C0,
            Control::Grain,
            Control::Model,
        ]);
        v
    }

    /// Label in the panel.
    pub fn label(self) -> &'static str {
        match self {
            Control::State => "state",
            Control::Samples => "samples",
            Control::Morphology => "morph",
            Control::Alpha => "a/R",
            Control::H0 => "h0/d",
            Control::Delta => "Δ/R",
            Control::CementShear => "G_c GPa",
            Control::CementPoisson => "ν_c",
            Control::C0 => "c0",
            Control::Grain => "grain",
            Control::Model => "bond",
        }
    }

    /// The id of this control's entry in [`crate::catalogue`] (the explain pane).
    pub fn catalogue_id(self) -> &'static str {
        match self {
            Control::State => "state",
            Control::Samples => "samples",
            Control::Morphology => "morphology",
            Control::Alpha => "alpha",
            Control::H0 => "h0",
            Control::Delta => "delta",
            Control::CementShear => "cement-g",
            Control::CementPoisson => "cement-nu",
            Control::C0 => "c0",
            Control::Grain => "grain-e",
            Control::Model => "model",
        }
    }

    /// The label without its unit (axis and tab titles).
    pub fn short_label(self) -> &'static str {
        match self {
            Control::CementShear => "G_c",
            other => other.label(),
        }
    }

    /// True for sliders that change the cement volume, hence the saturation S.
    pub fn moves_saturation(self) -> bool {
        matches!(self, Control::Alpha | Control::H0 | Control::Delta)
    }

    /// True for controls in the advanced section.
    pub fn advanced(self) -> bool {
        matches!(self, Control::Grain | Control::Model)
    }

    /// The slider range, or `None` for a choice.
    pub fn range(self) -> Option<Range> {
        Some(match self {
            Control::Alpha => lin(0.06, 0.6, 0.01, 0.05),
            Control::H0 => lin(0.0, 0.2, 0.001, 0.01),
            Control::Delta => log(1e-3, 0.055, 20.0, 4.0),
            Control::CementShear => log(0.1, 100.0, 20.0, 4.0),
            Control::CementPoisson => lin(0.0, 0.49, 0.01, 0.05),
            Control::C0 => lin(0.0, 2.0, 0.05, 0.25),
            _ => return None,
        })
    }

    /// Current value of a slider, in its screen unit (`None` for choices or when the
    /// slider does not apply to the morphology).
    pub fn value(self, s: &Scenario) -> Option<f64> {
        match (self, s.morphology) {
            (Control::Alpha, Morphology::Bridging { alpha, .. }) => Some(alpha),
            (Control::H0, Morphology::Bridging { h0_d, .. }) => Some(h0_d),
            (Control::Delta, Morphology::Coating { delta }) => Some(delta),
            (Control::CementShear, _) => Some(s.materials.cement.shear_pa / 1e9),
            (Control::CementPoisson, _) => Some(s.materials.cement.poisson),
            (Control::C0, _) => Some(s.c0),
            _ => None,
        }
    }

    /// Set a slider to `v` (screen unit, clamped to the range); false if not applicable.
    pub fn set(self, s: &mut Scenario, v: f64) -> bool {
        let Some(r) = self.range() else { return false };
        if !v.is_finite() {
            return false;
        }
        self.set_raw(s, v.clamp(r.min, r.max))
    }

    /// Set a slider to `v` (screen unit) without clamping to the slider's range: typed
    /// values, which [`Scenario::validate`] judges. False if not applicable.
    pub fn set_raw(self, s: &mut Scenario, v: f64) -> bool {
        match (self, &mut s.morphology) {
            (Control::Alpha, Morphology::Bridging { alpha, .. }) => *alpha = v,
            (Control::H0, Morphology::Bridging { h0_d, .. }) => *h0_d = v,
            (Control::Delta, Morphology::Coating { delta }) => *delta = v,
            (Control::CementShear, _) => s.materials.cement.shear_pa = v * 1e9,
            (Control::CementPoisson, _) => s.materials.cement.poisson = v,
            (Control::C0, _) => s.c0 = v,
            _ => return false,
        }
        true
    }

    /// Text of the value column.
    pub fn display(self, s: &Scenario) -> String {
        match self {
            Control::State => match &s.source {
                PackSource::Embedded => "embedded".into(),
                PackSource::State(n) => format!("state {n}"),
                PackSource::File(p) => p
                    .file_name()
                    .map(|f| f.to_string_lossy().into_owned())
                    .unwrap_or_else(|| "file".into()),
            },
            Control::Samples => match s.samples {
                Samples::One(i) => format!("sample {}", i + 1),
                Samples::All => "all".into(),
            },
            Control::Morphology => match s.morphology {
                Morphology::Bridging { .. } => "bridging".into(),
                Morphology::Coating { .. } => "coating".into(),
            },
            Control::Grain => grain_name(&s.materials.grain).into(),
            Control::Model => s.model.name().into(),
            Control::H0 => self.value(s).map(|v| format!("{v:.3}")).unwrap_or_default(),
            Control::Delta | Control::CementShear => {
                self.value(s).map(fmt_sig3).unwrap_or_default()
            }
            _ => self.value(s).map(|v| format!("{v:.2}")).unwrap_or_default(),
        }
    }

    /// Cycle a choice control by `dir` (±1). `states` lists the sources offered by the
    /// state control, in order; `samples` the sample indices of the current source.
    /// Returns true if the scenario changed.
    pub fn cycle(
        self,
        s: &mut Scenario,
        dir: i8,
        states: &[PackSource],
        samples: &[usize],
    ) -> bool {
        let before = s.clone();
        match self {
            Control::State => {
                if states.is_empty() {
                    return false;
                }
                let i = states.iter().position(|x| *x == s.source).unwrap_or(0);
                s.source = states[wrap(i, dir, states.len())].clone();
            }
            Control::Samples => {
                // sample 1 … sample n, then all, in order (no wrap past either end).
                let mut order: Vec<Samples> = samples.iter().map(|&i| Samples::One(i)).collect();
                if samples.len() > 1 {
                    order.push(Samples::All);
                }
                let i = order.iter().position(|x| *x == s.samples).unwrap_or(0) as i64;
                let j = (i + i64::from(dir)).clamp(0, order.len() as i64 - 1) as usize;
                s.samples = order[j];
            }
            Control::Morphology => toggle_morphology(s, None),
            Control::Grain => {
                let i = GRAINS
                    .iter()
                    .position(|(_, g)| *g == s.materials.grain)
                    .unwrap_or(0);
                s.materials.grain = GRAINS[wrap(i, dir, GRAINS.len())].1;
            }
            Control::Model => {
                let all = [
                    BondModelKind::Fit,
                    BondModelKind::Table,
                    BondModelKind::Slab,
                ];
                let i = all.iter().position(|m| *m == s.model).unwrap_or(0);
                s.model = all[wrap(i, dir, all.len())];
            }
            _ => return false,
        }
        *s != before
    }
}

fn wrap(i: usize, dir: i8, n: usize) -> usize {
    (i as i64 + i64::from(dir)).rem_euclid(n as i64) as usize
}

/// Switch bridging ↔ coating, restoring `remembered` parameters of the other morphology
/// when given (defaults α = 0.2, h0 = 0.01 d; Δ = 0.01 R).
pub fn toggle_morphology(s: &mut Scenario, remembered: Option<Morphology>) {
    s.morphology = match (s.morphology, remembered) {
        (Morphology::Bridging { .. }, Some(m @ Morphology::Coating { .. })) => m,
        (Morphology::Coating { .. }, Some(m @ Morphology::Bridging { .. })) => m,
        (Morphology::Bridging { .. }, _) => Morphology::Coating { delta: 0.01 },
        (Morphology::Coating { .. }, _) => Morphology::Bridging {
            alpha: 0.2,
            h0_d: 0.01,
        },
    };
}

/// Three significant digits (the results' format, [`crate::tui::format::sig`]).
pub fn fmt_sig3(v: f64) -> String {
    crate::tui::format::sig(v)
}

/// Default cement for the "stiff" case (G_c = G_g of glass), used by the presets test.
pub fn stiff_cement() -> Cement {
    crate::material::Materials::stiff_cement().cement
}
