//! The pair loop of one force evaluation: each pair of a chunk of the Verlet list through the
//! contact law ([`super::contact`]) and optional menisci ([`super::cohesion`]), summed onto
//! the grains in pair order (see [`super::sim::Sim::compute_forces`] for the chunking).

use super::contact::{ContactLaw, PairState};
use super::neighbor::{Pair, min_image};
use super::sim::Cohesion;

/// Read-only inputs of one force evaluation.
pub struct Ctx<'a> {
    pub pos: &'a [[f64; 3]],
    pub vel: &'a [[f64; 3]],
    pub omega: &'a [[f64; 3]],
    pub cell: f64,
    pub rate: f64,
    pub dt: f64,
    pub law: ContactLaw,
    pub cohesion: Option<Cohesion>,
}

/// Sums over one chunk of pairs.
#[derive(Clone, Copy, Default)]
pub struct Sums {
    pub virial: f64,
    pub contacts: usize,
    pub sum_fn: f64,
}

/// Forces of the pairs of one chunk, accumulated onto `force` and `torque` (which must be
/// zero on entry) in pair order; contact histories updated.
pub fn chunk_forces(
    pairs: &mut [Pair],
    c: &Ctx,
    force: &mut [[f64; 3]],
    torque: &mut [[f64; 3]],
) -> Sums {
    let (pos, vel, omega, l) = (c.pos, c.vel, c.omega, c.cell);
    let range = 2.0 + c.cohesion.map_or(0.0, |c| c.rupture);
    let range2 = range * range;
    let mut acc = Sums::default();
    for p in pairs.iter_mut() {
        let (i, j) = (p.i as usize, p.j as usize);
        let (pi, pj) = (pos[i], pos[j]);
        let r = [
            min_image(pj[0] - pi[0], l),
            min_image(pj[1] - pi[1], l),
            min_image(pj[2] - pi[2], l),
        ];
        let r2 = r[0] * r[0] + r[1] * r[1] + r[2] * r[2];
        if r2 >= range2 {
            if p.hist.kt != 0.0 || p.bridge {
                p.hist = Default::default();
                p.bridge = false;
            }
            continue;
        }
        let (vi, vj, wi, wj) = (vel[i], vel[j], omega[i], omega[j]);
        let st = PairState {
            r,
            r2,
            dv: [
                vj[0] - vi[0] + c.rate * r[0],
                vj[1] - vi[1] + c.rate * r[1],
                vj[2] - vi[2] + c.rate * r[2],
            ],
            wsum: [wi[0] + wj[0], wi[1] + wj[1], wi[2] + wj[2]],
        };
        let mut pf = c.law.force(&st, c.dt, &mut p.hist);
        if let Some(coh) = c.cohesion {
            super::cohesion::apply(coh, &st, &mut p.bridge, &mut pf);
        }
        if pf.virial == 0.0 && pf.f_n == 0.0 {
            continue;
        }
        for k in 0..3 {
            force[j][k] += pf.f[k];
            force[i][k] -= pf.f[k];
            torque[i][k] += pf.torque[k];
            torque[j][k] += pf.torque[k];
        }
        acc.virial += pf.virial;
        if pf.f_n > 0.0 {
            acc.contacts += 1;
            acc.sum_fn += pf.f_n;
        }
    }
    acc
}
