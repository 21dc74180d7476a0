//! `cempack dn --samples all`: Dvorkin-Nur on every sample's network (a state's, or a set of
//! one's own packs), each with its own porosity, coordination and saturation, averaged with
//! the sample standard deviation of `solve`'s all-samples values; every sample's inputs and
//! validity recorded.

use crate::bad_input_support::refused;
use crate::json_support::{f, json, run};
use serde_json::Value;
use std::path::Path;

/// Mean and sample standard deviation (n − 1), summed in the order given.
fn mean_std(x: &[f64]) -> (f64, f64) {
    let n = x.len() as f64;
    let mean = x.iter().sum::<f64>() / n;
    let var = x.iter().map(|v| (v - mean) * (v - mean)).sum::<f64>() / (n - 1.0);
    (mean, var.sqrt())
}

/// `set` holds, for each averaged key, the mean and spread of the single runs `ones`, bit
/// for bit, and each single run as its per-sample record.
fn is_the_mean_of(set: &Value, ones: &[Value]) {
    assert_eq!(set["n_samples"], ones.len());
    let keys = ["porosity", "coordination", "saturation", "alpha", "bulk_pa"];
    for key in keys.into_iter().chain(["shear_pa", "vp_m_s", "vs_m_s"]) {
        let x: Vec<f64> = ones.iter().map(|o| f(o, key)).collect();
        for (k, one) in x.iter().enumerate() {
            assert_eq!(
                f(&set["per_sample"][k], key).to_bits(),
                one.to_bits(),
                "{key} {k}"
            );
        }
        let (mean, std) = mean_std(&x);
        assert_eq!(f(set, key).to_bits(), mean.to_bits(), "{key} mean");
        let got = f(set, &format!("{key}_std"));
        assert!(std > 0.0, "{key}: the samples differ");
        assert_eq!(got.to_bits(), std.to_bits(), "{key} std {got} {std}");
    }
    for (k, one) in ones.iter().enumerate() {
        assert_eq!(set["per_sample"][k]["valid"], one["valid"], "{k}");
        assert_eq!(
            set["per_sample"][k]["invalid_reason"],
            one["invalid_reason"]
        );
    }
}

#[test]
fn dn_over_a_states_samples_is_the_mean_and_spread_of_the_single_runs() {
    let flags = ["--state", "1", "--h0", "0", "--alpha", "0.25"];
    let set = json(&[&["dn", "--json", "--samples", "all"][..], &flags].concat());
    let n = set["samples"].as_array().unwrap().len();
    assert!(n >= 2, "{set}");
    let ones: Vec<Value> = (0..n)
        .map(|k| {
            let k = k.to_string();
            json(&[&["dn", "--json", "--sample", k.as_str()][..], &flags].concat())
        })
        .collect();
    is_the_mean_of(&set, &ones);
    assert_eq!(set["scheme"], 1);
    assert_eq!(set["valid"], true, "{set}");
    assert!(
        set["aggregation"]["<key>_std"]
            .as_str()
            .unwrap()
            .contains("n − 1"),
        "{set}"
    );
    assert_eq!(set["provenance"]["packs"].as_array().unwrap().len(), n);
    // The text names the estimator as `solve` does and lists each sample's inputs.
    let out = run(&[&["dn", "--samples", "all"][..], &flags].concat());
    let text = String::from_utf8_lossy(&out.stdout);
    assert!(
        text.contains(&format!(
            "(means over {n} samples; ± is the sample standard deviation"
        )),
        "{text}"
    );
    assert_eq!(
        text.lines().filter(|l| l.starts_with("sample ")).count(),
        n,
        "{text}"
    );
    assert!(
        text.lines()
            .any(|l| l.starts_with("K (GPa)") && l.contains(" ± ")),
        "{text}"
    );
}

#[test]
fn dn_over_a_set_of_packs_records_each_packs_validity() {
    let pack = |k: usize| {
        Path::new(env!("CARGO_MANIFEST_DIR"))
            .join(format!("assets/states/s3_{k}.cpk"))
            .display()
            .to_string()
    };
    let packs: Vec<String> = (0..3).map(pack).collect();
    let mut args = vec![
        "dn",
        "--json",
        "--samples",
        "all",
        "--coating",
        "--delta",
        "0.02",
    ];
    for p in &packs {
        args.extend(["--pack", p.as_str()]);
    }
    let set = json(&args);
    let ones: Vec<Value> = packs
        .iter()
        .map(|p| json(&["dn", "--json", "--coating", "--delta", "0.02", "--pack", p]))
        .collect();
    is_the_mean_of(&set, &ones);
    assert_eq!(set["scheme"], 2);
    // Bridging at the default h0 > 0 is outside the scheme: every sample says so, by index.
    let mut args = vec!["dn", "--json", "--samples", "all"];
    for p in &packs {
        args.extend(["--pack", p.as_str()]);
    }
    let bad = json(&args);
    assert_eq!(bad["valid"], false);
    let why = bad["invalid_reason"].as_str().unwrap();
    assert!(
        why.starts_with("sample 0: ") && why.contains("sample 2: "),
        "{why}"
    );
    assert_eq!(bad["per_sample"][1]["valid"], false);
    // A mean needs two samples.
    refused(
        &run(&["dn", "--samples", "all", "--pack", &packs[0]]),
        &["samples", "one pack"],
    );
}
