//! Bad-input catalogue, native packs (.cpk): empty, truncated, bit-flipped,
//! wrong version, huge counts, corrupt physics or metadata, directory, unreadable. Each is
//! refused by the real binary (`cempack network --pack`, `solve --pack`, `cempack --pack`)
//! with one line naming the file and the problem, exit 2, no panic, no allocation bomb
//! (the runs have a 2 GiB address-space limit).

use crate::bad_input_support;
use bad_input_support::*;
use cempack::pack::{Pack, format, lattice};

fn small_pack() -> Pack {
    // FCC, 3³ cells, overlapping by 1e-3 R: 108 grains, 648 contacts.
    lattice::lattice_pack(lattice::Lattice::Fcc, 3, 2.0 - 1e-3, [0.1, 0.2, 0.3]).unwrap()
}

const NETWORK: [&str; 6] = ["network", "--bridging", "--alpha", "0.2", "--h0", "0"];

/// Write `bytes` as p.cpk and run `cempack network --pack p.cpk …` on it.
fn network_on(bytes: &[u8], needles: &[&str]) -> String {
    let d = tempfile::tempdir().unwrap();
    std::fs::write(d.path().join("p.cpk"), bytes).unwrap();
    let mut args = NETWORK.to_vec();
    args.extend(["--pack", "p.cpk"]);
    let mut all = vec!["p.cpk: "];
    all.extend(needles);
    refused(&run_in(d.path(), &args), &all)
}

/// Encode after changing the pack (the checksum is then right: the physics checks or the
/// metadata checks must find the problem).
fn encoded_with(f: impl FnOnce(&mut Pack)) -> Vec<u8> {
    let mut p = small_pack();
    f(&mut p);
    format::encode(&p).unwrap()
}

/// Rewrite the trailing CRC-32 after editing header bytes.
fn fix_crc(b: &mut [u8]) {
    let body = b.len() - 4;
    let crc = crc32fast::hash(&b[..body]);
    b[body..].copy_from_slice(&crc.to_le_bytes());
}

#[test]
fn a_good_pack_is_accepted() {
    let d = tempfile::tempdir().unwrap();
    std::fs::write(
        d.path().join("p.cpk"),
        format::encode(&small_pack()).unwrap(),
    )
    .unwrap();
    let mut args = NETWORK.to_vec();
    args.extend(["--pack", "p.cpk"]);
    let out = run_in(d.path(), &args);
    assert_eq!(out.status.code(), Some(0), "{out:?}");
}

#[test]
fn empty_file_is_refused() {
    network_on(b"", &["neither a cempack pack"]);
}

#[test]
fn truncated_pack_is_refused() {
    let b = format::encode(&small_pack()).unwrap();
    network_on(&b[..b.len() / 2], &["truncated", "the header announces"]);
}

#[test]
fn truncated_header_is_refused() {
    let b = format::encode(&small_pack()).unwrap();
    network_on(&b[..20], &["truncated", "header needs"]);
}

#[test]
fn bit_flip_in_the_positions_fails_the_checksum() {
    let mut b = format::encode(&small_pack()).unwrap();
    let k = b.len() / 2;
    b[k] ^= 0x04;
    network_on(&b, &["checksum mismatch"]);
}

#[test]
fn bit_flip_in_the_checksum_itself_is_caught() {
    let mut b = format::encode(&small_pack()).unwrap();
    let k = b.len() - 1;
    b[k] ^= 0x80;
    network_on(&b, &["checksum mismatch"]);
}

#[test]
fn wrong_version_is_refused_by_number() {
    let mut b = format::encode(&small_pack()).unwrap();
    b[8..12].copy_from_slice(&7u32.to_le_bytes());
    fix_crc(&mut b);
    network_on(&b, &["format version 7", "reads version 1"]);
}

#[test]
fn huge_grain_count_in_the_header_does_not_allocate() {
    let mut b = format::encode(&small_pack()).unwrap();
    b[16..20].copy_from_slice(&9_999_999u32.to_le_bytes());
    fix_crc(&mut b);
    network_on(&b, &["truncated", "the header announces"]);
    b[16..20].copy_from_slice(&u32::MAX.to_le_bytes());
    fix_crc(&mut b);
    network_on(&b, &["implausible header"]);
}

#[test]
fn trailing_bytes_are_refused() {
    let mut b = format::encode(&small_pack()).unwrap();
    b.extend_from_slice(b"junk");
    network_on(&b, &["trailing data"]);
}

#[test]
fn nan_position_is_refused_with_the_grain() {
    network_on(
        &encoded_with(|p| p.positions[7][1] = f64::NAN),
        &["grain 7", "not finite"],
    );
}

#[test]
fn contact_index_out_of_range_is_refused() {
    network_on(
        &encoded_with(|p| p.contacts[3].j = 5000),
        &["contact 3", "out of range"],
    );
}

#[test]
fn negative_contact_force_is_refused() {
    network_on(
        &encoded_with(|p| p.contacts[0].f_n = -1.0),
        &["contact 0", "F_N ≥ 0"],
    );
}

#[test]
fn negative_grain_modulus_in_the_metadata_is_refused() {
    network_on(
        &encoded_with(|p| p.meta.grain.young_pa = -70e9),
        &["metadata", "grain-e"],
    );
}

#[test]
fn zero_grain_radius_in_the_metadata_is_refused() {
    network_on(
        &encoded_with(|p| p.meta.radius_m = 0.0),
        &["metadata", "grain radius 0 m"],
    );
}

#[test]
fn garbled_metadata_json_is_refused() {
    let mut b = format::encode(&small_pack()).unwrap();
    b[36] = b'#';
    fix_crc(&mut b);
    network_on(&b, &["metadata:"]);
}

/// Two grains in a cell 10⁵ R wide: an absurdly sparse pack. The neighbour search used to
/// make (L/2R)³ ≈ 10⁹ cells (4 GB; the run died under the address-space limit); now its
/// cell count is bounded by N, the file is read, and refused as no sphere pack (Φ ≈ 8e-15).
#[test]
fn sparse_pack_in_a_huge_cell_is_read_without_a_grid_and_refused() {
    let b = encoded_with(|p| {
        p.cell = 1e5;
        p.positions.truncate(2);
        p.positions[1] = [5e4, 5e4, 5e4];
        p.contacts.clear();
    });
    let d = tempfile::tempdir().unwrap();
    std::fs::write(d.path().join("p.cpk"), &b).unwrap();
    let mut args = NETWORK.to_vec();
    args.extend(["--pack", "p.cpk"]);
    refused(&run_in(d.path(), &args), &["p.cpk", "solid fraction"]);
}

#[test]
fn directory_instead_of_a_pack_is_refused() {
    let d = tempfile::tempdir().unwrap();
    std::fs::create_dir(d.path().join("p.cpk")).unwrap();
    let mut args = NETWORK.to_vec();
    args.extend(["--pack", "p.cpk"]);
    refused(&run_in(d.path(), &args), &["p.cpk", "directory"]);
    refused(
        &run_in(d.path(), &["solve", "--instant", "--pack", "p.cpk"]),
        &["p.cpk", "directory"],
    );
    refused(
        &run_in(d.path(), &["--pack", "p.cpk"]),
        &["p.cpk", "directory"],
    );
}

/// Unreadable pack: as root the binary runs as `nobody` (see bad_input_preset.rs).
#[test]
fn unreadable_pack_is_refused() {
    use std::os::unix::fs::PermissionsExt;
    let d = open_tempdir();
    let p = d.path().join("p.cpk");
    std::fs::write(&p, format::encode(&small_pack()).unwrap()).unwrap();
    std::fs::set_permissions(&p, std::fs::Permissions::from_mode(0o000)).unwrap();
    let mut args = NETWORK.to_vec();
    args.extend(["--pack", "p.cpk"]);
    refused(
        &run_unprivileged(d.path(), &args),
        &["p.cpk", "Permission denied"],
    );
}
