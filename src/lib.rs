//! # cempack
//!
//! How cement bonds stiffen a granular material: a reproduction and extension of
//! Theocharis, Roux & Langlois, *Elasticity of model weakly cemented granular materials:
//! a numerical study*, IJSS 193–194 (2020).
//!
//! The engine (every module except [`cli`] and [`tui`]) never imports ratatui, crossterm or
//! clap; the command line and the terminal application are thin clients of
//! [`scenario`]. Units: see [`units`].

pub mod assets;
pub mod bond;
pub mod catalogue;
pub mod dem;
pub mod error;
pub mod estimates;
pub mod figures;
pub mod material;
pub mod network;
pub mod pack;
pub mod preset;
pub mod scenario;
pub mod solver;
pub mod states;
pub mod sweep;
pub mod units;

pub mod cli;
pub mod tui;

pub use error::{Error, Result};
