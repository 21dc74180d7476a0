//! `cempack states --json`: every state listed with its keys (protocol, P, κ, Φ, z*, x0 and
//! the paper's values); shipped ones measured.

use std::process::Command;

#[test]
fn states_json_has_the_keys_and_the_paper_values() {
    let o = Command::new(env!("CARGO_BIN_EXE_cempack"))
        .args(["states", "--json"])
        .output()
        .unwrap();
    assert!(o.status.success(), "{}", String::from_utf8_lossy(&o.stderr));
    let v: serde_json::Value = serde_json::from_slice(&o.stdout).unwrap();
    let rows = v.as_array().unwrap();
    assert_eq!(rows.len(), 8);
    let keys = [
        "state",
        "protocol",
        "pressure_pa",
        "kappa",
        "phi",
        "phi_std",
        "z_star",
        "z_star_std",
        "x0",
        "x0_std",
        "paper_phi",
        "paper_z_star",
        "paper_x0",
        "n_grains",
        "samples",
    ];
    for r in rows {
        for k in keys {
            assert!(r.get(k).is_some(), "missing key {k} in {r}");
        }
    }
    // One sample has no spread: null, not 0; two or more: a number.
    for r in rows {
        let n = r["samples"].as_u64().unwrap();
        for k in ["phi_std", "z_star_std", "x0_std"] {
            if n < 2 {
                assert!(
                    r[k].is_null(),
                    "{k} of a {n}-sample state should be null: {r}"
                );
            } else {
                assert!(r[k].as_f64().unwrap() >= 0.0, "{k}: {r}");
            }
        }
    }
    let s2 = &rows[1];
    assert_eq!(s2["protocol"], "D");
    assert_eq!(s2["paper_phi"], 0.594);
    // State 2 sample 0 is shipped (it is also the embedded default).
    assert!(s2["samples"].as_u64().unwrap() >= 1);
    let phi = s2["phi"].as_f64().unwrap();
    assert!(phi > 0.55 && phi < 0.65, "Φ {phi}");
    // κ = (Ẽ_g/P)^(2/3): 8395 at 100 kPa for glass (Table 1).
    assert!((s2["kappa"].as_f64().unwrap() - 8395.0).abs() < 1.0);
}

#[test]
fn states_text_shows_no_spread_for_one_sample() {
    let o = Command::new(env!("CARGO_BIN_EXE_cempack"))
        .arg("states")
        .output()
        .unwrap();
    assert!(o.status.success());
    let text = String::from_utf8_lossy(&o.stdout);
    assert!(!text.contains("±0.0000 "), "{text}");
    for line in text.lines().filter(|l| l.ends_with("samples 1")) {
        assert!(line.contains("(n=1)") && !line.contains('±'), "{line}");
    }
}
