//! Energy conservation without damping or friction: a dense elastic gas of Hertz spheres in
//! a fixed periodic cell keeps KE + elastic energy to O(dt²).

use cempack::dem::contact::ContactLaw;
use cempack::dem::run::granular_gas;

#[test]
fn undamped_frictionless_gas_conserves_energy() {
    let law = ContactLaw::glass(0.0, 0.0);
    let mut s = granular_gas(200, 0.35, 1e-2, 7, law).unwrap();
    // Impacts at v ~ 1e-2 R/τ last about 8 τ (Hertz): dt = 0.02 τ resolves them finely.
    s.dt = 0.02;
    s.compute_forces();
    let e0 = s.kinetic_energy() + s.elastic_energy();
    let mut max_dev: f64 = 0.0;
    let mut collided = false;
    for _ in 0..20000 {
        s.step();
        collided |= s.obs.contacts > 0;
        let e = s.kinetic_energy() + s.elastic_energy();
        max_dev = max_dev.max((e / e0 - 1.0).abs());
    }
    assert!(collided, "no collision happened");
    // Velocity Verlet: energy error O(dt²) during contacts, bounded, no drift.
    assert!(max_dev < 1e-4, "energy deviation {max_dev}");
}
