//! Slab bonds in the application: the instant and one-sample levels run the slab's shipped
//! table and say so; the full level solves the slab and equals `cempack solve --model slab`
//! on the same scenario.

use cempack::bond::BondModelKind;
use cempack::pack::{self, lattice};
use cempack::scenario::{PackSource, Samples, Scenario};
use cempack::tui::worker::compute::{Compute, Level, Outcome};
use cempack::tui::worker::engine::EngineCompute;
use rand::{RngExt, SeedableRng};
use rand_chacha::ChaCha8Rng;
use std::path::Path;
use std::process::Command;
use std::sync::atomic::AtomicBool;

/// A small disordered pack (FCC, 3³ cells = 108 grains, centres moved by up to 0.004 R
/// per axis, contacts rebuilt from the overlaps): contact bonds of varied δ and gap bonds
/// side by side, cheap enough for slab bonds in a debug build.
fn jittered_fcc(dir: &Path) -> std::path::PathBuf {
    let mut p = lattice::lattice_pack(lattice::Lattice::Fcc, 3, 2.0 - 2e-3, [0.1; 3]).unwrap();
    let mut rng = ChaCha8Rng::seed_from_u64(7);
    for x in p.positions.iter_mut().flatten() {
        *x = (*x + rng.random_range(-4e-3..4e-3)).rem_euclid(p.cell);
    }
    p.contacts = pack::hertz_contacts(&p).unwrap();
    let path = dir.join("fcc108.cpk");
    pack::save(&p, &path).unwrap();
    path
}

fn slab_on(path: &Path) -> Scenario {
    Scenario {
        source: PackSource::File(path.to_path_buf()),
        samples: Samples::One(0),
        model: BondModelKind::Slab,
        ..Scenario::default()
    }
}

fn eval(e: &mut EngineCompute, s: &Scenario, level: Level) -> Outcome {
    e.evaluate(s, level, &AtomicBool::new(false))
        .unwrap_or_else(|err| panic!("{level:?}: {err}"))
}

fn rel(a: f64, b: f64) -> f64 {
    (a - b).abs() / b.abs()
}

#[test]
fn slab_instant_level_reports_and_uses_table_bonds() {
    let d = tempfile::tempdir().unwrap();
    let s = slab_on(&jittered_fcc(d.path()));
    let inst = eval(&mut EngineCompute::new(), &s, Level::Instant);
    assert!(
        inst.note
            .starts_with("table bonds (slab at the final level)"),
        "{}",
        inst.note
    );
    let notes = &inst.report.notes;
    assert!(
        notes.iter().any(|n| n.starts_with("table bonds")),
        "{notes:?}"
    );
    // The numbers are the table scenario's, bit for bit (all but the time it took).
    let table = Scenario {
        model: BondModelKind::Table,
        ..s.clone()
    };
    let t = eval(&mut EngineCompute::new(), &table, Level::Instant);
    let untimed = |r: &cempack::scenario::Report| {
        let mut v = r.values.clone();
        v.network.time_ms = 0.0;
        v
    };
    assert_eq!(untimed(&inst.report), untimed(&t.report));
    assert!(!t.note.contains("table bonds"), "{}", t.note);
    let one = eval(&mut EngineCompute::new(), &s, Level::OneSample);
    assert!(
        one.note
            .starts_with("table bonds (slab at the final level) · pcg"),
        "{}",
        one.note
    );
}

#[test]
fn slab_full_level_equals_cempack_solve_with_slab_bonds() {
    let d = tempfile::tempdir().unwrap();
    let path = jittered_fcc(d.path());
    let s = slab_on(&path);
    // As the worker runs a job: instant, one sample (table bonds), then the full level,
    // warm-started from the table's solution.
    let mut app = EngineCompute::new();
    eval(&mut app, &s, Level::Instant);
    let table_level = eval(&mut app, &s, Level::OneSample);
    let full = eval(&mut app, &s, Level::Full);
    assert!(full.note.starts_with("slab bonds ·"), "{}", full.note);
    let fresh = eval(&mut EngineCompute::new(), &s, Level::Full);
    let o = Command::new(env!("CARGO_BIN_EXE_cempack"))
        .args(["solve", "--model", "slab", "--json", "--pack"])
        .arg(&path)
        .output()
        .unwrap();
    assert!(o.status.success(), "{}", String::from_utf8_lossy(&o.stderr));
    let cli: serde_json::Value = serde_json::from_slice(&o.stdout).unwrap();
    let n = &full.report.values;
    let gaps = cli["n_gap_bonds"].as_f64().unwrap();
    assert!(gaps > 0.0 && cli["n_contact_bonds"].as_f64().unwrap() > 0.0);
    for (key, warm, cold) in [
        ("bulk_pa", n.bulk_pa, fresh.report.values.bulk_pa),
        ("shear_pa", n.shear_pa, fresh.report.values.shear_pa),
    ] {
        let want = cli[key].as_f64().unwrap();
        let (warm, cold) = (warm.unwrap(), cold.unwrap());
        println!(
            "{key}: app full {warm:e} (cold {cold:e}), cli {want:e}: rel. {:.1e}",
            rel(warm, want)
        );
        assert!(
            rel(cold, want) <= 1e-12,
            "{key}: cold app {cold} vs cli {want}"
        );
        assert!(rel(warm, want) <= 1e-10, "{key}: app {warm} vs cli {want}");
        // The table's levels before it: within the table's error (5e-4 per bond) and the
        // one-sample level's loose solver tolerance.
        let t = match key {
            "bulk_pa" => table_level.report.values.bulk_pa,
            _ => table_level.report.values.shear_pa,
        };
        let t = t.unwrap();
        assert!(
            rel(t, want) <= 1e-3,
            "{key}: table level {t} vs slab {want}"
        );
        assert!(t != want, "{key}: the table level is not the slab");
    }
    assert_eq!(
        n.network.kn_mean_egr,
        cli["kn_mean_egr"].as_f64().unwrap(),
        "slab bonds"
    );
}
