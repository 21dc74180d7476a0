//! The controls of the left panel. A slider moves one parameter of the catalogue
//! ([`crate::catalogue::PARAMETERS`]): its label, screen unit and scale, slider ends and
//! steps, and its typed access to the [`Scenario`] all come from that entry. Values are
//! read and written in the unit shown on screen (GPa for G_c, d for h0, R for a and Δ).

use crate::bond::BondModelKind;
use crate::catalogue::Param;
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

/// `x` to three significant digits: a log slider's grid point as it is shown and used
/// (10^(11/20) GPa is 3.55, not 3.548…), so that a step lands on a value the control
/// displays in full. A grid at up to 100 steps per decade stays strictly increasing.
fn sig3(x: f64) -> f64 {
    if x <= 0.0 || !x.is_finite() {
        return x;
    }
    let f = 10f64.powi(2 - x.log10().floor() as i32);
    (x * f).round() / f
}

/// How a slider moves (the catalogue's [`crate::catalogue::Slider`] of its parameter).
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

impl From<crate::catalogue::Slider> for Range {
    fn from(s: crate::catalogue::Slider) -> Range {
        Range {
            min: s.min,
            max: s.max,
            fine: s.fine,
            coarse: s.coarse,
            log: s.log,
        }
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
            sig3(10f64.powf((v.log10() * self.fine).round() / self.fine))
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
            sig3(10f64.powf(k / per))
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
    /// The slider controls, each with the catalogue parameter it moves (every parameter
    /// with a slider has one; a test checks).
    pub const SLIDERS: [(Control, Param); 6] = [
        (Control::Alpha, Param::Alpha),
        (Control::H0, Param::H0),
        (Control::Delta, Param::Delta),
        (Control::CementShear, Param::CementG),
        (Control::CementPoisson, Param::CementNu),
        (Control::C0, Param::C0),
    ];

    /// The catalogue parameter this slider moves (`None` for a choice).
    pub fn param(self) -> Option<Param> {
        Control::SLIDERS
            .iter()
            .find(|(c, _)| *c == self)
            .map(|(_, p)| *p)
    }

    /// The slider of parameter `p`, if it has one.
    pub fn of(p: Param) -> Option<Control> {
        Control::SLIDERS
            .iter()
            .find(|(_, q)| *q == p)
            .map(|(c, _)| *c)
    }

    /// Controls shown for `scenario`, in panel order: the choices of the source and the
    /// morphology, the sliders of the parameters that belong to its morphology (catalogue
    /// order), then the advanced choices.
    pub fn visible(scenario: &Scenario) -> Vec<Control> {
        let mut v = vec![Control::State, Control::Samples, Control::Morphology];
        v.extend(
            Param::ALL
                .into_iter()
                .filter(|p| p.fits(scenario.morphology))
                .filter_map(Control::of),
        );
        v.extend([Control::Grain, Control::Model]);
        v
    }

    /// Label in the panel.
    pub fn label(self) -> &'static str {
        if let Some(p) = self.param() {
            return p.def().screen.label;
        }
        match self {
            Control::State => "state",
            Control::Samples => "samples",
            Control::Morphology => "morph",
            Control::Grain => "grain",
            _ => "bond",
        }
    }

    /// The id of this control's entry in [`crate::catalogue`] (the explain pane).
    pub fn catalogue_id(self) -> &'static str {
        if let Some(p) = self.param() {
            return p.id();
        }
        match self {
            Control::State => "state",
            Control::Samples => "samples",
            Control::Morphology => "morphology",
            Control::Grain => "grain-e",
            _ => "model",
        }
    }

    /// The label without its unit (axis and tab titles).
    pub fn short_label(self) -> &'static str {
        match self {
            Control::CementShear => "G_c",
            other => other.label(),
        }
    }

    /// True for sliders that change the cement volume, hence the saturation S (the
    /// parameters of a morphology: α, h0, Δ).
    pub fn moves_saturation(self) -> bool {
        self.param()
            .is_some_and(|p| p.def().belongs != crate::catalogue::Belongs::Any)
    }

    /// True for controls in the advanced section.
    pub fn advanced(self) -> bool {
        matches!(self, Control::Grain | Control::Model)
    }

    /// The slider range, or `None` for a choice.
    pub fn range(self) -> Option<Range> {
        self.param().and_then(|p| p.def().slider).map(Range::from)
    }

    /// Current value of a slider, in its screen unit (`None` for choices or when the
    /// slider does not apply to the morphology).
    pub fn value(self, s: &Scenario) -> Option<f64> {
        let p = self.param()?;
        p.get(s).map(|v| v / p.def().screen.scale)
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
        match self.param() {
            Some(p) => p.set(s, v * p.def().screen.scale).is_ok(),
            None => false,
        }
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
                PackSource::Files(v) => format!("{} packs", v.len()),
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
            Control::H0 => self
                .value(s)
                .map(|v| faithful(v, format!("{v:.3}")))
                .unwrap_or_default(),
            Control::Delta | Control::CementShear => self
                .value(s)
                .map(|v| faithful(v, fmt_sig3(v)))
                .unwrap_or_default(),
            _ => self
                .value(s)
                .map(|v| faithful(v, format!("{v:.2}")))
                .unwrap_or_default(),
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
                // In order, no wrap past either end (8 is not next to the embedded pack).
                let i = states.iter().position(|x| *x == s.source).unwrap_or(0) as i64;
                let j = (i + i64::from(dir)).clamp(0, states.len() as i64 - 1) as usize;
                s.source = states[j].clone();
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
/// A control's value as shown: the slider's own format `usual` when it reads back as `v`,
/// else as few significant digits (3 to 6, exponent notation outside 1e-3–1e5) as show
/// the value typed, so that 0.4999 is not shown as 0.50 nor 1e-7 as 0.00, and a long
/// value never takes more than 10 columns.
pub fn faithful(v: f64, usual: String) -> String {
    let same = |t: &str| {
        t.parse::<f64>()
            .is_ok_and(|x| (x - v).abs() <= 1e-9 * v.abs().max(1e-300))
    };
    let a = v.abs();
    let plain = v == 0.0 || (1e-3..1e5).contains(&a);
    if plain && same(&usual) {
        return usual;
    }
    let digits = |n: usize| -> String {
        if plain {
            let e = a.log10().floor() as i32;
            let d = (n as i32 - 1 - e).max(0) as usize;
            format!("{v:.d$}")
        } else {
            format!("{v:.*e}", n - 1)
        }
    };
    (3..=6)
        .map(digits)
        .find(|t| same(t))
        .unwrap_or_else(|| digits(if plain { 6 } else { 5 }))
}

pub fn fmt_sig3(v: f64) -> String {
    crate::tui::format::sig(v)
}

/// Default cement for the "stiff" case (G_c = G_g of glass), used by the presets test.
pub fn stiff_cement() -> Cement {
    crate::material::Materials::stiff_cement().cement
}
