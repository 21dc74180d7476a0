//! The checks of a pack against the scenario evaluated on it: the grain a pack file
//! states is the scenario's, and the packs of one sample set are samples of one material
//! and state.

use crate::pack::{Pack, PackMeta};
use crate::scenario::Scenario;
use std::path::Path;

/// A pack file's metadata names the grain it was made (or imported) with; a scenario on it
/// must use that grain, so that a modulus the file states is never replaced by a default.
/// (The shipped states are glass packs whose grain may be varied: their geometry is taken
/// at the same stiffness number κ, see docs/formats.md.)
pub(super) fn check_grain(sc: &Scenario, sample: usize, pack: &Pack) -> crate::Result<()> {
    let Some(path) = sc.source.files().get(sample).or(sc.source.files().first()) else {
        return Ok(());
    };
    let (want, have) = (pack.meta.grain, sc.materials.grain);
    if want == have {
        return Ok(());
    }
    Err(crate::Error::format(
        path.display(),
        format!(
            "the pack was made with grain E_g = {} Pa, ν_g = {}, {} kg/m³; the scenario asks \
             for E_g = {} Pa, ν_g = {}, {} kg/m³: drop the grain flags (the pack's grain is \
             then used) or re-import the pack with the grain meant",
            want.young_pa,
            want.poisson,
            want.density_kg_m3,
            have.young_pa,
            have.poisson,
            have.density_kg_m3
        ),
    ))
}

/// Two packs of one sample set ([`crate::scenario::PackSource::Files`]) must be samples of one thing: the
/// same grain (material and radius: the units of every modulus), the same assembly
/// protocol, and confining pressures within [`crate::scenario::SET_PRESSURE_SPREAD`] (the state).
/// A mixed set is refused naming both files and what differs.
pub(super) fn check_same_state(
    first: (&Path, &PackMeta),
    other: (&Path, &PackMeta),
) -> crate::Result<()> {
    let ((f0, m0), (f1, m1)) = (first, other);
    let differs = if m0.grain != m1.grain {
        Some(format!(
            "grain E_g = {} Pa, ν_g = {}, {} kg/m³ against E_g = {} Pa, ν_g = {}, {} kg/m³",
            m1.grain.young_pa,
            m1.grain.poisson,
            m1.grain.density_kg_m3,
            m0.grain.young_pa,
            m0.grain.poisson,
            m0.grain.density_kg_m3
        ))
    } else if m0.radius_m != m1.radius_m {
        Some(format!(
            "grain radius {} m against {} m",
            m1.radius_m, m0.radius_m
        ))
    } else if m0.protocol != m1.protocol {
        Some(format!(
            "protocol {:?} against {:?}",
            m1.protocol, m0.protocol
        ))
    } else if (m1.pressure_pa - m0.pressure_pa).abs()
        > crate::scenario::SET_PRESSURE_SPREAD * m0.pressure_pa.abs().max(m1.pressure_pa.abs())
    {
        Some(format!(
            "confining pressure {} Pa against {} Pa (more than {} % apart)",
            m1.pressure_pa,
            m0.pressure_pa,
            crate::scenario::SET_PRESSURE_SPREAD * 100.0
        ))
    } else {
        None
    };
    match differs {
        None => Ok(()),
        Some(what) => Err(crate::Error::format(
            f1.display(),
            format!(
                "not a sample of the same material and state as {}: {what}; a sample set \
                 holds packs of one state",
                f0.display()
            ),
        )),
    }
}

/// Read every pack of `sc`'s sample set (or its one pack file) and check each as an
/// evaluation would: readable and plausible, of the scenario's grain, and of the first
/// pack's material and state. A client that changes a scenario's source checks it here
/// first, so that a bad pack is refused before the scenario changes.
pub fn check_packs(sc: &Scenario) -> crate::Result<()> {
    let files = sc.source.files();
    let mut first: Option<PackMeta> = None;
    for k in 0..files.len() {
        let (pack, _) = sc.source.read(k)?;
        check_grain(sc, k, &pack)?;
        match &first {
            None => first = Some(pack.meta),
            Some(m0) => check_same_state((&files[0], m0), (&files[k], &pack.meta))?,
        }
    }
    Ok(())
}
