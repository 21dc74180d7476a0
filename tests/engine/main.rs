//! Library-level tests of the engine: bonds, estimates, packs, networks, presets, scenarios,
//! sweeps, and the layering rules of the source tree.

mod architecture;
mod bond_paper;
mod bond_report;
mod bond_slab;
mod bond_table;
mod estimates_bounds;
mod estimates_dn;
mod network_geometry;
mod network_pack;
mod network_timing;
mod pack_assets;
mod pack_format;
mod pack_lammps;
mod pack_neighbors;
mod preset_format;
mod regression_grain_modulus_scales_moduli;
mod scenario_engine;
mod sweep_rows;
mod sweep_sensitivity;
