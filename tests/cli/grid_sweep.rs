//! Grid sweeps and the tidy table: several parameters as a product over several states,
//! one row per point or per point and sample, chosen columns, rows that are the bits of
//! the one-point solves whatever the thread count and however the jobs are split (GNU
//! parallel and `--merge`, byte for byte).

use crate::batch::{have_parallel, ok, table_bytes};
use cempack::sweep::rows::{self, Row};
use std::path::{Path, PathBuf};
use std::process::Command;

const BIN: &str = env!("CARGO_BIN_EXE_cempack");

/// An asset folder of small packs: states 1 and 3 with two samples each (500 to 1000
/// grains, so a point solves in well under a second).
fn small_states(dir: &Path) -> PathBuf {
    let root = Path::new(env!("CARGO_MANIFEST_DIR")).join("assets/bench");
    let states = dir.join("assets/states");
    std::fs::create_dir_all(&states).unwrap();
    for (from, to) in [
        ("d500_s1.cpk", "s1_0.cpk"),
        ("d1000_s1.cpk", "s1_1.cpk"),
        ("d1000_s2.cpk", "s3_0.cpk"),
        ("d1000_s3.cpk", "s3_1.cpk"),
    ] {
        std::fs::copy(root.join(from), states.join(to)).unwrap();
    }
    dir.join("assets")
}

/// `cempack ARGS` in `dir` on the small states.
fn cempack(dir: &Path, args: &[&str]) -> Command {
    let mut c = Command::new(BIN);
    c.args(args)
        .current_dir(dir)
        .env("CEMPACK_ASSETS", small_states(dir));
    c
}

const GRID: &[&str] = &[
    "sweep",
    "--param",
    "alpha,h0",
    "--values",
    "0.2,0.1",
    "--values",
    "0,0.01",
    "--states",
    "1,3",
    "--samples",
    "all",
    "--tol",
    "1e-6",
];

#[test]
fn a_grid_is_the_product_of_its_values_over_the_states_one_row_per_sample() {
    let d = tempfile::tempdir().unwrap();
    let mut args = GRID.to_vec();
    args.extend(["--per-sample", "--out", "grid.csv"]);
    ok(&mut cempack(d.path(), &args));
    let rows = rows::read(&d.path().join("grid.csv")).unwrap();
    let key = |r: &Row| {
        (
            r["alpha"].as_f64().unwrap(),
            r["h0"].as_f64().unwrap(),
            r["state"].as_u64().unwrap(),
            r["sample"].as_u64().unwrap(),
        )
    };
    let got: Vec<_> = rows.iter().map(key).collect();
    let mut want = Vec::new();
    for a in [0.2, 0.1] {
        for h in [0.0, 0.01] {
            for s in [1, 3] {
                for k in [0, 1] {
                    want.push((a, h, s, k));
                }
            }
        }
    }
    assert_eq!(
        got, want,
        "the first parameter varies slowest, then samples"
    );
    // Each point's two samples are different packs: different moduli.
    assert_ne!(rows[0]["bulk_pa"], rows[1]["bulk_pa"]);
}

#[test]
fn the_default_table_has_no_empty_deprecated_or_timing_columns() {
    let d = tempfile::tempdir().unwrap();
    let o = ok(&mut cempack(
        d.path(),
        &[
            "sweep",
            "--param",
            "h0",
            "--values",
            "0,0.01",
            "--state",
            "1",
            "--samples",
            "all",
        ],
    ));
    let text = String::from_utf8(o.stdout).unwrap();
    let header = text.lines().find(|l| !l.starts_with('#')).unwrap();
    let cols = rows::split_csv_line(header);
    for c in [
        "point [1]",
        "state [1]",
        "h0 [d]",
        "bulk_pa [Pa]",
        "bulk_pa_std [Pa]",
    ] {
        assert!(cols.iter().any(|x| x == c), "{c} missing from {header}");
    }
    for bad in ["delta", "rigid", "time", "per_sample", "sweep_"] {
        assert!(
            !cols.iter().any(|c| c.contains(bad)),
            "{bad} in the default header {header}"
        );
    }
    let rows = rows::read_input(&{
        let p = d.path().join("t.csv");
        std::fs::write(&p, &text).unwrap();
        p
    })
    .unwrap()
    .rows;
    for c in &cols {
        let name = &c[..c.rfind(" [").unwrap()];
        assert!(
            rows.iter().any(|r| !r[name].is_null()),
            "{name} is empty in every row"
        );
    }
}

#[test]
fn columns_are_chosen_in_order_and_unknown_names_refused_with_the_list() {
    let d = tempfile::tempdir().unwrap();
    let base = [
        "sweep", "--param", "alpha", "--values", "0.1", "--tol", "1e-3",
    ];
    let mut args = base.to_vec();
    args.extend(["--columns", "shear_pa,alpha,delta"]);
    let o = ok(&mut cempack(d.path(), &args));
    let text = String::from_utf8(o.stdout).unwrap();
    let header = text.lines().find(|l| !l.starts_with('#')).unwrap();
    // A chosen column stays even when empty (delta of a bridging scenario).
    assert_eq!(header, "shear_pa [Pa],alpha [1],delta [R]");
    let mut args = base.to_vec();
    args.extend(["--columns", "bulk_pa,bulk_gpa"]);
    let o = cempack(d.path(), &args).output().unwrap();
    assert_eq!(o.status.code(), Some(2));
    let err = String::from_utf8_lossy(&o.stderr);
    assert_eq!(err.lines().count(), 1, "{err}");
    assert!(
        err.contains("bulk_gpa") && err.contains("the columns are point, state"),
        "{err}"
    );
}

#[test]
fn grid_flags_that_do_not_fit_are_refused() {
    let d = tempfile::tempdir().unwrap();
    for (args, why) in [
        (
            &["sweep", "--param", "alpha,h0", "--values", "0.1"][..],
            "one --values",
        ),
        (
            &[
                "sweep",
                "--param",
                "alpha,alpha",
                "--values",
                "0.1",
                "--values",
                "0.2",
            ][..],
            "named twice",
        ),
        (
            &[
                "sweep",
                "--param",
                "alpha",
                "--values",
                "0.1",
                "--wide",
                "--emit-jobs",
            ][..],
            "--emit-jobs",
        ),
        (
            &[
                "sweep", "--param", "state", "--values", "1", "--states", "1,3",
            ][..],
            "already sweeps state",
        ),
    ] {
        let o = cempack(d.path(), args).output().unwrap();
        assert_eq!(o.status.code(), Some(2), "{args:?}");
        let err = String::from_utf8_lossy(&o.stderr);
        assert!(err.contains(why), "{args:?}: {err}");
    }
}

/// `cempack solve --json --threads 1` of the grid's point alpha 0.2, h0 0.01, state 3.
fn solve_point(dir: &Path) -> serde_json::Value {
    let o = ok(&mut cempack(
        dir,
        &[
            "solve",
            "--json",
            "--threads",
            "1",
            "--alpha",
            "0.2",
            "--h0",
            "0.01",
            "--state",
            "3",
            "--samples",
            "all",
            "--tol",
            "1e-6",
        ],
    ));
    serde_json::from_slice(&o.stdout).unwrap()
}

#[test]
fn rows_are_the_bits_of_the_one_point_solves_whatever_the_thread_count() {
    let d = tempfile::tempdir().unwrap();
    let mut tables = Vec::new();
    for threads in ["1", "2"] {
        let out = format!("grid-{threads}.csv");
        let mut args = GRID.to_vec();
        args.extend(["--out", &out]);
        ok(cempack(d.path(), &args).env("RAYON_NUM_THREADS", threads));
        tables.push(table_bytes(&d.path().join(&out)));
    }
    assert_eq!(tables[0], tables[1], "1 and 2 sweep threads");
    let rows = rows::read(&d.path().join("grid-1.csv")).unwrap();
    let row = rows
        .iter()
        .find(|r| r["alpha"] == 0.2 && r["h0"] == 0.01 && r["state"] == 3)
        .unwrap();
    let solved = solve_point(d.path());
    for k in ["bulk_pa", "shear_pa", "bulk_pa_std", "z", "saturation"] {
        let (a, b) = (row[k].as_f64().unwrap(), solved[k].as_f64().unwrap());
        assert_eq!(a.to_bits(), b.to_bits(), "{k}: sweep {a} vs solve {b}");
    }
}

#[test]
fn a_grid_split_by_gnu_parallel_merges_to_the_same_bytes_per_sample() {
    if !have_parallel() {
        return;
    }
    let d = tempfile::tempdir().unwrap();
    let mut args = GRID.to_vec();
    args.extend(["--per-sample", "--out", "direct.csv"]);
    ok(&mut cempack(d.path(), &args));
    let mut args = GRID.to_vec();
    args.push("--emit-jobs");
    let jobs = ok(&mut cempack(d.path(), &args)).stdout;
    assert_eq!(String::from_utf8_lossy(&jobs).lines().count(), 8);
    std::fs::write(d.path().join("jobs.txt"), jobs).unwrap();
    // docs/batch.md: one job line per process, the parts in whatever order they finish.
    let script = format!(
        "parallel --jobs 2 --pipe -N1 '{BIN} sweep --jobs /dev/stdin --per-sample \
         --out part-{{#}}.csv' < jobs.txt && {BIN} sweep --merge part-*.csv --out sweep.csv"
    );
    ok(Command::new("bash")
        .arg("-c")
        .arg(&script)
        .current_dir(d.path())
        .env("CEMPACK_ASSETS", d.path().join("assets")));
    let direct = table_bytes(&d.path().join("direct.csv"));
    assert_eq!(table_bytes(&d.path().join("sweep.csv")), direct);
    assert_eq!(direct.lines().count(), 1 + 16, "8 points × 2 samples");
}
