//! Block symmetric Gauss–Seidel (SGS) preconditioner, matrix-free.
//!
//! With K = L + D + Lᵀ split into the strictly lower block triangle L (rows in the
//! breadth-first order of [`crate::solver::assembly`]), the 6×6 diagonal blocks D and the upper
//! triangle, one SGS application is a forward and a backward sweep over the grains:
//!
//! $$w_g = D_g^{+}\Big(r_g - \sum_{h<g} K_{gh} w_h\Big),\qquad
//!   z_g = w_g - D_g^{+} \sum_{h>g} K_{gh} z_h \quad (g = n-1, \dots, 0),$$
//!
//! i.e. z = (D + Lᵀ)⁻¹ D (D + L)⁻¹ r, symmetric and positive definite on the range of K
//! (D⁺: the block pseudo-inverses of [`crate::solver::precond`]; a floppy single-grain mode v of
//! D_g has K v = 0, so no K_gh couples to it). The couplings K_gh come straight from the
//! bond data ([`crate::solver::kernels::add_coupling_ji`], one end moving): each sweep visits every
//! bond once and writes one end, so an application costs about one matrix-free product
//! K x plus two block-Jacobi applications. On the default pack it needs 49 iterations
//! against block-Jacobi's 113 (c0 = 1), 122 against 263 (c0 = 0) and 346 against 728
//! (near-isostatic, c0 = 0): measured with benches/solver.rs `-- --precond`.
//!
//! A bond from a grain to its own periodic image (tiny cells only) is in neither
//! triangle; its cross terms are then missing from D, which only makes D an SPD
//! approximation of the diagonal block (the preconditioner stays symmetric positive
//! definite).
//!
//! The sweeps are sequential in the row order, except that rows ordered in the parts A',
//! B, S₁, S₂ of [`crate::solver::precond::split`] (A' and B not coupled, nor S₁ and S₂) sweep two parts at
//! a time when the operator uses two threads. Each thread's parts sum into their own
//! accumulators, added in a fixed order, so the result does not depend on the thread
//! count.

// Index loops over the 6 strain columns and 6 dofs mirror the formulas.
#![allow(clippy::needless_range_loop)]

use crate::solver::assembly::Block;
use crate::solver::coarse::{Rows, add_coarse, restrict_row};
use crate::solver::kernels::operator::Operator;
use crate::solver::kernels::passes::Sums;
use crate::solver::kernels::{BondOp, Isa, add_coupling_ij, add_coupling_ji};
use crate::solver::precond::BlockJacobi;
use crate::solver::precond::couplings::{Coupling, Inverses, by_row};
use crate::solver::precond::deflation::Deflation;
use crate::solver::precond::split::MIN_SPLIT_ROWS;

/// The couplings and block inverses of the two sweeps, stored in single precision
/// (`solver::couplings`; the inverses in double when they are too ill-conditioned).
#[derive(Clone, Debug)]
pub struct Sgs {
    /// Bonds with i < j sorted by (j, i): row g's lower couplings are
    /// `lower[lower_ptr[g]..lower_ptr[g + 1]]`, each naming row i.
    lower: Vec<Coupling>,
    lower_ptr: Vec<usize>,
    /// Bonds with i < j sorted by (i, j): row g's upper couplings, each naming row j.
    upper: Vec<Coupling>,
    upper_ptr: Vec<usize>,
    /// D_g⁺ of each row, rounded to single precision unless a block is too ill-conditioned
    /// for it (`solver::couplings`).
    inv: Inverses,
    /// Ends of the parts A', B and S₁ (`solver::split`); all n when the rows are one part.
    cut: [usize; 3],
    /// Single-grain modes the pseudo-inverses dropped ([`BlockJacobi::floppy_modes`]).
    pub floppy_modes: usize,
}

/// Whether `parts` (ends of A', B, S₁) are non-empty parts of `n` rows with no bond
/// between A' and B nor between S₁ and S₂ (bonds with i ≤ j).
fn uncoupled(n: usize, bonds: &[BondOp], parts: [usize; 3]) -> bool {
    let [a, b, s] = parts;
    let nonempty = 0 < a && a < b && b < s && s < n;
    let coupled = |b_: &BondOp| {
        let (i, j) = (b_.i as usize, b_.j as usize);
        (i < a && (a..b).contains(&j)) || ((b..s).contains(&i) && j >= s)
    };
    nonempty && !bonds.iter().any(coupled)
}

impl Sgs {
    /// The sweeps of operator `a` (its bonds are sorted by (i, j), i ≤ j) with the block
    /// inverses of `pre`, all rows one part.
    pub fn new(a: &Operator, pre: &BlockJacobi) -> Sgs {
        Sgs::with_parts(a, pre, [a.n; 3])
    }

    /// [`Sgs::new`] with the rows in the parts A' = `0..parts[0]`, B = `parts[0]..parts[1]`,
    /// S₁ = `parts[1]..parts[2]` and S₂ = the rest (`solver::split`). Parts
    /// that are coupled after all (rows not in that order), or too small to split, are
    /// swept as one.
    pub fn with_parts(a: &Operator, pre: &BlockJacobi, parts: [usize; 3]) -> Sgs {
        let n = a.n;
        assert_eq!(pre.inv.len(), n, "block inverses of another operator");
        let cut = if n >= MIN_SPLIT_ROWS && uncoupled(n, &a.bonds, parts) {
            parts
        } else {
            [n; 3]
        };
        let (lower, lower_ptr) = by_row(n, &a.bonds, |b| b.j, |b| b.i);
        let (upper, upper_ptr) = by_row(n, &a.bonds, |b| b.i, |b| b.j);
        Sgs {
            lower,
            lower_ptr,
            upper,
            upper_ptr,
            inv: Inverses::of(pre),
            cut,
            floppy_modes: pre.floppy_modes,
        }
    }

    /// Whether the block inverses are stored in single precision.
    pub fn is_single(&self) -> bool {
        self.inv.is_single()
    }

    /// Whether the sweeps run in parts, two at a time.
    pub fn is_split(&self) -> bool {
        self.cut[0] < self.cut[1]
    }

    /// z = SGS(r) (no fused updates; for tests and the start).
    pub fn apply(&self, isa: Isa, r: &[Block], z: &mut [Block]) {
        self.apply_with(isa, 1, r, z);
    }

    /// [`Sgs::apply`] on `threads` (1 or 2) threads.
    pub fn apply_with(&self, isa: Isa, threads: usize, r: &[Block], z: &mut [Block]) {
        let mut r = r.to_vec();
        let fw = Forward {
            step: None,
            r: &mut r,
            coarse: None,
        };
        forward(isa, threads, self, fw, z);
        backward(isa, threads, self, &r, None, z);
    }
}

/// r −= α a (a = K p), fused into the forward sweep, which then zeroes a (for the next
/// [`Operator::add_energy`]). The step's x += α p is left to the direction pass, which
/// reads p anyway ([`crate::solver::kernels::passes::direction`]).
pub struct Step<'a> {
    pub alpha: &'a [f64; 6],
    pub ap: &'a mut [Block],
}

impl<'a> Step<'a> {
    /// The rows before `m` and from `m`.
    fn split_at(self, m: usize) -> (Step<'a>, Step<'a>) {
        let (a0, a1) = self.ap.split_at_mut(m);
        let alpha = self.alpha;
        (Step { alpha, ap: a0 }, Step { alpha, ap: a1 })
    }
}

/// The forward sweep's inputs: the residual (updated by `step` first when given) and the
/// rows' aggregates with the coarse vector collecting P₀ᵀ r ([`crate::solver::coarse::restrict_row`]).
pub struct Forward<'a> {
    pub step: Option<Step<'a>>,
    pub r: &'a mut [Block],
    pub coarse: Option<(Rows<'a>, &'a mut [Block])>,
}

/// Rows of a vector by row index ([`View`] or a whole slice).
pub trait RowsOf {
    fn row(&self, g: usize) -> &Block;
}

impl RowsOf for [Block] {
    #[inline(always)]
    fn row(&self, g: usize) -> &Block {
        &self[g]
    }
}

/// The rows one part of a sweep sees: its own (written; they start at row `base`) and
/// finished rows of other parts (read only; they start at row `other_at`).
pub struct View<'a> {
    own: &'a mut [Block],
    base: usize,
    other: &'a [Block],
    other_at: usize,
}

impl<'a> View<'a> {
    fn alone(own: &'a mut [Block], base: usize) -> View<'a> {
        View {
            own,
            base,
            other: &[],
            other_at: 0,
        }
    }
}

impl RowsOf for View<'_> {
    #[inline(always)]
    fn row(&self, g: usize) -> &Block {
        match self.own.get(g.wrapping_sub(self.base)) {
            Some(b) => b,
            None => &self.other[g - self.other_at],
        }
    }
}

/// One part of the forward sweep: rows `rows`; `step`'s vectors and `r` start at the
/// part's first row; the coarse rows are indexed by row.
struct FwPart<'a, 'b> {
    rows: std::ops::Range<usize>,
    step: Option<Step<'a>>,
    r: &'a mut [Block],
    coarse: Option<(Rows<'a>, &'b mut [Block])>,
}

#[inline(always)]
fn forward_impl<const F: bool>(s: &Sgs, f: FwPart<'_, '_>, w: &mut View<'_>) -> [f64; 6] {
    let FwPart {
        rows,
        mut step,
        r,
        mut coarse,
    } = f;
    let base = rows.start;
    let mut rr = [0.0; 6];
    for g in rows {
        let l = g - base;
        // r·r from the values just updated (not reloaded after the stores).
        if let Some(st) = step.as_mut() {
            let (rg, ag) = (&mut r[l], &mut st.ap[l]);
            for d in 0..6 {
                for q in 0..6 {
                    let k = d * 6 + q;
                    let v = rg[k] - st.alpha[q] * ag[k];
                    rg[k] = v;
                    rr[q] += v * v;
                }
            }
            *ag = [0.0; 36];
        } else {
            let rg = &r[l];
            for d in 0..6 {
                for q in 0..6 {
                    rr[q] += rg[d * 6 + q] * rg[d * 6 + q];
                }
            }
        }
        let rg = &r[l];
        if let Some((rows, rc)) = coarse.as_mut() {
            restrict_row(&mut rc[rows.agg[g] as usize], &rows.offset[g], rg);
        }
        let mut acc = [0.0; 36];
        for c in &s.lower[s.lower_ptr[g]..s.lower_ptr[g + 1]] {
            add_coupling_ji::<F>(&c.widen(), w.row(c.other as usize), &mut acc);
        }
        for k in 0..36 {
            acc[k] = rg[k] - acc[k];
        }
        w.own[g - w.base] = s.inv.apply(g, &acc);
    }
    rr
}

#[cfg(target_arch = "x86_64")]
#[target_feature(enable = "avx2,fma")]
fn forward_avx2(s: &Sgs, f: FwPart<'_, '_>, w: &mut View<'_>) -> [f64; 6] {
    forward_impl::<true>(s, f, w)
}

fn forward_part(isa: Isa, s: &Sgs, f: FwPart<'_, '_>, w: &mut View<'_>) -> [f64; 6] {
    #[cfg(target_arch = "x86_64")]
    if isa.is_avx2_fma() {
        // SAFETY: `is_avx2_fma` checked the CPU features at run time.
        return unsafe { forward_avx2(s, f, w) };
    }
    let _ = isa;
    forward_impl::<false>(s, f, w)
}

/// Both closures, on two threads when `threads` ≥ 2.
fn both<A: Send, B: Send>(
    threads: usize,
    a: impl FnOnce() -> A + Send,
    b: impl FnOnce() -> B + Send,
) -> (A, B) {
    if threads >= 2 {
        crate::solver::duo::join(a, b)
    } else {
        (a(), b())
    }
}

fn add6(a: [f64; 6], b: [f64; 6]) -> [f64; 6] {
    std::array::from_fn(|q| a[q] + b[q])
}

/// The forward sweep w = (D + L)⁻¹ r (after the fused step), returning r·r per column:
/// A' ∥ B, then S₁ ∥ S₂, on `threads` (1 or 2).
pub fn forward(isa: Isa, threads: usize, s: &Sgs, f: Forward<'_>, w: &mut [Block]) -> [f64; 6] {
    let n = w.len();
    let Forward { step, r, coarse } = f;
    if !s.is_split() {
        let part = FwPart {
            rows: 0..n,
            step,
            r,
            coarse,
        };
        return forward_part(isa, s, part, &mut View::alone(w, 0));
    }
    let [ca, cb, cs] = s.cut;
    let (rows, mut rc) = coarse.unzip();
    let mut rc2 = rc.as_ref().map(|v| vec![[0.0; 36]; v.len()]);
    // The step's vectors and r, cut at the three ends.
    let (st_ab, st_s) = step.map(|st| st.split_at(cb)).unzip();
    let (st_a, st_b) = st_ab.map(|st| st.split_at(ca)).unzip();
    let (st_s1, st_s2) = st_s.map(|st| st.split_at(cs - cb)).unzip();
    let (r_ab, r_s) = r.split_at_mut(cb);
    let (r_a, r_b) = r_ab.split_at_mut(ca);
    let (r_s1, r_s2) = r_s.split_at_mut(cs - cb);
    let (w_ab, w_s) = w.split_at_mut(cb);
    // One closure per pair of parts: each pair borrows the coarse vectors anew.
    let (rr_a, rr_b) = {
        let (w_a, w_b) = w_ab.split_at_mut(ca);
        let part = |rows, step, r, coarse| FwPart {
            rows,
            step,
            r,
            coarse,
        };
        let pa = part(0..ca, st_a, r_a, rows.zip(rc.as_deref_mut()));
        let pb = part(ca..cb, st_b, r_b, rows.zip(rc2.as_deref_mut()));
        both(
            threads,
            || forward_part(isa, s, pa, &mut View::alone(w_a, 0)),
            || forward_part(isa, s, pb, &mut View::alone(w_b, ca)),
        )
    };
    let (w_s1, w_s2) = w_s.split_at_mut(cs - cb);
    let done: &[Block] = w_ab;
    let view = |own, base| View {
        own,
        base,
        other: done,
        other_at: 0,
    };
    let part = |rows, step, r, coarse| FwPart {
        rows,
        step,
        r,
        coarse,
    };
    let p1 = part(cb..cs, st_s1, r_s1, rows.zip(rc.as_deref_mut()));
    let p2 = part(cs..n, st_s2, r_s2, rows.zip(rc2.as_deref_mut()));
    let (mut v1, mut v2) = (view(w_s1, cb), view(w_s2, cs));
    let (rr_1, rr_2) = both(
        threads,
        || forward_part(isa, s, p1, &mut v1),
        || forward_part(isa, s, p2, &mut v2),
    );
    if let (Some(rc), Some(rc2)) = (rc, rc2) {
        add_coarse(rc, &rc2);
    }
    add6(add6(rr_a, rr_1), add6(rr_b, rr_2))
}

/// Deflation term of the backward sweep: vy += P₀ᵀ K z ([`Deflation::add_row`]).
pub type Defl<'a> = Option<(&'a Deflation, &'a mut [Block])>;

#[inline(always)]
fn backward_impl<const F: bool>(
    s: &Sgs,
    rows: std::ops::Range<usize>,
    r: &[Block],
    mut defl: Defl<'_>,
    z: &mut View<'_>,
) -> Sums {
    let mut sums = Sums::default();
    for g in rows.rev() {
        let mut acc = [0.0; 36];
        for c in &s.upper[s.upper_ptr[g]..s.upper_ptr[g + 1]] {
            add_coupling_ij::<F>(&c.widen(), z.row(c.other as usize), &mut acc);
        }
        let c = s.inv.apply(g, &acc);
        let zg = &mut z.own[g - z.base];
        for k in 0..36 {
            zg[k] -= c[k];
        }
        sums.add_row(&r[g], zg);
        if let Some((d, vy)) = defl.as_mut() {
            d.add_row::<F, _>(g, z, vy);
        }
    }
    sums
}

#[cfg(target_arch = "x86_64")]
#[target_feature(enable = "avx2,fma")]
fn backward_avx2(
    s: &Sgs,
    rows: std::ops::Range<usize>,
    r: &[Block],
    defl: Defl<'_>,
    z: &mut View<'_>,
) -> Sums {
    backward_impl::<true>(s, rows, r, defl, z)
}

fn backward_part(
    isa: Isa,
    s: &Sgs,
    rows: std::ops::Range<usize>,
    r: &[Block],
    defl: Defl<'_>,
    z: &mut View<'_>,
) -> Sums {
    #[cfg(target_arch = "x86_64")]
    if isa.is_avx2_fma() {
        // SAFETY: `is_avx2_fma` checked the CPU features at run time.
        return unsafe { backward_avx2(s, rows, r, defl, z) };
    }
    let _ = isa;
    backward_impl::<false>(s, rows, r, defl, z)
}

/// The backward sweep z = (D + Lᵀ)⁻¹ D w in place (`z` holds w on entry), with the sums
/// r·z, Σ z, Σ r (rr left 0) and, when deflating, vy += P₀ᵀ K z: S₁ ∥ S₂ first, then
/// A' ∥ B, on `threads` (1 or 2).
pub fn backward(
    isa: Isa,
    threads: usize,
    s: &Sgs,
    r: &[Block],
    defl: Defl<'_>,
    z: &mut [Block],
) -> Sums {
    let n = z.len();
    let (d, mut vy) = defl.unzip();
    if !s.is_split() {
        let mut view = View::alone(z, 0);
        return backward_part(isa, s, 0..n, r, d.zip(vy), &mut view);
    }
    let [ca, cb, cs] = s.cut;
    let mut vy2 = vy.as_ref().map(|v| vec![[0.0; 36]; v.len()]);
    let (z_ab, z_s) = z.split_at_mut(cb);
    let (sums_1, sums_2) = {
        let (z_s1, z_s2) = z_s.split_at_mut(cs - cb);
        let (mut v1, mut v2) = (View::alone(z_s1, cb), View::alone(z_s2, cs));
        let (d1, d2) = (d.zip(vy.as_deref_mut()), d.zip(vy2.as_deref_mut()));
        both(
            threads,
            || backward_part(isa, s, cb..cs, r, d1, &mut v1),
            || backward_part(isa, s, cs..n, r, d2, &mut v2),
        )
    };
    let done: &[Block] = z_s;
    let (z_a, z_b) = z_ab.split_at_mut(ca);
    let view = |own, base| View {
        own,
        base,
        other: done,
        other_at: cb,
    };
    let (mut va, mut vb) = (view(z_a, 0), view(z_b, ca));
    let (da, db) = (d.zip(vy.as_deref_mut()), d.zip(vy2.as_deref_mut()));
    let (sums_a, sums_b) = both(
        threads,
        || backward_part(isa, s, 0..ca, r, da, &mut va),
        || backward_part(isa, s, ca..cb, r, db, &mut vb),
    );
    if let (Some(vy), Some(vy2)) = (vy, vy2) {
        add_coarse(vy, &vy2);
    }
    sums_1.plus(sums_a).plus(sums_2.plus(sums_b))
}
