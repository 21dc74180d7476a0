//! Refuse, never substitute, flag by flag: each command given a scenario or compute flag
//! that would not take effect there exits 2 with one line naming the flag. A flag either
//! changes the result or is refused; none is silently ignored.

use crate::bad_input_support::{BIN, refused};
use std::path::Path;
use std::process::{Command, Output, Stdio};

/// `cempack dn` on numbers given, then `extra`.
const DN: [&str; 7] = [
    "dn",
    "--porosity",
    "0.4",
    "--coordination",
    "6",
    "--saturation",
    "0.1",
];

/// (arguments, a word the one-line error must contain).
fn cases() -> Vec<(Vec<&'static str>, &'static str)> {
    let dn = |extra: &[&'static str]| [&DN[..], extra].concat();
    vec![
        // network describes the bond network: nothing of the solve applies.
        (vec!["network", "--tol", "1e-6"], "--tol"),
        (vec!["network", "--precond", "sgs"], "--precond"),
        (vec!["network", "--threads", "2"], "--threads"),
        (vec!["network", "--no-uncemented"], "--no-uncemented"),
        (vec!["network", "--bond-forces", "shear"], "--bond-forces"),
        (vec!["network", "--c0", "0.5"], "c0"),
        (vec!["network", "--samples", "all", "--z-curve"], "z-curve"),
        // solve --instant computes no solve.
        (vec!["solve", "--instant", "--tol", "1e-6"], "tol"),
        (vec!["solve", "--instant", "--precond", "sgs"], "precond"),
        (vec!["solve", "--instant", "--krylov", "block"], "krylov"),
        (vec!["solve", "--instant", "--threads", "2"], "threads"),
        (
            vec!["solve", "--instant", "--bond-forces", "shear"],
            "bond-forces",
        ),
        (vec!["solve", "--instant", "--rigid"], "rigid"),
        (
            vec!["solve", "--instant", "--c0-sensitivity"],
            "c0-sensitivity",
        ),
        // A parameter of the other morphology.
        (vec!["solve", "--bridging", "--delta", "0.02"], "--delta"),
        (vec!["solve", "--coating", "--h0", "0.01"], "--h0"),
        (vec!["solve", "--coating", "--alpha", "0.3"], "--alpha"),
        (
            vec![
                "sweep",
                "--param",
                "h0",
                "--values",
                "0,0.01",
                "--coating",
                "--delta",
                "0.02",
            ],
            "h0",
        ),
        (
            vec!["sweep", "--param", "alpha", "--values", "0.2", "--instant"],
            "--instant",
        ),
        (
            vec![
                "sweep",
                "--param",
                "alpha",
                "--values",
                "0.2",
                "--bond-forces",
                "shear",
            ],
            "--bond-forces",
        ),
        // dn on numbers: no network flag; on a network: nothing that leaves φ, C, S alone.
        (dn(&["--alpha", "0.2"]), "--alpha"),
        (dn(&["--c0", "0.5"]), "--c0"),
        (dn(&["--tol", "1e-6"]), "--tol"),
        (vec!["dn", "--state", "1", "--c0", "0.5"], "c0"),
        (vec!["dn", "--state", "1", "--model", "slab"], "model"),
        // One bond has no pack, no cementation range, no solve.
        (
            vec!["bond", "--alpha", "0.2", "--gamma", "0", "--state", "3"],
            "--state",
        ),
        (
            vec!["bond", "--alpha", "0.2", "--gamma", "0", "--h0", "0.01"],
            "--h0",
        ),
        (
            vec!["bond", "--alpha", "0.2", "--gamma", "0", "--tol", "1e-6"],
            "--tol",
        ),
        // Commands without a scenario.
        (vec!["states", "--alpha", "0.3"], "--alpha"),
        (vec!["bench", "--alpha", "0.3"], "--alpha"),
        (
            vec!["figures", "--alpha", "0.3", "--out", "figs"],
            "--alpha",
        ),
    ]
}

/// The binary with `args` in `dir`, without an asset folder of the caller's.
fn run(dir: &Path, args: &[&str]) -> Output {
    Command::new(BIN)
        .args(args)
        .current_dir(dir)
        .env_remove("CEMPACK_ASSETS")
        .stdin(Stdio::null())
        .output()
        .expect("the binary runs")
}

#[test]
fn every_flag_that_would_not_take_effect_is_refused_naming_it() {
    let d = tempfile::tempdir().unwrap();
    for (args, needle) in cases() {
        let out = run(d.path(), &args);
        let err = refused(&out, &[needle]);
        assert!(
            out.stdout.is_empty(),
            "{args:?} printed a result beside {err}"
        );
    }
    // Nothing was written: no half-made figure folder or export.
    assert_eq!(std::fs::read_dir(d.path()).unwrap().count(), 0);
}

#[test]
fn the_same_flags_where_they_apply_are_accepted() {
    // The counterparts of refused cases: c0 with a 3D export (its bonds carry k_r), --tol
    // with a solve.
    let d = tempfile::tempdir().unwrap();
    for args in [
        vec!["network", "--c0", "0.5", "--export-3d", "n.vtp"],
        vec!["solve", "--tol", "1e-4", "--json"],
    ] {
        let out = run(d.path(), &args);
        assert!(
            out.status.success(),
            "{args:?}: {}",
            String::from_utf8_lossy(&out.stderr)
        );
    }
}
