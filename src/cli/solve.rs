//! `cempack solve`: elastic moduli of a cemented pack (paper section 3.4).

use super::args::{ComputeArgs, KrylovArg, PrecondArg, ScenarioArgs, scenario_of};
use crate::error::{Error, Result};
use crate::scenario::{Engine, Fidelity, Report, SampleValues, Scenario};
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
    #[command(flatten)]
    pub compute: ComputeArgs,
    /// PCG preconditioner: auto (default: deflated-sgs when the bonds have angular
    /// stiffness, else sgs), block-jacobi, two-level, sgs or deflated-sgs.
    #[arg(long, value_name = "NAME", value_enum)]
    pub precond: Option<PrecondArg>,
    /// PCG over the 6 strains: auto (default: block with sgs, else columns), columns (six
    /// recurrences sharing each product) or block (block CG, one Krylov space; sgs and
    /// deflated-sgs only).
    #[arg(long, value_name = "NAME", value_enum)]
    pub krylov: Option<KrylovArg>,
    /// Threads of the solve, 1 to 256 (default: the machine's cores, one per 8000 kept
    /// grains at most; results agree to round-off).
    #[arg(long, value_name = "N")]
    pub threads: Option<usize>,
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
    #[command(flatten)]
    pub forces: super::forces::ForceArgs,
}

/// `--instant` computes no solve: the flags that only set up a solve would not take effect.
fn refuse_without_solve(a: &SolveArgs, forces: bool) -> Result<()> {
    let given = [
        (
            "tol",
            a.compute.params.get(crate::catalogue::Param::Tol).is_some(),
        ),
        ("precond", a.precond.is_some()),
        ("krylov", a.krylov.is_some()),
        ("threads", a.threads.is_some()),
        ("bond-forces", forces),
        // References that are solves of their own.
        ("rigid", a.compute.rigid),
        ("rigid-punch", a.compute.rigid_punch),
        ("c0-sensitivity", a.compute.c0_sensitivity),
    ];
    match given.iter().find(|(_, on)| *on) {
        Some((flag, _)) => Err(Error::param(
            flag,
            "with --instant",
            "sets up the solve, which --instant skips: drop one of them",
        )),
        None => Ok(()),
    }
}

/// Run `cempack solve`.
pub fn run(a: SolveArgs) -> Result<()> {
    let s = scenario_of(&a.scenario, &a.compute)?;
    let load = a.forces.load()?;
    if a.instant {
        refuse_without_solve(&a, load.is_some())?;
    }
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
    if let Some(p) = a.precond {
        engine.set_preconditioner(p.0);
    }
    if let Some(k) = a.krylov {
        engine.set_krylov(k.0);
    }
    if let Some(t) = a.threads {
        crate::solver::check_threads(t)?;
        engine.set_threads(t);
    }
    engine.set_bond_forces(load);
    let r = engine.evaluate(&s, level, None)?;
    if a.json {
        let prov = super::provenance::of(vec![s.clone()], &r.packs);
        let out = super::provenance::With {
            value: &r,
            provenance: &prov,
        };
        let t = serde_json::to_string_pretty(&out)
            .map_err(|e| Error::Numerical(format!("cannot print JSON: {e}")))?;
        println!("{t}");
    } else {
        print_report(&s, &r);
    }
    if let Some(load) = load {
        super::forces::write_outputs(&a.forces, load, &mut engine, &s)?;
    }
    Ok(())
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
    print_sample_set(s, r);
    let (g, c) = (&s.materials.grain, &s.materials.cement);
    println!(
        "materials: grain E_g = {} GPa, ν_g = {}; cement G_c = {} GPa, ν_c = {}",
        g.young_pa / 1e9,
        g.poisson,
        c.shear_pa / 1e9,
        c.poisson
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
    if r.n_samples > 1 {
        println!(
            "(means over {} samples; ± is the {})",
            r.n_samples,
            crate::scenario::aggregation::STD_ESTIMATOR
        );
    }
    println!(
        "ν* = {}, G/K = {}, anisotropy = {}",
        ratio(v.poisson),
        ratio(v.g_over_k),
        ratio(v.anisotropy)
    );
    print_estimates(v);
    print_references(v);
    println!(
        "Vp = {} m/s, Vs = {} m/s",
        v.vp_m_s.map_or("—".into(), |x| format!("{x:.0}")),
        v.vs_m_s.map_or("—".into(), |x| format!("{x:.0}"))
    );
    if let Some(sr) = &r.solver {
        println!(
            "solver: {} — {} iterations, relative residual {:.1e}, {:.0} ms on {} thread{}, {} grains, \
             {} bonds{}",
            sr.method,
            sr.iterations,
            sr.rel_residual,
            sr.time_ms,
            sr.threads,
            if sr.threads == 1 { "" } else { "s" },
            sr.n_grains,
            sr.n_bonds,
            if r.n_samples > 1 {
                " (iterations and time summed over the samples, the worst residual, the most \
                 threads, the first sample's grains and bonds)"
            } else {
                ""
            }
        );
    }
    super::forces::print_stats(r);
    for n in &r.notes {
        println!("note: {n}");
    }
    for w in &r.warnings {
        println!("warning: {}", w.reason);
    }
}

/// The bounds and estimates of `v`: Voigt, Reuss, Dvorkin-Nur, the uncemented pack.
fn print_estimates(v: &SampleValues) {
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
        "uncemented K_u = {}, G_u = {}  (K/K_u = {}, G/G_u = {})",
        gpa(v.bulk_uncemented_pa),
        gpa(v.shear_uncemented_pa),
        ratio(v.k_over_k0),
        ratio(v.g_over_g0)
    );
}

/// The optional references of `v` that were computed (stiff cement, rigid punch, union
/// saturation, c0 sensitivity).
fn print_references(v: &SampleValues) {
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
}

/// A sample set of one's own: each pack by its sample index, file and SHA-256, with its
/// K and G, so that the mean printed below is seen to be over exactly these packs.
fn print_sample_set(s: &Scenario, r: &Report) {
    if !matches!(s.source, crate::scenario::PackSource::Files(_)) {
        return;
    }
    for (k, d) in r.packs.iter().enumerate() {
        let v = r.per_sample.get(k);
        let gpa = |x: Option<f64>| x.map_or("—".into(), |x| format!("{:.4} GPa", x * 1e-9));
        println!(
            "pack {}: {} (sha256 {}): K = {}, G = {}",
            d.sample,
            d.file,
            d.sha256,
            gpa(v.and_then(|v| v.bulk_pa)),
            gpa(v.and_then(|v| v.shear_pa))
        );
    }
}
