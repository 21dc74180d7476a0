//! Native pack reader (.cpk). The input is decoded as it is (the checksum rejects almost
//! every mutation), and a second time with the trailing CRC-32 recomputed, so that the
//! fuzzer reaches the header, metadata and physics checks behind the checksum.
#![no_main]
use cempack_engine::pack::format;
use libfuzzer_sys::fuzz_target;

fn check(bytes: &[u8]) {
    match format::decode_from(bytes, "fuzz.cpk") {
        Ok(p) => {
            // A pack that decodes is valid and re-encodes to the same bytes.
            cempack_engine::pack::validate(&p).expect("decoded packs are valid");
            let again = format::encode(&p).expect("a valid pack encodes");
            assert_eq!(format::decode(&again).expect("re-decodes"), p);
        }
        Err(e) => assert!(e.to_string().starts_with("fuzz.cpk: ")),
    }
}

fuzz_target!(|data: &[u8]| {
    check(data);
    if data.len() >= 4 {
        let mut fixed = data.to_vec();
        let body = fixed.len() - 4;
        let crc = crc32fast::hash(&fixed[..body]);
        fixed[body..].copy_from_slice(&crc.to_le_bytes());
        check(&fixed);
    }
});
