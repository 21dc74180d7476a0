//! Tables a paper can use: range values as typed (no float noise), integers kept integers
//! through CSV and `sweep --merge`, array columns in numeric order, duplicate merge inputs
//! refused, job files that run from any directory.

use cempack::scenario::PackSource;
use cempack::sweep::{self, Job, rows};
use serde_json::json;
use std::path::Path;
use std::process::Command;

const BIN: &str = env!("CARGO_BIN_EXE_cempack");

#[test]
fn range_values_are_the_values_typed() {
    assert_eq!(
        sweep::parse_range("0.1:0.5:5", false).unwrap(),
        [0.1, 0.2, 0.3, 0.4, 0.5]
    );
    let l = sweep::parse_range("0.01:0.2:5", true).unwrap();
    assert_eq!((l[0], l[4]), (0.01, 0.2), "{l:?}");
    for x in &l {
        let twelve: f64 = format!("{x:.11e}").parse().unwrap();
        assert_eq!(*x, twelve, "{x}: 12 significant digits, no round-off ones");
    }
    // Evenly spaced in log to the 12th digit.
    let r = l[1] / l[0];
    for w in l.windows(2) {
        assert!((w[1] / w[0] / r - 1.0).abs() < 1e-11, "{l:?}");
    }
}

#[test]
fn integers_stay_integers_and_arrays_sort_numerically_in_csv() {
    let mut row = rows::Row::new();
    row.insert("n_bonds".into(), json!(94));
    row.insert("x".into(), json!(94.0));
    for k in 0..12 {
        row.insert(format!("kn.histogram.counts.{k}"), json!(k));
    }
    let mut buf = Vec::new();
    rows::write_csv(std::slice::from_ref(&row), &mut buf).unwrap();
    let text = String::from_utf8(buf).unwrap();
    let back = rows::parse_csv(&text, "t.csv").unwrap();
    assert_eq!(back[0]["n_bonds"], json!(94));
    assert!(back[0]["n_bonds"].is_u64() || back[0]["n_bonds"].is_i64());
    assert_eq!(back[0]["x"], json!(94.0));
    let mut again = Vec::new();
    rows::write_csv(&back, &mut again).unwrap();
    assert_eq!(
        String::from_utf8(again).unwrap(),
        text,
        "a round trip keeps every cell"
    );
    let counts: Vec<usize> = rows::columns(&[row])
        .iter()
        .filter_map(|c| c.strip_prefix("kn.histogram.counts.")?.parse().ok())
        .collect();
    assert_eq!(counts, (0..12).collect::<Vec<_>>());
}

fn cempack(dir: &Path, args: &[&str]) -> std::process::Output {
    Command::new(BIN)
        .args(args)
        .current_dir(dir)
        .env_remove("CEMPACK_ASSETS")
        .output()
        .unwrap()
}

#[test]
fn merge_refuses_an_input_given_twice() {
    let d = tempfile::tempdir().unwrap();
    let o = cempack(
        d.path(),
        &[
            "sweep", "--param", "alpha", "--values", "0.1", "--tol", "1e-3", "--out", "a.csv",
        ],
    );
    assert!(o.status.success(), "{}", String::from_utf8_lossy(&o.stderr));
    std::fs::copy(d.path().join("a.csv"), d.path().join("copy.csv")).unwrap();
    for twice in [["a.csv", "./a.csv"], ["a.csv", "copy.csv"]] {
        let o = cempack(d.path(), &["sweep", "--merge", twice[0], twice[1]]);
        assert_eq!(o.status.code(), Some(2), "{twice:?}");
        let err = String::from_utf8_lossy(&o.stderr);
        assert!(
            err.trim().lines().count() == 1
                && err.contains("given twice")
                && err.contains(twice[1]),
            "{err}"
        );
        assert!(o.stdout.is_empty());
    }
}

#[test]
fn job_files_hold_absolute_pack_paths() {
    let d = tempfile::tempdir().unwrap();
    let repo = Path::new(env!("CARGO_MANIFEST_DIR"));
    std::fs::copy(repo.join("assets/states/s1_0.cpk"), d.path().join("s1.cpk")).unwrap();
    let o = cempack(
        d.path(),
        &[
            "sweep",
            "--pack",
            "s1.cpk",
            "--param",
            "alpha",
            "--values",
            "0.1",
            "--emit-jobs",
        ],
    );
    assert!(o.status.success(), "{}", String::from_utf8_lossy(&o.stderr));
    let job: Job = serde_json::from_slice(&o.stdout).unwrap();
    let want = std::path::absolute(d.path().join("s1.cpk")).unwrap();
    assert_eq!(job.scenario.source, PackSource::File(want));
}
