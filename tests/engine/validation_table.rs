//! One validator: for every parameter range of the catalogue, a value just inside is
//! accepted and a value just outside refused with the same one-line message by the library
//! entry points (`catalogue::check`, `Scenario::validate`: the terminal application's typed
//! values), `cempack preset check`, `cempack solve --preset`, `cempack solve` flags and
//! `cempack sweep`; the application launcher (`cempack` without a subcommand, with a preset
//! or the scenario flags) refuses a value just outside with the same message.

use cempack::catalogue::{self, PARAMETERS};
use cempack::network::Morphology;
use cempack::scenario::{PackSource, Scenario};
use std::process::Command;

/// How each path reaches a parameter: the solve flag and the sweep parameter, if any.
fn flags(id: &str) -> (Option<&'static str>, Option<&'static str>) {
    match id {
        "alpha" => (Some("--alpha"), Some("a")),
        "h0" => (Some("--h0"), Some("h0")),
        "delta" => (Some("--delta"), Some("delta")),
        "c0" => (Some("--c0"), Some("c0")),
        "tol" => (Some("--tol"), None),
        "state" => (Some("--state"), Some("state")),
        "grain-e" => (Some("--grain-e"), None),
        "grain-nu" => (Some("--grain-nu"), None),
        "cement-g" => (Some("--cement-g"), Some("gc")),
        "cement-nu" => (Some("--cement-nu"), Some("nuc")),
        _ => (None, None),
    }
}

/// The default preset with parameter `id` set to `v`.
fn preset_text(id: &str, v: f64) -> String {
    let base = std::fs::read_to_string(concat!(env!("CARGO_MANIFEST_DIR"), "/presets/default.ron"))
        .expect("presets/default.ron");
    let (from, to) = match id {
        "alpha" => ("alpha: 0.2", format!("alpha: {v:?}")),
        "h0" => ("h0_d: 0.01", format!("h0_d: {v:?}")),
        "delta" => (
            "Bridging(alpha: 0.2, h0_d: 0.01)",
            format!("Coating(delta: {v:?})"),
        ),
        "c0" => ("c0: 1.0", format!("c0: {v:?}")),
        "tol" => ("tol: 1e-8", format!("tol: {v:?}")),
        "state" => ("source: Embedded", format!("source: State({})", v as i64)),
        "grain-e" => ("young_pa: 70e9", format!("young_pa: {v:?}")),
        "grain-nu" => (
            "poisson: 0.3, density_kg_m3: 2500.0",
            format!("poisson: {v:?}, density_kg_m3: 2500.0"),
        ),
        "grain-density" => ("density_kg_m3: 2500.0", format!("density_kg_m3: {v:?}")),
        "cement-g" => ("shear_pa: 3.55e9", format!("shear_pa: {v:?}")),
        "cement-nu" => (
            "poisson: 0.3, density_kg_m3: 900.0",
            format!("poisson: {v:?}, density_kg_m3: 900.0"),
        ),
        "cement-density" => ("density_kg_m3: 900.0", format!("density_kg_m3: {v:?}")),
        other => panic!("no preset field for {other}"),
    };
    assert!(base.contains(from), "{from}");
    base.replacen(from, &to, 1)
}

/// The scenario with parameter `id` set to `v` (the typed-value path).
fn scenario_with(id: &str, v: f64) -> Scenario {
    let mut s = Scenario::default();
    let (g, c) = (&mut s.materials.grain, &mut s.materials.cement);
    match id {
        "alpha" => {
            s.morphology = Morphology::Bridging {
                alpha: v,
                h0_d: 0.01,
            }
        }
        "h0" => {
            s.morphology = Morphology::Bridging {
                alpha: 0.2,
                h0_d: v,
            }
        }
        "delta" => s.morphology = Morphology::Coating { delta: v },
        "c0" => s.c0 = v,
        "tol" => s.tol = v,
        "state" => s.source = PackSource::State(v as u8),
        "grain-e" => g.young_pa = v,
        "grain-nu" => g.poisson = v,
        "grain-density" => g.density_kg_m3 = v,
        "cement-g" => c.shear_pa = v,
        "cement-nu" => c.poisson = v,
        "cement-density" => c.density_kg_m3 = v,
        other => panic!("no scenario field for {other}"),
    }
    s
}

/// The `invalid parameter …` part of an error output ("" if there is none).
fn message(text: &str) -> String {
    text.find("invalid parameter").map_or(String::new(), |i| {
        text[i..].lines().next().unwrap_or("").to_string()
    })
}

fn run(dir: &std::path::Path, args: &[&str]) -> (bool, String) {
    let o = Command::new(env!("CARGO_BIN_EXE_cempack"))
        .current_dir(dir)
        .args(args)
        .output()
        .expect("cempack runs");
    (
        o.status.success(),
        message(&String::from_utf8_lossy(&o.stderr)),
    )
}

/// (just inside, just outside) pairs of a range: each finite end.
fn probes(id: &str, r: catalogue::Range) -> Vec<(f64, f64)> {
    let step = |x: f64| {
        if id == "state" {
            1.0
        } else if x == 0.0 {
            1e-9
        } else {
            x.abs() * 1e-6
        }
    };
    let mut p = Vec::new();
    if r.min.is_finite() {
        let (d, m) = (step(r.min), r.min);
        p.push(if r.min_inclusive {
            (m, m - d)
        } else {
            (m + d, m)
        });
    }
    if r.max.is_finite() {
        let (d, m) = (step(r.max), r.max);
        p.push(if r.max_inclusive {
            (m, m + d)
        } else {
            (m - d, m)
        });
    }
    p
}

/// Every path's verdict on `id = v`: (path, accepted, message).
fn verdicts(dir: &std::path::Path, id: &str, v: f64) -> Vec<(String, bool, String)> {
    let lib = |r: cempack::Result<()>| match r {
        Ok(()) => (true, String::new()),
        Err(e) => (false, message(&e.to_string())),
    };
    let mut out = Vec::new();
    let (ok, m) = lib(catalogue::check(id, v));
    out.push(("catalogue::check".to_string(), ok, m));
    let (ok, m) = lib(scenario_with(id, v).validate());
    out.push(("Scenario::validate".to_string(), ok, m));
    std::fs::write(dir.join("p.ron"), preset_text(id, v)).unwrap();
    let (ok, m) = run(dir, &["preset", "check", "p.ron"]);
    out.push(("preset check".to_string(), ok, m));
    // `solve` evaluates an accepted scenario; only its validator's verdict matters here.
    let (_, m) = run(dir, &["solve", "--instant", "--preset", "p.ron"]);
    out.push(("solve --preset".to_string(), m.is_empty(), m));
    // Plain decimals: clap reads `-1e-9` as the short flag `-1`.
    let text = if id == "state" {
        format!("{}", v as i64)
    } else {
        format!("{v}")
    };
    let (flag, sweep) = flags(id);
    if let Some(f) = flag {
        let mut args = vec!["solve", "--instant", f, &text];
        if id == "delta" {
            args.push("--coating");
        }
        let (_, m) = run(dir, &args);
        out.push((format!("solve {f}"), m.is_empty(), m));
    }
    if let Some(p) = sweep {
        let (ok, m) = run(
            dir,
            &["sweep", "--param", p, "--values", &text, "--emit-jobs"],
        );
        out.push((format!("sweep --param {p}"), ok, m));
    }
    out
}

/// The launcher's verdicts on `id = v` through `--preset` and through its scenario flag.
/// Only for refused values: an accepted scenario opens the application (here, without a
/// terminal, a headless solve at every level).
fn launcher_verdicts(dir: &std::path::Path, id: &str, v: f64) -> Vec<(String, bool, String)> {
    std::fs::write(dir.join("p.ron"), preset_text(id, v)).unwrap();
    let (ok, m) = run(dir, &["--preset", "p.ron"]);
    let mut out = vec![("cempack --preset".to_string(), ok, m)];
    let text = if id == "state" {
        format!("{}", v as i64)
    } else {
        format!("{v}")
    };
    // The launcher takes the scenario flags, not `--tol` (what to compute).
    if let Some(f) = flags(id).0.filter(|_| id != "tol") {
        let mut args = vec![f, text.as_str()];
        if id == "delta" {
            args.push("--coating");
        }
        let (ok, m) = run(dir, &args);
        out.push((format!("cempack {f}"), ok, m));
    }
    out
}

#[test]
fn every_range_is_enforced_with_one_message_on_every_path() {
    let dir = tempfile::tempdir().unwrap();
    for e in PARAMETERS {
        let r = e.range.expect("a parameter has a range");
        for (inside, outside) in probes(e.id, r) {
            for (path, ok, m) in verdicts(dir.path(), e.id, inside) {
                assert!(ok, "{path}: {} = {inside} refused: {m}", e.id);
            }
            let want = catalogue::check(e.id, outside).unwrap_err().to_string();
            assert!(want.contains(&catalogue::range_text(e)), "{want}");
            let mut refusals = verdicts(dir.path(), e.id, outside);
            refusals.extend(launcher_verdicts(dir.path(), e.id, outside));
            for (path, ok, m) in refusals {
                assert!(!ok, "{path}: {} = {outside} accepted", e.id);
                assert_eq!(m, want, "{path}: {} = {outside}", e.id);
            }
        }
    }
}
