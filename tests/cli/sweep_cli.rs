//! `cempack sweep` end to end on the embedded pack: emit jobs, run them in two parts (CSV
//! and JSON lines), merge, and check every number against `cempack solve --json` for the
//! same scenario.

use cempack::network::Morphology;
use cempack::sweep::{Job, rows};
use std::process::Command;

const BIN: &str = env!("CARGO_BIN_EXE_cempack");

fn run(args: &[&str]) -> std::process::Output {
    let o = Command::new(BIN).args(args).output().expect("run cempack");
    assert!(
        o.status.success(),
        "cempack {args:?}: {}",
        String::from_utf8_lossy(&o.stderr)
    );
    o
}

#[test]
fn sweep_rows_equal_the_engine_report_and_jobs_merge() {
    let dir = tempfile::tempdir().unwrap();
    let d = |n: &str| dir.path().join(n).display().to_string();
    let o = run(&[
        "sweep",
        "--param",
        "a",
        "--values",
        "0.15,0.3",
        "--emit-jobs",
    ]);
    let text = String::from_utf8(o.stdout).unwrap();
    let lines: Vec<&str> = text.lines().collect();
    assert_eq!(lines.len(), 2, "{text}");
    std::fs::write(d("j1"), lines[0]).unwrap();
    std::fs::write(d("j2"), lines[1]).unwrap();
    run(&["sweep", "--jobs", &d("j1"), "--wide", "--out", &d("p1.csv")]);
    run(&[
        "sweep",
        "--jobs",
        &d("j2"),
        "--wide",
        "--jsonl",
        "--out",
        &d("p2.jsonl"),
    ]);
    let o = run(&[
        "sweep",
        "--merge",
        &d("p2.jsonl"),
        &d("p1.csv"),
        "--out",
        &d("all.csv"),
    ]);
    assert!(o.stdout.is_empty());
    let merged = rows::read(std::path::Path::new(&d("all.csv"))).unwrap();
    assert_eq!(merged.len(), 2);
    for (line, row) in lines.iter().zip(&merged) {
        let job: Job = serde_json::from_str(line).unwrap();
        assert_eq!(row["sweep_value"].as_f64(), Some(job.value));
        let Morphology::Bridging { alpha, h0_d } = job.scenario.morphology else {
            panic!("a sweep of a is bridging")
        };
        // The embedded pack is one sample: the sweep solves it as `solve` does, on the
        // one thread a job pins by default, so to the bit.
        let o = run(&[
            "solve",
            "--json",
            "--threads",
            "1",
            "--bridging",
            "--alpha",
            &alpha.to_string(),
            "--h0",
            &h0_d.to_string(),
        ]);
        let mut report: serde_json::Value = serde_json::from_slice(&o.stdout).unwrap();
        // A CSV row's provenance is the file's comment block (tests/cli/provenance.rs).
        report.as_object_mut().unwrap().remove("provenance");
        let mut want = rows::Row::new();
        rows::flatten_into("", &report, &mut want);
        let mut compared = 0;
        for (k, v) in &want {
            if k.contains("time_ms") || k.contains("time") {
                continue; // wall times differ between runs
            }
            match v.as_f64() {
                Some(x) => {
                    let y = row[k].as_f64().unwrap_or(f64::NAN);
                    // Same computation on the same thread count; the CSV text round
                    // trip (shortest repr) is exact for f64.
                    assert_eq!(x.to_bits(), y.to_bits(), "{k}: {x} vs {y}");
                    compared += 1;
                }
                None => assert_eq!(&row[k], v, "{k}"),
            }
        }
        assert!(compared > 30, "only {compared} numeric keys compared");
        assert!(row["bulk_pa"].as_f64().unwrap() > 0.0);
    }
}

#[test]
fn bad_sweep_input_is_a_one_line_error_with_status_2() {
    let o = Command::new(BIN)
        .args(["sweep", "--param", "a", "--values", "0.1,7"])
        .output()
        .unwrap();
    assert_eq!(o.status.code(), Some(2));
    let err = String::from_utf8_lossy(&o.stderr);
    assert_eq!(err.trim().lines().count(), 1, "{err}");
    assert!(err.contains("alpha"), "{err}");
}
