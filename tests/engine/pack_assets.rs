//! Shipped assets: the embedded default pack and the state search path.

use cempack::{assets, pack};
use std::path::PathBuf;

#[test]
fn embedded_default_is_state_2_sample_0() {
    // Since the DEM states shipped (issue 5), the default pack is the paper's state 2
    // (protocol D, 100 kPa), sample 0: the same bytes as assets/states/s2_0.cpk. Since
    // session 4 it follows the paper's route (assembled at 1 kPa, seed 25, then compressed to
    // 100 kPa), like samples 1–4; the direct 100 kPa assembly it replaced had Φ 0.5817.
    let d = assets::default_pack();
    let file = PathBuf::from(env!("CARGO_MANIFEST_DIR")).join("assets/states/s2_0.cpk");
    let bytes = std::fs::read(&file).unwrap();
    assert!(
        assets::DEFAULT_PACK_BYTES == bytes.as_slice(),
        "assets/default.cpk differs from assets/states/s2_0.cpk: copy it again"
    );
    let p = pack::load(&file).unwrap();
    assert_eq!(d, p);
    assert_eq!(d.n(), 4000);
    assert_eq!(d.meta.protocol, "D");
    assert!((d.meta.pressure_pa / 1e5 - 1.0).abs() < 1e-12);
    // The 1 kPa route's solid fraction (0.5931; Table 1: 0.594), not the direct route's 0.5817.
    let phi = d.solid_fraction();
    assert!((phi - 0.5931).abs() < 5e-4, "default pack Φ {phi}");
    assert!(
        (phi - 0.594).abs() < 0.005,
        "default pack Φ {phi} vs Table 1's 0.594"
    );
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
