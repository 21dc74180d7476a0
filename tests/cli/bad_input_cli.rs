//! Bad-input catalogue, command-line arguments: out-of-range physics (negative or
//! zero moduli, ν ≥ 0.5, α ≤ 0 or > 1, h0 < 0, Δ < 0, NaN, inf, state out of range) and
//! malformed command lines (unknown flag, bad number, missing value, unknown subcommand).
//! Each gives one stderr line naming the parameter or flag, exit 2, no panic. clap's own
//! errors are folded into one line by `cli::one_line`; negative numbers reach the range
//! checks (`--alpha -0.1` is a value, not a flag).

use crate::bad_input_support;
use bad_input_support::*;

fn cli(args: &[&str], needles: &[&str]) -> String {
    let d = tempfile::tempdir().unwrap();
    refused(&run_in(d.path(), args), needles)
}

fn network(extra: &[&str], needles: &[&str]) -> String {
    let mut a = vec!["network"];
    a.extend(extra);
    cli(&a, needles)
}

const BR: [&str; 5] = ["--bridging", "--alpha", "0.2", "--h0", "0"];

fn br_with<'a>(extra: &[&'a str]) -> Vec<&'a str> {
    let mut v: Vec<&'a str> = BR.to_vec();
    v.extend_from_slice(extra);
    v
}

#[test]
fn negative_bond_radius_is_a_range_error_not_a_flag() {
    network(
        &["--bridging", "--alpha", "-0.1", "--h0", "0"],
        &["alpha = -0.1", "(0, 1]"],
    );
}

#[test]
fn bond_radius_above_one_is_refused() {
    network(
        &["--bridging", "--alpha", "1.5", "--h0", "0"],
        &["alpha = 1.5"],
    );
}

#[test]
fn nan_bond_radius_is_refused() {
    network(
        &["--bridging", "--alpha", "NaN", "--h0", "0"],
        &["alpha = NaN"],
    );
}

#[test]
fn negative_bonding_range_is_refused() {
    network(
        &["--bridging", "--alpha", "0.2", "--h0", "-0.01"],
        &["h0 = -0.01"],
    );
}

#[test]
fn infinite_bonding_range_is_refused() {
    network(
        &["--bridging", "--alpha", "0.2", "--h0", "inf"],
        &["h0 = inf"],
    );
}

#[test]
fn negative_coating_thickness_is_refused() {
    network(&["--coating", "--delta", "-0.01"], &["delta = -0.01"]);
}

#[test]
fn zero_cement_modulus_is_refused() {
    network(&br_with(&["--cement-g", "0"]), &["cement-g = 0", "> 0 Pa"]);
}

#[test]
fn negative_grain_modulus_is_refused() {
    network(
        &br_with(&["--grain-e", "-70e9"]),
        &["grain-e = -70000000000"],
    );
}

#[test]
fn poisson_ratio_of_one_half_is_refused() {
    network(
        &br_with(&["--grain-nu", "0.5"]),
        &["grain-nu = 0.5", "(-1, 0.5)"],
    );
    network(&br_with(&["--cement-nu", "0.7"]), &["cement-nu = 0.7"]);
}

#[test]
fn negative_angular_coefficient_is_refused() {
    network(&br_with(&["--c0", "-1"]), &["c0 = -1"]);
}

#[test]
fn state_out_of_range_is_refused() {
    network(&br_with(&["--state", "9"]), &["state = 9", "[1, 8]"]);
    network(&br_with(&["--state", "0"]), &["state = 0"]);
}

#[test]
fn solve_tolerance_must_lie_in_zero_one() {
    cli(
        &["solve", "--instant", "--tol", "0"],
        &["tol = 0", "[1e-10, 1)"],
    );
    cli(&["solve", "--instant", "--tol", "1.5"], &["tol = 1.5"]);
    // Below the round-off floor of the residual (solver::MIN_TOL) the reported residual
    // would not be ‖b − Kx‖/‖b‖.
    cli(&["solve", "--tol", "1e-16"], &["tol = ", "1e-10"]);
}

/// `--threads` takes 1 to 256, also with `--instant` (nothing to solve, still checked).
#[test]
fn solve_threads_must_lie_in_one_to_256() {
    cli(
        &["solve", "--threads", "257"],
        &["threads = 257", "[1, 256]"],
    );
    cli(&["solve", "--threads", "0"], &["threads = 0", "[1, 256]"]);
}

/// `--model` is one typed flag of the shared scenario flags: the same refusal, listing the
/// models, from every command that takes it.
#[test]
fn unknown_bond_model_is_refused() {
    for cmd in ["solve", "sweep"] {
        cli(
            &[cmd, "--model", "magic"],
            &["invalid value 'magic'", "--model", "fit, slab, table"],
        );
    }
    network(
        &br_with(&["--model", "magic"]),
        &["invalid value 'magic'", "--model"],
    );
}

#[test]
fn unknown_flag_is_one_line_with_the_usage() {
    network(
        &br_with(&["--colour"]),
        &["unexpected argument '--colour'", "usage: cempack network"],
    );
}

#[test]
fn bad_number_is_one_line_with_the_flag() {
    network(
        &["--bridging", "--alpha", "abc", "--h0", "0"],
        &["'abc'", "--alpha"],
    );
}

#[test]
fn missing_required_argument_is_one_line() {
    cli(
        &["bond"],
        &["required arguments were not provided", "--alpha"],
    );
    cli(
        &["figures"],
        &["required arguments were not provided", "--out"],
    );
}

#[test]
fn conflicting_morphologies_are_refused() {
    network(
        &[
            "--bridging",
            "--alpha",
            "0.2",
            "--h0",
            "0",
            "--coating",
            "--delta",
            "0.01",
        ],
        &["cannot be used with"],
    );
}

#[test]
fn unknown_subcommand_is_refused_with_a_suggestion() {
    cli(
        &["netwrk"],
        &["unrecognized subcommand 'netwrk'", "network"],
    );
}

#[test]
fn missing_pack_file_is_refused() {
    network(
        &br_with(&["--pack", "nope.cpk"]),
        &["nope.cpk", "No such file"],
    );
}

#[test]
fn help_and_version_are_not_errors() {
    let d = tempfile::tempdir().unwrap();
    for a in [&["--version"][..], &["network", "--help"]] {
        let out = run_in(d.path(), a);
        assert_eq!(out.status.code(), Some(0), "{a:?}: {out:?}");
        assert!(out.stderr.is_empty() && !out.stdout.is_empty(), "{a:?}");
    }
}

/// `--model slab|table` run the slab and table bond models. On a small
/// simple cubic pack (27 grains, 81 contact bonds) the table agrees with the slab within 1e-3 in ⟨k_n⟩ and
/// ⟨k_t⟩ (the table's measured error against the slab is ≤ 4.6e-4).
#[test]
fn network_runs_the_slab_and_table_models() {
    use cempack::pack::{format, lattice};
    let p = lattice::lattice_pack(lattice::Lattice::Sc, 3, 2.0 - 1e-3, [0.1, 0.2, 0.3]).unwrap();
    let d = tempfile::tempdir().unwrap();
    std::fs::write(d.path().join("p.cpk"), format::encode(&p).unwrap()).unwrap();
    let mean = |model: &str, key: &str| -> f64 {
        let mut args = vec!["network"];
        args.extend(br_with(&["--pack", "p.cpk", "--json", "--model", model]));
        let out = run_in(d.path(), &args);
        assert_eq!(out.status.code(), Some(0), "{model}: {out:?}");
        let v: serde_json::Value = serde_json::from_slice(&out.stdout).unwrap();
        assert_eq!(v["n_bonds"], 81, "{model}");
        v[key]["mean"].as_f64().unwrap()
    };
    for key in ["kn", "kt"] {
        let (slab, table, fit) = (mean("slab", key), mean("table", key), mean("fit", key));
        assert!(
            (table - slab).abs() <= 1e-3 * slab,
            "{key}: table {table} vs slab {slab}"
        );
        // The fit is a different model (±5 % by the paper): only check it is the same scale.
        assert!(
            (fit - slab).abs() <= 0.2 * slab,
            "{key}: fit {fit} vs slab {slab}"
        );
    }
}
