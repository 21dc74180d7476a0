//! Contact law of the DEM: two-sphere collisions (Hertz law, restitution), a resting pair
//! under load, the Mindlin stiffness and the Coulomb cap.

use cempack::dem::contact::{ContactLaw, HERTZ_K, History, PairState, contact_radius, hertz_force};
use cempack::dem::sim::Sim;

const L: f64 = 20.0;

/// Two spheres approaching along x at relative speed `v` (R/τ), gap 0.1 R.
fn pair(law: ContactLaw, v: f64, dt: f64) -> Sim {
    let mut s = Sim::new(L, vec![[9.0, 10.0, 10.0], [11.1, 10.0, 10.0]], law, dt, 0.2);
    s.vel[0] = [0.5 * v, 0.0, 0.0];
    s.vel[1] = [-0.5 * v, 0.0, 0.0];
    s
}

/// Collide; returns (max overlap, contact duration, restitution).
fn collide(law: ContactLaw, v: f64) -> (f64, f64, f64) {
    // Hertz theory for the step: h_max and t_c below.
    let hmax = (5.0 * 0.5 * v * v / (4.0 * HERTZ_K)).powf(0.4);
    let tc = 2.94328 * hmax / v;
    let dt = tc / 400.0;
    let mut s = pair(law, v, dt);
    let (mut hm, mut t_in, mut t_out) = (0.0f64, None, None);
    for _ in 0..(2.0 * 0.1 / v / dt + 4000.0) as usize {
        s.step();
        let h = 2.0 - (s.pos[1][0] - s.pos[0][0]);
        hm = hm.max(h);
        if h > 0.0 && t_in.is_none() {
            t_in = Some(s.time);
        }
        if h <= 0.0 && t_in.is_some() && t_out.is_none() {
            t_out = Some(s.time);
            break;
        }
    }
    let e = (s.vel[1][0] - s.vel[0][0]) / v;
    (hm, t_out.unwrap() - t_in.unwrap(), e)
}

#[test]
fn undamped_collision_follows_hertz_and_is_elastic() {
    let law = ContactLaw::glass(0.0, 0.0);
    for v in [1e-4, 1e-3, 1e-2] {
        let (hm, tc, e) = collide(law, v);
        let hth = (5.0 * 0.5 * v * v / (4.0 * HERTZ_K)).powf(0.4);
        let tth = 2.94328 * hth / v;
        // dt = t_c/400: the discrete maximum and crossing times are within ~1/400 of theory.
        assert!(
            (hm / hth - 1.0).abs() < 3e-3,
            "h_max {hm} vs Hertz {hth} at v {v}"
        );
        assert!(
            (tc / tth - 1.0).abs() < 1e-2,
            "t_c {tc} vs Hertz {tth} at v {v}"
        );
        assert!(
            (e - 1.0).abs() < 1e-3,
            "restitution {e} without damping at v {v}"
        );
    }
}

/// Restitution from the contact law's 1-D equation m* ḧ = −max(F_el(h) − c(h) ḣ, 0) … solved
/// by RK4 with a very fine step (an independent integration of the same law).
fn restitution_ode(zeta: f64, v: f64) -> f64 {
    let (m, k) = (0.5, HERTZ_K);
    let rhs = |h: f64, hd: f64| -> f64 {
        if h <= 0.0 {
            return 0.0;
        }
        let kn = (0.5 * h).sqrt();
        let c = 2.0 * zeta * (m * kn).sqrt();
        -((k * h * h.sqrt()) + c * hd).max(0.0) / m
    };
    let hmax = (5.0 * m * v * v / (4.0 * k)).powf(0.4);
    let dt = 2.94328 * hmax / v / 20000.0;
    let (mut h, mut hd) = (0.0, v);
    loop {
        let (k1h, k1v) = (hd, rhs(h, hd));
        let (k2h, k2v) = (
            hd + 0.5 * dt * k1v,
            rhs(h + 0.5 * dt * k1h, hd + 0.5 * dt * k1v),
        );
        let (k3h, k3v) = (
            hd + 0.5 * dt * k2v,
            rhs(h + 0.5 * dt * k2h, hd + 0.5 * dt * k2v),
        );
        let (k4h, k4v) = (hd + dt * k3v, rhs(h + dt * k3h, hd + dt * k3v));
        h += dt / 6.0 * (k1h + 2.0 * k2h + 2.0 * k3h + k4h);
        hd += dt / 6.0 * (k1v + 2.0 * k2v + 2.0 * k3v + k4v);
        if h <= 0.0 && hd < 0.0 {
            return -hd / v;
        }
    }
}

#[test]
fn damped_restitution_matches_theory_and_is_velocity_independent() {
    for zeta in [0.1, 0.5] {
        let law = ContactLaw::glass(0.0, zeta);
        let e_th = restitution_ode(zeta, 1e-3);
        // Hertz with c ∝ √K_N is scale free: e does not depend on the impact speed.
        let e_th2 = restitution_ode(zeta, 1e-2);
        assert!(
            (e_th / e_th2 - 1.0).abs() < 1e-4,
            "ODE e depends on v: {e_th} {e_th2}"
        );
        assert!(e_th < 1.0 && e_th > 0.0);
        for v in [1e-4, 1e-3, 1e-2] {
            let (_, _, e) = collide(law, v);
            // Discretisation error of velocity Verlet at t_c/400 with velocity-dependent force.
            assert!(
                (e / e_th - 1.0).abs() < 1e-2,
                "ζ {zeta} v {v}: e {e} vs theory {e_th}"
            );
        }
    }
    // Near-critical damping (ζ = 0.98, the default): e ≈ 0.12 for Hertz (not 0: the
    // damping coefficient vanishes with the overlap at the end of the collision).
    let (_, _, e) = collide(ContactLaw::glass(0.0, 0.98), 1e-3);
    let e_th = restitution_ode(0.98, 1e-3);
    assert!((e / e_th - 1.0).abs() < 2e-2, "ζ 0.98: e {e} vs {e_th}");
}

#[test]
fn resting_pair_under_load_has_the_hertz_overlap() {
    let f = 1e-5; // Ẽ_g R², about 100 kPa contact forces
    let law = ContactLaw::glass(0.3, 0.98);
    let mut s = Sim::new(
        L,
        vec![[9.0, 10.0, 10.0], [11.0, 10.0, 10.0]],
        law,
        0.5,
        0.2,
    );
    s.external = Some(vec![[f, 0.0, 0.0], [-f, 0.0, 0.0]]);
    for _ in 0..20000 {
        s.step();
    }
    let h = 2.0 - (s.pos[1][0] - s.pos[0][0]);
    let h_th = (f / HERTZ_K).powf(2.0 / 3.0);
    assert!((h / h_th - 1.0).abs() < 1e-6, "overlap {h} vs Hertz {h_th}");
    // b = (3 F R / (4 Ẽ_g))^(1/3) = √(R h / 2).
    let b = contact_radius(h);
    assert!(
        (b / (0.75 * f).cbrt() - 1.0).abs() < 1e-6,
        "contact radius {b}"
    );
    assert!(
        s.vel[0][0].abs() < 1e-12 && s.vel[1][0].abs() < 1e-12,
        "pair not at rest"
    );
    assert!((s.obs.sum_fn / f - 1.0).abs() < 1e-6);
}

#[test]
fn mindlin_stiffness_and_coulomb_cap() {
    let law = ContactLaw::glass(0.3, 0.0);
    let h = 1e-3;
    let r = [2.0 - h, 0.0, 0.0];
    let st = |vt: f64| PairState {
        r,
        r2: r[0] * r[0],
        dv: [0.0, vt, 0.0],
        wsum: [0.0; 3],
    };
    // One small increment: F_T = −K_T u_T with K_T = 2(1−ν)/(2−ν) K_N, K_N = b.
    let mut hist = History::default();
    let pf = law.force(&st(1e-6), 1.0, &mut hist);
    let kt = 2.0 * 0.7 / 1.7 * contact_radius(h);
    assert!(
        (pf.f[1] / (-kt * 1e-6) - 1.0).abs() < 1e-12,
        "F_T {} vs K_T u {}",
        pf.f[1],
        -kt * 1e-6
    );
    // Keep sliding: |F_T| grows to μ F_N and stays there.
    let fmax = 0.3 * hertz_force(h);
    let mut reached = false;
    for _ in 0..10000 {
        let pf = law.force(&st(1e-6), 1.0, &mut hist);
        let ft = pf.f[1].abs();
        assert!(ft <= fmax * (1.0 + 1e-12), "|F_T| {ft} above μF_N {fmax}");
        reached |= (ft / fmax - 1.0).abs() < 1e-12;
    }
    assert!(reached, "tangential force never reached the Coulomb cap");
    // Unloading: the elastic tangential force is rescaled with K_T when the contact shrinks.
    let mut hist = History::default();
    let _ = law.force(&st(1e-6), 1.0, &mut hist);
    let before = hist.ft[1];
    let r2 = [2.0 - 0.9 * h, 0.0, 0.0];
    let s2 = PairState {
        r: r2,
        r2: r2[0] * r2[0],
        dv: [0.0; 3],
        wsum: [0.0; 3],
    };
    let _ = law.force(&s2, 1.0, &mut hist);
    let ratio = contact_radius(0.9 * h) / contact_radius(h);
    assert!(
        (hist.ft[1] / (before * ratio) - 1.0).abs() < 1e-12,
        "F_T not rescaled on unloading"
    );
}

#[test]
fn tangential_damping_adds_a_viscous_force_under_the_coulomb_cap() {
    // η_t = x_t η_n with η_n = 2ζ√(m* K_N), m* = 1/2 (LAMMPS's Tsuji model with x_γt = x_t).
    let (zeta, xt) = (0.4425, 1.0);
    let mut law = ContactLaw::glass(0.3, zeta);
    law.tangential_damping = xt;
    let h = 1e-3;
    let r = [2.0 - h, 0.0, 0.0];
    let vt = 1e-7;
    let st = PairState {
        r,
        r2: r[0] * r[0],
        dv: [0.0, vt, 0.0],
        wsum: [0.0; 3],
    };
    let dt = 0.5;
    let mut hist = History::default();
    let pf = law.force(&st, dt, &mut hist);
    let kn = contact_radius(h);
    let kt = 2.0 * 0.7 / 1.7 * kn;
    let eta_n = 2.0 * zeta * (0.5 * kn).sqrt();
    let expect = -kt * vt * dt - xt * eta_n * vt;
    assert!(
        (pf.f[1] / expect - 1.0).abs() < 1e-12,
        "F_T {} vs {expect}",
        pf.f[1]
    );
    // The stored elastic part excludes the viscous force.
    assert!((hist.ft[1] / (-kt * vt * dt) - 1.0).abs() < 1e-12);
    // A fast slip: the total (elastic + viscous) is capped at μ F_N.
    let fast = PairState {
        dv: [0.0, 1.0, 0.0],
        ..st
    };
    let mut hist = History::default();
    let pf = law.force(&fast, dt, &mut hist);
    let cap = 0.3 * hertz_force(h);
    assert!(
        (pf.f[1].abs() / cap - 1.0).abs() < 1e-12,
        "|F_T| {} vs μF_N {cap}",
        pf.f[1]
    );
}

#[test]
fn tsuji_damping_equivalent_zeta() {
    // α(e) of Tsuji's fit: 1.2728 at e = 0, ≈ 0 at e = 1; ζ = α √(2/3)/2.
    let z0 = cempack::dem::zeta_of_tsuji(0.0);
    assert!((z0 - 1.2728 * (2.0f64 / 3.0).sqrt() / 2.0).abs() < 1e-12);
    assert!(cempack::dem::zeta_of_tsuji(1.0).abs() < 1e-3);
    // e = 0.05 (the LAMMPS input): α = 1.08397, ζ = 0.44253 (hand evaluation of the polynomial).
    assert!((cempack::dem::zeta_of_tsuji(0.05) - 0.44253).abs() < 1e-4);
}
