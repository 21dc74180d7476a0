//! The moduli in pascals scale with the scenario's grain modulus: the engine converts them
//! with the modulus the bond stiffnesses are in units of (the scenario's, not the pack's),
//! so changing the grain material (the application's advanced control) scales K and G as
//! it should. Multiplying E_g and G_c by the same factor leaves every dimensionless group
//! (Λ_n, Λ_t, β, γ, δ) unchanged, so K, G and the Voigt estimates scale by that factor.

use cempack::scenario::{Engine, Fidelity, Scenario};

#[test]
fn doubling_grain_and_cement_moduli_doubles_the_moduli() {
    let mut e = Engine::new();
    let s = Scenario::default();
    let mut s2 = s.clone();
    s2.materials.grain.young_pa *= 2.0;
    s2.materials.cement.shear_pa *= 2.0;
    let level = Fidelity::OneSample { tol: 1e-8 };
    let r1 = e.evaluate(&s, level, None).unwrap();
    let r2 = e.evaluate(&s2, level, None).unwrap();
    let pairs = [
        ("K", r1.values.bulk_pa, r2.values.bulk_pa),
        ("G", r1.values.shear_pa, r2.values.shear_pa),
        ("K^V", r1.values.bulk_voigt_pa, r2.values.bulk_voigt_pa),
    ];
    for (name, a, b) in pairs {
        let (a, b) = (a.unwrap(), b.unwrap());
        // 1e-6: both solves converge to relative residual 1e-8.
        assert!(
            (b / a - 2.0).abs() < 1e-6,
            "{name}: {a:.4e} Pa -> {b:.4e} Pa, ratio {}",
            b / a
        );
    }
}
