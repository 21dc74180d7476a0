//! Shipped assets: the embedded default pack and the state search path.

use cempack::{assets, pack};
use std::path::PathBuf;

#[test]
fn embedded_default_is_the_imported_lammps_pack() {
    let d = assets::default_pack();
    let dump = PathBuf::from(env!("CARGO_MANIFEST_DIR"))
        .join("../shared/packs/lammps-direct-4000-seed12345.dump");
    let p = pack::load(&dump).unwrap();
    // Same grains and contacts; metadata differs only by the recorded seed and source.
    // (Regenerate with the command in assets/README.md if the importer changes.)
    assert!(
        d.positions == p.positions,
        "positions differ: re-import assets/default.cpk"
    );
    assert!(
        d.contacts == p.contacts,
        "contacts differ: re-import assets/default.cpk"
    );
    assert_eq!(d.cell, p.cell);
    assert_eq!(d.meta.seed, 12345);
    // Compact: < 1 MB per 4000-grain pack with contacts.
    assert!(assets::DEFAULT_PACK_BYTES.len() < 1_000_000);
}

#[test]
fn absent_states_say_they_are_not_shipped_yet() {
    // Point the search path at an empty directory first; `./assets` and the manifest
    // directory may hold states once the DEM issue ships them, so only check the wording
    // for a sample index that will never be shipped.
    let e = assets::state_pack(2, 19).unwrap_err().to_string();
    assert!(
        e.contains("not available yet") && e.contains("state"),
        "{e}"
    );
    let e = assets::state_pack(9, 0).unwrap_err().to_string();
    assert!(e.contains("state") && e.contains("1 to 8"), "{e}");
    assert!(assets::available_samples(0).is_empty());
}
