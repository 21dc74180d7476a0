//! What clients draw beside a report, computed by the engine: the coordination number
//! against the bonding range of a pack (z(h), Fig. 5a) and the traction under one bond of a
//! scenario (the slab model of section 4).

use super::{NetworkView, Scenario};
use crate::bond::slab::SlabSolver;
use crate::bond::{Shape, coating_radius_contact};
use crate::network::Morphology;
use crate::network::stats::z_curve_d;

impl NetworkView {
    /// z(h) of Fig. 5a: the coordination number of all grains (before pruning) for each
    /// bonding range h in `h0_d` (in d, as the h0 flag; up to the neighbour list's reach,
    /// 0.2 d), as points (h/d, z).
    pub fn z_of_h(&self, h0_d: &[f64]) -> Vec<(f64, f64)> {
        z_curve_d(&self.neighbors, h0_d)
    }
}

/// The normal traction under one bond, from the slab model of section 4 on a ring mesh
/// kept between calls (the mesh and its influence matrix are the costly part).
pub struct BondTraction {
    solver: SlabSolver,
}

impl BondTraction {
    /// A traction solver on `rings` rings of the slab's graded mesh.
    pub fn new(rings: usize) -> BondTraction {
        BondTraction {
            solver: SlabSolver::new(rings),
        }
    }

    /// Normal traction p(ρ) under a bond of scenario `s`'s radius between two grains that
    /// touch at one point (γ = 0: a bridging bond of radius α = a/R at a contact, or a
    /// coating bond with a₀ of eq. 15), at the rings' nodes: points (ρ = r/a, p), p in the
    /// normalisation of the slab equation (unit relative approach, p / (Ẽ_g δ/a)).
    pub fn at_contact(&self, s: &Scenario) -> Vec<(f64, f64)> {
        let alpha = match s.morphology {
            Morphology::Bridging { alpha, .. } => alpha,
            Morphology::Coating { delta } => coating_radius_contact(delta),
        };
        let beta = s.materials.beta_n(alpha);
        let p = self.solver.traction(beta, Shape::Gamma(0.0));
        self.solver.mesh().nodes.iter().copied().zip(p).collect()
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_traction_under_a_bond_is_compressive_inside_the_bond() {
        let p = BondTraction::new(40).at_contact(&Scenario::default());
        assert_eq!(p.len(), 40);
        // ρ increases inside (0, 1) and the traction is compressive everywhere.
        assert!(p.windows(2).all(|w| w[0].0 < w[1].0) && p[0].0 > 0.0 && p[p.len() - 1].0 < 1.0);
        assert!(p.iter().all(|&(_, v)| v > 0.0));
        // A coating bond at a contact has the radius a₀ of eq. 15.
        let coating = Scenario {
            morphology: Morphology::Coating { delta: 0.01 },
            ..Scenario::default()
        };
        let c = BondTraction::new(40).at_contact(&coating);
        assert_ne!(c, p);
    }
}
