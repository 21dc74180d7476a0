//! The 6×6 tensor's isotropic reading (section 3.4) and axis permutations, by hand, and
//! the tensor of a simple cubic lattice from a real solve (C11 = k_n/s, C44 = k_t/(2s)).

use cempack_engine::bond::BondGeometry;
use cempack_engine::network::{Bond, BondNetwork};
use cempack_engine::solver::parts::{isotropic, permute};
use cempack_engine::solver::{SolveOptions, Voigt, solve};

fn iso(k: f64, g: f64) -> Voigt {
    let mut c = [[0.0; 6]; 6];
    for i in 0..3 {
        for j in 0..3 {
            c[i][j] = k - 2.0 * g / 3.0 + if i == j { 2.0 * g } else { 0.0 };
        }
        c[i + 3][i + 3] = g;
    }
    c
}

fn close(a: f64, b: f64, tol: f64) -> bool {
    (a - b).abs() <= tol
}

#[test]
fn isotropic_tensor_reads_back_its_moduli() {
    let r = isotropic(&iso(2.0, 0.7));
    assert!(close(r.bulk, 2.0, 1e-14) && close(r.shear, 0.7, 1e-14));
    assert!(r.anisotropy < 1e-14);
    assert!(close(r.poisson, (6.0 - 1.4) / (2.0 * 6.7), 1e-14));
    assert!(close(r.g_over_k, 0.35, 1e-14));
    // ν = −1 limit (K → 0 with G > 0) and ν → 0.5 (G → 0).
    let r = isotropic(&iso(0.0, 1.0));
    assert!(close(r.poisson, -1.0, 1e-14) && r.g_over_k == 0.0);
    let r = isotropic(&iso(1.0, 0.0));
    assert!(close(r.poisson, 0.5, 1e-14) && r.g_over_k == 0.0);
}

#[test]
fn projection_weights_each_entry_as_section_3_4_says() {
    // K = (C11+C22+C33 + 2(C12+C13+C23))/9, G = ((C11+C22+C33) − (C12+C13+C23) + 3(C44+C55+C66))/15,
    // on a general (not isotropic, not symmetric in its shear block) tensor.
    let mut c = [[0.0; 6]; 6];
    let v = [3.1, 2.9, 3.3, 1.1, 0.9, 1.3, 0.8, 0.85, 0.95];
    (c[0][0], c[1][1], c[2][2]) = (v[0], v[1], v[2]);
    (c[0][1], c[0][2], c[1][2]) = (v[3], v[4], v[5]);
    (c[1][0], c[2][0], c[2][1]) = (7.0, 7.0, 7.0); // lower triangle: not read
    (c[3][3], c[4][4], c[5][5]) = (v[6], v[7], v[8]);
    c[3][4] = 0.2;
    let r = isotropic(&c);
    let (d, o, s) = (v[0] + v[1] + v[2], v[3] + v[4] + v[5], v[6] + v[7] + v[8]);
    let (k, g) = ((d + 2.0 * o) / 9.0, (d - o + 3.0 * s) / 15.0);
    assert!(close(r.bulk, k, 1e-14) && close(r.shear, g, 1e-14), "{r:?}");
    assert!(close(
        r.poisson,
        (3.0 * k - 2.0 * g) / (2.0 * (3.0 * k + g)),
        1e-14
    ));
    assert!(close(r.g_over_k, g / k, 1e-14));
    // Anisotropy in the Kelvin norm: shear rows and columns weighted by √2.
    let w = |i: usize| if i < 3 { 1.0 } else { 2f64.sqrt() };
    let norm = |m: &Voigt| {
        let mut t = 0.0;
        for i in 0..6 {
            for j in 0..6 {
                t += (m[i][j] * w(i) * w(j)).powi(2);
            }
        }
        t.sqrt()
    };
    let e = iso(k, g);
    let mut diff = c;
    for i in 0..6 {
        for j in 0..6 {
            diff[i][j] -= e[i][j];
        }
    }
    assert!(
        close(r.anisotropy, norm(&diff) / norm(&c), 1e-14),
        "{}",
        r.anisotropy
    );
}

#[test]
fn a_cubic_tensor_has_the_zener_anisotropy() {
    // Cubic: C11, C12, C44; K = (C11 + 2C12)/3, G = (3(C11 − C12) + 9C44)/15, isotropic
    // exactly when 2C44 = C11 − C12 (Zener ratio 1).
    let (c11, c12, c44) = (3.0, 1.0, 0.4);
    let mut c = [[0.0; 6]; 6];
    for i in 0..3 {
        for j in 0..3 {
            c[i][j] = if i == j { c11 } else { c12 };
        }
        c[i + 3][i + 3] = c44;
    }
    let r = isotropic(&c);
    let g = (3.0 * (c11 - c12) + 9.0 * c44) / 15.0;
    assert!(close(r.bulk, (c11 + 2.0 * c12) / 3.0, 1e-14) && close(r.shear, g, 1e-14));
    let mut ci = c;
    for i in 3..6 {
        ci[i][i] = (c11 - c12) / 2.0;
    }
    assert!(isotropic(&ci).anisotropy < 1e-14);
    assert!(r.anisotropy > 0.1, "{}", r.anisotropy);
    // Zero tensor: zeros, not NaN.
    let z = isotropic(&[[0.0; 6]; 6]);
    assert_eq!(
        (z.bulk, z.shear, z.anisotropy, z.poisson, z.g_over_k),
        (0.0, 0.0, 0.0, 0.0, 0.0)
    );
}

/// The tensor of an orthotropic medium with distinct entries, C_mn = 10m + n + 1 symmetrised.
fn distinct() -> Voigt {
    let mut c = [[0.0; 6]; 6];
    for (m, row) in c.iter_mut().enumerate() {
        for (n, v) in row.iter_mut().enumerate() {
            *v = (10 * m.min(n) + m.max(n) + 1) as f64;
        }
    }
    c
}

#[test]
fn permuting_axes_relabels_voigt_indices() {
    let c = distinct();
    assert_eq!(permute(&c, [0, 1, 2]), c);
    // x' = y, y' = x, z' = z: 1 ↔ 2, 4 (yz) ↔ 5 (xz), 6 (xy) stays.
    let p = permute(&c, [1, 0, 2]);
    let map = [1, 0, 2, 4, 3, 5];
    for m in 0..6 {
        for n in 0..6 {
            assert_eq!(p[m][n], c[map[m]][map[n]], "({m}, {n})");
        }
    }
    // The cyclic permutation x' = y, y' = z, z' = x: xx→yy, yy→zz, zz→xx, yz→zx, xz→yx, xy→yz.
    let p = permute(&c, [1, 2, 0]);
    let map = [1, 2, 0, 4, 5, 3];
    for m in 0..6 {
        for n in 0..6 {
            assert_eq!(p[m][n], c[map[m]][map[n]], "({m}, {n})");
        }
    }
    // Three cyclic permutations are the identity; a transposition twice too.
    let q = permute(&permute(&permute(&c, [1, 2, 0]), [1, 2, 0]), [1, 2, 0]);
    assert_eq!(q, c);
    assert_eq!(permute(&permute(&c, [2, 1, 0]), [2, 1, 0]), c);
}

fn sc_lattice(m: usize, s: f64, kn: f64, kt: f64) -> BondNetwork {
    let id = |x: usize, y: usize, z: usize| ((x % m) + m * ((y % m) + m * (z % m))) as u32;
    let mut bonds = Vec::new();
    for x in 0..m {
        for y in 0..m {
            for z in 0..m {
                for (d, j) in [
                    ([s, 0.0, 0.0], id(x + 1, y, z)),
                    ([0.0, s, 0.0], id(x, y + 1, z)),
                    ([0.0, 0.0, s], id(x, y, z + 1)),
                ] {
                    let i = id(x, y, z);
                    bonds.push(Bond {
                        i: i.min(j),
                        j: i.max(j),
                        branch: if i < j { d } else { d.map(|v| -v) },
                        geometry: BondGeometry::Gap { h_m: 0.0 },
                        a: 0.1,
                        kn,
                        kt,
                        kr: 0.01,
                        kp: 0.01,
                        f_n: 0.0,
                        f_t: [0.0; 3],
                        extrapolated: false,
                    });
                }
            }
        }
    }
    BondNetwork {
        n_grains: m * m * m,
        cell: m as f64 * s,
        kept: vec![true; m * m * m],
        bonds,
    }
}

#[test]
fn simple_cubic_lattice_tensor_is_symmetric_and_analytic() {
    let (s, kn, kt) = (2.0, 0.3, 0.12);
    let sol = solve(
        &sc_lattice(3, s, kn, kt),
        &SolveOptions::default(),
        None,
        None,
    )
    .unwrap();
    let c = sol.tensor;
    for i in 0..6 {
        for j in 0..6 {
            assert_eq!(c[i][j], c[j][i], "C is symmetrised exactly");
        }
    }
    for i in 0..3 {
        assert!(close(c[i][i], kn / s, 1e-9), "C11 {}", c[i][i]);
        assert!(
            close(c[i + 3][i + 3], kt / (2.0 * s), 1e-9),
            "C44 {}",
            c[i + 3][i + 3]
        );
    }
    let want = isotropic(&c);
    assert_eq!(sol.iso, want);
    assert!(close(want.bulk, kn / (3.0 * s), 1e-9));
}
