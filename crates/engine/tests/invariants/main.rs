//! Invariants that physics demands of the moduli, checked by proptest over random small
//! packs and parameters (seeded: see `support::config`). Each test is named by its
//! invariant.

#![allow(clippy::needless_range_loop)] // tensor indices read better as C[i][j]

mod support;

use cempack_engine::bond::fit::FitModel;
use cempack_engine::bond::{BondModel, BondModelKind};
use cempack_engine::estimates::voigt_network;
use cempack_engine::material::Materials;
use cempack_engine::network::Morphology;
use proptest::prelude::*;
use support::*;

const M: Materials = Materials::HYDRATE;

fn bridging(alpha: f64, h0_d: f64) -> Morphology {
    Morphology::Bridging { alpha, h0_d }
}

/// The scale the solver's error is relative to: the tensor's largest entry, or the affine
/// (Voigt) bulk modulus when the network is a mechanism and the tensor nearly vanishes.
fn yardstick(net: &cempack_engine::network::BondNetwork, c: &[[f64; 6]; 6]) -> f64 {
    let phi = net.n_grains as f64 * 4.0 / 3.0 * std::f64::consts::PI / net.volume();
    max_abs(c)
        .max(voigt_network(net, phi).bulk)
        .max(f64::MIN_POSITIVE)
}

/// Bridging parameters: α in the paper's range, h0 up to 0.06 d, c0 ∈ [0, 2].
fn params() -> impl Strategy<Value = (f64, f64, f64)> {
    (
        0.06f64..0.6,
        0.0f64..0.06,
        prop_oneof![Just(0.0), 0.0f64..2.0],
    )
}

proptest! {
    #![proptest_config(config(12))]

    #[test]
    fn a_cube_symmetry_of_the_pack_maps_its_tensor_the_same_way(
        spec in pack_spec(), (alpha, h0, c0) in params(), k in 0usize..48,
    ) {
        let pack = spec.pack();
        let q = cube_symmetry(k);
        let (net, _) = network(&pack, bridging(alpha, h0), &M, &FitModel, c0);
        let (net_q, _) = network(&mapped(&pack, &q), bridging(alpha, h0), &M, &FitModel, c0);
        prop_assert_eq!(net.bonds.len(), net_q.bonds.len());
        let c = solved(&net).tensor;
        let c_q = solved(&net_q).tensor;
        let want = transform(&c, &q);
        let scale = yardstick(&net, &c);
        prop_assert!(max_diff(&c_q, &want) <= 1e-7 * scale,
            "symmetry {k}: |C(Qp) − Q·C(p)| = {:e} of {scale:e}", max_diff(&c_q, &want));
    }

    #[test]
    fn a_periodic_translation_of_the_pack_leaves_its_tensor_unchanged(
        spec in pack_spec(), (alpha, h0, c0) in params(),
        shift in prop::array::uniform3(0.0f64..1.0),
    ) {
        let pack = spec.pack();
        let mut moved = pack.clone();
        let l = moved.cell;
        for x in &mut moved.positions {
            for (c, s) in x.iter_mut().zip(shift) {
                *c = (*c + s * l).rem_euclid(l);
                if *c >= l {
                    *c = 0.0;
                }
            }
        }
        let (net, _) = network(&pack, bridging(alpha, h0), &M, &FitModel, c0);
        let (net_t, _) = network(&moved, bridging(alpha, h0), &M, &FitModel, c0);
        let (c, c_t) = (solved(&net).tensor, solved(&net_t).tensor);
        let scale = yardstick(&net, &c);
        prop_assert!(max_diff(&c, &c_t) <= 1e-7 * scale, "{:e} of {scale:e}", max_diff(&c, &c_t));
    }

    #[test]
    fn adding_bonds_by_raising_h0_never_lowers_the_tensor_k_or_g(
        spec in pack_spec(), (alpha, h0, c0) in params(), dh in 0.001f64..0.05,
    ) {
        let pack = spec.pack();
        let (a, _) = network(&pack, bridging(alpha, h0), &M, &FitModel, c0);
        let (b, _) = network(&pack, bridging(alpha, h0 + dh), &M, &FitModel, c0);
        // The premise: every bond of the shorter range is in the longer one, unchanged.
        for x in &a.bonds {
            prop_assert!(b.bonds.iter().any(|y| y == x), "bond {x:?} changed or vanished");
        }
        let (ca, cb) = (solved(&a), solved(&b));
        let tol = 1e-7 * yardstick(&b, &cb.tensor);
        prop_assert!(cb.iso.bulk >= ca.iso.bulk - tol, "K {} → {}", ca.iso.bulk, cb.iso.bulk);
        prop_assert!(cb.iso.shear >= ca.iso.shear - tol, "G {} → {}", ca.iso.shear, cb.iso.shear);
        // Stronger: C_b − C_a is positive semi-definite (the energy of every strain grows).
        let mut d = cb.tensor;
        for i in 0..6 { for j in 0..6 { d[i][j] -= ca.tensor[i][j]; } }
        let lmin = mandel_eigenvalues(&d)[0];
        prop_assert!(lmin >= -tol, "λ_min(C_b − C_a) = {lmin:e}, tolerance {tol:e}");
    }

    #[test]
    fn raising_c0_never_lowers_k_or_g(
        spec in pack_spec(), (alpha, h0, c0) in params(), dc in 0.01f64..2.0,
    ) {
        let pack = spec.pack();
        let (mut net, _) = network(&pack, bridging(alpha, h0), &M, &FitModel, c0);
        let a = solved(&net);
        net.set_c0(c0 + dc);
        let b = solved(&net);
        let tol = 1e-7 * yardstick(&net, &b.tensor);
        prop_assert!(b.iso.bulk >= a.iso.bulk - tol, "K {} → {}", a.iso.bulk, b.iso.bulk);
        prop_assert!(b.iso.shear >= a.iso.shear - tol, "G {} → {}", a.iso.shear, b.iso.shear);
    }

    #[test]
    fn voigt_estimate_is_never_below_k_or_g(
        spec in pack_spec(), (alpha, h0, c0) in params(),
        model in prop_oneof![Just(BondModelKind::Fit), Just(BondModelKind::Table)],
    ) {
        let pack = spec.pack();
        let m = model.build();
        let (net, st) = network(&pack, bridging(alpha, h0), &M, m.as_ref(), c0);
        let s = solved(&net);
        let v = voigt_network(&net, st.phi);
        prop_assert!(s.iso.bulk <= v.bulk * (1.0 + 1e-7), "K {} > K^V {}", s.iso.bulk, v.bulk);
        prop_assert!(s.iso.shear <= v.shear * (1.0 + 1e-7), "G {} > G^V {}", s.iso.shear, v.shear);
    }

    #[test]
    fn the_tensor_is_symmetric_psd_and_zero_modes_are_reported(
        spec in pack_spec(), (alpha, h0, c0) in params(),
    ) {
        let pack = spec.pack();
        let (net, _) = network(&pack, bridging(alpha, h0), &M, &FitModel, c0);
        let s = solved(&net);
        let c = s.tensor;
        for i in 0..6 { for j in 0..6 { prop_assert_eq!(c[i][j], c[j][i]); } }
        let e = mandel_eigenvalues(&c);
        // To solver tolerance: PCG's error on the fluctuations grows as the network nears a
        // mechanism, and the tensor's with it (1e-10 residual gives up to ~1e-8 of the scale).
        let scale = yardstick(&net, &c);
        prop_assert!(e[0] >= -1e-6 * scale, "negative eigenvalue {:e} of {scale:e}", e[0]);
        // A zero eigenvalue is a mechanism of the whole network: the report must say why
        // (no bonds, no percolation in some direction, or floppy grains).
        let zero = e[0] <= 1e-6 * scale;
        let said = s.report.note.is_some() || s.report.floppy_modes > 0;
        prop_assert!(!zero || said, "eigenvalues {e:?} with nothing in the report {:?}", s.report);
    }
}

/// The moduli in Pa through the engine's one API, for a pack saved to a file.
fn engine_moduli(
    pack: &cempack_engine::pack::Pack,
    m: Materials,
    alpha: f64,
    h0: f64,
) -> (f64, f64, [[f64; 6]; 6]) {
    use cempack_engine::scenario::{Fidelity, PackSource, Scenario, evaluate};
    let dir = tempfile::tempdir().unwrap();
    let path = dir.path().join("p.cpk");
    // The pack says which grain it was made with, and the engine refuses any other: the
    // scaled grain is the pack's too.
    let mut pack = pack.clone();
    pack.meta.grain = m.grain;
    cempack_engine::pack::save(&pack, &path).unwrap();
    let sc = Scenario {
        source: PackSource::File(path),
        morphology: bridging(alpha, h0),
        materials: m,
        tol: 1e-10,
        ..Scenario::default()
    };
    let r = evaluate(&sc, Fidelity::OneSample { tol: 1e-10 }, None).unwrap();
    let v = r.values;
    (
        v.bulk_pa.unwrap(),
        v.shear_pa.unwrap(),
        v.elastic_tensor_pa.unwrap(),
    )
}

proptest! {
    #![proptest_config(config(8))]

    #[test]
    fn scaling_every_modulus_by_lambda_scales_k_g_and_the_tensor(
        spec in pack_spec().prop_filter("a valid pack under load", |s| {
            let p = s.pack();
            cempack_engine::pack::validate(&p).is_ok() && p.pressure() > 0.0
        }),
        alpha in 0.06f64..0.6, h0 in 0.0f64..0.05, lambda in prop_oneof![0.001f64..0.1, 2.0f64..50.0],
    ) {
        let pack = spec.pack();
        let mut m = M;
        let (k, g, c) = engine_moduli(&pack, m, alpha, h0);
        m.grain.young_pa *= lambda;
        m.cement.shear_pa *= lambda;
        let (k2, g2, c2) = engine_moduli(&pack, m, alpha, h0);
        prop_assert!((k2 - lambda * k).abs() <= 1e-9 * lambda * k, "K {k} → {k2}, λ {lambda}");
        prop_assert!((g2 - lambda * g).abs() <= 1e-9 * lambda * g, "G {g} → {g2}");
        let scale = max_abs(&c);
        for i in 0..6 { for j in 0..6 {
            prop_assert!((c2[i][j] - lambda * c[i][j]).abs() <= 1e-9 * lambda * scale);
        } }
    }

    #[test]
    fn raising_the_cement_shear_modulus_never_lowers_k_or_g(
        spec in pack_spec(), (alpha, h0, c0) in params(), factor in 1.01f64..4.0,
        model in prop_oneof![Just(BondModelKind::Fit), Just(BondModelKind::Table)],
    ) {
        let pack = spec.pack();
        let m1 = M;
        let mut m2 = M;
        m2.cement.shear_pa *= factor;
        let bm = model.build();
        let (a, _) = network(&pack, bridging(alpha, h0), &m1, bm.as_ref(), c0);
        let (b, _) = network(&pack, bridging(alpha, h0), &m2, bm.as_ref(), c0);
        let (sa, sb) = (solved(&a), solved(&b));
        let tol = 1e-7 * yardstick(&b, &sb.tensor);
        prop_assert!(sb.iso.bulk >= sa.iso.bulk - tol, "{model:?}: K {} → {}", sa.iso.bulk, sb.iso.bulk);
        prop_assert!(sb.iso.shear >= sa.iso.shear - tol, "{model:?}: G {} → {}", sa.iso.shear, sb.iso.shear);
    }
}

/// k_n, k_t of one bond (internal units).
fn k(model: &dyn BondModel, a: f64, g: cempack_engine::bond::BondGeometry) -> (f64, f64) {
    let s = cempack_engine::bond::bond_stiffness(model, &M, a, g, 1.0);
    (s.kn, s.kt)
}

proptest! {
    #![proptest_config(config(64))]

    #[test]
    fn bond_stiffness_is_continuous_from_gap_to_contact(
        alpha in 0.06f64..0.6, eps in 1e-9f64..1e-7,
        model in prop_oneof![Just(BondModelKind::Slab), Just(BondModelKind::Table)],
    ) {
        use cempack_engine::bond::BondGeometry::{Contact, Gap};
        // Grains a hair apart and a hair pressed together are the same bond.
        let m = model.build();
        let (gn, gt) = k(m.as_ref(), alpha, Gap { h_m: eps });
        let (cn, ct) = k(m.as_ref(), alpha, Contact { b: (eps / 2.0).sqrt() });
        let (zn, zt) = k(m.as_ref(), alpha, Gap { h_m: 0.0 });
        for (x, y) in [(gn, zn), (cn, zn), (gt, zt), (ct, zt)] {
            prop_assert!((x - y).abs() <= 2e-3 * y, "{model:?} α {alpha}: {x} vs {y}");
        }
    }

    #[test]
    fn bond_stiffness_grows_with_alpha_within_the_fit_range(
        alpha in 0.06f64..0.59, da in 0.001f64..0.1, h_m in 0.0f64..0.2, b in 0.0f64..0.05,
        model in prop_oneof![Just(BondModelKind::Fit), Just(BondModelKind::Slab), Just(BondModelKind::Table)],
    ) {
        use cempack_engine::bond::BondGeometry::{Contact, Gap};
        let m = model.build();
        let a2 = (alpha + da).min(0.6);
        for g in [Gap { h_m }, Contact { b }] {
            let (lo, hi) = (cempack_engine::bond::bond_stiffness(m.as_ref(), &M, alpha, g, 1.0),
                            cempack_engine::bond::bond_stiffness(m.as_ref(), &M, a2, g, 1.0));
            // Where the fits are valid (Appendix A): β ≤ 30, γ ≤ 750.
            prop_assume!(!lo.extrapolated && !hi.extrapolated);
            prop_assert!(hi.kn >= lo.kn && hi.kt >= lo.kt, "{model:?} {g:?}: α {alpha} → {a2}: {lo:?} → {hi:?}");
        }
    }
}
