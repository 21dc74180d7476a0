//! The application launcher (`cempack` without a subcommand) takes the scenario flags of
//! `solve`: without a terminal it prints the headless solve of exactly the scenario those
//! flags describe (over the preset, if one is given), and refuses a bad value with the
//! validator's one line.

use std::path::Path;
use std::process::{Command, Output};

fn cempack(dir: &Path, args: &[&str]) -> Output {
    Command::new(env!("CARGO_BIN_EXE_cempack"))
        .current_dir(dir)
        .args(args)
        .output()
        .expect("cempack runs")
}

/// The headless report with its timings (`<number> ms`) blanked.
fn report(o: &Output) -> String {
    assert!(o.status.success(), "{}", String::from_utf8_lossy(&o.stderr));
    let text = String::from_utf8_lossy(&o.stdout);
    assert!(text.contains("results (best level:"), "{text}");
    let mut out = Vec::new();
    for line in text.lines() {
        let words: Vec<&str> = line.split_whitespace().collect();
        let kept: Vec<&str> = words
            .iter()
            .enumerate()
            .map(|(k, w)| {
                let timing = words.get(k + 1) == Some(&"ms") && w.parse::<f64>().is_ok();
                if timing { "_" } else { w }
            })
            .collect();
        out.push(kept.join(" "));
    }
    out.join("\n")
}

/// The default preset with the state 4 pack and α = `alpha`.
fn preset(alpha: &str) -> String {
    let base = std::fs::read_to_string(concat!(env!("CARGO_MANIFEST_DIR"), "/presets/default.ron"))
        .expect("presets/default.ron");
    base.replacen("source: Embedded", "source: State(4)", 1)
        .replacen("alpha: 0.2", &format!("alpha: {alpha}"), 1)
}

/// `cempack --state 4 --alpha 0.3` prints the report of the preset with those two fields,
/// and a flag overrides the field of a given preset.
#[test]
fn scenario_flags_choose_the_headless_scenario_and_override_the_preset() {
    let d = tempfile::tempdir().unwrap();
    std::fs::write(d.path().join("s4.ron"), preset("0.3")).unwrap();
    std::fs::write(d.path().join("s4-a02.ron"), preset("0.2")).unwrap();
    let want = report(&cempack(d.path(), &["--preset", "s4.ron"]));
    let flags = report(&cempack(d.path(), &["--state", "4", "--alpha", "0.3"]));
    assert_eq!(flags, want);
    let over = report(&cempack(
        d.path(),
        &["--preset", "s4-a02.ron", "--alpha", "0.3"],
    ));
    assert_eq!(over, want);
    let default = report(&cempack(d.path(), &[]));
    assert_ne!(default, want, "the flags changed nothing");
}

/// An out-of-range value: the one-line message of the validator (the same as `solve`'s),
/// nothing on stdout, exit 2.
#[test]
fn out_of_range_flag_gives_the_validator_line() {
    let d = tempfile::tempdir().unwrap();
    let o = cempack(d.path(), &["--alpha", "9"]);
    assert_eq!(o.status.code(), Some(2));
    assert!(
        o.stdout.is_empty(),
        "{}",
        String::from_utf8_lossy(&o.stdout)
    );
    let err = String::from_utf8_lossy(&o.stderr);
    assert_eq!(err.lines().count(), 1, "{err}");
    assert!(
        err.starts_with("error: invalid parameter alpha = 9"),
        "{err}"
    );
    let solve = cempack(d.path(), &["solve", "--alpha", "9"]);
    assert_eq!(String::from_utf8_lossy(&solve.stderr), err);
}

/// Scenario flags belong to the launcher: before a subcommand they are refused, not
/// silently ignored.
#[test]
fn scenario_flags_before_a_subcommand_are_refused() {
    let d = tempfile::tempdir().unwrap();
    let o = cempack(d.path(), &["--alpha", "0.3", "solve"]);
    assert_eq!(o.status.code(), Some(2));
    let err = String::from_utf8_lossy(&o.stderr);
    assert!(
        err.starts_with("error: ") && err.lines().count() == 1,
        "{err}"
    );
    assert!(err.contains("--alpha"), "{err}");
}
