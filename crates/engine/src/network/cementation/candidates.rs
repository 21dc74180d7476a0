//! The candidate bonds of a pack: every pair of its neighbour list, contacts with their
//! Hertz radius and DEM forces.

use crate::bond;
use crate::pack::{NeighborList, Pack};
use std::collections::HashMap;

/// One pair that may be bonded.
#[derive(Clone, Copy, Debug)]
pub(super) struct Candidate {
    pub(super) i: u32,
    pub(super) j: u32,
    /// Surface gap, R; 0 for contacts (they are all "within range").
    pub(super) gap: f64,
    /// Centre distance |r|, R.
    pub(super) r: f64,
    pub(super) branch: [f64; 3],
    /// Hertz radius of a contact, R; None for a gap pair.
    pub(super) b: Option<f64>,
    pub(super) f_n: f64,
    pub(super) f_t: [f64; 3],
}

/// The candidates of `pack` from `neighbors` (built on the same pack): a listed contact takes
/// b from its DEM normal force, an unlisted overlap b = √(Rh/2) from its overlap, and both
/// count as gap 0; contacts first, then gaps increasing.
pub(super) fn sorted(pack: &Pack, neighbors: &NeighborList) -> Vec<Candidate> {
    let listed: HashMap<(u32, u32), usize> = pack
        .contacts
        .iter()
        .enumerate()
        .map(|(k, c)| ((c.i, c.j), k))
        .collect();
    let mut cands: Vec<Candidate> = neighbors
        .pairs
        .iter()
        .map(|p| {
            let r = p.gap + 2.0;
            let mut c = Candidate {
                i: p.i,
                j: p.j,
                gap: p.gap,
                r,
                branch: p.branch,
                b: None,
                f_n: 0.0,
                f_t: [0.0; 3],
            };
            if let Some(&k) = listed.get(&(p.i, p.j)) {
                let ct = pack.contacts[k];
                c.b = Some(bond::hertz_radius_from_force(ct.f_n));
                (c.f_n, c.f_t) = (ct.f_n, ct.f_t);
            } else if p.gap <= 0.0 {
                c.b = Some(bond::hertz_radius_from_overlap(-p.gap));
            }
            if c.b.is_some() {
                c.gap = 0.0;
            }
            c
        })
        .collect();
    // Contacts first (gap set to 0), then gaps increasing: a stable sort keeps the order.
    cands.sort_by(|p, q| {
        p.gap
            .total_cmp(&q.gap)
            .then(q.b.is_some().cmp(&p.b.is_some()))
    });
    cands
}
