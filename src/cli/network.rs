//! `cempack network`: cement a pack and describe the bond network (paper section 3.2).

use super::args::{ComputeArgs, ScenarioArgs, scenario_of};
use crate::error::{Error, Result};
use crate::network::{CurvePoint, NetworkStats};
use crate::scenario::{Count, Engine, NetworkSummary, NetworkView, PackSource, Samples, Scenario};
use clap::Args;
use serde::Serialize;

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
    // c0 sets k_r = c0 a² k_n, which the statistics do not contain: it would not take
    // effect without a 3D export (whose bonds carry k_r).
    if let Some(c0) = a.scenario.value(crate::catalogue::Param::C0)
        && a.export.files.is_empty()
    {
        return Err(Error::param(
            "c0",
            c0,
            "does not change the network's statistics (k_r = c0 a² k_n enters the solve and \
             --export-3d only)",
        ));
    }
    if s.samples == Samples::All {
        return run_all(&a, &s);
    }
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

/// `--samples all`: the means over the samples with their sample standard deviations.
fn run_all(a: &NetworkArgs, s: &Scenario) -> Result<()> {
    let one_sample = |what: &str| {
        Error::param(
            "samples",
            "all",
            &format!("{what} shows one sample's network: choose it with --sample"),
        )
    };
    if a.z_curve {
        return Err(one_sample("--z-curve"));
    }
    if !a.export.files.is_empty() {
        return Err(one_sample("--export-3d"));
    }
    let mut engine = Engine::new();
    let t0 = std::time::Instant::now();
    let mut sum = engine.networks(s)?;
    // The wall time of the whole command, not a mean over samples: no spread.
    sum.mean.time_ms = t0.elapsed().as_secs_f64() * 1e3;
    sum.std.0.retain(|(key, _)| *key != "time_ms");
    if a.json {
        let digests = sum
            .samples
            .iter()
            .map(|&k| engine.pack_digest(&s.source, k))
            .collect::<Result<Vec<_>>>()?;
        let prov = super::provenance::of(vec![s.clone()], &digests);
        return print_json_all(&sum, &prov);
    }
    print_text_all(s, &sum);
    Ok(())
}

/// The JSON of `--samples all`: the mean statistics under their keys, `<key>_std` beside
/// each, the samples averaged and the provenance.
#[derive(Serialize)]
struct MeanJson<'a> {
    #[serde(flatten)]
    mean: &'a NetworkStats<Count>,
    #[serde(flatten)]
    std: &'a crate::scenario::Spread,
    n_samples: usize,
    samples: &'a [usize],
    provenance: &'a crate::provenance::Provenance,
}

fn print_json_all(sum: &NetworkSummary, prov: &crate::provenance::Provenance) -> Result<()> {
    let v = MeanJson {
        mean: &sum.mean,
        std: &sum.std,
        n_samples: sum.samples.len(),
        samples: &sum.samples,
        provenance: prov,
    };
    let text = serde_json::to_string_pretty(&v)
        .map_err(|e| Error::Numerical(format!("cannot print JSON: {e}")))?;
    println!("{text}");
    Ok(())
}

fn print_text_all(s: &Scenario, sum: &NetworkSummary) {
    let m = &sum.mean;
    // A mean shown as `mean ± std`, both multiplied by `scale` (100 for a percentage).
    let pm = |key: &str, x: f64, scale: f64, digits: usize| match sum.std.get(key) {
        Some(st) => format!("{:.digits$} ± {:.digits$}", scale * x, scale * st.std),
        None => format!("{:.digits$}", scale * x),
    };
    let samples: Vec<String> = sum.samples.iter().map(usize::to_string).collect();
    let source = match &s.source {
        PackSource::State(k) => format!("state {k}"),
        other => origin(other, sum.samples[0]),
    };
    println!(
        "pack: {source}: means over {} samples ({}), ± one sample standard deviation",
        sum.samples.len(),
        samples.join(", ")
    );
    println!(
        "N = {}, Φ = {}, z_c = {}, x0 = {} %",
        pm("n_grains", m.n_grains.value(), 1.0, 0),
        pm("phi", m.phi, 1.0, 4),
        pm("z_c", m.z_c, 1.0, 3),
        pm("x0", m.x0, 100.0, 2)
    );
    println!(
        "morphology: {:?}, model {}, c0 = {}",
        s.morphology,
        s.model.name(),
        s.c0
    );
    println!(
        "bonds: {} kept ({} contact, {} gap)",
        pm("n_bonds", m.n_bonds.value(), 1.0, 1),
        pm("n_contact_bonds", m.n_contact_bonds.value(), 1.0, 1),
        pm("n_gap_bonds", m.n_gap_bonds.value(), 1.0, 1)
    );
    println!(
        "z = {}, z* = {}, x1 = {} %",
        pm("z", m.z, 1.0, 3),
        pm("z_star", m.z_star, 1.0, 3),
        pm("x1", m.x1, 100.0, 2)
    );
    println!(
        "⟨k_n⟩ = {} Ẽ_g R, ⟨k_t⟩/⟨k_n⟩ = {}",
        pm("kn_mean_egr", m.kn_mean_egr, 1.0, 5),
        pm("kt_over_kn", m.kt_over_kn, 1.0, 3)
    );
    println!(
        "saturation: exact {}, Appendix B {}",
        pm("saturation", m.saturation, 1.0, 5),
        pm("saturation_appendix_b", m.saturation_appendix_b, 1.0, 5)
    );
    println!("time: {:.2} ms (every sample)", m.time_ms);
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
        PackSource::Files(v) => v
            .get(sample)
            .map_or_else(|| format!("sample {sample}"), |p| p.display().to_string()),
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
