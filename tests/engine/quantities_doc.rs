//! docs/quantities.md is generated from the catalogue (`crates/engine/src/catalogue/entries.rs`); this fails when
//! the committed file is stale.

#[test]
fn quantities_doc_matches_the_catalogue() {
    let path = concat!(env!("CARGO_MANIFEST_DIR"), "/docs/quantities.md");
    let committed = std::fs::read_to_string(path).unwrap_or_default();
    assert!(
        committed == cempack::catalogue::markdown(),
        "docs/quantities.md is stale: regenerate it with \
         `cargo run -- catalogue --markdown > docs/quantities.md`"
    );
}

/// Every value a report serialises has a catalogue entry (its unit, definition, reference).
#[test]
fn every_reported_value_is_in_the_catalogue() {
    use cempack::scenario::{Count, SampleValues};
    let v = SampleValues::default();
    let mut keys: Vec<&str> = v.scalars().iter().map(|(k, _)| *k).collect();
    keys.extend(v.network.scalars(Count::value).iter().map(|(k, _)| *k));
    keys.extend(["elastic_tensor_pa", "kn", "kt"]);
    let missing: Vec<&&str> = keys
        .iter()
        .filter(|k| cempack::catalogue::entry(k).is_none())
        .collect();
    assert!(
        missing.is_empty(),
        "not in crates/engine/src/catalogue/entries.rs: {missing:?}"
    );
}
