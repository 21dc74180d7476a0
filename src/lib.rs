//! # cempack
//!
//! The cempack application: the command line ([`cli`]), the terminal application ([`tui`])
//! and the paper's figures ([`figures`]), thin clients of the engine crate
//! [`cempack_engine`], whose modules are re-exported here under their own names
//! (`cempack::scenario` is `cempack_engine::scenario`). The three share one provenance of
//! this program's outputs ([`origin`]).

pub use cempack_engine::{
    Error, Result, assets, atomic, bond, catalogue, dem, error, estimates, material, mechanics,
    network, pack, preset, provenance, scenario, solver, states, sweep, units,
};

pub mod alloc;
pub mod cli;
pub mod figures;
pub mod origin;
pub mod tui;
