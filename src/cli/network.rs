//! `cempack network`: cement a pack and describe the bond network (paper section 3.2).

use crate::bond::BondModelKind;
use crate::error::{Error, Result};
use crate::material::{Cement, Grain, Materials};
use crate::network::{Morphology, NetworkBuilder};
use crate::pack::{NeighborList, neighbors::DEFAULT_CAP};
use crate::{assets, pack};
use clap::{ArgGroup, Args};
use std::path::PathBuf;

/// Cement a pack (bridging or coating) and print the bond network's statistics.
///
/// Units: h0 in grain diameters d, Δ in grain radii R, α = a/R; stiffnesses are printed in
/// Ẽ_g R (Ẽ_g = E_g/(1−ν_g²)). Without --pack or --state the embedded default pack is used.
#[derive(Debug, Args)]
#[command(group(ArgGroup::new("source").args(["state", "pack"])))]
#[command(group(ArgGroup::new("morph").args(["bridging", "coating"]).required(true)))]
pub struct NetworkArgs {
    /// Paper initial state 1–8 (Tables 1, 2), shipped in assets/states/.
    #[arg(long)]
    pub state: Option<u8>,
    /// Sample of the state, 0-based.
    #[arg(long, default_value_t = 0, requires = "state")]
    pub sample: usize,
    /// A pack file: native .cpk or LAMMPS text dump.
    #[arg(long)]
    pub pack: Option<PathBuf>,
    /// Bridging cementation: cylinders of radius a = αR on every pair with gap < h0.
    #[arg(long, requires_all = ["alpha", "h0"])]
    pub bridging: bool,
    /// Bond radius α = a/R, dimensionless (paper: 0.06–0.6).
    #[arg(long)]
    pub alpha: Option<f64>,
    /// Bonding range h0, in units of the grain diameter d (paper: 0–0.1).
    #[arg(long)]
    pub h0: Option<f64>,
    /// Grain coating: a cement layer of thickness Δ on every grain.
    #[arg(long, requires = "delta")]
    pub coating: bool,
    /// Coating thickness Δ, in units of the grain radius R (paper: 0.001–0.055).
    #[arg(long)]
    pub delta: Option<f64>,
    /// Bond stiffness model.
    #[arg(long, value_enum, default_value = "fit")]
    pub model: ModelArg,
    /// Grain Young modulus E_g, Pa.
    #[arg(long, default_value_t = Grain::GLASS.young_pa)]
    pub grain_e: f64,
    /// Grain Poisson ratio ν_g.
    #[arg(long, default_value_t = Grain::GLASS.poisson)]
    pub grain_nu: f64,
    /// Cement shear modulus G_c, Pa (hydrate: 3.55e9).
    #[arg(long, default_value_t = Cement::HYDRATE.shear_pa)]
    pub cement_g: f64,
    /// Cement Poisson ratio ν_c.
    #[arg(long, default_value_t = Cement::HYDRATE.poisson)]
    pub cement_nu: f64,
    /// Angular stiffness coefficient c0 of eq. (13), dimensionless.
    #[arg(long, default_value_t = 1.0)]
    pub c0: f64,
    /// Also print z(h0), x₁(h0) and z*(h0) for h0 from 0 to 0.1 d (paper Fig. 5).
    #[arg(long)]
    pub z_curve: bool,
    /// Print the statistics as JSON.
    #[arg(long)]
    pub json: bool,
}

/// `--model` values.
#[derive(Clone, Copy, Debug, clap::ValueEnum)]
pub enum ModelArg {
    Fit,
    Slab,
    Table,
}

/// Run `cempack network`.
pub fn run(a: NetworkArgs) -> Result<()> {
    let morphology = if a.bridging {
        Morphology::Bridging {
            alpha: a.alpha.expect("clap requires --alpha"),
            h0_d: a.h0.expect("clap requires --h0"),
        }
    } else {
        Morphology::Coating {
            delta: a.delta.expect("clap requires --delta"),
        }
    };
    let materials = Materials {
        grain: Grain {
            young_pa: a.grain_e,
            poisson: a.grain_nu,
            ..Grain::GLASS
        },
        cement: Cement {
            shear_pa: a.cement_g,
            poisson: a.cement_nu,
            ..Cement::HYDRATE
        },
    };
    let kind = match a.model {
        ModelArg::Fit => BondModelKind::Fit,
        ModelArg::Slab => BondModelKind::Slab,
        ModelArg::Table => BondModelKind::Table,
    };
    crate::scenario::Scenario {
        source: match (&a.pack, a.state) {
            (Some(path), _) => crate::scenario::PackSource::File(path.clone()),
            (None, Some(s)) => crate::scenario::PackSource::State(s),
            (None, None) => crate::scenario::PackSource::Embedded,
        },
        morphology,
        materials,
        model: kind,
        c0: a.c0,
        ..crate::scenario::Scenario::default()
    }
    .validate()?;
    let (p, origin) = match (&a.pack, a.state) {
        (Some(path), _) => (pack::load(path)?, path.display().to_string()),
        (None, Some(s)) => (
            assets::state_pack(s, a.sample)?,
            format!("state {s} sample {}", a.sample),
        ),
        (None, None) => (assets::default_pack(), "embedded default pack".into()),
    };
    let model = kind.build();
    let t0 = std::time::Instant::now();
    let nl = NeighborList::build(&p, DEFAULT_CAP)?;
    let mut builder = NetworkBuilder::new(&p, &nl)?;
    let (_net, mut stats) = builder.build(morphology, &materials, model.as_ref(), a.c0)?;
    stats.time_ms = t0.elapsed().as_secs_f64() * 1e3;
    let hs: Vec<f64> = (0..=20).map(|k| 0.005 * k as f64).collect();
    let curve = a.z_curve.then(|| builder.z_x1_curve(&hs));
    if a.json {
        let mut v = serde_json::to_value(&stats)
            .map_err(|e| Error::Numerical(format!("cannot print JSON: {e}")))?;
        if let Some(c) = &curve {
            v["z_curve"] = serde_json::to_value(c)
                .map_err(|e| Error::Numerical(format!("cannot print JSON: {e}")))?;
        }
        println!(
            "{}",
            serde_json::to_string_pretty(&v).expect("a JSON value prints")
        );
        return Ok(());
    }
    let tangential_known = p.contacts.iter().any(|c| c.f_t != [0.0; 3]);
    println!(
        "pack: {origin}: N = {}, Φ = {:.4}, z_c = {:.3}, x0 = {:.2} %",
        stats.n_grains,
        stats.phi,
        stats.z_c,
        100.0 * stats.x0
    );
    if !tangential_known {
        println!("      contact forces: normal only (tangential forces unknown, taken as 0)");
    }
    println!(
        "morphology: {morphology:?}, model {}, c0 = {}",
        kind.name(),
        a.c0
    );
    println!(
        "bonds: {} kept ({} contact, {} gap; {} with b > a), {} before pruning; {} extrapolated",
        stats.n_bonds,
        stats.n_contact_bonds,
        stats.n_gap_bonds,
        stats.n_b_exceeds_a,
        (stats.z_unpruned * stats.n_grains as f64 / 2.0).round(),
        stats.n_extrapolated
    );
    println!(
        "kept {} grains: x1 = {:.2} %, z = {:.3}, z* = {:.3}",
        stats.n_kept,
        100.0 * stats.x1,
        stats.z,
        stats.z_star
    );
    println!(
        "⟨k_n⟩ = {:.4e} Ẽ_g R (std {:.2e}), ⟨k_t⟩ = {:.4e} Ẽ_g R (std {:.2e}), ⟨k_t⟩/⟨k_n⟩ = {:.3}",
        stats.kn.mean, stats.kn.std, stats.kt.mean, stats.kt.std, stats.kt_over_kn
    );
    println!("⟨k_n r²⟩/(4R²⟨k_n⟩) = {:.4}", stats.kn_r2_ratio);
    let direct = stats
        .saturation_appendix_b_direct
        .map_or(String::new(), |s| {
            format!(", (B.1)+(B.2) with actual gaps {s:.5}")
        });
    println!(
        "saturation: exact {:.5}, Appendix B {:.5}{direct}",
        stats.saturation, stats.saturation_appendix_b
    );
    println!(
        "time: {:.2} ms (neighbour search + cementation)",
        stats.time_ms
    );
    if let Some(c) = curve {
        println!("h0/d     z(h0)    z       x1 %    z*   (Fig. 5; for coating read h0 as 2Δ)");
        for q in c {
            println!(
                "{:<8.3} {:<8.3} {:<7.3} {:<7.2} {:.3}",
                q.h0_d,
                q.z_unpruned,
                q.z,
                100.0 * q.x1,
                q.z_star
            );
        }
    }
    Ok(())
}
