//! Bond forces under a macroscopic strain are the forces of the solve: their volume average
//! is the stress of the reported tensor, they balance at every grain to the solver's
//! residual, they do not depend on the solver that found the grain motions, and on a lattice
//! whose response is affine they are the analytic ones.

use cempack::mechanics::{self, BondForce, Load};
use cempack::network::{Bond, BondNetwork};
use cempack::scenario::{Engine, Fidelity, ForceView, Scenario};
use cempack::solver::parts::System;
use cempack::solver::{Method, SolveOptions, solve};

const TOL: f64 = 1e-10;

/// The default scenario solved to `TOL`, with the bond forces of `load`.
fn default_forces(engine: &mut Engine, load: Load) -> (Scenario, ForceView) {
    let s = Scenario {
        tol: TOL,
        ..Scenario::default()
    };
    let v = engine.bond_forces(&s, 0, load, None).unwrap();
    (s, v)
}

/// ‖v‖₂ of a list of 6-vectors.
fn norm6(v: &[[f64; 6]]) -> f64 {
    v.iter().flatten().map(|x| x * x).sum::<f64>().sqrt()
}

/// The load's right-hand side b = Σ_m e_m b_m (the affine bond forces gathered at the
/// grains): the scale the solver's relative residual is measured against.
fn load_rhs_norm(net: &BondNetwork, load: Load) -> f64 {
    let sys = System::loads(net);
    let e = load.voigt();
    let rows: Vec<[f64; 6]> = sys
        .rhs
        .iter()
        .map(|b| std::array::from_fn(|d| (0..6).map(|m| e[m] * b[d * 6 + m]).sum()))
        .collect();
    norm6(&rows)
}

#[test]
fn the_forces_of_every_load_reproduce_the_stress_of_the_tensor() {
    let mut engine = Engine::new();
    let (s, _) = default_forces(&mut engine, Load::Isotropic);
    let r = engine
        .evaluate(&s, Fidelity::OneSample { tol: TOL }, None)
        .unwrap();
    let c = r.values.elastic_tensor_pa.unwrap();
    for load in Load::ALL {
        let v = engine.bond_forces(&s, 0, load, None).unwrap();
        let net = &v.cemented.network;
        let (sigma, skew) = mechanics::stress(net, &v.cemented.forces);
        let sigma_pa = sigma.map(|x| v.scales.modulus_pa(x));
        let e = load.voigt();
        let want: [f64; 6] = std::array::from_fn(|m| (0..6).map(|n| c[m][n] * e[n]).sum());
        let scale = want.iter().fold(0.0f64, |a, x| a.max(x.abs()));
        for m in 0..6 {
            assert!(
                (sigma_pa[m] - want[m]).abs() <= 1e-7 * scale,
                "{load:?} σ_{m}: forces {} vs C·ε {}",
                sigma_pa[m],
                want[m]
            );
        }
        assert!(skew < 1e-7, "{load:?}: antisymmetric part {skew:e}");
        let conj = load.conjugate(&want);
        assert!((v.cemented.stats.load_stress_pa - conj).abs() <= 1e-7 * conj.abs());
    }
    // The isotropic load's conjugate stress is the pressure, which the isotropic projection
    // reads as K up to the tensor's anisotropy.
    let v = engine.bond_forces(&s, 0, Load::Isotropic, None).unwrap();
    let k = r.values.bulk_pa.unwrap();
    let rel = (v.cemented.stats.load_stress_pa - k).abs() / k;
    assert!(
        rel < 0.1,
        "p = {} vs K = {k}",
        v.cemented.stats.load_stress_pa
    );
}

#[test]
fn the_forces_balance_at_every_grain_to_the_solver_residual() {
    let mut engine = Engine::new();
    for load in [Load::Isotropic, Load::Shear] {
        let (_, v) = default_forces(&mut engine, load);
        let net = &v.cemented.network;
        let b = load_rhs_norm(net, load);
        let g = mechanics::grain_balance(net, &v.cemented.forces);
        let residual = norm6(&g);
        assert!(
            residual <= 10.0 * TOL * b,
            "{load:?}: ‖net force‖ {residual:e} vs ‖b‖ {b:e}"
        );
        // Grains off the network carry nothing.
        for (k, gk) in g.iter().enumerate() {
            if !net.kept[k] {
                assert_eq!(*gk, [0.0; 6]);
            }
        }
        // The check can fail: the affine forces (the grain motions dropped) do not balance.
        let mut sol = solve(net, &opts(Method::Pcg), None, None).unwrap();
        for x in sol.x.iter_mut() {
            *x = [0.0; 36];
        }
        let affine = mechanics::bond_forces(net, &sol, load).unwrap();
        let off = norm6(&mechanics::grain_balance(net, &affine));
        assert!(off > 0.1 * b, "{load:?}: affine imbalance {off:e} vs {b:e}");
        assert!(v.cemented.stats.max_imbalance < 1e-6);
        // The uncemented contacts balance too.
        let u = v
            .uncemented
            .as_ref()
            .expect("the default scenario has K0, G0");
        let bu = load_rhs_norm(&u.network, load);
        let ru = norm6(&mechanics::grain_balance(&u.network, &u.forces));
        assert!(
            ru <= 10.0 * TOL * bu,
            "uncemented {load:?}: {ru:e} vs {bu:e}"
        );
    }
}

fn opts(method: Method) -> SolveOptions {
    SolveOptions {
        method,
        tol: TOL,
        ..SolveOptions::default()
    }
}

/// The forces are unique although the grain motions are not (rigid translations, floppy
/// spins): the direct solver's solution gives the same forces as PCG's.
#[test]
fn direct_and_iterative_solutions_give_the_same_forces() {
    let mut engine = Engine::new();
    let (_, v) = default_forces(&mut engine, Load::Shear);
    let net = &v.cemented.network;
    let direct = solve(net, &opts(Method::Direct), None, None).unwrap();
    let fd = mechanics::bond_forces(net, &direct, Load::Shear).unwrap();
    let scale = v
        .cemented
        .forces
        .iter()
        .map(|f| f.f_n.abs())
        .fold(0.0, f64::max);
    for (a, b) in v.cemented.forces.iter().zip(&fd) {
        let d = (a.f_n - b.f_n).abs() + (a.f_t_norm() - b.f_t_norm()).abs();
        assert!(d <= 1e-6 * scale, "{a:?} vs {b:?}");
    }
}

/// A simple cubic lattice of spacing s, 3 cells a side (bonds along x, y, z, across the
/// periodic boundary too), with stiffnesses (k_n, k_t, k_r, k_p).
fn simple_cubic(s: f64, k: (f64, f64, f64, f64)) -> BondNetwork {
    let m = 3usize;
    let id = |x: usize, y: usize, z: usize| ((x % m) * m + y % m) * m + z % m;
    let mut bonds = Vec::new();
    for x in 0..m {
        for y in 0..m {
            for z in 0..m {
                for (d, to) in [
                    (0, id(x + 1, y, z)),
                    (1, id(x, y + 1, z)),
                    (2, id(x, y, z + 1)),
                ] {
                    let from = id(x, y, z);
                    let mut branch = [0.0; 3];
                    branch[d] = s;
                    // Keep i < j, reversing the branch vector with the pair.
                    let (i, j, br) = if from < to {
                        (from, to, branch)
                    } else {
                        (to, from, branch.map(|v| -v))
                    };
                    bonds.push(Bond {
                        i: i as u32,
                        j: j as u32,
                        branch: br,
                        geometry: cempack::bond::BondGeometry::Gap { h_m: s - 2.0 },
                        a: 0.2,
                        kn: k.0,
                        kt: k.1,
                        kr: k.2,
                        kp: k.3,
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

/// On a simple cubic lattice the response is affine (every grain is a centre of inversion
/// symmetry), so the forces are known in closed form: under isotropic compression every
/// bond carries f_n = k_n s/3 and nothing else; under the unit shear γ_xy = 1 the x and y
/// bonds carry the tangential force k_t s/2 and the z bonds nothing.
#[test]
fn a_simple_cubic_lattice_carries_the_analytic_forces() {
    let (s, kn, kt) = (2.1, 0.3, 0.17);
    let net = simple_cubic(s, (kn, kt, 0.01, 0.02));
    let sol = solve(&net, &opts(Method::Pcg), None, None).unwrap();
    let iso = mechanics::bond_forces(&net, &sol, Load::Isotropic).unwrap();
    for f in &iso {
        assert!((f.f_n - kn * s / 3.0).abs() < 1e-9, "{f:?}");
        assert!(f.f_t_norm() < 1e-9 && f.twist.abs() < 1e-9 && f.roll_norm() < 1e-9);
    }
    let shear = mechanics::bond_forces(&net, &sol, Load::Voigt(5)).unwrap();
    for (b, f) in net.bonds.iter().zip(&shear) {
        assert!(f.f_n.abs() < 1e-9, "{f:?}");
        let want = if b.branch[2] != 0.0 {
            0.0
        } else {
            kt * s / 2.0
        };
        assert!((f.f_t_norm() - want).abs() < 1e-9, "{b:?}: {f:?}");
    }
    let scales = cempack::units::Scales {
        radius_m: 1.0,
        e_tilde_pa: 1.0,
    };
    let st = mechanics::ForceStats::of(&net, &iso, Load::Isotropic, &scales);
    assert_eq!(st.n_bonds, 81);
    assert_eq!(st.tension_fraction, 0.0);
    assert!(
        (st.top10_share - 8.0 / 81.0).abs() < 1e-12,
        "{}",
        st.top10_share
    );
    assert!((st.max_f_n_over_mean - 1.0).abs() < 1e-9);
    // K = (C11 + 2 C12)/3 = k_n/(3 s).
    assert!((st.load_stress_pa - kn / (3.0 * s)).abs() < 1e-9);
    assert_eq!(st.f_n_histogram.counts.iter().sum::<usize>(), 81);
    let forces: Vec<BondForce> = iso
        .iter()
        .map(|f| BondForce { f_n: -f.f_n, ..*f })
        .collect();
    let st = mechanics::ForceStats::of(&net, &forces, Load::Isotropic, &scales);
    assert_eq!(st.tension_fraction, 1.0);
}

#[test]
fn a_report_asked_for_bond_forces_carries_their_statistics() {
    let mut engine = Engine::new();
    engine.set_bond_forces(Some(Load::Shear));
    let s = Scenario::default();
    let r = engine
        .evaluate(&s, Fidelity::OneSample { tol: s.tol }, None)
        .unwrap();
    let f = r.bond_forces.as_ref().expect("asked for");
    assert_eq!(f.load, "shear");
    assert_eq!(f.force_unit, "N per unit strain");
    let c = &f.cemented;
    assert_eq!(c.n_bonds, r.values.network.n_bonds.value() as usize);
    assert!(c.tension_fraction > 0.0 && c.tension_fraction < 1.0);
    assert!(c.top10_share > 0.1 && c.top10_share < 1.0);
    let u = f
        .uncemented
        .as_ref()
        .expect("uncemented reference on by default");
    assert!(u.n_bonds > 0);
    // Without the request, or at the instant fidelity, or over several samples: none, or
    // refused with the reason.
    assert!(
        Engine::new()
            .evaluate(&s, Fidelity::OneSample { tol: s.tol }, None)
            .unwrap()
            .bond_forces
            .is_none()
    );
    let e = engine.evaluate(&s, Fidelity::Instant, None).unwrap_err();
    assert!(e.to_string().contains("instant"), "{e}");
    let st = Scenario {
        source: cempack::scenario::PackSource::State(5),
        samples: cempack::scenario::Samples::All,
        ..Scenario::default()
    };
    let e = engine
        .evaluate(&st, Fidelity::AllSamples { tol: 1e-6 }, None)
        .unwrap_err();
    assert!(e.to_string().contains("one sample"), "{e}");
}
