//! `cempack dn` on the network of a scenario: the network's porosity, coordination and
//! saturation, the scheme following the morphology, the inputs and the validity recorded;
//! the same numbers as the estimates beside a solve.

use crate::bad_input_support::refused;
use crate::json_support::{f, json, run};
use serde_json::Value;

#[test]
fn dn_on_a_bridging_network_is_scheme_1_with_its_inputs_as_beside_a_solve() {
    let flags = ["--state", "1", "--h0", "0", "--alpha", "0.25"];
    let dn = json(&[&["dn", "--json"][..], &flags].concat());
    let solve = json(&[&["solve", "--instant", "--json"][..], &flags].concat());
    assert_eq!(dn["scheme"], 1);
    assert_eq!(dn["inputs"], "network");
    assert_eq!(
        f(&dn, "porosity").to_bits(),
        (1.0 - f(&solve, "phi")).to_bits()
    );
    assert_eq!(dn["coordination"], solve["z"]);
    assert_eq!(dn["saturation"], solve["saturation"]);
    assert_eq!(
        f(&dn, "bulk_pa").to_bits(),
        f(&solve, "bulk_dn_pa").to_bits()
    );
    assert_eq!(
        f(&dn, "shear_pa").to_bits(),
        f(&solve, "shear_dn_pa").to_bits()
    );
    assert_eq!(dn["valid"], true, "{dn}");
    assert_eq!(dn["invalid_reason"], Value::Null);
    assert_eq!(dn["provenance"]["scenarios"][0]["source"]["State"], 1);
    // An explicit scheme still takes effect.
    let two = json(&[&["dn", "--json", "--scheme", "2"][..], &flags].concat());
    assert_eq!(two["scheme"], 2);
    assert_ne!(two["bulk_pa"], dn["bulk_pa"]);
}

#[test]
fn dn_on_a_coating_network_is_scheme_2_from_its_saturation() {
    let flags = ["--state", "1", "--coating", "--delta", "0.02"];
    let dn = json(&[&["dn", "--json"][..], &flags].concat());
    let solve = json(&[&["solve", "--instant", "--json"][..], &flags].concat());
    assert_eq!(dn["scheme"], 2);
    assert_eq!(dn["dn_saturation"], "S");
    assert_eq!(
        f(&dn, "bulk_pa").to_bits(),
        f(&solve, "bulk_dn_exact_s_pa").to_bits()
    );
    assert_eq!(dn["valid"], true, "{dn}");
}

#[test]
fn dn_says_when_its_inputs_are_outside_the_scheme() {
    // The default bridging range h0 = 0.01 d bonds across gaps.
    let v = json(&["dn", "--state", "1", "--json"]);
    assert_eq!(v["valid"], false);
    assert!(
        v["invalid_reason"].as_str().unwrap().contains("h0 > 0"),
        "{v}"
    );
    let text = run(&["dn", "--state", "1"]);
    let out = String::from_utf8_lossy(&text.stdout);
    assert!(
        out.lines()
            .any(|l| l.starts_with("valid") && l.contains("no: ")),
        "{out}"
    );
    assert!(
        out.lines().any(|l| l.starts_with("coordination C")),
        "{out}"
    );
    for (s, why) in [("0", "S = 0"), ("1", "S = 1")] {
        let v = json(&[
            "dn",
            "--porosity",
            "0.36",
            "--coordination",
            "9",
            "--saturation",
            s,
            "--json",
        ]);
        assert_eq!(v["inputs"], "given");
        assert_eq!(v["valid"], false, "{v}");
        assert!(v["invalid_reason"].as_str().unwrap().contains(why), "{v}");
    }
    let ok = json(&[
        "dn",
        "--porosity",
        "0.36",
        "--coordination",
        "9",
        "--saturation",
        "0.1",
        "--json",
    ]);
    assert_eq!(ok["valid"], true, "{ok}");
}

#[test]
fn dn_refuses_flags_that_would_not_take_effect() {
    refused(
        &run(&["dn", "--state", "1", "--c0", "0.5"]),
        &["c0", "does not change"],
    );
    refused(
        &run(&["dn", "--state", "1", "--model", "slab"]),
        &["model", "does not change"],
    );
    refused(
        &run(&[
            "dn",
            "--porosity",
            "0.36",
            "--coordination",
            "9",
            "--saturation",
            "0.1",
            "--state",
            "2",
        ]),
        &["--state", "choose one"],
    );
    refused(
        &run(&["dn", "--porosity", "0.36"]),
        &["--coordination --saturation", "missing"],
    );
}
