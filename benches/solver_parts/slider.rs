//! `cargo bench --bench solver`: the slider-update rows (warm starts and PCG threads side
//! by side through `scenario::Engine`).

use super::row;
use cempack::scenario::Scenario;
use std::time::Instant;

/// Slider moves through `scenario::Engine` (what the TUI worker runs), each the last step of
/// a path of scenarios: the update of the last step timed cold (solutions forgotten), with
/// the plain warm start (previous solution as it is) and with the Galerkin warm start over
/// the last 1 and 3 solutions; variants interleaved in every repetition. At the CLI
/// tolerance 1e-8 and the TUI's one-sample tolerance 1e-4.
pub fn slider_updates(reps: usize) {
    use cempack::network::Morphology;
    use cempack::scenario::{Engine, Fidelity};
    let base = Scenario::default();
    let alpha = |a: f64| Scenario {
        morphology: Morphology::Bridging {
            alpha: a,
            h0_d: 0.01,
        },
        ..base.clone()
    };
    let gc = {
        let mut s = base.clone();
        s.materials.cement.shear_pa *= 1.05;
        s
    };
    let nuc = {
        let mut s = base.clone();
        s.materials.cement.poisson = 0.25;
        s
    };
    let paths: Vec<(&str, Vec<Scenario>)> = vec![
        (
            "c0 1 → 0.9",
            vec![
                base.clone(),
                Scenario {
                    c0: 0.9,
                    ..base.clone()
                },
            ],
        ),
        ("G_c +5 %", vec![base.clone(), gc]),
        ("ν_c 0.30 → 0.25", vec![base.clone(), nuc]),
        (
            "α 0.20 → 0.21 after 0.18, 0.19",
            vec![alpha(0.18), alpha(0.19), alpha(0.2), alpha(0.21)],
        ),
        (
            "α 0.21 → 0.20 → 0.21 (back and forth)",
            vec![alpha(0.2), alpha(0.21), alpha(0.2), alpha(0.21)],
        ),
    ];
    // (label, warm history (None = cold), PCG threads)
    let variants: [(&str, Option<usize>, usize); 5] = [
        ("cold", None, 1),
        ("plain warm", Some(0), 1),
        ("Galerkin 1", Some(1), 1),
        ("Galerkin 3", Some(3), 1),
        ("Galerkin 3, 2 threads", Some(3), 2),
    ];
    let mut e = Engine::new();
    e.evaluate(&base, Fidelity::OneSample { tol: 1e-8 }, None)
        .unwrap();
    println!(
        "| slider update through scenario::Engine (network + estimates + solve) | median ms | p5–p95 ms | runs |"
    );
    println!("|---|---|---|---|");
    for tol in [1e-8, 1e-4] {
        let level = Fidelity::OneSample { tol };
        for (name, path) in &paths {
            let mut times = vec![Vec::new(); variants.len()];
            let mut its = vec![0; variants.len()];
            for _ in 0..reps {
                for (k, &(_, hist, threads)) in variants.iter().enumerate() {
                    e.set_warm_history(hist.unwrap_or(0));
                    e.set_threads(threads);
                    e.forget_solutions();
                    for s in &path[..path.len() - 1] {
                        e.evaluate(s, level, None).unwrap();
                    }
                    if hist.is_none() {
                        e.forget_solutions();
                    }
                    let t = Instant::now();
                    let r = e.evaluate(path.last().unwrap(), level, None).unwrap();
                    times[k].push(t.elapsed().as_secs_f64() * 1e3);
                    its[k] = r.solver.map_or(0, |s| s.iterations);
                }
            }
            for (k, (label, _, _)) in variants.iter().enumerate() {
                row(
                    &format!("{name}, tol {tol:.0e}, {label} ({} it.)", its[k]),
                    times[k].clone(),
                );
            }
        }
    }
    e.set_warm_history(cempack::solver::WARM_HISTORY);
    e.set_threads(1);
}
