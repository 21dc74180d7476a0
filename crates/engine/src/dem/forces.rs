//! The pair loop of one force evaluation: each pair of the Verlet list through the contact
//! law ([`super::contact`]) and optional menisci ([`super::cohesion`]), summed onto the
//! grains, on k threads.
//!
//! The grains are cut into k ranges of consecutive indices holding about as many pairs
//! ([`Chunks`]); the list is sorted by (i, j), so the pairs whose i end lies in a range are
//! one run of it. Each range's task owns its grains' forces and torques and its pairs'
//! histories. A pair whose j end lies in a later range is evaluated first (one parallel
//! phase), then every task adds, for each of its grains, the forces of the pairs coming in
//! from earlier ranges, then those of its own pairs in list order. Each grain thus receives
//! its pairs' forces in list order, whatever k: the forces, and the pressure (summed over
//! the pairs in list order after the loop), are bitwise those of one sequential pass, so a
//! run does not depend on the thread count.

use super::batch::Batch;
use super::contact::{ContactLaw, PairForce, PairState};
use super::lanes::Width;
use super::neighbor::{Pair, min_image};
use super::sim::Cohesion;
use rayon::prelude::*;
use std::ops::Range;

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
    /// Square of the pair range (2 + the meniscus rupture distance with cohesion), R².
    pub range2: f64,
    /// The build of the contact law on [`super::lanes::LANES`] contacts at once
    /// ([`super::lanes`]), or `None` for the scalar law a pair at a time (always so with
    /// cohesion). Both give bitwise the same forces.
    pub lanes: Option<Width>,
}

/// Sums over the pairs.
#[derive(Clone, Copy, Default)]
pub struct Sums {
    pub virial: f64,
    pub contacts: usize,
    pub sum_fn: f64,
}

/// The force of pair `p` at the state `c`, its history updated; `None` when it exerts
/// none (out of range: history cleared). Inlined into the pair loops: as a call it costs
/// a tenth of the loop (the 64-byte result through memory, for every pair of the list).
#[inline(always)]
pub(super) fn pair_force(p: &mut Pair, c: &Ctx) -> Option<PairForce> {
    let st = pair_state(p, c)?;
    let mut pf = c.law.force(&st, c.dt, &mut p.hist);
    if let Some(coh) = c.cohesion {
        super::cohesion::apply(coh, &st, &mut p.bridge, &mut pf);
    }
    (pf.virial != 0.0 || pf.f_n != 0.0).then_some(pf)
}

/// The branch vector and relative motion of pair `p`, or `None` when its grains are out of
/// range (the pair's history and bridge are then cleared: a contact that opened starts
/// afresh). Shared by the scalar law and the lanes ([`super::batch`]).
#[inline(always)]
pub(super) fn pair_state(p: &mut Pair, c: &Ctx) -> Option<PairState> {
    let (i, j) = (p.i as usize, p.j as usize);
    let (pi, pj) = (c.pos[i], c.pos[j]);
    let l = c.cell;
    let r = [
        min_image(pj[0] - pi[0], l),
        min_image(pj[1] - pi[1], l),
        min_image(pj[2] - pi[2], l),
    ];
    let r2 = r[0] * r[0] + r[1] * r[1] + r[2] * r[2];
    if r2 >= c.range2 {
        if p.hist.kt != 0.0 || p.bridge {
            p.hist = Default::default();
            p.bridge = false;
        }
        return None;
    }
    let (vi, vj, wi, wj) = (c.vel[i], c.vel[j], c.omega[i], c.omega[j]);
    Some(PairState {
        r,
        r2,
        dv: [
            vj[0] - vi[0] + c.rate * r[0],
            vj[1] - vi[1] + c.rate * r[1],
            vj[2] - vi[2] + c.rate * r[2],
        ],
        wsum: [wi[0] + wj[0], wi[1] + wj[1], wi[2] + wj[2]],
    })
}

/// The list's pairs by grain range, for a list of `pairs` pairs (see the module docs).
#[derive(Clone, Debug, Default)]
pub struct Chunks {
    /// The grains and the pairs (those whose i end is one of the grains) of each range.
    grains: Vec<Range<usize>>,
    pairs: Vec<Range<usize>>,
    /// Per range: its pairs whose j end lies in a later range (indices into the list).
    out: Vec<Vec<u32>>,
    /// Per range: the pairs from earlier ranges whose j end lies here, in list order, as
    /// (range, position in that range's `out`, grain j).
    into: Vec<Vec<(u32, u32, u32)>>,
    /// What the chunks were made for: the list's length and build count, and k.
    pub key: (usize, u64, usize),
}

impl Chunks {
    /// `k` ranges of the `n` grains for the sorted list `pairs`.
    pub fn new(pairs: &[Pair], n: usize, k: usize, key: (usize, u64, usize)) -> Chunks {
        let np = pairs.len();
        let mut starts: Vec<usize> = (0..k)
            .map(|t| pairs.get(t * np / k).map_or(n, |p| p.i as usize))
            .collect();
        starts[0] = 0;
        for t in 1..k {
            starts[t] = starts[t].max(starts[t - 1]);
        }
        let grains: Vec<Range<usize>> = (0..k)
            .map(|t| starts[t]..starts.get(t + 1).copied().unwrap_or(n))
            .collect();
        let pairs_of = |g: &Range<usize>| {
            pairs.partition_point(|p| (p.i as usize) < g.start)
                ..pairs.partition_point(|p| (p.i as usize) < g.end)
        };
        let prs: Vec<Range<usize>> = grains.iter().map(pairs_of).collect();
        let chunk_of = |g: usize| grains.partition_point(|r| r.end <= g);
        let mut out = vec![Vec::new(); k];
        let mut into = vec![Vec::new(); k];
        for (t, r) in prs.iter().enumerate() {
            for idx in r.clone() {
                let j = pairs[idx].j as usize;
                if j >= grains[t].end {
                    into[chunk_of(j)].push((t as u32, out[t].len() as u32, j as u32));
                    out[t].push(idx as u32);
                }
            }
        }
        Chunks {
            grains,
            pairs: prs,
            out,
            into,
            key,
        }
    }

    /// Number of ranges.
    pub fn len(&self) -> usize {
        self.grains.len()
    }

    /// Whether there is no range.
    pub fn is_empty(&self) -> bool {
        self.grains.is_empty()
    }
}

/// `v` cut into the given consecutive ranges (which cover it from its start).
fn cut<'a, T>(mut v: &'a mut [T], ranges: &[Range<usize>]) -> Vec<&'a mut [T]> {
    let mut out = Vec::with_capacity(ranges.len());
    for r in ranges {
        let (a, b) = std::mem::take(&mut v).split_at_mut(r.len());
        out.push(a);
        v = b;
    }
    out
}

/// Add `pf` to its pair's two grains, at the indices (i, j) of `force` and `torque`
/// (`i_only`: grain i alone, j lies elsewhere). Inlined, as [`pair_force`].
#[inline(always)]
fn apply(
    pf: &PairForce,
    (i, j): (usize, usize),
    i_only: bool,
    force: &mut [[f64; 3]],
    torque: &mut [[f64; 3]],
) {
    for k in 0..3 {
        if !i_only {
            force[j][k] += pf.f[k];
        }
        force[i][k] -= pf.f[k];
        torque[i][k] += pf.torque[k];
        if !i_only {
            torque[j][k] += pf.torque[k];
        }
    }
}

/// Forces and torques of every pair, accumulated onto `force` and `torque` (zero on entry);
/// contact histories updated; `vf`: scratch of two numbers a pair (its virial and elastic
/// normal force, summed in list order at the end).
pub fn evaluate(
    pairs: &mut [Pair],
    c: &Ctx,
    ch: &Chunks,
    force: &mut [[f64; 3]],
    torque: &mut [[f64; 3]],
    vf: &mut Vec<[f64; 2]>,
) -> Sums {
    let mut acc = Sums::default();
    let add = |acc: &mut Sums, v: f64, f_n: f64| {
        acc.virial += v;
        if f_n > 0.0 {
            acc.contacts += 1;
            acc.sum_fn += f_n;
        }
    };
    if ch.len() <= 1 {
        let mut b = Batch::new(c);
        let n = pairs.len();
        // One pass more than the pairs: the last one flushes the batch.
        for l in 0..=n {
            if l == n || b.push(pairs, l, l, c) {
                for &(_, i, j, pf) in b.run(pairs, c) {
                    apply(&pf, (i, j), false, force, torque);
                    add(&mut acc, pf.virial, pf.f_n);
                }
            }
        }
        return acc;
    }
    vf.clear();
    vf.resize(pairs.len(), [0.0; 2]);
    // Phase 1: the pairs that leave their range.
    let crossing: Vec<Vec<Option<PairForce>>> = cut(pairs, &ch.pairs)
        .into_par_iter()
        .enumerate()
        .map(|(t, ps)| {
            let base = ch.pairs[t].start;
            let idx = &ch.out[t];
            let mut out = vec![None; idx.len()];
            let mut b = Batch::new(c);
            // One pass more than the pairs: the last one flushes the batch.
            for q in 0..=idx.len() {
                let due = idx
                    .get(q)
                    .is_none_or(|&p| b.push(ps, p as usize - base, q, c));
                if due {
                    for &(q, _, _, pf) in b.run(ps, c) {
                        out[q] = Some(pf);
                    }
                }
            }
            out
        })
        .collect();
    // Phase 2: each range's grains, incoming pairs first, then its own in list order.
    let (fs, ts) = (cut(force, &ch.grains), cut(torque, &ch.grains));
    let items: Vec<_> = cut(pairs, &ch.pairs)
        .into_iter()
        .zip(cut(vf, &ch.pairs))
        .zip(fs.into_iter().zip(ts))
        .enumerate()
        .collect();
    items.into_par_iter().for_each(|(t, ((ps, vft), (f, tq)))| {
        let (g0, base, out) = (ch.grains[t].start, ch.pairs[t].start, &ch.out[t]);
        for &(s, pos, j) in &ch.into[t] {
            if let Some(pf) = &crossing[s as usize][pos as usize] {
                let j = j as usize - g0;
                for k in 0..3 {
                    f[j][k] += pf.f[k];
                    tq[j][k] += pf.torque[k];
                }
            }
        }
        let mut b = Batch::new(c);
        let (n, mut next) = (ps.len(), 0);
        for l in 0..=n {
            let leaves = l < n && out.get(next).is_some_and(|&o| o as usize == base + l);
            // A leaving pair's force comes after those of the pairs before it.
            if l == n || leaves || b.push(ps, l, l, c) {
                for &(l, i, j, pf) in b.run(ps, c) {
                    apply(&pf, (i - g0, j.wrapping_sub(g0)), false, f, tq);
                    vft[l] = [pf.virial, pf.f_n];
                }
            }
            if leaves {
                next += 1;
                if let Some(pf) = &crossing[t][next - 1] {
                    let (i, j) = (ps[l].i as usize - g0, ps[l].j as usize);
                    apply(pf, (i, j.wrapping_sub(g0)), true, f, tq);
                    vft[l] = [pf.virial, pf.f_n];
                }
            }
        }
    });
    for v in vf.iter() {
        add(&mut acc, v[0], v[1]);
    }
    acc
}
