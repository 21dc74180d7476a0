//! Neighbour lists: lattices with known counts and gaps, brute force agreement, translation
//! invariance, z(h) non-decreasing.

use cempack::pack::{
    self, NeighborList,
    lattice::{Lattice, lattice_pack},
};

const LATTICES: [Lattice; 3] = [Lattice::Sc, Lattice::Bcc, Lattice::Fcc];

#[test]
fn lattices_have_their_coordination_and_second_shell() {
    for lat in LATTICES {
        // Nearest neighbours at 2.1 R (gap 0.1 R); second shell at 2.1 × ratio.
        let p = lattice_pack(lat, 4, 2.1, [0.3, 0.7, 1.1]).unwrap();
        let nl = NeighborList::build(&p, 2.1 * lat.second_over_first() - 2.0 + 0.05).unwrap();
        let zc = lat.coordination() as f64;
        let g2 = 2.1 * lat.second_over_first() - 2.0;
        assert_eq!(nl.z_at(0.0), 0.0, "{lat:?}: no contacts");
        assert!(
            (nl.z_at(0.1 + 1e-9) - zc).abs() < 1e-12,
            "{lat:?}: z = {}",
            nl.z_at(0.1 + 1e-9)
        );
        // Just below the second shell gap: still only the first shell (h < h0 is strict).
        assert!((nl.z_at(g2 - 1e-9) - zc).abs() < 1e-12);
        let second = match lat {
            Lattice::Sc => 12.0,
            _ => 6.0,
        };
        assert!((nl.z_at(g2 + 1e-9) - zc - second).abs() < 1e-12, "{lat:?}");
        for q in &nl.pairs {
            let r = (q.branch.iter().map(|x| x * x).sum::<f64>()).sqrt();
            assert!((r - 2.0 - q.gap).abs() < 1e-12);
        }
    }
}

#[test]
fn overlapping_lattice_contacts_are_nonpositive_gaps() {
    for lat in LATTICES {
        let p = lattice_pack(lat, 4, 2.0 - 2e-3, [0.0; 3]).unwrap();
        let nl = NeighborList::build(&p, 0.4).unwrap();
        assert_eq!(nl.n_contacts(), p.n() * lat.coordination() / 2);
        assert_eq!(p.contacts.len(), nl.n_contacts());
        assert!((nl.max_overlap() - 2e-3).abs() < 1e-12);
    }
}

/// All pairs by brute force with the minimum image.
fn brute(p: &pack::Pack, cap: f64) -> Vec<(u32, u32)> {
    let mut v = Vec::new();
    for i in 0..p.n() {
        for j in i + 1..p.n() {
            let b = p.branch(i, j);
            if (b.iter().map(|x| x * x).sum::<f64>()).sqrt() - 2.0 < cap {
                v.push((i as u32, j as u32));
            }
        }
    }
    v
}

fn shared() -> pack::Pack {
    cempack::assets::default_pack()
}

#[test]
fn cell_lists_agree_with_brute_force_on_the_default_pack() {
    let p = shared();
    let nl = NeighborList::build(&p, 0.4).unwrap();
    let mut a: Vec<(u32, u32)> = nl.pairs.iter().map(|q| (q.i, q.j)).collect();
    a.sort();
    assert_eq!(a, brute(&p, 0.4));
    assert!(
        nl.pairs.windows(2).all(|w| w[0].gap <= w[1].gap),
        "sorted by gap"
    );
}

#[test]
fn translating_every_grain_changes_no_gap() {
    let p = shared();
    let mut q = p.clone();
    let t = [3.7, -11.2, 25.9];
    for x in &mut q.positions {
        for k in 0..3 {
            x[k] = (x[k] + t[k]).rem_euclid(q.cell);
        }
    }
    let a = NeighborList::build(&p, 0.4).unwrap();
    let b = NeighborList::build(&q, 0.4).unwrap();
    assert_eq!(a.pairs.len(), b.pairs.len());
    for (x, y) in a.pairs.iter().zip(&b.pairs) {
        // Same pair, same gap to round-off of the shifted coordinates (|x| ~ 30 R).
        assert!((x.i, x.j) == (y.i, y.j) || (x.gap - y.gap).abs() < 1e-12);
        assert!((x.gap - y.gap).abs() < 1e-12, "{} vs {}", x.gap, y.gap);
    }
}

#[test]
fn z_of_h_is_non_decreasing() {
    let p = shared();
    let nl = NeighborList::build(&p, 0.4).unwrap();
    let hs: Vec<f64> = (0..=400).map(|k| k as f64 * 1e-3).collect();
    let z = nl.z_curve(&hs);
    assert!(z.windows(2).all(|w| w[1] >= w[0]));
    // z(0) counts the overlapping pairs: the pack's own contact list (the default pack is
    // the DEM state 2; the LAMMPS pack of tests/data has 4.336).
    let zc = 2.0 * p.contacts.len() as f64 / p.n() as f64;
    assert!(
        (z[0] - zc).abs() < 1e-12,
        "z(0) = {} vs contacts {zc}",
        z[0]
    );
    // Paper Fig. 5a: z rises well above z_c by h0 = 0.1 d (0.2 R): ≈ 7–8 for Φ ≈ 0.6.
    assert!(z[200] > 6.5 && z[200] < 9.0, "z(0.1 d) = {}", z[200]);
}

#[test]
fn cell_too_small_for_the_cap_is_an_error() {
    let p = lattice_pack(Lattice::Sc, 2, 2.1, [0.0; 3]).unwrap();
    let e = NeighborList::build(&p, 0.4).unwrap_err().to_string();
    assert!(e.contains("minimum image"), "{e}");
}
