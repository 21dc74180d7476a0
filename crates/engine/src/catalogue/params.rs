//! The scenario parameters: one [`Parameter`] each, the only place a parameter is declared.
//!
//! An entry carries what every client needs: the text of the catalogue (symbol, unit,
//! definition, reference), the valid range ([`super::check`], the one validator) and the
//! paper's range, the typed access to [`Scenario`] (get, set), the morphology it belongs
//! to, its flag (`--{id}`) and preset field path, its older sweep names, and how the
//! terminal application shows it (label, screen scale, slider ends and steps). The CLI
//! flags, `preset` field paths, `sweep --param` names, the sensitivity list and the
//! application's sliders are read from here. Adding a parameter is one entry here (with
//! its [`Param`] name) plus the `Scenario` field it sets.

use super::{Entry, MAX_DELTA_R, MAX_H0_D, N_STATES, Range};
use crate::error::{Error, Result};
use crate::network::Morphology;
use crate::scenario::{PackSource, Scenario};

/// The name of a scenario parameter; everything about it is its [`Parameter`] entry
/// ([`Param::def`]). Serialised as its id (`"alpha"`), read from the id or an alias.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash, PartialOrd, Ord)]
pub enum Param {
    Alpha,
    H0,
    Delta,
    CementG,
    CementNu,
    C0,
    GrainE,
    GrainNu,
    GrainDensity,
    CementDensity,
    Tol,
    State,
}

/// Which cementation a parameter belongs to.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Belongs {
    /// Every scenario has it.
    Any,
    /// Bridging only (α, h0).
    Bridging,
    /// Coating only (Δ).
    Coating,
}

/// Which commands take a parameter's flag `--{id}`.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Flag {
    /// The scenario flags: `solve`, `network`, `sweep` and the application launcher.
    Scenario,
    /// What to compute: `solve` and `sweep` (not `network`, not the launcher).
    Compute,
    /// The pack source flags (`--state`, declared beside `--pack`, which it excludes).
    Source,
}

/// How the terminal application shows a parameter: its label, the unit on screen and the
/// scale (screen value = value / scale, e.g. G_c in GPa: scale 1e9).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Screen {
    pub label: &'static str,
    pub unit: &'static str,
    pub scale: f64,
}

/// A slider of the application, in screen units: its ends, and its fine and coarse steps
/// (additive, or steps per decade when `log`).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Slider {
    pub min: f64,
    pub max: f64,
    pub fine: f64,
    pub coarse: f64,
    pub log: bool,
}

/// One scenario parameter.
#[derive(Clone, Copy, Debug)]
pub struct Parameter {
    pub param: Param,
    /// The catalogue text, unit and valid range (`entry.id` is the flag and sweep name).
    pub entry: Entry,
    /// The range the paper explores, in `entry.unit` (both ends equal for a single value).
    pub paper: Option<(f64, f64)>,
    pub belongs: Belongs,
    pub flag: Flag,
    /// The field path in a preset's `scenario` (RON keys, outermost first).
    pub preset: &'static [&'static str],
    /// Older `sweep --param` names, still accepted.
    pub aliases: &'static [&'static str],
    /// Whole numbers only (the state).
    pub integer: bool,
    pub screen: Screen,
    /// The application's slider, if the parameter has one (and then it is in the
    /// sensitivity list); `None`: no control, or a choice control.
    pub slider: Option<Slider>,
    /// The value in `s`, `None` when `s` does not have the parameter (α of a coating, the
    /// state of a pack file).
    get: fn(&Scenario) -> Option<f64>,
    /// Set the value in `s`, whose morphology the caller has checked.
    put: fn(&mut Scenario, f64),
}

const fn range(min: f64, max: f64, min_inclusive: bool, max_inclusive: bool) -> Option<Range> {
    Some(Range {
        min,
        max,
        min_inclusive,
        max_inclusive,
    })
}

const INF: f64 = f64::INFINITY;

const fn lin(min: f64, max: f64, fine: f64, coarse: f64) -> Option<Slider> {
    Some(Slider {
        min,
        max,
        fine,
        coarse,
        log: false,
    })
}

const fn log(min: f64, max: f64, fine_per_decade: f64, coarse_per_decade: f64) -> Option<Slider> {
    Some(Slider {
        min,
        max,
        fine: fine_per_decade,
        coarse: coarse_per_decade,
        log: true,
    })
}

const fn screen(label: &'static str, unit: &'static str, scale: f64) -> Screen {
    Screen { label, unit, scale }
}

/// A catalogue [`Entry`] of a parameter (its range given).
#[allow(clippy::too_many_arguments)]
const fn text(
    id: &'static str,
    symbol: &'static str,
    unit: &'static str,
    definition: &'static str,
    formula: &'static str,
    reference: &'static str,
    validity: &'static str,
    range: Option<Range>,
) -> Entry {
    Entry {
        id,
        symbol,
        unit,
        definition,
        formula,
        reference,
        validity,
        range,
    }
}

fn bridging(s: &Scenario) -> Option<(f64, f64)> {
    match s.morphology {
        Morphology::Bridging { alpha, h0_d } => Some((alpha, h0_d)),
        Morphology::Coating { .. } => None,
    }
}

/// The parameters, in the order of the application's panel and of `docs/quantities.md`;
/// `PARAMETERS[p as usize].param == p` (tested).
pub static PARAMETERS: &[Parameter] = &[
    Parameter {
        param: Param::Alpha,
        entry: text(
            "alpha",
            "α",
            "1",
            "bond radius over grain radius, a/R (bridging)",
            "α = a/R",
            "section 2.1, Fig. 1",
            "",
            range(0.0, 1.0, false, true),
        ),
        paper: Some((0.06, 0.6)),
        belongs: Belongs::Bridging,
        flag: Flag::Scenario,
        preset: &["morphology", "Bridging", "alpha"],
        aliases: &["a"],
        integer: false,
        screen: screen("a/R", "1", 1.0),
        slider: lin(0.06, 0.6, 0.01, 0.05),
        get: |s| bridging(s).map(|b| b.0),
        put: |s, v| {
            if let Morphology::Bridging { alpha, .. } = &mut s.morphology {
                *alpha = v;
            }
        },
    },
    Parameter {
        param: Param::H0,
        entry: text(
            "h0",
            "h₀",
            "d",
            "bonding range of bridging cementation: pairs with gap h < h0 are bonded",
            "bond if h < h0",
            "section 2.1, Fig. 5",
            "the paper states no largest h0 (its Fig. 10 remark concerns h0 > 0.1 d); the neighbour list holds gaps up to 0.2 d",
            range(0.0, MAX_H0_D, true, true),
        ),
        paper: None,
        belongs: Belongs::Bridging,
        flag: Flag::Scenario,
        preset: &["morphology", "Bridging", "h0_d"],
        aliases: &[],
        integer: false,
        screen: screen("h0/d", "d", 1.0),
        slider: lin(0.0, 0.2, 0.001, 0.01),
        get: |s| bridging(s).map(|b| b.1),
        put: |s, v| {
            if let Morphology::Bridging { h0_d, .. } = &mut s.morphology {
                *h0_d = v;
            }
        },
    },
    Parameter {
        param: Param::Delta,
        entry: text(
            "delta",
            "Δ",
            "R",
            "cement coating thickness on every grain",
            "bond if h < 2Δ; radius from eqs. 14, 15",
            "section 2.1, eqs. 14–15",
            "",
            range(0.0, MAX_DELTA_R, false, true),
        ),
        paper: Some((0.001, 0.055)),
        belongs: Belongs::Coating,
        flag: Flag::Scenario,
        preset: &["morphology", "Coating", "delta"],
        aliases: &[],
        integer: false,
        screen: screen("Δ/R", "R", 1.0),
        slider: log(1e-3, 0.055, 20.0, 4.0),
        get: |s| match s.morphology {
            Morphology::Coating { delta } => Some(delta),
            Morphology::Bridging { .. } => None,
        },
        put: |s, v| {
            if let Morphology::Coating { delta } = &mut s.morphology {
                *delta = v;
            }
        },
    },
    Parameter {
        param: Param::CementG,
        entry: text(
            "cement-g",
            "G_c",
            "Pa",
            "shear modulus of the cement",
            "",
            "section 3.3 (hydrate: 3.55 GPa)",
            "",
            range(0.0, INF, false, false),
        ),
        paper: Some((3.55e9, 26.9e9)),
        belongs: Belongs::Any,
        flag: Flag::Scenario,
        preset: &["materials", "cement", "shear_pa"],
        aliases: &["gc"],
        integer: false,
        screen: screen("G_c GPa", "GPa", 1e9),
        slider: log(0.1, 100.0, 20.0, 4.0),
        get: |s| Some(s.materials.cement.shear_pa),
        put: |s, v| s.materials.cement.shear_pa = v,
    },
    Parameter {
        param: Param::CementNu,
        entry: text(
            "cement-nu",
            "ν_c",
            "1",
            "Poisson ratio of the cement",
            "",
            "section 3.3 (hydrate: 0.3)",
            "",
            range(-1.0, 0.5, false, false),
        ),
        paper: Some((0.125, 0.3)),
        belongs: Belongs::Any,
        flag: Flag::Scenario,
        preset: &["materials", "cement", "poisson"],
        aliases: &["nuc"],
        integer: false,
        screen: screen("ν_c", "1", 1.0),
        slider: lin(0.0, 0.49, 0.01, 0.05),
        get: |s| Some(s.materials.cement.poisson),
        put: |s, v| s.materials.cement.poisson = v,
    },
    Parameter {
        param: Param::C0,
        entry: text(
            "c0",
            "c₀",
            "1",
            "angular stiffness coefficient",
            "k_r = c0 a² k_n, k_p = c0 a² k_t",
            "eq. 13",
            "paper default 1",
            range(0.0, INF, true, false),
        ),
        paper: Some((0.0, 1.0)),
        belongs: Belongs::Any,
        flag: Flag::Scenario,
        preset: &["c0"],
        aliases: &[],
        integer: false,
        screen: screen("c0", "1", 1.0),
        slider: lin(0.0, 2.0, 0.05, 0.25),
        get: |s| Some(s.c0),
        put: |s, v| s.c0 = v,
    },
    Parameter {
        param: Param::GrainE,
        entry: text(
            "grain-e",
            "E_g",
            "Pa",
            "Young modulus of the grains",
            "",
            "section 3.3 (glass: 70 GPa)",
            "",
            range(0.0, INF, false, false),
        ),
        paper: Some((70e9, 70e9)),
        belongs: Belongs::Any,
        flag: Flag::Scenario,
        preset: &["materials", "grain", "young_pa"],
        aliases: &[],
        integer: false,
        screen: screen("E_g GPa", "GPa", 1e9),
        slider: None,
        get: |s| Some(s.materials.grain.young_pa),
        put: |s, v| s.materials.grain.young_pa = v,
    },
    Parameter {
        param: Param::GrainNu,
        entry: text(
            "grain-nu",
            "ν_g",
            "1",
            "Poisson ratio of the grains",
            "",
            "section 3.3 (glass: 0.3)",
            "",
            range(-1.0, 0.5, false, false),
        ),
        paper: Some((0.3, 0.3)),
        belongs: Belongs::Any,
        flag: Flag::Scenario,
        preset: &["materials", "grain", "poisson"],
        aliases: &[],
        integer: false,
        screen: screen("ν_g", "1", 1.0),
        slider: None,
        get: |s| Some(s.materials.grain.poisson),
        put: |s, v| s.materials.grain.poisson = v,
    },
    Parameter {
        param: Param::GrainDensity,
        entry: text(
            "grain-density",
            "ρ_g",
            "kg/m³",
            "density of the grains (velocities only)",
            "",
            "",
            "",
            range(0.0, INF, false, false),
        ),
        paper: None,
        belongs: Belongs::Any,
        flag: Flag::Scenario,
        preset: &["materials", "grain", "density_kg_m3"],
        aliases: &[],
        integer: false,
        screen: screen("ρ_g", "kg/m³", 1.0),
        slider: None,
        get: |s| Some(s.materials.grain.density_kg_m3),
        put: |s, v| s.materials.grain.density_kg_m3 = v,
    },
    Parameter {
        param: Param::CementDensity,
        entry: text(
            "cement-density",
            "ρ_c",
            "kg/m³",
            "density of the cement (velocities only)",
            "",
            "",
            "",
            range(0.0, INF, false, false),
        ),
        paper: None,
        belongs: Belongs::Any,
        flag: Flag::Scenario,
        preset: &["materials", "cement", "density_kg_m3"],
        aliases: &[],
        integer: false,
        screen: screen("ρ_c", "kg/m³", 1.0),
        slider: None,
        get: |s| Some(s.materials.cement.density_kg_m3),
        put: |s, v| s.materials.cement.density_kg_m3 = v,
    },
    Parameter {
        param: Param::Tol,
        entry: text(
            "tol",
            "tol",
            "1",
            "relative residual at which the moduli solve stops",
            "‖b − A u‖ ≤ tol ‖b‖ for each of the 6 strains",
            "",
            "below 1e-10 the residual reaches the round-off floor",
            range(crate::solver::MIN_TOL, 1.0, true, false),
        ),
        paper: None,
        belongs: Belongs::Any,
        flag: Flag::Compute,
        preset: &["tol"],
        aliases: &[],
        integer: false,
        screen: screen("tol", "1", 1.0),
        slider: None,
        get: |s| Some(s.tol),
        put: |s, v| s.tol = v,
    },
    Parameter {
        param: Param::State,
        entry: text(
            "state",
            "state",
            "1",
            "the paper's initial state (protocol and pressure)",
            "",
            "Tables 1, 2",
            "",
            range(1.0, N_STATES as f64, true, true),
        ),
        paper: Some((1.0, N_STATES as f64)),
        belongs: Belongs::Any,
        flag: Flag::Source,
        preset: &["source", "State"],
        aliases: &[],
        integer: true,
        screen: screen("state", "1", 1.0),
        slider: None,
        get: |s| match s.source {
            PackSource::State(n) => Some(f64::from(n)),
            _ => None,
        },
        put: |s, v| s.source = PackSource::State(v as u8),
    },
];

impl Param {
    /// Every parameter, in catalogue order.
    pub const ALL: [Param; 12] = [
        Param::Alpha,
        Param::H0,
        Param::Delta,
        Param::CementG,
        Param::CementNu,
        Param::C0,
        Param::GrainE,
        Param::GrainNu,
        Param::GrainDensity,
        Param::CementDensity,
        Param::Tol,
        Param::State,
    ];

    /// This parameter's entry.
    pub fn def(self) -> &'static Parameter {
        &PARAMETERS[self as usize]
    }

    /// The id: CLI flag (without `--`), sweep and sensitivity name, report key of errors.
    pub fn id(self) -> &'static str {
        self.def().entry.id
    }

    /// The name in sweeps and sensitivities: the id.
    pub fn name(self) -> &'static str {
        self.id()
    }

    /// The unit of the parameter's values ("1" when dimensionless), as in CSV headers.
    pub fn unit(self) -> &'static str {
        self.def().entry.unit
    }

    /// The parameter named `name`: its id or one of its aliases.
    pub fn find(name: &str) -> Option<Param> {
        Param::ALL
            .into_iter()
            .find(|p| p.id() == name || p.def().aliases.contains(&name))
    }

    /// [`Param::find`], or an error listing the names.
    pub fn parse(name: &str) -> Result<Param> {
        Param::find(name).ok_or_else(|| {
            let names: Vec<&str> = Param::ALL.iter().map(|p| p.id()).collect();
            Error::param(
                "param",
                name,
                &format!("must be one of {}", names.join(", ")),
            )
        })
    }

    /// Check `v` against the valid range (the one validator's message).
    pub fn check(self, v: f64) -> Result<()> {
        super::check(self.id(), v)?;
        if self.def().integer && v.fract() != 0.0 {
            return Err(Error::param(self.id(), v, "must be a whole number"));
        }
        Ok(())
    }

    /// The value in `s` (`None` when `s` does not have the parameter).
    pub fn get(self, s: &Scenario) -> Option<f64> {
        (self.def().get)(s)
    }

    /// Whether this parameter belongs to the morphology `m`.
    pub fn fits(self, m: Morphology) -> bool {
        match self.def().belongs {
            Belongs::Any => true,
            Belongs::Bridging => matches!(m, Morphology::Bridging { .. }),
            Belongs::Coating => matches!(m, Morphology::Coating { .. }),
        }
    }

    /// Set the value in `s` (not validated; see [`Param::apply`]). A parameter that does
    /// not belong to `s`'s morphology is refused: setting it would silently run the other
    /// morphology. A fractional state is refused.
    pub fn set(self, s: &mut Scenario, v: f64) -> Result<()> {
        if !self.fits(s.morphology) {
            let (needs, has) = match self.def().belongs {
                Belongs::Bridging => ("bridging", "coating"),
                _ => ("coating", "bridging"),
            };
            return Err(Error::param(
                "param",
                self.id(),
                &format!(
                    "belongs to {needs}, but the scenario is {has}: add --{needs} (or choose a \
                     parameter of {has})"
                ),
            ));
        }
        if self.def().integer {
            self.check(v)?;
        }
        (self.def().put)(s, v);
        Ok(())
    }

    /// `base` with this parameter set to `v`, validated.
    pub fn apply(self, base: &Scenario, v: f64) -> Result<Scenario> {
        let mut s = base.clone();
        self.set(&mut s, v)?;
        s.validate()?;
        Ok(s)
    }
}

impl serde::Serialize for Param {
    fn serialize<S: serde::Serializer>(&self, s: S) -> std::result::Result<S::Ok, S::Error> {
        s.serialize_str(self.id())
    }
}

impl<'de> serde::Deserialize<'de> for Param {
    fn deserialize<D: serde::Deserializer<'de>>(d: D) -> std::result::Result<Param, D::Error> {
        let name = String::deserialize(d)?;
        Param::parse(&name).map_err(serde::de::Error::custom)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_table_is_indexed_by_the_names_and_ids_are_unique() {
        for (k, p) in PARAMETERS.iter().enumerate() {
            assert_eq!(p.param as usize, k, "{}", p.entry.id);
            assert_eq!(Param::ALL[k], p.param);
        }
        let mut names: Vec<&str> = PARAMETERS
            .iter()
            .flat_map(|p| std::iter::once(p.entry.id).chain(p.aliases.iter().copied()))
            .collect();
        let n = names.len();
        names.sort();
        names.dedup();
        assert_eq!(names.len(), n, "a name or alias used twice");
    }

    #[test]
    fn sliders_and_paper_ranges_lie_in_the_valid_range() {
        for p in PARAMETERS {
            let r = p.entry.range.expect("a parameter has a range");
            if let Some((lo, hi)) = p.paper {
                assert!(r.contains(lo) || lo == r.min, "{}: paper {lo}", p.entry.id);
                assert!(r.contains(hi) && lo <= hi, "{}: paper {hi}", p.entry.id);
            }
            if let Some(sl) = p.slider {
                let (lo, hi) = (sl.min * p.screen.scale, sl.max * p.screen.scale);
                assert!(r.contains(hi), "{}: slider end {hi}", p.entry.id);
                assert!(r.contains(lo) || lo == r.min, "{}: slider {lo}", p.entry.id);
                assert!(sl.fine > 0.0 && sl.coarse > 0.0, "{}", p.entry.id);
            }
        }
    }

    #[test]
    fn set_refuses_a_parameter_of_the_other_morphology() {
        let mut s = Scenario::default();
        assert!(Param::Delta.set(&mut s, 0.01).is_err());
        Param::Alpha.set(&mut s, 0.3).unwrap();
        assert_eq!(Param::Alpha.get(&s), Some(0.3));
        assert_eq!(Param::Delta.get(&s), None);
        assert!(Param::State.set(&mut s, 2.5).is_err());
        Param::State.set(&mut s, 3.0).unwrap();
        assert_eq!(s.source, PackSource::State(3));
        assert_eq!(Param::find("gc"), Some(Param::CementG));
        assert_eq!(Param::find("a"), Some(Param::Alpha));
        assert_eq!(Param::find("cement-g"), Some(Param::CementG));
    }
}
