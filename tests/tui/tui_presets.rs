//! Every shipped preset (presets/*.ron) loads, is valid, and solves with the real engine.
//! States that are not shipped in assets/ yet are solved on the embedded pack instead
//! (the test prints which).

use cempack::material::Materials;
use cempack::scenario::{PackSource, Scenario};
use cempack::tui::io::presets;
use std::path::Path;

fn shipped() -> Vec<(String, Scenario)> {
    let dir = Path::new(env!("CARGO_MANIFEST_DIR")).join("presets");
    let names = presets::list_dir(&dir).expect("presets/ readable");
    assert!(
        names.len() >= 13,
        "expected the paper's presets, found {names:?}"
    );
    names
        .into_iter()
        .map(|n| {
            let s = presets::load(&dir.join(&n)).unwrap_or_else(|e| panic!("{n}: {e}"));
            (n, s)
        })
        .collect()
}

/// Every file of presets/ is embedded (offered from any directory) with the same text.
#[test]
fn every_file_of_presets_is_embedded() {
    let dir = Path::new(env!("CARGO_MANIFEST_DIR")).join("presets");
    let names = presets::list_dir(&dir).unwrap();
    let embedded: Vec<&str> = presets::SHIPPED.iter().map(|(n, _)| *n).collect();
    assert_eq!(names.len(), embedded.len(), "{names:?} vs {embedded:?}");
    for n in &names {
        let text = std::fs::read_to_string(dir.join(n)).unwrap();
        assert_eq!(presets::shipped_text(n), Some(text.as_str()), "{n}");
    }
}

#[test]
fn every_shipped_preset_loads_and_is_valid() {
    for (name, s) in shipped() {
        s.validate().unwrap_or_else(|e| panic!("{name}: {e}"));
    }
}

#[test]
fn shipped_presets_cover_the_papers_cases() {
    let all = shipped();
    let get = |n: &str| {
        &all.iter()
            .find(|(x, _)| x == n)
            .unwrap_or_else(|| panic!("{n} missing"))
            .1
    };
    for st in 1..=8u8 {
        let s = get(&format!("hydrate-bridging-state{st}.ron"));
        assert_eq!(s.source, PackSource::State(st));
        assert_eq!(s.materials, Materials::HYDRATE);
    }
    let stiff = get("stiff-cement-state4.ron");
    let want = Materials::stiff_cement().cement.shear_pa;
    assert!(
        (stiff.materials.cement.shear_pa - want).abs() <= 1e-9 * want,
        "G_c = G_g"
    );
    assert_eq!(
        stiff.materials.cement.poisson,
        Materials::stiff_cement().cement.poisson,
        "ν_c of the stiff cement (Fig. 14's reference)"
    );
    for st in [3u8, 4] {
        let s = get(&format!("coating-state{st}.ron"));
        assert!(matches!(
            s.morphology,
            cempack::network::Morphology::Coating { .. }
        ));
    }
    let c0 = get("c0-zero-state4.ron");
    let base = get("hydrate-bridging-state4.ron");
    assert_eq!(c0.c0, 0.0);
    assert_eq!(
        Scenario {
            c0: 1.0,
            ..c0.clone()
        },
        *base,
        "c0 = 0 differs only in c0"
    );
    // The embedded default equals the shipped file and the engine's default scenario.
    let d = presets::parse(cempack::tui::DEFAULT_PRESET, "embedded").unwrap();
    assert_eq!(&d, get("default.ron"));
    assert_eq!(d, Scenario::default());
}

/// Long (several seconds of solves or DEM steps), not in the default run:
/// `cargo test --test tui tui_presets::every_shipped_preset_solves_with_the_real_engine -- --ignored`.
#[test]
#[ignore]
fn every_shipped_preset_solves_with_the_real_engine() {
    use cempack::tui::worker::compute::{Compute, Level};
    use cempack::tui::worker::engine::{EngineCompute, shipped_states};
    let on_disk = shipped_states();
    let mut engine = EngineCompute::new();
    let cancel = std::sync::atomic::AtomicBool::new(false);
    for (name, mut s) in shipped() {
        if let PackSource::State(n) = s.source
            && !on_disk.contains(&n)
        {
            println!(
                "{name}: state {n} is not shipped in assets/ yet; solved on the embedded pack"
            );
            s.source = PackSource::Embedded;
            s.samples = cempack::scenario::Samples::One(0);
        }
        // One sample at the loose tolerance: what the app shows first; the full level only
        // tightens the tolerance and adds samples.
        let o = engine
            .evaluate(&s, Level::OneSample, &cancel)
            .unwrap_or_else(|e| panic!("{name}: {e}"));
        let n = &o.report.values;
        let (k, g) = (n.bulk_pa.unwrap(), n.shear_pa.unwrap());
        let (kv, gv) = (n.bulk_voigt_pa.unwrap(), n.shear_voigt_pa.unwrap());
        assert!(k > 0.0 && g > 0.0, "{name}: K = {k}, G = {g}");
        // Voigt is an upper bound; 1e-3 relative covers the loose solver tolerance (1e-4).
        assert!(
            k <= kv * (1.0 + 1e-3) && g <= gv * (1.0 + 1e-3),
            "{name}: K {k} ≤ {kv}, G {g} ≤ {gv}"
        );
        assert!(n.network.z > 0.0 && n.network.saturation > 0.0, "{name}");
    }
}
