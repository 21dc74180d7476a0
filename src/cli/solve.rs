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
    /// Start from this preset (RON); flags override its fields.
    #[arg(long, value_name = "FILE")]
    pub preset: Option<PathBuf>,
    /// Paper initial state 1–8 (Tables 1, 2), shipped in assets/states/.
    #[arg(long, conflicts_with = "pack")]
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
    /// Bond radius α = a/R (bridging).
    #[arg(long)]
    pub alpha: Option<f64>,
    /// Bonding range h0, in grain diameters d (bridging).
    #[arg(long)]
    pub h0: Option<f64>,
    /// Grain coating of thickness Δ.
    #[arg(long)]
    pub coating: bool,
    /// Coating thickness Δ, in grain radii R.
    #[arg(long)]
    pub delta: Option<f64>,
    /// Bond stiffness model: fit, slab or table.
    #[arg(long)]
    pub model: Option<String>,
    /// Grain Young modulus E_g, Pa.
    #[arg(long)]
    pub grain_e: Option<f64>,
    /// Grain Poisson ratio ν_g.
    #[arg(long)]
    pub grain_nu: Option<f64>,
    /// Cement shear modulus G_c, Pa.
    #[arg(long)]
    pub cement_g: Option<f64>,
    /// Cement Poisson ratio ν_c.
    #[arg(long)]
    pub cement_nu: Option<f64>,
    /// Angular stiffness coefficient c0 of eq. (13).
    #[arg(long)]
    pub c0: Option<f64>,
    /// Relative residual of the solve (default 1e-8).
    #[arg(long)]
    pub tol: Option<f64>,
    /// PCG preconditioner: auto (default: deflated-sgs when the bonds have angular
    /// stiffness, else sgs), block-jacobi, two-level, sgs or deflated-sgs.
    #[arg(long, value_name = "NAME")]
    pub precond: Option<String>,
    /// Estimates only (network statistics, Voigt, Reuss, Dvorkin-Nur): no solve.
    #[arg(long)]
    pub instant: bool,
    /// Also compute the stiff-cement (rigid-punch) reference.
    #[arg(long)]
    pub rigid: bool,
    /// Also compute the c0 sensitivity K1/K0c, G1/G0c.
    #[arg(long)]
    pub c0_sensitivity: bool,
    /// Skip the uncemented reference.
    #[arg(long)]
    pub no_uncemented: bool,
    /// Print the report as JSON.
    #[arg(long)]
    pub json: bool,
    /// Also write the stiffness matrix, right-hand sides and rigid-body modes (Matrix
    /// Market) with meta.json into this directory, then solve as usual.
    #[arg(long, value_name = "DIR")]
    pub export_matrix: Option<PathBuf>,
}

/// The scenario described by the arguments (preset, then flags).
pub fn scenario_of(a: &SolveArgs) -> Result<Scenario> {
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
        let (a0, h0) = match s.morphology {
            Morphology::Bridging { alpha, h0_d } => (alpha, h0_d),
            _ => (0.2, 0.01),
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
    s.references.c0_sensitivity |= a.c0_sensitivity;
    if a.no_uncemented {
        s.references.uncemented = false;
    }
    s.validate()?;
    Ok(s)
}

/// Run `cempack solve`.
pub fn run(a: SolveArgs) -> Result<()> {
    let s = scenario_of(&a)?;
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
    } else if s.samples == Samples::All {
        Fidelity::AllSamples { tol: s.tol }
    } else {
        Fidelity::OneSample { tol: s.tol }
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

fn get(r: &Report, key: &str) -> Option<f64> {
    r.values.network.get(key).and_then(|v| v.as_f64())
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
        get(r, "z").unwrap_or(0.0),
        get(r, "z_star").unwrap_or(0.0),
        100.0 * get(r, "x1").unwrap_or(0.0),
        get(r, "saturation").unwrap_or(0.0)
    );
    let std = |k: &str| {
        r.std
            .get(&format!("{k}_std"))
            .and_then(|x| x.as_f64())
            .map_or(String::new(), |x| format!(" ± {:.4}", x * 1e-9))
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
    if v.bulk_rigid_pa.is_some() {
        println!(
            "rigid bonds: K = {}, G = {}",
            gpa(v.bulk_rigid_pa),
            gpa(v.shear_rigid_pa)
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
