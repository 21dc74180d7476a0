//! Speed of pack loading, neighbour search and network building (N = 4000).
//! Run: `nice -n 10 cargo bench --bench network`.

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

criterion_group!(benches, pack_io);
criterion_main!(benches);
