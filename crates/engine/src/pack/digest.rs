//! The SHA-256 of a pack's bytes as the engine read them: what a result's provenance lists
//! for every pack it used.

use serde::{Deserialize, Serialize};
use sha2::{Digest, Sha256};

/// The SHA-256 of one pack as the engine read it: a pack file, a state file of
/// `$CEMPACK_ASSETS`, or a copy embedded in the binary (the same bytes as the shipped file
/// under `assets/`, so `sha256sum assets/states/s1_0.cpk` gives the same digest).
#[derive(Clone, Debug, PartialEq, Eq, Serialize, Deserialize)]
pub struct PackDigest {
    /// Sample index (0-based) of the source this pack is.
    pub sample: usize,
    /// The file read, or `embedded assets/…` for a copy embedded in the binary.
    pub file: String,
    /// SHA-256 of the file's bytes, lowercase hexadecimal.
    pub sha256: String,
}

impl PackDigest {
    /// The digest of `bytes` read from `file` as sample `sample`.
    pub fn of(sample: usize, file: impl Into<String>, bytes: &[u8]) -> PackDigest {
        PackDigest {
            sample,
            file: file.into(),
            sha256: sha256_hex(bytes),
        }
    }
}

/// SHA-256 of `bytes`, lowercase hexadecimal (64 characters).
pub fn sha256_hex(bytes: &[u8]) -> String {
    use std::fmt::Write;
    Sha256::digest(bytes)
        .iter()
        .fold(String::with_capacity(64), |mut s, b| {
            let _ = write!(s, "{b:02x}");
            s
        })
}
