//! Bad-input catalogue, LAMMPS text dumps: polydisperse, non-periodic, triclinic,
//! non-cubic, missing columns, truncated, bad numbers, duplicate ids, huge atom counts,
//! overlapping grains, non-UTF-8. Each is refused by the real binary (`cempack import`,
//! `cempack network --pack`) with one line naming `file:line` where there is a line, exit 2,
//! no panic, no allocation bomb (2 GiB address-space limit), and no output file written.

use crate::bad_input_support;
use bad_input_support::*;

/// A valid dump: 64 grains of radius 0.6005 m on a simple cubic lattice of spacing 1.2 m
/// (each touching its 6 neighbours with an overlap of 0.001 m; Φ = 0.525) in a periodic
/// 4.8 m box. `edit(id, line)` may change atom lines.
fn dump(header_box: &str, n_header: &str, edit: impl Fn(usize, String) -> String) -> String {
    let mut s = format!(
        "ITEM: TIMESTEP\n0\nITEM: NUMBER OF ATOMS\n{n_header}\nITEM: BOX BOUNDS {header_box}\n"
    );
    for _ in 0..3 {
        s.push_str("0.0 4.8\n");
    }
    s.push_str("ITEM: ATOMS id type x y z radius\n");
    let mut id = 0;
    for i in 0..4 {
        for j in 0..4 {
            for k in 0..4 {
                id += 1;
                let (x, y, z) = (1.2 * i as f64, 1.2 * j as f64, 1.2 * k as f64);
                s.push_str(&edit(id, format!("{id} 1 {x} {y} {z} 0.6005")));
                s.push('\n');
            }
        }
    }
    s
}

fn good() -> String {
    dump("pp pp pp", "64", |_, l| l)
}

/// Import `text` as p.dump; refused with `needles`; and no output file (or temporary) left.
fn import_refused(text: &[u8], needles: &[&str]) -> String {
    let d = tempfile::tempdir().unwrap();
    std::fs::write(d.path().join("p.dump"), text).unwrap();
    let out = run_in(d.path(), &["import", "p.dump", "--out", "p.cpk"]);
    let mut all = vec!["p.dump"];
    all.extend(needles);
    let e = refused(&out, &all);
    assert_eq!(names_in(d.path()), ["p.dump"], "output left behind");
    e
}

/// Line number (1-based) of the first line of `text` that starts with `prefix`, as `:N:`.
fn at_line(text: &str, prefix: &str) -> String {
    let k = text.lines().position(|l| l.starts_with(prefix)).unwrap();
    format!("p.dump:{}:", k + 1)
}

#[test]
fn the_good_dump_imports() {
    let d = tempfile::tempdir().unwrap();
    std::fs::write(d.path().join("p.dump"), good()).unwrap();
    let out = run_in(d.path(), &["import", "p.dump", "--out", "p.cpk"]);
    assert_eq!(out.status.code(), Some(0), "{out:?}");
    assert!(d.path().join("p.cpk").is_file());
}

#[test]
fn polydisperse_dump_is_refused() {
    let t = dump("pp pp pp", "64", |id, l| {
        if id == 10 {
            l.replace(" 0.6005", " 0.65")
        } else {
            l
        }
    });
    import_refused(t.as_bytes(), &["unequal radii", "polydisperse"]);
}

#[test]
fn non_periodic_dump_is_refused_at_the_box_line() {
    let t = dump("pp ff pp", "64", |_, l| l);
    import_refused(t.as_bytes(), &[&at_line(&t, "ITEM: BOX"), "not periodic"]);
}

#[test]
fn triclinic_dump_is_refused() {
    let t = dump("xy xz yz pp pp pp", "64", |_, l| l);
    import_refused(t.as_bytes(), &[&at_line(&t, "ITEM: BOX"), "triclinic"]);
}

#[test]
fn non_cubic_box_is_refused() {
    let t = good().replacen("0.0 4.8\n", "0.0 5.0\n", 1);
    import_refused(t.as_bytes(), &["not cubic"]);
}

#[test]
fn missing_radius_column_is_refused() {
    let t = good().replace("x y z radius", "x y z mass");
    import_refused(t.as_bytes(), &[&at_line(&t, "ITEM: ATOMS"), "radius"]);
}

#[test]
fn truncated_dump_is_refused() {
    let t = good();
    let lines: Vec<&str> = t.lines().collect();
    let cut = lines[..lines.len() - 5].join("\n");
    import_refused(cut.as_bytes(), &["truncated", "59 of 64 atom lines"]);
    // Cut inside a line: that line has too few values.
    let cut = &t[..t.len() - 12];
    let last = format!("p.dump:{}:", cut.lines().count());
    import_refused(cut.as_bytes(), &[&last, "values for 6 columns"]);
}

#[test]
fn nan_coordinate_is_refused_at_its_line() {
    let t = dump("pp pp pp", "64", |id, l| {
        if id == 5 {
            "5 1 nan 0 1.2 0.6005".into()
        } else {
            l
        }
    });
    import_refused(t.as_bytes(), &[&at_line(&t, "5 1 nan"), "bad number"]);
}

#[test]
fn duplicate_ids_are_refused() {
    let t = dump("pp pp pp", "64", |id, l| {
        if id == 7 {
            l.replacen("7 ", "6 ", 1)
        } else {
            l
        }
    });
    import_refused(t.as_bytes(), &["duplicate atom id 6"]);
}

#[test]
fn unparsable_atom_count_is_refused() {
    let t = dump("pp pp pp", "sixty-four", |_, l| l);
    import_refused(t.as_bytes(), &[&at_line(&t, "sixty"), "bad atom count"]);
}

/// 99 999 999 atoms announced in a 3 kB file: refused as truncated, and the reader no
/// longer reserves 4 GB for them first (this run has a 2 GiB address-space limit).
#[test]
fn huge_atom_count_in_the_header_does_not_allocate() {
    let t = dump("pp pp pp", "99999999", |_, l| l);
    import_refused(t.as_bytes(), &["truncated", "of 99999999 atom lines"]);
    let t = dump("pp pp pp", "18446744073709551615", |_, l| l);
    import_refused(t.as_bytes(), &["implausible atom count"]);
}

#[test]
fn zero_radius_is_refused() {
    let t = good().replace(" 0.6005\n", " 0\n");
    import_refused(t.as_bytes(), &["radius 0 ≤ 0"]);
}

#[test]
fn grains_overlapping_far_too_much_are_refused() {
    // Lattice spacing 1.2 with radius 0.62: overlaps of 0.04 m = 0.065 R > 0.05 R.
    let t = good().replace(" 0.6005\n", " 0.62\n");
    import_refused(t.as_bytes(), &["overlap by", "bound 0.05 R"]);
}

#[test]
fn dump_without_atoms_section_is_refused() {
    import_refused(
        b"ITEM: TIMESTEP\n0\nITEM: NUMBER OF ATOMS\n64\n",
        &["no complete snapshot"],
    );
}

#[test]
fn dump_that_is_not_utf8_is_refused() {
    let mut b = good().into_bytes();
    let k = b.len() - 10;
    b[k] = 0xff;
    import_refused(&b, &["UTF-8"]);
}

/// The same refusals reach `network --pack` (sniffed as a dump by its leading `ITEM:`).
#[test]
fn network_refuses_a_bad_dump_with_its_line() {
    let t = dump("pp pp ff", "64", |_, l| l);
    let d = tempfile::tempdir().unwrap();
    std::fs::write(d.path().join("p.dump"), &t).unwrap();
    let args = [
        "network",
        "--bridging",
        "--alpha",
        "0.2",
        "--h0",
        "0",
        "--pack",
        "p.dump",
    ];
    refused(
        &run_in(d.path(), &args),
        &[&at_line(&t, "ITEM: BOX"), "not periodic"],
    );
}

/// A dump whose box is 10⁶ R wide (two atoms): read within the memory limit (the neighbour
/// grid used to be (L/2R)³ cells), then refused as no sphere pack (Φ ≈ 8e-18), exit 2.
#[test]
fn two_atoms_in_a_huge_box_are_read_without_a_grid_bomb() {
    let t = "ITEM: TIMESTEP\n0\nITEM: NUMBER OF ATOMS\n2\nITEM: BOX BOUNDS pp pp pp\n\
             0 1e6\n0 1e6\n0 1e6\nITEM: ATOMS id x y z radius\n1 1 1 1 1\n2 5e5 5e5 5e5 1\n";
    import_refused(t.as_bytes(), &["solid fraction"]);
}

/// The output directory does not exist: the import fails before writing anything.
#[test]
fn import_into_a_missing_directory_is_refused() {
    let d = tempfile::tempdir().unwrap();
    std::fs::write(d.path().join("p.dump"), good()).unwrap();
    let out = run_in(d.path(), &["import", "p.dump", "--out", "nope/p.cpk"]);
    refused(&out, &["nope/p.cpk", "No such file"]);
    assert_eq!(names_in(d.path()), ["p.dump"]);
}
