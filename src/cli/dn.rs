//! `cempack dn`: the Dvorkin-Nur cemented-sand moduli (Dvorkin & Nur, Geophysics 61(5), 1996;
//! docs/quantities.md), from porosity, coordination and saturation given as numbers, or
//! from the network of a scenario (`--state N` / `--pack FILE` with the scenario flags).

use super::args::{ScenarioArgs, scenario_from};
use crate::error::{Error, Result};
use crate::scenario::dn_set::{DnSet, dn_over_samples};
use crate::scenario::estimates::{DnRecord, dn_given, dn_of_network};
use crate::scenario::{Engine, Samples, Scenario, Spread};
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
    /// The scenario whose network gives φ₀ = 1 − Φ, C = z and S (one sample, or with
    /// --samples all each sample's, averaged), and the
    /// materials (--grain-e, --cement-g, … also with the numbers given).
    #[command(flatten)]
    pub scenario: ScenarioArgs,
    /// Print one JSON object instead of a table.
    #[arg(long)]
    pub json: bool,
}

/// What `cempack dn` computed: one record, or over every sample their means and spreads.
#[derive(serde::Serialize)]
#[serde(untagged)]
enum Dn {
    One(DnRecord),
    Set(DnSet),
}

/// The output of `cempack dn`: the result, and on a network the scenario it was built from.
#[derive(serde::Serialize)]
struct Output<'a> {
    #[serde(flatten)]
    record: &'a Dn,
    #[serde(skip_serializing_if = "Option::is_none")]
    provenance: Option<crate::provenance::Provenance>,
}

/// Compute the record of `cempack dn` (validates every input), with the scenario and the
/// pack digest when it came from a network.
fn compute(args: &DnArgs) -> Result<(Dn, Option<crate::provenance::Provenance>)> {
    let numbers = [args.porosity, args.coordination, args.saturation];
    let a = &args.scenario;
    let from_network = a.state.is_some() || !a.pack.is_empty() || a.preset.is_some();
    if numbers.iter().any(Option::is_some) || !from_network {
        return given(args, numbers);
    }
    // Flags that do not change a network's porosity, coordination or saturation would not
    // take effect: they are refused.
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
    let mut engine = Engine::new();
    // The engine's sample loop: the one sample asked for, or every sample of the source.
    let nets = engine.networks(&s)?;
    let digests = nets
        .samples
        .iter()
        .map(|&k| engine.pack_digest(&s.source, k))
        .collect::<Result<Vec<_>>>()?;
    let result = if s.samples == Samples::All {
        Dn::Set(dn_over_samples(&s, &nets, args.scheme, args.eq15)?)
    } else {
        Dn::One(dn_of_network(
            &s,
            &nets.views[0].stats,
            args.scheme,
            args.eq15,
        )?)
    };
    let prov = super::provenance::of(vec![s], &digests);
    Ok((result, Some(prov)))
}

/// The numbers given: all three, and of the scenario flags only the materials.
fn given(
    args: &DnArgs,
    numbers: [Option<f64>; 3],
) -> Result<(Dn, Option<crate::provenance::Provenance>)> {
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
    Ok((Dn::One(record), None))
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
    match &r {
        Dn::One(r) => print_record(r, &Spread::default()),
        Dn::Set(set) => print_set(set),
    }
    Ok(())
}

/// Over several samples: one line per sample's inputs and result, then the means with
/// their spreads and the estimator, in the words of `solve`'s all-samples rows.
fn print_set(set: &DnSet) {
    println!("{:<20} {}", "samples", set.n_samples);
    for (k, r) in set.samples.iter().zip(&set.per_sample) {
        println!(
            "sample {k:<13} φ₀ {:.6}, C {:.6}, S {:.6}: K {:.4} GPa, G {:.4} GPa, valid {}",
            r.porosity,
            r.coordination,
            r.saturation,
            r.report.bulk_pa * 1e-9,
            r.report.shear_pa * 1e-9,
            if r.valid { "yes" } else { "no" }
        );
    }
    print_record(&set.mean, &set.std);
    println!(
        "(means over {} samples; ± is the {})",
        set.n_samples,
        crate::scenario::aggregation::STD_ESTIMATOR
    );
}

/// The rows of one record; a number with a spread in `std` (by JSON key) gets `± spread`.
fn print_record(r: &DnRecord, std: &Spread) {
    let d = &r.report;
    // `x` in `digits` decimals after scaling by `scale`, with its spread when averaged.
    let num = |key: &str, x: f64, scale: f64, digits: usize| match std.get(key) {
        Some(st) => format!("{:.digits$} ± {:.digits$}", x * scale, st.std * scale),
        None => format!("{:.digits$}", x * scale),
    };
    let rows = [
        ("inputs", r.inputs.clone()),
        ("scheme", format!("{}", d.scheme)),
        ("porosity φ₀", num("porosity", r.porosity, 1.0, 6)),
        (
            "coordination C",
            num("coordination", r.coordination, 1.0, 6),
        ),
        ("saturation S", num("saturation", r.saturation, 1.0, 6)),
        ("saturation read as", d.dn_saturation.clone()),
        (
            "Δ/R (from S₀)",
            d.delta.map_or("—".into(), |x| num("delta", x, 1.0, 6)),
        ),
        ("α = a/R", num("alpha", d.alpha, 1.0, 6)),
        ("Λ_n", num("lambda_n", d.lambda_n, 1.0, 6)),
        ("Λ_τ", num("lambda_tau", d.lambda_tau, 1.0, 6)),
        ("S_n", num("s_n", d.s_n, 1.0, 6)),
        ("S_τ", num("s_tau", d.s_tau, 1.0, 6)),
        ("K (GPa)", num("bulk_pa", d.bulk_pa, 1e-9, 4)),
        ("G (GPa)", num("shear_pa", d.shear_pa, 1e-9, 4)),
        (
            "dry density (kg/m³)",
            num("density_kg_m3", d.density_kg_m3, 1.0, 1),
        ),
        ("Vp (m/s)", num("vp_m_s", d.vp_m_s, 1.0, 1)),
        ("Vs (m/s)", num("vs_m_s", d.vs_m_s, 1.0, 1)),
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
}
