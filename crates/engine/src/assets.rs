//! Shipped packs: the paper's initial states in `assets/states/` and the default pack, all
//! embedded in the binary (so an installed `cempack` works from any directory).
//!
//! State files are `assets/states/s{state}_{sample}.cpk` (state 1–8 of Tables 1–2, sample
//! 0–4), written by the DEM generator. The states come from one place only: the copies
//! embedded at build time, or, when `$CEMPACK_ASSETS` is set, the files of
//! `$CEMPACK_ASSETS/states/` and nothing else. A sample that folder lacks is an error naming
//! the file, never a fallback to a shipped sample, so that a sample set of one's own is never
//! mixed with the shipped one; the working directory is not searched. Benchmark packs are
//! searched along [`asset_dirs`].

use crate::error::{Error, Result};
use crate::pack::PackDigest;
use crate::pack::{self, Pack};
use std::path::PathBuf;
use std::sync::OnceLock;

/// The default pack, `assets/default.cpk`, embedded at build time (see `assets/README.md`).
pub static DEFAULT_PACK_BYTES: &[u8] = include_bytes!("../../../assets/default.cpk");

/// Number of paper states (Tables 1 and 2).
pub const N_STATES: u8 = 8;
/// Samples per state in the paper.
pub const N_SAMPLES: usize = 5;

/// `(state, sample, bytes)` of `assets/states/s{state}_{sample}.cpk`.
macro_rules! embedded_states {
    ($($s:literal: $($k:literal),+;)+) => {
        &[$($(($s, $k, include_bytes!(concat!("../../../assets/states/s", $s, "_", $k, ".cpk")))),+),+]
    };
}

/// The shipped state samples, embedded at build time (`assets/states/`).
static EMBEDDED_STATES: &[(u8, usize, &[u8])] = embedded_states! {
    1: 0, 1, 2, 3, 4;
    2: 0, 1, 2, 3, 4;
    3: 0, 1, 2, 3, 4;
    4: 0, 1, 2, 3, 4;
    5: 0, 1, 2, 3, 4;
    6: 0, 1, 2, 3, 4;
    7: 0, 1, 2, 3, 4;
    8: 0, 1, 2, 3, 4;
};

/// Where a state sample is read from.
#[derive(Debug, Clone, PartialEq)]
pub enum StateSource {
    /// A file in `$CEMPACK_ASSETS/states/`.
    File(PathBuf),
    /// The copy embedded in the binary.
    Embedded(&'static [u8]),
}

/// The embedded default pack (decoded once, then cloned).
///
/// # Panics
/// Never for a correct build: the embedded bytes are validated by a test.
pub fn default_pack() -> Pack {
    static PACK: OnceLock<Pack> = OnceLock::new();
    PACK.get_or_init(|| {
        pack::format::decode_from(DEFAULT_PACK_BYTES, "embedded assets/default.cpk")
            .expect("the embedded default pack is valid (tested by tests/engine/pack_assets.rs)")
    })
    .clone()
}

/// The SHA-256 of the embedded default pack (computed once).
pub fn default_pack_digest() -> PackDigest {
    static D: OnceLock<PackDigest> = OnceLock::new();
    D.get_or_init(|| PackDigest::of(0, "embedded assets/default.cpk", DEFAULT_PACK_BYTES))
        .clone()
}

/// The folder set by `$CEMPACK_ASSETS` (unset or empty: none).
pub fn user_assets() -> Option<PathBuf> {
    std::env::var_os("CEMPACK_ASSETS")
        .filter(|d| !d.is_empty())
        .map(PathBuf::from)
}

/// Candidate directories of the benchmark packs (`bench/`), in search order:
/// `$CEMPACK_ASSETS`, then the source tree's `assets/`.
pub fn asset_dirs() -> Vec<PathBuf> {
    let mut v: Vec<PathBuf> = user_assets().into_iter().collect();
    v.push(PathBuf::from(concat!(
        env!("CARGO_MANIFEST_DIR"),
        "/../../assets"
    )));
    v
}

/// File name of a state sample, relative to an asset directory.
pub fn state_file(state: u8, sample: usize) -> PathBuf {
    PathBuf::from("states").join(format!("s{state}_{sample}.cpk"))
}

/// The state's range, the catalogue's (the one validator).
fn check_state(state: u8) -> Result<()> {
    crate::catalogue::Param::State.check(f64::from(state))
}

/// The file of `state`/`sample` in `$CEMPACK_ASSETS/states/` (whether or not it exists), or
/// `None` when the variable is unset (the embedded states are used).
pub fn state_path(state: u8, sample: usize) -> Option<PathBuf> {
    user_assets().map(|d| d.join(state_file(state, sample)))
}

/// Where `state`/`sample` is read from: with `$CEMPACK_ASSETS` set, its file there (an
/// error naming the file when it is missing); else the embedded copy (`None` when that
/// sample is not shipped).
pub fn state_source(state: u8, sample: usize) -> Result<Option<StateSource>> {
    match state_path(state, sample) {
        Some(p) if p.is_file() => Ok(Some(StateSource::File(p))),
        Some(p) => Err(Error::io(
            p.display(),
            format!(
                "no such file: state {state} sample {sample} is read from CEMPACK_ASSETS \
                 (the shipped samples are not used while it is set)"
            ),
        )),
        None => Ok(embedded_state(state, sample).map(StateSource::Embedded)),
    }
}

/// The bytes of `state`/`sample` embedded in the binary, if it was shipped.
pub fn embedded_state(state: u8, sample: usize) -> Option<&'static [u8]> {
    EMBEDDED_STATES
        .iter()
        .find(|(s, k, _)| *s == state && *k == sample)
        .map(|(_, _, b)| *b)
}

/// Load sample `sample` (0-based) of paper state `state` (1–8): from `$CEMPACK_ASSETS/states/`
/// when that is set, else the shipped copy.
pub fn state_pack(state: u8, sample: usize) -> Result<Pack> {
    state_pack_read(state, sample).map(|(p, _)| p)
}

/// [`state_pack`] with the SHA-256 of the bytes it decoded (a file of `$CEMPACK_ASSETS` or
/// the embedded copy).
pub fn state_pack_read(state: u8, sample: usize) -> Result<(Pack, PackDigest)> {
    check_state(state)?;
    match state_source(state, sample)? {
        Some(StateSource::File(p)) => {
            let place = p.display().to_string();
            let bytes = std::fs::read(&p).map_err(|e| Error::io(&place, e))?;
            let pk = pack::decode(&bytes, &place)?;
            pack::plausibility(&pk).map_err(|why| Error::format(&place, why))?;
            Ok((pk, PackDigest::of(sample, place, &bytes)))
        }
        Some(StateSource::Embedded(b)) => {
            let name = format!("embedded assets/{}", state_file(state, sample).display());
            let pk = pack::format::decode_from(b, &name)?;
            Ok((pk, PackDigest::of(sample, name, b)))
        }
        None => Err(Error::NotYet(format!(
            "state {state} sample {sample} is not shipped (available samples: {:?}); make it \
             with `cempack generate --emit-jobs --states {state} --samples {}` (docs/batch.md) \
             and set CEMPACK_ASSETS to the directory that holds states/",
            available_samples(state),
            sample + 1
        ))),
    }
}

/// Sample indices of `state`, in increasing order: the files `s{state}_{k}.cpk` of
/// `$CEMPACK_ASSETS/states/` when that is set, else the shipped samples (empty for an
/// invalid state).
pub fn available_samples(state: u8) -> Vec<usize> {
    if check_state(state).is_err() {
        return Vec::new();
    }
    let Some(dir) = user_assets() else {
        return EMBEDDED_STATES
            .iter()
            .filter(|(s, _, _)| *s == state)
            .map(|(_, k, _)| *k)
            .collect();
    };
    let prefix = format!("s{state}_");
    let mut v: Vec<usize> = std::fs::read_dir(dir.join("states"))
        .into_iter()
        .flatten()
        .filter_map(|e| {
            let e = e.ok()?;
            let name = e.file_name().into_string().ok()?;
            let text = name.strip_prefix(&prefix)?.strip_suffix(".cpk")?;
            // Only canonical indices (`s1_3`, not `s1_03`): each sample has one file name.
            let k: usize = text
                .parse()
                .ok()
                .filter(|k: &usize| k.to_string() == text)?;
            e.path().is_file().then_some(k)
        })
        .collect();
    v.sort_unstable();
    v
}
