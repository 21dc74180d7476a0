//! Preset reader: any text either parses into a preset that validates, or gives one error
//! line that names the place (`origin:line:col` or `origin`).
#![no_main]
use libfuzzer_sys::fuzz_target;

fuzz_target!(|data: &[u8]| {
    let Ok(text) = std::str::from_utf8(data) else {
        return;
    };
    match cempack_engine::preset::parse(text, "fuzz.ron") {
        Ok(p) => {
            // What parses must validate and survive a round trip through the writer.
            p.scenario.validate().expect("parsed presets are valid");
            let again = cempack_engine::preset::to_text(&p).expect("a valid preset prints");
            let q = cempack_engine::preset::parse(&again, "again.ron").expect("printed presets parse");
            assert_eq!(q.version, p.version);
            assert_eq!(q.scenario, p.scenario, "the round trip changed the scenario");
            assert_eq!(q.description, p.description);
        }
        Err(e) => {
            let m = e.to_string();
            assert!(m.starts_with("fuzz.ron"), "error without a place: {m}");
        }
    }
});
