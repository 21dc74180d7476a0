//! The `cempack` binary end to end: subcommands, bad input (one-line errors naming the place,
//! non-zero exit), broken pipes and interrupted runs.

mod aggregates;
mod bad_input_cli;
mod bad_input_lammps;
mod bad_input_pack;
mod bad_input_preset;
mod bad_input_support;
mod batch;
mod bond_cli;
mod cli_broken_pipe;
mod cli_doc;
mod dn_network;
mod dn_samples;
mod export_3d;
mod fault_generate_kill;
mod fault_preset_save;
mod figures_metadata;
mod figures_smoke;
mod flags_that_do_not_apply;
mod grid_sweep;
mod json_contract;
mod json_support;
mod launcher_cli;
mod network_cli;
mod no_silent_substitution;
mod pack_globs;
mod provenance;
mod readme_keys;
mod reproduction_numbers;
mod sample_sets;
mod sweep_cli;
mod tidy_tables;
