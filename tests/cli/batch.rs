//! The batch recipes of docs/batch.md, run locally: a sweep's jobs through GNU parallel and
//! through the task body of `scripts/slurm-sweep.sh`, merged and compared byte for byte
//! with the table of the same sweep run in one process; `cempack generate --emit-jobs` lines, and such lines
//! run by GNU parallel. Without GNU parallel the parallel tests print why and pass, unless
//! `CEMPACK_REQUIRE_PARALLEL=1` (set by `.ci/run`, which installs it).

use cempack::sweep::rows::{self, Row};
use std::path::{Path, PathBuf};
use std::process::{Command, Output};

const BIN: &str = env!("CARGO_BIN_EXE_cempack");
const VALUES: &str = "0.1,0.2,0.3";

pub fn ok(cmd: &mut Command) -> Output {
    let o = cmd.output().expect("the command runs");
    assert!(
        o.status.success(),
        "{cmd:?}: {}\n{}",
        String::from_utf8_lossy(&o.stdout),
        String::from_utf8_lossy(&o.stderr)
    );
    o
}

/// Whether GNU parallel runs; without it the caller skips (reason printed), unless
/// `CEMPACK_REQUIRE_PARALLEL=1`, where a missing parallel fails the test.
pub fn have_parallel() -> bool {
    let found = Command::new("parallel")
        .arg("--version")
        .output()
        .is_ok_and(|o| o.status.success() && o.stdout.starts_with(b"GNU parallel"));
    if !found {
        assert!(
            std::env::var("CEMPACK_REQUIRE_PARALLEL").as_deref() != Ok("1"),
            "GNU parallel is required (CEMPACK_REQUIRE_PARALLEL=1) but `parallel --version` fails"
        );
        eprintln!("skipped: GNU parallel not found (install it to run the batch recipe tests)");
    }
    found
}

/// A preset on the shipped 500-grain pack, so that each sweep point solves in well under
/// a second.
fn small_preset(dir: &Path) -> PathBuf {
    let pack = Path::new(env!("CARGO_MANIFEST_DIR")).join("assets/bench/d500_s1.cpk");
    let ron = format!(
        "(version: 1, description: \"500 grains\", scenario: (source: File({:?}), \
         samples: One(0), morphology: Bridging(alpha: 0.2, h0_d: 0.01), materials: (\
         grain: (young_pa: 70e9, poisson: 0.3, density_kg_m3: 2500.0), \
         cement: (shear_pa: 3.55e9, poisson: 0.3, density_kg_m3: 900.0)), \
         model: fit, c0: 1.0, tol: 1e-8))",
        pack.display().to_string()
    );
    let p = dir.join("small.ron");
    std::fs::write(&p, ron).unwrap();
    p
}

/// `sweep --emit-jobs` of a over [`VALUES`] into `jobs.txt`, and the same sweep in process
/// (its CSV file).
fn jobs_and_direct(dir: &Path) -> (PathBuf, PathBuf) {
    let preset = small_preset(dir);
    let sweep = |extra: &[&str]| {
        let mut c = Command::new(BIN);
        c.args(["sweep", "--preset"]).arg(&preset);
        c.args(["--param", "alpha", "--values", VALUES]).args(extra);
        c
    };
    let jobs = dir.join("jobs.txt");
    std::fs::write(&jobs, ok(&mut sweep(&["--emit-jobs"])).stdout).unwrap();
    let direct = dir.join("direct.csv");
    ok(sweep(&["--out"]).arg(&direct));
    assert_eq!(rows::read(&direct).unwrap().len(), 3);
    (jobs, direct)
}

/// The table of a sweep CSV file: its bytes after the provenance block (which names the
/// command that wrote the file, so it differs between a sweep and a merge).
pub fn table_bytes(path: &Path) -> String {
    let text = std::fs::read_to_string(path).unwrap();
    let table: String = text
        .split_inclusive('\n')
        .skip_while(|l| l.starts_with('#'))
        .collect();
    assert!(!table.is_empty(), "{}: no table", path.display());
    table
}

/// docs/batch.md's claim: the merged table is the in-process table, byte for byte, in
/// sweep order.
fn assert_same_table(merged: &Path, direct: &Path) {
    assert_eq!(table_bytes(merged), table_bytes(direct));
    let rows: Vec<Row> = rows::read(merged).unwrap();
    let a: Vec<f64> = rows.iter().map(|r| r["alpha"].as_f64().unwrap()).collect();
    assert_eq!(a, [0.1, 0.2, 0.3]);
}

#[test]
fn gnu_parallel_recipe_merges_to_the_in_process_sweep() {
    if !have_parallel() {
        return;
    }
    let d = tempfile::tempdir().unwrap();
    let (jobs, direct) = jobs_and_direct(d.path());
    // docs/batch.md: one job line per process on stdin, parts merged in sweep order.
    let script = format!(
        "parallel --jobs 2 --pipe -N1 '{BIN} sweep --jobs /dev/stdin --out part-{{#}}.csv' < {} \
         && {BIN} sweep --merge part-*.csv --out sweep.csv",
        jobs.display()
    );
    ok(Command::new("bash")
        .arg("-c")
        .arg(&script)
        .current_dir(d.path()));
    let parts = std::fs::read_dir(d.path())
        .unwrap()
        .filter(|e| {
            e.as_ref()
                .unwrap()
                .file_name()
                .to_string_lossy()
                .starts_with("part-")
        })
        .count();
    assert_eq!(parts, 3, "one part per job line");
    assert_same_table(&d.path().join("sweep.csv"), &direct);
}

fn slurm_script() -> PathBuf {
    Path::new(env!("CARGO_MANIFEST_DIR")).join("scripts/slurm-sweep.sh")
}

#[test]
fn slurm_script_parses_and_its_task_bodies_merge_to_the_in_process_sweep() {
    ok(Command::new("bash").arg("-n").arg(slurm_script()));
    let d = tempfile::tempdir().unwrap();
    let (jobs, direct) = jobs_and_direct(d.path());
    let out = d.path().join("out");
    let script = |mode: &str| {
        let mut c = Command::new("bash");
        c.arg(slurm_script()).arg(mode).arg(&jobs).arg(&out);
        c.env("CEMPACK", BIN);
        c
    };
    // Tasks in reverse order: the merge restores the sweep order.
    for id in ["3", "1"] {
        ok(script("task").env("SLURM_ARRAY_TASK_ID", id));
    }
    let o = script("merge").output().unwrap();
    assert!(!o.status.success(), "merge with a missing part must fail");
    let err = String::from_utf8_lossy(&o.stderr);
    assert!(
        err.contains("2 part(s)") && err.contains("3 sweep job(s)"),
        "{err}"
    );
    ok(script("task").env("SLURM_ARRAY_TASK_ID", "2"));
    for bad in ["0", "4", "x"] {
        let o = script("task")
            .env("SLURM_ARRAY_TASK_ID", bad)
            .output()
            .unwrap();
        assert_eq!(o.status.code(), Some(2), "task id {bad}");
        assert!(String::from_utf8_lossy(&o.stderr).contains("is not a line of"));
    }
    ok(&mut script("merge"));
    assert_same_table(&out.join("sweep.csv"), &direct);
}

fn emit(args: &[&str]) -> Vec<String> {
    let o = ok(Command::new(BIN)
        .args(["generate", "--emit-jobs"])
        .args(args));
    String::from_utf8(o.stdout)
        .unwrap()
        .lines()
        .map(String::from)
        .collect()
}

#[test]
fn generate_emit_jobs_lists_one_run_per_state_and_sample() {
    let l = emit(&[
        "--states",
        "5,1,7",
        "--samples",
        "2",
        "--out-dir",
        "my states",
    ]);
    // In state order: 1 and 5 take one run each per sample; 7 lies on the protocol-D curve:
    // one run per sample, its 1 MPa level kept as s7_k and the other levels removed.
    assert_eq!(l.len(), 6, "{l:#?}");
    assert!(l[0].contains("--protocol L --n 4000 --pressure 80000 --seed 11 "));
    assert!(l[0].starts_with("mkdir -p 'my states' && cempack generate"));
    assert!(l[0].ends_with("--out 'my states/s1_0.cpk'"), "{}", l[0]);
    assert!(l[1].contains("--seed 12 ") && l[1].ends_with("s1_1.cpk'"));
    let curve = &l[4];
    assert!(curve.contains(
        "--protocol D --n 4000 --pressure 1000 --path 100000,1000000,10000000 --gas-factor 10 --seed 21"
    ));
    assert!(curve.contains("&& mv 'my states/curve_seed21_p1000000.cpk' 'my states/s7_0.cpk'"));
    for gone in [
        "curve_seed21",
        "curve_seed21_p100000",
        "curve_seed21_p10000000",
    ] {
        assert!(
            curve.contains(&format!("&& rm 'my states/{gone}.cpk'")),
            "{curve}"
        );
    }
    assert!(l[5].contains("--seed 22") && l[5].contains("s7_1.cpk"));
    assert!(l[2].contains("--protocol A --n 4000 --pressure 100000 --seed 51 "));
    // Explicit seeds, grains and --quiet are passed on; the program is the one given.
    let l = emit(&[
        "--states",
        "4",
        "--seeds",
        "7,9",
        "--n",
        "40",
        "--quiet",
        "--program",
        "/opt/c p",
    ]);
    assert_eq!(l.len(), 2);
    assert!(
        l[0].contains("&& '/opt/c p' generate --protocol B --n 40 --pressure 100000 --seed 7 ")
    );
    assert!(l[0].ends_with("--out states/s4_0.cpk --quiet"), "{}", l[0]);
    assert!(l[1].contains("--seed 9 ") && l[1].contains("states/s4_1.cpk"));
    for (bad, what) in [
        (&["--states", "9"][..], "states = 9"),
        (&["--states", "2", "--samples", "0"][..], "samples = 0"),
        (&["--n", "0"][..], "n = 0"),
    ] {
        let o = Command::new(BIN)
            .args(["generate", "--emit-jobs"])
            .args(bad)
            .output()
            .unwrap();
        assert_eq!(o.status.code(), Some(2), "{bad:?}");
        let err = String::from_utf8_lossy(&o.stderr);
        assert!(
            err.trim().lines().count() == 1 && err.contains(what),
            "{bad:?}: {err}"
        );
    }
}

/// Two 40-grain protocol-A samples made by the job lines under GNU parallel: each file is
/// a valid pack of its state at its pressure, and the two seeds give different packs.
#[test]
fn generate_job_lines_run_under_gnu_parallel() {
    if !have_parallel() {
        return;
    }
    let d = tempfile::tempdir().unwrap();
    let dir = d.path().join("set");
    let lines = emit(&[
        "--states",
        "5",
        "--seeds",
        "3,4",
        "--n",
        "40",
        "--quiet",
        "--program",
        BIN,
        "--out-dir",
        dir.to_str().unwrap(),
    ]);
    let jobs = d.path().join("gen.txt");
    std::fs::write(&jobs, lines.join("\n") + "\n").unwrap();
    ok(Command::new("bash")
        .arg("-c")
        .arg(format!("parallel --jobs 2 < {}", jobs.display())));
    let packs: Vec<_> = (0..2)
        .map(|k| cempack::pack::load(&dir.join(format!("s5_{k}.cpk"))).unwrap())
        .collect();
    for p in &packs {
        assert_eq!(p.n(), 40);
        assert_eq!(p.meta.protocol, "A");
        assert!(
            (p.meta.pressure_pa / 1e5 - 1.0).abs() < 1e-9,
            "{}",
            p.meta.pressure_pa
        );
    }
    assert_ne!(
        packs[0].positions, packs[1].positions,
        "seeds 3 and 4 differ"
    );
}

/// The protocol-D curve of states 2, 6, 7, 8 (one 40-grain run: 1 kPa, then 100 kPa, 1 MPa,
/// 10 MPa), made by its job line: the four state files, nothing else left. Long-ish:
/// `cargo test --test cli batch::generate_curve_line -- --ignored`.
#[test]
#[ignore]
fn generate_curve_line_leaves_the_four_state_files() {
    let d = tempfile::tempdir().unwrap();
    let dir = d.path().join("set");
    let lines = emit(&[
        "--states",
        "2,6,7,8",
        "--samples",
        "1",
        "--n",
        "40",
        "--quiet",
        "--program",
        BIN,
        "--out-dir",
        dir.to_str().unwrap(),
    ]);
    assert_eq!(lines.len(), 1);
    ok(Command::new("bash").arg("-c").arg(&lines[0]));
    let mut names: Vec<String> = std::fs::read_dir(&dir)
        .unwrap()
        .map(|e| e.unwrap().file_name().to_string_lossy().into_owned())
        .collect();
    names.sort();
    assert_eq!(names, ["s2_0.cpk", "s6_0.cpk", "s7_0.cpk", "s8_0.cpk"]);
    for (state, p_pa) in [(2, 1e5), (6, 1e3), (7, 1e6), (8, 1e7)] {
        let p = cempack::pack::load(&dir.join(format!("s{state}_0.cpk"))).unwrap();
        assert_eq!(p.n(), 40);
        assert!(
            (p.meta.pressure_pa / p_pa - 1.0).abs() < 1e-9,
            "state {state}"
        );
    }
}
