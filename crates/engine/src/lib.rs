//! # cempack-engine
//!
//! How cement bonds stiffen a granular material: the engine of cempack, a reproduction and
//! extension of Theocharis, Roux & Langlois, *Elasticity of model weakly cemented granular
//! materials: a numerical study*, IJSS 193–194 (2020).
//!
//! One API: a [`scenario::Scenario`] in, a typed [`scenario::Report`] out, through
//! [`scenario::Engine`]. This crate has no user interface and never prints; the command
//! line, the terminal application and the Python package are its clients. Units: see
//! [`units`].

pub mod assets;
pub mod atomic;
pub mod bond;
pub mod catalogue;
pub mod dem;
pub mod error;
pub mod estimates;
pub mod material;
pub mod mechanics;
pub mod network;
pub mod pack;
pub mod preset;
pub mod provenance;
pub mod scenario;
pub mod solver;
pub mod states;
pub mod sweep;
pub mod units;

pub use error::{Error, Result};
