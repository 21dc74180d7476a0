//! Slab bonds in a network: one bond's normal and tangential problems share its meshes
//! without changing a bit, and a slab network build stops soon after its cancel flag rises.

use cempack::Error;
use cempack::bond::slab::SlabModel;
use cempack::bond::{BondModel, BondModelKind, Shape};
use cempack::scenario::{Engine, Fidelity, Scenario};
use std::sync::Arc;
use std::sync::atomic::{AtomicBool, Ordering};
use std::time::{Duration, Instant};

#[test]
fn slab_ratios_of_one_bond_equal_its_two_problems_solved_apart() {
    let m = SlabModel::default();
    for shape in [
        Shape::Delta(0.3),
        Shape::Delta(0.0),
        Shape::Delta(1.0),
        Shape::Gamma(0.05),
    ] {
        let (bn, bt) = (0.7, 2.1);
        let (n, t) = m.ratios(bn, bt, shape);
        let (n0, t0) = (m.normal_ratio(bn, shape), m.tangential_ratio(bt, shape));
        assert_eq!(n.value.to_bits(), n0.value.to_bits(), "{shape:?}");
        assert_eq!(t.value.to_bits(), t0.value.to_bits(), "{shape:?}");
        assert_eq!(
            (n.extrapolated, t.extrapolated),
            (n0.extrapolated, t0.extrapolated)
        );
    }
    // Outside the validated β range the flag follows each β on its own.
    let (n, t) = m.ratios(1.0, 500.0, Shape::Delta(0.5));
    assert!(!n.extrapolated && t.extrapolated);
}

/// The instant level solves nothing, so the bond stiffnesses are the only place where a
/// slab evaluation can see its flag: without that check this returns the network after
/// the whole slab build (seconds), not `Cancelled`.
#[test]
fn a_slab_network_build_stops_within_a_batch_of_bonds_after_cancel() {
    let mut e = Engine::new();
    let s = Scenario::default();
    // Pack, neighbour list and geometry cached first: the slab build is all that is left.
    e.evaluate(&s, Fidelity::Instant, None).unwrap();
    let slab = Scenario {
        model: BondModelKind::Slab,
        ..s
    };
    let flag = Arc::new(AtomicBool::new(false));
    let f2 = Arc::clone(&flag);
    let t0 = Instant::now();
    let run = std::thread::spawn(move || {
        let r = e.evaluate(&slab, Fidelity::Instant, Some(&f2));
        (r, Instant::now())
    });
    std::thread::sleep(Duration::from_millis(50));
    let raised = Instant::now();
    flag.store(true, Ordering::Relaxed);
    let (r, done) = run.join().unwrap();
    let after = done.saturating_duration_since(raised);
    println!(
        "slab build cancelled after {:.0} ms, {:.0} ms after the flag rose",
        (done - t0).as_secs_f64() * 1e3,
        after.as_secs_f64() * 1e3
    );
    assert!(
        matches!(r, Err(Error::Cancelled)),
        "{:?}",
        r.map(|r| r.values.network.n_bonds)
    );
    // A batch is 64 bonds (milliseconds); a second (on an idle machine) leaves room.
    let limit = crate::busy::bound(Duration::from_secs(1));
    assert!(after < limit, "{after:?} (limit {limit:?})");
}
