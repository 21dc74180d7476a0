//! Grain and cement moduli (eqs. 4–10) for materials other than the paper's, the stiff
//! cement of section 3.3, file defaults and every range check at its bounds.

use cempack_engine::material::{Cement, Grain, Materials, STIFF_CEMENT_POISSON};
use std::f64::consts::PI;

fn close(a: f64, b: f64, rel: f64) -> bool {
    (a - b).abs() <= rel * b.abs()
}

const QUARTZ: Grain = Grain {
    young_pa: 96.0e9,
    poisson: 0.08,
    density_kg_m3: 2650.0,
};
const CALCITE: Cement = Cement {
    shear_pa: 32.0e9,
    poisson: 0.32,
    density_kg_m3: 2710.0,
};

#[test]
fn grain_moduli() {
    let (e, nu) = (QUARTZ.young_pa, QUARTZ.poisson);
    let g = e / (2.0 * (1.0 + nu));
    assert!(close(QUARTZ.shear_pa(), g, 1e-15));
    assert!(close(QUARTZ.e_tilde_pa(), e / (1.0 - nu * nu), 1e-15));
    assert!(close(QUARTZ.e_star_pa(), 2.0 * g / (1.0 - nu / 2.0), 1e-15));
    assert!(close(QUARTZ.bulk_pa(), e / (3.0 * (1.0 - 2.0 * nu)), 1e-15));
    assert!(close(
        QUARTZ.rigid_kt_over_kn(),
        (2.0 - 2.0 * nu) / (2.0 - nu),
        1e-15
    ));
    // The same ratio from the moduli: E*_g/Ẽ_g.
    assert!(close(
        QUARTZ.rigid_kt_over_kn(),
        QUARTZ.e_star_pa() / QUARTZ.e_tilde_pa(),
        1e-14
    ));
    // κ = (Ẽ_g/P)^{2/3} (eq. 16).
    assert!(close(
        QUARTZ.kappa(1e6),
        (QUARTZ.e_tilde_pa() / 1e6).powf(2.0 / 3.0),
        1e-15
    ));
    assert!(close(Grain::GLASS.kappa(1e5), 8395.0, 3e-4));
}

#[test]
fn cement_moduli() {
    let (g, nu) = (CALCITE.shear_pa, CALCITE.poisson);
    assert!(close(
        CALCITE.oedometric_pa(),
        2.0 * (1.0 - nu) / (1.0 - 2.0 * nu) * g,
        1e-15
    ));
    assert!(close(CALCITE.young_pa(), 2.0 * (1.0 + nu) * g, 1e-15));
    assert!(close(
        CALCITE.bulk_pa(),
        2.0 * g * (1.0 + nu) / (3.0 * (1.0 - 2.0 * nu)),
        1e-15
    ));
    // K = E/(3(1 − 2ν)) holds for the cement too.
    assert!(close(
        CALCITE.bulk_pa(),
        CALCITE.young_pa() / (3.0 * (1.0 - 2.0 * nu)),
        1e-14
    ));
}

#[test]
fn dimensionless_groups() {
    let m = Materials {
        grain: QUARTZ,
        cement: CALCITE,
    };
    let ln = 2.0 * CALCITE.oedometric_pa() / (PI * QUARTZ.e_tilde_pa());
    let lt = CALCITE.shear_pa / (PI * QUARTZ.shear_pa());
    let lte = 2.0 * CALCITE.shear_pa / (PI * QUARTZ.e_star_pa());
    assert!(close(m.lambda_n(), ln, 1e-15));
    assert!(close(m.lambda_t(), lt, 1e-15));
    assert!(close(m.lambda_t_eff(), lte, 1e-15));
    // Λ_t(1 − ν_g/2) is what its name says.
    assert!(close(
        m.lambda_t_eff(),
        lt * (1.0 - QUARTZ.poisson / 2.0),
        1e-14
    ));
    assert!(close(m.beta_n(0.3), 0.3 / ln, 1e-15));
    assert!(close(m.beta_t(0.3), 0.3 / lte, 1e-15));
    assert!(close(
        m.e_star_over_e_tilde(),
        QUARTZ.e_star_pa() / QUARTZ.e_tilde_pa(),
        1e-15
    ));
    // Hydrate check values (docs/bond-model.md).
    let h = Materials::default();
    assert_eq!(h, Materials::HYDRATE);
    assert!(close(h.lambda_n(), 0.10283, 5e-5) && close(h.lambda_t_eff(), 0.035676, 5e-5));
}

#[test]
fn stiff_cement_is_as_stiff_as_the_grain() {
    let m = Materials {
        grain: QUARTZ,
        cement: CALCITE,
    };
    let s = m.with_stiff_cement();
    assert_eq!(s.grain, QUARTZ);
    assert_eq!(s.cement.shear_pa, QUARTZ.shear_pa());
    assert_eq!(s.cement.poisson, STIFF_CEMENT_POISSON);
    assert_eq!(s.cement.density_kg_m3, CALCITE.density_kg_m3);
    let v = m.with_stiff_cement_same_poisson();
    assert_eq!(
        (v.cement.shear_pa, v.cement.poisson),
        (QUARTZ.shear_pa(), QUARTZ.poisson)
    );
    assert_eq!(
        Materials::stiff_cement(),
        Materials::HYDRATE.with_stiff_cement()
    );
    assert!(close(Materials::stiff_cement().lambda_n(), 0.52, 0.005));
}

#[test]
fn densities_default_when_a_file_omits_them() {
    let g: Grain = ron::from_str("(young_pa: 5e10, poisson: 0.2)").unwrap();
    assert_eq!(g.density_kg_m3, 2500.0);
    let c: Cement = ron::from_str("(shear_pa: 1e9, poisson: 0.25)").unwrap();
    assert_eq!(c.density_kg_m3, 900.0);
    assert!(ron::from_str::<Grain>("(young_pa: 5e10, poisson: 0.2, colour: 1)").is_err());
}

fn err_of(m: &Materials) -> String {
    m.validate().unwrap_err().to_string()
}

#[test]
fn every_material_range_is_checked_at_its_bounds() {
    let ok = Materials {
        grain: QUARTZ,
        cement: CALCITE,
    };
    assert!(ok.validate().is_ok() && ok.grain.validate().is_ok() && ok.cement.validate().is_ok());
    let with = |f: &dyn Fn(&mut Materials)| {
        let mut m = ok;
        f(&mut m);
        m
    };
    // Moduli > 0 and finite.
    let e = err_of(&with(&|m| m.grain.young_pa = 0.0));
    assert!(e.contains("grain-e") && e.contains("> 0"), "{e}");
    assert!(err_of(&with(&|m| m.grain.young_pa = -1.0)).contains("grain-e"));
    let e = err_of(&with(&|m| m.grain.young_pa = f64::INFINITY));
    assert!(e.contains("grain-e") && e.contains("> 0"), "{e}");
    assert!(with(&|m| m.grain.young_pa = 1e-300).validate().is_ok());
    assert!(err_of(&with(&|m| m.cement.shear_pa = 0.0)).contains("cement-g"));
    assert!(err_of(&with(&|m| m.cement.shear_pa = f64::NAN)).contains("cement-g"));
    // Poisson ratios in (−1, 0.5).
    for (nu, good) in [
        (-1.0, false),
        (-0.999, true),
        (0.0, true),
        (0.4999, true),
        (0.5, false),
    ] {
        let g = with(&|m| m.grain.poisson = nu);
        let c = with(&|m| m.cement.poisson = nu);
        assert_eq!(g.validate().is_ok(), good, "grain ν {nu}");
        assert_eq!(c.validate().is_ok(), good, "cement ν {nu}");
        if !good {
            assert!(err_of(&g).contains("grain-nu") && err_of(&c).contains("cement-nu"));
            assert!(err_of(&g).contains("(-1, 0.5)"), "{}", err_of(&g));
        }
    }
    assert!(err_of(&with(&|m| m.grain.poisson = 0.7)).contains("grain-nu"));
    assert!(err_of(&with(&|m| m.cement.poisson = -3.0)).contains("cement-nu"));
    // Densities > 0.
    let e = err_of(&with(&|m| m.grain.density_kg_m3 = 0.0));
    assert!(e.contains("grain-density") && e.contains("kg/m³"), "{e}");
    assert!(err_of(&with(&|m| m.cement.density_kg_m3 = -5.0)).contains("cement-density"));
    assert!(err_of(&with(&|m| m.cement.density_kg_m3 = f64::INFINITY)).contains("cement-density"));
    assert!(with(&|m| m.cement.density_kg_m3 = 1e-9).validate().is_ok());
}

#[test]
fn a_grain_is_named_only_when_every_field_is_a_named_material_s() {
    assert_eq!(Grain::GLASS.name(), Some("glass"));
    assert_eq!(Grain::QUARTZ.name(), Some("quartz"));
    assert_eq!(Grain::STEEL.name(), Some("steel"));
    for (n, g) in Grain::NAMED {
        assert_eq!(g.name(), Some(n));
    }
    // One field off is another material, without a name.
    let off = [
        Grain {
            young_pa: 71.0e9,
            ..Grain::GLASS
        },
        Grain {
            poisson: 0.29,
            ..Grain::GLASS
        },
        Grain {
            density_kg_m3: 2600.0,
            ..Grain::GLASS
        },
        QUARTZ,
    ];
    for g in off {
        assert_eq!(g.name(), None, "{g:?}");
    }
}
