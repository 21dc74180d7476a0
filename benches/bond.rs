//! Bond-model speed: ns per bond for fit and table, µs per slab solve at 1e-3 / 1e-4 / 1e-5,
//! and the table's max error against the slab. Run: `cargo bench --bench bond`.

use cempack::bond::fit::FitModel;
use cempack::bond::slab::SlabModel;
use cempack::bond::table::{TABLE_BETA_MAX, TableModel};
use cempack::bond::{BondGeometry, BondModel, Shape, bond_stiffness};
use cempack::material::Materials;
use criterion::{BatchSize, Criterion, Throughput, criterion_group, criterion_main};
use rand::{RngExt, SeedableRng};
use rand_chacha::ChaCha8Rng;
use std::hint::black_box;
use std::time::Duration;

/// 20 000 bonds like a bridging network: α 0.06–0.6, 70 % gaps (h_m up to 0.2 R), 30 % contacts.
fn bonds() -> Vec<(f64, BondGeometry)> {
    let mut rng = ChaCha8Rng::seed_from_u64(20_000);
    (0..20_000)
        .map(|i| {
            let a = rng.random_range(0.06..0.6);
            let g = if i % 10 < 7 {
                BondGeometry::Gap {
                    h_m: rng.random_range(0.0..0.2),
                }
            } else {
                BondGeometry::Contact {
                    b: rng.random_range(0.0..0.05),
                }
            };
            (a, g)
        })
        .collect()
}

fn table_max_error() {
    let table = TableModel::shared();
    let slab = table.slab();
    let mut rng = ChaCha8Rng::seed_from_u64(3);
    let (mut worst, mut sum) = (0.0f64, 0.0);
    let n = 4000;
    for k in 0..n {
        let beta = (rng.random::<f64>() * TABLE_BETA_MAX.ln_1p()).exp_m1();
        let shape = if k % 2 == 0 {
            Shape::Gamma(10f64.powf(rng.random_range(-4.0..3.0)))
        } else {
            Shape::Delta(rng.random::<f64>())
        };
        let e = (table.ratio(beta, shape).value / slab.ratio(beta, shape) - 1.0).abs();
        worst = worst.max(e);
        sum += e;
    }
    println!(
        "table vs slab over {n} random (β ≤ {TABLE_BETA_MAX}, γ ∈ [1e-4, 1e3] or δ ∈ [0, 1]): max rel. error {worst:.2e}, mean {:.2e}",
        sum / n as f64
    );
}

fn bench(c: &mut Criterion) {
    table_max_error();
    let m = Materials::HYDRATE;
    let net = bonds();
    let t0 = std::time::Instant::now();
    let table = TableModel::shared();
    println!(
        "table build (first use in this process, includes slab solves): {:?}",
        t0.elapsed()
    );
    let mut g = c.benchmark_group("bond per bond (20 000 bonds)");
    g.throughput(Throughput::Elements(net.len() as u64));
    g.measurement_time(Duration::from_secs(3)).sample_size(20);
    for (name, model) in [
        ("fit", &FitModel as &dyn BondModel),
        ("table", table.as_ref()),
    ] {
        g.bench_function(name, |b| {
            b.iter(|| {
                let mut s = 0.0;
                for &(a, geo) in &net {
                    s += bond_stiffness(model, &m, a, geo, 1.0).kn;
                }
                black_box(s)
            })
        });
    }
    g.finish();
    let mut g = c.benchmark_group("slab solve");
    g.measurement_time(Duration::from_secs(3)).sample_size(20);
    let mut rng = ChaCha8Rng::seed_from_u64(9);
    for tol in [1e-3, 1e-4, 1e-5] {
        let slab = SlabModel::with_tolerance(tol);
        for (kind, shape, rings) in [
            ("gap", Shape::Gamma(0.05), slab.rings),
            ("contact", Shape::Delta(0.3), slab.contact_rings),
        ] {
            g.bench_function(format!("{kind} tol {tol:e} ({rings} rings)"), |b| {
                b.iter_batched(
                    || rng.random_range(0.5..30.0),
                    |beta| black_box(slab.ratio(beta, shape)),
                    BatchSize::SmallInput,
                )
            });
        }
    }
    g.finish();
}

criterion_group!(benches, bench);
criterion_main!(benches);
