//! LAMMPS dump import: the 4000-grain pack of `tests/data/`, and refusals of what the engine does not
//! model.

use cempack::pack::{self, lammps};
use std::path::PathBuf;

fn lammps_dump() -> PathBuf {
    PathBuf::from(env!("CARGO_MANIFEST_DIR")).join("tests/data/lammps-direct-4000-seed12345.dump")
}

fn import(text: &str) -> Result<cempack::pack::Pack, String> {
    lammps::import(text, "t.dump", &lammps::ImportOptions::default()).map_err(|e| e.to_string())
}

/// A tiny valid dump: 8 grains of radius 0.5 on a simple cubic lattice of spacing 1.2
/// (surface gaps 0.2 d), cell side 2.4 … too small for the minimum image, so use 4³ cells.
fn sc_dump(header_box: &str, radius: impl Fn(usize) -> f64, cols: &str) -> String {
    let n = 4;
    let mut s = format!(
        "ITEM: TIMESTEP\n0\nITEM: NUMBER OF ATOMS\n{}\nITEM: BOX BOUNDS {header_box}\n",
        n * n * n
    );
    for _ in 0..3 {
        s.push_str("0.0 4.8\n");
    }
    s.push_str(&format!("ITEM: ATOMS {cols}\n"));
    let mut id = 0;
    for i in 0..n {
        for j in 0..n {
            for k in 0..n {
                id += 1;
                let r = radius(id);
                let (x, y, z) = (1.2 * i as f64, 1.2 * j as f64, 1.2 * k as f64);
                s.push_str(&match cols {
                    "id x y z radius" => format!("{id} {x} {y} {z} {r}\n"),
                    _ => format!("{id} 1 {r} {z} {y} {x} 0.0\n"),
                });
            }
        }
    }
    s
}

#[test]
fn lammps_pack_matches_its_readme() {
    let p = pack::load(&lammps_dump()).unwrap();
    assert_eq!(p.n(), 4000);
    // tests/data/README.md: Φ 0.5973 (4 digits).
    assert!(
        (p.solid_fraction() - 0.5973).abs() < 5e-5,
        "Φ = {}",
        p.solid_fraction()
    );
    // README: z 4.336 = 2 × contacts / N; contacts here are overlapping pairs (h > 0), the
    // same criterion as LAMMPS compute contact/atom, so the count matches to the last digit.
    let z = 2.0 * p.contacts.len() as f64 / 4000.0;
    assert!((z - 4.336).abs() < 5e-4, "z = {z}");
    // README: mean overlap 2.70e-4 d = 5.40e-4 R.
    let nl = pack::NeighborList::build(&p, 0.0).unwrap();
    let mean_h = -nl.pairs.iter().map(|q| q.gap).sum::<f64>() / nl.pairs.len() as f64;
    assert!(
        (mean_h / 2.0 - 2.70e-4).abs() < 0.01e-4,
        "mean overlap {} d",
        mean_h / 2.0
    );
    // README: P/P_target 0.999 at 100 kPa; Hertz forces from the overlaps give the virial.
    assert!(
        (p.meta.pressure_pa / 1e5 - 0.999).abs() < 1e-3,
        "P = {}",
        p.meta.pressure_pa
    );
    assert_eq!(p.meta.radius_m, 5e-5);
    assert!(p.contacts.iter().all(|c| c.f_t == [0.0; 3] && c.f_n > 0.0));
}

#[test]
fn small_dump_with_reordered_extra_columns() {
    let a = import(&sc_dump("pp pp pp", |_| 0.5, "id x y z radius")).unwrap();
    let b = import(&sc_dump("pp pp pp", |_| 0.5, "id type radius z y x vx")).unwrap();
    assert_eq!(a.n(), 64);
    assert!((a.cell - 9.6).abs() < 1e-12);
    // Columns permuted (x ↔ z): same set of positions up to the axis swap.
    let key = |v: &mut Vec<[f64; 3]>| v.sort_by(|p, q| p.partial_cmp(q).unwrap());
    let mut swapped: Vec<[f64; 3]> = b.positions.iter().map(|p| [p[2], p[1], p[0]]).collect();
    let mut orig = a.positions.clone();
    key(&mut swapped);
    key(&mut orig);
    assert_eq!(swapped, orig);
    assert!(a.contacts.is_empty());
}

#[test]
fn last_snapshot_is_used() {
    let one = sc_dump("pp pp pp", |_| 0.5, "id x y z radius");
    let two = sc_dump("pp pp pp", |_| 0.55, "id x y z radius");
    let p = import(&format!("{one}{two}")).unwrap();
    assert_eq!(p.meta.radius_m, 0.55);
}

#[test]
fn polydisperse_dump_is_refused() {
    let e = import(&sc_dump(
        "pp pp pp",
        |id| 0.5 + 1e-3 * (id % 3) as f64,
        "id x y z radius",
    ))
    .unwrap_err();
    assert!(
        e.contains("unequal radii") && e.contains("identical spheres"),
        "{e}"
    );
}

#[test]
fn non_periodic_dump_is_refused() {
    let e = import(&sc_dump("pp pp fm", |_| 0.5, "id x y z radius")).unwrap_err();
    assert!(e.contains("t.dump:5") && e.contains("not periodic"), "{e}");
}

#[test]
fn triclinic_dump_is_refused() {
    let e = import(&sc_dump("xy xz yz pp pp pp", |_| 0.5, "id x y z radius")).unwrap_err();
    assert!(e.contains("triclinic"), "{e}");
}

#[test]
fn non_cubic_dump_is_refused() {
    let d = sc_dump("pp pp pp", |_| 0.5, "id x y z radius").replacen(
        "0.0 4.8\n0.0 4.8\n0.0 4.8",
        "0.0 4.8\n0.0 4.8\n0.0 5.0",
        1,
    );
    let e = import(&d).unwrap_err();
    assert!(e.contains("not cubic"), "{e}");
}

#[test]
fn missing_radius_column_is_refused() {
    let d = sc_dump("pp pp pp", |_| 0.5, "id x y z radius")
        .replace("ITEM: ATOMS id x y z radius", "ITEM: ATOMS id x y z r");
    let e = import(&d).unwrap_err();
    assert!(e.contains("missing column `radius`"), "{e}");
}

#[test]
fn truncated_dump_is_refused() {
    let d = sc_dump("pp pp pp", |_| 0.5, "id x y z radius");
    let cut = &d[..d.len() - 40];
    let e = import(cut).unwrap_err();
    assert!(e.contains("truncated") || e.contains("values for"), "{e}");
}

#[test]
fn nan_coordinate_is_refused() {
    let d = sc_dump("pp pp pp", |_| 0.5, "id x y z radius").replacen(
        "\n2 0 0 1.2 0.5",
        "\n2 0 0 nan 0.5",
        1,
    );
    let e = import(&d).unwrap_err();
    assert!(e.contains("bad number"), "{e}");
}
