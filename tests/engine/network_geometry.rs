//! Cementation on analytic packs: lattices with known coordination, a ring of identical
//! bonded pairs with hand-computed volume and stiffness, and Monte Carlo checks of the exact
//! saturation.

use cempack::bond::BondGeometry;
use cempack::bond::fit::{self, FitModel};
use cempack::material::Materials;
use cempack::network::{Morphology, NetworkBuilder};
use cempack::pack::lattice::{Lattice, lattice_pack};
use cempack::pack::{self, NeighborList, Pack, PackMeta};
use rand::{RngExt, SeedableRng};
use std::f64::consts::PI;

const M: Materials = Materials::HYDRATE;

fn builder(p: &Pack) -> NetworkBuilder {
    NetworkBuilder::new(p, &NeighborList::build(p, 0.4).unwrap()).unwrap()
}

#[test]
fn lattices_bond_their_nearest_neighbours_only() {
    for lat in [Lattice::Sc, Lattice::Bcc, Lattice::Fcc] {
        // Nearest neighbours at gap 0.05 R; h0 = 0.03 d = 0.06 R bonds them, the second
        // shell (gap ≥ 0.31 R) is out of range.
        let p = lattice_pack(lat, 4, 2.05, [0.2; 3]).unwrap();
        let mut nb = builder(&p);
        let (net, st) = nb
            .build(
                Morphology::Bridging {
                    alpha: 0.2,
                    h0_d: 0.03,
                },
                &M,
                &FitModel,
                1.0,
            )
            .unwrap();
        let zc = lat.coordination() as f64;
        assert_eq!(st.n_bonds, p.n() * lat.coordination() / 2, "{lat:?}");
        assert!((net.z() - zc).abs() < 1e-12 && st.x1 == 0.0 && (st.z_star - zc).abs() < 1e-12);
        assert_eq!(st.n_contact_bonds, 0);
        // Every bond identical: zero spread, ⟨k r²⟩ = r² ⟨k⟩ exactly.
        assert!(st.kn.std <= 1e-12 * st.kn.mean);
        assert!((st.kn_r2_ratio - 2.05f64.powi(2) / 4.0).abs() < 1e-12);
        // h0 below the gap: no bond at all, every grain pruned.
        let (_, st0) = nb
            .build(
                Morphology::Bridging {
                    alpha: 0.2,
                    h0_d: 0.02,
                },
                &M,
                &FitModel,
                1.0,
            )
            .unwrap();
        assert_eq!((st0.n_bonds, st0.x1), (0, 1.0), "{lat:?}");
        // Coating Δ = 0.03 R: 2Δ = 0.06 R > gap 0.05 R bonds the first shell, with eq. (14).
        let (net, st) = nb
            .build(Morphology::Coating { delta: 0.03 }, &M, &FitModel, 1.0)
            .unwrap();
        assert_eq!(st.n_bonds, p.n() * lat.coordination() / 2);
        let a14 = cempack::bond::coating_radius(0.03, 0.05);
        assert!(net.bonds.iter().all(|b| (b.a - a14).abs() < 1e-12));
    }
}

/// `n` grains on a line along x with spacing `s` (periodic ring); cell side n·s.
fn ring(n: usize, s: f64) -> Pack {
    let mut p = Pack {
        cell: n as f64 * s,
        positions: (0..n).map(|k| [k as f64 * s + 0.5, 1.0, 1.0]).collect(),
        contacts: Vec::new(),
        meta: PackMeta {
            protocol: "ring".into(),
            pressure_pa: 0.0,
            radius_m: 5e-5,
            grain: cempack::material::Grain::GLASS,
            friction_assembly: 0.0,
            friction_final: 0.0,
            seed: 0,
            generator: "test".into(),
            source: "test".into(),
        },
    };
    p.contacts = pack::hertz_contacts(&p).unwrap();
    p
}

/// Cement volume of a cylinder of radius a between two unit spheres at distance r, by
/// midpoint quadrature of 2πρ · (length of the axial segment outside both spheres).
fn bridge_volume_quadrature(a: f64, r: f64) -> f64 {
    let k = 200_000;
    (0..k)
        .map(|q| {
            let rho = (q as f64 + 0.5) * a / k as f64;
            let len = (r - 2.0 * (1.0 - rho * rho).sqrt()).max(0.0);
            2.0 * PI * rho * len * a / k as f64
        })
        .sum()
}

/// Same around a Hertz contact of radius b: gap between the deformed surfaces for ρ > b,
/// rigid gap plus twice Johnson's surface displacement (eq. 3.42) with approach h = 2b².
fn contact_volume_quadrature(a: f64, r: f64, b: f64) -> f64 {
    let k = 200_000;
    let h = 2.0 * b * b;
    (0..k)
        .map(|q| {
            let rho = b + (q as f64 + 0.5) * (a - b) / k as f64;
            let x = rho / b;
            let u = h / (2.0 * PI) * ((2.0 - x * x) * (1.0 / x).asin() + (x * x - 1.0).sqrt());
            let len = r - 2.0 * (1.0 - rho * rho).sqrt() + 2.0 * u;
            2.0 * PI * rho * len * (a - b) / k as f64
        })
        .sum()
}

#[test]
fn ring_of_gap_bonds_has_the_hand_computed_volume_and_stiffness() {
    // 6 grains, gap h_m = 0.1 R, α = 0.3, h0 = 0.06 d = 0.12 R: 6 identical gap bonds.
    let p = ring(6, 2.1);
    let (net, st) = builder(&p)
        .build(
            Morphology::Bridging {
                alpha: 0.3,
                h0_d: 0.06,
            },
            &M,
            &FitModel,
            1.0,
        )
        .unwrap();
    assert_eq!((st.n_bonds, st.n_gap_bonds, st.x1), (6, 6, 0.0));
    let v = bridge_volume_quadrature(0.3, 2.1);
    let pore = p.cell.powi(3) - 6.0 * 4.0 * PI / 3.0;
    // Quadrature error ~1e-10 relative at 2e5 points.
    assert!(
        (st.saturation - 6.0 * v / pore).abs() < 1e-8 * st.saturation,
        "{}",
        st.saturation
    );
    // k_n = Ẽ_g a / g₁ⁿ(β_n, γ), γ = h_m R/a² = 0.1/0.09 (eqs. 7, A.1–A.3).
    let b = net.bonds[0];
    let gamma = 0.1 / 0.09;
    let kn = 0.3 / fit::g1_normal(M.beta_n(0.3), gamma);
    let kt = M.e_star_over_e_tilde() * 0.3 / fit::g1_tangential(M.beta_t(0.3), gamma);
    assert!((b.kn - kn).abs() < 1e-9 * kn && (b.kt - kt).abs() < 1e-9 * kt);
    assert!(
        (b.kr - 0.09 * kn).abs() < 1e-9 * kn,
        "k_r = c0 a² k_n (eq. 13)"
    );
    match b.geometry {
        BondGeometry::Gap { h_m } => assert!((h_m - 0.1).abs() < 1e-12),
        g => panic!("{g:?}"),
    }
    assert_eq!(b.f_n, 0.0);
    assert!((b.branch[0].abs() - 2.1).abs() < 1e-12);
}

#[test]
fn ring_of_precompressed_contacts_uses_the_hertz_radius() {
    // Overlap h = 1e-3 R: b = √(h/2) = 0.02236 R, F_N = (√2/3) h^{3/2}.
    let p = ring(6, 2.0 - 1e-3);
    let (net, st) = builder(&p)
        .build(
            Morphology::Bridging {
                alpha: 0.1,
                h0_d: 0.0,
            },
            &M,
            &FitModel,
            0.0,
        )
        .unwrap();
    assert_eq!((st.n_bonds, st.n_contact_bonds), (6, 6));
    let b_h = (0.5e-3f64).sqrt();
    let bond = net.bonds[0];
    match bond.geometry {
        // b from the force: (3F/4)^{1/3} equals √(h/2) to round-off.
        BondGeometry::Contact { b } => assert!((b - b_h).abs() < 1e-12),
        g => panic!("{g:?}"),
    }
    let kn = 0.1 / fit::g2_normal(M.beta_n(0.1), b_h / 0.1);
    assert!((bond.kn - kn).abs() < 1e-9 * kn);
    assert_eq!((bond.kr, bond.kp), (0.0, 0.0), "c0 = 0");
    assert!((bond.f_n - 2f64.sqrt() / 3.0 * 1e-3f64.powf(1.5)).abs() < 1e-15);
    // Cement between the Hertz-deformed surfaces for b < ρ < a.
    let v = contact_volume_quadrature(0.1, 2.0 - 1e-3, b_h);
    assert!(
        v < bridge_volume_quadrature(0.1, 2.0) && v > bridge_volume_quadrature(0.1, 2.0 - 1e-3)
    );
    let pore = p.cell.powi(3) - 6.0 * 4.0 * PI / 3.0;
    assert!((st.saturation - 6.0 * v / pore).abs() < 1e-6 * st.saturation);
    // α below b: rigid punch of radius b (δ = 1), k_n = b / g₂ⁿ(β(b), 1).
    let (net, st) = builder(&p)
        .build(
            Morphology::Bridging {
                alpha: 0.01,
                h0_d: 0.0,
            },
            &M,
            &FitModel,
            1.0,
        )
        .unwrap();
    assert_eq!(st.n_b_exceeds_a, 6);
    let kn = b_h / fit::g2_normal(M.beta_n(b_h), 1.0);
    assert!((net.bonds[0].a - b_h).abs() < 1e-12 && (net.bonds[0].kn - kn).abs() < 1e-9 * kn);
    // And its cement cylinder lies inside the contact disk: no volume.
    assert_eq!(st.saturation, 0.0);
}

/// Monte Carlo cement volume fraction of the cell: `is_cement` at uniform points.
fn monte_carlo(p: &Pack, points: usize, is_cement: impl Fn(&[f64; 3]) -> bool) -> (f64, f64) {
    let mut rng = rand_chacha::ChaCha8Rng::seed_from_u64(7);
    let hits = (0..points)
        .filter(|_| {
            let x: [f64; 3] = std::array::from_fn(|_| rng.random::<f64>() * p.cell);
            is_cement(&x)
        })
        .count() as f64;
    let f = hits / points as f64;
    (f, (f * (1.0 - f) / points as f64).sqrt())
}

fn min_image(p: &Pack, x: &[f64; 3], c: &[f64; 3]) -> [f64; 3] {
    std::array::from_fn(|k| {
        let d = x[k] - c[k];
        d - p.cell * (d / p.cell).round()
    })
}

#[test]
fn exact_coating_saturation_agrees_with_monte_carlo() {
    // FCC overlapping by 1e-3 R (contacts) with second shell far: Δ = 0.05 R bonds contacts.
    let p = lattice_pack(Lattice::Fcc, 2, 2.0 - 1e-3, [0.0; 3]).unwrap();
    let delta = 0.05;
    let (_, st) = NetworkBuilder::new(&p, &NeighborList::build(&p, 0.2).unwrap())
        .unwrap()
        .build(Morphology::Coating { delta }, &M, &FitModel, 1.0)
        .unwrap();
    let (f, sd) = monte_carlo(&p, 400_000, |x| {
        let d2: Vec<f64> = p
            .positions
            .iter()
            .map(|c| min_image(&p, x, c).iter().map(|v| v * v).sum())
            .collect();
        d2.iter().all(|&d| d >= 1.0) && d2.iter().any(|&d| d < (1.0 + delta).powi(2))
    });
    let pore_frac = 1.0 - p.solid_fraction();
    let (mc, mc_sd) = (f / pore_frac, sd / pore_frac);
    assert!(
        (st.saturation - mc).abs() < 4.0 * mc_sd,
        "exact {} vs MC {mc} ± {mc_sd}",
        st.saturation
    );
}
