//! `cempack dn`: the Dvorkin-Nur cemented-sand moduli (Dvorkin & Nur, Geophysics 61(5), 1996;
//! docs/quantities.md), from porosity, coordination and saturation given as numbers, or
//! from the network of a scenario (`--state N` / `--pack FILE` with the scenario flags).

use super::args::{ScenarioArgs, scenario_from};
use crate::error::{Error, Result};
use crate::scenario::estimates::{DnRecord, dn_given, dn_of_network};
use crate::scenario::{Engine, Scenario};
use clap::Args;

/// Arguments of `cempack dn`.
#[derive(Debug, Args)]
pub struct DnArgs {
    /// Porosity φ₀ before cementation, in (0, 1) (with --coordination and --saturation;
    /// without them the network of --state/--pack/--preset gives all three).
    #[arg(long, allow_negative_numbers = true)]
    pub porosity: Option<f64>,
    /// Coordination number C (> 0).
    #[arg(long, allow_negative_numbers = true)]
    pub coordination: Option<f64>,
    /// Cement saturation S (cement volume / pore volume), in [0, 1].
    #[arg(long, allow_negative_numbers = true)]
    pub saturation: Option<f64>,
    /// 1: cement at contacts; 2: cement coating the grains. Default: on a network, the
    /// morphology's (bridging 1, coating 2); with the numbers given, 2.
    #[arg(long)]
    pub scheme: Option<u32>,
    /// Scheme 2 as the paper applies it (Appendix B, end): read the saturation as S₀ of
    /// eq. (B.6), invert it for the layer Δ and take α = a₀ of eq. (15).
    #[arg(long)]
    pub eq15: bool,
    /// The scenario whose network gives φ₀ = 1 − Φ, C = z and S (one sample), and the
    /// materials (--grain-e, --cement-g, … also with the numbers given).
    #[command(flatten)]
    pub scenario: ScenarioArgs,
    /// Print one JSON object instead of a table.
    #[arg(long)]
    pub json: bool,
}

/// The output of `cempack dn`: the record, and on a network the scenario it was built from.
#[derive(serde::Serialize)]
struct Output<'a> {
    #[serde(flatten)]
    record: &'a DnRecord,
    #[serde(skip_serializing_if = "Option::is_none")]
    provenance: Option<crate::provenance::Provenance>,
}

/// Compute the record of `cempack dn` (validates every input), with the scenario and the
/// pack digest when it came from a network.
fn compute(args: &DnArgs) -> Result<(DnRecord, Option<crate::provenance::Provenance>)> {
    let numbers = [args.porosity, args.coordination, args.saturation];
    let a = &args.scenario;
    let from_network = a.state.is_some() || !a.pack.is_empty() || a.preset.is_some();
    if numbers.iter().any(Option::is_some) || !from_network {
        return given(args, numbers);
    }
    // Flags that do not change a network's porosity, coordination or saturation would not
    // take effect: they are refused.
    if a.samples.is_some() {
        return Err(Error::param(
            "samples",
            "all",
            "dn reads one network: choose one with --sample K",
        ));
    }
    if let Some(m) = a.model {
        return Err(Error::param(
            "model",
            crate::bond::BondModelKind::from(m).name(),
            "does not change the network's porosity, coordination or saturation",
        ));
    }
    if let Some(c0) = a.value(crate::catalogue::Param::C0) {
        return Err(Error::param(
            "c0",
            c0,
            "does not change the network's porosity, coordination or saturation",
        ));
    }
    let base = match &a.preset {
        Some(p) => crate::preset::load(p)?.scenario,
        None => Scenario::default(),
    };
    let s = scenario_from(a, base)?;
    let sample = s.first_sample();
    let mut engine = Engine::new();
    let view = engine.network(&s, sample)?;
    let digest = engine.pack_digest(&s.source, sample)?;
    let record = dn_of_network(&s, &view.stats, args.scheme, args.eq15)?;
    let prov = super::provenance::of(vec![s], &[digest]);
    Ok((record, Some(prov)))
}

/// The numbers given: all three, and of the scenario flags only the materials.
fn given(
    args: &DnArgs,
    numbers: [Option<f64>; 3],
) -> Result<(DnRecord, Option<crate::provenance::Provenance>)> {
    let names = ["porosity", "coordination", "saturation"];
    let [Some(phi), Some(c), Some(sat)] = numbers else {
        let missing: Vec<String> = names
            .iter()
            .zip(numbers)
            .filter(|(_, v)| v.is_none())
            .map(|(n, _)| format!("--{n}"))
            .collect();
        return Err(Error::param(
            "dn",
            missing.join(" "),
            "missing: give --porosity, --coordination and --saturation, or a network \
             (--state N or --pack FILE)",
        ));
    };
    let a = &args.scenario;
    let network_flags = [
        ("state", a.state.is_some()),
        ("pack", !a.pack.is_empty()),
        ("preset", a.preset.is_some()),
        ("sample", a.sample.is_some()),
        ("samples", a.samples.is_some()),
        ("bridging", a.bridging),
        ("coating", a.coating),
        ("model", a.model.is_some()),
    ];
    // The materials are the one part of a scenario the numbers need.
    let other_param = a
        .params
        .values
        .iter()
        .find(|(p, _)| p.def().preset.first() != Some(&"materials"))
        .map(|(p, _)| p.id());
    if let Some(flag) = network_flags
        .iter()
        .find(|(_, on)| *on)
        .map(|(n, _)| *n)
        .or(other_param)
    {
        return Err(Error::param(
            "dn",
            format!("--{flag}"),
            "describes a network, while --porosity, --coordination and --saturation are \
             given: choose one",
        ));
    }
    let s = scenario_from(a, Scenario::default())?;
    let record = dn_given(
        &s.materials,
        args.scheme.unwrap_or(2),
        (phi, c, sat),
        args.eq15,
    )?;
    Ok((record, None))
}

/// Run `cempack dn`.
pub fn run(args: DnArgs) -> Result<()> {
    let (r, provenance) = compute(&args)?;
    if args.json {
        return super::print_json(&Output {
            record: &r,
            provenance,
        });
    }
    let d = &r.report;
    let rows = [
        ("inputs", r.inputs.clone()),
        ("scheme", format!("{}", d.scheme)),
        ("porosity φ₀", format!("{:.6}", r.porosity)),
        ("coordination C", format!("{:.6}", r.coordination)),
        ("saturation S", format!("{:.6}", r.saturation)),
        ("saturation read as", d.dn_saturation.clone()),
        (
            "Δ/R (from S₀)",
            d.delta.map_or("—".into(), |d| format!("{d:.6}")),
        ),
        ("α = a/R", format!("{:.6}", d.alpha)),
        ("Λ_n", format!("{:.6}", d.lambda_n)),
        ("Λ_τ", format!("{:.6}", d.lambda_tau)),
        ("S_n", format!("{:.6}", d.s_n)),
        ("S_τ", format!("{:.6}", d.s_tau)),
        ("K (GPa)", format!("{:.4}", d.bulk_pa * 1e-9)),
        ("G (GPa)", format!("{:.4}", d.shear_pa * 1e-9)),
        ("dry density (kg/m³)", format!("{:.1}", d.density_kg_m3)),
        ("Vp (m/s)", format!("{:.1}", d.vp_m_s)),
        ("Vs (m/s)", format!("{:.1}", d.vs_m_s)),
        (
            "valid",
            match &r.invalid_reason {
                None => "yes".into(),
                Some(why) => format!("no: {why}"),
            },
        ),
    ];
    for (k, v) in rows {
        println!("{k:<20} {v}");
    }
    Ok(())
}
