//! One bond's stiffnesses (eqs. 1, 2, 7, 11, 13), its shape numbers, the Hertz radii and the
//! coating radii (eqs. 14, 15), with values worked out by hand from the formulas.

use cempack_engine::bond::fit::{self, FitModel};
use cempack_engine::bond::{
    self, BondGeometry, BondModel, BondModelKind, Ratio, Shape, angular_stiffness, bond_stiffness,
    c0_rigid, coating_radius, coating_radius_contact, effective_radius, hertz_radius_from_force,
    hertz_radius_from_overlap, rigid_punch,
};
use cempack_engine::material::Materials;

fn close(a: f64, b: f64, rel: f64) -> bool {
    (a - b).abs() <= rel * b.abs()
}

#[test]
fn shape_numbers_are_gamma_and_delta() {
    // γ = h_m R/a², δ = b/a capped at 1 (a contact wider than the cement is δ = 1).
    assert_eq!(
        Shape::of(BondGeometry::Gap { h_m: 0.02 }, 0.2),
        Shape::Gamma(0.02 / (0.2 * 0.2))
    );
    assert_eq!(
        Shape::of(BondGeometry::Gap { h_m: 0.3 }, 0.5),
        Shape::Gamma(1.2)
    );
    assert_eq!(
        Shape::of(BondGeometry::Contact { b: 0.05 }, 0.2),
        Shape::Delta(0.25)
    );
    assert_eq!(
        Shape::of(BondGeometry::Contact { b: 0.3 }, 0.2),
        Shape::Delta(1.0)
    );
}

#[test]
fn effective_radius_is_b_only_for_contacts_wider_than_the_cement() {
    let c = |b| BondGeometry::Contact { b };
    assert_eq!(effective_radius(c(0.05), 0.2), 0.2);
    assert_eq!(effective_radius(c(0.2), 0.2), 0.2);
    assert_eq!(effective_radius(c(0.3), 0.2), 0.3);
    assert_eq!(effective_radius(BondGeometry::Gap { h_m: 0.5 }, 0.2), 0.2);
}

#[test]
fn model_kinds_parse_their_names_and_build_themselves() {
    for k in [
        BondModelKind::Fit,
        BondModelKind::Slab,
        BondModelKind::Table,
    ] {
        assert_eq!(BondModelKind::parse(k.name()), Some(k));
        if k != BondModelKind::Table {
            // The table is built from slab solves on first use: too slow for this binary.
            assert_eq!(k.build().kind(), k);
        }
    }
    assert_eq!(
        [
            BondModelKind::Fit,
            BondModelKind::Slab,
            BondModelKind::Table
        ]
        .map(|k| k.name()),
        ["fit", "slab", "table"]
    );
    assert_eq!(BondModelKind::parse("FIT"), None);
    assert_eq!(BondModelKind::parse(""), None);
    assert_eq!(BondModelKind::parse("slabs"), None);
}

/// A model with fixed ratios, to see what `bond_stiffness` does with them.
struct Fixed {
    normal: Ratio,
    tangential: Ratio,
}

impl BondModel for Fixed {
    fn kind(&self) -> BondModelKind {
        BondModelKind::Slab
    }
    fn normal_ratio(&self, _: f64, _: Shape) -> Ratio {
        self.normal
    }
    fn tangential_ratio(&self, _: f64, _: Shape) -> Ratio {
        self.tangential
    }
}

fn ratio(value: f64, extrapolated: bool) -> Ratio {
    Ratio {
        value,
        extrapolated,
    }
}

#[test]
fn default_ratios_are_the_normal_and_tangential_ones() {
    let m = Fixed {
        normal: ratio(0.7, false),
        tangential: ratio(0.4, true),
    };
    let (n, t) = m.ratios(1.0, 2.0, Shape::Gamma(0.1));
    assert_eq!((n, t), (ratio(0.7, false), ratio(0.4, true)));
}

#[test]
fn stiffnesses_scale_the_rigid_punch_by_the_ratios() {
    // k_n = Ẽ_g a (k_n/k_n^R), k_t = E*_g a (k_t/k_t^R), k_r = c0 a² k_n, k_p = c0 a² k_t,
    // internal units (Ẽ_g = R = 1).
    let mats = Materials::HYDRATE;
    let e = mats.e_star_over_e_tilde();
    let m = Fixed {
        normal: ratio(0.7, false),
        tangential: ratio(0.4, false),
    };
    let s = bond_stiffness(&m, &mats, 0.3, BondGeometry::Gap { h_m: 0.01 }, 1.5);
    assert_eq!(s.a, 0.3);
    assert!(close(s.kn, 0.3 * 0.7, 1e-15));
    assert!(close(s.kt, e * 0.3 * 0.4, 1e-15));
    assert!(close(s.kr, 1.5 * 0.09 * s.kn, 1e-15));
    assert!(close(s.kp, 1.5 * 0.09 * s.kt, 1e-15));
    assert!(!s.extrapolated);
}

#[test]
fn a_bond_is_extrapolated_when_either_ratio_is() {
    let mats = Materials::HYDRATE;
    let g = BondGeometry::Gap { h_m: 0.0 };
    for (n, t) in [(true, false), (false, true), (true, true), (false, false)] {
        let m = Fixed {
            normal: ratio(0.5, n),
            tangential: ratio(0.5, t),
        };
        assert_eq!(bond_stiffness(&m, &mats, 0.2, g, 1.0).extrapolated, n || t);
    }
}

#[test]
fn fit_bond_uses_beta_of_its_effective_radius() {
    // A gap bond: β_n = α/Λ_n, β_t = α/(Λ_t(1 − ν_g/2)), γ = h_m/a².
    let mats = Materials::HYDRATE;
    let (a, h) = (0.25, 0.004);
    let s = bond_stiffness(&FitModel, &mats, a, BondGeometry::Gap { h_m: h }, 1.0);
    let g = h / (a * a);
    let kn = a / fit::g1_normal(a / mats.lambda_n(), g);
    let kt = mats.e_star_over_e_tilde() * a / fit::g1_tangential(a / mats.lambda_t_eff(), g);
    assert!(close(s.kn, kn, 1e-14) && close(s.kt, kt, 1e-14), "{s:?}");
    // A contact wider than the cement acts over b, as a δ = 1 bond of radius b.
    let b = 0.3;
    let s = bond_stiffness(&FitModel, &mats, 0.1, BondGeometry::Contact { b }, 2.0);
    assert_eq!(s.a, b);
    let kn = b / fit::g2_normal(b / mats.lambda_n(), 1.0);
    assert!(close(s.kn, kn, 1e-14), "{} vs {kn}", s.kn);
    assert!(close(s.kr, 2.0 * b * b * s.kn, 1e-14));
}

#[test]
fn angular_stiffness_is_c0_a_squared_k() {
    assert_eq!(angular_stiffness(2.0, 3.0, 5.0), 90.0);
    assert!(close(
        angular_stiffness(0.5, 0.2, 0.1),
        0.5 * 0.04 * 0.1,
        1e-15
    ));
    assert_eq!(angular_stiffness(0.0, 0.2, 0.1), 0.0);
}

#[test]
fn rigid_punch_is_e_tilde_a_and_e_star_a() {
    let mats = Materials::HYDRATE;
    let r = rigid_punch(&mats, 0.4, 0.5);
    assert_eq!((r.a, r.kn), (0.4, 0.4));
    assert!(close(r.kt, mats.e_star_over_e_tilde() * 0.4, 1e-15));
    assert!(close(r.kr, 0.5 * 0.16 * 0.4, 1e-15));
    assert!(close(r.kp, 0.5 * 0.16 * r.kt, 1e-15));
    assert!(!r.extrapolated);
}

#[test]
fn rigid_angular_coefficient_is_eq_12() {
    assert!(close(c0_rigid(0.3), 3.4 / 3.0, 1e-15));
    assert!(close(c0_rigid(0.0), 4.0 / 3.0, 1e-15));
    assert!(close(c0_rigid(-0.5), 5.0 / 3.0, 1e-15));
}

#[test]
fn hertz_radii_from_force_and_overlap() {
    // b = (3 F R/(4 Ẽ))^{1/3} and b = √(R h/2), R = Ẽ = 1.
    assert!(close(hertz_radius_from_force(4.0 / 3.0), 1.0, 1e-15));
    assert!(close(hertz_radius_from_force(6.0), 4.5f64.cbrt(), 1e-15));
    assert!(close(
        hertz_radius_from_force(1e-9),
        (0.75e-9f64).cbrt(),
        1e-15
    ));
    assert_eq!(hertz_radius_from_force(-1.0), 0.0);
    assert!(close(hertz_radius_from_overlap(2.0), 1.0, 1e-15));
    assert!(close(hertz_radius_from_overlap(0.08), 0.2, 1e-15));
    assert_eq!(hertz_radius_from_overlap(-0.1), 0.0);
}

#[test]
fn coating_radius_follows_eq_14_and_vanishes_beyond_two_layers() {
    // a² = (2Δ − h) R + Δ² − h²/4.
    let (d, h) = (0.05f64, 0.03f64);
    let want = ((2.0 * d - h) + d * d - h * h / 4.0).sqrt();
    assert!(close(coating_radius(d, h), want, 1e-15));
    let (d, h) = (0.12f64, 0.2f64);
    let want = ((2.0 * d - h) + d * d - h * h / 4.0).sqrt();
    assert!(close(coating_radius(d, h), want, 1e-15));
    assert_eq!(coating_radius(0.05, 0.1), 0.0);
    assert_eq!(coating_radius(0.05, 0.2), 0.0);
    // A deep overlap has no real radius: 0, never NaN.
    assert_eq!(coating_radius(0.05, -6.0), 0.0);
    // The cut-off is h_m = 2Δ itself, for any thickness (eq. 14 holds below it).
    let (d, h) = (3.0f64, 5.5f64);
    let want = ((2.0 * d - h) + d * d - h * h / 4.0).sqrt();
    assert!(close(coating_radius(d, h), want, 1e-15));
    assert_eq!(coating_radius(3.0, 6.0), 0.0);
    let (d, h) = (1.5f64, 2.0f64);
    assert!(close(
        coating_radius(d, h),
        ((2.0 * d - h) + d * d - h * h / 4.0).sqrt(),
        1e-15
    ));
    // Eq. (15) at a contact: a₀ = √(2Δ + Δ²).
    assert!(close(
        coating_radius_contact(0.05),
        (0.1f64 + 0.0025).sqrt(),
        1e-15
    ));
    assert!(close(coating_radius_contact(0.5), 1.25f64.sqrt(), 1e-15));
    assert_eq!(coating_radius(0.05, 0.0), coating_radius_contact(0.05));
}

#[test]
fn slab_and_fit_agree_to_the_papers_accuracy_on_a_contact_bond() {
    // g₂ reproduces the bond problem within a few per cent at δ = 0.5 (docs/bond-model.md,
    // "Fit against slab"; the gap family g₁ does not, as that page shows).
    let mats = Materials::HYDRATE;
    let slab = bond::slab::SlabModel::with_rings(24);
    let g = BondGeometry::Contact { b: 0.1 };
    let f = bond_stiffness(&FitModel, &mats, 0.2, g, 1.0);
    let s = bond_stiffness(&slab, &mats, 0.2, g, 1.0);
    assert!(
        close(s.kn, f.kn, 0.05) && close(s.kt, f.kt, 0.05),
        "{s:?} {f:?}"
    );
}
