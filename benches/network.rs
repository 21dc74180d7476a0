//! Speed of pack loading, neighbour search and network building (N = 4000, default pack).
//! Run: `nice -n 10 cargo bench --bench network`.

use cempack::bond::fit::FitModel;
use cempack::material::Materials;
use cempack::network::{Morphology, NetworkBuilder};
use cempack::{assets, pack};
use criterion::{Criterion, criterion_group, criterion_main};
use std::hint::black_box;

fn pack_io(c: &mut Criterion) {
    let dir = tempfile::tempdir().unwrap();
    let path = dir.path().join("default.cpk");
    let p = assets::default_pack();
    pack::save(&p, &path).unwrap();
    c.bench_function("load 4000-grain .cpk (read + decode + validate)", |b| {
        b.iter(|| black_box(pack::load(&path).unwrap()))
    });
    c.bench_function("neighbour list, cap 0.2 d", |b| {
        b.iter(|| black_box(pack::NeighborList::build(&p, 0.4).unwrap()))
    });
}

fn network(c: &mut Criterion) {
    let p = assets::default_pack();
    let nl = pack::NeighborList::build(&p, 0.4).unwrap();
    let mut nb = NetworkBuilder::new(&p, &nl).unwrap();
    let m = Materials::HYDRATE;
    let stiff = Materials::stiff_cement();
    let (b1, b2) = (
        Morphology::Bridging {
            alpha: 0.2,
            h0_d: 0.01,
        },
        Morphology::Bridging {
            alpha: 0.2,
            h0_d: 0.02,
        },
    );
    let mut flip = false;
    c.bench_function(
        "rebuild: h0 changes (bridging α 0.2, h0 0.01/0.02 d)",
        |b| {
            b.iter(|| {
                flip = !flip;
                black_box(
                    nb.build(if flip { b1 } else { b2 }, &m, &FitModel, 1.0)
                        .unwrap(),
                )
            })
        },
    );
    let (c1, c2) = (
        Morphology::Coating { delta: 0.01 },
        Morphology::Coating { delta: 0.02 },
    );
    c.bench_function("rebuild: Δ changes (coating 0.01/0.02 R)", |b| {
        b.iter(|| {
            flip = !flip;
            black_box(
                nb.build(if flip { c1 } else { c2 }, &m, &FitModel, 1.0)
                    .unwrap(),
            )
        })
    });
    nb.build(b1, &m, &FitModel, 1.0).unwrap();
    c.bench_function("update: materials change only (same topology)", |b| {
        b.iter(|| {
            flip = !flip;
            black_box(
                nb.build(b1, if flip { &m } else { &stiff }, &FitModel, 1.0)
                    .unwrap(),
            )
        })
    });
    c.bench_function("builder setup (contact map, x0, B.3 fit)", |b| {
        b.iter(|| black_box(NetworkBuilder::new(&p, &nl).unwrap()))
    });
}

criterion_group!(benches, pack_io, network);
criterion_main!(benches);
