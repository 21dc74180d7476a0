//! Periodic cubic lattices of identical spheres (SC, BCC, FCC): analytic test packs with
//! known neighbour counts (6, 8, 12) and known gaps, for this crate's tests and the solver's.

use super::{Pack, PackMeta};
use crate::error::{Error, Result};
use crate::material::Grain;

/// Lattice type.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Lattice {
    /// Simple cubic: 6 nearest neighbours at s, 12 next at s√2.
    Sc,
    /// Body-centred cubic: 8 nearest at s, 6 next at 2s/√3.
    Bcc,
    /// Face-centred cubic: 12 nearest at s, 6 next at s√2.
    Fcc,
}

impl Lattice {
    /// Nearest-neighbour count.
    pub fn coordination(self) -> usize {
        match self {
            Lattice::Sc => 6,
            Lattice::Bcc => 8,
            Lattice::Fcc => 12,
        }
    }
    /// Ratio of the second-neighbour distance to the nearest-neighbour distance.
    pub fn second_over_first(self) -> f64 {
        match self {
            Lattice::Sc | Lattice::Fcc => std::f64::consts::SQRT_2,
            Lattice::Bcc => 2.0 / 3f64.sqrt(),
        }
    }
    fn basis(self) -> &'static [[f64; 3]] {
        match self {
            Lattice::Sc => &[[0.0, 0.0, 0.0]],
            Lattice::Bcc => &[[0.0, 0.0, 0.0], [0.5, 0.5, 0.5]],
            Lattice::Fcc => &[
                [0.0, 0.0, 0.0],
                [0.5, 0.5, 0.0],
                [0.5, 0.0, 0.5],
                [0.0, 0.5, 0.5],
            ],
        }
    }
    /// Cubic lattice constant for nearest-neighbour distance `s`.
    fn constant(self, s: f64) -> f64 {
        match self {
            Lattice::Sc => s,
            Lattice::Bcc => 2.0 * s / 3f64.sqrt(),
            Lattice::Fcc => s * std::f64::consts::SQRT_2,
        }
    }
}

/// A periodic pack of `cells`³ unit cells of `lattice` with nearest-neighbour centre distance
/// `spacing` (in R; 2 = touching, < 2 = overlapping by 2 − spacing), shifted by `offset`
/// (in R, wrapped into the cell). Contacts: overlapping pairs with Hertz forces.
pub fn lattice_pack(
    lattice: Lattice,
    cells: usize,
    spacing: f64,
    offset: [f64; 3],
) -> Result<Pack> {
    if !(spacing.is_finite() && spacing > 1.9) || cells == 0 {
        return Err(Error::param(
            "spacing",
            spacing,
            "must be > 1.9 R with ≥ 1 cell",
        ));
    }
    let a = lattice.constant(spacing);
    let cell = a * cells as f64;
    let mut positions = Vec::new();
    for ix in 0..cells {
        for iy in 0..cells {
            for iz in 0..cells {
                for b in lattice.basis() {
                    let p = [ix as f64 + b[0], iy as f64 + b[1], iz as f64 + b[2]];
                    positions.push(std::array::from_fn(|k| {
                        let x = (p[k] * a + offset[k]).rem_euclid(cell);
                        if x >= cell { 0.0 } else { x }
                    }));
                }
            }
        }
    }
    let mut pack = Pack {
        cell,
        positions,
        contacts: Vec::new(),
        meta: PackMeta {
            protocol: format!("{lattice:?} lattice"),
            pressure_pa: 0.0,
            radius_m: 5e-5,
            grain: Grain::GLASS,
            friction_assembly: 0.0,
            friction_final: 0.0,
            seed: 0,
            generator: format!("cempack {} lattice", env!("CARGO_PKG_VERSION")),
            source: format!("{cells}³ cells, spacing {spacing} R"),
        },
    };
    pack.contacts = super::hertz_contacts(&pack)?;
    pack.meta.pressure_pa = pack.meta.scales().modulus_pa(pack.pressure());
    Ok(pack)
}
