//! The bond kernel of the matrix-free operator, with runtime SIMD dispatch.
//!
//! One bond, 6 strain columns at once (layout `[dof * 6 + strain]` per grain, so the 6
//! columns of one degree of freedom are contiguous and the loop over them vectorises). With
//! t = D_u δu (bond force) and m = D_θ Δθ (bond moment):
//!
//! $$\delta u = u_j - u_i + \ell\, n \times (\theta_i + \theta_j),\qquad
//!   \Delta\theta = \theta_j - \theta_i,$$
//!
//! the gradient of the bond energy is −t on u_i, +t on u_j, ℓ (t × n) − m on θ_i and
//! ℓ (t × n) + m on θ_j, and twice the energy is t·δu + m·Δθ (eqs. 1–3).
//!
//! # Dispatch
//! The default x86-64 target has SSE2 only. [`Isa::detect`] checks at run time for
//! AVX-512 (F, VL, DQ) and for AVX2 and FMA (`is_x86_feature_detected!`), and the same
//! generic code is compiled three times: in a `#[target_feature(enable =
//! "avx512f,avx512vl,avx512dq,avx2,fma")]` function (8-wide vectors where a loop runs over
//! the 36 entries of a block, fused multiply-adds), in a `#[target_feature(enable =
//! "avx2,fma")]` one (4-wide) and as the portable fallback. The two SIMD paths compute the
//! same fused operations in the same order, so they agree bit for bit; the portable path
//! differs from them by round-off (FMA rounds once).

// Index loops over the 6 strain columns and 6 dofs mirror the formulas.
#![allow(clippy::needless_range_loop)]

pub(crate) mod operator;
pub(crate) mod passes;

use crate::solver::assembly::Block;

/// Compact bond record for the operator: rows, unit normal, lever arm, stiffnesses.
#[derive(Clone, Copy, Debug, Default)]
pub struct BondOp {
    pub i: u32,
    pub j: u32,
    /// Unit normal r/|r|.
    pub n: [f64; 3],
    /// Lever arm ℓ = |r|/2, in R.
    pub l: f64,
    /// k_n, k_t (Ẽ_g R), k_r, k_p (Ẽ_g R³).
    pub kn: f64,
    pub kt: f64,
    pub kr: f64,
    pub kp: f64,
}

/// Instruction set used by the kernels.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Isa {
    /// Portable code (SSE2 on x86-64).
    Portable,
    /// AVX2 + FMA, detected at run time.
    Avx2Fma,
    /// AVX-512 (F, VL, DQ) with AVX2 + FMA, detected at run time.
    Avx512,
}

impl Isa {
    /// Every instruction set, the portable one first.
    pub const ALL: [Isa; 3] = [Isa::Portable, Isa::Avx2Fma, Isa::Avx512];

    /// The best instruction set this CPU supports.
    pub fn detect() -> Isa {
        [Isa::Avx512, Isa::Avx2Fma]
            .into_iter()
            .find(|i| i.available())
            .unwrap_or(Isa::Portable)
    }

    /// Whether this CPU has the features of this instruction set (checked at run time).
    pub fn available(self) -> bool {
        #[cfg(target_arch = "x86_64")]
        {
            let avx2 =
                || std::is_x86_feature_detected!("avx2") && std::is_x86_feature_detected!("fma");
            match self {
                Isa::Portable => true,
                Isa::Avx2Fma => avx2(),
                Isa::Avx512 => {
                    avx2()
                        && std::is_x86_feature_detected!("avx512f")
                        && std::is_x86_feature_detected!("avx512vl")
                        && std::is_x86_feature_detected!("avx512dq")
                }
            }
        }
        #[cfg(not(target_arch = "x86_64"))]
        {
            self == Isa::Portable
        }
    }

    /// True if this is [`Isa::Avx2Fma`] *and* the CPU has both features (checked at run
    /// time, so a hand-made `Isa::Avx2Fma` on an older CPU falls back to portable code).
    pub fn is_avx2_fma(self) -> bool {
        self == Isa::Avx2Fma && self.available()
    }

    /// True if this is [`Isa::Avx512`] *and* the CPU has its features (else the kernels
    /// fall back to portable code).
    pub fn is_avx512(self) -> bool {
        self == Isa::Avx512 && self.available()
    }

    /// "avx512", "avx2+fma" or "portable".
    pub fn name(self) -> &'static str {
        match self {
            Isa::Portable => "portable",
            Isa::Avx2Fma => "avx2+fma",
            Isa::Avx512 => "avx512",
        }
    }
}

/// One strain column of a bond: the force t = D_u δu = k_t δu + (k_n − k_t)(n·δu) n, the
/// moment m = D_θ Δθ = k_r Δθ + (k_p − k_r)(n·Δθ) n (eqs. 1–3) and the lever term
/// c = ℓ (t × n) of the moments on both ends.
#[inline(always)]
fn response<const F: bool>(
    b: &BondOp,
    du: [f64; 3],
    a: [f64; 3],
) -> ([f64; 3], [f64; 3], [f64; 3]) {
    let [nx, ny, nz] = b.n;
    let dn = madd::<F>(nx, du[0], madd::<F>(ny, du[1], nz * du[2])) * (b.kn - b.kt);
    let t = [
        madd::<F>(b.kt, du[0], dn * nx),
        madd::<F>(b.kt, du[1], dn * ny),
        madd::<F>(b.kt, du[2], dn * nz),
    ];
    let an = madd::<F>(nx, a[0], madd::<F>(ny, a[1], nz * a[2])) * (b.kp - b.kr);
    let m = [
        madd::<F>(b.kr, a[0], an * nx),
        madd::<F>(b.kr, a[1], an * ny),
        madd::<F>(b.kr, a[2], an * nz),
    ];
    let c = [
        b.l * madd::<F>(t[1], nz, -t[2] * ny),
        b.l * madd::<F>(t[2], nx, -t[0] * nz),
        b.l * madd::<F>(t[0], ny, -t[1] * nx),
    ];
    (t, m, c)
}

/// `col(q)` for the 6 strain columns, as three loops of 2 (see [`bond`]).
#[inline(always)]
fn in_pairs(mut col: impl FnMut(usize)) {
    for q in 0..2 {
        col(q);
    }
    for q in 2..4 {
        col(q);
    }
    for q in 4..6 {
        col(q);
    }
}

#[inline(always)]
fn madd<const F: bool>(a: f64, b: f64, c: f64) -> f64 {
    if F { a.mul_add(b, c) } else { a * b + c }
}

/// Forces of bond `b` on its two grains from the fluctuations `xi`, `xj` (6 columns), added
/// to `yi`, `yj`; twice the bond energy of each column is added to `e` when `E`.
#[inline(always)]
#[allow(clippy::too_many_arguments)]
fn bond<const F: bool, const E: bool, const WI: bool, const WJ: bool>(
    b: &BondOp,
    xi: &Block,
    xj: &Block,
    yi: &mut Block,
    yj: &mut Block,
    e: &mut [f64; 6],
    ew: f64,
) {
    let [nx, ny, nz] = b.n;
    let l = b.l;
    let col = |q: usize| {
        let (sx, sy, sz) = (
            xi[18 + q] + xj[18 + q],
            xi[24 + q] + xj[24 + q],
            xi[30 + q] + xj[30 + q],
        );
        let dux = madd::<F>(l, madd::<F>(ny, sz, -nz * sy), xj[q] - xi[q]);
        let duy = madd::<F>(l, madd::<F>(nz, sx, -nx * sz), xj[6 + q] - xi[6 + q]);
        let duz = madd::<F>(l, madd::<F>(nx, sy, -ny * sx), xj[12 + q] - xi[12 + q]);
        let (ax, ay, az) = (
            xj[18 + q] - xi[18 + q],
            xj[24 + q] - xi[24 + q],
            xj[30 + q] - xi[30 + q],
        );
        let ([tx, ty, tz], [mx, my, mz], [cx, cy, cz]) =
            response::<F>(b, [dux, duy, duz], [ax, ay, az]);
        if WI {
            yi[q] -= tx;
            yi[6 + q] -= ty;
            yi[12 + q] -= tz;
            yi[18 + q] += cx - mx;
            yi[24 + q] += cy - my;
            yi[30 + q] += cz - mz;
        }
        if WJ {
            yj[q] += tx;
            yj[6 + q] += ty;
            yj[12 + q] += tz;
            yj[18 + q] += cx + mx;
            yj[24 + q] += cy + my;
            yj[30 + q] += cz + mz;
        }
        if E {
            let w = madd::<F>(tx, dux, madd::<F>(ty, duy, tz * duz))
                + madd::<F>(mx, ax, madd::<F>(my, ay, mz * az));
            e[q] = madd::<F>(ew, w, e[q]);
        }
    };
    // The 6 columns in three loops of 2: LLVM then uses 2-wide vectors throughout. One
    // loop of 6 becomes 4-wide plus masked 2-wide loads and stores, and a masked store
    // cannot forward to the next bond's load of the same row: K x 0.42–0.55 → 0.30 ms
    // (thread CPU, minimum of 50, interleaved binaries; 4 + 2 columns: 0.57).
    in_pairs(col);
}

/// Which ends of the bonds of one list are written (the others belong to another part).
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Ends {
    Both,
    /// Both, for the bonds whose j end lies in the rows written (the others are skipped).
    Inside,
    OnlyI,
    OnlyJ,
}

/// y[·] += forces of `bonds` (rows offset by `base`: `y[0]` is row `base`); returns twice
/// the energy of the written bonds when `E` (boundary bonds count half on each side).
#[inline(always)]
fn bonds_impl<const F: bool, const E: bool>(
    bonds: &[BondOp],
    ends: Ends,
    x: &[Block],
    y: &mut [Block],
    base: usize,
) -> [f64; 6] {
    let mut e = [0.0; 6];
    let mut scratch = [0.0; 36];
    match ends {
        Ends::Both | Ends::Inside => {
            for b in bonds {
                let (i, j) = (b.i as usize - base, b.j as usize - base);
                if ends == Ends::Inside && j >= y.len() {
                    continue;
                }
                let (xi, xj) = (&x[b.i as usize], &x[b.j as usize]);
                if i == j {
                    // A grain bonded to its own periodic image (tiny cells): both ends
                    // write the same row.
                    let mut yj = [0.0; 36];
                    bond::<F, E, true, true>(b, xi, xj, &mut y[i], &mut yj, &mut e, 1.0);
                    for (v, w) in y[i].iter_mut().zip(yj) {
                        *v += w;
                    }
                    continue;
                }
                let (lo, hi) = y.split_at_mut(j);
                bond::<F, E, true, true>(b, xi, xj, &mut lo[i], &mut hi[0], &mut e, 1.0);
            }
        }
        Ends::OnlyI => {
            for b in bonds {
                let yi = &mut y[b.i as usize - base];
                let (xi, xj) = (&x[b.i as usize], &x[b.j as usize]);
                bond::<F, E, true, false>(b, xi, xj, yi, &mut scratch, &mut e, 0.5);
            }
        }
        Ends::OnlyJ => {
            for b in bonds {
                let yj = &mut y[b.j as usize - base];
                let (xi, xj) = (&x[b.i as usize], &x[b.j as usize]);
                bond::<F, E, false, true>(b, xi, xj, &mut scratch, yj, &mut e, 0.5);
            }
        }
    }
    e
}

#[cfg(target_arch = "x86_64")]
#[target_feature(enable = "avx2,fma")]
fn bonds_avx2<const E: bool>(
    bonds: &[BondOp],
    ends: Ends,
    x: &[Block],
    y: &mut [Block],
    base: usize,
) -> [f64; 6] {
    bonds_impl::<true, E>(bonds, ends, x, y, base)
}

#[cfg(target_arch = "x86_64")]
#[target_feature(enable = "avx512f,avx512vl,avx512dq,avx2,fma")]
fn bonds_avx512<const E: bool>(
    bonds: &[BondOp],
    ends: Ends,
    x: &[Block],
    y: &mut [Block],
    base: usize,
) -> [f64; 6] {
    bonds_impl::<true, E>(bonds, ends, x, y, base)
}

/// Add the forces of `bonds` to `y` (whose first block is row `base` of the full vector
/// `x`); with `energy`, return twice their energy per column (xᵀ K_bonds x).
pub fn add_bond_forces(
    isa: Isa,
    energy: bool,
    bonds: &[BondOp],
    ends: Ends,
    x: &[Block],
    y: &mut [Block],
    base: usize,
) -> [f64; 6] {
    #[cfg(target_arch = "x86_64")]
    if isa.is_avx512() {
        // SAFETY: `is_avx512` checked the CPU features at run time.
        return unsafe {
            if energy {
                bonds_avx512::<true>(bonds, ends, x, y, base)
            } else {
                bonds_avx512::<false>(bonds, ends, x, y, base)
            }
        };
    }
    #[cfg(target_arch = "x86_64")]
    if isa.is_avx2_fma() {
        // SAFETY: `is_avx2_fma` checked the CPU features at run time.
        return unsafe {
            if energy {
                bonds_avx2::<true>(bonds, ends, x, y, base)
            } else {
                bonds_avx2::<false>(bonds, ends, x, y, base)
            }
        };
    }
    let _ = isa;
    if energy {
        bonds_impl::<false, true>(bonds, ends, x, y, base)
    } else {
        bonds_impl::<false, false>(bonds, ends, x, y, base)
    }
}

/// y_i += −t, ℓ (t × n) − m and y_j += t, ℓ (t × n) + m: the forces and moments of bond `b`
/// on its two ends from their displacements `xi`, `xj` (6 columns).
#[inline(always)]
pub fn add_bond_pair<const F: bool>(
    b: &BondOp,
    xi: &Block,
    xj: &Block,
    yi: &mut Block,
    yj: &mut Block,
) {
    bond::<F, false, true, true>(b, xi, xj, yi, yj, &mut [0.0; 6], 0.0)
}

/// acc += K_ji x_i: the force and moment on the j end of bond `b` when only its i end moves
/// by `xi` (δu = −u_i + ℓ n × θ_i, Δθ = −θ_i; +t on u_j, ℓ (t × n) + m on θ_j). The
/// coupling block of the forward Gauss–Seidel sweep ([`crate::solver::precond::sgs`]).
#[inline(always)]
pub fn add_coupling_ji<const F: bool>(b: &BondOp, xi: &Block, acc: &mut Block) {
    coupling::<F, true>(b, xi, acc)
}

/// acc += K_ij x_j: the force and moment on the i end of bond `b` when only its j end moves
/// by `xj` (δu = u_j + ℓ n × θ_j, Δθ = θ_j; −t on u_i, ℓ (t × n) − m on θ_i). The coupling
/// block of the backward sweep.
#[inline(always)]
pub fn add_coupling_ij<const F: bool>(b: &BondOp, xj: &Block, acc: &mut Block) {
    coupling::<F, false>(b, xj, acc)
}

/// The one-ended bond kernel of [`add_coupling_ji`] (`FROM_I`) and [`add_coupling_ij`].
#[inline(always)]
fn coupling<const F: bool, const FROM_I: bool>(b: &BondOp, xs: &Block, acc: &mut Block) {
    let [nx, ny, nz] = b.n;
    let l = b.l;
    // The moving end's displacement enters δu and Δθ with this sign.
    let s = if FROM_I { -1.0 } else { 1.0 };
    let col = |q: usize| {
        let (tx0, ty0, tz0) = (xs[18 + q], xs[24 + q], xs[30 + q]);
        let dux = madd::<F>(l, madd::<F>(ny, tz0, -nz * ty0), s * xs[q]);
        let duy = madd::<F>(l, madd::<F>(nz, tx0, -nx * tz0), s * xs[6 + q]);
        let duz = madd::<F>(l, madd::<F>(nx, ty0, -ny * tx0), s * xs[12 + q]);
        let a = [s * tx0, s * ty0, s * tz0];
        let ([tx, ty, tz], [mx, my, mz], [cx, cy, cz]) = response::<F>(b, [dux, duy, duz], a);
        if FROM_I {
            acc[q] += tx;
            acc[6 + q] += ty;
            acc[12 + q] += tz;
            acc[18 + q] += cx + mx;
            acc[24 + q] += cy + my;
            acc[30 + q] += cz + mz;
        } else {
            acc[q] -= tx;
            acc[6 + q] -= ty;
            acc[12 + q] -= tz;
            acc[18 + q] += cx - mx;
            acc[24 + q] += cy - my;
            acc[30 + q] += cz - mz;
        }
    };
    // Columns in pairs, as in `bond`: 0.91–1.04 → 0.61–0.69 ms per SGS application
    // (thread CPU, interleaved binaries; 4 + 2 columns measured the same).
    in_pairs(col);
}
