//! Matrix-free application of the stiffness matrix, bond by bond (the PCG hot loop).
//!
//! y = K x is Σ_bonds Bᵀ D B x evaluated directly from the bond data (ℓ, n, k_n, k_t, k_r,
//! k_p) rather than from the four assembled 6×6 blocks per bond: about 80 flops per bond
//! and strain instead of 290, and 11 numbers per bond in memory instead of 144. The
//! assembled matrix of [`super::assembly`] stays the reference (tests compare the two) and
//! feeds the preconditioner and the direct solver.
//!
//! With t = D_u δu (bond force) and m = D_θ Δθ (bond moment), the gradient is
//! −t on u_i, +t on u_j, ℓ (t × n) − m on θ_i and ℓ (t × n) + m on θ_j.

use super::assembly::{Block, Element};

/// Compact bond record for the operator.
#[derive(Clone, Copy, Debug)]
pub struct BondOp {
    pub i: u32,
    pub j: u32,
    pub n: [f64; 3],
    pub l: f64,
    pub kn: f64,
    pub kt: f64,
    pub kr: f64,
    pub kp: f64,
}

/// The matrix-free stiffness operator of a network, plus an optional diagonal shift.
#[derive(Clone, Debug)]
pub struct Operator {
    pub n: usize,
    pub bonds: Vec<BondOp>,
    /// Added to every diagonal entry (absolute, Ẽ_g R or Ẽ_g R³): Tikhonov regularisation.
    pub shift: f64,
}

impl Operator {
    /// Operator of `elements` on `n` grains.
    pub fn new(n: usize, elements: &[Element], shift: f64) -> Operator {
        let mut bonds: Vec<BondOp> = elements
            .iter()
            .map(|e| BondOp {
                i: e.i as u32,
                j: e.j as u32,
                n: e.n,
                l: e.l,
                kn: e.kn,
                kt: e.kt,
                kr: e.kr,
                kp: e.kp,
            })
            .collect();
        // Bonds sorted by first grain: the scatter then walks memory mostly forward.
        bonds.sort_by_key(|b| (b.i, b.j));
        Operator { n, bonds, shift }
    }

    /// y = K x for the 6 columns (layout `[dof * 6 + strain]` per grain).
    pub fn apply(&self, x: &[Block], y: &mut [Block]) {
        for (yg, xg) in y.iter_mut().zip(x) {
            for k in 0..36 {
                yg[k] = self.shift * xg[k];
            }
        }
        for b in &self.bonds {
            let (i, j) = (b.i as usize, b.j as usize);
            let (fi, fj) = bond_forces(b, &x[i], &x[j]);
            for k in 0..36 {
                y[i][k] += fi[k];
            }
            for k in 0..36 {
                y[j][k] += fj[k];
            }
        }
    }
}

/// Gradient contributions of one bond on its two grains, 6 columns at once.
#[inline(always)]
fn bond_forces(b: &BondOp, xi: &Block, xj: &Block) -> (Block, Block) {
    let [nx, ny, nz] = b.n;
    let mut fi = [0.0; 36];
    let mut fj = [0.0; 36];
    let dkn = b.kn - b.kt;
    let dkp = b.kp - b.kr;
    for q in 0..6 {
        let (uix, uiy, uiz) = (xi[q], xi[6 + q], xi[12 + q]);
        let (tix, tiy, tiz) = (xi[18 + q], xi[24 + q], xi[30 + q]);
        let (ujx, ujy, ujz) = (xj[q], xj[6 + q], xj[12 + q]);
        let (tjx, tjy, tjz) = (xj[18 + q], xj[24 + q], xj[30 + q]);
        // δu = u_j − u_i + ℓ n × (θ_i + θ_j)
        let (sx, sy, sz) = (tix + tjx, tiy + tjy, tiz + tjz);
        let dux = ujx - uix + b.l * (ny * sz - nz * sy);
        let duy = ujy - uiy + b.l * (nz * sx - nx * sz);
        let duz = ujz - uiz + b.l * (nx * sy - ny * sx);
        let dn = nx * dux + ny * duy + nz * duz;
        let tx = b.kt * dux + dkn * dn * nx;
        let ty = b.kt * duy + dkn * dn * ny;
        let tz = b.kt * duz + dkn * dn * nz;
        // Δθ = θ_j − θ_i
        let (ax, ay, az) = (tjx - tix, tjy - tiy, tjz - tiz);
        let an = nx * ax + ny * ay + nz * az;
        let mx = b.kr * ax + dkp * an * nx;
        let my = b.kr * ay + dkp * an * ny;
        let mz = b.kr * az + dkp * an * nz;
        // ℓ (t × n)
        let cx = b.l * (ty * nz - tz * ny);
        let cy = b.l * (tz * nx - tx * nz);
        let cz = b.l * (tx * ny - ty * nx);
        fi[q] = -tx;
        fi[6 + q] = -ty;
        fi[12 + q] = -tz;
        fj[q] = tx;
        fj[6 + q] = ty;
        fj[12 + q] = tz;
        fi[18 + q] = cx - mx;
        fi[24 + q] = cy - my;
        fi[30 + q] = cz - mz;
        fj[18 + q] = cx + mx;
        fj[24 + q] = cy + my;
        fj[30 + q] = cz + mz;
    }
    (fi, fj)
}
