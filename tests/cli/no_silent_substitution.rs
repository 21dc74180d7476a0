//! Refuse, never substitute: every input that used to give a number without a word about
//! what it stood for is either honoured (and shown) or refused with the reason, exit 2.
//! A sweep of a parameter of the other morphology, a pack file's grain material, a sample
//! set of one's own in `CEMPACK_ASSETS` (never mixed with the shipped samples, and no
//! search of `./assets`), `--samples all` on a single pack, and packs that cannot be sphere
//! packs (no contacts, a solid fraction off by a factor of 8, atoms named by their ids).

use crate::bad_input_support::{BIN, refused};
use serde_json::Value;
use std::path::{Path, PathBuf};
use std::process::{Command, Output};

fn repo(rel: &str) -> PathBuf {
    Path::new(env!("CARGO_MANIFEST_DIR")).join(rel)
}

/// The binary in `dir` with `args`, no `CEMPACK_ASSETS` unless `assets` gives one.
fn run(dir: &Path, assets: Option<&Path>, args: &[&str]) -> Output {
    let mut c = Command::new(BIN);
    c.args(args).current_dir(dir).env_remove("CEMPACK_ASSETS");
    if let Some(a) = assets {
        c.env("CEMPACK_ASSETS", a);
    }
    c.stdin(std::process::Stdio::null())
        .output()
        .expect("the binary runs")
}

fn json_of(out: &Output) -> Value {
    assert!(
        out.status.success(),
        "{}",
        String::from_utf8_lossy(&out.stderr)
    );
    serde_json::from_slice(&out.stdout).expect("JSON on stdout")
}

fn num(v: &Value, key: &str) -> f64 {
    v[key]
        .as_f64()
        .unwrap_or_else(|| panic!("{key} missing in {v}"))
}

// 1. A sweep whose parameter does not belong to the morphology asked for.

#[test]
fn a_sweep_of_h0_or_alpha_on_a_coating_scenario_is_refused() {
    let d = tempfile::tempdir().unwrap();
    for param in ["h0", "a"] {
        let out = run(
            d.path(),
            None,
            &[
                "sweep",
                "--param",
                param,
                "--values",
                "0,0.05",
                "--coating",
                "--delta",
                "0.02",
                "--emit-jobs",
            ],
        );
        refused(&out, &[param, "bridging", "coating"]);
    }
}

#[test]
fn a_sweep_of_delta_on_a_bridging_scenario_is_refused() {
    let d = tempfile::tempdir().unwrap();
    let out = run(
        d.path(),
        None,
        &[
            "sweep",
            "--param",
            "delta",
            "--values",
            "0.01",
            "--bridging",
            "--alpha",
            "0.3",
            "--emit-jobs",
        ],
    );
    refused(&out, &["delta", "coating", "bridging"]);
}

#[test]
fn a_sweep_of_delta_on_the_default_scenario_or_with_coating_runs_coating() {
    let d = tempfile::tempdir().unwrap();
    for extra in [&[][..], &["--coating"][..]] {
        let mut args = vec!["sweep", "--param", "delta", "--values", "0.01,0.03"];
        args.extend(extra);
        args.push("--emit-jobs");
        let out = run(d.path(), None, &args);
        assert!(
            out.status.success(),
            "{}",
            String::from_utf8_lossy(&out.stderr)
        );
        let jobs: Vec<Value> = String::from_utf8_lossy(&out.stdout)
            .lines()
            .map(|l| serde_json::from_str(l).unwrap())
            .collect();
        let deltas: Vec<f64> = jobs
            .iter()
            .map(|j| num(&j["scenario"]["morphology"]["Coating"], "delta"))
            .collect();
        assert_eq!(deltas, [0.01, 0.03], "{extra:?}");
    }
}

// 2. A pack file's grain material is used, shown, or a conflicting flag refused.

/// The 4000-grain LAMMPS dump of tests/data imported with grain E_g = 30 GPa.
fn pack_made_at_30_gpa(dir: &Path) -> PathBuf {
    let dump = repo("tests/data/lammps-direct-4000-seed12345.dump");
    let out = dir.join("e30.cpk");
    let o = run(
        dir,
        None,
        &[
            "import",
            dump.to_str().unwrap(),
            "--out",
            out.to_str().unwrap(),
            "--grain-e",
            "30e9",
        ],
    );
    assert!(o.status.success(), "{}", String::from_utf8_lossy(&o.stderr));
    out
}

#[test]
fn a_pack_files_grain_modulus_is_used_and_shown() {
    let d = tempfile::tempdir().unwrap();
    let pack = pack_made_at_30_gpa(d.path());
    let p = pack.to_str().unwrap();
    let implicit = json_of(&run(
        d.path(),
        None,
        &["solve", "--pack", p, "--instant", "--json"],
    ));
    let stated = json_of(&run(
        d.path(),
        None,
        &[
            "solve",
            "--pack",
            p,
            "--grain-e",
            "30e9",
            "--instant",
            "--json",
        ],
    ));
    // The Voigt estimate depends on E_g through Λ_n and the unit Ẽ_g: with the 70 GPa
    // default instead of the pack's 30 GPa it differs by a factor of about 2.
    assert_eq!(
        num(&implicit, "bulk_voigt_pa"),
        num(&stated, "bulk_voigt_pa"),
        "the pack's grain (30 GPa) is not the one used"
    );
    let text = run(d.path(), None, &["solve", "--pack", p, "--instant"]);
    let text = String::from_utf8_lossy(&text.stdout);
    assert!(text.contains("E_g = 30 GPa"), "grain not shown: {text}");
}

#[test]
fn a_grain_flag_that_contradicts_the_pack_file_is_refused() {
    let d = tempfile::tempdir().unwrap();
    let pack = pack_made_at_30_gpa(d.path());
    let out = run(
        d.path(),
        None,
        &[
            "solve",
            "--pack",
            pack.to_str().unwrap(),
            "--grain-e",
            "70e9",
            "--instant",
        ],
    );
    refused(&out, &["e30.cpk", "grain", "30000000000"]);
}

// 3. A sample set of one's own: never mixed with the shipped samples.

/// A `CEMPACK_ASSETS` folder holding samples 0 and 1 of state 1 only.
fn two_samples_of_state_1(dir: &Path) -> PathBuf {
    let assets = dir.join("mine");
    std::fs::create_dir_all(assets.join("states")).unwrap();
    for k in 0..2 {
        let name = format!("states/s1_{k}.cpk");
        std::fs::copy(repo(&format!("assets/{name}")), assets.join(&name)).unwrap();
    }
    assets
}

#[test]
fn every_sample_of_an_asset_folder_means_its_samples_only() {
    let d = tempfile::tempdir().unwrap();
    let assets = two_samples_of_state_1(d.path());
    let args = [
        "solve",
        "--state",
        "1",
        "--samples",
        "all",
        "--instant",
        "--json",
    ];
    let r = json_of(&run(d.path(), Some(&assets), &args));
    assert_eq!(
        r["n_samples"], 2,
        "shipped samples mixed in: {}",
        r["samples"]
    );
    assert_eq!(r["samples"], serde_json::json!([0, 1]));
}

#[test]
fn a_sample_the_asset_folder_lacks_is_an_error_naming_its_file() {
    let d = tempfile::tempdir().unwrap();
    let assets = two_samples_of_state_1(d.path());
    let out = run(
        d.path(),
        Some(&assets),
        &["solve", "--state", "1", "--sample", "3", "--instant"],
    );
    refused(&out, &["s1_3.cpk", "CEMPACK_ASSETS"]);
}

#[test]
fn an_assets_folder_in_the_working_directory_is_not_searched() {
    let d = tempfile::tempdir().unwrap();
    // ./assets/states/s1_0.cpk holds state 2's pack: were it read, z* would be state 2's.
    let states = d.path().join("assets/states");
    std::fs::create_dir_all(&states).unwrap();
    std::fs::copy(repo("assets/states/s2_0.cpk"), states.join("s1_0.cpk")).unwrap();
    let args = ["solve", "--state", "1", "--instant", "--json"];
    let here = json_of(&run(d.path(), None, &args));
    let elsewhere = json_of(&run(&repo("tests"), None, &args));
    assert_eq!(num(&here, "z_star"), num(&elsewhere, "z_star"));
    assert_eq!(num(&here, "phi"), num(&elsewhere, "phi"));
}

#[test]
fn every_sample_of_a_single_pack_file_is_refused() {
    let d = tempfile::tempdir().unwrap();
    let pack = repo("assets/bench/d500_s1.cpk");
    let out = run(
        d.path(),
        None,
        &[
            "solve",
            "--pack",
            pack.to_str().unwrap(),
            "--samples",
            "all",
            "--instant",
        ],
    );
    refused(&out, &["samples", "d500_s1.cpk"]);
}

#[test]
fn a_sweep_on_a_single_pack_file_is_labelled_one_sample() {
    let d = tempfile::tempdir().unwrap();
    let pack = repo("assets/bench/d500_s1.cpk");
    let out = run(
        d.path(),
        None,
        &[
            "sweep",
            "--pack",
            pack.to_str().unwrap(),
            "--param",
            "a",
            "--values",
            "0.2",
            "--jsonl",
            "--wide",
        ],
    );
    let row = json_of(&out);
    assert_eq!(row["fidelity"], "one-sample");
    assert_eq!(row["n_samples"], 1);
}

// 4. Packs that cannot be sphere packs, and errors naming the file's own atom ids.

/// `n`³ atoms (ids from `first_id`) of radius `r` on a simple cubic lattice of spacing
/// `a` in a periodic box of side n·a, the size column named `size_col`.
fn lattice_dump(n: usize, a: f64, r: f64, first_id: usize, size_col: &str) -> String {
    let l = n as f64 * a;
    let mut s = format!(
        "ITEM: TIMESTEP\n0\nITEM: NUMBER OF ATOMS\n{}\nITEM: BOX BOUNDS pp pp pp\n",
        n * n * n
    );
    for _ in 0..3 {
        s.push_str(&format!("0.0 {l}\n"));
    }
    s.push_str(&format!("ITEM: ATOMS id x y z {size_col}\n"));
    let mut id = first_id;
    for i in 0..n {
        for j in 0..n {
            for k in 0..n {
                let (x, y, z) = (a * i as f64, a * j as f64, a * k as f64);
                s.push_str(&format!("{id} {x} {y} {z} {r}\n"));
                id += 1;
            }
        }
    }
    s
}

fn import_in(dir: &Path, text: &str) -> Output {
    std::fs::write(dir.join("p.dump"), text).unwrap();
    run(dir, None, &["import", "p.dump", "--out", "p.cpk"])
}

#[test]
fn a_pack_without_contacts_is_refused() {
    let d = tempfile::tempdir().unwrap();
    // Surface gaps of 0.02 d: Φ = 0.49, plausible, but nothing touches.
    let e = refused(
        &import_in(d.path(), &lattice_dump(4, 1.02, 0.5, 1, "radius")),
        &["p.dump", "no force-carrying contacts"],
    );
    assert!(!d.path().join("p.cpk").exists(), "{e}");
    // The same pack written by the library, then used: refused, not K = G = 0.
    let text = lattice_dump(4, 1.02, 0.5, 1, "radius");
    let p = cempack::pack::lammps::import(&text, "x", &Default::default()).unwrap();
    let file = d.path().join("loose.cpk");
    cempack::pack::save(&p, &file).unwrap();
    let out = run(
        d.path(),
        None,
        &["solve", "--pack", "loose.cpk", "--instant"],
    );
    refused(&out, &["loose.cpk", "no force-carrying contacts"]);
}

#[test]
fn radii_read_as_diameters_are_refused_with_the_likely_cause() {
    let d = tempfile::tempdir().unwrap();
    // The shipped LAMMPS pack with its radius column relabelled `diameter`: radii halved,
    // Φ 0.0747 instead of 0.5973.
    let text = std::fs::read_to_string(repo("tests/data/lammps-direct-4000-seed12345.dump"))
        .unwrap()
        .replace(
            "ITEM: ATOMS id x y z radius",
            "ITEM: ATOMS id x y z diameter",
        );
    refused(
        &import_in(d.path(), &text),
        &[
            "p.dump",
            "solid fraction",
            "0.0747",
            "radii read as diameters",
        ],
    );
    let out = run(d.path(), None, &["network", "--pack", "p.dump", "--json"]);
    refused(&out, &["p.dump", "0.0747"]);
}

#[test]
fn diameters_read_as_radii_are_refused_with_the_likely_cause() {
    let d = tempfile::tempdir().unwrap();
    // Touching grains of radius 0.5 on a lattice of spacing 0.999, the size column holding
    // the diameter: every neighbour overlaps by a whole radius.
    let text = lattice_dump(6, 0.999, 1.0, 1, "radius");
    refused(
        &import_in(d.path(), &text),
        &["p.dump", "overlap", "diameters read as radii"],
    );
}

#[test]
fn errors_name_the_files_atom_ids() {
    let d = tempfile::tempdir().unwrap();
    // Ids 101… ; atom 164 (the last) moved onto atom 163.
    let mut text = lattice_dump(4, 0.999, 0.5, 101, "radius");
    let last = text.lines().last().unwrap().to_string();
    let mut f: Vec<String> = last.split(' ').map(String::from).collect();
    f[3] = format!("{}", 0.999 * 2.0 + 0.3);
    text = text.replace(&last, &f.join(" "));
    let e = refused(
        &import_in(d.path(), &text),
        &["p.dump", "atoms 163 and 164"],
    );
    assert!(!e.contains("grains 62"), "{e}");
}

#[test]
fn an_atom_outside_the_box_is_named_by_its_id() {
    let d = tempfile::tempdir().unwrap();
    // Atom 101 sits at x = L + 1.0 (outside the box): wrapped, it lands on atom 102's site.
    let text = lattice_dump(4, 0.999, 0.5, 101, "radius");
    let first = text
        .lines()
        .find(|l| l.starts_with("101 "))
        .unwrap()
        .to_string();
    let moved = format!("101 {} 0 0.999 0.5", 4.0 * 0.999 + 0.1);
    let text = text.replace(&first, &moved);
    refused(
        &import_in(d.path(), &text),
        &["p.dump", "atom 101", "outside the box"],
    );
}
