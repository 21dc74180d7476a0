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
//! The sweeps are sequential in the row order, except that rows ordered in the slab
//! interiors and separators of [`crate::solver::precond::split`] (no two interiors coupled,
//! nor two separators) sweep the interiors side by side, then the separators, on the
//! threads of the solve's [`crate::solver::team`]. Each part sums into its own accumulators,
//! added in the parts' order, so the result does not depend on the thread count.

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
use crate::solver::precond::split::{MIN_SPLIT_ROWS, Parts};
use crate::solver::team;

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
    /// The slab interiors and separators (`solver::split`), or one part.
    cut: Parts,
    /// Single-grain modes the pseudo-inverses dropped ([`BlockJacobi::floppy_modes`]).
    pub floppy_modes: usize,
}

/// Whether `parts` are slab interiors and separators of `n` rows (non-empty interiors,
/// ends in order) with no bond between two interiors nor between two separators.
fn uncoupled(n: usize, bonds: &[BondOp], parts: &Parts) -> bool {
    let p = parts.slabs();
    let e = &parts.ends;
    let ordered = parts.is_split()
        && e.len() == 2 * p
        && e.last() == Some(&n)
        && e.windows(2).all(|w| w[0] <= w[1])
        && (0..p).all(|k| !parts.range(k).is_empty());
    if !ordered {
        return false;
    }
    let part = parts.of_rows(n);
    let p = p as u32;
    let coupled = |b: &BondOp| {
        let (a, c) = (part[b.i as usize], part[b.j as usize]);
        a != c && ((a < p) == (c < p))
    };
    !bonds.iter().any(coupled)
}

impl Sgs {
    /// The sweeps of operator `a` (its bonds are sorted by (i, j), i ≤ j) with the block
    /// inverses of `pre`, all rows one part.
    pub fn new(a: &Operator, pre: &BlockJacobi) -> Sgs {
        Sgs::with_parts(a, pre, &Parts::whole(a.n))
    }

    /// [`Sgs::new`] with the rows in the slab interiors and separators `parts`
    /// (`solver::split`). Parts that are coupled after all (rows not in that order), or
    /// too small to split, are swept as one.
    pub fn with_parts(a: &Operator, pre: &BlockJacobi, parts: &Parts) -> Sgs {
        let n = a.n;
        assert_eq!(pre.inv.len(), n, "block inverses of another operator");
        let cut = if n >= MIN_SPLIT_ROWS && uncoupled(n, &a.bonds, parts) {
            parts.clone()
        } else {
            Parts::whole(n)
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

    /// Whether the sweeps run in parts, the interiors side by side, then the separators.
    pub fn is_split(&self) -> bool {
        self.cut.is_split()
    }

    /// The slabs the sweeps run side by side (1 when not split).
    pub fn slabs(&self) -> usize {
        self.cut.slabs()
    }

    /// z = SGS(r) (no fused updates; for tests and the start).
    pub fn apply(&self, isa: Isa, r: &[Block], z: &mut [Block]) {
        self.apply_with(isa, 1, r, z);
    }

    /// [`Sgs::apply`] on a team of `threads` threads.
    pub fn apply_with(&self, isa: Isa, threads: usize, r: &[Block], z: &mut [Block]) {
        let mut r = r.to_vec();
        team::scope(threads, || {
            let fw = Forward {
                step: None,
                r: &mut r,
                coarse: None,
            };
            forward(isa, self, fw, z);
            backward(isa, self, &r, None, z);
        });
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
    /// The step of each part: the rows cut at `ends`.
    fn pieces(self, ends: &[usize]) -> Vec<Step<'a>> {
        let alpha = self.alpha;
        team::pieces_mut(self.ap, ends)
            .into_iter()
            .map(|ap| Step { alpha, ap })
            .collect()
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

#[cfg(target_arch = "x86_64")]
#[target_feature(enable = "avx512f,avx512vl,avx512dq,avx2,fma")]
fn forward_avx512(s: &Sgs, f: FwPart<'_, '_>, w: &mut View<'_>) -> [f64; 6] {
    forward_impl::<true>(s, f, w)
}

fn forward_part(isa: Isa, s: &Sgs, f: FwPart<'_, '_>, w: &mut View<'_>) -> [f64; 6] {
    #[cfg(target_arch = "x86_64")]
    if isa.is_avx512() {
        // SAFETY: `is_avx512` checked the CPU features at run time.
        return unsafe { forward_avx512(s, f, w) };
    }
    #[cfg(target_arch = "x86_64")]
    if isa.is_avx2_fma() {
        // SAFETY: `is_avx2_fma` checked the CPU features at run time.
        return unsafe { forward_avx2(s, f, w) };
    }
    let _ = isa;
    forward_impl::<false>(s, f, w)
}

/// The coarse accumulators of the `p` slabs: `main` for the first, `extra` for the others
/// (none without a coarse vector).
fn accumulators<'x>(
    main: Option<&'x mut [Block]>,
    extra: &'x mut [Vec<Block>],
    p: usize,
) -> Vec<Option<&'x mut [Block]>> {
    match main {
        None => (0..p).map(|_| None).collect(),
        Some(m) => std::iter::once(Some(m))
            .chain(extra.iter_mut().map(|v| Some(&mut v[..])))
            .collect(),
    }
}

/// `p − 1` zero coarse vectors shaped as `main` (none without one).
fn extra_accumulators(main: Option<&[Block]>, p: usize) -> Vec<Vec<Block>> {
    main.map(|v| (1..p).map(|_| vec![[0.0; 36]; v.len()]).collect())
        .unwrap_or_default()
}

/// The forward sweep w = (D + L)⁻¹ r (after the fused step), returning r·r per column: the
/// slab interiors side by side, then the separators, on the current team's threads.
pub fn forward(isa: Isa, s: &Sgs, f: Forward<'_>, w: &mut [Block]) -> [f64; 6] {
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
    let (ends, p) = (&s.cut.ends, s.cut.slabs());
    let (rows, mut rc) = coarse.unzip();
    let mut extra = extra_accumulators(rc.as_deref(), p);
    let mut steps: Vec<Option<Step<'_>>> = match step {
        Some(st) => st.pieces(ends).into_iter().map(Some).collect(),
        None => (0..2 * p).map(|_| None).collect(),
    };
    let mut rs = team::pieces_mut(r, ends);
    let (steps_s, rs_s) = (steps.split_off(p), rs.split_off(p));
    let split = s.cut.interiors_end();
    let (w_in, w_sep) = w.split_at_mut(split);
    let sep_ends: Vec<usize> = ends[p..].iter().map(|e| e - split).collect();
    let mut rr = [0.0; 6];
    {
        let acc = accumulators(rc.as_deref_mut(), &mut extra, p);
        let items: Vec<_> = (steps.into_iter().zip(rs).zip(acc))
            .zip(team::pieces_mut(w_in, &ends[..p]))
            .enumerate()
            .map(|(k, (((step, r), acc), own))| {
                let rows_k = s.cut.range(k);
                let base = rows_k.start;
                let part = FwPart {
                    rows: rows_k,
                    step,
                    r,
                    coarse: rows.zip(acc),
                };
                (part, View::alone(own, base))
            })
            .collect();
        for x in team::map(items, |(part, mut v)| forward_part(isa, s, part, &mut v)) {
            rr = add6(rr, x);
        }
    }
    let done: &[Block] = w_in;
    let acc = accumulators(rc.as_deref_mut(), &mut extra, p);
    let items: Vec<_> = (steps_s.into_iter().zip(rs_s).zip(acc))
        .zip(team::pieces_mut(w_sep, &sep_ends))
        .enumerate()
        .map(|(k, (((step, r), acc), own))| {
            let rows_k = s.cut.range(p + k);
            let view = View {
                own,
                base: rows_k.start,
                other: done,
                other_at: 0,
            };
            let part = FwPart {
                rows: rows_k,
                step,
                r,
                coarse: rows.zip(acc),
            };
            (part, view)
        })
        .collect();
    for x in team::map(items, |(part, mut v)| forward_part(isa, s, part, &mut v)) {
        rr = add6(rr, x);
    }
    if let Some(rc) = rc {
        for v in &extra {
            add_coarse(rc, v);
        }
    }
    rr
}

fn add6(a: [f64; 6], b: [f64; 6]) -> [f64; 6] {
    std::array::from_fn(|q| a[q] + b[q])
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

#[cfg(target_arch = "x86_64")]
#[target_feature(enable = "avx512f,avx512vl,avx512dq,avx2,fma")]
fn backward_avx512(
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
    if isa.is_avx512() {
        // SAFETY: `is_avx512` checked the CPU features at run time.
        return unsafe { backward_avx512(s, rows, r, defl, z) };
    }
    #[cfg(target_arch = "x86_64")]
    if isa.is_avx2_fma() {
        // SAFETY: `is_avx2_fma` checked the CPU features at run time.
        return unsafe { backward_avx2(s, rows, r, defl, z) };
    }
    let _ = isa;
    backward_impl::<false>(s, rows, r, defl, z)
}

/// The backward sweep z = (D + Lᵀ)⁻¹ D w in place (`z` holds w on entry), with the sums
/// r·z, Σ z, Σ r (rr left 0) and, when deflating, vy += P₀ᵀ K z: the separators side by
/// side first, then the slab interiors, on the current team's threads.
pub fn backward(isa: Isa, s: &Sgs, r: &[Block], defl: Defl<'_>, z: &mut [Block]) -> Sums {
    let n = z.len();
    let (d, mut vy) = defl.unzip();
    if !s.is_split() {
        let mut view = View::alone(z, 0);
        return backward_part(isa, s, 0..n, r, d.zip(vy), &mut view);
    }
    let (ends, p) = (&s.cut.ends, s.cut.slabs());
    let mut extra = extra_accumulators(vy.as_deref(), p);
    let split = s.cut.interiors_end();
    let (z_in, z_sep) = z.split_at_mut(split);
    let sep_ends: Vec<usize> = ends[p..].iter().map(|e| e - split).collect();
    let mut sums = Vec::with_capacity(2 * p);
    {
        let acc = accumulators(vy.as_deref_mut(), &mut extra, p);
        let items: Vec<_> = acc
            .into_iter()
            .zip(team::pieces_mut(z_sep, &sep_ends))
            .enumerate()
            .map(|(k, (acc, own))| {
                let rows_k = s.cut.range(p + k);
                let base = rows_k.start;
                (rows_k, d.zip(acc), View::alone(own, base))
            })
            .collect();
        sums.extend(team::map(items, |(rows_k, d, mut v)| {
            backward_part(isa, s, rows_k, r, d, &mut v)
        }));
    }
    let done: &[Block] = z_sep;
    let acc = accumulators(vy.as_deref_mut(), &mut extra, p);
    let items: Vec<_> = acc
        .into_iter()
        .zip(team::pieces_mut(z_in, &ends[..p]))
        .enumerate()
        .map(|(k, (acc, own))| {
            let rows_k = s.cut.range(k);
            let view = View {
                own,
                base: rows_k.start,
                other: done,
                other_at: split,
            };
            (rows_k, d.zip(acc), view)
        })
        .collect();
    let inner = team::map(items, |(rows_k, d, mut v)| {
        backward_part(isa, s, rows_k, r, d, &mut v)
    });
    if let Some(vy) = vy {
        for v in &extra {
            add_coarse(vy, v);
        }
    }
    // The parts' sums in the parts' order (interiors, then separators).
    inner
        .into_iter()
        .chain(sums)
        .fold(Sums::default(), |acc, x| acc.plus(x))
}
