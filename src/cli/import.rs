//! `cempack import`: convert a LAMMPS text dump into a native pack file.

use crate::error::{Error, Result};
use crate::material::Grain;
use crate::pack::{self, lammps};
use clap::Args;
use std::path::PathBuf;

/// Import a LAMMPS text dump (periodic cubic box, identical spheres, SI units) into the
/// native `.cpk` format. Contacts are the overlapping pairs, with Hertz normal forces
/// F_N = (Ẽ_g √d/3) h^{3/2} computed from the overlaps h; tangential forces are set to zero.
#[derive(Debug, Args)]
pub struct ImportArgs {
    /// The LAMMPS dump (`ITEM: ATOMS id … x y z radius …`; the last snapshot is used).
    pub dump: PathBuf,
    /// Output pack file (native format, written atomically).
    #[arg(long)]
    pub out: PathBuf,
    /// Grain Young modulus E_g, Pa (sets Ẽ_g, hence forces in N and pressure in Pa).
    #[arg(long, default_value_t = Grain::GLASS.young_pa)]
    pub grain_e: f64,
    /// Grain Poisson ratio ν_g (dimensionless).
    #[arg(long, default_value_t = Grain::GLASS.poisson)]
    pub grain_nu: f64,
    /// Friction coefficient of the assembly, recorded in the metadata (dimensionless).
    #[arg(long, default_value_t = 0.3)]
    pub friction: f64,
    /// RNG seed of the assembly, recorded in the metadata (0 = unknown).
    #[arg(long, default_value_t = 0)]
    pub seed: u64,
}

/// Run `cempack import`.
pub fn run(a: ImportArgs) -> Result<()> {
    let grain = Grain {
        young_pa: a.grain_e,
        poisson: a.grain_nu,
        ..Grain::GLASS
    };
    grain.validate()?;
    if !(a.friction.is_finite() && a.friction >= 0.0) {
        return Err(Error::param(
            "friction",
            a.friction,
            "must be finite and ≥ 0",
        ));
    }
    let text = std::fs::read_to_string(&a.dump).map_err(|e| Error::io(a.dump.display(), e))?;
    let opts = lammps::ImportOptions {
        grain,
        friction: a.friction,
        seed: a.seed,
    };
    let p = lammps::import(&text, &a.dump.display().to_string(), &opts)?;
    pack::plausibility(&p).map_err(|why| Error::format(a.dump.display(), why))?;
    pack::save(&p, &a.out)?;
    let nl = pack::NeighborList::build(&p, 0.0)?;
    println!(
        "{}: {} grains, cell {:.4} R, Φ = {:.4}, {} contacts (z = {:.3}), max overlap {:.3e} R, P = {}",
        a.out.display(),
        p.n(),
        p.cell,
        p.solid_fraction(),
        p.contacts.len(),
        nl.z_at(0.0),
        nl.max_overlap(),
        pressure_text(p.meta.pressure_pa)
    );
    println!(
        "contact forces: Hertz normal forces from the overlaps; tangential forces unknown, set to 0"
    );
    Ok(())
}

/// The confining pressure P (Pa) as printed by `cempack import`: `0 Pa` when there is no
/// contact force (either sign of zero), else four significant digits, e.g. `9.9830e4 Pa`.
pub fn pressure_text(p_pa: f64) -> String {
    if p_pa == 0.0 {
        "0 Pa".to_string()
    } else {
        format!("{p_pa:.4e} Pa")
    }
}
