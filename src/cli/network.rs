//! `cempack network`: cement a pack and describe the bond network (paper section 3.2).

use super::args::{ComputeArgs, ScenarioArgs, scenario_of};
use crate::error::{Error, Result};
use crate::network::{CurvePoint, NetworkStats};
use crate::scenario::{Engine, NetworkView, PackSource, Scenario};
use clap::Args;

/// Cement a pack (bridging or coating) and print the bond network's statistics: the
/// scenario flags of `solve` ([`ScenarioArgs`]), and what to print.
#[derive(Debug, Args)]
pub struct NetworkArgs {
    #[command(flatten)]
    pub scenario: ScenarioArgs,
    /// Also print z(h0), x₁(h0) and z*(h0) for h0 from 0 to 0.1 d (paper Fig. 5).
    #[arg(long)]
    pub z_curve: bool,
    /// Print the statistics as JSON.
    #[arg(long)]
    pub json: bool,
    #[command(flatten)]
    pub export: super::forces::Export3dArgs,
}

/// h0/d of the `--z-curve` points: 0 to 0.1 in steps of 0.005.
fn z_curve_h0() -> Vec<f64> {
    (0..=20).map(|k| 0.005 * k as f64).collect()
}

/// Run `cempack network`.
pub fn run(a: NetworkArgs) -> Result<()> {
    let s = scenario_of(&a.scenario, &ComputeArgs::default())?;
    a.export.check()?;
    // One sample: the chosen one, else the first (a preset may ask for all of them).
    let sample = s.first_sample();
    let mut engine = Engine::new();
    let t0 = std::time::Instant::now();
    let mut view = engine.network(&s, sample)?;
    view.stats.time_ms = t0.elapsed().as_secs_f64() * 1e3;
    super::forces::export_network(&a.export, &view, &s)?;
    let curve = if a.z_curve {
        Some(engine.z_x1_curve(&s.source, sample, &z_curve_h0())?)
    } else {
        None
    };
    if a.json {
        let digest = engine.pack_digest(&s.source, sample)?;
        let prov = super::provenance::of(vec![s.clone()], &[digest]);
        return print_json(&view.stats, curve.as_deref(), &prov);
    }
    print_text(&s, sample, &view);
    if let Some(c) = curve {
        print_curve(&c);
    }
    Ok(())
}

/// The statistics as pretty JSON, with the z curve under `z_curve` when asked for and the
/// provenance under `provenance`.
fn print_json(
    stats: &NetworkStats,
    curve: Option<&[CurvePoint]>,
    prov: &crate::provenance::Provenance,
) -> Result<()> {
    let json_err = |e: serde_json::Error| Error::Numerical(format!("cannot print JSON: {e}"));
    let mut v = serde_json::to_value(stats).map_err(json_err)?;
    if let Some(c) = curve {
        v["z_curve"] = serde_json::to_value(c).map_err(json_err)?;
    }
    v["provenance"] = serde_json::to_value(prov).map_err(json_err)?;
    println!(
        "{}",
        serde_json::to_string_pretty(&v).expect("a JSON value prints")
    );
    Ok(())
}

/// Where the pack comes from, in words.
fn origin(source: &PackSource, sample: usize) -> String {
    match source {
        PackSource::File(path) => path.display().to_string(),
        PackSource::State(s) => format!("state {s} sample {sample}"),
        PackSource::Embedded => "embedded default pack".into(),
    }
}

fn print_text(s: &Scenario, sample: usize, view: &NetworkView) {
    let stats = &view.stats;
    println!(
        "pack: {}: N = {}, Φ = {:.4}, z_c = {:.3}, x0 = {:.2} %",
        origin(&s.source, sample),
        stats.n_grains,
        stats.phi,
        stats.z_c,
        100.0 * stats.x0
    );
    if !view.pack.contacts.iter().any(|c| c.f_t != [0.0; 3]) {
        println!("      contact forces: normal only (tangential forces unknown, taken as 0)");
    }
    println!(
        "morphology: {:?}, model {}, c0 = {}",
        s.morphology,
        s.model.name(),
        s.c0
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
        "time: {:.2} ms (pack, neighbour search and cementation)",
        stats.time_ms
    );
}

fn print_curve(c: &[CurvePoint]) {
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
