//! `cempack solve`: elastic moduli of a cemented pack (paper section 3.4).

use crate::bond::BondModelKind;
use crate::error::{Error, Result};
use crate::network::Morphology;
use crate::scenario::{Engine, Fidelity, PackSource, Report, Samples, Scenario};
use crate::solver::Preconditioner;
use clap::Args;
use std::path::PathBuf;

/// Compute the elastic tensor, K and G of a cemented pack, with the Voigt, Reuss and
/// Dvorkin-Nur estimates and the uncemented reference.
///
/// Inputs as `cempack network` (h0 in d, Δ in R, α = a/R). Values not given on the command
/// line come from `--preset FILE`, else from the default scenario (hydrate bridging,
/// α = 0.2, h0 = 0.01 d, fit bonds, c0 = 1, embedded pack). Moduli are printed in Pa.
#[derive(Debug, Args)]
pub struct SolveArgs {
    #[command(flatten)]
    pub scenario: ScenarioArgs,
    /// PCG preconditioner: auto (default: deflated-sgs when the bonds have angular
    /// stiffness, else sgs), block-jacobi, two-level, sgs or deflated-sgs.
    #[arg(long, value_name = "NAME")]
    pub precond: Option<String>,
    /// Estimates only (network statistics, Voigt, Reuss, Dvorkin-Nur): no solve.
    #[arg(long)]
    pub instant: bool,
    /// Print the report as JSON.
    #[arg(long)]
    pub json: bool,
    /// Also write the stiffness matrix, right-hand sides and rigid-body modes (Matrix
    /// Market) with meta.json into this directory, then solve as usual.
    #[arg(long, value_name = "DIR")]
    pub export_matrix: Option<PathBuf>,
}

/// The scenario flags shared by `solve` and `sweep`: a preset (optional), then flags that
/// override its fields.
#[derive(Debug, Default, Args)]
pub struct ScenarioArgs {
    /// Start from this preset (RON); flags override its fields.
    #[arg(long, value_name = "FILE")]
    pub preset: Option<PathBuf>,
    #[arg(long, conflicts_with = "pack", help = crate::catalogue::help("state"))]
    pub state: Option<u8>,
    /// Sample of the state, 0-based.
    #[arg(long)]
    pub sample: Option<usize>,
    /// `--samples all`: every shipped sample of the state (means and standard deviations).
    #[arg(long, value_name = "all")]
    pub samples: Option<String>,
    /// A pack file: native .cpk or LAMMPS text dump.
    #[arg(long)]
    pub pack: Option<PathBuf>,
    /// Bridging cementation with bond radius α = a/R and range h0 (in d).
    #[arg(long, conflicts_with = "coating")]
    pub bridging: bool,
    #[arg(long, help = crate::catalogue::help("alpha"))]
    pub alpha: Option<f64>,
    #[arg(long, help = crate::catalogue::help("h0"))]
    pub h0: Option<f64>,
    /// Grain coating of thickness Δ.
    #[arg(long)]
    pub coating: bool,
    #[arg(long, help = crate::catalogue::help("delta"))]
    pub delta: Option<f64>,
    /// Bond stiffness model: fit, slab or table.
    #[arg(long)]
    pub model: Option<String>,
    #[arg(long, help = crate::catalogue::help("grain-e"))]
    pub grain_e: Option<f64>,
    #[arg(long, help = crate::catalogue::help("grain-nu"))]
    pub grain_nu: Option<f64>,
    #[arg(long, help = crate::catalogue::help("cement-g"))]
    pub cement_g: Option<f64>,
    #[arg(long, help = crate::catalogue::help("cement-nu"))]
    pub cement_nu: Option<f64>,
    #[arg(long, help = crate::catalogue::help("c0"))]
    pub c0: Option<f64>,
    #[arg(long, help = crate::catalogue::help("tol"))]
    pub tol: Option<f64>,
    /// Also compute the stiff-cement reference of Fig. 14 (the same bond model with
    /// G_c = G_g, ν_c = 0.125): keys bulk_stiff_cement_pa, shear_stiff_cement_pa.
    #[arg(long)]
    pub rigid: bool,
    /// Also compute the rigid-punch reference (eqs. 7, 11): keys bulk_rigid_punch_pa,
    /// shear_rigid_punch_pa (and their deprecated aliases bulk_rigid_pa, shear_rigid_pa).
    #[arg(long)]
    pub rigid_punch: bool,
    /// Also compute the union saturation (overlapping bridges counted once): keys
    /// saturation_union, saturation_union_error.
    #[arg(long)]
    pub saturation_union: bool,
    /// Also compute the c0 sensitivity K1/K0c, G1/G0c.
    #[arg(long)]
    pub c0_sensitivity: bool,
    /// Skip the uncemented reference.
    #[arg(long)]
    pub no_uncemented: bool,
}

/// The scenario described by the arguments (preset, then flags).
pub fn scenario_of(a: &ScenarioArgs) -> Result<Scenario> {
    let mut s = match &a.preset {
        Some(p) => crate::preset::load(p)?.scenario,
        None => Scenario::default(),
    };
    if let Some(st) = a.state {
        s.source = PackSource::State(st);
    }
    if let Some(p) = &a.pack {
        s.source = PackSource::File(p.clone());
    }
    if let Some(k) = a.sample {
        s.samples = Samples::One(k);
    }
    match a.samples.as_deref() {
        None => {}
        Some("all") => s.samples = Samples::All,
        Some(x) => return Err(Error::param("samples", x, "the only value is `all`")),
    }
    if a.coating || a.delta.is_some() {
        let delta = match (a.delta, s.morphology) {
            (Some(d), _) => d,
            (None, Morphology::Coating { delta }) => delta,
            _ => return Err(Error::param("coating", "", "needs --delta")),
        };
        s.morphology = Morphology::Coating { delta };
    } else if a.bridging || a.alpha.is_some() || a.h0.is_some() {
        let (a0, h0) = match (s.morphology, crate::scenario::DEFAULT_BRIDGING) {
            (Morphology::Bridging { alpha, h0_d }, _)
            | (_, Morphology::Bridging { alpha, h0_d }) => (alpha, h0_d),
            _ => unreachable!("the default morphology is bridging"),
        };
        s.morphology = Morphology::Bridging {
            alpha: a.alpha.unwrap_or(a0),
            h0_d: a.h0.unwrap_or(h0),
        };
    }
    if let Some(m) = &a.model {
        s.model = BondModelKind::parse(m)
            .ok_or_else(|| Error::param("model", m, "one of fit, slab, table"))?;
    }
    if let Some(v) = a.grain_e {
        s.materials.grain.young_pa = v;
    }
    if let Some(v) = a.grain_nu {
        s.materials.grain.poisson = v;
    }
    if let Some(v) = a.cement_g {
        s.materials.cement.shear_pa = v;
    }
    if let Some(v) = a.cement_nu {
        s.materials.cement.poisson = v;
    }
    if let Some(v) = a.c0 {
        s.c0 = v;
    }
    if let Some(v) = a.tol {
        s.tol = v;
    }
    s.references.rigid |= a.rigid;
    s.references.rigid_punch |= a.rigid_punch;
    s.references.saturation_union |= a.saturation_union;
    s.references.c0_sensitivity |= a.c0_sensitivity;
    if a.no_uncemented {
        s.references.uncemented = false;
    }
    s.validate()?;
    Ok(s)
}

/// Run `cempack solve`.
pub fn run(a: SolveArgs) -> Result<()> {
    let s = scenario_of(&a.scenario)?;
    if let Some(dir) = &a.export_matrix {
        let info = super::export::export_matrix(&s, dir)?;
        eprintln!(
            "matrix: {} dofs, {} entries (lower triangle) written to {}",
            info.n_dofs,
            info.nnz_lower,
            dir.display()
        );
    }
    let level = if a.instant {
        Fidelity::Instant
    } else {
        Fidelity::of(&s)
    };
    let mut engine = Engine::new();
    if let Some(p) = &a.precond {
        engine.set_preconditioner(parse_precond(p)?);
    }
    let r = engine.evaluate(&s, level, None)?;
    if a.json {
        let t = serde_json::to_string_pretty(&r)
            .map_err(|e| Error::Numerical(format!("cannot print JSON: {e}")))?;
        println!("{t}");
    } else {
        print_report(&s, &r);
    }
    Ok(())
}

/// `--precond` value: one of the names of [`Preconditioner::name`].
pub fn parse_precond(p: &str) -> Result<Preconditioner> {
    Preconditioner::from_name(p).ok_or_else(|| {
        let names: Vec<&str> = Preconditioner::ALL.iter().map(|q| q.name()).collect();
        Error::param("precond", p, &format!("one of {}", names.join(", ")))
    })
}

fn gpa(x: Option<f64>) -> String {
    x.map_or("—".into(), |v| format!("{:.4} GPa", v * 1e-9))
}

fn ratio(x: Option<f64>) -> String {
    x.map_or("—".into(), |v| format!("{v:.3}"))
}

fn print_report(s: &Scenario, r: &Report) {
    let v = &r.values;
    println!(
        "scenario: {:?} {:?}, model {}, c0 = {}; {} sample(s) {:?}, fidelity {}",
        s.source,
        s.morphology,
        s.model.name(),
        s.c0,
        r.n_samples,
        r.samples,
        r.fidelity
    );
    println!(
        "network: z = {:.3}, z* = {:.3}, x1 = {:.2} %, saturation {:.4}",
        v.network.z,
        v.network.z_star,
        100.0 * v.network.x1,
        v.network.saturation
    );
    let std = |k: &str| {
        r.std
            .get(k)
            .map_or(String::new(), |x| format!(" ± {:.4}", x.std * 1e-9))
    };
    println!(
        "K = {}{}   G = {}{}",
        gpa(v.bulk_pa),
        std("bulk_pa"),
        gpa(v.shear_pa),
        std("shear_pa")
    );
    println!(
        "ν* = {}, G/K = {}, anisotropy = {}",
        ratio(v.poisson),
        ratio(v.g_over_k),
        ratio(v.anisotropy)
    );
    println!(
        "Voigt K^V = {}, G^V = {}  (K/K^V = {}, G/G^V = {});  Reuss K^R = {} (K^R/K = {})",
        gpa(v.bulk_voigt_pa),
        gpa(v.shear_voigt_pa),
        ratio(v.k_over_kv),
        ratio(v.g_over_gv),
        gpa(v.bulk_reuss_pa),
        ratio(v.kr_over_k)
    );
    println!(
        "Dvorkin-Nur (z) K = {}, G = {};  (z_c) K = {}, G = {}",
        gpa(v.bulk_dn_pa),
        gpa(v.shear_dn_pa),
        gpa(v.bulk_dn_zc_pa),
        gpa(v.shear_dn_zc_pa)
    );
    println!(
        "uncemented K0 = {}, G0 = {}  (K/K0 = {}, G/G0 = {})",
        gpa(v.bulk_uncemented_pa),
        gpa(v.shear_uncemented_pa),
        ratio(v.k_over_k0),
        ratio(v.g_over_g0)
    );
    if v.bulk_stiff_cement_pa.is_some() {
        println!(
            "stiff cement (G_c = G_g): K = {}, G = {}",
            gpa(v.bulk_stiff_cement_pa),
            gpa(v.shear_stiff_cement_pa)
        );
    }
    if v.bulk_rigid_punch_pa.is_some() {
        println!(
            "rigid punch (eqs. 7, 11): K = {}, G = {}",
            gpa(v.bulk_rigid_punch_pa),
            gpa(v.shear_rigid_punch_pa)
        );
    }
    if let Some(su) = v.saturation_union {
        println!(
            "saturation, overlaps counted once: {su:.4} ± {:.1e}",
            v.saturation_union_error.unwrap_or(0.0)
        );
    }
    if v.k1_over_k0c.is_some() {
        println!(
            "c0 sensitivity: K1/K0c = {}, G1/G0c = {}",
            ratio(v.k1_over_k0c),
            ratio(v.g1_over_g0c)
        );
    }
    println!(
        "Vp = {} m/s, Vs = {} m/s",
        v.vp_m_s.map_or("—".into(), |x| format!("{x:.0}")),
        v.vs_m_s.map_or("—".into(), |x| format!("{x:.0}"))
    );
    if let Some(sr) = &r.solver {
        println!(
            "solver: {} — {} iterations, relative residual {:.1e}, {:.0} ms, {} grains, {} bonds",
            sr.method, sr.iterations, sr.rel_residual, sr.time_ms, sr.n_grains, sr.n_bonds
        );
    }
    for n in &r.notes {
        println!("note: {n}");
    }
}
