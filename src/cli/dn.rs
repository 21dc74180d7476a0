//! `cempack dn`: the Dvorkin-Nur cemented-sand moduli (Dvorkin & Nur, Geophysics 61(5), 1996; docs/quantities.md).

use super::bond::MaterialArgs;
use crate::error::Result;
use crate::estimates::dvorkin_nur::{DnReport, report};
use clap::Args;

/// Arguments of `cempack dn`.
#[derive(Debug, Args)]
pub struct DnArgs {
    /// Porosity φ₀ before cementation, in (0, 1).
    #[arg(long, allow_negative_numbers = true)]
    pub porosity: f64,
    /// Coordination number C (> 0).
    #[arg(long, allow_negative_numbers = true)]
    pub coordination: f64,
    /// Cement saturation S (cement volume / pore volume), in [0, 1].
    #[arg(long, allow_negative_numbers = true)]
    pub saturation: f64,
    /// 1: cement at contacts; 2: cement coating the grains.
    #[arg(long, default_value_t = 2)]
    pub scheme: u32,
    /// Scheme 2 as the paper applies it (Appendix B, end): read the saturation as S₀ of
    /// eq. (B.6), invert it for the layer Δ and take α = a₀ of eq. (15).
    #[arg(long)]
    pub eq15: bool,
    #[command(flatten)]
    pub materials: MaterialArgs,
    /// Print one JSON object instead of a table.
    #[arg(long)]
    pub json: bool,
}

/// Compute the report of `cempack dn` (validates every input).
pub fn compute(args: &DnArgs) -> Result<DnReport> {
    report(
        &args.materials.unchecked(),
        args.scheme,
        args.porosity,
        args.coordination,
        args.saturation,
        args.eq15,
    )
}

/// Run `cempack dn`.
pub fn run(args: DnArgs) -> Result<()> {
    let r = compute(&args)?;
    if args.json {
        return super::print_json(&r);
    }
    let rows = [
        ("scheme", format!("{}", r.scheme)),
        ("saturation read as", r.dn_saturation.clone()),
        (
            "Δ/R (from S₀)",
            r.delta.map_or("—".into(), |d| format!("{d:.6}")),
        ),
        ("α = a/R", format!("{:.6}", r.alpha)),
        ("Λ_n", format!("{:.6}", r.lambda_n)),
        ("Λ_τ", format!("{:.6}", r.lambda_tau)),
        ("S_n", format!("{:.6}", r.s_n)),
        ("S_τ", format!("{:.6}", r.s_tau)),
        ("K (GPa)", format!("{:.4}", r.bulk_pa * 1e-9)),
        ("G (GPa)", format!("{:.4}", r.shear_pa * 1e-9)),
        ("dry density (kg/m³)", format!("{:.1}", r.density_kg_m3)),
        ("Vp (m/s)", format!("{:.1}", r.vp_m_s)),
        ("Vs (m/s)", format!("{:.1}", r.vs_m_s)),
    ];
    for (k, v) in rows {
        println!("{k:<20} {v}");
    }
    Ok(())
}
