//! The scenario as flags: the scenario flags of `cempack solve` (`--state 4 --alpha 0.3
//! --rigid`), which the Python package takes as keywords with `_` for `-` (`state=4,
//! alpha=0.3, rigid=True`), and the one place that knows how they combine ([`apply`]: a
//! `--delta` makes the scenario coating, an `--alpha` bridging, both at once are refused, …).
//! The command line fills a [`Given`] from its parsed arguments, the Python package from
//! (name, value) pairs ([`Given::from_pairs`]); [`of`] gives the flags that describe a
//! scenario, so `apply(Scenario::default(), of(s)) == s`.
//!
//! The numeric flags are the catalogue's parameters ([`crate::catalogue::Param`], flag
//! `--{id}`, help [`crate::catalogue::help`]); the others (the source, the morphology
//! switches, the bond model, the references) are [`OTHERS`], with their help lines, which
//! the command line's `--help` shows too.

use super::{DEFAULT_BRIDGING, PackSource, Samples, Scenario};
use crate::bond::BondModelKind;
use crate::catalogue::{self, Belongs, Param};
use crate::error::{Error, Result};
use crate::network::Morphology;
use std::path::PathBuf;

mod others;
mod packs;

pub use others::{OTHERS, Other, Reference};
pub use packs::{is_pattern, pack_files};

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

/// A scenario flag: a catalogue parameter, or one of [`OTHERS`].
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum Flag {
    Param(Param),
    Other(&'static Other),
}

impl Flag {
    /// The flag without its dashes.
    pub fn name(self) -> &'static str {
        match self {
            Flag::Param(p) => p.id(),
            Flag::Other(o) => o.name,
        }
    }

    pub fn kind(self) -> FlagKind {
        match self {
            Flag::Param(p) if p.def().integer => FlagKind::Whole,
            Flag::Param(_) => FlagKind::Number,
            Flag::Other(o) => o.kind,
        }
    }

    /// The help line: the catalogue's for a parameter, else the flag's own.
    pub fn help(self) -> String {
        match self {
            Flag::Param(p) => catalogue::help(p.id()),
            Flag::Other(o) => o.about.to_string(),
        }
    }
}

/// Every scenario flag: the preset, the source (the state first), the morphology switches
/// and the bond model, then the catalogue's other parameters (catalogue order), then the
/// references.
pub fn all() -> Vec<Flag> {
    let (refs, rest): (Vec<&Other>, Vec<&Other>) =
        OTHERS.iter().partition(|o| o.reference.is_some());
    let (source, params): (Vec<Param>, Vec<Param>) = Param::ALL
        .into_iter()
        .partition(|p| p.def().flag == catalogue::Flag::Source);
    let mut v: Vec<Flag> = rest.into_iter().map(Flag::Other).collect();
    v.splice(1..1, source.into_iter().map(Flag::Param));
    v.extend(params.into_iter().map(Flag::Param));
    v.extend(refs.into_iter().map(Flag::Other));
    v
}

/// The flag named `name` (dashes, as on the command line).
pub fn find(name: &str) -> Option<Flag> {
    all().into_iter().find(|f| f.name() == name)
}

/// The help line of flag `name` (empty for an unknown name).
pub fn help(name: &str) -> String {
    find(name).map_or(String::new(), Flag::help)
}

/// The scenario flags given, typed: what [`apply`] sets on a base scenario. The preset
/// itself is not among them: the caller loads it as the base
/// ([`crate::preset::apply_flags`]).
#[derive(Clone, Debug, Default, PartialEq)]
pub struct Given {
    /// `--pack` files, in order: one pack, or a sample set of several.
    pub packs: Vec<PathBuf>,
    pub sample: Option<usize>,
    /// `--samples all`.
    pub all_samples: bool,
    /// `--bridging`, `--coating`: they act when on.
    pub bridging: bool,
    pub coating: bool,
    pub model: Option<BondModelKind>,
    /// The catalogue parameters given (the state, α, …, tol); the last of a name counts.
    pub params: Vec<(Param, f64)>,
    /// The reference switches given, on or off.
    pub references: Vec<(Reference, bool)>,
}

impl Given {
    /// The value given for `p`, if any (the last).
    pub fn value(&self, p: Param) -> Option<f64> {
        self.params.iter().rev().find(|(q, _)| *q == p).map(|x| x.1)
    }

    /// The flags of (name without dashes, value) pairs: a number to a parameter or a
    /// whole-number flag, `true`/`false` to a switch, text to a word or a file. An unknown
    /// name, a value of the wrong kind and `preset` (a base, not a flag to apply) are
    /// errors naming the flag.
    pub fn from_pairs(pairs: &[(String, FlagValue)]) -> Result<Given> {
        let mut g = Given::default();
        for (name, v) in pairs {
            let Some(flag) = find(name) else {
                return Err(Error::param(name, v, "is not a scenario flag"));
            };
            match flag {
                Flag::Param(p) => g.params.push((p, number(name, v)?)),
                Flag::Other(o) => g.set_other(o, v)?,
            }
        }
        Ok(g)
    }

    fn set_other(&mut self, o: &Other, v: &FlagValue) -> Result<()> {
        let name = o.name;
        if let Some(r) = o.reference {
            self.references.push((r, switch(name, v)?));
            return Ok(());
        }
        match name {
            "preset" => {
                return Err(Error::param(
                    "preset",
                    v,
                    "is read before the other flags (preset::apply_flags)",
                ));
            }
            "pack" => self.packs.push(PathBuf::from(text(name, v)?)),
            "sample" => self.sample = Some(whole(name, v)?),
            "samples" => match text(name, v)? {
                "all" => self.all_samples = true,
                x => return Err(Error::param(name, x, "the only value is `all`")),
            },
            "bridging" => self.bridging = switch(name, v)?,
            "coating" => self.coating = switch(name, v)?,
            "model" => {
                let m = text(name, v)?;
                let kind = BondModelKind::parse(m)
                    .ok_or_else(|| Error::param(name, m, "must be fit, slab or table"))?;
                self.model = Some(kind);
            }
            _ => unreachable!("every flag of OTHERS is read above"),
        }
        Ok(())
    }
}

fn number(name: &str, v: &FlagValue) -> Result<f64> {
    match v {
        FlagValue::Number(x) => Ok(*x),
        _ => Err(Error::param(name, v, "must be a number")),
    }
}

fn whole(name: &str, v: &FlagValue) -> Result<usize> {
    let x = number(name, v)?;
    if x.fract() != 0.0 || x < 0.0 || !x.is_finite() {
        return Err(Error::param(name, v, "must be a whole number ≥ 0"));
    }
    Ok(x as usize)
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

/// `base` with the flags `g` applied, validated: the source (`state` and `pack` exclude
/// each other, as do `sample` and `samples`; a pack file brings its grain material, which
/// grain flags may restate), the morphology (both at once refused; a scenario of the other
/// morphology switched), the bond model, the parameters (through [`Param::set`]) and the
/// references.
pub fn apply(base: Scenario, g: &Given) -> Result<Scenario> {
    let mut s = base;
    apply_source(g, &mut s)?;
    apply_morphology(g, &mut s)?;
    if let Some(m) = g.model {
        s.model = m;
    }
    if let Some(p) = s.source.files().first().filter(|_| !g.packs.is_empty()) {
        s.materials.grain = PackSource::File(p.clone()).load(0)?.meta.grain;
    }
    for &(p, v) in &g.params {
        p.set(&mut s, v)?;
    }
    for &(r, on) in &g.references {
        r.set(&mut s, on);
    }
    s.validate()?;
    Ok(s)
}

/// `pack`, `sample`, `samples` (`state` is a parameter).
fn apply_source(g: &Given, s: &mut Scenario) -> Result<()> {
    let files = pack_files(&g.packs)?;
    if let Some(src) = PackSource::of_files(&files) {
        if let Some(st) = g.value(Param::State) {
            return Err(Error::param(
                "pack",
                g.packs[0].display(),
                &format!("conflicts with --state {st}: choose one"),
            ));
        }
        s.source = src;
    }
    if files.len() > 1 && g.sample.is_none() && !g.all_samples && s.samples != Samples::All {
        // One file of the set would stand for all of them.
        return Err(Error::param(
            "pack",
            format!("{} files", files.len()),
            "a sample set: add --samples all (the mean over its packs) or --sample K (one)",
        ));
    }
    match (g.sample, g.all_samples) {
        (Some(k), true) => Err(Error::param(
            "samples",
            "all",
            &format!("conflicts with --sample {k}: choose one"),
        )),
        (Some(k), false) => {
            s.samples = Samples::One(k);
            Ok(())
        }
        (None, true) => {
            s.samples = Samples::All;
            Ok(())
        }
        (None, false) => Ok(()),
    }
}

/// The morphology the flags ask for: `--bridging` or a bridging parameter (`--alpha`,
/// `--h0`), `--coating` or a coating parameter (`--delta`); both at once is refused. A
/// scenario of the other morphology is switched: to bridging with the default α and h0
/// (the flags then override them); to coating with the `--delta` given (coating without a
/// thickness is refused).
fn apply_morphology(g: &Given, s: &mut Scenario) -> Result<()> {
    let given = |b: Belongs| {
        g.params
            .iter()
            .filter(|(p, _)| p.def().belongs == b)
            .map(|(p, _)| format!("--{}", p.id()))
            .collect::<Vec<_>>()
    };
    let (mut bridging, mut coating) = (given(Belongs::Bridging), given(Belongs::Coating));
    if g.bridging {
        bridging.insert(0, "--bridging".into());
    }
    if g.coating {
        coating.insert(0, "--coating".into());
    }
    match (bridging.is_empty(), coating.is_empty()) {
        (false, false) => Err(Error::param(
            "morphology",
            format!("{} {}", bridging.join(" "), coating.join(" ")),
            &format!(
                "{} ask for bridging and {} for coating: choose one",
                bridging.join(", "),
                coating.join(", ")
            ),
        )),
        (true, false) if !matches!(s.morphology, Morphology::Coating { .. }) => {
            let delta = g
                .value(Param::Delta)
                .ok_or_else(|| Error::param("coating", "", "needs --delta"))?;
            s.morphology = Morphology::Coating { delta };
            Ok(())
        }
        (false, true) if !matches!(s.morphology, Morphology::Bridging { .. }) => {
            s.morphology = DEFAULT_BRIDGING;
            Ok(())
        }
        _ => Ok(()),
    }
}

/// The flags that describe `s`, in [`all`] order: its source (nothing for the embedded
/// pack), its samples, its morphology switch, the bond model, every parameter it has
/// ([`Scenario::parameters`]) and every reference switch.
pub fn of(s: &Scenario) -> Vec<(&'static str, FlagValue)> {
    use FlagValue::{Number as N, Switch as B, Text as T};
    let mut v = Vec::new();
    for p in s.source.files() {
        v.push(("pack", T(p.display().to_string())));
    }
    match s.samples {
        Samples::One(k) => v.push(("sample", N(k as f64))),
        Samples::All => v.push(("samples", T("all".into()))),
    }
    match s.morphology {
        Morphology::Bridging { .. } => v.push(("bridging", B(true))),
        Morphology::Coating { .. } => v.push(("coating", B(true))),
    }
    v.push(("model", T(s.model.name().into())));
    v.extend(s.parameters().into_iter().map(|(p, x)| (p.id(), N(x))));
    v.extend(OTHERS.iter().filter_map(|o| {
        let r = o.reference?;
        Some((o.name, B(r.get(s))))
    }));
    let order = all();
    let at = |n: &str| order.iter().position(|f| f.name() == n);
    v.sort_by_key(|(n, _)| at(n));
    v
}

#[cfg(test)]
mod tests;
