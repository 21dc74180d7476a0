//! The contact law on four lanes equals the scalar law bit for bit, alone and in the force
//! loop.

use cempack::dem::contact::{ContactLaw, HERTZ_K, History, PairState};
use cempack::dem::forces::{Buffers, Chunks, Ctx, evaluate};
use cempack::dem::lanes::{self, Inputs, LANES, Width};
use cempack::dem::sim::Sim;
use rand::{RngExt, SeedableRng};
use rand_chacha::ChaCha8Rng;

fn unit(rng: &mut ChaCha8Rng) -> [f64; 3] {
    let v: [f64; 3] = std::array::from_fn(|_| rng.random_range(-1.0..1.0));
    let m = (v[0] * v[0] + v[1] * v[1] + v[2] * v[2]).sqrt();
    v.map(|x| x / m)
}

/// One contact of the kind `kind`, each kind taking one branch of the law: 0 apart (h ≤ 0),
/// 1 no stored force, 2 a stored force off the tangent plane (turned) and a growing K_T,
/// 3 a stored force in the plane and a shrinking K_T, 4 a stored force far above the
/// Coulomb cap (sliding).
fn contact(rng: &mut ChaCha8Rng, kind: usize) -> (PairState, History) {
    let n = unit(rng);
    let dist = if kind == 0 {
        rng.random_range(2.0..2.05)
    } else {
        rng.random_range(1.9..2.0)
    };
    let r = n.map(|x| x * dist);
    let small = |rng: &mut ChaCha8Rng| std::array::from_fn(|_| rng.random_range(-0.01..0.01));
    let st = PairState {
        r,
        r2: r[0] * r[0] + r[1] * r[1] + r[2] * r[2],
        dv: small(rng),
        wsum: small(rng),
    };
    let cap = 0.3 * HERTZ_K * (2.0f64 - dist).max(0.0).powf(1.5);
    let t = unit(rng);
    let in_plane = [
        n[1] * t[2] - n[2] * t[1],
        n[2] * t[0] - n[0] * t[2],
        n[0] * t[1] - n[1] * t[0],
    ];
    let hist = match kind {
        1 => History::default(),
        2 => History {
            ft: t.map(|x| x * 0.5 * cap),
            kt: 1e-6,
        },
        3 => History {
            ft: in_plane.map(|x| x * 0.5 * cap),
            kt: 10.0,
        },
        4 => History {
            ft: t.map(|x| x * 10.0 * cap),
            kt: rng.random_range(0.0..0.2),
        },
        _ => History {
            ft: t.map(|x| x * 1e-3),
            kt: 0.1,
        },
    };
    (st, hist)
}

#[test]
fn the_lanes_give_the_scalar_law_bit_for_bit_on_every_branch() {
    let mut rng = ChaCha8Rng::seed_from_u64(7);
    let mut law = ContactLaw::glass(0.3, 0.44);
    law.tangential_damping = 1.0;
    let frictionless = ContactLaw::glass(0.0, 0.44);
    let bits = |v: [f64; 3]| v.map(f64::to_bits);
    let mut checked = 0;
    for batch in 0..400 {
        let law = if batch % 5 == 4 { frictionless } else { law };
        let cs: Vec<_> = (0..LANES)
            .map(|_| {
                let kind = rng.random_range(0..5);
                contact(&mut rng, kind)
            })
            .collect();
        let mut x = Inputs::default();
        for (k, (st, h)) in cs.iter().enumerate() {
            for d in 0..3 {
                x.r[d][k] = st.r[d];
                x.dv[d][k] = st.dv[d];
                x.wsum[d][k] = st.wsum[d];
                x.ft[d][k] = h.ft[d];
            }
            x.r2[k] = st.r2;
            x.kt[k] = h.kt;
        }
        for w in Width::ALL.into_iter().filter(|w| w.available()) {
            let o = lanes::force(w, &law, 0.5, &x);
            for (k, (st, h)) in cs.iter().enumerate() {
                let mut h = *h;
                let pf = law.force(st, 0.5, &mut h);
                let lane = |v: &[[f64; LANES]; 3]| [v[0][k], v[1][k], v[2][k]];
                let what = format!("{} lane {k} of batch {batch}", w.name());
                assert_eq!(bits(lane(&o.f)), bits(pf.f), "force, {what}");
                assert_eq!(bits(lane(&o.torque)), bits(pf.torque), "torque, {what}");
                assert_eq!(o.virial[k].to_bits(), pf.virial.to_bits(), "virial, {what}");
                assert_eq!(o.f_n[k].to_bits(), pf.f_n.to_bits(), "f_n, {what}");
                assert_eq!(bits(lane(&o.ft)), bits(h.ft), "stored force, {what}");
                assert_eq!(o.kt[k].to_bits(), h.kt.to_bits(), "K_T, {what}");
                checked += 1;
            }
        }
    }
    assert!(checked >= 400 * LANES, "{checked} lanes checked");
}

#[test]
fn the_force_loop_gives_the_same_forces_with_the_lanes_and_the_scalar_law() {
    let pack = cempack::pack::load(std::path::Path::new(concat!(
        env!("CARGO_MANIFEST_DIR"),
        "/tests/data/lammps-direct-4000-seed12345.dump"
    )))
    .unwrap();
    let mut law = ContactLaw::glass(0.3, 0.44);
    law.tangential_damping = 1.0;
    let mut sim = Sim::new(pack.cell, pack.positions.clone(), law, 0.5, 0.2);
    let mut rng = ChaCha8Rng::seed_from_u64(3);
    for v in sim.vel.iter_mut().chain(sim.omega.iter_mut()) {
        *v = std::array::from_fn(|_| rng.random_range(-1e-3..1e-3));
    }
    for _ in 0..20 {
        sim.step();
    }
    let n = sim.n();
    let run = |lanes: Option<Width>, k: usize| {
        let mut pairs = sim.pairs.clone();
        let c = Ctx {
            pos: &sim.pos,
            vel: &sim.vel,
            omega: &sim.omega,
            cell: sim.cell,
            rate: 1e-4,
            dt: sim.dt,
            law,
            cohesion: None,
            range2: 4.0,
            lanes,
        };
        let ch = Chunks::new(&pairs, n, k, (pairs.len(), 0, k));
        // What the force arrays held before is dropped.
        let (mut f, mut t) = (vec![[f64::NAN; 3]; n], vec![[1.0; 3]; n]);
        let mut buf = Buffers::default();
        let s = evaluate(&mut pairs, &c, &ch, &mut f, &mut t, &mut buf);
        (
            f,
            t,
            pairs,
            s.virial.to_bits(),
            s.contacts,
            s.sum_fn.to_bits(),
        )
    };
    let scalar = run(None, 1);
    assert!(scalar.4 > 1000, "{} contacts", scalar.4);
    for w in Width::ALL.into_iter().filter(|w| w.available()) {
        for k in [1, 2, 3, 8] {
            let got = run(Some(w), k);
            assert!(
                got == scalar,
                "{} lanes, {k} ranges: not the scalar forces",
                w.name()
            );
        }
    }
}
