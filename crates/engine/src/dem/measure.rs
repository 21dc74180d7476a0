//! Pack statistics of Table 1: Φ, z, rattler fraction x0 and z* = z/(1 − x0) (eq. 17).
//!
//! Rattlers: grains with fewer than 2 force-carrying contacts, removed repeatedly, then only
//! the largest connected cluster kept — the network module's rule
//! ([`crate::network::prune::prune`]), applied to force-carrying contacts instead of bonds
//! (docs/dem.md, "Pack statistics").

use crate::pack::Pack;

/// Φ, z (all grains), x0 and z* of a pack.
#[derive(Clone, Copy, Debug, Default, PartialEq, serde::Serialize, serde::Deserialize)]
pub struct PackStats {
    /// Solid fraction.
    pub phi: f64,
    /// Force-carrying contacts per grain, 2 N_c / N.
    pub z: f64,
    /// Rattler fraction x0.
    pub x0: f64,
    /// Coordination number of the non-rattlers, 2 N_c' / (N (1 − x0)).
    pub z_star: f64,
}

/// Table-1 statistics of `pack` (contacts with F_N > 0 carry force).
pub fn stats(pack: &Pack) -> PackStats {
    let n = pack.n();
    let c: Vec<(u32, u32)> = pack
        .contacts
        .iter()
        .filter(|c| c.f_n > 0.0)
        .map(|c| (c.i, c.j))
        .collect();
    let kept = crate::network::prune::prune(n, &c);
    let nk = kept.iter().filter(|&&k| k).count();
    let ck = c
        .iter()
        .filter(|&&(i, j)| kept[i as usize] && kept[j as usize])
        .count();
    PackStats {
        phi: pack.solid_fraction(),
        z: 2.0 * c.len() as f64 / n.max(1) as f64,
        x0: 1.0 - nk as f64 / n.max(1) as f64,
        z_star: if nk > 0 {
            2.0 * ck as f64 / nk as f64
        } else {
            0.0
        },
    }
}
