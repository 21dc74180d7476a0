//! `cempack bond` and `cempack dn` end to end: JSON keys, defaults, one-line errors, exit 2.

use std::process::Command;

fn run(args: &[&str]) -> (i32, String, String) {
    let o = Command::new(env!("CARGO_BIN_EXE_cempack"))
        .args(args)
        .output()
        .unwrap();
    (
        o.status.code().unwrap_or(-1),
        String::from_utf8_lossy(&o.stdout).into_owned(),
        String::from_utf8_lossy(&o.stderr).into_owned(),
    )
}

/// `cempack dn` at coordination 9 and saturation 0.1 with the given porosity, then `extra`.
fn dn_args<'a>(porosity: &'a str, extra: &[&'a str]) -> Vec<&'a str> {
    let mut v = vec![
        "dn",
        "--porosity",
        porosity,
        "--coordination",
        "9",
        "--saturation",
        "0.1",
    ];
    v.extend_from_slice(extra);
    v
}

#[test]
fn bond_json_has_the_issue_keys() {
    for model in ["fit", "slab", "table"] {
        let (code, out, err) = run(&[
            "bond", "--alpha", "0.2", "--gamma", "0.01", "--model", model, "--json",
        ]);
        assert_eq!(code, 0, "{err}");
        let v: serde_json::Value = serde_json::from_str(&out).unwrap();
        for key in [
            "model",
            "lambda_n",
            "lambda_t_eff",
            "beta_n",
            "beta_t",
            "kn_over_knr",
            "kt_over_ktr",
            "kt_over_kn",
            "kr_over_kn_a2",
            "extrapolated",
        ] {
            assert!(v.get(key).is_some(), "{model}: missing {key}");
        }
        assert_eq!(v["model"], model);
        // Hydrate defaults: Λ_n = 0.10283.
        assert!((v["lambda_n"].as_f64().unwrap() - 0.10283).abs() < 5e-5);
        let r = v["kn_over_knr"].as_f64().unwrap();
        assert!(r > 0.5 && r < 1.0, "{r}");
    }
}

#[test]
fn bond_human_output_is_a_table() {
    let (code, out, _) = run(&["bond", "--alpha", "0.3", "--delta", "0.4"]);
    assert_eq!(code, 0);
    assert!(
        out.contains("k_n/k_n^R") && out.contains("extrapolated"),
        "{out}"
    );
}

#[test]
fn bad_bond_input_is_one_line_and_exit_2() {
    for args in [
        vec!["bond", "--alpha", "-0.1", "--gamma", "0"],
        vec!["bond", "--alpha", "NaN", "--gamma", "0"],
        vec!["bond", "--alpha", "0.2", "--gamma", "0", "--delta", "0.1"],
        vec!["bond", "--alpha", "0.2"],
        vec!["bond", "--alpha", "0.2", "--delta", "1.5"],
        vec![
            "bond",
            "--alpha",
            "0.2",
            "--gamma",
            "0",
            "--grain-nu",
            "0.5",
        ],
        vec!["bond", "--alpha", "0.2", "--gamma", "0", "--model", "magic"],
        vec![
            "bond",
            "--alpha",
            "0.2",
            "--gamma",
            "0",
            "--b-over-a",
            "0.1",
        ],
        vec!["bond", "--alpha", "0.2", "--b-over-a", "1.5"],
        vec!["bond", "--alpha", "0.2", "--b-over-a", "NaN"],
        vec![
            "bond",
            "--alpha",
            "0.2",
            "--b-over-a",
            "0.5",
            "--delta",
            "0.5",
        ],
        dn_args("0.36", &["--scheme", "3"]),
        dn_args("1.5", &[]),
    ] {
        let (code, out, err) = run(&args);
        assert_eq!(code, 2, "{args:?}");
        assert!(out.is_empty(), "{args:?}: {out}");
        assert_eq!(err.trim_end().lines().count(), 1, "{args:?}: {err}");
        assert!(err.starts_with("error: "), "{err}");
    }
}

#[test]
fn dn_json_keys() {
    let (code, out, err) = run(&dn_args("0.36", &["--scheme", "1", "--json"]));
    assert_eq!(code, 0, "{err}");
    let v: serde_json::Value = serde_json::from_str(&out).unwrap();
    for key in ["alpha", "bulk_pa", "shear_pa"] {
        assert!(v[key].as_f64().unwrap() > 0.0, "{key}");
    }
}

#[test]
fn bond_b_over_a_is_the_contact_flag_and_delta_its_deprecated_spelling() {
    let (code, new, err) = run(&["bond", "--alpha", "0.6", "--b-over-a", "0.5", "--json"]);
    assert_eq!(code, 0, "{err}");
    assert!(err.is_empty(), "--b-over-a warns: {err}");
    let (code, old, warn) = run(&["bond", "--alpha", "0.6", "--delta", "0.5", "--json"]);
    assert_eq!(code, 0, "{warn}");
    assert_eq!(new, old, "--delta must give what --b-over-a gives");
    assert_eq!(warn.trim_end().lines().count(), 1, "{warn}");
    assert!(
        warn.starts_with("warning: ") && warn.contains("--b-over-a") && warn.contains("Δ/R"),
        "{warn}"
    );
    let v: serde_json::Value = serde_json::from_str(&new).unwrap();
    assert_eq!(v["delta"], 0.5);
    assert!(v["gamma"].is_null());
    // δ = b/a raises k_n towards the rigid punch (Fig. 3a): not the γ = 0.5 gap bond.
    let (_, gap, _) = run(&["bond", "--alpha", "0.6", "--gamma", "0.5", "--json"]);
    let g: serde_json::Value = serde_json::from_str(&gap).unwrap();
    assert!(v["kn_over_knr"].as_f64().unwrap() > g["kn_over_knr"].as_f64().unwrap());
    let (_, help, _) = run(&["bond", "--help"]);
    assert!(help.contains("--b-over-a <B_OVER_A>"), "{help}");
    assert!(help.contains("Deprecated spelling of --b-over-a"), "{help}");
}

#[test]
fn both_spellings_of_b_over_a_are_refused_naming_the_new_one() {
    let args: Vec<&str> = "bond --alpha 0.2 --b-over-a 0.5 --delta 0.5"
        .split(' ')
        .collect();
    let (code, _, err) = run(&args);
    assert_eq!(code, 2);
    assert!(
        err.contains("--b-over-a") && err.contains("--delta"),
        "{err}"
    );
}

#[test]
fn bond_c0_defaults_to_the_moduli_default_with_the_rigid_value_beside_it() {
    let (code, out, err) = run(&["bond", "--alpha", "0.2", "--gamma", "0", "--json"]);
    assert_eq!(code, 0, "{err}");
    let v: serde_json::Value = serde_json::from_str(&out).unwrap();
    assert_eq!(
        v["c0"].as_f64(),
        Some(cempack::scenario::Scenario::default().c0)
    );
    assert_eq!(v["c0"].as_f64(), Some(1.0));
    assert_eq!(v["kr_over_kn_a2"].as_f64(), Some(1.0));
    // (4 − 2ν_g)/3 with glass ν_g = 0.3.
    assert!((v["c0_rigid"].as_f64().unwrap() - 3.4 / 3.0).abs() < 1e-12);
    let (_, out, _) = run(&[
        "bond",
        "--alpha",
        "0.2",
        "--gamma",
        "0",
        "--grain-nu",
        "0.2",
        "--json",
    ]);
    let v: serde_json::Value = serde_json::from_str(&out).unwrap();
    assert_eq!(v["c0"].as_f64(), Some(1.0));
    assert!((v["c0_rigid"].as_f64().unwrap() - 1.2).abs() < 1e-12);
    let (_, out, _) = run(&[
        "bond", "--alpha", "0.2", "--gamma", "0", "--c0", "0.8", "--json",
    ]);
    let v: serde_json::Value = serde_json::from_str(&out).unwrap();
    assert_eq!(v["c0"].as_f64(), Some(0.8));
}

#[test]
fn bond_refuses_a_bond_radius_with_the_message_of_solve() {
    for alpha in ["0", "1.5", "-0.1"] {
        let (code, _, bond) = run(&["bond", "--alpha", alpha, "--gamma", "0"]);
        assert_eq!(code, 2, "bond --alpha {alpha}: {bond}");
        let (code, _, solve) = run(&["solve", "--alpha", alpha]);
        assert_eq!(code, 2, "solve --alpha {alpha}: {solve}");
        assert_eq!(bond.trim(), solve.trim(), "--alpha {alpha}");
        assert_eq!(bond.trim().lines().count(), 1, "{bond}");
    }
    let (code, _, bond) = run(&["bond", "--alpha", "0.2", "--gamma", "0", "--c0", "-1"]);
    let (_, _, solve) = run(&["solve", "--c0", "-1"]);
    assert_eq!(code, 2);
    assert_eq!(bond.trim(), solve.trim());
}
