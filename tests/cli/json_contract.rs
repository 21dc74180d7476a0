//! The `--json` output of every command is a contract: these tests pin its full key set.
//!
//! Keys are listed as paths: `solver.iterations` is a key of the `solver` object,
//! `per_sample[].bulk_pa` a key of every element of the `per_sample` array. A key added on
//! purpose goes into the sorted list of its command; a key that disappears or is renamed
//! fails here.

use serde_json::Value;
use std::collections::BTreeSet;
use std::process::Command;

fn cempack_json(args: &[&str]) -> Value {
    let o = Command::new(env!("CARGO_BIN_EXE_cempack"))
        .args(args)
        .output()
        .expect("cempack runs");
    assert!(
        o.status.success(),
        "cempack {}: {}",
        args.join(" "),
        String::from_utf8_lossy(&o.stderr)
    );
    serde_json::from_slice(&o.stdout).expect("stdout is one JSON value")
}

/// Every key path of `v` below `prefix`; arrays of objects contribute `name[].key`, arrays
/// of numbers (the elastic tensor, histogram counts) are leaves.
fn key_paths(v: &Value, prefix: &str, out: &mut BTreeSet<String>) {
    match v {
        Value::Object(m) => {
            for (k, x) in m {
                let p = if prefix.is_empty() {
                    k.clone()
                } else {
                    format!("{prefix}.{k}")
                };
                out.insert(p.clone());
                key_paths(x, &p, out);
            }
        }
        Value::Array(a) => {
            for x in a.iter().filter(|x| x.is_object()) {
                key_paths(x, &format!("{prefix}[]"), out);
            }
        }
        _ => {}
    }
}

fn assert_keys(what: &str, v: &Value, expected: &[&str]) {
    let mut got = BTreeSet::new();
    key_paths(v, "", &mut got);
    let want: BTreeSet<String> = expected.iter().map(|s| s.to_string()).collect();
    let missing: Vec<&String> = want.difference(&got).collect();
    let extra: Vec<&String> = got.difference(&want).collect();
    assert!(
        missing.is_empty() && extra.is_empty(),
        "{what}: missing keys {missing:?}, unexpected keys {extra:?}"
    );
}

/// Keys of `cempack network --json` (also the network part of every `solve` report).
const NETWORK: &[&str] = &[
    "a_mean",
    "kn",
    "kn.histogram",
    "kn.histogram.counts",
    "kn.histogram.hi",
    "kn.histogram.lo",
    "kn.max",
    "kn.mean",
    "kn.min",
    "kn.std",
    "kn_mean_egr",
    "kn_r2_ratio",
    "kt",
    "kt.histogram",
    "kt.histogram.counts",
    "kt.histogram.hi",
    "kt.histogram.lo",
    "kt.max",
    "kt.mean",
    "kt.min",
    "kt.std",
    "kt_mean_egr",
    "kt_over_kn",
    "kt_r2_ratio",
    "n_b_exceeds_a",
    "n_bonds",
    "n_contact_bonds",
    "n_extrapolated",
    "n_gap_bonds",
    "n_grains",
    "n_kept",
    "phi",
    "power_law_m",
    "saturation",
    "saturation_appendix_b",
    "saturation_appendix_b_direct",
    "time_ms",
    "x0",
    "x1",
    "z",
    "z_c",
    "z_star",
    "z_unpruned",
];

/// Numeric network keys: averaged over samples, each with a `<key>_std`.
const NETWORK_AVERAGED: &[&str] = &[
    "a_mean",
    "kn_mean_egr",
    "kn_r2_ratio",
    "kt_mean_egr",
    "kt_over_kn",
    "kt_r2_ratio",
    "n_b_exceeds_a",
    "n_bonds",
    "n_contact_bonds",
    "n_extrapolated",
    "n_gap_bonds",
    "n_grains",
    "n_kept",
    "phi",
    "power_law_m",
    "saturation",
    "saturation_appendix_b",
    "saturation_appendix_b_direct",
    "time_ms",
    "x0",
    "x1",
    "z",
    "z_c",
    "z_star",
    "z_unpruned",
];

/// Keys of one sample's moduli, estimates, references and derived values in `solve --json`.
const SOLVE_VALUES: &[&str] = &[
    "anisotropy",
    "bulk_dn_exact_s_pa",
    "bulk_dn_pa",
    "bulk_dn_zc_exact_s_pa",
    "bulk_dn_zc_pa",
    "bulk_pa",
    "bulk_reuss_pa",
    "bulk_rigid_pa",
    "bulk_rigid_punch_pa",
    "bulk_stiff_cement_pa",
    "bulk_uncemented_pa",
    "bulk_voigt_pa",
    "dn_alpha",
    "dn_alpha_exact_s",
    "dn_saturation",
    "elastic_tensor_pa",
    "g1_over_g0c",
    "g_over_g0",
    "g_over_gv",
    "g_over_k",
    "k1_over_k0c",
    "k_over_k0",
    "k_over_kv",
    "kr_over_k",
    "poisson",
    "saturation_union",
    "saturation_union_error",
    "shear_dn_exact_s_pa",
    "shear_dn_pa",
    "shear_dn_zc_exact_s_pa",
    "shear_dn_zc_pa",
    "shear_pa",
    "shear_rigid_pa",
    "shear_rigid_punch_pa",
    "shear_stiff_cement_pa",
    "shear_uncemented_pa",
    "shear_voigt_pa",
    "vp_m_s",
    "vs_m_s",
];

/// Values of `solve --json` with no `<key>_std` over bridging samples: the tensor (averaged
/// entry by entry), the name of the Dvorkin-Nur saturation, and the coating-only exact-S
/// Dvorkin-Nur variant (null for bridging).
const NOT_AVERAGED: &[&str] = &[
    "bulk_dn_exact_s_pa",
    "bulk_dn_zc_exact_s_pa",
    "dn_alpha_exact_s",
    "dn_saturation",
    "elastic_tensor_pa",
    "shear_dn_exact_s_pa",
    "shear_dn_zc_exact_s_pa",
];

/// Keys of `solve --json` outside the values.
const SOLVE_REPORT: &[&str] = &[
    "fidelity",
    "n_samples",
    "notes",
    "samples",
    "solver",
    "solver.converged",
    "solver.floppy_modes",
    "solver.iterations",
    "solver.method",
    "solver.n_bonds",
    "solver.n_grains",
    "solver.rel_residual",
    "solver.threads",
    "solver.time_ms",
    "warnings",
    "warnings[].quantities",
    "warnings[].reason",
    "warnings[].rule",
];

/// Keys of the `provenance` object of `--json` outputs, for a scenario whose source,
/// samples and morphology add the keys `extra` (relative to `provenance.scenarios[]`).
fn provenance_keys(extra: &[&str]) -> Vec<String> {
    let top = [
        "",
        ".command",
        ".commit",
        ".packs",
        ".packs[].file",
        ".packs[].sample",
        ".packs[].sha256",
        ".program",
        ".scenarios",
        ".version",
    ];
    let scenario = [
        "c0",
        "materials",
        "materials.cement",
        "materials.cement.density_kg_m3",
        "materials.cement.poisson",
        "materials.cement.shear_pa",
        "materials.grain",
        "materials.grain.density_kg_m3",
        "materials.grain.poisson",
        "materials.grain.young_pa",
        "model",
        "morphology",
        "references",
        "references.c0_sensitivity",
        "references.rigid",
        "references.rigid_punch",
        "references.saturation_union",
        "references.uncemented",
        "samples",
        "source",
        "tol",
    ];
    let mut keys: Vec<String> = top.iter().map(|k| format!("provenance{k}")).collect();
    keys.extend(
        scenario
            .iter()
            .chain(extra)
            .map(|k| format!("provenance.scenarios[].{k}")),
    );
    keys
}

const BRIDGING: &[&str] = &[
    "morphology.Bridging",
    "morphology.Bridging.alpha",
    "morphology.Bridging.h0_d",
];

/// Keys of the `aggregation` object of a report over several samples (with a solve).
const AGGREGATION: &[&str] = &[
    "aggregation",
    "aggregation.<key>_std",
    "aggregation.elastic_tensor_pa",
    "aggregation.kn",
    "aggregation.kt",
    "aggregation.solver.converged",
    "aggregation.solver.floppy_modes",
    "aggregation.solver.iterations",
    "aggregation.solver.method",
    "aggregation.solver.n_bonds",
    "aggregation.solver.n_grains",
    "aggregation.solver.rel_residual",
    "aggregation.solver.threads",
    "aggregation.solver.time_ms",
    "aggregation.values",
];

fn solve_keys(samples: bool) -> Vec<String> {
    let values = NETWORK.iter().chain(SOLVE_VALUES);
    let mut keys: Vec<String> = values
        .clone()
        .chain(SOLVE_REPORT)
        .map(|s| s.to_string())
        .collect();
    if samples {
        keys.push("per_sample".into());
        keys.extend(values.map(|k| format!("per_sample[].{k}")));
        let averaged = NETWORK_AVERAGED
            .iter()
            .chain(SOLVE_VALUES.iter().filter(|k| !NOT_AVERAGED.contains(k)));
        keys.extend(averaged.map(|k| format!("{k}_std")));
        keys.extend(AGGREGATION.iter().map(|k| k.to_string()));
        keys.extend(provenance_keys(&[BRIDGING, &["source.State"]].concat()));
    } else {
        keys.extend(provenance_keys(&[BRIDGING, &["samples.One"]].concat()));
    }
    keys
}

fn check_solve(what: &str, v: &Value, samples: bool) {
    let keys = solve_keys(samples);
    let keys: Vec<&str> = keys.iter().map(String::as_str).collect();
    assert_keys(what, v, &keys);
}

/// One sample of the embedded pack with every reference requested.
#[test]
fn solve_json_keys_with_every_reference() {
    let v = cempack_json(&[
        "solve",
        "--rigid",
        "--rigid-punch",
        "--saturation-union",
        "--c0-sensitivity",
        "--json",
    ]);
    check_solve("solve --json", &v, false);
}

/// Every sample of state 1 (means, `<key>_std`, `per_sample`) with every reference; a loose
/// tolerance keeps it quick (the key set does not depend on it).
#[test]
fn solve_json_keys_over_all_samples() {
    let v = cempack_json(&[
        "solve",
        "--state",
        "1",
        "--samples",
        "all",
        "--rigid",
        "--rigid-punch",
        "--saturation-union",
        "--c0-sensitivity",
        "--tol",
        "1e-3",
        "--json",
    ]);
    check_solve("solve --samples all --json", &v, true);
}

#[test]
fn network_json_keys() {
    let v = cempack_json(&[
        "network",
        "--bridging",
        "--alpha",
        "0.2",
        "--h0",
        "0.01",
        "--json",
    ]);
    let mut keys: Vec<String> = NETWORK.iter().map(|k| k.to_string()).collect();
    keys.extend(provenance_keys(&[BRIDGING, &["samples.One"]].concat()));
    let keys: Vec<&str> = keys.iter().map(String::as_str).collect();
    assert_keys("network --json", &v, &keys);
    let v = cempack_json(&[
        "network",
        "--coating",
        "--delta",
        "0.01",
        "--z-curve",
        "--json",
    ]);
    let prov = provenance_keys(&[
        "morphology.Coating",
        "morphology.Coating.delta",
        "samples.One",
    ]);
    let mut keys: Vec<&str> = NETWORK.to_vec();
    keys.extend(prov.iter().map(String::as_str));
    keys.extend([
        "z_curve",
        "z_curve[].h0_d",
        "z_curve[].x1",
        "z_curve[].z",
        "z_curve[].z_star",
        "z_curve[].z_unpruned",
    ]);
    assert_keys("network --z-curve --json", &v, &keys);
}

const BOND: &[&str] = &[
    "alpha",
    "beta_n",
    "beta_t",
    "c0",
    "c0_rigid",
    "delta",
    "extrapolated",
    "gamma",
    "kn_over_knr",
    "kn_over_r_pa",
    "kr_over_kn_a2",
    "kt_over_kn",
    "kt_over_ktr",
    "lambda_n",
    "lambda_t_eff",
    "model",
];

#[test]
fn bond_json_keys() {
    let v = cempack_json(&["bond", "--alpha", "0.2", "--gamma", "0.5", "--json"]);
    assert_keys("bond --gamma --json", &v, BOND);
    let v = cempack_json(&["bond", "--alpha", "0.2", "--b-over-a", "0.5", "--json"]);
    assert_keys("bond --b-over-a --json", &v, BOND);
}

const DN: &[&str] = &[
    "alpha",
    "bulk_pa",
    "coordination",
    "delta",
    "density_kg_m3",
    "dn_saturation",
    "inputs",
    "invalid_reason",
    "lambda_n",
    "lambda_tau",
    "porosity",
    "s_n",
    "s_tau",
    "saturation",
    "scheme",
    "shear_pa",
    "valid",
    "vp_m_s",
    "vs_m_s",
];

#[test]
fn dn_json_keys() {
    for scheme in ["1", "2"] {
        let v = cempack_json(&[
            "dn",
            "--porosity",
            "0.36",
            "--coordination",
            "9",
            "--saturation",
            "0.1",
            "--scheme",
            scheme,
            "--json",
        ]);
        assert_keys(&format!("dn --scheme {scheme} --json"), &v, DN);
    }
}

/// Keys of every element of `states --json` (an array, one object per state).
const STATES: &[&str] = &[
    "kappa",
    "n_grains",
    "paper_phi",
    "paper_x0",
    "paper_z_star",
    "phi",
    "phi_std",
    "pressure_pa",
    "protocol",
    "samples",
    "state",
    "x0",
    "x0_std",
    "z_star",
    "z_star_std",
];

#[test]
fn states_json_keys() {
    let v = cempack_json(&["states", "--json"]);
    let rows = v.as_array().expect("an array of states");
    assert_eq!(rows.len(), 8, "one row per paper state");
    for (k, row) in rows.iter().enumerate() {
        assert_keys(&format!("states --json row {k}"), row, STATES);
    }
}

/// `scalars_mut` and `NetworkStats::scalars` list every numeric key a sample serialises.
#[test]
fn scalar_lists_cover_every_numeric_key() {
    let mut v = cempack::scenario::SampleValues::default();
    for (_, x) in v.scalars_mut() {
        *x = Some(1.0);
    }
    v.elastic_tensor_pa = Some([[1.0; 6]; 6]);
    v.network.power_law_m = Some(1.0);
    v.network.saturation_appendix_b_direct = Some(1.0);
    let json = serde_json::to_value(&v).unwrap();
    let mut numeric: Vec<&str> = json
        .as_object()
        .unwrap()
        .iter()
        .filter(|(_, x)| x.is_number())
        .map(|(k, _)| k.as_str())
        .collect();
    numeric.sort();
    let mut listed: Vec<&str> = v.scalars().iter().map(|(k, _)| *k).collect();
    listed.extend(
        v.network
            .scalars(cempack::scenario::Count::value)
            .iter()
            .map(|(k, _)| *k),
    );
    listed.sort();
    assert_eq!(numeric, listed);
}

/// The `<key>_std` keys of an averaged report come from its statistics.
#[test]
fn spread_serialises_as_std_keys() {
    use cempack::scenario::{Spread, Stat};
    let st = Stat {
        mean: 2.0,
        std: 0.5,
        n: 3,
    };
    let json = serde_json::to_value(Spread(vec![("bulk_pa", st), ("z", st)])).unwrap();
    assert_eq!(json["bulk_pa_std"].as_f64(), Some(0.5));
    assert_eq!(json.as_object().unwrap().len(), 2);
}
