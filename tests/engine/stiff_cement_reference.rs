//! Fig. 14's reference: `cempack solve --rigid` is the same scenario solved with the stiff
//! cement of section 3.3 (G_c = G_g = 26.9 GPa, ν_c = 0.125), and `--rigid-punch` the
//! rigid-punch laws (eqs. 7, 11), with the old `bulk_rigid_pa` keys as their aliases.

use crate::cli_json::{cempack, num};

fn solve(extra: &[&str]) -> serde_json::Value {
    let mut args = vec![
        "solve",
        "--bridging",
        "--alpha",
        "0.3",
        "--h0",
        "0.01",
        "--tol",
        "1e-10",
        "--no-uncemented",
        "--json",
    ];
    args.extend_from_slice(extra);
    cempack(&args)
}

fn rel(a: f64, b: f64) -> f64 {
    (a - b).abs() / b.abs()
}

#[test]
fn rigid_equals_a_solve_with_the_stiff_cement() {
    let r = solve(&["--rigid", "--rigid-punch"]);
    // G_g = E_g / (2(1 + ν_g)) for glass (70 GPa, 0.3), to the last digit.
    let g_g = format!("{}", 70e9 / 2.6);
    let s = solve(&["--cement-g", &g_g, "--cement-nu", "0.125"]);
    for (reference, direct) in [
        ("bulk_stiff_cement_pa", "bulk_pa"),
        ("shear_stiff_cement_pa", "shear_pa"),
    ] {
        let (a, b) = (num(&r, reference), num(&s, direct));
        assert!(rel(a, b) < 1e-8, "{reference} {a} vs {direct} {b}");
    }
    // The stiff cement is stiffer than hydrate and softer than the rigid punch.
    let (k, ks, kp) = (
        num(&r, "bulk_pa"),
        num(&r, "bulk_stiff_cement_pa"),
        num(&r, "bulk_rigid_punch_pa"),
    );
    assert!(
        k < ks && ks < kp,
        "K {k}, stiff cement {ks}, rigid punch {kp}"
    );
    assert_eq!(r["bulk_rigid_pa"], r["bulk_rigid_punch_pa"], "alias");
    assert_eq!(r["shear_rigid_pa"], r["shear_rigid_punch_pa"], "alias");
}

#[test]
fn rigid_alone_computes_no_rigid_punch() {
    // --instant runs no solve, so a reference that is a solve is refused beside it.
    let o = std::process::Command::new(env!("CARGO_BIN_EXE_cempack"))
        .args(["solve", "--rigid", "--instant", "--json"])
        .output()
        .unwrap();
    let err = String::from_utf8_lossy(&o.stderr);
    assert_eq!(o.status.code(), Some(2), "{err}");
    assert!(err.contains("rigid") && err.contains("--instant"), "{err}");
    let r = solve(&["--rigid"]);
    assert!(r["bulk_stiff_cement_pa"].as_f64().unwrap() > 0.0);
    assert!(r["bulk_rigid_punch_pa"].is_null() && r["bulk_rigid_pa"].is_null());
}
