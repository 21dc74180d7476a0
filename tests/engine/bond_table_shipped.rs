//! The shipped slab table (assets/bond/slab-table.bin, embedded): it decodes, its nodes are
//! the slab model's values (a seeded random subset rebuilt), and a damaged file is refused
//! with a one-line error.

use cempack::bond::slab::SlabModel;
use cempack::bond::table::{EMBEDDED, N_BETA, N_DELTA, N_GAMMA, TableModel};
use rand::{RngExt, SeedableRng};
use rand_chacha::ChaCha8Rng;
use std::time::Instant;

fn shipped() -> TableModel {
    TableModel::from_bytes(EMBEDDED, "embedded").expect("the shipped table decodes")
}

#[test]
fn shipped_table_decodes_and_is_the_one_the_model_uses() {
    let t0 = Instant::now();
    let t = shipped();
    println!(
        "[time] shipped table: {} bytes decoded in {:.3} ms",
        EMBEDDED.len(),
        t0.elapsed().as_secs_f64() * 1e3
    );
    let shared = TableModel::shared();
    for (i, j) in [(0, 0), (5, 17), (N_BETA - 1, N_GAMMA - 1)] {
        assert_eq!(
            shared.gap_node(i, j).2.to_bits(),
            t.gap_node(i, j).2.to_bits()
        );
    }
    assert_eq!(
        TableModel::from_bytes(&t.to_bytes(), "re-encoded")
            .unwrap()
            .to_bytes(),
        EMBEDDED
    );
}

#[test]
fn shipped_table_nodes_equal_the_slab_on_a_random_subset() {
    let t = shipped();
    let slab = SlabModel::default();
    let mut rng = ChaCha8Rng::seed_from_u64(18);
    let mut worst: f64 = 0.0;
    for k in 0..16 {
        let (beta, shape, stored) = if k % 2 == 0 {
            t.gap_node(rng.random_range(0..N_BETA), rng.random_range(0..N_GAMMA))
        } else {
            t.contact_node(rng.random_range(0..N_BETA), rng.random_range(0..N_DELTA))
        };
        let fresh = slab.ratio(beta, shape).ln();
        let d = (fresh - stored).abs();
        assert!(
            d <= 1e-9,
            "node β {beta}, {shape:?}: table {stored}, slab {fresh}"
        );
        worst = worst.max(d);
    }
    println!("16 random nodes: largest |ln k_table − ln k_slab| = {worst:.1e}");
}

#[test]
fn a_damaged_table_is_refused_with_one_line() {
    let good = EMBEDDED.to_vec();
    let mut flipped = good.clone();
    flipped[good.len() / 2] ^= 0x10;
    let e = TableModel::from_bytes(&flipped, "t.bin")
        .unwrap_err()
        .to_string();
    assert!(e.starts_with("t.bin: checksum mismatch"), "{e}");
    assert!(!e.contains('\n'));
    let e = TableModel::from_bytes(&good[..good.len() - 9], "t.bin")
        .unwrap_err()
        .to_string();
    assert!(e.contains("checksum mismatch"), "{e}");
    let e = TableModel::from_bytes(b"not a table", "t.bin")
        .unwrap_err()
        .to_string();
    assert!(e.contains("bad magic"), "{e}");
    // A consistent checksum over a header this build does not expect (version 2).
    let mut v2 = good[..good.len() - 4].to_vec();
    v2[8..12].copy_from_slice(&2u32.to_le_bytes());
    let crc = crc32fast::hash(&v2);
    v2.extend_from_slice(&crc.to_le_bytes());
    let e = TableModel::from_bytes(&v2, "t.bin")
        .unwrap_err()
        .to_string();
    assert!(
        e.contains("format version is 2, this build expects 1"),
        "{e}"
    );
}

#[test]
fn table_check_rejects_a_corrupt_file_with_one_line_and_status_2() {
    let dir = tempfile::tempdir().unwrap();
    let path = dir.path().join("t.bin");
    let mut bytes = EMBEDDED.to_vec();
    bytes[100] ^= 1;
    std::fs::write(&path, &bytes).unwrap();
    let out = std::process::Command::new(env!("CARGO_BIN_EXE_cempack"))
        .args(["table", "check"])
        .arg(&path)
        .output()
        .unwrap();
    assert_eq!(out.status.code(), Some(2));
    let err = String::from_utf8(out.stderr).unwrap();
    assert_eq!(err.lines().count(), 1, "{err}");
    assert!(err.contains("checksum mismatch"), "{err}");
    std::fs::write(&path, EMBEDDED).unwrap();
    let ok = std::process::Command::new(env!("CARGO_BIN_EXE_cempack"))
        .args(["table", "check"])
        .arg(&path)
        .output()
        .unwrap();
    assert!(ok.status.success());
}
