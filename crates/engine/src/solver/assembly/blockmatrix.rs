//! The assembled block-sparse stiffness matrix (6×6 blocks, both triangles stored): its
//! type, sparsity pattern and product, used by the direct solver and the tests
//! ([`crate::solver::assembly::System::assemble`]); the PCG path is matrix-free ([`crate::solver::kernels::operator`]).

use crate::solver::assembly::{Block, Element};

/// `Aᵀ M B` for 6×6 row-major blocks.
pub fn at_m_b(a: &Block, m: &Block, b: &Block) -> Block {
    let mut mb = [0.0; 36];
    for r in 0..6 {
        for c in 0..6 {
            mb[r * 6 + c] = (0..6).map(|k| m[r * 6 + k] * b[k * 6 + c]).sum();
        }
    }
    let mut out = [0.0; 36];
    for r in 0..6 {
        for c in 0..6 {
            out[r * 6 + c] = (0..6).map(|k| a[k * 6 + r] * mb[k * 6 + c]).sum();
        }
    }
    out
}

/// Block-sparse symmetric matrix (both triangles stored), 6×6 blocks, rows sorted.
#[derive(Clone, Debug)]
pub struct BlockMatrix {
    /// Number of block rows (kept grains).
    pub n: usize,
    pub row_ptr: Vec<usize>,
    pub col: Vec<u32>,
    pub val: Vec<Block>,
    /// Position of the diagonal block of each row in `val`.
    pub diag: Vec<usize>,
}

impl BlockMatrix {
    /// Position in `val` of block (r, c), which must be in the pattern.
    pub fn find(&self, r: usize, c: usize) -> usize {
        let s = &self.col[self.row_ptr[r]..self.row_ptr[r + 1]];
        self.row_ptr[r] + s.binary_search(&(c as u32)).expect("block in pattern")
    }

    /// y = A x for 6 right-hand sides at once; a vector is one `[f64; 36]` per grain,
    /// laid out `[dof * 6 + rhs]`.
    pub fn mul(&self, x: &[Block], y: &mut [Block]) {
        for (r, yr) in y.iter_mut().enumerate() {
            let mut acc = [0.0; 36];
            for k in self.row_ptr[r]..self.row_ptr[r + 1] {
                let a = &self.val[k];
                let xb = &x[self.col[k] as usize];
                for d in 0..6 {
                    let row = &mut acc[d * 6..d * 6 + 6];
                    for e in 0..6 {
                        let s = a[d * 6 + e];
                        let xe = &xb[e * 6..e * 6 + 6];
                        for q in 0..6 {
                            row[q] += s * xe[q];
                        }
                    }
                }
            }
            *yr = acc;
        }
    }

    /// Number of stored scalar entries (36 per block), for memory reports.
    pub fn nnz(&self) -> usize {
        self.val.len() * 36
    }
}

/// Sparsity pattern: diagonal plus both (i, j) and (j, i) for every element.
pub(crate) fn pattern(n: usize, elements: &[Element]) -> BlockMatrix {
    let mut cols: Vec<Vec<u32>> = (0..n).map(|r| vec![r as u32]).collect();
    for e in elements {
        cols[e.i].push(e.j as u32);
        cols[e.j].push(e.i as u32);
    }
    let mut row_ptr = Vec::with_capacity(n + 1);
    let mut col = Vec::new();
    let mut diag = Vec::with_capacity(n);
    row_ptr.push(0);
    for (r, c) in cols.iter_mut().enumerate() {
        c.sort_unstable();
        c.dedup();
        let base = col.len();
        diag.push(base + c.binary_search(&(r as u32)).expect("diagonal"));
        col.extend_from_slice(c);
        row_ptr.push(col.len());
    }
    let val = vec![[0.0; 36]; col.len()];
    BlockMatrix {
        n,
        row_ptr,
        col,
        val,
        diag,
    }
}
