//! The Gauss–Seidel sweeps' storage ([`crate::solver::precond::sgs`]): the bonds as one-ended couplings
//! sorted by row, and the block inverses, both in single precision.
//!
//! Why single precision: the sweeps are the preconditioner, not the operator. Both sweeps
//! read the same rounded couplings and inverses, so the preconditioner is still
//! z = (D̃ + L̃ᵀ)⁻¹ D̃ (D̃ + L̃)⁻¹ r, symmetric and positive (semi-)definite, for a matrix
//! within a relative 6e-8 of K; the residual and the operator stay in double precision, so
//! the converged solution is that of K. It halves the bytes the sweeps stream (36 against
//! 72 per bond, 144 against 288 per block inverse).
//!
//! Rounding perturbs each entry of D_g⁺ by up to 6e-8 of it, which keeps D_g⁺ positive
//! definite only while its condition number stays below about 3e6. A Tikhonov shift of
//! 1e-12 makes the blocks of floppy grains 1e12-conditioned; the inverses then stay in
//! double precision ([`SINGLE_MAX_CONDITION`]). The couplings stay single either way: each
//! is one bond's stiffness.

use crate::solver::assembly::Block;
use crate::solver::kernels::BondOp;
use crate::solver::kernels::operator::by_row_stable;
use crate::solver::precond::{BlockJacobi, apply_block};

/// Largest [`BlockJacobi::condition`] (an upper bound of the blocks' condition numbers,
/// within 36×) whose block inverses the sweeps round to single precision; normal networks
/// have 80–220.
pub const SINGLE_MAX_CONDITION: f64 = 1e5;

/// The sweeps' block inverses D_g⁺ in the precision their conditioning allows.
#[derive(Clone, Debug)]
pub enum Inverses {
    Single(Vec<[f32; 36]>),
    Double(Vec<Block>),
}

impl Inverses {
    /// The inverses of `pre`, rounded to single precision when
    /// [`BlockJacobi::condition`] ≤ [`SINGLE_MAX_CONDITION`].
    pub fn of(pre: &BlockJacobi) -> Inverses {
        if pre.condition <= SINGLE_MAX_CONDITION {
            Inverses::Single(pre.inv.iter().map(|m| m.map(|v| v as f32)).collect())
        } else {
            Inverses::Double(pre.inv.clone())
        }
    }

    pub fn is_single(&self) -> bool {
        matches!(self, Inverses::Single(_))
    }

    /// D_g⁺ · acc for row g.
    #[inline(always)]
    pub fn apply(&self, g: usize, acc: &Block) -> Block {
        match self {
            Inverses::Single(v) => apply_single(&v[g], acc),
            Inverses::Double(v) => apply_block(&v[g], acc),
        }
    }
}

/// One bond as a coupling of the sweeps: the row at its other end, its unit normal, lever
/// arm ℓ (R) and stiffnesses k_n, k_t (Ẽ_g R), k_r, k_p (Ẽ_g R³), rounded to single
/// precision.
#[derive(Clone, Copy, Debug, Default)]
pub struct Coupling {
    pub other: u32,
    n: [f32; 3],
    l: f32,
    k: [f32; 4],
}

impl Coupling {
    fn of(b: &BondOp, other: u32) -> Coupling {
        Coupling {
            other,
            n: b.n.map(|v| v as f32),
            l: b.l as f32,
            k: [b.kn, b.kt, b.kr, b.kp].map(|v| v as f32),
        }
    }

    /// The bond in the kernels' double-precision form, both ends named by `other`.
    #[inline(always)]
    pub fn widen(&self) -> BondOp {
        let k = self.k.map(f64::from);
        BondOp {
            i: self.other,
            j: self.other,
            n: self.n.map(f64::from),
            l: f64::from(self.l),
            kn: k[0],
            kt: k[1],
            kr: k[2],
            kp: k[3],
        }
    }
}

/// m · r for one grain with a single-precision block m (6×6 times 6 columns, in double):
/// m widened first (four lanes at a time), then the double-precision product.
#[inline(always)]
pub fn apply_single(m: &[f32; 36], rg: &Block) -> Block {
    let m: Block = std::array::from_fn(|k| f64::from(m[k]));
    apply_block(&m, rg)
}

/// The bonds with i < j as couplings counting-sorted by `row` (which keeps the (i, j)
/// order inside a row), each naming the row `other`; with the row pointers.
pub fn by_row(
    n: usize,
    bonds: &[BondOp],
    row: impl Fn(&BondOp) -> u32,
    other: impl Fn(&BondOp) -> u32,
) -> (Vec<Coupling>, Vec<usize>) {
    let off = bonds.iter().filter(|b| b.i < b.j);
    by_row_stable(n, off, |b| row(b) as usize, |b| Coupling::of(b, other(b)))
}
