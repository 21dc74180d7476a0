//! Sample sets of one's own: several `--pack` files (or a folder of them) with
//! `--samples all` are averaged over exactly those packs, each named with its SHA-256; a set
//! mixing materials or states is refused; `solve` and `sweep` take the same samples by
//! default.

use crate::bad_input_support::refused;
use crate::json_support::{f, json, run};
use serde_json::Value;
use std::path::{Path, PathBuf};

fn repo(rel: &str) -> PathBuf {
    Path::new(env!("CARGO_MANIFEST_DIR")).join(rel)
}

/// A shipped state pack file, as a string.
fn state_pack(state: u8, k: usize) -> String {
    repo(&format!("assets/states/s{state}_{k}.cpk"))
        .display()
        .to_string()
}

#[test]
fn a_set_of_three_packs_is_the_mean_and_spread_of_the_three_single_solves() {
    let packs: Vec<String> = (0..3).map(|k| state_pack(1, k)).collect();
    let mut args = vec!["solve", "--no-uncemented", "--json", "--samples", "all"];
    for p in &packs {
        args.extend(["--pack", p.as_str()]);
    }
    let set = json(&args);
    let ones: Vec<Value> = packs
        .iter()
        .map(|p| json(&["solve", "--no-uncemented", "--json", "--pack", p]))
        .collect();
    assert_eq!(set["n_samples"], 3);
    for key in ["bulk_pa", "shear_pa"] {
        let x: Vec<f64> = ones.iter().map(|o| f(o, key)).collect();
        for (k, one) in x.iter().enumerate() {
            // Each pack of the set is solved as it is alone, bit for bit.
            assert_eq!(
                f(&set["per_sample"][k], key).to_bits(),
                one.to_bits(),
                "{key} {k}"
            );
        }
        let mean = x.iter().sum::<f64>() / 3.0;
        let std = (x.iter().map(|v| (v - mean).powi(2)).sum::<f64>() / 2.0).sqrt();
        assert!((f(&set, key) - mean).abs() <= 1e-12 * mean, "{key} mean");
        let got = f(&set, &format!("{key}_std"));
        assert!(
            std > 0.0 && (got - std).abs() <= 1e-9 * std,
            "{key} std {got} {std}"
        );
    }
    // The provenance names each pack of the set with its own checksum, in order.
    let listed = set["provenance"]["packs"].as_array().unwrap();
    assert_eq!(listed.len(), 3, "{listed:?}");
    for (k, (d, one)) in listed.iter().zip(&ones).enumerate() {
        assert_eq!(d["sample"], k);
        assert_eq!(d["file"], packs[k].as_str());
        assert_eq!(d["sha256"], one["provenance"]["packs"][0]["sha256"]);
    }
}

#[test]
fn the_text_report_of_a_set_names_each_pack() {
    let (a, b) = (state_pack(1, 0), state_pack(1, 1));
    let o = run(&[
        "solve",
        "--pack",
        &a,
        "--pack",
        &b,
        "--samples",
        "all",
        "--tol",
        "1e-3",
        "--no-uncemented",
    ]);
    let out = String::from_utf8_lossy(&o.stdout);
    assert!(o.status.success(), "{}", String::from_utf8_lossy(&o.stderr));
    for (k, p) in [&a, &b].iter().enumerate() {
        let line = out
            .lines()
            .find(|l| l.starts_with(&format!("pack {k}: {p} (sha256 ")))
            .unwrap_or_else(|| panic!("pack {k} in {out}"));
        assert!(line.contains("K = ") && line.contains(" GPa"), "{line}");
    }
}

#[test]
fn a_folder_is_its_pack_files_in_name_order() {
    let d = tempfile::tempdir().unwrap();
    for k in [1, 0] {
        std::fs::copy(state_pack(1, k), d.path().join(format!("s1_{k}.cpk"))).unwrap();
    }
    std::fs::write(d.path().join("notes.txt"), "not a pack").unwrap();
    let dir = d.path().display().to_string();
    let v = json(&[
        "solve",
        "--pack",
        &dir,
        "--samples",
        "all",
        "--instant",
        "--json",
    ]);
    let files: Vec<&str> = v["provenance"]["packs"]
        .as_array()
        .unwrap()
        .iter()
        .map(|p| p["file"].as_str().unwrap())
        .collect();
    let want: Vec<String> = ["s1_0.cpk", "s1_1.cpk"]
        .iter()
        .map(|n| d.path().join(n).display().to_string())
        .collect();
    assert_eq!(files, want);
    let empty = tempfile::tempdir().unwrap();
    let e = empty.path().display().to_string();
    refused(
        &run(&["solve", "--pack", &e, "--instant"]),
        &[&e, "directory without a .cpk or .dump"],
    );
}

#[test]
fn a_set_mixing_states_or_naming_a_pack_twice_is_refused() {
    let (s1, s2, s6) = (state_pack(1, 0), state_pack(2, 0), state_pack(6, 0));
    let set = |a: &str, b: &str| {
        vec![
            "solve".to_string(),
            "--pack".into(),
            a.into(),
            "--pack".into(),
            b.into(),
            "--samples".into(),
            "all".into(),
            "--instant".into(),
        ]
    };
    let args = set(&s1, &s2);
    let args: Vec<&str> = args.iter().map(String::as_str).collect();
    refused(
        &run(&args),
        &[
            "s2_0.cpk",
            "s1_0.cpk",
            "protocol",
            "same material and state",
        ],
    );
    // States 2 and 6 share the protocol, at 100 kPa and 1 kPa.
    let args = set(&s2, &s6);
    let args: Vec<&str> = args.iter().map(String::as_str).collect();
    refused(&run(&args), &["s6_0.cpk", "confining pressure"]);
    let args = set(&s1, &s1);
    let args: Vec<&str> = args.iter().map(String::as_str).collect();
    refused(&run(&args), &["s1_0.cpk", "named twice"]);
}

#[test]
fn several_packs_without_a_choice_of_samples_are_refused() {
    let (a, b) = (state_pack(1, 0), state_pack(1, 1));
    refused(
        &run(&["solve", "--pack", &a, "--pack", &b, "--instant"]),
        &["pack", "--samples all", "--sample K"],
    );
    // One of the set, by index, is that pack alone.
    let one = json(&[
        "solve",
        "--pack",
        &a,
        "--pack",
        &b,
        "--sample",
        "1",
        "--instant",
        "--json",
    ]);
    let alone = json(&["solve", "--pack", &b, "--instant", "--json"]);
    assert_eq!(one["z"], alone["z"]);
    assert_eq!(one["provenance"]["packs"][0]["file"], b.as_str());
}

#[test]
fn network_and_sweep_average_over_the_set() {
    let (a, b) = (state_pack(1, 0), state_pack(1, 1));
    let net = json(&[
        "network",
        "--pack",
        &a,
        "--pack",
        &b,
        "--samples",
        "all",
        "--json",
    ]);
    let za = json(&["network", "--pack", &a, "--json"]);
    let zb = json(&["network", "--pack", &b, "--json"]);
    let mean = (f(&za, "z") + f(&zb, "z")) / 2.0;
    assert!((f(&net, "z") - mean).abs() < 1e-12, "{} {mean}", net["z"]);
    let o = run(&[
        "sweep",
        "--param",
        "alpha",
        "--values",
        "0.2",
        "--pack",
        &a,
        "--pack",
        &b,
        "--samples",
        "all",
        "--tol",
        "1e-3",
        "--no-uncemented",
        "--jsonl",
        "--wide",
    ]);
    assert!(o.status.success(), "{}", String::from_utf8_lossy(&o.stderr));
    let row: Value = serde_json::from_slice(&o.stdout).unwrap();
    assert_eq!(row["n_samples"], 2, "{row}");
    assert_eq!(row["in_source"], format!("{a};{b}").as_str());
}

#[test]
fn solve_and_a_one_point_sweep_take_the_same_samples_and_give_the_same_k() {
    // A sweep pins each solve to one thread (rows the same however the work is split), so
    // the solve it equals bit for bit is the one-thread solve.
    let solve = json(&[
        "solve",
        "--state",
        "2",
        "--threads",
        "1",
        "--no-uncemented",
        "--json",
    ]);
    let o = run(&[
        "sweep",
        "--param",
        "alpha",
        "--values",
        "0.2",
        "--state",
        "2",
        "--no-uncemented",
        "--jsonl",
        "--wide",
    ]);
    assert!(o.status.success(), "{}", String::from_utf8_lossy(&o.stderr));
    let row: Value = serde_json::from_slice(&o.stdout).unwrap();
    assert_eq!(row["n_samples"], solve["n_samples"]);
    assert_eq!(row["samples.0"], solve["samples"][0]);
    for key in ["bulk_pa", "shear_pa"] {
        assert_eq!(f(&row, key).to_bits(), f(&solve, key).to_bits(), "{key}");
    }
}
