//! `cempack dn`: the Dvorkin-Nur cemented-sand moduli (Dvorkin & Nur, Geophysics 61(5), 1996; docs/quantities.md).

use super::bond::MaterialArgs;
use crate::error::{Error, Result};
use crate::estimates::dvorkin_nur::{
    DnScheme, dn_coating_delta, dvorkin_nur, dvorkin_nur_at_alpha,
};
use crate::estimates::{dry_density, velocities_m_s};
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

/// The result of `cempack dn`, as printed.
#[derive(Debug, Clone, serde::Serialize)]
pub struct DnReport {
    pub scheme: u32,
    /// How the saturation was read: "S" (scheme's own α from S) or "S0" (`--eq15`).
    pub dn_saturation: String,
    /// Coating layer Δ/R from S = S₀ (`--eq15` only).
    pub delta: Option<f64>,
    pub alpha: f64,
    pub bulk_pa: f64,
    pub shear_pa: f64,
    pub lambda_n: f64,
    pub lambda_tau: f64,
    pub s_n: f64,
    pub s_tau: f64,
    pub density_kg_m3: f64,
    pub vp_m_s: f64,
    pub vs_m_s: f64,
}

/// Compute the report of `cempack dn` (validates every input).
pub fn compute(args: &DnArgs) -> Result<DnReport> {
    let scheme = DnScheme::from_number(args.scheme)?;
    let m = args.materials.materials()?;
    let (r, delta) = if args.eq15 {
        if scheme != DnScheme::Coating {
            return Err(Error::param(
                "eq15",
                args.scheme,
                "needs --scheme 2 (coating)",
            ));
        }
        let d = dn_coating_delta(1.0 - args.porosity, args.saturation)?;
        let a0 = crate::bond::coating_radius_contact(d);
        let r = dvorkin_nur_at_alpha(&m, args.porosity, args.coordination, a0)?;
        (r, Some(d))
    } else {
        let r = dvorkin_nur(
            &m,
            scheme,
            args.porosity,
            args.coordination,
            args.saturation,
        )?;
        (r, None)
    };
    let rho = dry_density(
        args.porosity,
        args.saturation,
        m.grain.density_kg_m3,
        m.cement.density_kg_m3,
    );
    let (vp, vs) = velocities_m_s(r.bulk_pa, r.shear_pa, rho);
    Ok(DnReport {
        scheme: args.scheme,
        dn_saturation: if args.eq15 { "S0" } else { "S" }.into(),
        delta,
        alpha: r.alpha,
        bulk_pa: r.bulk_pa,
        shear_pa: r.shear_pa,
        lambda_n: r.lambda_n,
        lambda_tau: r.lambda_tau,
        s_n: r.s_n,
        s_tau: r.s_tau,
        density_kg_m3: rho,
        vp_m_s: vp,
        vs_m_s: vs,
    })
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
