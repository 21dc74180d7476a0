//! Shipped packs: the paper's initial states in `assets/states/` and the default pack
//! embedded in the binary (so an installed `cempack` works from any directory).
//!
//! State files are `assets/states/s{state}_{sample}.cpk` (state 1–8 of Tables 1–2, sample
//! 0–4), written by the DEM generator. The asset directory is searched in this order:
//! `$CEMPACK_ASSETS`, `./assets`, then the source tree's `assets/` (`CARGO_MANIFEST_DIR`).

use crate::error::{Error, Result};
use crate::pack::{self, Pack};
use std::path::PathBuf;
use std::sync::OnceLock;

/// The default pack, `assets/default.cpk`, embedded at build time (see `assets/README.md`).
pub static DEFAULT_PACK_BYTES: &[u8] = include_bytes!("../assets/default.cpk");

/// Number of paper states (Tables 1 and 2).
pub const N_STATES: u8 = 8;
/// Samples per state in the paper.
pub const N_SAMPLES: usize = 5;

/// The embedded default pack (decoded once, then cloned).
///
/// # Panics
/// Never for a correct build: the embedded bytes are validated by a test.
pub fn default_pack() -> Pack {
    static PACK: OnceLock<Pack> = OnceLock::new();
    PACK.get_or_init(|| {
        pack::format::decode_from(DEFAULT_PACK_BYTES, "embedded assets/default.cpk")
            .expect("the embedded default pack is valid (tested by tests/pack_assets.rs)")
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
    v.push(PathBuf::from(env!("CARGO_MANIFEST_DIR")).join("assets"));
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

/// The first existing path of `state`/`sample` along [`asset_dirs`].
pub fn state_path(state: u8, sample: usize) -> Option<PathBuf> {
    asset_dirs()
        .into_iter()
        .map(|d| d.join(state_file(state, sample)))
        .find(|p| p.is_file())
}

/// Load shipped sample `sample` (0-based) of paper state `state` (1–8).
pub fn state_pack(state: u8, sample: usize) -> Result<Pack> {
    check_state(state)?;
    match state_path(state, sample) {
        Some(p) => pack::load(&p),
        None => {
            let avail = available_samples(state);
            let dirs: Vec<String> = asset_dirs()
                .iter()
                .map(|d| d.display().to_string())
                .collect();
            Err(Error::NotYet(if avail.is_empty() {
                format!(
                    "initial state {state} is not shipped yet (no {} under {}); use --pack FILE",
                    state_file(state, sample).display(),
                    dirs.join(", ")
                )
            } else {
                format!(
                    "state {state} sample {sample} is not shipped; available samples: {avail:?}"
                )
            }))
        }
    }
}

/// Sample indices of `state` that exist along [`asset_dirs`] (empty for an invalid state).
pub fn available_samples(state: u8) -> Vec<usize> {
    if check_state(state).is_err() {
        return Vec::new();
    }
    (0..20)
        .filter(|&s| state_path(state, s).is_some())
        .collect()
}
