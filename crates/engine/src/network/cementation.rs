//! Cementation: from a pack and its neighbour list to a pruned [`BondNetwork`]
//! (docs/bond-model.md, "Reading the paper"; paper sections 2.6, 3.2).
//!
//! * Bridging (α, h0): every pair with surface gap h < h0 gets a cylinder of radius a = αR;
//!   contacts (h ≤ 0, or listed in the pack) always do. A contact whose Hertz radius
//!   b ≥ a is already bonded over radius b: it is a rigid punch of radius b (δ = 1, a := b,
//!   [`crate::bond::effective_radius`]).
//! * Coating (Δ): pairs with h < 2Δ, radius from eq. (14); contacts get a₀ of eq. (15),
//!   with the same b ≥ a rule.
//!
//! Contacts take b from their DEM normal force, b = (3F_N R/(4Ẽ_g))^{1/3}; a pair that
//! overlaps but is not in the pack's contact list takes b = √(Rh/2) from its overlap.
//!
//! [`NetworkBuilder`] keeps the candidate list (from the neighbour list) and the last
//! geometry, so that changing only materials, bond model or c0 recomputes stiffnesses on the
//! same topology, and changing h0, α or Δ takes a prefix of the sorted list without a search.

use super::prune::{prune, removed_fraction};
use super::saturation as sat;
use super::stats::{NetworkStats, bond_kinds, stiffness_summary, z_curve_d};
use super::{Bond, BondNetwork, Morphology};
use crate::bond::{self, BondGeometry, BondModel};
use crate::error::{Error, Result};
use crate::material::Materials;
use crate::pack::{NeighborList, Pack};
use rayon::prelude::*;
use std::sync::atomic::{AtomicBool, Ordering};
use std::time::Instant;

mod candidates;
mod curve;
use candidates::Candidate;
pub use curve::CurvePoint;

/// Largest coating thickness Δ accepted, in R (pairwise saturation exact below 0.155 R).
pub const MAX_DELTA: f64 = 0.15;

/// The geometry of one morphology: everything but the stiffnesses.
#[derive(Clone, Debug)]
struct Geometry {
    morphology: Morphology,
    /// Kept bonds (stiffnesses zero until filled) and their nominal cement radii.
    bonds: Vec<Bond>,
    radii: Vec<f64>,
    kept: Vec<bool>,
    n_unpruned: usize,
    saturation: f64,
    saturation_b: f64,
    saturation_b_direct: Option<f64>,
}

/// The saturation with overlapping bridges counted once ([`NetworkBuilder::saturation_union`]).
#[derive(Clone, Copy, Debug, PartialEq, serde::Serialize)]
pub struct UnionSaturation {
    /// Union cement volume / pore volume, dimensionless.
    pub saturation: f64,
    /// Its Monte Carlo standard error, dimensionless.
    pub std_error: f64,
    /// Bridges sampled (those that may meet another).
    pub n_sampled: usize,
}

/// Builds networks on one pack, caching topology between calls.
#[derive(Clone, Debug)]
pub struct NetworkBuilder {
    n_grains: usize,
    cell: f64,
    cap: f64,
    cands: Vec<Candidate>,
    n_contacts: usize,
    x0: f64,
    power_law: Option<sat::PowerLaw>,
    geometry: Option<Geometry>,
}

impl NetworkBuilder {
    /// Prepare the candidates of `pack` from `neighbors` (built on the same pack).
    pub fn new(pack: &Pack, neighbors: &NeighborList) -> Result<NetworkBuilder> {
        if neighbors.cap < crate::pack::MAX_CONTACT_GAP {
            return Err(Error::param(
                "neighbour cap",
                neighbors.cap,
                "must be ≥ the largest contact gap (1e-6 R) so that every contact is a candidate",
            ));
        }
        if neighbors.n_grains != pack.n() {
            return Err(Error::param(
                "neighbours",
                neighbors.n_grains,
                &format!("neighbour list is for a different pack (N = {})", pack.n()),
            ));
        }
        let cands = candidates::sorted(pack, neighbors);
        let n_contacts = cands.iter().take_while(|c| c.b.is_some()).count();
        let force_edges: Vec<(u32, u32)> = pack
            .contacts
            .iter()
            .filter(|c| c.f_n > 0.0)
            .map(|c| (c.i, c.j))
            .collect();
        let x0 = removed_fraction(&prune(pack.n(), &force_edges));
        let z_c = 2.0 * n_contacts as f64 / pack.n().max(1) as f64;
        // (B.3) over the paper's range of bonding distances, h0 from 10⁻³ d to 0.1 d.
        let hs: Vec<f64> = (0..=20)
            .map(|k| 1e-3 * 100f64.powf(k as f64 / 20.0))
            .collect();
        let samples: Vec<(f64, f64)> = z_curve_d(neighbors, &hs)
            .into_iter()
            .map(|(h, z)| (2.0 * h, z - z_c))
            .collect();
        Ok(NetworkBuilder {
            n_grains: pack.n(),
            cell: pack.cell,
            cap: neighbors.cap,
            cands,
            n_contacts,
            x0,
            power_law: sat::fit_power_law(&samples),
            geometry: None,
        })
    }

    /// Rattler fraction x₀ of the force-carrying contact network (section 3.1).
    pub fn x0(&self) -> f64 {
        self.x0
    }

    /// The (B.3) power law fitted on this pack (h in R), if z(h) rises above z_c.
    pub fn power_law(&self) -> Option<sat::PowerLaw> {
        self.power_law
    }

    /// Build (or update) the network for these parameters, with its statistics.
    pub fn build(
        &mut self,
        morphology: Morphology,
        materials: &Materials,
        model: &dyn BondModel,
        c0: f64,
    ) -> Result<(BondNetwork, NetworkStats)> {
        self.build_cancellable(morphology, materials, model, c0, None)
    }

    /// [`NetworkBuilder::build`] with the bond stiffnesses computed on every thread of the
    /// rayon pool, [`STIFFNESS_BATCH`] bonds at a time; `cancel` is polled before each batch
    /// and a raised flag returns [`Error::Cancelled`] (the slab model takes seconds per
    /// network: a superseded build stops within one batch).
    pub fn build_cancellable(
        &mut self,
        morphology: Morphology,
        materials: &Materials,
        model: &dyn BondModel,
        c0: f64,
        cancel: Option<&AtomicBool>,
    ) -> Result<(BondNetwork, NetworkStats)> {
        let t0 = Instant::now();
        materials.validate()?;
        crate::catalogue::Param::C0.check(c0)?;
        if self.geometry.as_ref().map(|g| g.morphology) != Some(morphology) {
            self.geometry = Some(self.geometry_of(morphology)?);
        }
        let g = self.geometry.as_ref().expect("geometry just built");
        let mut bonds = g.bonds.clone();
        let (n_extrapolated, n_b_exceeds_a) =
            fill_stiffnesses(&mut bonds, &g.radii, model, materials, c0, cancel)?;
        let net = BondNetwork {
            n_grains: self.n_grains,
            cell: self.cell,
            kept: g.kept.clone(),
            bonds,
        };
        let (kn, kt, kn_r2_ratio, kt_r2_ratio, a_mean) = stiffness_summary(&net.bonds);
        let (n_contact_bonds, n_gap_bonds) = bond_kinds(&net);
        let n = self.n_grains.max(1) as f64;
        let stats = NetworkStats {
            n_grains: self.n_grains,
            n_kept: net.n_kept(),
            x0: self.x0,
            x1: net.x1(),
            z: net.z(),
            z_star: net.z_star(),
            z_c: 2.0 * self.n_contacts as f64 / n,
            z_unpruned: 2.0 * g.n_unpruned as f64 / n,
            n_bonds: net.bonds.len(),
            n_contact_bonds,
            n_gap_bonds,
            n_b_exceeds_a,
            n_extrapolated,
            saturation: g.saturation,
            saturation_appendix_b: g.saturation_b,
            saturation_appendix_b_direct: g.saturation_b_direct,
            power_law_m: self.power_law.map(|p| p.m),
            kt_over_kn: if kn.mean > 0.0 {
                kt.mean / kn.mean
            } else {
                0.0
            },
            kn_mean_egr: kn.mean,
            kt_mean_egr: kt.mean,
            kn_r2_ratio,
            kt_r2_ratio,
            kn,
            kt,
            a_mean,
            phi: self.n_grains as f64 * 4.0 / 3.0 * std::f64::consts::PI / self.cell.powi(3),
            time_ms: t0.elapsed().as_secs_f64() * 1e3,
        };
        Ok((net, stats))
    }

    /// Saturation of the last built morphology with overlapping cement counted once
    /// ([`sat::union_volume`]; bridging: every bridge before pruning, as `saturation`).
    /// Coating's pairwise value is already exact below Δ = 0.155 R ([`MAX_DELTA`]) and is
    /// returned as it is. None before the first build.
    pub fn saturation_union(&self) -> Option<UnionSaturation> {
        let g = self.geometry.as_ref()?;
        let pore = sat::pore_volume(self.n_grains, self.cell);
        let Morphology::Bridging { alpha, .. } = g.morphology else {
            return Some(UnionSaturation {
                saturation: g.saturation,
                std_error: 0.0,
                n_sampled: 0,
            });
        };
        let bridges: Vec<sat::Bridge> = self.cands[..g.n_unpruned]
            .iter()
            .map(|c| sat::Bridge {
                i: c.i,
                j: c.j,
                branch: c.branch,
                volume: match c.b {
                    Some(b) => sat::contact_bridge_volume(alpha, c.r, b),
                    None => sat::bridge_volume(alpha, c.r),
                },
            })
            .collect();
        let u = sat::union_volume(self.n_grains, &bridges, alpha);
        Some(UnionSaturation {
            saturation: u.volume / pore,
            std_error: u.std_error / pore,
            n_sampled: u.n_sampled,
        })
    }

    /// Bonding range in R and validated parameters of `m`: the catalogue's ranges, and a
    /// range within this builder's neighbour cap (smaller than the catalogue's bound when
    /// the neighbour list was built with a smaller cap).
    fn range_of(&self, m: Morphology) -> Result<f64> {
        use crate::catalogue::Param;
        match m {
            Morphology::Bridging { alpha, h0_d } => {
                Param::Alpha.check(alpha)?;
                Param::H0.check(h0_d)?;
                if 2.0 * h0_d > self.cap {
                    let why = format!(
                        "h0 (in d) must lie in [0, {}] (neighbour cap)",
                        self.cap / 2.0
                    );
                    return Err(Error::param("h0", h0_d, &why));
                }
                Ok(2.0 * h0_d)
            }
            Morphology::Coating { delta } => {
                Param::Delta.check(delta)?;
                let max = MAX_DELTA.min(self.cap / 2.0);
                if delta > max {
                    let why = format!("Δ (in R) must lie in [0, {max}]");
                    return Err(Error::param("delta", delta, &why));
                }
                Ok(2.0 * delta)
            }
        }
    }

    fn geometry_of(&self, morphology: Morphology) -> Result<Geometry> {
        let h = self.range_of(morphology)?;
        let count = self.cands.partition_point(|c| c.b.is_some() || c.gap < h);
        let cands = &self.cands[..count];
        let radius = |c: &Candidate| match (morphology, c.b) {
            (Morphology::Bridging { alpha, .. }, _) => alpha,
            (Morphology::Coating { delta }, Some(_)) => bond::coating_radius_contact(delta),
            (Morphology::Coating { delta }, None) => bond::coating_radius(delta, c.gap),
        };
        let edges: Vec<(u32, u32)> = cands.iter().map(|c| (c.i, c.j)).collect();
        let kept = prune(self.n_grains, &edges);
        let mut bonds = Vec::with_capacity(count);
        let mut radii = Vec::with_capacity(count);
        for c in cands
            .iter()
            .filter(|c| kept[c.i as usize] && kept[c.j as usize])
        {
            radii.push(radius(c));
            bonds.push(Bond {
                i: c.i,
                j: c.j,
                branch: c.branch,
                geometry: match c.b {
                    Some(b) => BondGeometry::Contact { b },
                    None => BondGeometry::Gap { h_m: c.gap },
                },
                a: 0.0,
                kn: 0.0,
                kt: 0.0,
                kr: 0.0,
                kp: 0.0,
                f_n: c.f_n,
                f_t: c.f_t,
                extrapolated: false,
            });
        }
        let n = self.n_grains;
        let pore = sat::pore_volume(n, self.cell);
        let phi = 1.0 - pore / self.cell.powi(3);
        let z = 2.0 * count as f64 / n.max(1) as f64;
        let z_c = 2.0 * self.n_contacts as f64 / n.max(1) as f64;
        let (saturation, saturation_b, saturation_b_direct) = match morphology {
            Morphology::Bridging { alpha, .. } => {
                let v: f64 = cands
                    .iter()
                    .map(|c| match c.b {
                        Some(b) => sat::contact_bridge_volume(alpha, c.r, b),
                        None => sat::bridge_volume(alpha, c.r),
                    })
                    .sum();
                let m = self.power_law.map_or(0.5, |p| p.m);
                let sum_gaps: f64 = cands.iter().filter(|c| c.b.is_none()).map(|c| c.gap).sum();
                (
                    v / pore,
                    sat::appendix_b_bridging(phi, z, z_c, alpha, h, m),
                    Some(sat::appendix_b_bridging_direct(phi, z, alpha, sum_gaps, n)),
                )
            }
            Morphology::Coating { delta } => {
                let twice: f64 = cands
                    .iter()
                    .map(|c| sat::coating_double_count(delta, c.r))
                    .sum();
                let v = n as f64 * sat::shell_volume(delta) - twice;
                (v / pore, sat::appendix_b_coating(phi, delta), None)
            }
        };
        Ok(Geometry {
            morphology,
            bonds,
            radii,
            kept,
            n_unpruned: count,
            saturation,
            saturation_b,
            saturation_b_direct,
        })
    }
}

/// Bonds per task of the stiffness stage ([`NetworkBuilder::build_cancellable`]): the unit
/// of parallel work and of cancellation. A slab bond takes 0.2–0.3 ms of one core (a
/// contact builds ring meshes of 64 and 32 rings and solves both on them), so a slab batch
/// is 15–20 ms; a fit or table batch a few microseconds.
pub const STIFFNESS_BATCH: usize = 64;

/// Fill the stiffnesses of `bonds` (nominal cement radii `radii`, in R) from `model`, in
/// parallel batches; returns (bonds extrapolated, bonds whose Hertz radius exceeds the
/// cement radius). Each bond's values do not depend on the batching or the threads.
fn fill_stiffnesses(
    bonds: &mut [Bond],
    radii: &[f64],
    model: &dyn BondModel,
    materials: &Materials,
    c0: f64,
    cancel: Option<&AtomicBool>,
) -> Result<(usize, usize)> {
    bonds
        .par_chunks_mut(STIFFNESS_BATCH)
        .zip(radii.par_chunks(STIFFNESS_BATCH))
        .map(|(bonds, radii)| {
            if cancel.is_some_and(|c| c.load(Ordering::Relaxed)) {
                return Err(Error::Cancelled);
            }
            let (mut n_extrapolated, mut n_b_exceeds_a) = (0, 0);
            for (b, &a) in bonds.iter_mut().zip(radii) {
                let s = bond::bond_stiffness(model, materials, a, b.geometry, c0);
                (b.a, b.kn, b.kt, b.kr, b.kp) = (s.a, s.kn, s.kt, s.kr, s.kp);
                b.extrapolated = s.extrapolated;
                n_extrapolated += s.extrapolated as usize;
                n_b_exceeds_a += (s.a > a) as usize;
            }
            Ok((n_extrapolated, n_b_exceeds_a))
        })
        .try_reduce(|| (0, 0), |x, y| Ok((x.0 + y.0, x.1 + y.1)))
}

/// Build the network of `morphology` on `pack` (one-shot form of [`NetworkBuilder`]).
pub fn build(
    pack: &Pack,
    neighbors: &NeighborList,
    morphology: Morphology,
    materials: &Materials,
    model: &dyn BondModel,
    c0: f64,
) -> Result<(BondNetwork, NetworkStats)> {
    NetworkBuilder::new(pack, neighbors)?.build(morphology, materials, model, c0)
}
