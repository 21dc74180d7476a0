//! One catalogue of the reported quantities and the scenario parameters: for each, its id
//! (the JSON key of `cempack solve --json`, or the CLI flag of a parameter), the symbol
//! shown on screen, the unit, a one-line definition, the formula, where the paper defines
//! it, and validity notes. Parameters ([`params`]) also carry their valid range and the
//! paper's, their typed access to the scenario, flag, preset path, sweep names and slider.
//!
//! Everything that names or bounds a value reads it from here: the validator
//! ([`check`], used by `Scenario::validate` and `Materials::validate`), the scenario flags
//! and their `--help` text ([`help`]), preset field paths, `sweep --param`, the sensitivity
//! list, CSV headers with units ([`header`]), the terminal application's sliders, labels and
//! explain pane, and the generated `docs/quantities.md` ([`markdown`]).

mod entries;
pub mod params;

pub use entries::{CHOICES, QUANTITIES};
pub use params::{Belongs, Flag, PARAMETERS, Param, Parameter, Screen, Slider};

use crate::error::{Error, Result};

/// One quantity or parameter.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Entry {
    /// The JSON key (quantities) or the CLI flag / preset name (parameters).
    pub id: &'static str,
    /// The symbol as shown on screen.
    pub symbol: &'static str,
    /// Unit ("1" for dimensionless).
    pub unit: &'static str,
    /// One-line definition.
    pub definition: &'static str,
    /// How it is computed.
    pub formula: &'static str,
    /// Where the paper defines it (equation, figure, section) or the external source.
    pub reference: &'static str,
    /// Validity notes ("" if none).
    pub validity: &'static str,
    /// Allowed values (parameters only).
    pub range: Option<Range>,
}

/// An interval of allowed values; an infinite end means "unbounded" (values stay finite).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Range {
    pub min: f64,
    pub max: f64,
    pub min_inclusive: bool,
    pub max_inclusive: bool,
}

impl Range {
    /// Whether `v` lies in the range (NaN never does).
    pub fn contains(&self, v: f64) -> bool {
        let lo = if self.min_inclusive {
            v >= self.min
        } else {
            v > self.min
        };
        let hi = if self.max_inclusive {
            v <= self.max
        } else {
            v < self.max
        };
        lo && hi && v.is_finite()
    }
}

impl std::fmt::Display for Range {
    /// Interval notation: `[0, 0.2]`, `(0, 1]`, `[0, ∞)`.
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        let end = |x: f64| {
            if x == f64::INFINITY {
                "∞".to_string()
            } else if x == f64::NEG_INFINITY {
                "-∞".to_string()
            } else {
                number(x)
            }
        };
        let open = if self.min_inclusive { '[' } else { '(' };
        let close = if self.max_inclusive { ']' } else { ')' };
        write!(f, "{open}{}, {}{close}", end(self.min), end(self.max))
    }
}

/// A bound as written in messages: `0.2`, `8`, `1e-10`.
fn number(x: f64) -> String {
    if x != 0.0 && (x.abs() < 1e-3 || x.abs() >= 1e6) {
        format!("{x:e}")
    } else {
        format!("{x}")
    }
}

/// Largest bonding range h0, in d: half the neighbour list's cap
/// ([`crate::pack::neighbors::DEFAULT_CAP`] = 0.4 R = 0.2 d): wider gaps are not candidates.
pub const MAX_H0_D: f64 = crate::pack::neighbors::DEFAULT_CAP / 2.0;

/// Largest coating thickness Δ, in R ([`crate::network::cementation::MAX_DELTA`]).
pub const MAX_DELTA_R: f64 = crate::network::cementation::MAX_DELTA;

/// The paper's initial states are numbered 1 to this (Tables 1, 2).
pub const N_STATES: u8 = 8;

/// The entry of a quantity or parameter by id.
pub fn entry(id: &str) -> Option<&'static Entry> {
    PARAMETERS
        .iter()
        .map(|p| &p.entry)
        .chain(CHOICES)
        .chain(QUANTITIES)
        .find(|e| e.id == id)
}

/// Every entry: parameters, choices, quantities.
pub fn entries() -> impl Iterator<Item = &'static Entry> {
    PARAMETERS
        .iter()
        .map(|p| &p.entry)
        .chain(CHOICES)
        .chain(QUANTITIES)
}

/// Check a parameter value against its catalogue range: the one validator of every user
/// value (CLI flags, presets, sweeps, the terminal application's typed values). The
/// message names the parameter and its allowed range, e.g.
/// `invalid parameter h0 = 0.3: must lie in [0, 0.2] (d)`.
pub fn check(id: &str, value: f64) -> Result<()> {
    let Some(r) = entry(id).and_then(|e| e.range.map(|r| (e, r))) else {
        return Err(Error::param(id, value, "is not a known parameter"));
    };
    if r.1.contains(value) {
        Ok(())
    } else {
        Err(Error::param(id, value, &range_text(r.0)))
    }
}

/// The allowed values of a parameter: "must lie in [0, 0.2] (d)", "must be > 0 Pa".
pub fn range_text(e: &Entry) -> String {
    let Some(r) = e.range else {
        return String::new();
    };
    let unit = |sep: &str, close: &str| match e.unit {
        "1" => String::new(),
        u => format!("{sep}{u}{close}"),
    };
    if r.max == f64::INFINITY {
        let op = if r.min_inclusive { "≥" } else { ">" };
        format!("must be {op} {}{}", number(r.min), unit(" ", ""))
    } else {
        format!("must lie in {r}{}", unit(" (", ")"))
    }
}

/// The `--help` line of a scenario flag: definition, unit, range, reference.
pub fn help(id: &str) -> String {
    let Some(e) = entry(id) else {
        return String::new();
    };
    let unit = if e.unit == "1" {
        String::new()
    } else {
        format!(", in {}", e.unit)
    };
    let range = e.range.map_or(String::new(), |r| format!("; allowed {r}"));
    let paper = match Param::find(id).and_then(|p| p.def().paper) {
        Some((a, b)) if a == b => format!("; paper {}", number(a)),
        Some((a, b)) => format!("; paper {}–{}", number(a), number(b)),
        None => String::new(),
    };
    let reference = if e.reference.is_empty() {
        String::new()
    } else {
        format!(" ({})", e.reference)
    };
    format!(
        "{} {}{unit}{range}{paper}{reference}",
        e.symbol, e.definition
    )
}

/// A CSV column header with the unit: `bulk_pa [Pa]`, `z [1]`; unknown keys stay as they are.
pub fn header(key: &str) -> String {
    let base = key.strip_suffix("_std").unwrap_or(key);
    match entry(base) {
        Some(e) => format!("{key} [{}]", e.unit),
        None => key.to_string(),
    }
}

/// `docs/quantities.md`: every entry as a table row (written by
/// `cempack catalogue --markdown`).
pub fn markdown() -> String {
    let mut s = String::from(
        "# Quantities and parameters\n\n\
         Generated from `crates/engine/src/catalogue/` (`params.rs`, `entries.rs`) by `cempack catalogue --markdown > docs/quantities.md`; \
         do not edit by hand. Ids are the JSON keys of `cempack solve --json` and \
         `cempack network --json` (quantities) and the CLI flags / preset names (parameters); \
         averaged reports add `<id>_std`. Internal units: Ẽ_g = E_g/(1 − ν_g²), R the grain \
         radius, d = 2R. Parameters are flags `--<id>` of `solve`, `sweep` and `network` \
         (`tol`: `solve` and `sweep`) and `sweep --param` names.\n\n## Parameters\n\n\
         | id | symbol | unit | allowed | paper | definition | formula | reference | notes |\n\
         |---|---|---|---|---|---|---|---|---|\n",
    );
    for p in PARAMETERS {
        let r = p.entry.range.map_or(String::new(), |r| r.to_string());
        let paper = match p.paper {
            Some((a, b)) if a == b => number(a),
            Some((a, b)) => format!("{}–{}", number(a), number(b)),
            None => String::new(),
        };
        s += &row(&p.entry, &[r, paper]);
    }
    s += "\n## Choices\n\n\
          | id | definition | formula | reference | notes |\n\
          |---|---|---|---|---|\n";
    for e in CHOICES {
        s += &format!(
            "| `{}` | {} | {} | {} | {} |\n",
            e.id, e.definition, e.formula, e.reference, e.validity
        );
    }
    s += "\n## Quantities\n\n\
          | id | symbol | unit | definition | formula | reference | notes |\n\
          |---|---|---|---|---|---|---|\n";
    for e in QUANTITIES {
        s += &row(e, &[]);
    }
    s
}

/// A table row of `e` with `extra` cells after its unit.
fn row(e: &Entry, extra: &[String]) -> String {
    let mut cells = vec![format!("`{}`", e.id), e.symbol.into(), e.unit.into()];
    cells.extend(extra.iter().cloned());
    cells.extend([
        e.definition.into(),
        e.formula.into(),
        e.reference.into(),
        e.validity.into(),
    ]);
    let cells: Vec<String> = cells.iter().map(|c| c.replace('|', "\\|")).collect();
    format!("| {} |\n", cells.join(" | "))
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn ids_are_unique_and_ranges_well_formed() {
        let mut ids: Vec<&str> = entries().map(|e| e.id).collect();
        ids.sort();
        let n = ids.len();
        ids.dedup();
        assert_eq!(ids.len(), n, "duplicate ids");
        for p in PARAMETERS {
            let r = p.entry.range.expect("every parameter has a range");
            assert!(r.min < r.max, "{}", p.entry.id);
        }
        assert!(QUANTITIES.iter().chain(CHOICES).all(|e| e.range.is_none()));
    }

    #[test]
    fn check_names_the_field_and_its_range() {
        assert!(check("h0", MAX_H0_D).is_ok());
        let e = check("h0", 0.3).unwrap_err().to_string();
        assert_eq!(e, "invalid parameter h0 = 0.3: must lie in [0, 0.2] (d)");
        assert!(check("alpha", 0.0).is_err() && check("alpha", 1.0).is_ok());
        assert!(check("c0", f64::INFINITY).is_err() && check("c0", f64::NAN).is_err());
        assert!(check("nope", 1.0).is_err());
        let e = check("grain-e", 0.0).unwrap_err().to_string();
        assert_eq!(e, "invalid parameter grain-e = 0: must be > 0 Pa");
        let e = check("tol", 1.0).unwrap_err().to_string();
        assert_eq!(e, "invalid parameter tol = 1: must lie in [1e-10, 1)");
    }

    #[test]
    fn headers_carry_units() {
        assert_eq!(header("bulk_pa"), "bulk_pa [Pa]");
        assert_eq!(header("bulk_pa_std"), "bulk_pa_std [Pa]");
        assert_eq!(header("whatever"), "whatever");
    }
}
