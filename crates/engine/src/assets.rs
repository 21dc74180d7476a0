//! Shipped packs: the paper's initial states in `assets/states/` and the default pack, all
//! embedded in the binary (so an installed `cempack` works from any directory).
//!
//! State files are `assets/states/s{state}_{sample}.cpk` (state 1–8 of Tables 1–2, sample
//! 0–4), written by the DEM generator. A state sample is read from the first of
//! `$CEMPACK_ASSETS/states/` and `./assets/states/` that has its file, else from the copy
//! embedded at build time. Other assets (benchmark packs) are searched along [`asset_dirs`].

use crate::error::{Error, Result};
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
    /// A file in `$CEMPACK_ASSETS/states/` or `./assets/states/`.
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

/// Candidate asset directories, in search order.
pub fn asset_dirs() -> Vec<PathBuf> {
    let mut v = Vec::new();
    if let Some(d) = std::env::var_os("CEMPACK_ASSETS") {
        v.push(PathBuf::from(d));
    }
    v.push(PathBuf::from("assets"));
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

fn check_state(state: u8) -> Result<()> {
    if (1..=N_STATES).contains(&state) {
        Ok(())
    } else {
        Err(Error::param(
            "state",
            state,
            "the paper's states are 1 to 8 (Tables 1, 2)",
        ))
    }
}

/// Directories whose `states/` override the embedded state samples, in search order.
fn state_dirs() -> Vec<PathBuf> {
    let mut v = Vec::new();
    if let Some(d) = std::env::var_os("CEMPACK_ASSETS") {
        v.push(PathBuf::from(d));
    }
    v.push(PathBuf::from("assets"));
    v
}

/// The first existing file of `state`/`sample` in `state_dirs`.
pub fn state_path(state: u8, sample: usize) -> Option<PathBuf> {
    state_dirs()
        .into_iter()
        .map(|d| d.join(state_file(state, sample)))
        .find(|p| p.is_file())
}

/// Where `state`/`sample` is read from: a file of [`state_path`], else the embedded copy.
pub fn state_source(state: u8, sample: usize) -> Option<StateSource> {
    state_path(state, sample)
        .map(StateSource::File)
        .or_else(|| embedded_state(state, sample).map(StateSource::Embedded))
}

/// The bytes of `state`/`sample` embedded in the binary, if it was shipped.
pub fn embedded_state(state: u8, sample: usize) -> Option<&'static [u8]> {
    EMBEDDED_STATES
        .iter()
        .find(|(s, k, _)| *s == state && *k == sample)
        .map(|(_, _, b)| *b)
}

/// Load shipped sample `sample` (0-based) of paper state `state` (1–8).
pub fn state_pack(state: u8, sample: usize) -> Result<Pack> {
    check_state(state)?;
    match state_source(state, sample) {
        Some(StateSource::File(p)) => pack::load(&p),
        Some(StateSource::Embedded(b)) => {
            let name = format!("embedded assets/{}", state_file(state, sample).display());
            pack::format::decode_from(b, &name)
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

/// Sample indices of `state` that are embedded or found in `state_dirs` (empty for an
/// invalid state).
pub fn available_samples(state: u8) -> Vec<usize> {
    if check_state(state).is_err() {
        return Vec::new();
    }
    (0..20)
        .filter(|&s| state_source(state, s).is_some())
        .collect()
}
