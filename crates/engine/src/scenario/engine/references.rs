//! The solves on one pack besides the cemented network's: the reference moduli a scenario
//! asks for (uncemented, stiff cement, rigid punch, c0 sensitivity), each one more solve.

use super::PackEntry;
use crate::material::Materials;
use crate::network::BondNetwork;
use crate::scenario::{SampleValues, Scenario};
use crate::solver::{self, Solution, SolveOptions};
use std::sync::atomic::AtomicBool;

impl PackEntry {
    /// The SI scales of `sc` on this pack. Bond stiffnesses are in units of the
    /// *scenario's* Ẽ_g (bond_stiffness works with Ẽ_g = 1 for `sc.materials`), so moduli
    /// convert with that Ẽ_g, not the pack's. The pack keeps its geometry (contact radii
    /// from its own forces/overlaps); the Reuss bound is independent of the force scale
    /// (K^R ∝ P²/Σ F²/k).
    pub(super) fn scales(&self, sc: &Scenario) -> crate::units::Scales {
        crate::units::Scales {
            radius_m: self.pack.meta.radius_m,
            e_tilde_pa: sc.materials.grain.e_tilde_pa(),
        }
    }

    /// The moduli solve of the cemented network `net`, warm-started from the previous
    /// solution on this pack (reusing its topology when only stiffnesses moved); the
    /// solver's note and a convergence warning go to `notes`.
    pub(super) fn solve_cemented(
        &mut self,
        net: &BondNetwork,
        opts: &SolveOptions,
        cancel: Option<&AtomicBool>,
        notes: &mut Vec<String>,
    ) -> crate::Result<Solution> {
        let sol = solver::solve_reusing(net, opts, self.warm.as_ref(), &mut self.topology, cancel)?;
        if let Some(n) = &sol.report.note {
            notes.push(n.clone());
        }
        if !sol.report.converged {
            notes.push(format!(
                "the solver stopped at relative residual {:.1e} above tol {:.0e}",
                sol.report.rel_residual, opts.tol
            ));
        }
        Ok(sol)
    }

    /// The reference moduli `sc` asks for (uncemented, stiff cement, rigid punch, c0
    /// sensitivity), each one more solve on this pack, written into `v` in Pa.
    pub(super) fn references(
        &mut self,
        sc: &Scenario,
        net: &BondNetwork,
        opts: &SolveOptions,
        cancel: Option<&AtomicBool>,
        v: &mut SampleValues,
        notes: &mut Vec<String>,
    ) -> crate::Result<()> {
        let scales = self.scales(sc);
        let pa = |m: f64| scales.modulus_pa(m);
        if sc.references.uncemented {
            let (k0, g0) = self.uncemented_moduli(&sc.materials, opts, cancel, notes)?;
            v.bulk_uncemented_pa = Some(pa(k0));
            v.shear_uncemented_pa = Some(pa(g0));
        }
        if sc.references.rigid {
            // Fig. 14's reference: the same bond model with the stiff cement.
            let stiff = sc.materials.with_stiff_cement();
            let model = sc.model.build();
            let (sn, _) = self.builder.build_cancellable(
                sc.morphology,
                &stiff,
                model.as_ref(),
                sc.c0,
                cancel,
            )?;
            let s = solver::solve(&sn, opts, None, cancel)?;
            v.bulk_stiff_cement_pa = Some(pa(s.iso.bulk));
            v.shear_stiff_cement_pa = Some(pa(s.iso.shear));
        }
        if sc.references.rigid_punch {
            let rigid = restiffen(net, |b| {
                let r = crate::bond::rigid_punch(&sc.materials, b.a, sc.c0);
                (r.kn, r.kt, r.kr, r.kp)
            });
            let s = solver::solve(&rigid, opts, None, cancel)?;
            v.bulk_rigid_punch_pa = Some(pa(s.iso.bulk));
            v.shear_rigid_punch_pa = Some(pa(s.iso.shear));
            v.bulk_rigid_pa = v.bulk_rigid_punch_pa;
            v.shear_rigid_pa = v.shear_rigid_punch_pa;
        }
        if sc.references.c0_sensitivity {
            let with = |c0: f64| {
                restiffen(net, |b| {
                    let angular = |k| crate::bond::angular_stiffness(c0, b.a, k);
                    (b.kn, b.kt, angular(b.kn), angular(b.kt))
                })
            };
            let s1 = solver::solve(&with(1.0), opts, None, cancel)?;
            let s0 = solver::solve(&with(0.0), opts, None, cancel)?;
            let r = |a: f64, b: f64| (b > 0.0).then(|| a / b);
            v.k1_over_k0c = r(s1.iso.bulk, s0.iso.bulk);
            v.g1_over_g0c = r(s1.iso.shear, s0.iso.shear);
        }
        Ok(())
    }

    /// Uncemented K0, G0 (Ẽ_g) of this pack with the grain of `materials`: solved once per
    /// grain material and kept.
    pub(super) fn uncemented_moduli(
        &mut self,
        materials: &Materials,
        opts: &SolveOptions,
        cancel: Option<&AtomicBool>,
        notes: &mut Vec<String>,
    ) -> crate::Result<(f64, f64)> {
        let key = (
            materials.grain.young_pa.to_bits(),
            materials.grain.poisson.to_bits(),
        );
        if let Some(&kg) = self.uncemented.get(&key) {
            return Ok(kg);
        }
        let cn = crate::network::contact_network(&self.pack, materials);
        let s0 = solver::solve(&cn, opts, None, cancel)?;
        if let Some(n) = &s0.report.note {
            notes.push(format!("uncemented reference: {n}"));
        }
        let kg = (s0.iso.bulk, s0.iso.shear);
        self.uncemented.insert(key, kg);
        self.uncemented_solution = Some(super::forces::UncementedSolve {
            key,
            net: std::sync::Arc::new(cn),
            sol: s0,
            tol: opts.tol,
        });
        Ok(kg)
    }
}

/// The same network with stiffnesses from `f(bond) = (k_n, k_t, k_r, k_p)`.
fn restiffen(
    net: &BondNetwork,
    f: impl Fn(&crate::network::Bond) -> (f64, f64, f64, f64),
) -> BondNetwork {
    let mut n = net.clone();
    for b in &mut n.bonds {
        (b.kn, b.kt, b.kr, b.kp) = f(b);
    }
    n
}
