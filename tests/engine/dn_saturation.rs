//! Dvorkin-Nur's saturation: coating follows the paper (S ≈ S₀, a₀ from eq. 15) and says
//! so (`dn_saturation`), with the exact-S variant beside it; `cempack dn --eq15` is the
//! same route from a saturation read as S₀.

use crate::cli_json::{cempack, num};

#[test]
fn coating_dn_uses_s0_and_keeps_the_exact_s_variant() {
    let r = cempack(&[
        "solve",
        "--coating",
        "--delta",
        "0.055",
        "--instant",
        "--json",
    ]);
    assert_eq!(r["dn_saturation"], "S0");
    // α = a₀ = √(2Δ + Δ²) (eq. 15).
    let a0 = (2.0f64 * 0.055 + 0.055 * 0.055).sqrt();
    assert!((num(&r, "dn_alpha") - a0).abs() < 1e-12);
    // The exact S is below S₀ (lenses shared by neighbours), so its α and moduli are lower.
    let (s, s0) = (num(&r, "saturation"), num(&r, "saturation_appendix_b"));
    assert!(s < s0, "S {s} vs S0 {s0}");
    assert!(num(&r, "dn_alpha_exact_s") < num(&r, "dn_alpha"));
    for (paper, exact) in [
        ("bulk_dn_pa", "bulk_dn_exact_s_pa"),
        ("shear_dn_pa", "shear_dn_exact_s_pa"),
        ("bulk_dn_zc_pa", "bulk_dn_zc_exact_s_pa"),
    ] {
        assert!(num(&r, paper) > num(&r, exact), "{paper} vs {exact}");
    }
    // The variant is `cempack dn` fed the exact S (scheme 2's own α).
    let z = format!("{}", num(&r, "z"));
    let por = format!("{}", 1.0 - num(&r, "phi"));
    let sat = format!("{s}");
    let d = cempack(&[
        "dn",
        "--porosity",
        &por,
        "--coordination",
        &z,
        "--saturation",
        &sat,
        "--json",
    ]);
    assert_eq!(d["dn_saturation"], "S");
    let k = num(&r, "bulk_dn_exact_s_pa");
    assert!((num(&d, "bulk_pa") / k - 1.0).abs() < 1e-9, "{k}");
}

#[test]
fn dn_eq15_reads_the_saturation_as_s0() {
    let r = cempack(&[
        "solve",
        "--coating",
        "--delta",
        "0.02",
        "--instant",
        "--json",
    ]);
    let z = format!("{}", num(&r, "z"));
    let por = format!("{}", 1.0 - num(&r, "phi"));
    let s0 = format!("{}", num(&r, "saturation_appendix_b"));
    let d = cempack(&[
        "dn",
        "--porosity",
        &por,
        "--coordination",
        &z,
        "--saturation",
        &s0,
        "--eq15",
        "--json",
    ]);
    assert_eq!(d["dn_saturation"], "S0");
    assert!((num(&d, "delta") - 0.02).abs() < 1e-9);
    assert!((num(&d, "bulk_pa") / num(&r, "bulk_dn_pa") - 1.0).abs() < 1e-9);
    // Bridging: scheme 1 on the exact S, labelled so.
    let b = cempack(&["solve", "--instant", "--json"]);
    assert_eq!(b["dn_saturation"], "S");
    assert!(b["bulk_dn_exact_s_pa"].is_null());
}
