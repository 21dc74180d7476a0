//! One parameter model, one validator, driven by the catalogue alone
//! (`catalogue::PARAMETERS`): for every parameter,
//! - its flag `--<id>` is in the help of every command of its group (the scenario flags of
//!   `solve`, `sweep`, `network` and the launcher; `--tol` of `solve` and `sweep`), and its
//!   id (with its older aliases) is a `sweep --param` name;
//! - its preset field path addresses it: a preset holding a value just outside the range is
//!   refused at the line of that field;
//! - it is a slider of the application exactly when the catalogue gives it one;
//! - a value just inside is accepted and one just outside refused with the same one line by
//!   every path: `catalogue::check`, `Scenario::validate` (typed values), the application's
//!   slider (a typed value), `cempack preset check`, `solve --preset`, every command's flag,
//!   `sweep --param`, and the launcher with a preset or the flag.

use cempack::catalogue::{self, Flag, PARAMETERS, Param};
use cempack::network::Morphology;
use cempack::preset::{self, Preset};
use cempack::scenario::{PackSource, Scenario};
use cempack::tui::state::controls::Control;
use std::path::Path;
use std::process::Command;

/// The default scenario with `p` set to `v` (coating for a coating parameter), unvalidated.
fn scenario_with(p: Param, v: f64) -> Scenario {
    let mut s = Scenario::default();
    if !p.fits(s.morphology) {
        s.morphology = Morphology::Coating { delta: 0.01 };
    }
    if p == Param::State {
        // A state outside 1–8 cannot be set through the typed setter (it refuses it, with
        // the same message): the scenario is built by hand.
        s.source = PackSource::State(v as u8);
    } else {
        p.set(&mut s, v).expect("the parameter fits the scenario");
    }
    s
}

/// The `invalid parameter …` part of an error output ("" if there is none).
fn message(text: &str) -> String {
    text.find("invalid parameter").map_or(String::new(), |i| {
        text[i..].lines().next().unwrap_or("").to_string()
    })
}

fn output(dir: &Path, args: &[&str]) -> std::process::Output {
    Command::new(env!("CARGO_BIN_EXE_cempack"))
        .current_dir(dir)
        .args(args)
        .env_remove("CEMPACK_ASSETS")
        .stdin(std::process::Stdio::null())
        .output()
        .expect("cempack runs")
}

fn run(dir: &Path, args: &[&str]) -> (bool, String) {
    let o = output(dir, args);
    (
        o.status.success(),
        message(&String::from_utf8_lossy(&o.stderr)),
    )
}

/// (just inside, just outside) pairs of a range: each finite end.
fn probes(p: Param, r: catalogue::Range) -> Vec<(f64, f64)> {
    let step = |x: f64| {
        if p.def().integer {
            1.0
        } else if x == 0.0 {
            1e-9
        } else {
            x.abs() * 1e-6
        }
    };
    let mut v = Vec::new();
    if r.min.is_finite() {
        let (d, m) = (step(r.min), r.min);
        v.push(if r.min_inclusive {
            (m, m - d)
        } else {
            (m + d, m)
        });
    }
    if r.max.is_finite() {
        let (d, m) = (step(r.max), r.max);
        v.push(if r.max_inclusive {
            (m, m + d)
        } else {
            (m - d, m)
        });
    }
    v
}

/// The value as typed on a command line: plain decimals (clap reads `-1e-9` as the short
/// flag `-1`), whole numbers for the state.
fn typed(p: Param, v: f64) -> String {
    if p.def().integer {
        format!("{}", v as i64)
    } else {
        format!("{v}")
    }
}

/// The flags that put the scenario in `p`'s morphology (none, or `--coating` with Δ).
fn morphology_flags(p: Param) -> Vec<&'static str> {
    if p == Param::Delta {
        vec!["--coating"]
    } else if !p.fits(Scenario::default().morphology) {
        vec!["--coating", "--delta", "0.01"]
    } else {
        vec![]
    }
}

/// Write the preset of [`scenario_with`] to `p.ron`; the 1-based line of its field (the
/// keys of its catalogue path found one after the other).
fn write_preset(dir: &Path, p: Param, v: f64) -> usize {
    let text = preset::to_text(&Preset::new(scenario_with(p, v), "")).unwrap();
    std::fs::write(dir.join("p.ron"), &text).unwrap();
    let lines: Vec<&str> = text.lines().collect();
    let mut at = 0;
    for key in p.def().preset {
        let is_key = |l: &&str| l.contains(&format!("{key}:")) || l.contains(&format!("{key}("));
        at += lines[at..]
            .iter()
            .position(is_key)
            .unwrap_or_else(|| panic!("{key} not in the preset:\n{text}"));
    }
    at + 1
}

/// Every path's verdict on `p = v`: (path, accepted, message). `refusal` adds the paths
/// that only make sense for a refused value (an accepted scenario would open the
/// application or run a solve).
fn verdicts(dir: &Path, p: Param, v: f64, refusal: bool) -> Vec<(String, bool, String)> {
    let lib = |r: cempack::Result<()>| match r {
        Ok(()) => (true, String::new()),
        Err(e) => (false, message(&e.to_string())),
    };
    let mut out = Vec::new();
    let mut push = |path: String, (ok, m): (bool, String)| out.push((path, ok, m));
    push("catalogue::check".into(), lib(p.check(v)));
    push(
        "Scenario::validate".into(),
        lib(scenario_with(p, v).validate()),
    );
    if let Some(c) = Control::of(p) {
        let scale = p.def().screen.scale;
        let mut s = scenario_with(p, p.def().slider.map_or(v, |sl| sl.min * scale));
        assert!(c.set_raw(&mut s, v / scale), "{c:?} takes {v}");
        push(format!("control {c:?}"), lib(s.validate()));
    }
    let line = write_preset(dir, p, v);
    let o = output(dir, &["preset", "check", "p.ron"]);
    let err = String::from_utf8_lossy(&o.stderr).into_owned();
    if !o.status.success() {
        assert!(
            err.contains(&format!("p.ron:{line}:")),
            "preset check names line {line} for {}: {err}",
            p.id()
        );
    }
    push("preset check".into(), (o.status.success(), message(&err)));
    // `solve` evaluates an accepted scenario; only its validator's verdict matters here.
    let (_, m) = run(dir, &["solve", "--instant", "--preset", "p.ron"]);
    push("solve --preset".into(), (m.is_empty(), m));
    let text = typed(p, v);
    let flag = format!("--{}", p.id());
    let with_flag = |cmd: &[&'static str]| -> Vec<String> {
        let mut args: Vec<String> = cmd.iter().map(|a| a.to_string()).collect();
        args.extend([flag.clone(), text.clone()]);
        args.extend(morphology_flags(p).iter().map(|a| a.to_string()));
        args
    };
    // --instant skips the solve, and refuses the flags that only set one up (--tol).
    let mut commands: Vec<Vec<&'static str>> = vec![if p.def().flag == Flag::Compute {
        vec!["solve"]
    } else {
        vec!["solve", "--instant"]
    }];
    commands.push(vec![
        "sweep",
        "--param",
        "cement-nu",
        "--values",
        "0.3",
        "--emit-jobs",
    ]);
    if p.def().flag != Flag::Compute {
        // c0 reaches a network's output only through the k_r of its 3D export.
        commands.push(if p == Param::C0 {
            vec!["network", "--export-3d", "n.vtp"]
        } else {
            vec!["network"]
        });
        if refusal {
            commands.push(vec![]);
        }
    }
    for cmd in commands {
        let args = with_flag(&cmd);
        let args: Vec<&str> = args.iter().map(String::as_str).collect();
        let (_, m) = run(dir, &args);
        push(
            format!("{} {flag}", cmd.first().unwrap_or(&"cempack")),
            (m.is_empty(), m),
        );
    }
    let mut sweep = vec!["sweep", "--param", p.id(), "--values", &text, "--emit-jobs"];
    if p == Param::Delta {
        sweep.push("--coating");
    }
    push(format!("sweep --param {}", p.id()), run(dir, &sweep));
    if refusal {
        write_preset(dir, p, v);
        push("cempack --preset".into(), run(dir, &["--preset", "p.ron"]));
    }
    out
}

#[test]
fn every_parameter_is_a_flag_a_sweep_name_a_preset_field_and_a_control_or_none() {
    let help = |args: &[&str]| {
        let o = output(Path::new("."), args);
        String::from_utf8_lossy(&o.stdout).into_owned()
    };
    let (solve, sweep, network, launcher) = (
        help(&["solve", "--help"]),
        help(&["sweep", "--help"]),
        help(&["network", "--help"]),
        help(&["--help"]),
    );
    for d in PARAMETERS {
        let p = d.param;
        let flag = format!("--{} ", p.id());
        let (want, not): (Vec<&String>, Vec<&String>) = match d.flag {
            Flag::Scenario | Flag::Source => (vec![&solve, &sweep, &network, &launcher], vec![]),
            Flag::Compute => (vec![&solve, &sweep], vec![&network, &launcher]),
        };
        for h in want {
            assert!(h.contains(&flag), "{flag} missing from a help:\n{h}");
        }
        for h in not {
            assert!(!h.contains(&flag), "{flag} should not be offered:\n{h}");
        }
        for name in std::iter::once(p.id()).chain(d.aliases.iter().copied()) {
            assert_eq!(Param::parse(name).unwrap(), p, "sweep name {name}");
            assert!(sweep.contains(name), "sweep --help does not list {name}");
        }
        assert!(!d.preset.is_empty(), "{} has no preset path", p.id());
        assert_eq!(
            Control::of(p).is_some(),
            d.slider.is_some(),
            "{}: a slider without a control or the reverse",
            p.id()
        );
    }
    for (c, p) in Control::SLIDERS {
        assert_eq!(c.param(), Some(p));
        assert_eq!(c.catalogue_id(), p.id());
    }
}

#[test]
fn every_range_is_enforced_with_one_message_on_every_path() {
    let dir = tempfile::tempdir().unwrap();
    for d in PARAMETERS {
        let p = d.param;
        let r = d.entry.range.expect("a parameter has a range");
        for (inside, outside) in probes(p, r) {
            for (path, ok, m) in verdicts(dir.path(), p, inside, false) {
                assert!(ok, "{path}: {} = {inside} refused: {m}", p.id());
            }
            let want = catalogue::check(p.id(), outside).unwrap_err().to_string();
            assert!(want.contains(&catalogue::range_text(&d.entry)), "{want}");
            for (path, ok, m) in verdicts(dir.path(), p, outside, true) {
                assert!(!ok, "{path}: {} = {outside} accepted", p.id());
                assert_eq!(m, want, "{path}: {} = {outside}", p.id());
            }
        }
    }
}
