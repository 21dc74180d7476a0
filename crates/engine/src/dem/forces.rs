//! The pair loop of one force evaluation: each pair of the Verlet list through the contact
//! law ([`super::contact`]) and optional menisci ([`super::cohesion`]), summed onto the
//! grains, on k threads.
//!
//! The grains are cut into k ranges of consecutive indices ([`Chunks`]); the list is sorted
//! by (i, j), so the pairs whose i end lies in a range are one run of it. Each range's task
//! owns its grains' forces and torques and its pairs' histories. The pairs whose j end lies
//! in a later range ("crossing") are evaluated first, on copies cut into k equal parts (one
//! parallel phase; with grains in spatial order they are the pairs across the ranges'
//! boundary planes, and all of them start in the first ranges, so cutting them by range
//! would leave the last task idle). Then every task adds, for each of its grains, the forces
//! of the pairs coming in from earlier ranges, then those of its own pairs in list order,
//! and writes its crossing pairs' histories back (their forces are merged into the lanes'
//! output by list position, so they do not run the lanes part-filled). Each grain thus
//! receives its pairs' forces in list order, whatever k: the forces are bitwise those of one
//! sequential pass, and the pressure's sums go by fixed blocks of the list ([`Sums`]), so a
//! run does not depend on the thread count. The ranges are drawn so that each holds about
//! as many pairs that are not crossing: the second phase's work.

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
///
/// Summed in blocks of [`SUM_BLOCK`] consecutive pairs of the list, each block in list
/// order, then the blocks in list order: the order depends on the list alone, so the sums
/// are bitwise the same for any k, and the ranges' tasks sum their own blocks.
#[derive(Clone, Copy, Default)]
pub struct Sums {
    pub virial: f64,
    pub contacts: usize,
    pub sum_fn: f64,
}

/// Pairs of the list in one block of [`Sums`].
pub const SUM_BLOCK: usize = 1024;

impl Sums {
    /// Add one pair's virial and elastic normal force (a contact when it is positive).
    #[inline(always)]
    fn add(&mut self, virial: f64, f_n: f64) {
        self.virial += virial;
        if f_n > 0.0 {
            self.contacts += 1;
            self.sum_fn += f_n;
        }
    }

    /// Add a block's sums.
    fn fold(mut self, b: Sums) -> Sums {
        self.virial += b.virial;
        self.contacts += b.contacts;
        self.sum_fn += b.sum_fn;
        self
    }

    /// The sums of pairs' (virial, elastic normal force), in order.
    fn of(vf: &[[f64; 2]]) -> Sums {
        let mut s = Sums::default();
        for v in vf {
            s.add(v[0], v[1]);
        }
        s
    }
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
    /// The crossing pairs (j end in a later range than i), indices into the list in list
    /// order; those of range t are `cross[cross_at[t]..cross_at[t + 1]]`.
    cross: Vec<u32>,
    cross_at: Vec<usize>,
    /// Per range: the crossing pairs whose j end lies here, in list order, as (position in
    /// `cross`, grain j).
    into: Vec<Vec<(u32, u32)>>,
    /// What the chunks were made for: the list's length and build count, and k.
    pub key: (usize, u64, usize),
}

/// Scratch of [`evaluate`], kept between calls.
#[derive(Clone, Debug, Default)]
pub struct Buffers {
    /// Two numbers a pair: its virial and elastic normal force, summed by blocks
    /// ([`Sums`]).
    vf: Vec<[f64; 2]>,
    /// Copies of the crossing pairs, and their forces.
    xs: Vec<Pair>,
    xf: Vec<Option<PairForce>>,
}

impl Chunks {
    /// `k` ranges of the `n` grains for the sorted list `pairs`.
    pub fn new(pairs: &[Pair], n: usize, k: usize, key: (usize, u64, usize)) -> Chunks {
        // Ranges of equal pair counts first; then, twice, ranges of equal counts of the
        // pairs that do not cross the ranges just drawn.
        let mut grains = cut_grains(pairs, n, k, |_| true);
        for _ in 0..2 {
            grains = cut_grains(pairs, n, k, |p| {
                range_of(&grains, p.j as usize) == range_of(&grains, p.i as usize)
            });
        }
        let pairs_of = |g: &Range<usize>| {
            pairs.partition_point(|p| (p.i as usize) < g.start)
                ..pairs.partition_point(|p| (p.i as usize) < g.end)
        };
        let prs: Vec<Range<usize>> = grains.iter().map(pairs_of).collect();
        let mut cross = Vec::new();
        let mut cross_at = vec![0];
        let mut into = vec![Vec::new(); k];
        for (t, r) in prs.iter().enumerate() {
            for idx in r.clone() {
                let j = pairs[idx].j as usize;
                if j >= grains[t].end {
                    into[range_of(&grains, j)].push((cross.len() as u32, j as u32));
                    cross.push(idx as u32);
                }
            }
            cross_at.push(cross.len());
        }
        Chunks {
            grains,
            pairs: prs,
            cross,
            cross_at,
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

/// The index of the range of `grains` (consecutive, covering) that holds grain `g`.
fn range_of(grains: &[Range<usize>], g: usize) -> usize {
    grains.partition_point(|r| r.end <= g)
}

/// `k` consecutive grain ranges covering the `n` grains, each holding about as many of the
/// pairs `counted` as the others (by their i end; the list is sorted by i).
fn cut_grains(
    pairs: &[Pair],
    n: usize,
    k: usize,
    counted: impl Fn(&Pair) -> bool,
) -> Vec<Range<usize>> {
    // The i end of the pair that starts each share of the counted pairs.
    let total = pairs.iter().filter(|p| counted(p)).count();
    let mut starts = vec![0; k];
    let (mut seen, mut t) = (0, 1);
    for p in pairs {
        if !counted(p) {
            continue;
        }
        while t < k && seen >= t * total / k {
            starts[t] = (p.i as usize).max(starts[t - 1]);
            t += 1;
        }
        seen += 1;
    }
    for t in t..k {
        starts[t] = n.max(starts[t - 1]);
    }
    (0..k)
        .map(|t| starts[t]..starts.get(t + 1).copied().unwrap_or(n))
        .collect()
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

/// Forces and torques of every pair, summed into `force` and `torque` (one entry a grain;
/// what they held is dropped: each range's task clears its own grains); contact histories
/// updated.
pub fn evaluate(
    pairs: &mut [Pair],
    c: &Ctx,
    ch: &Chunks,
    force: &mut [[f64; 3]],
    torque: &mut [[f64; 3]],
    buf: &mut Buffers,
) -> Sums {
    let np = pairs.len();
    if ch.len() <= 1 {
        force.fill([0.0; 3]);
        torque.fill([0.0; 3]);
        let (mut total, mut block, mut at) = (Sums::default(), Sums::default(), 0);
        let mut b = Batch::new(c);
        // One pass more than the pairs: the last one flushes the batch.
        for l in 0..=np {
            if l == np || b.push(pairs, l, l, c) {
                for &(l, i, j, pf) in b.run(pairs, c) {
                    apply(&pf, (i, j), false, force, torque);
                    if l / SUM_BLOCK != at {
                        (total, block, at) = (total.fold(block), Sums::default(), l / SUM_BLOCK);
                    }
                    block.add(pf.virial, pf.f_n);
                }
            }
        }
        return total.fold(block);
    }
    let Buffers { vf, xs, xf } = buf;
    // Cleared by the ranges' tasks, each its own part.
    vf.truncate(np);
    vf.resize(np, [0.0; 2]);
    // Phase 1: the crossing pairs, copied out and cut into k equal parts.
    xs.clear();
    xs.extend(ch.cross.iter().map(|&l| pairs[l as usize]));
    xf.clear();
    xf.resize(xs.len(), None);
    let part = xs.len().div_ceil(ch.len()).max(1);
    xs.par_chunks_mut(part)
        .zip(xf.par_chunks_mut(part))
        .for_each(|(xs, xf)| {
            let mut b = Batch::new(c);
            // One pass more than the pairs: the last one flushes the batch.
            for q in 0..=xs.len() {
                if q == xs.len() || b.push(xs, q, q, c) {
                    for &(q, _, _, pf) in b.run(xs, c) {
                        xf[q] = Some(pf);
                    }
                }
            }
        });
    let (xs, xf) = (&*xs, &*xf);
    // Phase 2: each range's grains, incoming pairs first, then its own in list order.
    let (fs, ts) = (cut(force, &ch.grains), cut(torque, &ch.grains));
    let items: Vec<_> = cut(pairs, &ch.pairs)
        .into_iter()
        .zip(cut(vf, &ch.pairs))
        .zip(fs.into_iter().zip(ts))
        .enumerate()
        .collect();
    let blocks = |r: &Range<usize>| {
        let end = if r.end == np {
            np.div_ceil(SUM_BLOCK)
        } else {
            r.end / SUM_BLOCK
        };
        r.start.div_ceil(SUM_BLOCK)..end.max(r.start.div_ceil(SUM_BLOCK))
    };
    let block = |k: usize| k * SUM_BLOCK..((k + 1) * SUM_BLOCK).min(np);
    let own: Vec<Vec<Sums>> = items
        .into_par_iter()
        .map(|(t, ((ps, vft), (f, tq)))| {
            let (g0, base) = (ch.grains[t].start, ch.pairs[t].start);
            f.fill([0.0; 3]);
            tq.fill([0.0; 3]);
            vft.fill([0.0; 2]);
            for &(m, j) in &ch.into[t] {
                if let Some(pf) = &xf[m as usize] {
                    let j = j as usize - g0;
                    for k in 0..3 {
                        f[j][k] += pf.f[k];
                        tq[j][k] += pf.torque[k];
                    }
                }
            }
            let cross = ch.cross_at[t]..ch.cross_at[t + 1];
            let mut b = Batch::new(c);
            let (n, mut next) = (ps.len(), cross.start);
            // The crossing pairs met since the batch last ran, as (list position, position
            // in `cross`, grain i): their forces are merged with the batch's in list order,
            // so that they do not run the lanes part-filled.
            let mut met: Vec<(usize, usize, usize)> = Vec::new();
            let crossing =
                |(l, m, i): (usize, usize, usize), f: &mut [_], tq: &mut [_], vft: &mut [_]| {
                    if let Some(pf) = &xf[m] {
                        apply(pf, (i, 0), true, f, tq);
                        vft[l] = [pf.virial, pf.f_n];
                    }
                };
            for l in 0..=n {
                if l < n && next < cross.end && ch.cross[next] as usize == base + l {
                    ps[l] = xs[next];
                    met.push((l, next, ps[l].i as usize - g0));
                    next += 1;
                    continue;
                }
                if l == n || b.push(ps, l, l, c) {
                    let mut met = met.drain(..).peekable();
                    for &(l, i, j, pf) in b.run(ps, c) {
                        while let Some(e) = met.next_if(|e| e.0 < l) {
                            crossing(e, f, tq, vft);
                        }
                        apply(&pf, (i - g0, j.wrapping_sub(g0)), false, f, tq);
                        vft[l] = [pf.virial, pf.f_n];
                    }
                    met.for_each(|e| crossing(e, f, tq, vft));
                }
            }
            // The blocks that lie in this range's pairs.
            let local = |k| {
                let r = block(k);
                r.start - base..r.end - base
            };
            blocks(&ch.pairs[t])
                .map(|k| Sums::of(&vft[local(k)]))
                .collect()
        })
        .collect();
    // The blocks across two ranges from the scratch, then all in order.
    let mut sums = vec![None; np.div_ceil(SUM_BLOCK)];
    for (r, own) in ch.pairs.iter().zip(own) {
        for (k, s) in blocks(r).zip(own) {
            sums[k] = Some(s);
        }
    }
    (sums.iter().enumerate()).fold(Sums::default(), |total, (k, s)| {
        total.fold(s.unwrap_or_else(|| Sums::of(&vf[block(k)])))
    })
}
