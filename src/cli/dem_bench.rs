//! `cempack dem-bench`: the cost of one DEM step on a given dense pack, in µs per
//! particle-step, with LAMMPS's contact parameters (the side-by-side benchmark
//! `scripts/bench-dem-vs-lammps.py` runs this and LAMMPS on the same pack).
//!
//! The pack's grains start at rest with no tangential history, in a fixed cell (no strain),
//! friction μ, normal damping equivalent to LAMMPS's Tsuji damping for restitution `e`
//! ([`crate::dem::zeta_of_tsuji`]) and tangential damping of the same coefficient (x_γt = 1),
//! time step `dt` in seconds converted with τ of the pack's grains.

use crate::dem::contact::ContactLaw;
use crate::dem::sim::Sim;
use crate::error::{Error, Result};
use clap::Args;
use std::path::PathBuf;
use std::time::Instant;

/// Arguments of `cempack dem-bench`.
#[derive(Debug, Args)]
pub struct DemBenchArgs {
    /// Pack to run (native or LAMMPS text dump).
    #[arg(long)]
    pub pack: PathBuf,
    /// Steps to time (after `warmup` untimed steps).
    #[arg(long, default_value_t = 2000)]
    pub steps: u64,
    /// Untimed steps first.
    #[arg(long, default_value_t = 100)]
    pub warmup: u64,
    /// Time step, s (LAMMPS input: 1e-8).
    #[arg(long, default_value_t = 1e-8)]
    pub dt_s: f64,
    /// Friction coefficient μ.
    #[arg(long, default_value_t = 0.3)]
    pub friction: f64,
    /// Restitution coefficient of LAMMPS's Tsuji damping to match.
    #[arg(long, default_value_t = 0.05)]
    pub restitution: f64,
    /// Tangential damping as a multiple of the normal one (LAMMPS x_γt).
    #[arg(long, default_value_t = 1.0)]
    pub tangential_damping: f64,
    /// Verlet skin, R (LAMMPS input: 0.1 d = 0.2 R).
    #[arg(long, default_value_t = 0.2)]
    pub skin: f64,
    /// JSON output.
    #[arg(long)]
    pub json: bool,
}

/// Run `cempack dem-bench`.
pub fn run(a: DemBenchArgs) -> Result<()> {
    for (name, v) in [("dt-s", a.dt_s), ("skin", a.skin)] {
        if !(v.is_finite() && v > 0.0) {
            return Err(Error::param(name, v, "must be > 0"));
        }
    }
    if !(a.restitution > 0.0 && a.restitution < 1.0) {
        return Err(Error::param(
            "restitution",
            a.restitution,
            "must be in (0, 1)",
        ));
    }
    if a.steps == 0 {
        return Err(Error::param("steps", a.steps, "must be ≥ 1"));
    }
    let pack = crate::pack::load(&a.pack)?;
    let tau = crate::dem::tau_s(pack.meta.grain, pack.meta.radius_m);
    let law = ContactLaw {
        friction: a.friction,
        kt_over_kn: pack.meta.grain.rigid_kt_over_kn(),
        damping: crate::dem::zeta_of_tsuji(a.restitution),
        tangential_damping: a.tangential_damping,
    };
    let dt = a.dt_s / tau;
    // Grains in spatial order (as the generator's gas; LAMMPS sorts its atoms too).
    let pos: Vec<[f64; 3]> = crate::dem::neighbor::spatial_order(&pack.positions, pack.cell)
        .into_iter()
        .map(|i| pack.positions[i])
        .collect();
    let mut sim = Sim::new(pack.cell, pos, law, dt, a.skin);
    for _ in 0..a.warmup {
        sim.step();
    }
    let rebuilds0 = sim.rebuilds;
    let t0 = Instant::now();
    for _ in 0..a.steps {
        sim.step();
    }
    let wall = t0.elapsed().as_secs_f64();
    let us = wall * 1e6 / (a.steps as f64 * sim.n() as f64);
    let out = serde_json::json!({
        "engine": "cempack",
        "n": sim.n(),
        "steps": a.steps,
        "threads": rayon::current_num_threads(),
        "wall_s": wall,
        "us_per_particle_step": us,
        "dt_tau": dt,
        "zeta": law.damping,
        "pairs": sim.pairs.len(),
        "contacts": sim.obs.contacts,
        "rebuilds": sim.rebuilds - rebuilds0,
        "pressure_pa": pack.meta.scales().modulus_pa(sim.obs.pressure),
    });
    if a.json {
        super::print_json(&out)
    } else {
        println!(
            "cempack DEM: {} grains, {} steps, {} threads: {:.3} s, {:.4} µs/particle-step \
             ({} pairs in list, {} contacts, {} rebuilds, P {:.4e} Pa)",
            sim.n(),
            a.steps,
            rayon::current_num_threads(),
            wall,
            us,
            sim.pairs.len(),
            sim.obs.contacts,
            sim.rebuilds - rebuilds0,
            pack.meta.scales().modulus_pa(sim.obs.pressure)
        );
        Ok(())
    }
}
