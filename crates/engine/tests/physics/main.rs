//! The engine's physics checked by its own tests: fast (well under a second each), exact
//! where the paper gives a formula, so that mutation testing of the physics modules
//! (`scripts/mutants.sh`, docs/mutation.md) measures them with this binary alone.

#![allow(clippy::needless_range_loop)] // tensor indices read better as C[i][j]

mod bond_elliptic;
mod bond_fit;
mod bond_slab;
mod bond_stiffness;
mod catalogue;
mod estimates;
mod estimates_dn;
mod material;
mod network_builder;
mod network_graph;
mod network_saturation;
mod network_union;
mod tensor;
