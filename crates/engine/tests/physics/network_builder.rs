//! Cementation of packs built by hand (sections 2.6, 3.2): which pairs are bonded, with
//! which radius and geometry, pruning, the statistics of the result, saturations, the
//! topology cache, cancellation and every parameter check.

use cempack_engine::bond::fit::FitModel;
use cempack_engine::bond::{self, BondGeometry, BondModel};
use cempack_engine::material::Materials;
use cempack_engine::network::saturation::{self as sat, bridge_volume, pore_volume};
use cempack_engine::network::{self, Morphology, NetworkBuilder, NetworkStats};
use cempack_engine::pack::lattice::{Lattice, lattice_pack};
use cempack_engine::pack::{NeighborList, Pack};
use std::f64::consts::PI;
use std::sync::atomic::AtomicBool;

const M: Materials = Materials::HYDRATE;

fn close(a: f64, b: f64, rel: f64) -> bool {
    (a - b).abs() <= rel * b.abs()
}

fn bridging(alpha: f64, h0_d: f64) -> Morphology {
    Morphology::Bridging { alpha, h0_d }
}

/// Simple cubic, 4³ grains 2.1 R apart (gap 0.1 R), with grain 21 = (1, 1, 1) moved 0.11 R
/// along x: it overlaps its +x neighbour by 0.01 R (an overlap not in the contact list), is
/// 0.21 R from its −x neighbour and 0.1029 R from the four others.
fn displaced_sc() -> Pack {
    let mut p = lattice_pack(Lattice::Sc, 4, 2.1, [0.5, 0.5, 0.5]).unwrap();
    assert!(p.contacts.is_empty());
    let g = p
        .positions
        .iter()
        .position(|x| {
            (x[0] - 2.6).abs() < 1e-9 && (x[1] - 2.6).abs() < 1e-9 && (x[2] - 2.6).abs() < 1e-9
        })
        .unwrap();
    p.positions[g][0] += 0.11;
    p
}

fn builder(p: &Pack) -> NetworkBuilder {
    NetworkBuilder::new(p, &NeighborList::build(p, 0.4).unwrap()).unwrap()
}

/// Stats with the wall time zeroed (for comparisons).
fn timeless(mut s: NetworkStats) -> NetworkStats {
    s.time_ms = 0.0;
    s
}

#[test]
fn bridging_bonds_pairs_closer_than_h0_and_prunes_the_rattler() {
    let p = displaced_sc();
    let mut b = builder(&p);
    // Range 0.1004 R: the 186 lattice gaps of 0.1 R and the overlap; not the 0.1029 R ones.
    let (net, st) = b.build(bridging(0.2, 0.0502), &M, &FitModel, 1.0).unwrap();
    assert_eq!(st.z_unpruned, 2.0 * 187.0 / 64.0);
    // The moved grain holds one bond: a rattler, removed with its bond.
    assert_eq!((st.n_grains, st.n_kept, st.n_bonds), (64, 63, 186));
    assert_eq!(net.kept.iter().filter(|&&k| !k).count(), 1);
    assert_eq!(net.bonds.len(), 186);
    assert_eq!(
        (st.z, st.z_star, st.x1),
        (2.0 * 186.0 / 64.0, 2.0 * 186.0 / 63.0, 1.0 / 64.0)
    );
    assert_eq!(
        (st.n_contact_bonds, st.n_gap_bonds, st.n_b_exceeds_a),
        (0, 186, 0)
    );
    assert!(
        net.bonds
            .iter()
            .all(|x| net.kept[x.i as usize] && net.kept[x.j as usize])
    );
    // A wider range reaches the moved grain's other neighbours: nothing is pruned.
    let (net, st) = b.build(bridging(0.2, 0.06), &M, &FitModel, 1.0).unwrap();
    assert_eq!((st.n_kept, st.n_bonds, st.x1), (64, 191, 0.0));
    assert_eq!((st.n_contact_bonds, st.n_gap_bonds), (1, 190));
    let overlap = net
        .bonds
        .iter()
        .find(|x| matches!(x.geometry, BondGeometry::Contact { .. }))
        .unwrap();
    // An unlisted overlap h takes the Hertz radius b = √(Rh/2) and no force.
    let BondGeometry::Contact { b: rb } = overlap.geometry else {
        unreachable!()
    };
    assert!(close(rb, (0.01f64 / 2.0).sqrt(), 1e-9), "{rb}");
    assert_eq!((overlap.f_n, overlap.f_t), (0.0, [0.0; 3]));
    // Too short a range: no bonds, every grain pruned.
    let (net, st) = b.build(bridging(0.2, 0.04), &M, &FitModel, 1.0).unwrap();
    assert_eq!((st.n_bonds, st.n_kept, st.x1, st.z), (0, 0, 1.0, 0.0));
    // Without bonds the ratios are 0, not NaN.
    assert_eq!((st.kt_over_kn, st.kn_r2_ratio, st.a_mean), (0.0, 0.0, 0.0));
    assert!(net.bonds.is_empty());
}

#[test]
fn a_pair_exactly_at_the_bonding_range_is_not_bonded() {
    // h < h0 (docs/dem.md, "Cementation range"): the gap itself as 2 h0 leaves the pair out.
    let p = lattice_pack(Lattice::Sc, 3, 2.1, [0.0; 3]).unwrap();
    let nl = NeighborList::build(&p, 0.4).unwrap();
    // The smallest gap (all are 0.1 R up to round-off).
    let gap = nl.pairs[0].gap;
    let widest = nl.pairs.last().unwrap().gap;
    assert!(widest - gap < 1e-12 && nl.pairs.len() == 81);
    let mut b = NetworkBuilder::new(&p, &nl).unwrap();
    let (_, st) = b
        .build(bridging(0.2, gap / 2.0), &M, &FitModel, 1.0)
        .unwrap();
    assert_eq!(st.z_unpruned, 0.0);
    let curve = b.z_x1_curve(&[gap / 2.0]);
    assert_eq!(curve[0].z_unpruned, 0.0);
    let (_, st) = b
        .build(bridging(0.2, gap / 2.0 * (1.0 + 1e-12)), &M, &FitModel, 1.0)
        .unwrap();
    assert_eq!(st.z_unpruned, 6.0);
}

#[test]
fn bond_stiffnesses_and_their_statistics() {
    let p = displaced_sc();
    let mut b = builder(&p);
    let (alpha, c0) = (0.3, 0.7);
    let (net, st) = b.build(bridging(alpha, 0.0502), &M, &FitModel, c0).unwrap();
    let want = bond::bond_stiffness(
        &FitModel,
        &M,
        alpha,
        BondGeometry::Gap {
            h_m: net.bonds[0]
                .branch
                .iter()
                .map(|x| x * x)
                .sum::<f64>()
                .sqrt()
                - 2.0,
        },
        c0,
    );
    for x in &net.bonds {
        let BondGeometry::Gap { h_m } = x.geometry else {
            panic!("{x:?}")
        };
        let s = bond::bond_stiffness(&FitModel, &M, alpha, BondGeometry::Gap { h_m }, c0);
        assert_eq!((x.a, x.kn, x.kt, x.kr, x.kp), (s.a, s.kn, s.kt, s.kr, s.kp));
        assert!(close(x.kn, want.kn, 1e-9));
    }
    assert!(close(st.kn_mean_egr, want.kn, 1e-9) && close(st.kt_mean_egr, want.kt, 1e-9));
    assert!(close(st.kt_over_kn, want.kt / want.kn, 1e-9));
    assert!(close(st.kn.mean, want.kn, 1e-9) && st.kn.std < 1e-9 * want.kn);
    // Every branch is 2.1 R long: ⟨k r²⟩/(4⟨k⟩) = 2.1²/4.
    assert!(
        close(st.kn_r2_ratio, 2.1 * 2.1 / 4.0, 1e-9)
            && close(st.kt_r2_ratio, 2.1 * 2.1 / 4.0, 1e-9)
    );
    assert!(close(st.a_mean, alpha, 1e-14));
    assert!(close(st.phi, 64.0 * 4.0 / 3.0 * PI / 8.4f64.powi(3), 1e-14));
    assert_eq!(st.n_extrapolated, 0);
    assert!(!net.bonds.iter().any(|x| x.extrapolated));
    assert_eq!((net.n_grains, net.cell), (64, 8.4));
}

#[test]
fn soft_cement_bonds_are_flagged_as_extrapolated() {
    // G_c 10⁻⁴ of the hydrate's: β far above 30 for every bond.
    let mut soft = M;
    soft.cement.shear_pa *= 1e-4;
    let p = displaced_sc();
    let (net, st) = builder(&p)
        .build(bridging(0.3, 0.06), &soft, &FitModel, 1.0)
        .unwrap();
    assert_eq!(st.n_extrapolated, st.n_bonds);
    assert!(net.bonds.iter().all(|x| x.extrapolated));
}

#[test]
fn contacts_are_always_bonded_with_their_hertz_radius_and_forces() {
    // FCC, 2³ cells, neighbours 1.999 R apart: 192 Hertz contacts, next neighbours 0.83 R away.
    let p = lattice_pack(Lattice::Fcc, 2, 1.999, [0.1, 0.2, 0.3]).unwrap();
    assert_eq!(p.contacts.len(), 192);
    let mut b = builder(&p);
    assert_eq!(b.x0(), 0.0);
    let (net, st) = b.build(bridging(0.2, 0.0), &M, &FitModel, 1.0).unwrap();
    assert_eq!(
        (st.n_bonds, st.n_contact_bonds, st.n_gap_bonds, st.z, st.z_c),
        (192, 192, 0, 12.0, 12.0)
    );
    let rb = bond::hertz_radius_from_force(p.contacts[0].f_n);
    assert!(close(rb, (0.0005f64).sqrt(), 1e-6), "{rb}");
    for x in &net.bonds {
        let BondGeometry::Contact { b } = x.geometry else {
            panic!("{x:?}")
        };
        assert!(close(b, rb, 1e-9) && b == bond::hertz_radius_from_force(x.f_n));
        assert!(x.f_n > 0.0 && x.a == 0.2);
    }
    assert_eq!(st.n_b_exceeds_a, 0);
    // A cement radius below b: every bond acts over b.
    let (net, st) = b.build(bridging(0.01, 0.0), &M, &FitModel, 1.0).unwrap();
    assert_eq!(st.n_b_exceeds_a, 192);
    assert!(net.bonds.iter().all(|x| close(x.a, rb, 1e-9)) && close(st.a_mean, rb, 1e-9));
    // Without the contact list the same overlaps are contacts by geometry, without force:
    // the force network is empty (x₀ = 1).
    let mut bare = p.clone();
    bare.contacts.clear();
    let mut b = builder(&bare);
    assert_eq!(b.x0(), 1.0);
    let (net, st) = b.build(bridging(0.2, 0.0), &M, &FitModel, 1.0).unwrap();
    assert_eq!((st.n_contact_bonds, st.z_c), (192, 12.0));
    assert!(net.bonds.iter().all(|x| x.f_n == 0.0));
}

#[test]
fn x0_is_the_rattler_fraction_of_the_force_network() {
    // Drop the forces of every contact of grain 0: it no longer carries load.
    let mut p = lattice_pack(Lattice::Fcc, 2, 1.999, [0.0; 3]).unwrap();
    for c in p.contacts.iter_mut().filter(|c| c.i == 0) {
        c.f_n = 0.0;
    }
    assert_eq!(builder(&p).x0(), 1.0 / 32.0);
}

#[test]
fn coating_bonds_use_eqs_14_and_15() {
    let p = displaced_sc();
    let mut b = builder(&p);
    let delta = 0.06; // 2Δ = 0.12 R: the lattice gaps and the moved grain's 0.1029 R ones
    let (net, st) = b
        .build(Morphology::Coating { delta }, &M, &FitModel, 1.0)
        .unwrap();
    assert_eq!((st.n_bonds, st.n_kept), (191, 64));
    for x in &net.bonds {
        let want = match x.geometry {
            BondGeometry::Contact { b } => bond::coating_radius_contact(delta).max(b),
            BondGeometry::Gap { h_m } => bond::coating_radius(delta, h_m),
        };
        assert!(close(x.a, want, 1e-14), "{x:?}");
    }
    // Saturation: N shells minus the double-counted lenses, over the pore volume.
    let nl = NeighborList::build(&p, 0.4).unwrap();
    let twice: f64 = nl
        .pairs
        .iter()
        .filter(|q| q.gap < 2.0 * delta)
        .map(|q| sat::coating_double_count(delta, q.gap + 2.0))
        .sum();
    let pore = pore_volume(64, 8.4);
    let s = (64.0 * sat::shell_volume(delta) - twice) / pore;
    assert!(close(st.saturation, s, 1e-12), "{} vs {s}", st.saturation);
    let phi = 1.0 - pore / 8.4f64.powi(3);
    assert!(close(
        st.saturation_appendix_b,
        sat::appendix_b_coating(phi, delta),
        1e-14
    ));
    assert_eq!(st.saturation_appendix_b_direct, None);
    // The union saturation of coating is the pairwise one (exact below Δ = 0.155 R).
    let u = b.saturation_union().unwrap();
    assert_eq!(
        (u.saturation, u.std_error, u.n_sampled),
        (st.saturation, 0.0, 0)
    );
}

#[test]
fn bridging_saturations_exact_and_appendix_b() {
    let p = lattice_pack(Lattice::Sc, 3, 2.1, [0.0; 3]).unwrap();
    let mut b = builder(&p);
    assert!(b.saturation_union().is_none());
    let (alpha, h0_d) = (0.25, 0.06);
    let (_, st) = b.build(bridging(alpha, h0_d), &M, &FitModel, 1.0).unwrap();
    let pore = pore_volume(27, 6.3);
    let exact = 81.0 * bridge_volume(alpha, 2.1) / pore;
    assert!(
        close(st.saturation, exact, 1e-12),
        "{} vs {exact}",
        st.saturation
    );
    let phi = 1.0 - pore / 6.3f64.powi(3);
    let m = b.power_law().map_or(0.5, |p| p.m);
    assert_eq!(st.power_law_m, b.power_law().map(|p| p.m));
    let want = sat::appendix_b_bridging(phi, 6.0, 0.0, alpha, 2.0 * h0_d, m);
    assert!(close(st.saturation_appendix_b, want, 1e-12));
    let direct = sat::appendix_b_bridging_direct(phi, 6.0, alpha, 81.0 * (2.1 - 2.0), 27);
    assert!(close(
        st.saturation_appendix_b_direct.unwrap(),
        direct,
        1e-9
    ));
    // Bridges 90° apart with α = 0.25 never meet: the union is the pairwise sum.
    let u = b.saturation_union().unwrap();
    assert!(close(u.saturation, st.saturation, 1e-14) && u.n_sampled == 0 && u.std_error == 0.0);
    // α = 0.8: neighbouring bridges overlap, so the union is smaller, with a stated error.
    let (_, st) = b.build(bridging(0.8, h0_d), &M, &FitModel, 1.0).unwrap();
    let u = b.saturation_union().unwrap();
    assert!(u.n_sampled == 81 && u.saturation < st.saturation, "{u:?}");
    // Its error is a small fraction of it (both are divided by the pore volume).
    assert!(
        u.std_error > 1e-5 * u.saturation && u.std_error < 0.02 * u.saturation,
        "{u:?}"
    );
    assert!(
        u.saturation > 0.7 * st.saturation,
        "{u:?} vs {}",
        st.saturation
    );
}

#[test]
fn power_law_of_z_h_is_fitted_on_the_paper_range() {
    // On a lattice z(h) is a step (0 up to the gap, 6 after): the fit over h0 ∈ [10⁻³, 0.1] d
    // sees the constant 6 beyond 0.05 d: m = 0, A = 6.
    let p = lattice_pack(Lattice::Sc, 3, 2.1, [0.0; 3]).unwrap();
    let pl = builder(&p).power_law().unwrap();
    assert!(pl.m.abs() < 1e-12 && close(pl.a, 6.0, 1e-12), "{pl:?}");
    assert!(pl.h_min > 0.1 && close(pl.h_max, 0.2, 1e-12), "{pl:?}");
    // Nothing above z_c within 0.1 d: no fit.
    let far = lattice_pack(Lattice::Sc, 3, 2.3, [0.0; 3]).unwrap();
    assert!(builder(&far).power_law().is_none());
}

#[test]
fn z_x1_curve_matches_the_builds() {
    let p = displaced_sc();
    let mut b = builder(&p);
    let hs = [0.04, 0.0502, 0.06];
    let curve = b.z_x1_curve(&hs);
    for (pt, &h) in curve.iter().zip(&hs) {
        let (_, st) = b.build(bridging(0.2, h), &M, &FitModel, 1.0).unwrap();
        assert_eq!(pt.h0_d, h);
        assert_eq!(
            (pt.z_unpruned, pt.z, pt.x1, pt.z_star),
            (st.z_unpruned, st.z, st.x1, st.z_star)
        );
    }
    assert_eq!(curve[0].z_star, 0.0);
    assert!(curve[1].x1 > 0.0 && curve[1].z_star > curve[1].z);
}

#[test]
fn the_topology_cache_never_changes_a_result() {
    let p = displaced_sc();
    let nl = NeighborList::build(&p, 0.4).unwrap();
    let mut soft = M;
    soft.cement.shear_pa *= 0.3;
    let slab = bond::slab::SlabModel::with_rings(8);
    let steps: [(Morphology, Materials, &dyn BondModel, f64); 5] = [
        (bridging(0.2, 0.06), M, &FitModel, 1.0),
        (bridging(0.2, 0.06), soft, &FitModel, 0.0),
        (bridging(0.2, 0.0502), soft, &FitModel, 2.0),
        (Morphology::Coating { delta: 0.05 }, M, &slab, 1.0),
        (bridging(0.2, 0.06), M, &FitModel, 1.0),
    ];
    let mut cached = NetworkBuilder::new(&p, &nl).unwrap();
    for (m, mats, model, c0) in steps {
        let (a, sa) = cached.build(m, &mats, model, c0).unwrap();
        let (f, sf) = network::build(&p, &nl, m, &mats, model, c0).unwrap();
        assert_eq!(a, f, "{m:?}");
        assert_eq!(timeless(sa), timeless(sf));
    }
    // c0 moves need no rebuild: set_c0 gives the network built at that c0, bit for bit.
    let (mut a, _) = cached
        .build(bridging(0.2, 0.06), &M, &FitModel, 1.0)
        .unwrap();
    a.set_c0(0.25);
    let (f, _) = cached
        .build(bridging(0.2, 0.06), &M, &FitModel, 0.25)
        .unwrap();
    assert_eq!(a, f);
}

#[test]
fn a_raised_cancel_flag_stops_the_build() {
    let p = displaced_sc();
    let mut b = builder(&p);
    let flag = AtomicBool::new(true);
    let r = b.build_cancellable(bridging(0.2, 0.06), &M, &FitModel, 1.0, Some(&flag));
    assert!(matches!(r, Err(cempack_engine::Error::Cancelled)), "{r:?}");
    let flag = AtomicBool::new(false);
    assert!(
        b.build_cancellable(bridging(0.2, 0.06), &M, &FitModel, 1.0, Some(&flag))
            .is_ok()
    );
}

#[test]
fn every_parameter_is_checked() {
    let p = displaced_sc();
    let mut b = builder(&p);
    let err = |b: &mut NetworkBuilder, m: Morphology, c0: f64| {
        b.build(m, &M, &FitModel, c0)
            .map(|_| ())
            .unwrap_err()
            .to_string()
    };
    for a in [0.0, -0.1, 1.0001, f64::NAN, f64::INFINITY] {
        assert!(
            err(&mut b, bridging(a, 0.01), 1.0).contains("alpha"),
            "α {a}"
        );
    }
    assert!(b.build(bridging(1.0, 0.01), &M, &FitModel, 1.0).is_ok());
    for h in [-0.01, 0.2001, f64::NAN, f64::INFINITY] {
        assert!(err(&mut b, bridging(0.2, h), 1.0).contains("h0"), "h0 {h}");
    }
    assert!(b.build(bridging(0.2, 0.2), &M, &FitModel, 1.0).is_ok());
    assert!(b.build(bridging(0.2, 0.0), &M, &FitModel, 1.0).is_ok());
    // A coating has a thickness: Δ ∈ (0, 0.15 R].
    for d in [-0.01, 0.0, 0.1501, f64::NAN] {
        assert!(
            err(&mut b, Morphology::Coating { delta: d }, 1.0).contains("delta"),
            "Δ {d}"
        );
    }
    assert!(
        b.build(Morphology::Coating { delta: 0.15 }, &M, &FitModel, 1.0)
            .is_ok()
    );
    assert!(
        b.build(Morphology::Coating { delta: 1e-6 }, &M, &FitModel, 1.0)
            .is_ok()
    );
    for c0 in [-1e-9, f64::NAN, f64::INFINITY] {
        assert!(
            err(&mut b, bridging(0.2, 0.01), c0).contains("c0"),
            "c0 {c0}"
        );
    }
    assert!(b.build(bridging(0.2, 0.01), &M, &FitModel, 0.0).is_ok());
    let mut bad = M;
    bad.grain.poisson = 0.5;
    let e = b
        .build(bridging(0.2, 0.01), &bad, &FitModel, 1.0)
        .unwrap_err()
        .to_string();
    assert!(e.contains("grain-nu"), "{e}");
    // A narrower neighbour list narrows the ranges: h0 ≤ cap/2, Δ ≤ min(0.15, cap/2).
    let nl = NeighborList::build(&p, 0.2).unwrap();
    let mut narrow = NetworkBuilder::new(&p, &nl).unwrap();
    assert!(err(&mut narrow, bridging(0.2, 0.1001), 1.0).contains("h0"));
    assert!(narrow.build(bridging(0.2, 0.1), &M, &FitModel, 1.0).is_ok());
    assert!(err(&mut narrow, Morphology::Coating { delta: 0.1001 }, 1.0).contains("delta"));
    assert!(
        narrow
            .build(Morphology::Coating { delta: 0.1 }, &M, &FitModel, 1.0)
            .is_ok()
    );
}

#[test]
fn the_neighbour_list_must_fit_the_pack() {
    let p = displaced_sc();
    let e = NetworkBuilder::new(&p, &NeighborList::build(&p, 0.0).unwrap()).unwrap_err();
    assert!(e.to_string().contains("cap"), "{e}");
    assert!(NetworkBuilder::new(&p, &NeighborList::build(&p, 1e-6).unwrap()).is_ok());
    let other = lattice_pack(Lattice::Sc, 3, 2.1, [0.0; 3]).unwrap();
    let e = NetworkBuilder::new(&p, &NeighborList::build(&other, 0.4).unwrap()).unwrap_err();
    assert!(e.to_string().contains("N = 64"), "{e}");
}

#[test]
fn the_build_reports_its_wall_time_in_ms() {
    // The slab model makes the build take tens of milliseconds, nearly all of it inside.
    let p = displaced_sc();
    let mut b = builder(&p);
    let slab = bond::slab::SlabModel::default();
    let t = std::time::Instant::now();
    let (_, st) = b.build(bridging(0.2, 0.06), &M, &slab, 1.0).unwrap();
    let outer = t.elapsed().as_secs_f64() * 1e3;
    assert!(
        st.time_ms <= outer && st.time_ms >= 0.5 * outer,
        "{} ms of {outer} ms",
        st.time_ms
    );
}

#[test]
fn appendix_b_bridging_counts_contacts_apart_from_gaps() {
    // One contact (the overlap) among 190 gap bonds: z_c = 2/64 enters (B.4) through z − z_c.
    let p = displaced_sc();
    let mut b = builder(&p);
    let (alpha, h0_d) = (0.3, 0.06);
    let (_, st) = b.build(bridging(alpha, h0_d), &M, &FitModel, 1.0).unwrap();
    assert_eq!((st.z_c, st.z_unpruned), (2.0 / 64.0, 2.0 * 191.0 / 64.0));
    let phi = 1.0 - pore_volume(64, 8.4) / 8.4f64.powi(3);
    let m = b.power_law().map_or(0.5, |p| p.m);
    let want = sat::appendix_b_bridging(phi, st.z_unpruned, st.z_c, alpha, 2.0 * h0_d, m);
    assert!(
        close(st.saturation_appendix_b, want, 1e-12),
        "{} vs {want}",
        st.saturation_appendix_b
    );
    let nl = NeighborList::build(&p, 0.4).unwrap();
    let gaps: f64 = nl
        .pairs
        .iter()
        .filter(|q| q.gap > 0.0 && q.gap < 2.0 * h0_d)
        .map(|q| q.gap)
        .sum();
    let direct = sat::appendix_b_bridging_direct(phi, st.z_unpruned, alpha, gaps, 64);
    assert!(close(
        st.saturation_appendix_b_direct.unwrap(),
        direct,
        1e-12
    ));
}

/// The list of a network's numbers by key (what the spread over samples is taken of) holds
/// every number of its statistics, each under its JSON key with the same value, and a
/// quantity the network does not define as `None` (JSON null).
#[test]
fn the_scalars_of_the_statistics_are_its_json_numbers_by_key() {
    let p = displaced_sc();
    let mut b = builder(&p);
    let (_, st) = b.build(bridging(0.2, 0.0502), &M, &FitModel, 1.0).unwrap();
    let json = serde_json::to_value(&st).unwrap();
    let fields = json.as_object().unwrap();
    let scalars = st.scalars(|c| c as f64);
    for (key, v) in &scalars {
        let f = fields
            .get(*key)
            .unwrap_or_else(|| panic!("{key} is not a field"));
        match v {
            Some(x) => assert_eq!(f.as_f64(), Some(*x), "{key}"),
            None => assert!(f.is_null(), "{key}: {f}"),
        }
    }
    // Every number (or absent number) of the statistics is listed; the distributions and
    // the power law's other parameters are objects.
    let numeric: Vec<&String> = fields
        .iter()
        .filter(|(_, f)| f.is_number() || f.is_null())
        .map(|(k, _)| k)
        .collect();
    for k in &numeric {
        assert!(scalars.iter().any(|(s, _)| s == k), "{k} is not listed");
    }
    assert_eq!(scalars.len(), numeric.len());
    assert!(scalars.iter().any(|(_, v)| v.is_some_and(|x| x != 0.0)));
}
