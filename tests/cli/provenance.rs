//! Every output says where it comes from: `--json` carries a `provenance` object (program,
//! version, commit, command, resolved scenarios, the SHA-256 of every pack read), CSV files
//! start with the same as `# key: value` lines, and `--version` prints version and commit.

use cempack::provenance::{
    PackDigest, Provenance, parse_comment_block, sha256_hex, split_comments,
};
use cempack::scenario::{PackSource, Samples, Scenario};
use cempack::sweep::rows;
use serde_json::Value;
use std::path::{Path, PathBuf};
use std::process::{Command, Output};

const BIN: &str = env!("CARGO_BIN_EXE_cempack");

fn repo(p: &str) -> PathBuf {
    Path::new(env!("CARGO_MANIFEST_DIR")).join(p)
}

fn run(args: &[&str]) -> Output {
    let o = Command::new(BIN)
        .args(args)
        .env_remove("CEMPACK_ASSETS")
        .output()
        .unwrap();
    assert!(
        o.status.success(),
        "cempack {}: {}",
        args.join(" "),
        String::from_utf8_lossy(&o.stderr)
    );
    o
}

fn json(args: &[&str]) -> Value {
    serde_json::from_slice(&run(args).stdout).unwrap()
}

/// The digest of a file of the source tree, as the program must report it.
fn digest_of(sample: usize, file: &str, path: &str) -> PackDigest {
    PackDigest {
        sample,
        file: file.into(),
        sha256: sha256_hex(&std::fs::read(repo(path)).unwrap()),
    }
}

/// The commit the test binary must report: `git rev-parse HEAD` of the source tree (when
/// git can tell and no `CEMPACK_COMMIT` overrode it), else `unknown`.
fn expected_commit() -> Option<String> {
    if std::env::var_os("CEMPACK_COMMIT").is_some() {
        return None;
    }
    let o = Command::new("git")
        .args(["rev-parse", "HEAD"])
        .current_dir(env!("CARGO_MANIFEST_DIR"))
        .output()
        .ok()?;
    o.status
        .success()
        .then(|| String::from_utf8_lossy(&o.stdout).trim().to_string())
}

fn check_program(p: &Provenance, args: &[&str]) {
    assert_eq!(p.program, "cempack");
    assert_eq!(p.version, env!("CARGO_PKG_VERSION"));
    match expected_commit() {
        Some(c) => assert_eq!(p.commit, c),
        None => assert!(
            p.commit == "unknown" || !p.commit.is_empty(),
            "{}",
            p.commit
        ),
    }
    assert_eq!(p.command[1..], *args, "{:?}", p.command);
}

fn provenance_of(v: &Value) -> Provenance {
    serde_json::from_value(v["provenance"].clone()).expect("a provenance object")
}

#[test]
fn version_prints_version_and_commit() {
    let out = String::from_utf8(run(&["--version"]).stdout).unwrap();
    let commit = expected_commit().unwrap_or_else(|| "unknown".into());
    let want = format!("cempack {} (commit {commit})", env!("CARGO_PKG_VERSION"));
    if expected_commit().is_some() {
        assert_eq!(out.trim(), want);
    } else {
        assert!(out.starts_with(&format!("cempack {} (commit ", env!("CARGO_PKG_VERSION"))));
    }
}

#[test]
fn solve_json_records_the_default_scenario_and_the_embedded_pack() {
    let args = ["solve", "--instant", "--json"];
    let v = json(&args);
    let p = provenance_of(&v);
    check_program(&p, &args);
    assert_eq!(p.scenarios, [Scenario::default()]);
    assert_eq!(
        p.packs,
        [digest_of(
            0,
            "embedded assets/default.cpk",
            "assets/default.cpk"
        )]
    );
}

#[test]
fn solve_json_over_all_samples_lists_every_pack_read() {
    let args = [
        "solve",
        "--state",
        "2",
        "--samples",
        "all",
        "--instant",
        "--json",
    ];
    let p = provenance_of(&json(&args));
    check_program(&p, &args);
    let want: Vec<PackDigest> = (0..5)
        .map(|k| {
            let f = format!("assets/states/s2_{k}.cpk");
            digest_of(k, &format!("embedded {f}"), &f)
        })
        .collect();
    assert_eq!(p.packs, want);
    assert_eq!(p.scenarios.len(), 1);
    assert_eq!(p.scenarios[0].source, PackSource::State(2));
    assert_eq!(p.scenarios[0].samples, Samples::All);
}

#[test]
fn a_pack_file_is_named_with_its_checksum_and_network_json_too() {
    let d = tempfile::tempdir().unwrap();
    let pack = d.path().join("mine.cpk");
    std::fs::copy(repo("assets/states/s3_1.cpk"), &pack).unwrap();
    let path = pack.display().to_string();
    for cmd in ["solve", "network"] {
        let mut args = vec![cmd, "--pack", &path, "--alpha", "0.15", "--json"];
        if cmd == "solve" {
            args.insert(1, "--instant");
        }
        let p = provenance_of(&json(&args));
        check_program(&p, &args);
        assert_eq!(
            p.packs,
            [digest_of(0, &path, "assets/states/s3_1.cpk")],
            "{cmd}"
        );
        let sc = &p.scenarios[0];
        assert_eq!(sc.source, PackSource::File(pack.clone()), "{cmd}");
        assert_eq!(
            sc.morphology,
            cempack::network::Morphology::Bridging {
                alpha: 0.15,
                h0_d: 0.01
            }
        );
    }
}

/// The comment block of `text` parsed back: (key, value) pairs.
fn block(text: &str) -> Vec<(String, String)> {
    let (lines, _) = split_comments(text);
    parse_comment_block(&lines)
        .into_iter()
        .map(|(k, v)| (k.to_string(), v.to_string()))
        .collect()
}

fn values<'a>(b: &'a [(String, String)], key: &str) -> Vec<&'a str> {
    b.iter()
        .filter(|(k, _)| k == key)
        .map(|(_, v)| v.as_str())
        .collect()
}

#[test]
fn sweep_csv_starts_with_its_provenance_and_merge_keeps_it() {
    let d = tempfile::tempdir().unwrap();
    let out = d.path().join("a.csv");
    let o = out.display().to_string();
    let args = [
        "sweep", "--param", "alpha", "--values", "0.1,0.2", "--tol", "1e-3", "--out", &o,
    ];
    run(&args);
    let text = std::fs::read_to_string(&out).unwrap();
    assert!(text.starts_with("# program: cempack\n"), "{text:.200}");
    let b = block(&text);
    assert_eq!(values(&b, "version"), [env!("CARGO_PKG_VERSION")]);
    assert_eq!(values(&b, "command"), [format!("{BIN} {}", args.join(" "))]);
    let alphas: Vec<f64> = values(&b, "scenario")
        .iter()
        .map(|s| {
            let sc: Scenario = serde_json::from_str(s).unwrap();
            match sc.morphology {
                cempack::network::Morphology::Bridging { alpha, .. } => alpha,
                m => panic!("{m:?}"),
            }
        })
        .collect();
    assert_eq!(alphas, [0.1, 0.2], "one scenario line per row");
    let packs = values(&b, "pack");
    let sha = sha256_hex(&std::fs::read(repo("assets/default.cpk")).unwrap());
    assert_eq!(
        packs,
        [format!("sample 0 sha256 {sha} embedded assets/default.cpk")]
    );
    // Readers skip the block.
    let rows_a = rows::read(&out).unwrap();
    assert_eq!(rows_a.len(), 2);
    let merged = d.path().join("m.csv");
    run(&[
        "sweep",
        "--merge",
        &o,
        "--out",
        &merged.display().to_string(),
    ]);
    let mtext = std::fs::read_to_string(&merged).unwrap();
    let mb = block(&mtext);
    let file_sha = sha256_hex(text.as_bytes());
    let commit = values(&b, "commit")[0];
    assert_eq!(
        values(&mb, "input"),
        [format!("sha256 {file_sha} commit {commit} {o}")]
    );
    assert_eq!(values(&mb, "scenario"), values(&b, "scenario"));
    assert_eq!(values(&mb, "pack"), packs);
    assert_eq!(rows::read(&merged).unwrap().len(), 2);
}

#[test]
fn sweep_json_lines_carry_each_rows_provenance() {
    let o = run(&[
        "sweep", "--param", "h0", "--values", "0,0.02", "--tol", "1e-3", "--jsonl",
    ]);
    let text = String::from_utf8(o.stdout).unwrap();
    let rows: Vec<Value> = text
        .lines()
        .map(|l| serde_json::from_str(l).unwrap())
        .collect();
    assert_eq!(rows.len(), 2);
    for (r, h0) in rows.iter().zip([0.0, 0.02]) {
        let p = provenance_of(r);
        assert_eq!(p.program, "cempack");
        assert_eq!(p.scenarios.len(), 1);
        assert_eq!(
            p.scenarios[0].morphology,
            cempack::network::Morphology::Bridging {
                alpha: 0.2,
                h0_d: h0
            }
        );
        assert_eq!(p.packs.len(), 1);
        assert_eq!(r["h0"].as_f64(), Some(h0));
    }
}
