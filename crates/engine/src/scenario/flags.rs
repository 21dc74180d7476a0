//! The scenario as flags: the names and values of the scenario flags of `cempack solve`
//! (`--state 4 --alpha 0.3 --rigid`), which the Python package takes as keywords with `_`
//! for `-` (`state=4, alpha=0.3, rigid=True`). [`apply`] sets them on a base scenario, the
//! one place that knows how flags combine (a `--delta` makes the scenario coating, an
//! `--alpha` makes it bridging with the base's h0, …); [`of`] gives the flags that describe a
//! scenario, so `apply(Scenario::default(), of(s)) == s`.
//!
//! Numeric flags are the catalogue's parameters ([`crate::catalogue::PARAMETERS`]) under
//! their ids, with their ranges and help lines; the others (source, samples, morphology
//! switches, bond model, references) are listed in [`FLAGS`] with their own help.

use super::{DEFAULT_BRIDGING, PackSource, Samples, Scenario};
use crate::bond::BondModelKind;
use crate::error::{Error, Result};
use crate::network::Morphology;
use std::path::PathBuf;

/// What a flag takes.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum FlagKind {
    /// A number: a catalogue parameter.
    Number,
    /// A whole number ≥ 0.
    Whole,
    /// On or off (`--rigid`; `rigid=True` / `rigid=False`).
    Switch,
    /// A word (`--samples all`, `--model slab`).
    Word,
    /// A file.
    Path,
}

/// A value given to a flag.
#[derive(Clone, Debug, PartialEq)]
pub enum FlagValue {
    Number(f64),
    Switch(bool),
    Text(String),
}

impl std::fmt::Display for FlagValue {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        match self {
            FlagValue::Number(x) => write!(f, "{x}"),
            FlagValue::Switch(b) => write!(f, "{b}"),
            FlagValue::Text(t) => write!(f, "{t}"),
        }
    }
}

/// One scenario flag.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Flag {
    /// The flag without its dashes (`cement-g`); the Python keyword is `cement_g`.
    pub name: &'static str,
    pub kind: FlagKind,
    /// Its help line; empty for the catalogue's parameters, whose help is
    /// [`crate::catalogue::help`] ([`help`] gives either).
    pub about: &'static str,
}

const fn flag(name: &'static str, kind: FlagKind, about: &'static str) -> Flag {
    Flag { name, kind, about }
}

use FlagKind::{Number, Path, Switch, Whole, Word};

/// Every scenario flag, in the order [`of`] lists them.
pub static FLAGS: &[Flag] = &[
    flag(
        "preset",
        Path,
        "start from this preset (RON); the other flags override its fields",
    ),
    flag("state", Whole, ""),
    flag("pack", Path, "a pack file: native .cpk or LAMMPS text dump"),
    flag("sample", Whole, "the sample of the state, 0-based"),
    flag(
        "samples",
        Word,
        "`all`: every shipped sample of the state (means and standard deviations)",
    ),
    flag(
        "bridging",
        Switch,
        "bridging cementation with bond radius α = a/R and range h0 (in d)",
    ),
    flag("alpha", Number, ""),
    flag("h0", Number, ""),
    flag("coating", Switch, "grain coating of thickness Δ"),
    flag("delta", Number, ""),
    flag("model", Word, "bond stiffness model: fit, slab or table"),
    flag("grain-e", Number, ""),
    flag("grain-nu", Number, ""),
    flag("grain-density", Number, ""),
    flag("cement-g", Number, ""),
    flag("cement-nu", Number, ""),
    flag("cement-density", Number, ""),
    flag("c0", Number, ""),
    flag("tol", Number, ""),
    flag(
        "rigid",
        Switch,
        "also compute the stiff-cement reference of Fig. 14 (the bond model with G_c = G_g, ν_c = 0.125)",
    ),
    flag(
        "rigid-punch",
        Switch,
        "also compute the rigid-punch reference (eqs. 7, 11)",
    ),
    flag(
        "saturation-union",
        Switch,
        "also compute the union saturation (overlapping bridges counted once)",
    ),
    flag(
        "c0-sensitivity",
        Switch,
        "also compute the c0 sensitivity K1/K0c, G1/G0c",
    ),
    flag("no-uncemented", Switch, "skip the uncemented reference"),
];

/// The flag named `name` (dashes, as on the command line).
pub fn find(name: &str) -> Option<&'static Flag> {
    FLAGS.iter().find(|f| f.name == name)
}

/// The help line of flag `name`: the catalogue's for its parameters, else the flag's own.
pub fn help(name: &str) -> String {
    match find(name) {
        Some(f) if f.about.is_empty() => crate::catalogue::help(name),
        Some(f) => f.about.to_string(),
        None => String::new(),
    }
}

/// The last value given to `name`, if any.
fn given<'a>(flags: &'a [(String, FlagValue)], name: &str) -> Option<&'a FlagValue> {
    flags.iter().rev().find(|(n, _)| n == name).map(|(_, v)| v)
}

fn number(name: &str, v: &FlagValue) -> Result<f64> {
    match v {
        FlagValue::Number(x) => Ok(*x),
        _ => Err(Error::param(name, v, "must be a number")),
    }
}

fn whole(name: &str, v: &FlagValue) -> Result<f64> {
    let x = number(name, v)?;
    if name == "state" {
        crate::catalogue::check("state", x)?;
    }
    if x.fract() != 0.0 || x < 0.0 || !x.is_finite() {
        return Err(Error::param(name, v, "must be a whole number ≥ 0"));
    }
    Ok(x)
}

fn switch(name: &str, v: &FlagValue) -> Result<bool> {
    match v {
        FlagValue::Switch(b) => Ok(*b),
        _ => Err(Error::param(name, v, "is a switch: true or false")),
    }
}

fn text<'a>(name: &str, v: &'a FlagValue) -> Result<&'a str> {
    match v {
        FlagValue::Text(t) => Ok(t),
        _ => Err(Error::param(name, v, "must be text")),
    }
}

/// `base` with `flags` (name without dashes, value) applied as `cempack solve` applies its
/// flags, then validated. A `preset` is the base itself, read by
/// [`crate::preset::apply_flags`] (which then calls this); `state` and `pack` exclude each
/// other, as do the bridging flags (`bridging`, `alpha`, `h0`) and the coating ones
/// (`coating`, `delta`); `coating` or `delta` makes the scenario coating (`coating` alone
/// needs a coating base or a `delta`), `bridging`, `alpha` or `h0` make it bridging, the missing one of α and h0 taken from the base's bridging, else from the
/// default. A switch sets what it names (`rigid = false` turns the reference off), except
/// `bridging` and `coating`, which only act when true. When a name is given twice the last
/// value counts; an unknown name is an error.
pub fn apply(base: Scenario, flags: &[(String, FlagValue)]) -> Result<Scenario> {
    if let Some((name, v)) = flags.iter().find(|(n, _)| find(n).is_none()) {
        return Err(Error::param(name, v, "is not a scenario flag"));
    }
    if let Some(p) = given(flags, "preset") {
        return Err(Error::param(
            "preset",
            p,
            "is read before the other flags (preset::apply_flags)",
        ));
    }
    let mut s = base;
    apply_source(flags, &mut s)?;
    apply_morphology(flags, &mut s)?;
    if let Some(v) = given(flags, "model") {
        let m = text("model", v)?;
        s.model = BondModelKind::parse(m)
            .ok_or_else(|| Error::param("model", m, "must be fit, slab or table"))?;
    }
    let (g, c) = (&mut s.materials.grain, &mut s.materials.cement);
    let numbers: [(&str, &mut f64); 8] = [
        ("grain-e", &mut g.young_pa),
        ("grain-nu", &mut g.poisson),
        ("grain-density", &mut g.density_kg_m3),
        ("cement-g", &mut c.shear_pa),
        ("cement-nu", &mut c.poisson),
        ("cement-density", &mut c.density_kg_m3),
        ("c0", &mut s.c0),
        ("tol", &mut s.tol),
    ];
    for (name, slot) in numbers {
        if let Some(v) = given(flags, name) {
            *slot = number(name, v)?;
        }
    }
    let r = &mut s.references;
    let switches: [(&str, &mut bool); 4] = [
        ("rigid", &mut r.rigid),
        ("rigid-punch", &mut r.rigid_punch),
        ("saturation-union", &mut r.saturation_union),
        ("c0-sensitivity", &mut r.c0_sensitivity),
    ];
    for (name, slot) in switches {
        if let Some(v) = given(flags, name) {
            *slot = switch(name, v)?;
        }
    }
    if let Some(v) = given(flags, "no-uncemented") {
        r.uncemented = !switch("no-uncemented", v)?;
    }
    s.validate()?;
    Ok(s)
}

/// `state`, `pack`, `sample`, `samples`.
fn apply_source(flags: &[(String, FlagValue)], s: &mut Scenario) -> Result<()> {
    match (given(flags, "state"), given(flags, "pack")) {
        (Some(_), Some(p)) => return Err(Error::param("pack", p, "conflicts with state")),
        (Some(v), None) => s.source = PackSource::State(whole("state", v)? as u8),
        (None, Some(p)) => s.source = PackSource::File(PathBuf::from(text("pack", p)?)),
        (None, None) => {}
    }
    match (given(flags, "sample"), given(flags, "samples")) {
        (Some(_), Some(v)) => Err(Error::param("samples", v, "conflicts with sample")),
        (Some(k), None) => {
            s.samples = Samples::One(whole("sample", k)? as usize);
            Ok(())
        }
        (None, Some(v)) => match text("samples", v)? {
            "all" => {
                s.samples = Samples::All;
                Ok(())
            }
            x => Err(Error::param("samples", x, "the only value is `all`")),
        },
        (None, None) => Ok(()),
    }
}

/// `coating`/`delta`, else `bridging`/`alpha`/`h0`.
fn apply_morphology(flags: &[(String, FlagValue)], s: &mut Scenario) -> Result<()> {
    let on =
        |name: &str| -> Result<bool> { given(flags, name).map_or(Ok(false), |v| switch(name, v)) };
    let (coating, bridging) = (on("coating")?, on("bridging")?);
    let delta = given(flags, "delta")
        .map(|v| number("delta", v))
        .transpose()?;
    let alpha = given(flags, "alpha")
        .map(|v| number("alpha", v))
        .transpose()?;
    let h0 = given(flags, "h0").map(|v| number("h0", v)).transpose()?;
    if coating || delta.is_some() {
        let other = ["bridging", "alpha", "h0"].into_iter().find_map(|n| {
            given(flags, n)
                .filter(|_| n != "bridging" || bridging)
                .map(|v| (n, v))
        });
        if let Some((name, v)) = other {
            let why = if coating {
                "conflicts with coating"
            } else {
                "conflicts with delta"
            };
            return Err(Error::param(name, v, why));
        }
        let delta = match (delta, s.morphology) {
            (Some(d), _) => d,
            (None, Morphology::Coating { delta }) => delta,
            _ => return Err(Error::param("coating", "", "needs --delta")),
        };
        s.morphology = Morphology::Coating { delta };
    } else if bridging || alpha.is_some() || h0.is_some() {
        let (a0, h00) = match (s.morphology, DEFAULT_BRIDGING) {
            (Morphology::Bridging { alpha, h0_d }, _)
            | (_, Morphology::Bridging { alpha, h0_d }) => (alpha, h0_d),
            _ => unreachable!("the default morphology is bridging"),
        };
        s.morphology = Morphology::Bridging {
            alpha: alpha.unwrap_or(a0),
            h0_d: h0.unwrap_or(h00),
        };
    }
    Ok(())
}

/// The flags that describe `s`, in [`FLAGS`] order: its source (nothing for the embedded
/// pack), its samples, its morphology with its parameters, the bond model, every material
/// parameter, c0, tol and every reference switch.
pub fn of(s: &Scenario) -> Vec<(&'static str, FlagValue)> {
    use FlagValue::{Number as N, Switch as B, Text as T};
    let mut v = Vec::new();
    match &s.source {
        PackSource::Embedded => {}
        PackSource::State(k) => v.push(("state", N(f64::from(*k)))),
        PackSource::File(p) => v.push(("pack", T(p.display().to_string()))),
    }
    match s.samples {
        Samples::One(k) => v.push(("sample", N(k as f64))),
        Samples::All => v.push(("samples", T("all".into()))),
    }
    match s.morphology {
        Morphology::Bridging { alpha, h0_d } => {
            v.extend([("bridging", B(true)), ("alpha", N(alpha)), ("h0", N(h0_d))])
        }
        Morphology::Coating { delta } => v.extend([("coating", B(true)), ("delta", N(delta))]),
    }
    v.push(("model", T(s.model.name().into())));
    for (id, x) in s.parameters() {
        if !matches!(id, "alpha" | "h0" | "delta" | "state") {
            v.push((id, N(x)));
        }
    }
    let r = &s.references;
    v.extend([
        ("rigid", B(r.rigid)),
        ("rigid-punch", B(r.rigid_punch)),
        ("saturation-union", B(r.saturation_union)),
        ("c0-sensitivity", B(r.c0_sensitivity)),
        ("no-uncemented", B(!r.uncemented)),
    ]);
    v
}

#[cfg(test)]
mod tests {
    use super::*;

    fn flags(v: &[(&str, FlagValue)]) -> Vec<(String, FlagValue)> {
        v.iter().map(|(n, x)| (n.to_string(), x.clone())).collect()
    }

    #[test]
    fn of_then_apply_gives_the_scenario_back() {
        let mut coat = Scenario {
            source: PackSource::State(4),
            samples: Samples::All,
            morphology: Morphology::Coating { delta: 0.02 },
            model: BondModelKind::Slab,
            c0: 0.5,
            ..Scenario::default()
        };
        coat.references.rigid = true;
        coat.references.uncemented = false;
        coat.materials.grain.density_kg_m3 = 2650.0;
        for s in [Scenario::default(), coat] {
            let f: Vec<(String, FlagValue)> =
                of(&s).into_iter().map(|(n, v)| (n.into(), v)).collect();
            assert!(f.iter().all(|(n, _)| find(n).is_some()));
            assert_eq!(apply(Scenario::default(), &f).unwrap(), s);
        }
    }

    #[test]
    fn flags_combine_as_on_the_command_line() {
        use FlagValue::{Number as N, Switch as B, Text as T};
        let coat = apply(Scenario::default(), &flags(&[("delta", N(0.01))])).unwrap();
        assert_eq!(coat.morphology, Morphology::Coating { delta: 0.01 });
        let back = apply(coat.clone(), &flags(&[("alpha", N(0.3))])).unwrap();
        assert_eq!(
            back.morphology,
            Morphology::Bridging {
                alpha: 0.3,
                h0_d: 0.01
            }
        );
        let e = apply(Scenario::default(), &flags(&[("coating", B(true))]));
        assert_eq!(
            e.unwrap_err().to_string(),
            "invalid parameter coating = : needs --delta"
        );
        let e = apply(
            Scenario::default(),
            &flags(&[("alpha", N(0.3)), ("delta", N(0.01))]),
        );
        assert_eq!(
            e.unwrap_err().to_string(),
            "invalid parameter alpha = 0.3: conflicts with delta"
        );
        let e = apply(Scenario::default(), &flags(&[("h0", N(0.3))]));
        assert_eq!(
            e.unwrap_err().to_string(),
            "invalid parameter h0 = 0.3: must lie in [0, 0.2] (d)"
        );
        let e = apply(Scenario::default(), &flags(&[("state", N(9.0))]));
        assert_eq!(
            e.unwrap_err().to_string(),
            "invalid parameter state = 9: must lie in [1, 8]"
        );
        let e = apply(Scenario::default(), &flags(&[("samples", T("two".into()))]));
        assert!(
            e.unwrap_err()
                .to_string()
                .contains("the only value is `all`")
        );
        let e = apply(Scenario::default(), &flags(&[("sample", N(-1.0))]));
        assert!(e.unwrap_err().to_string().contains("whole number"));
        let e = apply(Scenario::default(), &flags(&[("alpha", B(true))]));
        assert!(e.unwrap_err().to_string().contains("must be a number"));
        let e = apply(Scenario::default(), &flags(&[("beta", N(1.0))]));
        assert!(
            e.unwrap_err()
                .to_string()
                .contains("is not a scenario flag")
        );
        let off = apply(Scenario::default(), &flags(&[("no-uncemented", B(true))])).unwrap();
        assert!(!off.references.uncemented);
        let on = apply(off, &flags(&[("no-uncemented", B(false))])).unwrap();
        assert!(on.references.uncemented);
    }

    #[test]
    fn every_flag_has_help_and_every_parameter_is_a_flag() {
        for f in FLAGS {
            assert!(!help(f.name).is_empty(), "{}", f.name);
            assert_eq!(f.about.is_empty(), f.kind == Number || f.name == "state");
        }
        for e in crate::catalogue::PARAMETERS {
            assert!(find(e.id).is_some(), "{}", e.id);
        }
    }
}
