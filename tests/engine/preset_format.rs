//! The RON preset format: round trip, defaults, unknown fields, positions in errors, atomic save.

use cempack::network::Morphology;
use cempack::preset::{self, Preset};
use cempack::scenario::{SCENARIO_VERSION, Scenario};

#[test]
fn a_preset_round_trips_through_text_and_file() {
    let s = Scenario {
        c0: 0.5,
        morphology: Morphology::Coating { delta: 0.01 },
        ..Scenario::default()
    };
    let p = Preset::new(s, "coating test");
    let text = preset::to_text(&p).unwrap();
    assert_eq!(preset::parse(&text, "mem").unwrap(), p);
    let dir = tempfile::tempdir().unwrap();
    let path = dir.path().join("x.ron");
    preset::save(&p, &path).unwrap();
    assert_eq!(preset::load(&path).unwrap(), p);
}

#[test]
fn omitted_fields_take_their_defaults() {
    let p = preset::parse("(version: 1, scenario: (c0: 0.0))", "mem").unwrap();
    let expect = Scenario {
        c0: 0.0,
        ..Scenario::default()
    };
    assert_eq!(p.scenario, expect);
    assert_eq!(p.description, "");
    let p = preset::parse("(version: 1)", "mem").unwrap();
    assert_eq!(p.scenario, Scenario::default());
}

#[test]
fn unknown_fields_are_errors_with_file_line_col() {
    let text =
        "(\n    version: 1,\n    scenario: (\n        c0: 1.0,\n        colour: 3,\n    ),\n)";
    let e = preset::parse(text, "p.ron").unwrap_err().to_string();
    assert!(e.starts_with("p.ron:5:"), "{e}");
    assert!(e.contains("colour"), "{e}");
    let e = preset::parse("(version: 1, scenario: (c0: -1.0))", "q.ron")
        .unwrap_err()
        .to_string();
    assert!(e.contains("q.ron") && e.contains("c0"), "{e}");
}

#[test]
fn other_versions_are_refused_by_name() {
    let e = preset::parse("(version: 99)", "v.ron")
        .unwrap_err()
        .to_string();
    assert!(
        e.contains("v.ron") && e.contains("99") && e.contains(&SCENARIO_VERSION.to_string()),
        "{e}"
    );
    assert!(
        preset::parse("(scenario: ())", "w.ron").is_err(),
        "version is required"
    );
}

/// Save writes a sibling temporary file and renames it: the directory holds only the target
/// afterwards, the old content is fully replaced, and a failed save leaves the old file alone.
#[test]
fn save_is_atomic_and_never_loses_the_previous_preset() {
    let dir = tempfile::tempdir().unwrap();
    let path = dir.path().join("p.ron");
    let a = Preset::new(Scenario::default(), "first");
    preset::save(&a, &path).unwrap();
    let b = Preset::new(
        Scenario {
            c0: 0.25,
            ..Scenario::default()
        },
        "second",
    );
    preset::save(&b, &path).unwrap();
    assert_eq!(preset::load(&path).unwrap(), b);
    let names: Vec<_> = std::fs::read_dir(dir.path())
        .unwrap()
        .map(|e| e.unwrap().file_name())
        .collect();
    assert_eq!(names.len(), 1, "no temporary file left behind: {names:?}");
    // Saving onto a path whose parent does not exist fails without touching anything.
    let bad = dir.path().join("missing").join("p.ron");
    let e = preset::save(&a, &bad).unwrap_err().to_string();
    assert!(e.contains("missing"), "{e}");
    // Renaming over a directory fails: the directory (the "previous preset") survives.
    let target_dir = dir.path().join("d.ron");
    std::fs::create_dir(&target_dir).unwrap();
    assert!(preset::save(&a, &target_dir).is_err());
    assert!(target_dir.is_dir());
    assert_eq!(
        preset::load(&path).unwrap(),
        b,
        "the earlier preset is intact"
    );
}
