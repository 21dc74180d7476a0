//! Lesson reader: any text either parses into a lesson whose every step builds a valid
//! scenario, or gives one error line that names the file (`origin:line:col` or `origin`).
#![no_main]
use cempack::scenario::Scenario;
use cempack::tui::lessons::parse;
use libfuzzer_sys::fuzz_target;

fuzz_target!(|data: &[u8]| {
    let Ok(text) = std::str::from_utf8(data) else {
        return;
    };
    match parse(text, "fuzz.ron") {
        Ok(l) => {
            assert!(!l.steps.is_empty(), "a parsed lesson has steps");
            let base = Scenario::default();
            for k in 0..l.steps.len() {
                l.scenario_at(&base, k)
                    .validate()
                    .expect("every step of a parsed lesson is a valid scenario");
            }
            // What parses prints and parses back to the same lesson.
            let again = ron::ser::to_string(&l).expect("a parsed lesson prints");
            let m = parse(&again, "again.ron").expect("a printed lesson parses");
            assert_eq!(m, l, "the round trip changed the lesson");
        }
        Err(e) => {
            let m = e.to_string();
            assert!(m.starts_with("fuzz.ron"), "error without a place: {m}");
            assert!(!m.contains('\n'), "error on more than one line: {m}");
        }
    }
});
