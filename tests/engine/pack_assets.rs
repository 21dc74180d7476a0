//! Shipped assets: the embedded default pack, the embedded states and the state search path.

use cempack::{assets, pack};
use std::path::PathBuf;

fn asset(name: &str) -> PathBuf {
    PathBuf::from(env!("CARGO_MANIFEST_DIR"))
        .join("assets")
        .join(name)
}

#[test]
fn embedded_default_is_state_2_sample_0() {
    // The default pack is the paper's state 2 (protocol D, 100 kPa), sample 0: the same bytes
    // as assets/states/s2_0.cpk. It follows the paper's route (assembled at 1 kPa, seed 25,
    // then compressed to 100 kPa), like samples 1–4; a direct 100 kPa assembly gives Φ 0.5817.
    let d = assets::default_pack();
    let file = asset("states/s2_0.cpk");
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

/// Every state file of assets/states/ is embedded byte for byte and decodes to the pack
/// the file holds, so an installed binary needs no assets directory.
#[test]
fn every_shipped_state_is_embedded_and_equals_its_file() {
    let mut n = 0;
    for entry in std::fs::read_dir(asset("states")).unwrap() {
        let path = entry.unwrap().path();
        let name = path.file_stem().unwrap().to_string_lossy().into_owned();
        let (s, k) = name[1..].split_once('_').unwrap();
        let (s, k): (u8, usize) = (s.parse().unwrap(), k.parse().unwrap());
        let embedded = assets::embedded_state(s, k)
            .unwrap_or_else(|| panic!("{} is not embedded", path.display()));
        assert!(
            embedded == std::fs::read(&path).unwrap().as_slice(),
            "{}",
            path.display()
        );
        let from_embedded = pack::format::decode_from(embedded, &name).unwrap();
        assert_eq!(
            from_embedded,
            pack::load(&path).unwrap(),
            "{}",
            path.display()
        );
        assert_eq!(from_embedded, assets::state_pack(s, k).unwrap());
        assert!(assets::available_samples(s).contains(&k));
        n += 1;
    }
    assert_eq!(n, 40, "8 states × 5 samples shipped");
}

#[test]
fn absent_states_say_how_to_make_them() {
    let e = assets::state_pack(2, 19).unwrap_err().to_string();
    assert!(
        e.contains("not available yet") && e.contains("state 2 sample 19"),
        "{e}"
    );
    assert!(
        e.contains("cempack generate --emit-jobs --states 2") && e.contains("CEMPACK_ASSETS"),
        "{e}"
    );
    let e = assets::state_pack(9, 0).unwrap_err().to_string();
    assert_eq!(e, "invalid parameter state = 9: must lie in [1, 8]");
    assert!(assets::available_samples(0).is_empty());
    assert!(assets::embedded_state(2, 19).is_none());
}
