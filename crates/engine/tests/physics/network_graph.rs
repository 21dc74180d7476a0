//! Pruning (section 3.2), network counts (z, z*, x₁, eq. 17), the statistics of bond
//! stiffnesses, and the uncemented reference network, on graphs and packs built by hand.

use cempack_engine::bond::BondGeometry;
use cempack_engine::material::Materials;
use cempack_engine::network::prune::{prune, removed_fraction};
use cempack_engine::network::stats::{Distribution, Histogram};
use cempack_engine::network::{Bond, BondNetwork, contact_network};
use cempack_engine::pack::{Contact, Pack, PackMeta};

#[test]
fn rattlers_are_peeled_until_every_grain_has_two_bonds() {
    // A square 0-1-2-3 with a chain 3-4-5 hanging off it: the chain goes, one grain at a
    // time (4 has two bonds until 5 is removed).
    let e = [(0, 1), (1, 2), (2, 3), (3, 0), (3, 4), (4, 5)];
    assert_eq!(prune(6, &e), [true, true, true, true, false, false]);
    // A grain with one bond is removed even when its neighbour stays.
    let e = [(0, 1), (1, 2), (2, 0), (0, 3)];
    assert_eq!(prune(4, &e), [true, true, true, false]);
    // Isolated grains and an empty graph.
    assert_eq!(prune(3, &[]), [false, false, false]);
    assert!(prune(0, &[]).is_empty());
    // A double bond between two grains is two bonds each: they stay.
    assert_eq!(prune(2, &[(0, 1), (0, 1)]), [true, true]);
}

#[test]
fn the_largest_cluster_is_kept_and_ties_go_to_the_lowest_index() {
    // Triangle 4-5-6 (3 grains) and square 0-1-2-3 (4 grains): the square.
    let e = [(4, 5), (5, 6), (6, 4), (0, 1), (1, 2), (2, 3), (3, 0)];
    assert_eq!(prune(7, &e), [true, true, true, true, false, false, false]);
    // Two triangles: the one holding grain 0 wins whichever comes first in the list.
    let e = [(3, 4), (4, 5), (5, 3), (0, 1), (1, 2), (2, 0)];
    assert_eq!(prune(6, &e), [true, true, true, false, false, false]);
    let e = [(1, 4), (4, 5), (5, 1), (0, 2), (2, 3), (3, 0)];
    assert_eq!(prune(6, &e), [true, false, true, true, false, false]);
    // Two triangles joined by one edge form one cluster of six.
    let e = [(0, 1), (1, 2), (2, 0), (3, 4), (4, 5), (5, 3), (2, 3)];
    assert!(prune(6, &e).iter().all(|&k| k));
    // A larger cluster found after a smaller one replaces it.
    let e = [
        (0, 1),
        (1, 2),
        (2, 0),
        (3, 4),
        (4, 5),
        (5, 6),
        (6, 3),
        (3, 5),
    ];
    assert_eq!(prune(7, &e), [false, false, false, true, true, true, true]);
}

#[test]
fn removed_fraction_counts_the_pruned_grains() {
    assert_eq!(removed_fraction(&[true, false, false, true]), 0.5);
    assert_eq!(removed_fraction(&[true, true, true]), 0.0);
    assert_eq!(removed_fraction(&[false; 4]), 1.0);
    assert_eq!(removed_fraction(&[true, false, false, false, false]), 0.8);
    assert_eq!(removed_fraction(&[]), 0.0);
}

fn bond(i: u32, j: u32, len: f64, kn: f64, kt: f64, a: f64) -> Bond {
    Bond {
        i,
        j,
        branch: [0.0, len, 0.0],
        geometry: BondGeometry::Gap { h_m: len - 2.0 },
        a,
        kn,
        kt,
        kr: 0.0,
        kp: 0.0,
        f_n: 0.0,
        f_t: [0.0; 3],
        extrapolated: false,
    }
}

#[test]
fn coordination_numbers_over_all_and_kept_grains() {
    // 5 grains, 4 kept, 3 bonds: z = 6/5, z* = 6/4, x₁ = 1/5.
    let mut net = BondNetwork {
        n_grains: 5,
        cell: 4.0,
        kept: vec![true, true, false, true, true],
        bonds: vec![
            bond(0, 1, 2.0, 0.1, 0.05, 0.2),
            bond(1, 3, 2.0, 0.1, 0.05, 0.2),
            bond(3, 4, 2.0, 0.1, 0.05, 0.3),
        ],
    };
    assert_eq!(net.n_kept(), 4);
    assert_eq!(net.z(), 1.2);
    assert_eq!(net.z_star(), 1.5);
    assert!((net.x1() - 0.2).abs() < 1e-15);
    assert_eq!(net.volume(), 64.0);
    // c0 sets the angular stiffnesses k_r = c0 a² k_n, k_p = c0 a² k_t.
    net.set_c0(2.0);
    assert!((net.bonds[2].kr - 2.0 * 0.09 * 0.1).abs() < 1e-16);
    assert!((net.bonds[2].kp - 2.0 * 0.09 * 0.05).abs() < 1e-16);
    // Degenerate networks give 0, not NaN.
    let empty = BondNetwork {
        n_grains: 0,
        cell: 4.0,
        kept: vec![],
        bonds: vec![],
    };
    assert_eq!(
        (empty.z(), empty.z_star(), empty.x1(), empty.n_kept()),
        (0.0, 0.0, 0.0, 0)
    );
    let none_kept = BondNetwork {
        n_grains: 3,
        cell: 4.0,
        kept: vec![false; 3],
        bonds: vec![],
    };
    assert_eq!((none_kept.z_star(), none_kept.x1()), (0.0, 1.0));
}

#[test]
fn histogram_bins_from_min_to_max() {
    let h = Histogram::of([0.0, 1.0, 2.0, 3.0, 4.0, 10.0].into_iter(), 5);
    assert_eq!((h.lo, h.hi), (0.0, 10.0));
    assert_eq!(h.counts, [2, 2, 1, 0, 1]);
    // Values on an inner edge go up, the maximum into the last bin.
    let h = Histogram::of([1.0, 2.0, 3.0].into_iter(), 2);
    assert_eq!(h.counts, [1, 2]);
    let h = Histogram::of([5.0, 5.0, 5.0].into_iter(), 4);
    assert_eq!((h.lo, h.hi, h.counts.clone()), (5.0, 5.0, vec![3, 0, 0, 0]));
    let h = Histogram::of(std::iter::empty(), 3);
    assert_eq!((h.lo, h.hi, h.counts.clone()), (0.0, 0.0, vec![0, 0, 0]));
    let h = Histogram::of([-3.0, -1.0, 1.0, 3.0].into_iter(), 4);
    assert_eq!(h.counts, [1, 1, 1, 1]);
    assert_eq!(Histogram::of([1.0, 2.0].into_iter(), 0).counts, [2]);
}

#[test]
fn distribution_is_mean_population_std_and_range() {
    let d = Distribution::of([1.0, 2.0, 3.0, 6.0].into_iter());
    assert_eq!(d.mean, 3.0);
    assert!((d.std - (14.0f64 / 4.0).sqrt()).abs() < 1e-15);
    assert_eq!((d.min, d.max), (1.0, 6.0));
    assert_eq!(d.histogram.counts.len(), 20);
    assert_eq!(d.histogram.counts.iter().sum::<usize>(), 4);
    let d = Distribution::of(std::iter::empty());
    assert_eq!((d.mean, d.std), (0.0, 0.0));
}

fn meta() -> PackMeta {
    PackMeta {
        protocol: "test".into(),
        pressure_pa: 1e5,
        radius_m: 5e-5,
        grain: Materials::HYDRATE.grain,
        friction_assembly: 0.0,
        friction_final: 0.0,
        seed: 0,
        generator: "hand".into(),
        source: "hand".into(),
    }
}

#[test]
fn uncemented_reference_uses_hertz_mindlin_on_loaded_contacts() {
    // Four grains on a square ring of touching spheres; a fifth grain touching two of them
    // without force (its contacts carry nothing: no bonds, so it is pruned), and a sixth on a
    // loaded dangling contact (pruned too).
    let s = 2.0;
    let pack = Pack {
        cell: 20.0,
        positions: vec![
            [5.0, 5.0, 5.0],
            [5.0 + s, 5.0, 5.0],
            [5.0 + s, 5.0 + s, 5.0],
            [5.0, 5.0 + s, 5.0],
            [6.0, 5.0, 5.0 + 3f64.sqrt()],
            [5.0 - s, 5.0, 5.0],
        ],
        contacts: vec![
            Contact {
                i: 0,
                j: 1,
                f_n: 1e-6,
                f_t: [0.0, 2e-7, 0.0],
            },
            Contact {
                i: 1,
                j: 2,
                f_n: 2e-6,
                f_t: [0.0; 3],
            },
            Contact {
                i: 2,
                j: 3,
                f_n: 3e-6,
                f_t: [0.0; 3],
            },
            Contact {
                i: 0,
                j: 3,
                f_n: 4e-6,
                f_t: [0.0; 3],
            },
            Contact {
                i: 0,
                j: 4,
                f_n: 0.0,
                f_t: [0.0; 3],
            },
            Contact {
                i: 1,
                j: 4,
                f_n: 0.0,
                f_t: [0.0; 3],
            },
            Contact {
                i: 0,
                j: 5,
                f_n: 5e-6,
                f_t: [0.0; 3],
            },
        ],
        meta: meta(),
    };
    let m = Materials::HYDRATE;
    let net = contact_network(&pack, &m);
    assert_eq!(net.kept, [true, true, true, true, false, false]);
    assert_eq!((net.n_grains, net.cell), (6, 20.0));
    assert_eq!(net.bonds.len(), 4);
    for (b, f) in net.bonds.iter().zip([1e-6, 2e-6, 3e-6, 4e-6]) {
        let r = (0.75f64 * f).cbrt();
        assert!((b.kn - r).abs() < 1e-15 && (b.a - r).abs() < 1e-15);
        assert!((b.kt - m.e_star_over_e_tilde() * r).abs() < 1e-15);
        assert_eq!((b.kr, b.kp, b.f_n), (0.0, 0.0, f));
        assert_eq!(b.geometry, BondGeometry::Contact { b: r });
        assert!((b.branch.iter().map(|x| x * x).sum::<f64>() - 4.0).abs() < 1e-12);
    }
    assert_eq!(net.bonds[0].f_t, [0.0, 2e-7, 0.0]);
    assert_eq!(net.bonds[2].branch, [-2.0, 0.0, 0.0]);
}
