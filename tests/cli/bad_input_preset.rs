//! Bad-input catalogue, presets: each malformed or out-of-range preset is refused
//! by the real binary with one line `error: file:line:col: …` naming the problem, exit 2.
//! Most cases go through `cempack preset check`; the last ones through `cempack --preset`
//! and `cempack solve --preset`, and the save path.

use crate::bad_input_support;
use bad_input_support::*;
use std::path::Path;

/// The shipped default preset with `from` replaced by `to` (checked to occur).
fn default_with(from: &str, to: &str) -> String {
    let src = Path::new(env!("CARGO_MANIFEST_DIR")).join("presets/default.ron");
    let text = std::fs::read_to_string(src).unwrap();
    assert!(text.contains(from), "{from:?} not in the default preset");
    text.replacen(from, to, 1)
}

/// Write `text` to p.ron and check it; returns the stderr line.
fn check(text: &str, needles: &[&str]) -> String {
    let d = tempfile::tempdir().unwrap();
    std::fs::write(d.path().join("p.ron"), text).unwrap();
    refused(&run_in(d.path(), &["preset", "check", "p.ron"]), needles)
}

/// Line (1-based) of the first line of `text` containing `s`.
fn line_of(text: &str, s: &str) -> String {
    let k = text.lines().position(|l| l.contains(s)).expect("present");
    format!("p.ron:{}:", k + 1)
}

#[test]
fn the_default_preset_passes_the_check() {
    let d = tempfile::tempdir().unwrap();
    std::fs::write(d.path().join("p.ron"), default_with("c0: 1.0", "c0: 1.0")).unwrap();
    let out = run_in(d.path(), &["preset", "check", "p.ron"]);
    assert_eq!(out.status.code(), Some(0), "{out:?}");
    assert!(String::from_utf8_lossy(&out.stdout).contains("p.ron: ok"));
}

#[test]
fn malformed_ron_names_line_and_column() {
    let t = default_with("c0: 1.0,", "c0: 1.0,,");
    check(&t, &[&line_of(&t, "c0: 1.0,,"), "Expected identifier"]);
}

#[test]
fn unclosed_parenthesis_is_reported() {
    check(
        "(\n    version: 1,\n    scenario: (\n",
        &["p.ron:", "Unexpected end"],
    );
}

#[test]
fn unknown_field_is_named() {
    let t = default_with("c0: 1.0,", "c0: 1.0,\n        colour: 3,");
    check(&t, &[&line_of(&t, "colour"), "colour"]);
}

#[test]
fn unsupported_version_points_at_the_version_field() {
    let t = default_with("version: 1", "version: 99");
    check(&t, &[&line_of(&t, "version: 99"), "version 99"]);
}

#[test]
fn missing_version_is_named() {
    check("(\n    scenario: (c0: 1.0),\n)\n", &["p.ron:", "version"]);
}

#[test]
fn wrong_type_is_reported_at_the_value() {
    let t = default_with("c0: 1.0", "c0: \"one\"");
    check(&t, &[&line_of(&t, "c0: \"one\""), "p.ron:"]);
}

#[test]
fn negative_version_is_a_type_error() {
    check("(version: -1)", &["p.ron:1:"]);
}

#[test]
fn nan_is_refused_at_its_field() {
    let t = default_with("c0: 1.0", "c0: NaN");
    check(&t, &[&line_of(&t, "c0: NaN"), "c0 = NaN"]);
}

#[test]
fn infinite_bond_radius_is_refused() {
    let t = default_with("alpha: 0.2", "alpha: inf");
    check(&t, &[&line_of(&t, "alpha: inf"), "alpha = inf"]);
}

#[test]
fn negative_cement_modulus_is_refused() {
    let t = default_with("shear_pa: 3.55e9", "shear_pa: -3.55e9");
    check(
        &t,
        &[&line_of(&t, "shear_pa: -3.55e9"), "cement-g", "> 0 Pa"],
    );
}

#[test]
fn zero_grain_modulus_is_refused() {
    let t = default_with("young_pa: 70e9", "young_pa: 0.0");
    check(&t, &[&line_of(&t, "young_pa: 0.0"), "grain-e = 0"]);
}

#[test]
fn cement_poisson_ratio_of_one_half_is_refused() {
    // ν_c = 0.5 makes the oedometric modulus M_c of eq. (4) infinite.
    let t = default_with(
        "cement: (shear_pa: 3.55e9, poisson: 0.3",
        "cement: (shear_pa: 3.55e9, poisson: 0.5",
    );
    check(&t, &[&line_of(&t, "poisson: 0.5"), "cement-nu = 0.5"]);
}

#[test]
fn grain_poisson_ratio_above_one_half_is_refused_at_the_grain() {
    let t = default_with(
        "young_pa: 70e9, poisson: 0.3",
        "young_pa: 70e9, poisson: 0.7",
    );
    check(&t, &[&line_of(&t, "poisson: 0.7"), "grain-nu = 0.7"]);
}

#[test]
fn bond_radius_zero_is_refused() {
    let t = default_with("alpha: 0.2", "alpha: 0.0");
    check(&t, &[&line_of(&t, "alpha: 0.0"), "alpha = 0", "(0, 1]"]);
}

#[test]
fn bond_radius_above_one_is_refused() {
    let t = default_with("alpha: 0.2", "alpha: 1.5");
    check(&t, &[&line_of(&t, "alpha: 1.5"), "alpha = 1.5"]);
}

#[test]
fn negative_bonding_range_is_refused() {
    let t = default_with("h0_d: 0.01", "h0_d: -0.01");
    check(&t, &[&line_of(&t, "h0_d: -0.01"), "h0 = -0.01"]);
}

#[test]
fn negative_coating_thickness_is_refused() {
    let t = default_with("Bridging(alpha: 0.2, h0_d: 0.01)", "Coating(delta: -0.001)");
    check(&t, &[&line_of(&t, "Coating"), "delta = -0.001"]);
}

#[test]
fn state_out_of_range_is_refused() {
    let t = default_with("source: Embedded", "source: State(9)");
    check(&t, &[&line_of(&t, "State(9)"), "state = 9", "[1, 8]"]);
}

#[test]
fn empty_file_is_refused() {
    check("", &["p.ron:1:1", "empty file"]);
}

#[test]
fn not_utf8_is_refused() {
    let d = tempfile::tempdir().unwrap();
    std::fs::write(
        d.path().join("p.ron"),
        b"(version: 1, description: \"\xff\xfe\")",
    )
    .unwrap();
    refused(
        &run_in(d.path(), &["preset", "check", "p.ron"]),
        &["p.ron", "not UTF-8"],
    );
}

#[test]
fn directory_instead_of_file_is_refused() {
    let d = tempfile::tempdir().unwrap();
    std::fs::create_dir(d.path().join("p.ron")).unwrap();
    refused(
        &run_in(d.path(), &["preset", "check", "p.ron"]),
        &["p.ron", "directory"],
    );
}

#[test]
fn missing_file_is_refused() {
    let d = tempfile::tempdir().unwrap();
    refused(
        &run_in(d.path(), &["preset", "check", "nope.ron"]),
        &["nope.ron", "No such file"],
    );
}

/// An unreadable file. The tests run as root in CI, where mode 000 does not stop a read,
/// so the binary is run as `nobody` (setpriv) when we are root: the permission bits then
/// apply to it for real.
#[test]
fn unreadable_file_is_refused() {
    use std::os::unix::fs::PermissionsExt;
    let d = open_tempdir();
    let p = d.path().join("p.ron");
    std::fs::write(&p, default_with("c0: 1.0", "c0: 1.0")).unwrap();
    std::fs::set_permissions(&p, std::fs::Permissions::from_mode(0o000)).unwrap();
    let out = run_unprivileged(d.path(), &["preset", "check", "p.ron"]);
    refused(&out, &["p.ron", "Permission denied"]);
}

/// The application path (`cempack --preset`, no terminal) and the solve path refuse the
/// same file with the same place.
#[test]
fn application_and_solve_refuse_a_bad_preset_before_any_work() {
    let d = tempfile::tempdir().unwrap();
    let t = default_with("tol: 1e-8", "tol: 0.0");
    std::fs::write(d.path().join("p.ron"), &t).unwrap();
    let want = line_of(&t, "tol: 0.0");
    refused(
        &run_in(d.path(), &["--preset", "p.ron"]),
        &[&want, "tol = 0"],
    );
    refused(
        &run_in(d.path(), &["solve", "--preset", "p.ron", "--instant"]),
        &[&want, "tol = 0"],
    );
}

/// Saving into a directory that cannot be written: one-line error, exit 2, and nothing is
/// left in the directory (the temporary file is never created). As in
/// [`unreadable_file_is_refused`], the binary runs as `nobody` when we are root.
#[test]
fn unwritable_preset_directory_is_refused_and_left_clean() {
    use std::os::unix::fs::PermissionsExt;
    let d = open_tempdir();
    let dir = d.path().join("presets");
    std::fs::create_dir(&dir).unwrap();
    std::fs::write(dir.join("keep.ron"), "old").unwrap();
    std::fs::set_permissions(&dir, std::fs::Permissions::from_mode(0o555)).unwrap();
    let out = run_unprivileged(d.path(), &["preset", "save", "presets/new.ron"]);
    refused(&out, &["presets", "Permission denied"]);
    assert_eq!(names_in(&dir), ["keep.ron"]);
    assert_eq!(
        std::fs::read_to_string(dir.join("keep.ron")).unwrap(),
        "old"
    );
}

/// A save whose directory is a regular file fails the same way.
#[test]
fn preset_directory_that_is_a_file_is_refused() {
    let d = tempfile::tempdir().unwrap();
    std::fs::write(d.path().join("presets"), "not a directory").unwrap();
    refused(
        &run_in(d.path(), &["preset", "save", "presets/new.ron"]),
        &["presets", "Not a directory"],
    );
}
