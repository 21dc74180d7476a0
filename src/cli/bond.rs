//! `cempack bond`: stiffness of one bond (paper section 2, Appendix A; docs/bond-model.md).

use crate::bond::{BondModelKind, Shape, c0_rigid};
use crate::error::{Error, Result};
use crate::material::{Cement, Grain, Materials};
use crate::scenario::Scenario;
use clap::Args;

/// Grain and cement flags shared by `bond` and `dn` (SI; defaults: the paper's hydrate case).
#[derive(Debug, Args, Clone)]
pub struct MaterialArgs {
    /// Grain Young modulus E_g, Pa.
    #[arg(long, default_value_t = Grain::GLASS.young_pa, allow_negative_numbers = true)]
    pub grain_e: f64,
    /// Grain Poisson ratio ν_g.
    #[arg(long, default_value_t = Grain::GLASS.poisson, allow_negative_numbers = true)]
    pub grain_nu: f64,
    /// Cement shear modulus G_c, Pa.
    #[arg(long, default_value_t = Cement::HYDRATE.shear_pa, allow_negative_numbers = true)]
    pub cement_g: f64,
    /// Cement Poisson ratio ν_c.
    #[arg(long, default_value_t = Cement::HYDRATE.poisson, allow_negative_numbers = true)]
    pub cement_nu: f64,
    /// Grain density, kg/m³ (velocities only).
    #[arg(long, default_value_t = Grain::GLASS.density_kg_m3, allow_negative_numbers = true)]
    pub grain_density: f64,
    /// Cement density, kg/m³ (velocities only).
    #[arg(long, default_value_t = Cement::HYDRATE.density_kg_m3, allow_negative_numbers = true)]
    pub cement_density: f64,
}

impl MaterialArgs {
    /// The validated materials.
    pub fn materials(&self) -> Result<Materials> {
        let m = Materials {
            grain: Grain {
                young_pa: self.grain_e,
                poisson: self.grain_nu,
                density_kg_m3: self.grain_density,
            },
            cement: Cement {
                shear_pa: self.cement_g,
                poisson: self.cement_nu,
                density_kg_m3: self.cement_density,
            },
        };
        m.validate()?;
        Ok(m)
    }
}

/// Arguments of `cempack bond`.
#[derive(Debug, Args)]
pub struct BondArgs {
    /// Bond radius α = a/R (> 0).
    #[arg(long, allow_negative_numbers = true)]
    pub alpha: f64,
    /// Gap bond: γ = h_m R/a² ≥ 0 (exclusive with --b-over-a).
    #[arg(long, allow_negative_numbers = true)]
    pub gamma: Option<f64>,
    /// Precompressed contact: δ = b/a in [0, 1], the Hertz contact radius b over the bond
    /// radius a (Appendix A's δ; exclusive with --gamma).
    #[arg(long, allow_negative_numbers = true, value_name = "B_OVER_A")]
    pub b_over_a: Option<f64>,
    /// Deprecated spelling of --b-over-a (δ = b/a); everywhere else --delta is the coating
    /// thickness Δ/R. Still accepted, with a warning on stderr.
    #[arg(long, allow_negative_numbers = true, value_name = "B_OVER_A")]
    pub delta: Option<f64>,
    /// Bond model: fit, slab or table.
    #[arg(long, default_value = "fit")]
    pub model: String,
    /// Angular coefficient c0 of eq. (13), k_r = c0 a² k_n [default: 1, as in solve, network
    /// and the paper's moduli]; the rigid-punch value (4−2ν_g)/3 of eq. (12) is printed beside
    /// it as c0_rigid.
    #[arg(long, allow_negative_numbers = true)]
    pub c0: Option<f64>,
    #[command(flatten)]
    pub materials: MaterialArgs,
    /// Print one JSON object instead of a table.
    #[arg(long)]
    pub json: bool,
}

/// The result of `cempack bond`, as printed.
#[derive(Debug, Clone, serde::Serialize)]
pub struct BondReport {
    pub model: &'static str,
    pub alpha: f64,
    pub gamma: Option<f64>,
    /// δ = b/a of a precompressed contact (the value of --b-over-a).
    pub delta: Option<f64>,
    pub c0: f64,
    /// Rigid-punch angular coefficient (4−2ν_g)/3 (eq. 12), for comparison with `c0`.
    pub c0_rigid: f64,
    pub lambda_n: f64,
    pub lambda_t_eff: f64,
    pub beta_n: f64,
    pub beta_t: f64,
    pub kn_over_knr: f64,
    pub kt_over_ktr: f64,
    pub kt_over_kn: f64,
    pub kr_over_kn_a2: f64,
    /// k_n in N/m per metre of grain radius (k_n / R), i.e. Ẽ_g a (k_n/k_n^R) / R.
    pub kn_over_r_pa: f64,
    pub extrapolated: bool,
}

fn finite(name: &str, v: f64) -> Result<f64> {
    if v.is_finite() {
        Ok(v)
    } else {
        Err(Error::param(name, v, "must be a finite number"))
    }
}

/// Compute the report of `cempack bond` (validates every input).
pub fn compute(args: &BondArgs) -> Result<BondReport> {
    let alpha = finite("alpha", args.alpha)?;
    if alpha <= 0.0 {
        return Err(Error::param(
            "alpha",
            alpha,
            "the bond radius a/R must be > 0",
        ));
    }
    let kind = BondModelKind::parse(&args.model)
        .ok_or_else(|| Error::param("model", &args.model, "must be fit, slab or table"))?;
    let b_over_a = match (args.b_over_a, args.delta) {
        (Some(_), Some(_)) => {
            return Err(Error::param(
                "delta",
                "and --b-over-a",
                "--delta is the old spelling of --b-over-a: give one of them",
            ));
        }
        (x, y) => x.or(y),
    };
    let shape = match (args.gamma, b_over_a) {
        (Some(_), Some(_)) => {
            return Err(Error::param(
                "gamma",
                "and --b-over-a",
                "give only one of --gamma and --b-over-a",
            ));
        }
        (None, None) => {
            return Err(Error::param(
                "gamma/b-over-a",
                "none",
                "give --gamma G (gap bond) or --b-over-a D (precompressed contact)",
            ));
        }
        (Some(g), None) => {
            let g = finite("gamma", g)?;
            if g < 0.0 {
                return Err(Error::param(
                    "gamma",
                    g,
                    "the gap number h_m R/a² must be ≥ 0",
                ));
            }
            Shape::Gamma(g)
        }
        (None, Some(d)) => {
            let d = finite("b-over-a", d)?;
            if !(0.0..=1.0).contains(&d) {
                return Err(Error::param(
                    "b-over-a",
                    d,
                    "δ = b/a must lie in [0, 1] (b > a is a rigid punch of radius b: use --alpha b/R --b-over-a 1)",
                ));
            }
            Shape::Delta(d)
        }
    };
    let m = args.materials.materials()?;
    let c0 = finite("c0", args.c0.unwrap_or(Scenario::default().c0))?;
    if c0 < 0.0 {
        return Err(Error::param("c0", c0, "must be ≥ 0"));
    }
    let model = kind.build();
    let (beta_n, beta_t) = (m.beta_n(alpha), m.beta_t(alpha));
    let rn = model.normal_ratio(beta_n, shape);
    let rt = model.tangential_ratio(beta_t, shape);
    Ok(BondReport {
        model: kind.name(),
        alpha,
        gamma: args.gamma,
        delta: b_over_a,
        c0,
        c0_rigid: c0_rigid(m.grain.poisson),
        lambda_n: m.lambda_n(),
        lambda_t_eff: m.lambda_t_eff(),
        beta_n,
        beta_t,
        kn_over_knr: rn.value,
        kt_over_ktr: rt.value,
        kt_over_kn: m.e_star_over_e_tilde() * rt.value / rn.value,
        kr_over_kn_a2: c0,
        kn_over_r_pa: m.grain.e_tilde_pa() * alpha * rn.value,
        extrapolated: rn.extrapolated || rt.extrapolated,
    })
}

/// Run `cempack bond`.
pub fn run(args: BondArgs) -> Result<()> {
    let r = compute(&args)?;
    if args.delta.is_some() {
        eprintln!(
            "warning: `cempack bond --delta` is deprecated: use --b-over-a (δ = b/a); \
             elsewhere --delta is the coating thickness Δ/R"
        );
    }
    if args.json {
        return super::print_json(&r);
    }
    let shape = match (r.gamma, r.delta) {
        (Some(g), _) => format!("gap, γ = h_m R/a² = {g}"),
        (_, Some(d)) => format!("contact, δ = b/a = {d}"),
        _ => String::new(),
    };
    let rows = [
        ("model", r.model.to_string()),
        ("α = a/R", format!("{}", r.alpha)),
        ("geometry", shape),
        ("Λ_n", format!("{:.6}", r.lambda_n)),
        ("Λ_t(1-ν_g/2)", format!("{:.6}", r.lambda_t_eff)),
        ("β_n", format!("{:.5}", r.beta_n)),
        ("β_t", format!("{:.5}", r.beta_t)),
        ("k_n/k_n^R", format!("{:.6}", r.kn_over_knr)),
        ("k_t/k_t^R", format!("{:.6}", r.kt_over_ktr)),
        ("k_t/k_n", format!("{:.6}", r.kt_over_kn)),
        ("k_r/(k_n a²) = c0", format!("{:.6}", r.kr_over_kn_a2)),
        ("c0 rigid (4-2ν_g)/3", format!("{:.6}", r.c0_rigid)),
        ("k_n/R (N/m²)", format!("{:.6e}", r.kn_over_r_pa)),
        (
            "extrapolated",
            if r.extrapolated { "yes" } else { "no" }.to_string(),
        ),
    ];
    for (k, v) in rows {
        println!("{k:<20} {v}");
    }
    Ok(())
}
