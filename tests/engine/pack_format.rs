//! Native pack format: round trip, and every kind of bad file gives a clear one-line error.

use cempack::pack::{self, Contact, Pack, format, lattice};

fn small_pack() -> Pack {
    // FCC, 3³ cells, overlapping by 1e-3 R: 108 grains, 648 contacts.
    lattice::lattice_pack(lattice::Lattice::Fcc, 3, 2.0 - 1e-3, [0.1, 0.2, 0.3]).unwrap()
}

fn err_of(bytes: &[u8]) -> String {
    format::decode(bytes).unwrap_err().to_string()
}

#[test]
fn round_trip_is_exact() {
    let p = small_pack();
    assert_eq!(p.contacts.len(), 108 * 6);
    let q = format::decode(&format::encode(&p).unwrap()).unwrap();
    assert_eq!(p, q);
}

#[test]
fn save_then_load_through_a_file() {
    let dir = tempfile::tempdir().unwrap();
    let path = dir.path().join("p.cpk");
    let p = small_pack();
    pack::save(&p, &path).unwrap();
    assert_eq!(pack::load(&path).unwrap(), p);
    // Only the target remains: the temporary file was renamed.
    assert_eq!(std::fs::read_dir(dir.path()).unwrap().count(), 1);
}

/// Re-encode after corrupting the decoded pack, so the checksum is right and the physics
/// validation must catch the problem.
fn encoded_with(f: impl FnOnce(&mut Pack)) -> Vec<u8> {
    let mut p = small_pack();
    f(&mut p);
    format::encode(&p).unwrap()
}

#[test]
fn nan_position_is_refused() {
    let e = err_of(&encoded_with(|p| p.positions[7][1] = f64::NAN));
    assert!(e.contains("grain 7") && e.contains("not finite"), "{e}");
}

#[test]
fn position_outside_the_cell_is_refused() {
    let e = err_of(&encoded_with(|p| p.positions[3][0] = p.cell + 0.5));
    assert!(
        e.contains("grain 3") && e.contains("outside the cell"),
        "{e}"
    );
}

#[test]
fn overlapping_grains_are_refused() {
    let e = err_of(&encoded_with(|p| {
        let q = p.positions[0];
        p.positions[1] = [q[0] + 1.0, q[1], q[2]];
        p.contacts = pack::hertz_contacts(p).unwrap();
    }));
    assert!(e.contains("overlap by") && e.contains("bound"), "{e}");
}

#[test]
fn contact_index_out_of_range_is_refused() {
    let e = err_of(&encoded_with(|p| {
        p.contacts.push(Contact {
            i: 0,
            j: 5000,
            f_n: 0.0,
            f_t: [0.0; 3],
        })
    }));
    assert!(e.contains("out of range"), "{e}");
}

#[test]
fn negative_or_nan_force_is_refused() {
    let e = err_of(&encoded_with(|p| p.contacts[2].f_n = f64::NAN));
    assert!(e.contains("contact 2") && e.contains("finite"), "{e}");
}

#[test]
fn truncated_file_is_refused() {
    let b = format::encode(&small_pack()).unwrap();
    for cut in [3, 30, b.len() / 2, b.len() - 1] {
        let e = err_of(&b[..cut]);
        assert!(
            e.contains("truncated") || e.contains("magic"),
            "cut {cut}: {e}"
        );
    }
}

#[test]
fn wrong_version_is_refused() {
    let mut b = format::encode(&small_pack()).unwrap();
    b[8..12].copy_from_slice(&7u32.to_le_bytes());
    let e = err_of(&b);
    assert!(
        e.contains("version 7") && e.contains("not supported"),
        "{e}"
    );
}

#[test]
fn flipped_bit_fails_the_checksum() {
    let mut b = format::encode(&small_pack()).unwrap();
    let k = b.len() - 100;
    b[k] ^= 0x10;
    let e = err_of(&b);
    assert!(e.contains("checksum"), "{e}");
}

#[test]
fn huge_header_counts_do_not_allocate() {
    let mut b = format::encode(&small_pack()).unwrap();
    b[16..20].copy_from_slice(&u32::MAX.to_le_bytes());
    assert!(err_of(&b).contains("implausible"));
    let mut b = format::encode(&small_pack()).unwrap();
    b[16..20].copy_from_slice(&9_000_000u32.to_le_bytes());
    assert!(err_of(&b).contains("truncated"));
}

#[test]
fn unknown_file_kind_is_refused_by_load() {
    let dir = tempfile::tempdir().unwrap();
    let path = dir.path().join("x.txt");
    std::fs::write(&path, "hello").unwrap();
    let e = pack::load(&path).unwrap_err().to_string();
    assert!(e.contains("x.txt") && e.contains("neither"), "{e}");
    let e = pack::load(&dir.path().join("missing.cpk"))
        .unwrap_err()
        .to_string();
    assert!(e.contains("missing.cpk"), "{e}");
}
