//! The pieces the PCG loops ([`crate::solver::pcg`], [`crate::solver::pcg::sgs`], [`crate::solver::pcg::block`])
//! share: the start (the handled right-hand sides, reference norms, first residual), the
//! handling of the global translations, the step lengths and the end of an iteration, and
//! the outcome with the true residual of the final iterate.

// Index loops over the 6 strain columns and 6 dofs mirror the formulas.
#![allow(clippy::needless_range_loop)]

use crate::error::{Error, Result};
use crate::solver::assembly::Block;
use crate::solver::kernels::operator::Operator;
use crate::solver::kernels::passes::Sums;
use crate::solver::{SolveOptions, Translations};
use std::borrow::Cow;
use std::sync::atomic::{AtomicBool, Ordering};

/// Right-hand sides below this fraction of their uncancelled load scale are round-off.
pub const RHS_ROUNDOFF: f64 = 1e-12;

/// Outcome of one PCG run.
#[derive(Clone, Debug)]
pub struct PcgOutcome {
    pub iterations: usize,
    /// Largest relative residual ‖b − Kx‖/‖b‖ over the 6 columns (recomputed at the end;
    /// ‖b‖ floored at `RHS_ROUNDOFF` × load scale / tol).
    pub rel_residual: f64,
    pub converged: bool,
    pub floppy_modes: usize,
}

pub(super) fn dots(a: &[Block], b: &[Block]) -> [f64; 6] {
    let mut s = [0.0; 6];
    for (x, y) in a.iter().zip(b) {
        for k in 0..36 {
            s[k % 6] += x[k] * y[k];
        }
    }
    s
}

/// Remove the handled global translations from `v` (see [`Translations`]).
pub(super) fn constrain(v: &mut [Block], how: Translations) {
    if v.is_empty() {
        return;
    }
    match how {
        Translations::Project => {
            let mut mean = [0.0; 18];
            for g in v.iter() {
                for (k, m) in mean.iter_mut().enumerate() {
                    *m += g[k];
                }
            }
            let inv_n = 1.0 / v.len() as f64;
            for g in v.iter_mut() {
                for (k, m) in mean.iter().enumerate() {
                    g[k] -= m * inv_n;
                }
            }
        }
        Translations::Pin => {
            for x in v[0][..18].iter_mut() {
                *x = 0.0;
            }
        }
    }
}

/// r = b − K x, constrained, into the caller's `r` (a vector the caller no longer needs:
/// no fresh memory to touch).
pub(super) fn residual_into(
    a: &Operator,
    b: &[Block],
    x: &[Block],
    how: Translations,
    r: &mut [Block],
) {
    // K 0 = 0: a cold start skips the product.
    if x.iter().flatten().all(|&v| v == 0.0) {
        r.fill([0.0; 36]);
    } else {
        a.apply(x, r);
    }
    subtract_from(b, r, how);
}

/// b − K x, constrained, with K x taken from `kx` when given (the product the caller
/// already has for this x).
pub(super) fn start_residual(
    a: &Operator,
    b: &[Block],
    x: &[Block],
    kx: Option<&[Block]>,
    how: Translations,
) -> Vec<Block> {
    match kx {
        Some(kx) => {
            assert_eq!(kx.len(), a.n, "pcg: K x0 has the wrong length");
            let mut r = kx.to_vec();
            subtract_from(b, &mut r, how);
            r
        }
        None => {
            let mut r = vec![[0.0; 36]; a.n];
            residual_into(a, b, x, how, &mut r);
            r
        }
    }
}

/// kx := b − kx, constrained.
fn subtract_from(b: &[Block], kx: &mut [Block], how: Translations) {
    for (rg, bg) in kx.iter_mut().zip(b) {
        for k in 0..36 {
            rg[k] = bg[k] - rg[k];
        }
    }
    if how == Translations::Pin {
        constrain(kx, how);
    }
}

/// The start shared by the PCG loops: `x` moved into the handled subspace (pinning:
/// translations are null modes, so this changes nothing), the constrained right-hand sides
/// and the reference norm of each column: ‖b‖, floored so that a residual below the
/// round-off level of the right-hand side (RHS_ROUNDOFF × load scale) counts as converged:
/// a load that cancels at every grain, as in an affine lattice, is zero, not noise to chase.
/// The given K x0 is kept unless that move changed it (a shifted operator: K t = s t for a
/// translation t; the bonds alone give exactly 0). Projected translations leave b as it
/// is, so it is borrowed, not copied.
pub(super) fn prepare<'b, 'k>(
    a: &Operator,
    b: &'b [Block],
    load_scale: &[f64; 6],
    x: &mut [Block],
    kx0: Option<&'k [Block]>,
    opts: &SolveOptions,
) -> (Cow<'b, [Block]>, [f64; 6], Option<&'k [Block]>) {
    let how = opts.translations;
    let kx0 = kx0.filter(|_| how == Translations::Project || a.shift == 0.0);
    if how == Translations::Pin && !x.is_empty() {
        let t0: Vec<f64> = x[0][..18].to_vec();
        for g in x.iter_mut() {
            for (k, t) in t0.iter().enumerate() {
                g[k] -= t;
            }
        }
    }
    let bm = match how {
        Translations::Project => Cow::Borrowed(b),
        Translations::Pin => {
            let mut bm = b.to_vec();
            constrain(&mut bm, how);
            Cow::Owned(bm)
        }
    };
    let bnorm = reference_norms(&bm, load_scale, opts.tol);
    (bm, bnorm, kx0)
}

/// The reference norm of each strain column of `b`: ‖b‖, floored at [`RHS_ROUNDOFF`] ×
/// load scale / tol (see [`prepare`]).
pub(super) fn reference_norms(b: &[Block], load_scale: &[f64; 6], tol: f64) -> [f64; 6] {
    let mut bnorm = dots(b, b).map(f64::sqrt);
    for (bn, s) in bnorm.iter_mut().zip(load_scale) {
        *bn = bn.max(RHS_ROUNDOFF * s / tol);
    }
    bnorm
}

/// `Cancelled` once `cancel` is set: the poll at the start of every PCG iteration.
pub(super) fn poll(cancel: Option<&AtomicBool>) -> Result<()> {
    match cancel {
        Some(c) if c.load(Ordering::Relaxed) => Err(Error::Cancelled),
        _ => Ok(()),
    }
}

/// The mean z̄ = Σ z / n of each translation entry (dof 0..3 × 6 columns) from the sums
/// `zsum`, which the projection of the translations subtracts from z.
pub(super) fn mean_translation(zsum: &[f64; 18], n: usize) -> [f64; 18] {
    let inv_n = 1.0 / n as f64;
    zsum.map(|v| v * inv_n)
}

/// The start of an iteration shared by the PCG loops: the cancellation poll, a = K p
/// (added to `ap` when the caller has `zeroed` it; constrained; pinning: p vanishes on the
/// pinned entries, so pᵀ a is unchanged) and the step lengths α = r·z / pᵀ K p per active
/// column (a column whose pᵀ K p is not positive stops).
#[allow(clippy::too_many_arguments)]
pub(super) fn product_and_steps(
    a: &Operator,
    p: &[Block],
    ap: &mut [Block],
    zeroed: bool,
    how: Translations,
    rz: &[f64; 6],
    active: &mut [bool; 6],
    cancel: Option<&AtomicBool>,
) -> Result<[f64; 6]> {
    poll(cancel)?;
    let pap = if zeroed {
        a.add_energy(p, ap)
    } else {
        a.apply_energy(p, ap)
    };
    if how == Translations::Pin {
        constrain(ap, how);
    }
    let mut alpha = [0.0; 6];
    for q in 0..6 {
        if active[q] && pap[q] > 0.0 {
            alpha[q] = rz[q] / pap[q];
        } else {
            active[q] = false;
        }
    }
    Ok(alpha)
}

/// The end of an iteration shared by the PCG loops, after the preconditioner's pass gave
/// the sums `s`: the translations handled in them (projection: the mean z̄ is the returned
/// shift, r·(z − z̄) = r·z − z̄·Σr; pinning: z₀ := 0 on the translations and its share of
/// r·z removed), the converged columns dropped from `active` (‖r‖/‖b‖ ≤ tol), and
/// β = (r·z)_new / (r·z)_old. Returns (shift, β).
#[allow(clippy::too_many_arguments)]
pub(super) fn close(
    s: &mut Sums,
    how: Translations,
    r: &[Block],
    z: &mut [Block],
    bnorm: &[f64; 6],
    rz_old: &[f64; 6],
    active: &mut [bool; 6],
    tol: f64,
) -> ([f64; 18], [f64; 6]) {
    let mut shift = [0.0; 18];
    match how {
        Translations::Project => {
            shift = mean_translation(&s.zsum, z.len());
            for k in 0..18 {
                s.rz[k % 6] -= shift[k] * s.rsum[k];
            }
        }
        Translations::Pin => {
            for k in 0..18 {
                s.rz[k % 6] -= r[0][k] * z[0][k];
                z[0][k] = 0.0;
            }
        }
    }
    let e = relative(bnorm, &s.rr);
    for q in 0..6 {
        if e[q] <= tol {
            active[q] = false;
        }
    }
    let mut beta = [0.0; 6];
    for q in 0..6 {
        if active[q] && rz_old[q] != 0.0 {
            beta[q] = s.rz[q] / rz_old[q];
        }
    }
    (shift, beta)
}

/// ‖r‖/‖b‖ per column from the squared norms `rr`.
pub(super) fn relative(bnorm: &[f64; 6], rr: &[f64; 6]) -> [f64; 6] {
    std::array::from_fn(|q| {
        if bnorm[q] > 0.0 {
            rr[q].sqrt() / bnorm[q]
        } else {
            0.0
        }
    })
}

/// The outcome, with the true residual of the final iterate, formed in `scratch` (a
/// vector of the loop that is dead by now).
#[allow(clippy::too_many_arguments)]
pub(super) fn finish(
    a: &Operator,
    bm: &[Block],
    bnorm: &[f64; 6],
    x: &[Block],
    it: usize,
    opts: &SolveOptions,
    floppy_modes: usize,
    scratch: &mut [Block],
) -> PcgOutcome {
    let r = scratch;
    residual_into(a, bm, x, opts.translations, r);
    let worst = relative(bnorm, &dots(r, r))
        .iter()
        .cloned()
        .fold(0.0, f64::max);
    PcgOutcome {
        iterations: it,
        rel_residual: worst,
        converged: it < opts.max_iter || worst <= opts.tol,
        floppy_modes,
    }
}
