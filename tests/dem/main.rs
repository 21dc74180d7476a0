//! The DEM generator: contact law, energy balance, assembly protocols and the shipped states.

mod dem_assembly;
mod dem_contact;
mod dem_energy;
mod dem_l_wet_stage_stall;
mod dem_lanes;
mod dem_protocol_knobs;
mod dem_states;
