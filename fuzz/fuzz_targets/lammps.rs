//! LAMMPS text dump reader: any text imports into a valid pack or gives an error naming
//! the file (and the line where there is one).
#![no_main]
use cempack_engine::pack::lammps::{ImportOptions, import};
use libfuzzer_sys::fuzz_target;

fuzz_target!(|data: &[u8]| {
    let Ok(text) = std::str::from_utf8(data) else {
        return;
    };
    match import(text, "fuzz.dump", &ImportOptions::default()) {
        Ok(p) => cempack_engine::pack::validate(&p).expect("imported packs are valid"),
        Err(e) => assert!(e.to_string().starts_with("fuzz.dump"), "{e}"),
    }
});
