//! Cementation of the LAMMPS pack of `tests/data/` (4000 glass beads, see its README):
//! published numbers, invariances, limits, and the builder cache.

use cempack::bond::fit::FitModel;
use cempack::material::Materials;
use cempack::network::{self, BondNetwork, Morphology, NetworkBuilder};
use cempack::pack::{NeighborList, Pack};

const M: Materials = Materials::HYDRATE;

fn setup() -> (Pack, NeighborList) {
    let dump = concat!(
        env!("CARGO_MANIFEST_DIR"),
        "/tests/data/lammps-direct-4000-seed12345.dump"
    );
    let p = cempack::pack::load(std::path::Path::new(dump)).unwrap();
    let nl = NeighborList::build(&p, 0.4).unwrap();
    (p, nl)
}

fn pairs(n: &BondNetwork) -> Vec<(u32, u32)> {
    let mut v: Vec<_> = n.bonds.iter().map(|b| (b.i, b.j)).collect();
    v.sort();
    v
}

#[test]
fn contact_network_matches_the_lammps_readme() {
    let (p, _) = setup();
    let c = network::contact_network(&p, &M);
    // tests/data/README.md: rattlers (fewer than 2 contacts, removed repeatedly) 8.5 %,
    // z* 4.738 = z/(1 − x0) with z = 4.336 over all grains. Our pruning also drops islands;
    // there are none here, so x0 matches to the printed digit.
    assert!((c.x1() - 0.085).abs() < 5e-4, "x0 = {}", c.x1());
    let z_all = 2.0 * p.contacts.len() as f64 / p.n() as f64;
    assert!((z_all / (1.0 - c.x1()) - 4.738).abs() < 1e-3);
    // Pruned bonds per kept grain: 2 contacts of removed grains are dropped (8670 of 8672),
    // so z* over the kept network is 4.7377 (vs 4.7385 for z_all/(1 − x0)).
    assert!((c.z_star() - 4.738).abs() < 1e-3, "z* = {}", c.z_star());
    // Hertz-Mindlin: k_n = b, k_t = (E*/Ẽ) b, no angular stiffness.
    let r = M.e_star_over_e_tilde();
    assert!(
        c.bonds
            .iter()
            .all(|b| b.kn == b.a && (b.kt - r * b.a).abs() < 1e-15 && b.kr == 0.0)
    );
    // Eq. (18): ⟨b³⟩^{1/3} = κ^{-1/2} (3π/(zΦ))^{1/3} R with z the contact coordination.
    let b3 = (c.bonds.iter().map(|b| b.a.powi(3)).sum::<f64>() / c.bonds.len() as f64).cbrt();
    let pred = p.meta.kappa().powf(-0.5)
        * (3.0 * std::f64::consts::PI / (z_all * p.solid_fraction())).cbrt();
    // The relation holds with the actual pressure (P/P_target = 0.999, κ from 100 kPa
    // metadata here is from the virial pressure) up to ⟨F r⟩ = ⟨F⟩ d, r < d by 5e-4.
    assert!(
        (b3 / pred - 1.0).abs() < 2e-3,
        "⟨b³⟩^1/3 = {b3}, eq. 18 gives {pred}"
    );
}

#[test]
fn h0_zero_and_vanishing_coating_give_the_contact_network() {
    let (p, nl) = setup();
    let c = network::contact_network(&p, &M);
    let mut nb = NetworkBuilder::new(&p, &nl).unwrap();
    let (bridged, st) = nb
        .build(
            Morphology::Bridging {
                alpha: 0.2,
                h0_d: 0.0,
            },
            &M,
            &FitModel,
            1.0,
        )
        .unwrap();
    assert_eq!(pairs(&bridged), pairs(&c));
    assert_eq!(bridged.kept, c.kept);
    assert_eq!((st.n_gap_bonds, st.x1), (0, c.x1()));
    assert!((st.x0 - c.x1()).abs() < 1e-15);
    let (coated, _) = nb
        .build(Morphology::Coating { delta: 1e-9 }, &M, &FitModel, 1.0)
        .unwrap();
    assert_eq!(pairs(&coated), pairs(&c));
    // a₀ ≈ √(2Δ) = 4.5e-5 R < b: every contact is a rigid punch of radius b, and the fit
    // g₂(β, δ = 1) is 1 within 2 % (bond::fit tests), so k_n → Hertz k_n = b.
    let sorted = |n: &BondNetwork| {
        let mut v = n.bonds.clone();
        v.sort_by_key(|b| (b.i, b.j));
        v
    };
    for (x, y) in sorted(&coated).iter().zip(&sorted(&c)) {
        assert_eq!(x.a, y.a);
        assert!((x.kn / y.kn - 1.0).abs() < 0.02, "{} vs {}", x.kn, y.kn);
        assert!((x.kt / y.kt - 1.0).abs() < 0.02);
    }
}

#[test]
fn translating_the_pack_changes_nothing() {
    let (p, nl) = setup();
    let mut q = p.clone();
    for x in &mut q.positions {
        for (k, t) in [7.3, -2.9, 15.1].iter().enumerate() {
            x[k] = (x[k] + t).rem_euclid(q.cell);
        }
    }
    let nq = NeighborList::build(&q, 0.4).unwrap();
    for m in [
        Morphology::Bridging {
            alpha: 0.3,
            h0_d: 0.02,
        },
        Morphology::Coating { delta: 0.02 },
    ] {
        let (a, sa) = network::build(&p, &nl, m, &M, &FitModel, 1.0).unwrap();
        let (b, sb) = network::build(&q, &nq, m, &M, &FitModel, 1.0).unwrap();
        assert_eq!(pairs(&a), pairs(&b));
        assert_eq!((sa.n_bonds, sa.n_kept), (sb.n_bonds, sb.n_kept));
        // Gaps are recomputed from shifted coordinates (|x| ~ 30 R): round-off 1e-14 R.
        for (x, y) in [
            (sa.saturation, sb.saturation),
            (sa.kn_mean_egr, sb.kn_mean_egr),
            (sa.kt_mean_egr, sb.kt_mean_egr),
        ] {
            assert!((x - y).abs() < 1e-10 * x.abs(), "{x} vs {y}");
        }
    }
}

#[test]
fn builder_cache_gives_the_same_network_as_a_fresh_build() {
    let (p, nl) = setup();
    let mut nb = NetworkBuilder::new(&p, &nl).unwrap();
    let (m1, m2) = (
        Morphology::Bridging {
            alpha: 0.2,
            h0_d: 0.03,
        },
        Morphology::Coating { delta: 0.01 },
    );
    let stiff = Materials::stiff_cement();
    nb.build(m1, &M, &FitModel, 1.0).unwrap();
    nb.build(m2, &M, &FitModel, 1.0).unwrap();
    let (cached, _) = nb.build(m2, &stiff, &FitModel, 0.5).unwrap();
    let (fresh, _) = network::build(&p, &nl, m2, &stiff, &FitModel, 0.5).unwrap();
    assert_eq!(cached, fresh);
}

#[test]
fn bonds_carry_the_precementation_forces() {
    let (p, nl) = setup();
    let (n, _) = network::build(
        &p,
        &nl,
        Morphology::Bridging {
            alpha: 0.2,
            h0_d: 0.05,
        },
        &M,
        &FitModel,
        1.0,
    )
    .unwrap();
    for b in &n.bonds {
        match b.geometry {
            cempack::bond::BondGeometry::Contact { b: r } => {
                assert!(
                    b.f_n > 0.0
                        && (cempack::bond::hertz_radius_from_force(b.f_n) - r).abs() < 1e-15
                )
            }
            cempack::bond::BondGeometry::Gap { h_m } => {
                assert!(b.f_n == 0.0 && h_m > 0.0 && h_m < 0.1)
            }
        }
        let r = b.branch.iter().map(|x| x * x).sum::<f64>().sqrt();
        assert!((r - 2.0).abs() < 0.1 + 1e-12);
    }
}

#[test]
fn paper_statements_on_z_kr2_and_saturation() {
    let (p, nl) = setup();
    let mut nb = NetworkBuilder::new(&p, &nl).unwrap();
    // Appendix B: z(h) − z_c ∝ h^m with m in 0.4–0.6.
    let m = nb.power_law().unwrap().m;
    assert!((0.4..=0.6).contains(&m), "m = {m}");
    for alpha in [0.06, 0.2, 0.6] {
        for h0 in [0.0, 0.01, 0.05, 0.1] {
            let (_, s) = nb
                .build(Morphology::Bridging { alpha, h0_d: h0 }, &M, &FitModel, 1.0)
                .unwrap();
            // Section 3.4: ⟨k r²⟩ within 4 % of 4R²⟨k⟩.
            assert!(
                (s.kn_r2_ratio - 1.0).abs() < 0.04,
                "α {alpha} h0 {h0}: {}",
                s.kn_r2_ratio
            );
            // z grows with h0 (Fig. 5a).
            assert!(s.z_unpruned >= s.z_c);
            // Appendix B vs exact geometry (docs/saturation.md): for α ≥ 0.2 the series
            // truncation and the neglected contact deformation stay below 3 %.
            let rel = s.saturation_appendix_b / s.saturation - 1.0;
            if alpha >= 0.2 {
                assert!(rel.abs() < 0.03, "α {alpha} h0 {h0}: B/exact − 1 = {rel}");
            } else if h0 == 0.0 {
                // α = 0.06: the centres' approach h ≈ 5e-4 R removes π a² h per contact,
                // ≈ 2h/α² ≈ 30 % of the touching-sphere volume; (B.1) ignores it.
                assert!(rel > 0.2 && rel < 0.5, "α {alpha}: B/exact − 1 = {rel}");
            }
            // The power law (B.3) itself costs < 2.5 % against the actual gap integral.
            let direct = s.saturation_appendix_b_direct.unwrap();
            assert!((s.saturation_appendix_b / direct - 1.0).abs() < 0.025);
        }
    }
    // Coating: S₀ (B.6) overestimates by the double-counted lenses, S₁ > 0.
    for delta in [0.001, 0.01, 0.055] {
        let (_, s) = nb
            .build(Morphology::Coating { delta }, &M, &FitModel, 1.0)
            .unwrap();
        assert!(s.saturation_appendix_b > s.saturation && s.saturation > 0.0);
    }
}

#[test]
fn out_of_range_parameters_are_refused_by_name() {
    let (p, nl) = setup();
    let mut nb = NetworkBuilder::new(&p, &nl).unwrap();
    let cases = [
        (
            Morphology::Bridging {
                alpha: 0.0,
                h0_d: 0.01,
            },
            "alpha",
        ),
        (
            Morphology::Bridging {
                alpha: 0.2,
                h0_d: 0.5,
            },
            "h0",
        ),
        (
            Morphology::Bridging {
                alpha: 0.2,
                h0_d: f64::NAN,
            },
            "h0",
        ),
        (Morphology::Coating { delta: 0.2 }, "delta"),
        (Morphology::Coating { delta: -1e-3 }, "delta"),
    ];
    for (m, name) in cases {
        let e = nb.build(m, &M, &FitModel, 1.0).unwrap_err().to_string();
        assert!(e.contains(name), "{m:?}: {e}");
    }
    let e = nb
        .build(Morphology::Coating { delta: 0.01 }, &M, &FitModel, -1.0)
        .unwrap_err()
        .to_string();
    assert!(e.contains("c0"), "{e}");
}

#[test]
fn fig5_curve_agrees_with_full_builds() {
    let (p, nl) = setup();
    let mut nb = NetworkBuilder::new(&p, &nl).unwrap();
    let hs = [0.0, 0.004, 0.02, 0.1];
    let curve = nb.z_x1_curve(&hs);
    for (q, &h) in curve.iter().zip(&hs) {
        let (_, s) = nb
            .build(
                Morphology::Bridging {
                    alpha: 0.1,
                    h0_d: h,
                },
                &M,
                &FitModel,
                1.0,
            )
            .unwrap();
        assert_eq!((q.z, q.z_star, q.z_unpruned), (s.z, s.z_star, s.z_unpruned));
        assert!((q.x1 - s.x1).abs() < 1e-12, "x1 {} vs {}", q.x1, s.x1);
        assert!((q.z_unpruned - nl.z_at(2.0 * h)).abs() < 1e-15);
    }
    // Fig. 5b: pruning removes fewer grains as more pairs are bonded.
    assert!(curve.windows(2).all(|w| w[1].x1 <= w[0].x1));
}
