//! `cempack network` and `cempack import` end to end.

use std::process::Command;

fn cempack(args: &[&str]) -> std::process::Output {
    Command::new(env!("CARGO_BIN_EXE_cempack"))
        .args(args)
        .output()
        .unwrap()
}

const DUMP: &str = concat!(
    env!("CARGO_MANIFEST_DIR"),
    "/tests/data/lammps-direct-4000-seed12345.dump"
);

#[test]
fn json_has_the_network_keys() {
    let o = cempack(&[
        "network",
        "--pack",
        DUMP,
        "--bridging",
        "--alpha",
        "0.2",
        "--h0",
        "0.01",
        "--json",
    ]);
    assert!(o.status.success(), "{}", String::from_utf8_lossy(&o.stderr));
    let v: serde_json::Value = serde_json::from_slice(&o.stdout).unwrap();
    for k in [
        "n_grains",
        "n_kept",
        "x0",
        "x1",
        "z",
        "z_star",
        "n_bonds",
        "n_contact_bonds",
        "n_gap_bonds",
        "saturation",
        "saturation_appendix_b",
        "kn_mean_egr",
        "kt_mean_egr",
        "phi",
        "time_ms",
    ] {
        assert!(v.get(k).is_some_and(|x| !x.is_null()), "missing {k}");
    }
    assert_eq!(v["n_grains"], 4000);
    assert!((v["phi"].as_f64().unwrap() - 0.5973).abs() < 5e-5);
    let n = v["n_bonds"].as_u64().unwrap();
    assert_eq!(
        n,
        v["n_contact_bonds"].as_u64().unwrap() + v["n_gap_bonds"].as_u64().unwrap()
    );
}

/// The statistics of `network --json` with `args`, without the timing (and its spread) and
/// the provenance.
fn stats(args: &[&str]) -> serde_json::Value {
    let mut a = vec!["network", "--json"];
    a.extend_from_slice(args);
    let o = cempack(&a);
    assert!(o.status.success(), "{}", String::from_utf8_lossy(&o.stderr));
    let mut v: serde_json::Value = serde_json::from_slice(&o.stdout).unwrap();
    let m = v.as_object_mut().unwrap();
    m.remove("time_ms");
    m.remove("time_ms_std");
    // The statistics only: the provenance records how each was asked for (command line,
    // a preset's samples and tolerance) and is tested in provenance.rs.
    m.remove("provenance");
    v
}

/// `network` takes the scenario flags of `solve`: without flags it describes the default
/// scenario (bridging, α = 0.2, h0 = 0.01 d on the embedded pack), a preset sets every
/// field and flags override it; a preset's "all samples" averages them, as `--samples all`.
#[test]
fn network_takes_the_scenario_flags_and_presets_of_solve() {
    let default = stats(&[]);
    assert_eq!(
        default,
        stats(&["--bridging", "--alpha", "0.2", "--h0", "0.01"])
    );
    assert_eq!(
        stats(&["--alpha", "0.3"]),
        stats(&["--bridging", "--alpha", "0.3", "--h0", "0.01"])
    );
    let preset = concat!(env!("CARGO_MANIFEST_DIR"), "/presets/coating-state3.ron");
    let coated = stats(&[
        "--state",
        "3",
        "--samples",
        "all",
        "--coating",
        "--delta",
        "0.01",
    ]);
    assert_eq!(stats(&["--preset", preset]), coated);
    assert_ne!(coated, default);
    // A flag overrides the preset's field.
    assert_eq!(
        stats(&["--preset", preset, "--delta", "0.02"]),
        stats(&[
            "--state",
            "3",
            "--samples",
            "all",
            "--coating",
            "--delta",
            "0.02"
        ])
    );
    // The model flag is the typed one of `solve`.
    let table = stats(&["--model", "table"]);
    assert_eq!(table["n_bonds"], default["n_bonds"]);
    assert_ne!(table["kn"], default["kn"]);
}

#[test]
fn absent_state_is_reported_with_exit_2() {
    let o = cempack(&[
        "network",
        "--state",
        "3",
        "--sample",
        "17",
        "--coating",
        "--delta",
        "0.01",
    ]);
    assert_eq!(o.status.code(), Some(2));
    let e = String::from_utf8_lossy(&o.stderr);
    assert!(e.contains("not") && e.contains("state 3"), "{e}");
}

#[test]
fn bad_parameter_is_exit_2_with_its_name() {
    let o = cempack(&["network", "--bridging", "--alpha", "0.2", "--h0", "0.9"]);
    assert_eq!(o.status.code(), Some(2));
    assert!(String::from_utf8_lossy(&o.stderr).contains("h0"));
}

#[test]
fn help_states_the_units() {
    let o = cempack(&["network", "--help"]);
    let h = String::from_utf8_lossy(&o.stdout);
    assert!(
        h.contains("units of the grain diameter d") && h.contains("units of the grain radius R"),
        "{h}"
    );
}

#[test]
fn import_writes_a_loadable_pack_and_says_forces_are_normal_only() {
    let dir = tempfile::tempdir().unwrap();
    let out = dir.path().join("p.cpk");
    let o = cempack(&[
        "import",
        DUMP,
        "--out",
        out.to_str().unwrap(),
        "--seed",
        "12345",
    ]);
    assert!(o.status.success(), "{}", String::from_utf8_lossy(&o.stderr));
    assert!(String::from_utf8_lossy(&o.stdout).contains("tangential forces unknown"));
    let p = cempack::pack::load(&out).unwrap();
    assert_eq!((p.n(), p.contacts.len()), (4000, 8672));
    // Reproducible: a second import gives the same bytes. (The embedded default is the DEM
    // state 2, not this import.)
    let out2 = dir.path().join("p2.cpk");
    let o = cempack(&[
        "import",
        DUMP,
        "--out",
        out2.to_str().unwrap(),
        "--seed",
        "12345",
    ]);
    assert!(o.status.success(), "{}", String::from_utf8_lossy(&o.stderr));
    assert!(
        std::fs::read(&out).unwrap() == std::fs::read(&out2).unwrap(),
        "two imports differ"
    );
}

/// A dump without a single overlap (8 grains of radius 0.58 m, simple cubic, spacing 1.2 m,
/// periodic 2.4 m box, Φ 0.47): no contact, so P is 0, stored as +0, never "−0";
/// `cempack import` refuses it (nothing to cement under load), naming the reason.
#[test]
fn a_dump_without_contacts_has_a_pressure_of_plus_zero_and_is_refused() {
    let dir = tempfile::tempdir().unwrap();
    let mut dump =
        String::from("ITEM: TIMESTEP\n0\nITEM: NUMBER OF ATOMS\n8\nITEM: BOX BOUNDS pp pp pp\n");
    dump.push_str(&"0.0 2.4\n".repeat(3));
    dump.push_str("ITEM: ATOMS id type x y z radius\n");
    for id in 0..8 {
        let (x, y, z) = (
            1.2 * (id & 1) as f64,
            0.6 * (id & 2) as f64,
            0.3 * (id & 4) as f64,
        );
        dump.push_str(&format!("{} 1 {x} {y} {z} 0.58\n", id + 1));
    }
    let src = dir.path().join("gap.dump");
    std::fs::write(&src, &dump).unwrap();
    let out = dir.path().join("gap.cpk");
    let o = cempack(&[
        "import",
        src.to_str().unwrap(),
        "--out",
        out.to_str().unwrap(),
    ]);
    assert_eq!(o.status.code(), Some(2));
    let err = String::from_utf8_lossy(&o.stderr);
    assert!(err.contains("no force-carrying contacts"), "{err}");
    assert!(!out.exists());
    let p = cempack::pack::lammps::import(&dump, "gap.dump", &Default::default()).unwrap();
    assert!(p.contacts.is_empty());
    assert!(
        p.meta.pressure_pa == 0.0 && p.meta.pressure_pa.is_sign_positive(),
        "stored P = {:?}",
        p.meta.pressure_pa
    );
    assert_eq!(cempack::cli::import::pressure_text(-0.0), "0 Pa");
    assert_eq!(cempack::cli::import::pressure_text(98300.0), "9.8300e4 Pa");
}

/// `--samples all` averages every sample of the state: each mean is the mean of the
/// one-sample runs, each `<key>_std` their sample standard deviation (n − 1).
#[test]
fn samples_all_gives_the_mean_and_spread_of_the_samples() {
    let flags = [
        "--state",
        "3",
        "--bridging",
        "--alpha",
        "0.2",
        "--h0",
        "0.01",
    ];
    let mut all_args = vec!["--samples", "all"];
    all_args.extend(flags);
    let all = stats(&all_args);
    let samples = all["samples"].as_array().expect("samples listed").clone();
    assert_eq!(all["n_samples"], samples.len());
    assert!(samples.len() >= 2, "{all}");
    let singles: Vec<serde_json::Value> = samples
        .iter()
        .map(|k| {
            let k = k.as_u64().unwrap().to_string();
            let mut a = vec!["--sample", k.as_str()];
            a.extend(flags);
            stats(&a)
        })
        .collect();
    for key in ["z", "z_star", "x1", "saturation", "n_bonds"] {
        let x: Vec<f64> = singles.iter().map(|v| v[key].as_f64().unwrap()).collect();
        let n = x.len() as f64;
        let mean = x.iter().sum::<f64>() / n;
        let std = (x.iter().map(|v| (v - mean).powi(2)).sum::<f64>() / (n - 1.0)).sqrt();
        let got = all[key].as_f64().unwrap();
        assert!(
            (got - mean).abs() <= 1e-12 * mean.abs(),
            "{key}: {got} vs {mean}"
        );
        let got_std = all[format!("{key}_std")].as_f64().unwrap();
        assert!(
            (got_std - std).abs() <= 1e-9 * std.max(1e-300),
            "{key}_std: {got_std} vs {std}"
        );
    }
    assert!(
        x_differs(&singles, "z"),
        "the samples should differ, or the test shows nothing"
    );
}

fn x_differs(v: &[serde_json::Value], key: &str) -> bool {
    v.windows(2).any(|w| w[0][key] != w[1][key])
}

#[test]
fn samples_all_refuses_what_shows_one_sample() {
    for extra in [&["--z-curve"][..], &["--export-3d", "x.vtp"][..]] {
        let mut a = vec!["network", "--state", "3", "--samples", "all"];
        a.extend(extra);
        let o = cempack(&a);
        assert_eq!(o.status.code(), Some(2), "{extra:?}");
        let err = String::from_utf8_lossy(&o.stderr);
        assert!(err.contains("--sample"), "{extra:?}: {err}");
        assert_eq!(err.trim().lines().count(), 1, "{err}");
    }
    let o = cempack(&["network", "--samples", "all"]);
    assert_eq!(o.status.code(), Some(2));
    assert!(String::from_utf8_lossy(&o.stderr).contains("embedded pack is one sample"));
}
