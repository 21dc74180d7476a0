//! Library-level tests of the engine: bonds, estimates, packs, networks, presets, scenarios,
//! sweeps, and the layering rules of the source tree.

mod architecture;
mod bond_paper;
mod bond_slab;
mod bond_table;
mod bond_table_shipped;
#[path = "../common/busy.rs"]
mod busy;
mod cli_json;
mod dn_saturation;
mod estimates_bounds;
mod estimates_dn;
mod grain_modulus_scales_moduli;
mod history_words;
mod mechanics_forces;
mod network_geometry;
mod network_pack;
mod pack_assets;
mod pack_format;
mod pack_lammps;
mod pack_neighbors;
mod preset_format;
mod quantities_doc;
mod saturation_union;
mod scenario_engine;
mod slab_network;
mod stiff_cement_reference;
mod sweep_rows;
mod sweep_sensitivity;
mod validation_table;
