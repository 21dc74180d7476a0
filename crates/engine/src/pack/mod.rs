//! Periodic packs of identical spheres (paper section 3.1).
//!
//! A [`Pack`] is the state before cementation: a cubic periodic cell, grain centres, and the
//! force-carrying contacts with their forces (from DEM, or from Hertz overlaps for imports).
//! Positions and lengths are in units of the grain radius R, forces in Ẽ_g R²
//! ([`crate::units`]); [`PackMeta`] carries the SI scales.

use crate::material::Grain;
use crate::units::Scales;
use serde::{Deserialize, Serialize};

/// One force-carrying contact before cementation.
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
pub struct Contact {
    /// Grain indices, `i < j`.
    pub i: u32,
    pub j: u32,
    /// Normal contact force F_N ≥ 0, in Ẽ_g R² (compressive positive).
    pub f_n: f64,
    /// Tangential contact force vector F_T (⊥ to the normal), in Ẽ_g R²; zero if unknown.
    pub f_t: [f64; 3],
}

/// Where a pack comes from and the physical scales it was made at.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct PackMeta {
    /// Assembly protocol: "A", "B", "C", "D", "L", or e.g. "lammps" for imports.
    pub protocol: String,
    /// Confining pressure at equilibrium, Pa.
    pub pressure_pa: f64,
    /// Grain radius R, m.
    pub radius_m: f64,
    /// Grain material of the DEM run.
    pub grain: Grain,
    /// Friction coefficient during assembly (dimensionless).
    pub friction_assembly: f64,
    /// Friction coefficient at the end of assembly (dimensionless).
    pub friction_final: f64,
    /// RNG seed of the assembly (0 if unknown).
    pub seed: u64,
    /// Program and version that made the pack, e.g. "cempack-dem 0.1.0" or "LAMMPS dump".
    pub generator: String,
    /// Free-form origin note (file name, paper state …).
    pub source: String,
}

impl PackMeta {
    /// Stiffness number κ = (Ẽ_g/P)^(2/3) (eq. 16).
    pub fn kappa(&self) -> f64 {
        self.grain.kappa(self.pressure_pa)
    }
    /// The SI scales of this pack.
    pub fn scales(&self) -> Scales {
        Scales {
            radius_m: self.radius_m,
            e_tilde_pa: self.grain.e_tilde_pa(),
        }
    }
}

/// A periodic cubic pack of N identical spheres of radius R (= 1 internally).
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct Pack {
    /// Cell side L, in R.
    pub cell: f64,
    /// Grain centres, in R, each coordinate in [0, cell).
    pub positions: Vec<[f64; 3]>,
    /// Force-carrying contacts (i < j), forces in Ẽ_g R².
    pub contacts: Vec<Contact>,
    /// Provenance and scales.
    pub meta: PackMeta,
}

impl Pack {
    /// Number of grains N.
    pub fn n(&self) -> usize {
        self.positions.len()
    }
    /// Solid fraction Φ = N (4/3)π R³ / L³, dimensionless.
    pub fn solid_fraction(&self) -> f64 {
        self.n() as f64 * 4.0 / 3.0 * std::f64::consts::PI / self.cell.powi(3)
    }
    /// Mean pressure from the contact forces, P = Σ_c F_c · r_c / (3V) (the virial), in Ẽ_g.
    /// Only the normal force contributes (F_T ⊥ r). Without contacts it is +0 (a fold from
    /// +0.0: `Sum` of an empty f64 iterator gives −0.0, which would print as "−0").
    pub fn pressure(&self) -> f64 {
        let s = self
            .contacts
            .iter()
            .map(|c| {
                let b = self.branch(c.i as usize, c.j as usize);
                c.f_n * (b[0] * b[0] + b[1] * b[1] + b[2] * b[2]).sqrt()
            })
            .fold(0.0, |acc, x| acc + x);
        s / (3.0 * self.cell.powi(3))
    }
    /// Minimum-image vector from grain `i` to grain `j`, in R.
    pub fn branch(&self, i: usize, j: usize) -> [f64; 3] {
        let (p, q) = (self.positions[i], self.positions[j]);
        let mut d = [0.0; 3];
        for k in 0..3 {
            let mut x = q[k] - p[k];
            x -= self.cell * (x / self.cell).round();
            d[k] = x;
        }
        d
    }
}

pub mod digest;
pub mod format;
pub mod lammps;
pub mod lattice;
pub mod neighbors;
mod replicate;

pub use digest::PackDigest;
pub use neighbors::{NeighborList, NeighborPair};
pub use replicate::replicate;

use crate::error::{Error, Result};
use std::path::Path;

/// Largest overlap two grains may have in a valid pack, in R (0.05 R = 2.5 % of d). Packs of
/// the paper have mean overlaps of 5·10⁻⁴ R at 100 kPa and ~10⁻² R at 10 MPa (state 8);
/// anything above this bound is a broken pack, not a compressed one.
pub const MAX_OVERLAP: f64 = 0.05;

/// Largest surface gap of a listed contact, in R: a force-carrying contact must touch
/// (a DEM contact list may include pairs that just separated by round-off).
pub const MAX_CONTACT_GAP: f64 = 1e-6;

/// Check a pack: finite numbers, positive cell wide enough for the minimum image, every
/// position in [0, L), contact indices in range with i < j, F_N ≥ 0, contacts touching, and
/// no overlap above [`MAX_OVERLAP`]. Errors name the grain or contact.
pub fn validate(pack: &Pack) -> Result<()> {
    check(pack).map_err(|why| Error::format("pack", why))
}

/// How a check's messages name grains: by 0-based index in the pack (`grain 3`), or by the
/// ids of the file the pack was read from (`atom 17`: a LAMMPS dump's `id` column, grain
/// k of the pack being the k-th smallest id).
#[derive(Clone, Copy)]
pub(crate) enum GrainNames<'a> {
    Index,
    Ids(&'a [u64]),
}

impl GrainNames<'_> {
    /// `grain 3` or `atom 17`.
    pub(crate) fn one(self, g: usize) -> String {
        match self {
            GrainNames::Index => format!("grain {g}"),
            GrainNames::Ids(ids) => format!("atom {}", ids[g]),
        }
    }
    /// `grains 3 and 5` or `atoms 17 and 40`.
    pub(crate) fn two(self, i: usize, j: usize) -> String {
        match self {
            GrainNames::Index => format!("grains {i} and {j}"),
            GrainNames::Ids(ids) => format!("atoms {} and {}", ids[i], ids[j]),
        }
    }
}

/// What is wrong with a pack: the message, and the grains it is about (0-based).
#[derive(Debug)]
pub(crate) struct Problem {
    pub why: String,
    pub grains: Vec<usize>,
}

impl From<String> for Problem {
    fn from(why: String) -> Problem {
        Problem {
            why,
            grains: Vec::new(),
        }
    }
}

/// [`validate`] with a plain message (the caller adds the place).
pub(crate) fn check(pack: &Pack) -> std::result::Result<(), String> {
    check_named(pack, GrainNames::Index).map_err(|p| p.why)
}

/// [`check`], naming grains as `names` says.
pub(crate) fn check_named(pack: &Pack, names: GrainNames) -> std::result::Result<(), Problem> {
    let l = pack.cell;
    if !(l.is_finite() && l > 0.0) {
        return Err(format!("cell side L = {l} must be finite and > 0").into());
    }
    for (g, p) in pack.positions.iter().enumerate() {
        for (k, &x) in p.iter().enumerate() {
            let axis = ["x", "y", "z"][k];
            let why = if !x.is_finite() {
                format!("{}: {axis} = {x} is not finite", names.one(g))
            } else if !(0.0..l).contains(&x) {
                format!(
                    "{}: {axis} = {x} lies outside the cell [0, {l})",
                    names.one(g)
                )
            } else {
                continue;
            };
            return Err(Problem {
                why,
                grains: vec![g],
            });
        }
    }
    let n = pack.n() as u32;
    for (k, c) in pack.contacts.iter().enumerate() {
        if c.i >= c.j || c.j >= n {
            return Err(format!(
                "contact {k}: grains ({}, {}) out of range or not i < j (N = {n})",
                c.i, c.j
            )
            .into());
        }
        let (i, j) = (c.i as usize, c.j as usize);
        if !(c.f_n.is_finite() && c.f_n >= 0.0) || c.f_t.iter().any(|x| !x.is_finite()) {
            return Err(format!("contact {k}: forces must be finite with F_N ≥ 0").into());
        }
        let b = pack.branch(i, j);
        let gap = (b[0] * b[0] + b[1] * b[1] + b[2] * b[2]).sqrt() - 2.0;
        if gap > MAX_CONTACT_GAP {
            return Err(Problem {
                why: format!(
                    "contact {k}: {} are {gap:.3e} R apart, not touching",
                    names.two(i, j)
                ),
                grains: vec![i, j],
            });
        }
    }
    if pack.n() > 1 {
        let nl = NeighborList::build(pack, 0.0).map_err(|e| e.to_string())?;
        if let Some(p) = nl.pairs.first().filter(|p| -p.gap > MAX_OVERLAP) {
            let (i, j) = (p.i as usize, p.j as usize);
            return Err(Problem {
                why: format!(
                    "{} overlap by {:.4} R (bound {MAX_OVERLAP} R)",
                    names.two(i, j),
                    -p.gap
                ),
                grains: vec![i, j],
            });
        }
    }
    Ok(())
}

/// Solid fractions Φ a pack of identical spheres may have, dimensionless: random packs lie in
/// 0.55–0.64 (the paper's states 0.577–0.638), cohesive loose ones lower, an FCC crystal at
/// 0.7405; below 0.35 or above 0.78 the file is not such a pack (most often its sizes are
/// read with the wrong meaning: a diameter taken for a radius multiplies Φ by 8).
pub const PLAUSIBLE_PHI: (f64, f64) = (0.35, 0.78);

/// Whether `pack` can be a mechanically stable pack of the kind the engine models: it has
/// force-carrying contacts (an unloaded pack has P = 0 and no stiffness to cement) and a
/// solid fraction within [`PLAUSIBLE_PHI`]. The reason names the quantity and, for Φ off by
/// a factor of 8, the likely cause (sizes read as diameters instead of radii, or back).
pub fn plausibility(pack: &Pack) -> std::result::Result<(), String> {
    let phi = pack.solid_fraction();
    let (lo, hi) = PLAUSIBLE_PHI;
    if !(lo..=hi).contains(&phi) {
        let hint = size_hint(phi).map_or(String::new(), |h| format!("; {h}"));
        return Err(format!(
            "solid fraction Φ = {phi:.4} lies far outside the packs of identical spheres \
             ({lo} to {hi}){hint}"
        ));
    }
    if pack.contacts.is_empty() {
        return Err(
            "no force-carrying contacts (pressure 0): not a pack in equilibrium under load".into(),
        );
    }
    Ok(())
}

/// For a solid fraction `phi` off by a factor of 8 from [`PLAUSIBLE_PHI`], the likely cause:
/// grain sizes read as diameters when they are radii, or the reverse.
pub(crate) fn size_hint(phi: f64) -> Option<String> {
    let ok = |x: f64| (PLAUSIBLE_PHI.0..=PLAUSIBLE_PHI.1).contains(&x);
    if ok(phi) {
        None
    } else if ok(phi * 8.0) {
        Some(format!(
            "radii twice as large give Φ = {:.4}: are the sizes radii read as diameters?",
            phi * 8.0
        ))
    } else if ok(phi / 8.0) {
        Some(format!(
            "radii half as large give Φ = {:.4}: are the sizes diameters read as radii?",
            phi / 8.0
        ))
    } else {
        None
    }
}

/// Load a pack from `path`, native (`.cpk`, sniffed by its magic) or LAMMPS text dump
/// (sniffed by a leading `ITEM:`), validated. Imported dumps get Hertz contact forces
/// from the overlaps ([`lammps`]); glass grains are assumed.
pub fn load(path: &Path) -> Result<Pack> {
    let bytes = std::fs::read(path).map_err(|e| Error::io(path.display(), e))?;
    decode(&bytes, &path.display().to_string())
}

/// Decode the bytes of a pack file read from `place` (named in errors), native or LAMMPS
/// text dump, as [`load`] does.
pub fn decode(bytes: &[u8], place: &str) -> Result<Pack> {
    let place = place.to_string();
    if format::is_native(bytes) {
        format::decode_from(bytes, &place)
    } else if bytes.trim_ascii_start().starts_with(b"ITEM:") {
        let text = std::str::from_utf8(bytes)
            .map_err(|e| Error::format(&place, format!("LAMMPS dump is not UTF-8 text: {e}")))?;
        lammps::import(text, &place, &lammps::ImportOptions::default())
    } else {
        Err(Error::format(
            &place,
            "neither a cempack pack (magic CEMPACK) nor a LAMMPS text dump (ITEM: …)",
        ))
    }
}

/// Hertz normal force of an overlap `h` (in R) between identical spheres, in Ẽ_g R²:
/// F_N = (Ẽ_g √d / 3) h^{3/2} with d = 2 (docs/dem.md, "Contact law").
pub fn hertz_force(h: f64) -> f64 {
    std::f64::consts::SQRT_2 / 3.0 * h.max(0.0).powf(1.5)
}

/// Contacts of `pack` rebuilt from its geometry: every overlapping pair (gap < 0) with the
/// Hertz normal force of its overlap ([`hertz_force`]) and F_T = 0, sorted by (i, j).
pub fn hertz_contacts(pack: &Pack) -> Result<Vec<Contact>> {
    let nl = NeighborList::build(pack, 0.0)?;
    let mut v: Vec<Contact> = nl
        .pairs
        .iter()
        .filter(|p| p.gap < 0.0)
        .map(|p| Contact {
            i: p.i,
            j: p.j,
            f_n: hertz_force(-p.gap),
            f_t: [0.0; 3],
        })
        .collect();
    v.sort_by_key(|c| (c.i, c.j));
    Ok(v)
}

/// Validate and save `pack` to `path` in the native format, atomically (a temporary file in
/// the same directory, then a rename).
pub fn save(pack: &Pack, path: &Path) -> Result<()> {
    check(pack).map_err(|why| Error::format(path.display(), why))?;
    let bytes = format::encode(pack)?;
    let dir = match path.parent() {
        Some(d) if !d.as_os_str().is_empty() => d,
        _ => Path::new("."),
    };
    let io = |e: std::io::Error| Error::io(path.display(), e);
    let mut tmp = tempfile::NamedTempFile::new_in(dir).map_err(io)?;
    std::io::Write::write_all(&mut tmp, &bytes).map_err(io)?;
    #[cfg(unix)]
    {
        use std::os::unix::fs::PermissionsExt;
        let perm = std::fs::Permissions::from_mode(0o644);
        tmp.as_file().set_permissions(perm).map_err(io)?;
    }
    tmp.as_file().sync_all().map_err(io)?;
    tmp.persist(path).map_err(|e| io(e.error))?;
    Ok(())
}
