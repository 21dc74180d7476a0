//! The 6×6 elastic tensor and its isotropic reading (paper section 3.4).
//!
//! Voigt order xx, yy, zz, yz, xz, xy, engineering shear strains: σ_m = Σ C_mn ε_n.
//!
//! **Isotropic projection** (the orthogonal projection of the 4th-order tensor on the
//! isotropic tensors, identical to the Voigt average over orientations):
//! K = (C11+C22+C33 + 2(C12+C13+C23))/9,
//! G = ((C11+C22+C33) − (C12+C13+C23) + 3(C44+C55+C66))/15.
//!
//! **Anisotropy**: ‖C − C_iso‖/‖C‖ in the Kelvin (Mandel) norm, i.e. the tensor's own
//! Frobenius norm (shear rows/columns weighted by √2); 0 for an isotropic tensor.

use serde::Serialize;

/// A 6×6 elastic tensor in Voigt notation (unit: whatever the caller uses, Ẽ_g inside).
pub type Voigt = [[f64; 6]; 6];

/// Isotropic reading of an elastic tensor.
#[derive(Clone, Copy, Debug, PartialEq, Serialize)]
pub struct Isotropic {
    /// Bulk modulus K of the isotropic projection (same unit as C).
    pub bulk: f64,
    /// Shear modulus G of the isotropic projection.
    pub shear: f64,
    /// Relative distance to the isotropic projection, Kelvin norm, dimensionless.
    pub anisotropy: f64,
    /// Poisson ratio ν* = (3K − 2G)/(2(3K + G)) (= (K − 2G/3)/(2K + 2G/3), section 3.4);
    /// 0 when K = G = 0.
    pub poisson: f64,
    /// G/K, dimensionless; 0 when K = 0.
    pub g_over_k: f64,
}

/// Isotropic tensor with bulk modulus `k` and shear modulus `g`.
pub fn isotropic_tensor(k: f64, g: f64) -> Voigt {
    let mut c = [[0.0; 6]; 6];
    let lam = k - 2.0 * g / 3.0;
    for (i, row) in c.iter_mut().enumerate().take(3) {
        for (j, v) in row.iter_mut().enumerate().take(3) {
            *v = lam + if i == j { 2.0 * g } else { 0.0 };
        }
    }
    for (i, row) in c.iter_mut().enumerate().skip(3) {
        row[i] = g;
    }
    c
}

fn kelvin_norm(c: &Voigt) -> f64 {
    let w = |i: usize| if i < 3 { 1.0 } else { 2f64.sqrt() };
    let mut s = 0.0;
    for (i, row) in c.iter().enumerate() {
        for (j, v) in row.iter().enumerate() {
            let x = v * w(i) * w(j);
            s += x * x;
        }
    }
    s.sqrt()
}

/// Symmetrise C ((C + Cᵀ)/2): the assembled tensor is symmetric up to round-off.
pub fn symmetrise(c: &Voigt) -> Voigt {
    let mut s = *c;
    for i in 0..6 {
        for j in 0..6 {
            s[i][j] = 0.5 * (c[i][j] + c[j][i]);
        }
    }
    s
}

/// Isotropic projection, anisotropy, ν* and G/K of `c`.
pub fn isotropic(c: &Voigt) -> Isotropic {
    let d = c[0][0] + c[1][1] + c[2][2];
    let o = c[0][1] + c[0][2] + c[1][2];
    let s = c[3][3] + c[4][4] + c[5][5];
    let bulk = (d + 2.0 * o) / 9.0;
    let shear = (d - o + 3.0 * s) / 15.0;
    let iso = isotropic_tensor(bulk, shear);
    let mut diff = *c;
    for i in 0..6 {
        for j in 0..6 {
            diff[i][j] -= iso[i][j];
        }
    }
    let norm = kelvin_norm(c);
    let anisotropy = if norm > 0.0 {
        kelvin_norm(&diff) / norm
    } else {
        0.0
    };
    let denom = 2.0 * (3.0 * bulk + shear);
    Isotropic {
        bulk,
        shear,
        anisotropy,
        poisson: if denom > 0.0 {
            (3.0 * bulk - 2.0 * shear) / denom
        } else {
            0.0
        },
        g_over_k: if bulk > 0.0 { shear / bulk } else { 0.0 },
    }
}

/// C with its axes permuted: x'_a = x_{perm\[a\]}. Used by the permutation invariance tests.
pub fn permute(c: &Voigt, perm: [usize; 3]) -> Voigt {
    let pair = |m: usize| -> (usize, usize) {
        match m {
            0 => (0, 0),
            1 => (1, 1),
            2 => (2, 2),
            3 => (1, 2),
            4 => (0, 2),
            _ => (0, 1),
        }
    };
    let index = |a: usize, b: usize| -> usize {
        match (a.min(b), a.max(b)) {
            (x, y) if x == y => x,
            (1, 2) => 3,
            (0, 2) => 4,
            _ => 5,
        }
    };
    let mut out = [[0.0; 6]; 6];
    for (m, row) in out.iter_mut().enumerate() {
        let (a, b) = pair(m);
        let mm = index(perm[a], perm[b]);
        for (n, v) in row.iter_mut().enumerate() {
            let (c2, d) = pair(n);
            *v = c[mm][index(perm[c2], perm[d])];
        }
    }
    out
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn projection_of_an_isotropic_tensor_is_itself() {
        let c = isotropic_tensor(2.0, 0.7);
        let iso = isotropic(&c);
        assert!((iso.bulk - 2.0).abs() < 1e-14 && (iso.shear - 0.7).abs() < 1e-14);
        assert!(iso.anisotropy < 1e-14);
        // ν = (3K − 2G)/(2(3K + G)) for K = 2, G = 0.7: 4.6/13.4.
        assert!((iso.poisson - 4.6 / 13.4).abs() < 1e-14);
    }

    #[test]
    fn cubic_tensor_is_anisotropic_and_zero_is_not_nan() {
        let mut c = isotropic_tensor(1.0, 0.5);
        for (i, row) in c.iter_mut().enumerate().skip(3) {
            row[i] = 0.1;
        }
        let iso = isotropic(&c);
        assert!(iso.anisotropy > 0.1, "{}", iso.anisotropy);
        let z = isotropic(&[[0.0; 6]; 6]);
        assert_eq!(
            (z.bulk, z.shear, z.poisson, z.anisotropy),
            (0.0, 0.0, 0.0, 0.0)
        );
    }
}
