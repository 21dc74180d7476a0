//! Hard cases of the moduli engine on a real pack (the embedded pack: cempack's DEM state 2,
//! N = 4000), each with its documented expected behaviour. The table of docs/hard-cases.md
//! lists them; every row there names its test here (or in tests/solver/solver_hard_cases.rs for the
//! hand-built networks).
//!
//! Times: `cargo test --release --test solver hard_cases_packs -- --include-ignored --nocapture`
//! prints each case's wall time (the 32 000-grain case is `#[ignore]`d: about 10 s release).

use crate::solver_support;

use cempack::material::Materials;
use cempack::network::{BondNetwork, Morphology, NetworkBuilder, NetworkStats};
use cempack::pack::{NeighborList, Pack, neighbors::DEFAULT_CAP};
use cempack::scenario::{Engine, Fidelity, References, Report, Scenario};
use cempack::solver::parts::isotropic;
use cempack::solver::{Solution, SolveOptions, Translations, solve};
use std::time::Instant;

const TOL: f64 = 1e-8;

fn level() -> Fidelity {
    Fidelity::OneSample { tol: TOL }
}

/// Evaluate `s` on a fresh engine, printing the wall time under `label`.
fn timed(label: &str, s: &Scenario) -> Report {
    let t = Instant::now();
    let r = Engine::new().evaluate(s, level(), None).unwrap();
    eprintln!(
        "[time] {label}: {:.0} ms ({} it.)",
        t.elapsed().as_secs_f64() * 1e3,
        r.solver.as_ref().map_or(0, |s| s.iterations)
    );
    r
}

fn bridging(alpha: f64, h0_d: f64) -> Morphology {
    Morphology::Bridging { alpha, h0_d }
}

/// Network of the embedded pack for `morphology` (hydrate, fit bonds) with coefficient `c0`.
fn pack_network(morphology: Morphology, c0: f64) -> (Pack, BondNetwork, NetworkStats) {
    let pack = cempack::assets::default_pack();
    let nl = NeighborList::build(&pack, DEFAULT_CAP).unwrap();
    let mut b = NetworkBuilder::new(&pack, &nl).unwrap();
    let model = cempack::bond::BondModelKind::Fit.build();
    let (net, st) = b
        .build(morphology, &Materials::HYDRATE, model.as_ref(), c0)
        .unwrap();
    (pack, net, st)
}

fn solved(net: &BondNetwork, o: &SolveOptions, label: &str) -> Solution {
    let t = Instant::now();
    let s = solve(net, o, None, None).unwrap();
    eprintln!(
        "[time] {label}: {:.0} ms ({} it.)",
        t.elapsed().as_secs_f64() * 1e3,
        s.report.iterations
    );
    s
}

fn pcg() -> SolveOptions {
    SolveOptions {
        tol: TOL,
        ..SolveOptions::default()
    }
}

fn rel(a: f64, b: f64) -> f64 {
    (a - b).abs() / b.abs()
}

/// z* → 4 with c0 = 0: contacts-only bonds (h0 = 0, z* ≈ 4.7) with a seeded fraction of them
/// removed and the network re-pruned, so z* falls into (4, 4.5) and many grains keep 2 or 3 bonds
/// (with c0 = 0 a 2-bond grain spins freely about their axis). Expected: the solve
/// converges (about 1100 PCG iterations); G is small against G^V but finite and positive;
/// angular stiffness (c0 = 1) raises G more than K. (Independence of the floppy-mode
/// handling: the ignored test below.)
/// Long (several seconds of solves or DEM steps), not in the default run:
/// `cargo test --test solver hard_cases_packs::near_isostatic_real_pack_with_c0_zero_converges_to_a_small_finite_shear_modulus -- --ignored`.
#[test]
#[ignore]
fn near_isostatic_real_pack_with_c0_zero_converges_to_a_small_finite_shear_modulus() {
    let (sparse0, sparse1) = near_isostatic_networks();
    let zs = sparse0.z_star();
    assert!(zs > 4.0 && zs < 4.5, "z* = {zs}");
    let s0 = solved(&sparse0, &pcg(), "z*→4, c0 = 0, project");
    assert!(
        s0.report.converged && s0.report.rel_residual <= TOL,
        "{:?}",
        s0.report
    );
    assert!(s0.report.floppy_modes > 0, "2-bond grains spin freely");
    let gv = isotropic(&solver_support::affine_tensor(&sparse0)).shear;
    let g0 = s0.iso.shear;
    assert!(
        g0.is_finite() && g0 > 1e-4 * gv && g0 < 0.3 * gv,
        "G/G^V = {}",
        g0 / gv
    );
    let s1 = solved(&sparse1, &pcg(), "z*→4, c0 = 1");
    assert!(s1.iso.shear / g0 > s1.iso.bulk / s0.iso.bulk);
}

/// The near-isostatic networks (c0 = 0, c0 = 1) of the test above.
fn near_isostatic_networks() -> (BondNetwork, BondNetwork) {
    let (_, net1, _) = pack_network(bridging(0.2, 0.0), 1.0);
    let sparse1 = solver_support::thinned_below(&net1, 4.5);
    let mut sparse0 = sparse1.clone();
    for b in &mut sparse0.bonds {
        (b.kr, b.kp) = (0.0, 0.0);
    }
    (sparse0, sparse1)
}

/// The same near-isostatic c0 = 0 network: K and G do not depend on how the floppy modes
/// and translations are handled (projection, pinning, a tiny Tikhonov shift agree to 1e-6).
/// About 1100–1400 PCG iterations each (the hardest case here): ignored by default,
/// `cargo test --release --test solver hard_cases_packs -- --ignored`.
#[test]
#[ignore]
fn near_isostatic_real_pack_moduli_do_not_depend_on_the_floppy_mode_handling() {
    let (sparse0, _) = near_isostatic_networks();
    let s0 = solved(&sparse0, &pcg(), "z*→4, c0 = 0, project");
    let g0 = s0.iso.shear;
    for (label, o) in [
        (
            "pin",
            SolveOptions {
                translations: Translations::Pin,
                ..pcg()
            },
        ),
        (
            "shift 1e-12",
            SolveOptions {
                shift: 1e-12,
                ..pcg()
            },
        ),
    ] {
        let s = solved(&sparse0, &o, &format!("z*→4, c0 = 0, {label}"));
        assert!(s.report.converged, "{label}: {:?}", s.report);
        assert!(rel(s.iso.bulk, s0.iso.bulk) < 1e-6, "{label}: K");
        assert!(rel(s.iso.shear, g0) < 1e-6, "{label}: G");
    }
}

/// A network that does not percolate: every bond that crosses a face of the periodic cell
/// removed (grains then bonded only inside one image of the cell). Expected: K = G = 0
/// reported as such with the reason, every number finite (no NaN in the report or its
/// JSON). Cutting the x faces only leaves a network wrapping 2 directions: flagged as
/// degenerate.
#[test]
fn real_pack_cut_at_the_cell_faces_reports_zero_moduli() {
    let (pack, net, _) = pack_network(bridging(0.2, 0.01), 1.0);
    let crosses = |b: &cempack::network::Bond, axis: usize| {
        let (pi, pj) = (pack.positions[b.i as usize], pack.positions[b.j as usize]);
        // In R: the pack stores positions in R (as the branch vectors).
        (pi[axis] + b.branch[axis] - pj[axis]).abs() > 1e-6
    };
    let islands = BondNetwork {
        bonds: net
            .bonds
            .iter()
            .filter(|b| !(0..3).any(|a| crosses(b, a)))
            .cloned()
            .collect(),
        ..net.clone()
    };
    assert!(islands.bonds.len() > net.bonds.len() / 2);
    let s = solved(&islands, &pcg(), "non-percolating");
    assert_eq!(s.percolation_dims, 0);
    assert_eq!((s.iso.bulk, s.iso.shear), (0.0, 0.0));
    let note = s.report.note.clone().unwrap_or_default();
    assert!(note.contains("does not percolate"), "{note}");
    assert!(!s.iso.poisson.is_nan() && !s.iso.g_over_k.is_nan() && !s.iso.anisotropy.is_nan());
    let json = serde_json::to_string(&s.report).unwrap();
    assert!(!json.contains("NaN") && !json.contains("null"), "{json}");

    let slab = BondNetwork {
        bonds: net
            .bonds
            .iter()
            .filter(|b| !crosses(b, 0))
            .cloned()
            .collect(),
        ..net.clone()
    };
    let s = solved(&slab, &pcg(), "percolating in y, z only");
    assert_eq!(s.percolation_dims, 2);
    assert!(s.report.note.unwrap_or_default().contains("2 direction"));
    assert!(s.iso.bulk.is_finite() && s.iso.shear.is_finite());
}

/// h0 = 0 and a tiny bond radius (α = 1e-3) with c0 = 0: only contacts are bonded and every
/// contact but a few (b < 1e-3 R: 21 of 8697 on this pack) has b > a, so nearly every bond
/// is a rigid punch of radius b (k_n = Ẽ_g b, k_t = E*_g b up to the fit's g₂(β, δ = 1)):
/// the Hertz-Mindlin stiffnesses of the uncemented reference. Expected: K → K0 and G → G0
/// within 1 % (the cemented network bonds the geometric contacts, the reference the
/// force-carrying ones), no gap bonds, and b > a on at least 99 % of the bonds.
#[test]
fn tiny_bonds_at_contacts_only_recover_the_uncemented_moduli() {
    let s = Scenario {
        morphology: bridging(1e-3, 0.0),
        c0: 0.0,
        ..Scenario::default()
    };
    let r = timed("h0 = 0, α = 1e-3, c0 = 0", &s);
    let v = &r.values;
    let n_bonds = v.network.n_bonds.value();
    let wide = v.network.n_b_exceeds_a.value();
    assert!(wide >= 0.99 * n_bonds, "{wide} of {n_bonds}");
    assert_eq!(v.network.n_gap_bonds.value(), 0.0);
    let (k, k0) = (v.bulk_pa.unwrap(), v.bulk_uncemented_pa.unwrap());
    let (g, g0) = (v.shear_pa.unwrap(), v.shear_uncemented_pa.unwrap());
    assert!(rel(k, k0) < 1e-2, "K/K0 = {}", k / k0);
    assert!(rel(g, g0) < 1e-2, "G/G0 = {}", g / g0);
}

/// Contacts with b > a: a bond radius below the Hertz radius is replaced by b (δ = 1,
/// rigid punch of radius b). Expected on every such bond: a = b exactly,
/// k_n = Ẽ_g b g₂(β, δ = 1) and k_t = E*_g b g₂ᵗ, within 1 % of the rigid punch (the fit's
/// δ = 1 value is 1 only to its accuracy: measured 0.3 %), and k_r = c0 a² k_n with a = b.
#[test]
fn contacts_wider_than_the_bond_are_rigid_punches_of_radius_b() {
    let (_, net, st) = pack_network(bridging(0.01, 0.0), 1.0);
    let ratio = Materials::HYDRATE.e_star_over_e_tilde();
    let mut n = 0;
    for b in &net.bonds {
        if let cempack::bond::BondGeometry::Contact { b: rb } = b.geometry
            && rb >= 0.01
        {
            n += 1;
            assert!(rel(b.a, rb) < 1e-12, "a {} vs b {rb}", b.a);
            assert!(rel(b.kn, rb) < 1e-2, "k_n {} vs b {rb}", b.kn);
            assert!(
                rel(b.kt, ratio * rb) < 1e-2,
                "k_t {} vs {}",
                b.kt,
                ratio * rb
            );
            assert!(rel(b.kr, rb * rb * b.kn) < 1e-12);
        }
    }
    assert!(
        n > 0 && n == st.n_b_exceeds_a,
        "{n} vs {}",
        st.n_b_exceeds_a
    );
    let s = solved(&net, &pcg(), "b > a, α = 0.01");
    assert!(s.report.converged && s.iso.bulk > 0.0 && s.iso.shear > 0.0);
}

/// Very stiff cement (β → 0): G_c = 1000 × hydrate puts β_n near 2e-3, where every bond
/// tends to the rigid punch (eqs. 7, 11). With the slab physics (table bonds) the expected
/// moduli are K^rigid, G^rigid of the same network from below (cement compliance can only
/// soften a bond), within 1 % (O(β) corrections). With the Appendix A fits the same limit
/// is reached only to the fits' accuracy at β → 0 (measured: 1.8 % above K^rigid): within 3 %.
/// Long (several seconds of solves or DEM steps), not in the default run:
/// `cargo test --test solver hard_cases_packs::very_stiff_cement_tends_to_the_rigid_punch_reference -- --ignored`.
#[test]
#[ignore]
fn very_stiff_cement_tends_to_the_rigid_punch_reference() {
    for (model, within, below) in [
        (cempack::bond::BondModelKind::Table, 1e-2, true),
        (cempack::bond::BondModelKind::Fit, 3e-2, false),
    ] {
        let mut s = Scenario {
            model,
            references: References {
                uncemented: false,
                rigid_punch: true,
                ..References::default()
            },
            ..Scenario::default()
        };
        s.materials.cement.shear_pa *= 1000.0;
        let r = timed(&format!("β → 0 (G_c × 1000), {} bonds", model.name()), &s);
        let v = &r.values;
        let (k, kr) = (v.bulk_pa.unwrap(), v.bulk_rigid_punch_pa.unwrap());
        let (g, gr) = (v.shear_pa.unwrap(), v.shear_rigid_punch_pa.unwrap());
        eprintln!(
            "{}: K/K^rigid {:.5}, G/G^rigid {:.5}",
            model.name(),
            k / kr,
            g / gr
        );
        assert!(
            rel(k, kr) < within,
            "{}: K/K^rigid = {}",
            model.name(),
            k / kr
        );
        assert!(
            rel(g, gr) < within,
            "{}: G/G^rigid = {}",
            model.name(),
            g / gr
        );
        if below {
            assert!(k <= kr * (1.0 + 1e-6) && g <= gr * (1.0 + 1e-6));
        }
    }
}

/// Very soft cement (β > 30): G_c = 220 MPa puts β_n ≈ 31 and β_t ≈ 90 on the α = 0.2 gap
/// bonds, beyond the fits' validity (β ≤ 30) but inside the slab's (β ≤ 100). Expected:
/// with fit bonds, a note that bonds were extrapolated, and finite moduli within the
/// Voigt and Reuss bounds; with the slab physics (table bonds), no note, and moduli above
/// the uncemented K0, G0 (cement only adds stiffness to the contacts, which cannot slide
/// once bonded) and below those of the hydrate cement.
/// Long (several seconds of solves or DEM steps), not in the default run:
/// `cargo test --test solver hard_cases_packs::very_soft_cement_is_extrapolated_and_flagged -- --ignored`.
#[test]
#[ignore]
fn very_soft_cement_is_extrapolated_and_flagged() {
    let soft = |model: cempack::bond::BondModelKind, gc: f64| {
        let mut s = Scenario {
            model,
            ..Scenario::default()
        };
        s.materials.cement.shear_pa = gc;
        timed(
            &format!(
                "soft-cement case, G_c = {gc:.1e} Pa, {} bonds",
                model.name()
            ),
            &s,
        )
    };
    use cempack::bond::BondModelKind::{Fit, Table};
    let fit = soft(Fit, 2.2e8);
    let extrapolated = |r: &Report| {
        r.warnings
            .iter()
            .any(|w| w.rule == cempack::scenario::Rule::BondModelRange)
    };
    assert!(extrapolated(&fit), "{:?}", fit.warnings);
    let v = &fit.values;
    let (k, g) = (v.bulk_pa.unwrap(), v.shear_pa.unwrap());
    assert!(fit.solver.as_ref().unwrap().converged);
    assert!(k.is_finite() && g.is_finite() && k > 0.0 && g > 0.0);
    assert!(k <= v.bulk_voigt_pa.unwrap() && g <= v.shear_voigt_pa.unwrap());
    assert!(k >= v.bulk_reuss_pa.unwrap());
    eprintln!(
        "fit: K/K0 {:.4}, G/G0 {:.4}",
        k / v.bulk_uncemented_pa.unwrap(),
        g / v.shear_uncemented_pa.unwrap()
    );
    let slab = soft(Table, 2.2e8);
    let hydrate = soft(Table, 3.55e9);
    assert!(!extrapolated(&slab), "{:?}", slab.warnings);
    let v = &slab.values;
    let (k, g) = (v.bulk_pa.unwrap(), v.shear_pa.unwrap());
    eprintln!(
        "table: K/K0 {:.4}, G/G0 {:.4}",
        k / v.bulk_uncemented_pa.unwrap(),
        g / v.shear_uncemented_pa.unwrap()
    );
    assert!(k > v.bulk_uncemented_pa.unwrap(), "K {k} vs K0");
    assert!(g > v.shear_uncemented_pa.unwrap(), "G {g} vs G0");
    assert!(k < hydrate.values.bulk_pa.unwrap() && g < hydrate.values.shear_pa.unwrap());
}

/// Δ → 0 (coating of thickness 1e-6 R) with c0 = 0: bonds only where h < 2Δ, i.e. at the
/// contacts (eq. 15's a_0 falls far below the Hertz radius b, so b wins) and a handful of
/// nearly touching pairs with a vanishing radius (eq. 14). Expected: K → K0, G → G0 within
/// 1 %, as for tiny bridging bonds.
#[test]
fn vanishing_coating_recovers_the_uncemented_moduli() {
    let s = Scenario {
        morphology: Morphology::Coating { delta: 1e-6 },
        c0: 0.0,
        ..Scenario::default()
    };
    let r = timed("Δ → 0 (1e-6 R), c0 = 0", &s);
    let v = &r.values;
    let (k, k0) = (v.bulk_pa.unwrap(), v.bulk_uncemented_pa.unwrap());
    let (g, g0) = (v.shear_pa.unwrap(), v.shear_uncemented_pa.unwrap());
    assert!(rel(k, k0) < 1e-2, "K/K0 = {}", k / k0);
    assert!(rel(g, g0) < 1e-2, "G/G0 = {}", g / g0);
}

/// N = 32 000: the embedded pack replicated 2×2×2 (a periodic pack of the same structure).
/// Expected: the same K and G as N = 4000 (the tiled solution solves the big cell) to 1e-6,
/// converged to 1e-8, iterations within 25 % of N = 4000's and time about 8× (linear in N
/// per iteration). Long: `cargo test --release --test solver hard_cases_packs -- --ignored`.
#[test]
#[ignore]
fn replicated_pack_of_32000_grains_has_the_same_moduli() {
    let dir = tempfile::tempdir().unwrap();
    let pack = cempack::assets::default_pack();
    let path = dir.path().join("rep2.cpk");
    cempack::pack::save(&cempack::pack::replicate(&pack, 2), &path).unwrap();
    let small = timed("N = 4000", &Scenario::default());
    let big = timed(
        "N = 32000",
        &Scenario {
            source: cempack::scenario::PackSource::File(path),
            ..Scenario::default()
        },
    );
    assert_eq!(
        big.values.network.n_grains,
        cempack::scenario::Count::Exact(32_000)
    );
    let (sv, bv) = (&small.values, &big.values);
    assert!(rel(bv.bulk_pa.unwrap(), sv.bulk_pa.unwrap()) < 1e-6);
    assert!(rel(bv.shear_pa.unwrap(), sv.shear_pa.unwrap()) < 1e-6);
    let (si, bi) = (
        small.solver.unwrap().iterations as f64,
        big.solver.unwrap().iterations as f64,
    );
    assert!(big_ok(bi, si), "iterations {bi} vs {si}");
}

fn big_ok(big: f64, small: f64) -> bool {
    (big - small).abs() <= 0.25 * small
}
