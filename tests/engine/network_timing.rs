//! Timings of the N = 4000 paths (ignored: a benchmark measures, a test asserts nothing about
//! time). Prints the minimum, median and 90th percentile of the wall time: on a loaded machine
//! the minimum is the best estimate of the unloaded cost.
//! Run: `cargo test --release --test engine network_timing -- --ignored --nocapture`.

use cempack::bond::fit::FitModel;
use cempack::material::Materials;
use cempack::network::{Morphology, NetworkBuilder};
use cempack::{assets, pack};
use std::time::Instant;

fn time(label: &str, reps: usize, mut f: impl FnMut(usize)) {
    let mut wall = Vec::new();
    for k in 0..reps {
        let t = Instant::now();
        f(k);
        wall.push(t.elapsed().as_secs_f64() * 1e3);
    }
    wall.sort_by(f64::total_cmp);
    let (lo, med, p90) = (wall[0], wall[wall.len() / 2], wall[wall.len() * 9 / 10]);
    println!("{label:<48} min {lo:7.3} ms   median {med:7.3} ms   p90 {p90:7.3} ms");
}

#[test]
#[ignore]
fn timings_n4000() {
    let dir = tempfile::tempdir().unwrap();
    let path = dir.path().join("d.cpk");
    let p = assets::default_pack();
    pack::save(&p, &path).unwrap();
    time("load .cpk (read + decode + validate)", 60, |_| {
        std::hint::black_box(pack::load(&path).unwrap());
    });
    time("neighbour list (cap 0.2 d)", 60, |_| {
        std::hint::black_box(pack::NeighborList::build(&p, 0.4).unwrap());
    });
    let nl = pack::NeighborList::build(&p, 0.4).unwrap();
    time("builder setup", 30, |_| {
        std::hint::black_box(NetworkBuilder::new(&p, &nl).unwrap());
    });
    let mut nb = NetworkBuilder::new(&p, &nl).unwrap();
    let (m, s) = (Materials::HYDRATE, Materials::stiff_cement());
    let h = |k: usize| Morphology::Bridging {
        alpha: 0.2,
        h0_d: if k.is_multiple_of(2) { 0.01 } else { 0.02 },
    };
    time(
        "rebuild: h0 changes (α 0.2, h0 0.01 ↔ 0.02 d)",
        100,
        |k| {
            std::hint::black_box(nb.build(h(k), &m, &FitModel, 1.0).unwrap());
        },
    );
    let d = |k: usize| Morphology::Coating {
        delta: if k.is_multiple_of(2) { 0.01 } else { 0.02 },
    };
    time("rebuild: Δ changes (0.01 ↔ 0.02 R)", 100, |k| {
        std::hint::black_box(nb.build(d(k), &m, &FitModel, 1.0).unwrap());
    });
    nb.build(h(0), &m, &FitModel, 1.0).unwrap();
    time("update: materials only (same topology)", 100, |k| {
        let mat = if k.is_multiple_of(2) { &m } else { &s };
        std::hint::black_box(nb.build(h(0), mat, &FitModel, 1.0).unwrap());
    });
}
