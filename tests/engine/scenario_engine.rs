//! The engine API on the embedded default pack: bounds, references, JSON keys, warm start,
//! cancellation, instant fidelity.

use cempack::Error;
use cempack::scenario::{Engine, Fidelity, Scenario, evaluate};
use std::sync::atomic::AtomicBool;

/// One solve of the default scenario checks the bounds on a real pack:
/// K^R ≤ K ≤ K^V, G ≤ G^V, K/K0 > 1, and every key of `cempack solve --json`.
#[test]
fn default_scenario_respects_the_bounds_and_reports_every_key() {
    let s = Scenario::default();
    let r = evaluate(&s, Fidelity::OneSample { tol: 1e-8 }, None).unwrap();
    let v = &r.values;
    let (k, g) = (v.bulk_pa.unwrap(), v.shear_pa.unwrap());
    assert!(k > 0.0 && g > 0.0);
    assert!(k <= v.bulk_voigt_pa.unwrap() * (1.0 + 1e-6), "K ≤ K^V");
    assert!(g <= v.shear_voigt_pa.unwrap() * (1.0 + 1e-6), "G ≤ G^V");
    assert!(v.bulk_reuss_pa.unwrap() <= k * (1.0 + 1e-6), "K^R ≤ K");
    assert!(
        v.k_over_k0.unwrap() > 1.0 && v.g_over_g0.unwrap() > 1.0,
        "cement stiffens"
    );
    let solver = r.solver.as_ref().unwrap();
    assert!(solver.converged && solver.rel_residual <= 1e-8);
    let json = serde_json::to_value(&r).unwrap();
    for key in [
        "z",
        "z_star",
        "x1",
        "saturation",
        "bulk_pa",
        "shear_pa",
        "bulk_voigt_pa",
        "shear_voigt_pa",
        "bulk_reuss_pa",
        "bulk_dn_pa",
        "shear_dn_pa",
        "bulk_uncemented_pa",
        "shear_uncemented_pa",
        "poisson",
        "elastic_tensor_pa",
        "solver",
        "fidelity",
        "k_over_k0",
        "g_over_g0",
        "g_over_k",
        "vp_m_s",
        "vs_m_s",
        "k_over_kv",
        "g_over_gv",
        "kr_over_k",
    ] {
        assert!(
            json.get(key).is_some_and(|x| !x.is_null()),
            "missing or null: {key}"
        );
    }
    for key in ["method", "iterations", "rel_residual", "time_ms"] {
        assert!(json["solver"].get(key).is_some(), "solver.{key}");
    }
    assert_eq!(json["elastic_tensor_pa"].as_array().unwrap().len(), 6);
}

/// The instant level computes estimates only; a second evaluation with a moved parameter
/// reuses the cached pack and warm-starts (fewer iterations than the first, cold, solve);
/// a raised cancel flag stops the solve.
#[test]
fn engine_instant_warm_start_and_cancel() {
    let mut e = Engine::new();
    let s = Scenario::default();
    let i = e.evaluate(&s, Fidelity::Instant, None).unwrap();
    assert!(i.values.bulk_pa.is_none() && i.solver.is_none());
    assert!(i.values.bulk_voigt_pa.unwrap() > 0.0 && i.values.bulk_dn_pa.unwrap() > 0.0);
    let level = Fidelity::OneSample { tol: 1e-8 };
    let cold = e.evaluate(&s, level, None).unwrap();
    let moved = Scenario {
        c0: 0.9,
        ..s.clone()
    };
    let warm = e.evaluate(&moved, level, None).unwrap();
    let (ic, iw) = (
        cold.solver.unwrap().iterations,
        warm.solver.unwrap().iterations,
    );
    assert!(iw < ic, "warm start {iw} iterations vs cold {ic}");
    assert_eq!(
        warm.values.bulk_uncemented_pa, cold.values.bulk_uncemented_pa,
        "cached K0"
    );
    let flag = AtomicBool::new(true);
    let again = Scenario { c0: 0.8, ..s };
    assert!(matches!(
        e.evaluate(&again, level, Some(&flag)),
        Err(Error::Cancelled)
    ));
}

/// `Engine::set_threads(2)` and `(4)` split the PCG rows over two and four threads: the
/// same iterations and the same moduli to round-off (the sweeps are the same sequence of
/// block updates, the row parts' sums are added in a fixed order), and an out-of-range
/// thread count is rejected by the next solve.
#[test]
fn more_pcg_threads_give_the_same_moduli_and_too_many_are_rejected() {
    let s = Scenario::default();
    let level = Fidelity::OneSample { tol: 1e-8 };
    let mut one = Engine::new();
    one.set_threads(1);
    let a = one.evaluate(&s, level, None).unwrap();
    let mut two = Engine::new();
    two.set_threads(2);
    let b = two.evaluate(&s, level, None).unwrap();
    let (sa, sb) = (a.solver.as_ref().unwrap(), b.solver.as_ref().unwrap());
    assert_eq!(sa.iterations, sb.iterations);
    let rel = |x: f64, y: f64| (x - y).abs() / x.abs();
    assert!(rel(a.values.bulk_pa.unwrap(), b.values.bulk_pa.unwrap()) < 1e-12);
    assert!(rel(a.values.shear_pa.unwrap(), b.values.shear_pa.unwrap()) < 1e-12);
    let mut four = Engine::new();
    four.set_threads(4);
    let c = four.evaluate(&s, level, None).unwrap();
    assert_eq!(sa.iterations, c.solver.as_ref().unwrap().iterations);
    assert!(rel(a.values.bulk_pa.unwrap(), c.values.bulk_pa.unwrap()) < 1e-12);
    assert!(rel(a.values.shear_pa.unwrap(), c.values.shear_pa.unwrap()) < 1e-12);
    two.set_threads(257);
    let err = two.evaluate(&s, level, None).unwrap_err().to_string();
    assert!(err.contains("threads"), "{err}");
}
