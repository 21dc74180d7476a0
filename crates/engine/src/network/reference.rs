//! The uncemented reference network (paper section 4: K0, G0).

use super::prune::prune;
use super::{Bond, BondNetwork};
use crate::bond::{self, BondGeometry};
use crate::material::Materials;
use crate::pack::Pack;

/// The uncemented reference: force-carrying contacts (F_N > 0) of `pack`, pruned, with
/// Hertz-Mindlin stiffnesses k_n = Ẽ_g b, k_t = E*_g b (docs/bond-model.md), k_r = k_p = 0;
/// in internal units k_n = b, k_t = (E*_g/Ẽ_g) b, and `a` = b.
pub fn contact_network(pack: &Pack, materials: &Materials) -> BondNetwork {
    let force: Vec<_> = pack.contacts.iter().filter(|c| c.f_n > 0.0).collect();
    let edges: Vec<(u32, u32)> = force.iter().map(|c| (c.i, c.j)).collect();
    let kept = prune(pack.n(), &edges);
    let ratio = materials.e_star_over_e_tilde();
    let bonds = force
        .iter()
        .filter(|c| kept[c.i as usize] && kept[c.j as usize])
        .map(|c| {
            let b = bond::hertz_radius_from_force(c.f_n);
            Bond {
                i: c.i,
                j: c.j,
                branch: pack.branch(c.i as usize, c.j as usize),
                geometry: BondGeometry::Contact { b },
                a: b,
                kn: b,
                kt: ratio * b,
                kr: 0.0,
                kp: 0.0,
                f_n: c.f_n,
                f_t: c.f_t,
                extrapolated: false,
            }
        })
        .collect();
    BondNetwork {
        n_grains: pack.n(),
        cell: pack.cell,
        kept,
        bonds,
    }
}
