//! Several values after one `--pack` (what a shell glob expands to) are the same sample set
//! as `--pack` repeated, in every command that takes it; a pattern the shell left alone is
//! expanded in name order, and one that matches nothing is refused naming it.

use crate::bad_input_support::refused;
use crate::json_support::{json, run};
use serde_json::Value;
use std::path::Path;

/// A shipped state-1 pack file, as a string.
fn pack(k: usize) -> String {
    Path::new(env!("CARGO_MANIFEST_DIR"))
        .join(format!("assets/states/s1_{k}.cpk"))
        .display()
        .to_string()
}

/// The JSON of `args`, without the command line its provenance records and the wall time.
fn without_command(args: &[&str]) -> Value {
    let mut v = json(args);
    v["provenance"]["command"] = Value::Null;
    drop_times(&mut v);
    v
}

/// `v` without its wall times (`time_ms`, `time_ms_std`), at every depth.
fn drop_times(v: &mut Value) {
    match v {
        Value::Object(m) => {
            m.retain(|k, _| !k.starts_with("time_ms"));
            m.values_mut().for_each(drop_times);
        }
        Value::Array(a) => a.iter_mut().for_each(drop_times),
        _ => {}
    }
}

#[test]
fn several_values_after_one_pack_are_the_set_of_repeated_packs() {
    let packs: Vec<String> = (0..3).map(pack).collect();
    let commands: [&[&str]; 3] = [
        &["network", "--json", "--samples", "all"],
        &["solve", "--instant", "--json", "--samples", "all"],
        &["dn", "--json", "--samples", "all"],
    ];
    for cmd in commands {
        let mut repeated = cmd.to_vec();
        let mut one = cmd.to_vec();
        one.push("--pack");
        for p in &packs {
            repeated.extend(["--pack", p.as_str()]);
            one.push(p);
        }
        let (a, b) = (without_command(&repeated), without_command(&one));
        assert_eq!(
            a["provenance"]["packs"].as_array().unwrap().len(),
            3,
            "{cmd:?}"
        );
        assert!(a == b, "{cmd:?}: the two forms differ");
    }
    // A flag after the values ends them.
    let o = run(&[
        "network", "--json", "--pack", &packs[0], &packs[1], "--sample", "1",
    ]);
    assert!(o.status.success(), "{}", String::from_utf8_lossy(&o.stderr));
    let v: Value = serde_json::from_slice(&o.stdout).unwrap();
    assert_eq!(v["provenance"]["packs"][0]["file"], packs[1].as_str());
}

#[test]
fn a_quoted_pattern_is_its_files_in_name_order() {
    let d = tempfile::tempdir().unwrap();
    // Written out of name order, with a file the pattern leaves out.
    for (name, k) in [("b.cpk", 1), ("c.cpk", 2), ("a.cpk", 0), ("a.txt", 0)] {
        std::fs::copy(pack(k), d.path().join(name)).unwrap();
    }
    let pattern = d.path().join("*.cpk").display().to_string();
    let globbed = json(&["network", "--json", "--samples", "all", "--pack", &pattern]);
    let files: Vec<&str> = globbed["provenance"]["packs"]
        .as_array()
        .unwrap()
        .iter()
        .map(|p| p["file"].as_str().unwrap())
        .collect();
    let names: Vec<String> = ["a.cpk", "b.cpk", "c.cpk"]
        .iter()
        .map(|n| d.path().join(n).display().to_string())
        .collect();
    assert_eq!(files, names);
    let listed = json(&[
        "network",
        "--json",
        "--samples",
        "all",
        "--pack",
        &names[0],
        &names[1],
        &names[2],
    ]);
    assert_eq!(globbed["n_samples"], listed["n_samples"]);
    assert_eq!(globbed["z"], listed["z"]);
}

#[test]
fn a_pattern_that_matches_nothing_is_refused_naming_it() {
    let d = tempfile::tempdir().unwrap();
    let pattern = d.path().join("*.cpk").display().to_string();
    refused(
        &run(&["network", "--samples", "all", "--pack", &pattern]),
        &[&pattern, "matches no file"],
    );
    let bad = d.path().join("s[1.cpk").display().to_string();
    refused(
        &run(&["network", "--pack", &bad]),
        &[&bad, "not a valid pattern"],
    );
    // A subcommand after the launcher's --pack is not a pack.
    refused(
        &run(&["--pack", &pack(0), "solve"]),
        &["solve", "subcommand"],
    );
}
