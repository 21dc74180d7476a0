//! Pairs gathered for the contact law on four lanes ([`super::lanes`]), their forces handed
//! back in the order the pairs came.

use super::contact::PairForce;
use super::forces::{Ctx, pair_force, pair_state};
use super::lanes::{self, Inputs, LANES, Width};
use super::neighbor::Pair;

/// A pair's force ready to be summed: its tag, grains i and j, and the force.
pub type Ready = (usize, usize, usize, PairForce);

/// Pairs waiting for the lanes, and the forces of the last run.
pub struct Batch {
    lanes: Option<Width>,
    x: Inputs,
    /// Per lane: the pair's position in the slice, and the tag given back with its force.
    at: [usize; LANES],
    tag: [usize; LANES],
    len: usize,
    ready: [Ready; LANES],
    ready_len: usize,
}

impl Batch {
    /// A batch for the context `c`: the lanes of `c.lanes`, or the scalar law a pair at a
    /// time when `c.lanes` is `None` or with cohesion (which the lanes do not compute).
    pub fn new(c: &Ctx) -> Batch {
        Batch {
            lanes: c.lanes.filter(|_| c.cohesion.is_none()),
            x: Inputs::default(),
            at: [0; LANES],
            tag: [0; LANES],
            len: 0,
            ready: [(0, 0, 0, PairForce::default()); LANES],
            ready_len: 0,
        }
    }

    /// Take pair `ps[l]` (given back as `tag`). True when [`Batch::run`] is due: the lanes
    /// are full, or (scalar law) the pair's force is ready.
    #[inline(always)]
    pub fn push(&mut self, ps: &mut [Pair], l: usize, tag: usize, c: &Ctx) -> bool {
        let p = &mut ps[l];
        let (i, j) = (p.i as usize, p.j as usize);
        if self.lanes.is_none() {
            self.ready_len = 0;
            if let Some(pf) = pair_force(p, c) {
                self.ready[0] = (tag, i, j, pf);
                self.ready_len = 1;
            }
            return true;
        }
        let Some(st) = pair_state(p, c) else {
            return false;
        };
        let (k, x) = (self.len, &mut self.x);
        for d in 0..3 {
            x.r[d][k] = st.r[d];
            x.dv[d][k] = st.dv[d];
            x.wsum[d][k] = st.wsum[d];
            x.ft[d][k] = p.hist.ft[d];
        }
        x.r2[k] = st.r2;
        x.kt[k] = p.hist.kt;
        self.at[k] = l;
        self.tag[k] = tag;
        self.len += 1;
        self.len == LANES
    }

    /// The forces of the pairs taken since the last run, in their order: the law on the
    /// lanes (those past `len` hold an earlier batch's inputs; their results are dropped),
    /// the histories written back. Pairs that exert no force are left out.
    #[inline(always)]
    pub fn run(&mut self, ps: &mut [Pair], c: &Ctx) -> &[Ready] {
        let Some(w) = self.lanes else {
            let n = std::mem::take(&mut self.ready_len);
            return &self.ready[..n];
        };
        if self.len == 0 {
            return &[];
        }
        let o = lanes::force(w, &c.law, c.dt, &self.x);
        let mut n = 0;
        for k in 0..self.len {
            let p = &mut ps[self.at[k]];
            p.hist.ft = [o.ft[0][k], o.ft[1][k], o.ft[2][k]];
            p.hist.kt = o.kt[k];
            let pf = PairForce {
                f: [o.f[0][k], o.f[1][k], o.f[2][k]],
                torque: [o.torque[0][k], o.torque[1][k], o.torque[2][k]],
                virial: o.virial[k],
                f_n: o.f_n[k],
            };
            if pf.virial != 0.0 || pf.f_n != 0.0 {
                self.ready[n] = (self.tag[k], p.i as usize, p.j as usize, pf);
                n += 1;
            }
        }
        self.len = 0;
        &self.ready[..n]
    }
}
