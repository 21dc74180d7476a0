//! `cempack solve --bond-forces`: the statistics in `--json`, one CSV row per bond of the
//! network `cempack network` describes, and the 3D files read back by the field's own
//! readers (VTK's XML PolyData reader for `.vtp`, OVITO for the LAMMPS data file and its
//! dump local) through `scripts/read-3d.py`. The reader test skips with a message when a
//! reader is not installed, and fails instead under `CEMPACK_REQUIRE_VTK=1` /
//! `CEMPACK_REQUIRE_OVITO=1` (set by `.ci/run`).

use serde_json::Value;
use std::path::Path;
use std::process::Command;

fn cempack(args: &[&str]) -> std::process::Output {
    let o = Command::new(env!("CARGO_BIN_EXE_cempack"))
        .args(args)
        .output()
        .expect("cempack runs");
    assert!(
        o.status.success(),
        "cempack {}: {}",
        args.join(" "),
        String::from_utf8_lossy(&o.stderr)
    );
    o
}

fn json(o: &std::process::Output) -> Value {
    serde_json::from_slice(&o.stdout).expect("stdout is one JSON value")
}

const STATS_KEYS: [&str; 11] = [
    "f_n_histogram",
    "f_t_over_f_n",
    "load_stress_pa",
    "max_f_n_over_mean",
    "max_imbalance",
    "mean_abs_f_n_n",
    "mean_roll_nm",
    "mean_twist_nm",
    "n_bonds",
    "tension_fraction",
    "top10_share",
];

/// The default scenario's shear forces: statistics, CSV, and both 3D formats, in one solve.
#[test]
fn bond_forces_statistics_csv_and_3d_files_agree_with_the_network() {
    let dir = tempfile::tempdir().unwrap();
    let p = |f: &str| dir.path().join(f).display().to_string();
    let (csv, vtp, data) = (p("bonds.csv"), p("pack.vtp"), p("pack.data"));
    let solve = json(&cempack(&[
        "solve",
        "--bond-forces",
        "shear",
        "--json",
        "--bond-forces-out",
        &csv,
        "--export-3d",
        &vtp,
        "--export-3d",
        &data,
    ]));
    let net = json(&cempack(&["network", "--json"]));
    let n_bonds = net["n_bonds"].as_u64().unwrap() as usize;
    let n_grains = net["n_grains"].as_u64().unwrap() as usize;

    let f = &solve["bond_forces"];
    assert_eq!(f["load"], "shear");
    assert_eq!(f["force_unit"], "N per unit strain");
    for which in ["cemented", "uncemented"] {
        let s = f[which].as_object().unwrap_or_else(|| panic!("{which}"));
        let mut keys: Vec<&str> = s.keys().map(String::as_str).collect();
        keys.sort();
        assert_eq!(keys, STATS_KEYS, "{which}");
        let t = s["tension_fraction"].as_f64().unwrap();
        assert!(
            t > 0.3 && t < 0.7,
            "{which}: shear puts about half the bonds in tension: {t}"
        );
    }
    assert_eq!(f["cemented"]["n_bonds"].as_u64().unwrap() as usize, n_bonds);
    // The shear's conjugate stress is G's pure-shear reading: near the isotropic G.
    let g = solve["shear_pa"].as_f64().unwrap();
    let tau = f["cemented"]["load_stress_pa"].as_f64().unwrap();
    assert!((tau - g).abs() < 0.1 * g, "τ {tau} vs G {g}");

    let text = std::fs::read_to_string(&csv).unwrap();
    assert!(text.starts_with("# program: cempack\n"), "provenance block");
    let mut lines = cempack::provenance::strip_comments(&text).lines();
    let header = lines.next().unwrap();
    assert!(
        header.starts_with("bond_i [1],bond_j [1],branch_x_m [m]"),
        "{header}"
    );
    assert!(
        header.contains("bond_f_n_n [N per unit strain]"),
        "{header}"
    );
    let rows: Vec<&str> = lines.collect();
    assert_eq!(
        rows.len(),
        n_bonds,
        "one CSV row per bond of cempack network"
    );
    let tension = rows.iter().filter(|r| r.ends_with(",1")).count();
    let frac = f["cemented"]["tension_fraction"].as_f64().unwrap();
    assert_eq!(tension, (frac * n_bonds as f64).round() as usize);

    let Some(read) = read_back(&[&vtp, &data]) else {
        return;
    };
    let v = &read[&vtp];
    let images = v["images"].as_u64().unwrap() as usize;
    assert_eq!(v["points"].as_u64().unwrap() as usize, n_grains + images);
    assert_eq!(v["lines"].as_u64().unwrap() as usize, n_bonds);
    for a in ["radius", "grain", "kept", "image"] {
        assert!(
            v["point_arrays"].as_array().unwrap().iter().any(|x| x == a),
            "{a}"
        );
    }
    for a in [
        "k_n",
        "k_t",
        "f_n",
        "f_t",
        "m_twist",
        "m_roll",
        "tension",
        "crosses_boundary",
    ] {
        assert_eq!(
            v["cell_array_tuples"][a].as_u64().unwrap() as usize,
            n_bonds,
            "{a}"
        );
    }
    assert_eq!(
        v["cell_sums"]["tension"].as_f64().unwrap() as usize,
        tension
    );
    assert_eq!(
        v["cell_sums"]["crosses_boundary"].as_f64().unwrap() as usize,
        images
    );
    // Every bond is drawn at its length (about 2R), none across the cell.
    let r = v["radius_min"].as_f64().unwrap();
    let (lo, hi) = (
        v["min_line_length"].as_f64().unwrap(),
        v["max_line_length"].as_f64().unwrap(),
    );
    assert!(
        lo > 1.9 * r && hi < 2.1 * r,
        "line lengths {lo:e}..{hi:e}, R {r:e}"
    );
    let cell = v["field"]["cell_lengths"][0].as_f64().unwrap();
    assert!(cell > 10.0 * r);

    let o = &read[&data];
    assert_eq!(o["particles"].as_u64().unwrap() as usize, n_grains);
    assert_eq!(o["bonds_in_data_file"].as_u64().unwrap() as usize, n_bonds);
    assert_eq!(o["bonds"].as_u64().unwrap() as usize, n_bonds);
    for a in ["k_n", "k_t", "f_n", "f_t", "tension", "Bond Type"] {
        assert!(
            o["bond_properties"]
                .as_array()
                .unwrap()
                .iter()
                .any(|x| x == a),
            "{a}"
        );
    }
    let same = |a: f64, b: f64| (a - b).abs() <= 1e-9 * a.abs().max(b.abs());
    for a in ["k_n", "f_n", "f_t"] {
        let (x, y) = (
            o["bond_sums"][a].as_f64().unwrap(),
            v["cell_sums"][a].as_f64().unwrap(),
        );
        assert!(same(x, y), "{a}: OVITO {x} vs VTK {y}");
    }
    assert_eq!(
        o["bond_sums"]["tension"].as_f64().unwrap() as usize,
        tension
    );
    assert_eq!(o["pbc"], serde_json::json!([true, true, true]));
    assert!(same(o["cell"][0].as_f64().unwrap(), cell));
    let (lo, hi) = (
        o["min_bond_length"].as_f64().unwrap(),
        o["max_bond_length"].as_f64().unwrap(),
    );
    assert!(
        lo > 1.9 * r && hi < 2.1 * r,
        "OVITO bond lengths {lo:e}..{hi:e}"
    );
}

/// What the readers see (`scripts/read-3d.py`), or `None` (skipped, with a message) when
/// python3, VTK or OVITO is missing and not required.
fn read_back(files: &[&str]) -> Option<Value> {
    let script = Path::new(env!("CARGO_MANIFEST_DIR")).join("scripts/read-3d.py");
    let required = |var: &str| std::env::var(var).as_deref() == Ok("1");
    let must = required("CEMPACK_REQUIRE_VTK") || required("CEMPACK_REQUIRE_OVITO");
    let out = match Command::new("python3").arg(&script).args(files).output() {
        Ok(o) => o,
        Err(e) => {
            assert!(!must, "python3 is required to read the 3D files back: {e}");
            eprintln!("skipped: python3 not found (CEMPACK_REQUIRE_VTK=1 fails instead)");
            return None;
        }
    };
    let stderr = String::from_utf8_lossy(&out.stderr);
    if out.status.code() == Some(3) {
        let vtk = stderr.contains("vtk is not installed");
        let var = if vtk {
            "CEMPACK_REQUIRE_VTK"
        } else {
            "CEMPACK_REQUIRE_OVITO"
        };
        assert!(!required(var), "{var}=1 but {stderr}");
        eprintln!("skipped: {stderr} (set {var}=1 to fail instead)");
        return None;
    }
    assert!(out.status.success(), "read-3d.py: {stderr}");
    Some(serde_json::from_slice(&out.stdout).expect("read-3d.py prints JSON"))
}

#[test]
fn bond_force_flags_refuse_what_they_cannot_do() {
    let err = |args: &[&str]| {
        let o = Command::new(env!("CARGO_BIN_EXE_cempack"))
            .args(args)
            .output()
            .unwrap();
        assert_eq!(o.status.code(), Some(2), "{args:?}");
        let e = String::from_utf8_lossy(&o.stderr).to_string();
        assert_eq!(e.lines().count(), 1, "one line: {e}");
        e
    };
    let e = err(&["solve", "--bond-forces", "twist"]);
    assert!(
        e.contains("bond-forces = twist") && e.contains("isotropic, shear, xx"),
        "{e}"
    );
    let e = err(&["solve", "--bond-forces-out", "x.csv"]);
    assert!(e.contains("--bond-forces-out needs --bond-forces"), "{e}");
    let e = err(&["solve", "--bond-forces", "shear", "--instant"]);
    assert!(e.contains("instant"), "{e}");
    let e = err(&[
        "solve",
        "--bond-forces",
        "shear",
        "--bond-forces-of",
        "both",
    ]);
    assert!(e.contains("cemented or uncemented"), "{e}");
    let dir = tempfile::tempdir().unwrap();
    let bad = dir.path().join("pack.xyz").display().to_string();
    let e = err(&["network", "--export-3d", &bad]);
    assert!(e.contains(".vtp") && e.contains(".data"), "{e}");
    assert!(
        std::fs::read_dir(dir.path()).unwrap().next().is_none(),
        "nothing written"
    );
}
