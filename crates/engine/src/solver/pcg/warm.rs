//! Warm starts for the moduli solve: the projection ("Galerkin") start over previous
//! solutions, used by [`crate::solver::solve`] before PCG ([`crate::solver::pcg::solve`]) when only
//! parameters moved.

// Index loops over the 6 strain columns and 6 dofs mirror the formulas.
#![allow(clippy::needless_range_loop)]

use crate::solver::assembly::Block;
use crate::solver::kernels::Isa;
use crate::solver::kernels::operator::Operator;
use crate::solver::pcg::shared::{PcgOutcome, reference_norms, relative};
use crate::solver::{SolveOptions, Translations};

/// Relative eigenvalue below which a direction of the warm-start Gram matrix is dropped
/// (previous solutions at nearby parameters are nearly parallel).
pub const GALERKIN_EIG_REL: f64 = 1e-11;

/// Best start in the span of previous solutions (a projection warm start, Fischer, Comput.
/// Methods Appl. Mech. Engrg. 163, 1998): with X = [S₁ … S_m] the 6m columns of the `m`
/// previous solutions `starts` (mapped to this system's rows), x ← X C where C minimises the
/// energy error ½xᵀKx − xᵀB of every strain column, (XᵀKX) C = XᵀB, a small dense problem
/// (6m × 6m) solved by a pseudo-inverse on the diagonally scaled Gram matrix.
///
/// With one previous solution this rescales and mixes its 6 columns (exact when only a
/// uniform stiffness scale changed, e.g. G_c with c0 fixed); with two or more it also
/// extrapolates along a slider's path. It never raises the energy error of the start above
/// that of the plain warm start S₁ (C = [I 0 …] is a candidate), up to the dropped
/// directions. Costs m products K S_k plus O(N m²) for the Gram matrix.
///
/// Returns K x = Σ (K S_k) C_k when it replaced `x` (no further product: the start's
/// residual B − K x for [`converged_start`]); `None` when it left `x` as it was.
pub fn galerkin_start<S: AsRef<[Block]>>(
    a: &Operator,
    b: &[Block],
    starts: &[S],
    x: &mut [Block],
) -> Option<Vec<Block>> {
    let starts: Vec<&[Block]> = starts.iter().map(|s| s.as_ref()).collect();
    let m = starts.len();
    if m == 0 {
        return None;
    }
    let n = a.n;
    let ks: Vec<Vec<Block>> = starts
        .iter()
        .map(|s| {
            let mut y = vec![[0.0; 36]; n];
            a.apply(s, &mut y);
            y
        })
        .collect();
    // 6×6 blocks: gb[k·m + l] = S_kᵀ K S_l (k ≤ l), fb[k] = S_kᵀ B.
    let mut gb = vec![[[0.0f64; 6]; 6]; m * m];
    let mut fb = vec![[[0.0f64; 6]; 6]; m];
    gram(a.isa, &starts, &ks, b, &mut gb, &mut fb);
    let (g, f) = gram_matrices(&gb, &fb, m);
    let c = energy_minimiser(g, f)?;
    let cb: Vec<[[f64; 6]; 6]> = (0..m)
        .map(|k| std::array::from_fn(|p| std::array::from_fn(|q| c[(6 * k + p, q)])))
        .collect();
    let mut kx = vec![[0.0; 36]; n];
    combine(a.isa, &starts, &ks, &cb, x, &mut kx);
    Some(kx)
}

/// The dense Galerkin problem of [`galerkin_start`] from its 6×6 blocks: G (6m × 6m, upper
/// triangle filled) and F = Sᵀ B (6m × 6).
fn gram_matrices(
    gb: &[[[f64; 6]; 6]],
    fb: &[[[f64; 6]; 6]],
    m: usize,
) -> (nalgebra::DMatrix<f64>, nalgebra::DMatrix<f64>) {
    let nc = 6 * m;
    let mut g = nalgebra::DMatrix::<f64>::zeros(nc, nc);
    let mut f = nalgebra::DMatrix::<f64>::zeros(nc, 6);
    for k in 0..m {
        for p in 0..6 {
            for l in k..m {
                for q in 0..6 {
                    g[(6 * k + p, 6 * l + q)] = gb[k * m + l][p][q];
                }
            }
            for q in 0..6 {
                f[(6 * k + p, q)] = fb[k][p][q];
            }
        }
    }
    (g, f)
}

/// C minimising the energy error, G C = F, by the pseudo-inverse of G symmetrised and
/// scaled to unit diagonal (eigenvalues below [`GALERKIN_EIG_REL`] × the largest dropped).
/// `None` when nothing in the span carries energy.
fn energy_minimiser(
    mut g: nalgebra::DMatrix<f64>,
    mut f: nalgebra::DMatrix<f64>,
) -> Option<nalgebra::DMatrix<f64>> {
    let nc = g.nrows();
    // Symmetrise (upper triangle accumulated; K is symmetric) and scale to unit diagonal.
    let mut scale = vec![0.0; nc];
    for i in 0..nc {
        for j in 0..i {
            g[(i, j)] = g[(j, i)];
        }
        scale[i] = if g[(i, i)] > 0.0 && g[(i, i)].is_finite() {
            1.0 / g[(i, i)].sqrt()
        } else {
            0.0
        };
    }
    if scale.iter().all(|&s| s == 0.0) {
        return None; // nothing with energy in the span (e.g. an affine lattice: x = 0)
    }
    for i in 0..nc {
        for j in 0..nc {
            g[(i, j)] *= scale[i] * scale[j];
        }
        for q in 0..6 {
            f[(i, q)] *= scale[i];
        }
    }
    let eig = nalgebra::SymmetricEigen::new(g);
    let lmax = eig.eigenvalues.iter().cloned().fold(0.0, f64::max);
    if !(lmax > 0.0 && lmax.is_finite()) {
        return None;
    }
    let mut c = nalgebra::DMatrix::<f64>::zeros(nc, 6);
    for (k, &lam) in eig.eigenvalues.iter().enumerate() {
        if lam > GALERKIN_EIG_REL * lmax {
            let v = eig.eigenvectors.column(k);
            let vf = v.transpose() * &f; // 1 × 6
            c += (v * vf) / lam;
        }
    }
    for i in 0..nc {
        for q in 0..6 {
            c[(i, q)] *= scale[i];
        }
    }
    Some(c)
}

/// The outcome of a solve that needs no PCG iteration: when the start `x` (with
/// `kx` = K x from [`galerkin_start`]) already meets `opts.tol` on every strain column,
/// its true residual B − K x is recomputed with one product and, if it meets the
/// tolerance too, returned as a 0-iteration outcome (the same measure as
/// [`crate::solver::pcg::solve_with`]'s final residual: ‖b‖ floored at `crate::solver::pcg::shared::RHS_ROUNDOFF` × load
/// scale / tol). `None`: PCG has to run. Only with [`Translations::Project`] (pinning
/// also shifts the start, which PCG does).
pub fn converged_start(
    a: &Operator,
    b: &[Block],
    load_scale: &[f64; 6],
    x: &[Block],
    kx: &[Block],
    opts: &SolveOptions,
    floppy_modes: usize,
) -> Option<PcgOutcome> {
    if opts.translations != Translations::Project {
        return None;
    }
    let bnorm = reference_norms(b, load_scale, opts.tol);
    let worst = |kx: &[Block]| {
        let mut rr = [0.0; 6];
        for (bg, kg) in b.iter().zip(kx) {
            for k in 0..36 {
                let r = bg[k] - kg[k];
                rr[k % 6] += r * r;
            }
        }
        relative(&bnorm, &rr).into_iter().fold(0.0, f64::max)
    };
    if worst(kx) > opts.tol {
        return None;
    }
    let mut true_kx = vec![[0.0; 36]; a.n];
    a.apply(x, &mut true_kx);
    let rel_residual = worst(&true_kx);
    (rel_residual <= opts.tol).then_some(PcgOutcome {
        iterations: 0,
        rel_residual,
        converged: true,
        floppy_modes,
    })
}

/// acc[p][q] += Σ_d s[d·6 + p] y[d·6 + q] (one row's share of a 6×6 Gram block).
#[inline(always)]
fn gram_block(acc: &mut [[f64; 6]; 6], s: &Block, y: &Block) {
    for d in 0..6 {
        for p in 0..6 {
            let sp = s[d * 6 + p];
            for q in 0..6 {
                acc[p][q] += sp * y[d * 6 + q];
            }
        }
    }
}

type Gram6 = [[f64; 6]; 6];

/// The Gram pass, row by row with fixed-size loops (the inner q loop vectorises).
#[inline(always)]
fn gram_impl(
    starts: &[&[Block]],
    ks: &[Vec<Block>],
    b: &[Block],
    gb: &mut [Gram6],
    fb: &mut [Gram6],
) {
    let m = starts.len();
    for (row, brow) in b.iter().enumerate() {
        for k in 0..m {
            let s = &starts[k][row];
            for l in k..m {
                gram_block(&mut gb[k * m + l], s, &ks[l][row]);
            }
            gram_block(&mut fb[k], s, brow);
        }
    }
}

/// x = Σ_k S_k C_k and K x = Σ_k (K S_k) C_k, row by row.
#[inline(always)]
fn combine_impl(
    starts: &[&[Block]],
    ks: &[Vec<Block>],
    cb: &[Gram6],
    x: &mut [Block],
    kx: &mut [Block],
) {
    for (row, (xg, kg)) in x.iter_mut().zip(kx.iter_mut()).enumerate() {
        let mut out = [0.0; 36];
        let mut kout = [0.0; 36];
        for (k, ck) in cb.iter().enumerate() {
            let s = &starts[k][row];
            let y = &ks[k][row];
            for d in 0..6 {
                for p in 0..6 {
                    let (sv, yv) = (s[d * 6 + p], y[d * 6 + p]);
                    for q in 0..6 {
                        out[d * 6 + q] += sv * ck[p][q];
                        kout[d * 6 + q] += yv * ck[p][q];
                    }
                }
            }
        }
        *xg = out;
        *kg = kout;
    }
}

// The same two passes compiled with AVX2 enabled (4-wide vectors; the sums stay separate
// multiplies and adds, Rust does not fuse a·b + c), chosen at run time like the bond kernel
// ([`crate::solver::kernels`]). On SSE2 the two were ≈ 10 % of the samples of a 0-iteration update
// with 3 starts (perf of benches/solver.rs `-- --update-loop-c0`).
#[cfg(target_arch = "x86_64")]
#[target_feature(enable = "avx2,fma")]
fn gram_avx2(
    starts: &[&[Block]],
    ks: &[Vec<Block>],
    b: &[Block],
    gb: &mut [Gram6],
    fb: &mut [Gram6],
) {
    gram_impl(starts, ks, b, gb, fb)
}

#[cfg(target_arch = "x86_64")]
#[target_feature(enable = "avx2,fma")]
fn combine_avx2(
    starts: &[&[Block]],
    ks: &[Vec<Block>],
    cb: &[Gram6],
    x: &mut [Block],
    kx: &mut [Block],
) {
    combine_impl(starts, ks, cb, x, kx)
}

#[cfg(target_arch = "x86_64")]
#[target_feature(enable = "avx512f,avx512vl,avx512dq,avx2,fma")]
fn gram_avx512(
    starts: &[&[Block]],
    ks: &[Vec<Block>],
    b: &[Block],
    gb: &mut [Gram6],
    fb: &mut [Gram6],
) {
    gram_impl(starts, ks, b, gb, fb)
}

#[cfg(target_arch = "x86_64")]
#[target_feature(enable = "avx512f,avx512vl,avx512dq,avx2,fma")]
fn combine_avx512(
    starts: &[&[Block]],
    ks: &[Vec<Block>],
    cb: &[Gram6],
    x: &mut [Block],
    kx: &mut [Block],
) {
    combine_impl(starts, ks, cb, x, kx)
}

fn gram(
    isa: Isa,
    starts: &[&[Block]],
    ks: &[Vec<Block>],
    b: &[Block],
    gb: &mut [Gram6],
    fb: &mut [Gram6],
) {
    #[cfg(target_arch = "x86_64")]
    if isa.is_avx512() {
        // SAFETY: `is_avx512` checked the CPU features at run time.
        return unsafe { gram_avx512(starts, ks, b, gb, fb) };
    }
    #[cfg(target_arch = "x86_64")]
    if isa.is_avx2_fma() {
        // SAFETY: `is_avx2_fma` checked the CPU features at run time.
        return unsafe { gram_avx2(starts, ks, b, gb, fb) };
    }
    let _ = isa;
    gram_impl(starts, ks, b, gb, fb)
}

fn combine(
    isa: Isa,
    starts: &[&[Block]],
    ks: &[Vec<Block>],
    cb: &[Gram6],
    x: &mut [Block],
    kx: &mut [Block],
) {
    #[cfg(target_arch = "x86_64")]
    if isa.is_avx512() {
        // SAFETY: `is_avx512` checked the CPU features at run time.
        return unsafe { combine_avx512(starts, ks, cb, x, kx) };
    }
    #[cfg(target_arch = "x86_64")]
    if isa.is_avx2_fma() {
        // SAFETY: `is_avx2_fma` checked the CPU features at run time.
        return unsafe { combine_avx2(starts, ks, cb, x, kx) };
    }
    let _ = isa;
    combine_impl(starts, ks, cb, x, kx)
}
