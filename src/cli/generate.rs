//! `cempack generate`: assemble a pack by DEM (paper section 3.1) and save it, with
//! checkpoints so that an interrupted run resumes with `--resume` and loses nothing; with
//! `--emit-jobs`, the runs of a sample set as shell command lines (docs/batch.md).

mod jobs;
mod progress;

use crate::dem::DemParams;
use crate::dem::checkpoint;
use crate::dem::measure::stats;
use crate::dem::protocol::Protocol;
use crate::dem::run::Run;
use crate::error::{Error, Result};
use clap::Args;
use progress::Progress;
use std::path::{Path, PathBuf};
use std::time::Instant;

/// Arguments of `cempack generate`.
#[derive(Debug, Args)]
pub struct GenerateArgs {
    /// Assembly protocol (paper section 3.1).
    #[arg(long, value_enum, default_value = "D", ignore_case = true)]
    pub protocol: ProtocolArg,
    /// Number of grains.
    #[arg(long, default_value_t = 4000)]
    pub n: usize,
    /// Assembly pressure, Pa.
    #[arg(long, default_value_t = 1.0e5)]
    pub pressure: f64,
    /// Further pressures (Pa), comma-separated, reached quasi-statically after assembly;
    /// a pack is saved at each.
    #[arg(long, value_delimiter = ',')]
    pub path: Vec<f64>,
    /// RNG seed of the initial gas.
    #[arg(long, default_value_t = 1)]
    pub seed: u64,
    /// Final friction coefficient μ.
    #[arg(long, default_value_t = 0.3)]
    pub friction: f64,
    /// Output pack (native format); with a path, levels after the first get `_p{PA}` suffixes.
    #[arg(long, default_value = "pack.cpk")]
    pub out: PathBuf,
    /// Resume from the checkpoint `<out>.ckpt` if it exists.
    #[arg(long)]
    pub resume: bool,
    /// Seconds between checkpoints.
    #[arg(long, default_value_t = 60.0)]
    pub checkpoint_every: f64,
    /// Largest inertial number during compression (quasi-static: small).
    #[arg(long, default_value_t = 1e-3)]
    pub inertial: f64,
    /// Rate-cap multiplier while the pack is still a gas (< 1 contact per grain).
    #[arg(long, default_value_t = 1.0)]
    pub gas_factor: f64,
    /// Rms velocity per component of the initial gas, m/s (default ≈ 1: 3.7e-4 R/τ for
    /// glass beads of d = 0.1 mm).
    #[arg(long)]
    pub gas_speed: Option<f64>,
    /// Normal damping, fraction ζ of critical (default 0.98).
    #[arg(long)]
    pub damping: Option<f64>,
    /// Tangential viscous damping as a multiple of the normal coefficient (default 0: normal
    /// damping only; 1 is LAMMPS's Tsuji damping with x_γt = 1). Given with --resume, it
    /// replaces the checkpoint's value from the current stage on (say so in the state's notes).
    #[arg(long)]
    pub tangential_damping: Option<f64>,
    /// Protocol C: factor applied to all lengths before mixing (default 1.01).
    #[arg(long)]
    pub c_dilation: Option<f64>,
    /// Protocol C: rms mixing velocity per component, in √(P/ρ) (default 0.1).
    #[arg(long)]
    pub c_mix_speed: Option<f64>,
    /// Protocol C: mixing time, τ (default 2e4).
    #[arg(long)]
    pub c_mix_duration: Option<f64>,
    /// Protocols A and B: criterion of the assembly stage (before μ is set), as
    /// FORCE,PRESSURE,KINETIC (mean unbalanced force / mean contact force, abs(P/P_t − 1),
    /// Ek/Ee); default: the run's criterion 1e-4,1e-3,1e-3.
    #[arg(long, value_delimiter = ',', value_name = "F,P,K")]
    pub pre_tolerance: Option<Vec<f64>>,
    /// No progress output.
    #[arg(long)]
    pub quiet: bool,
    /// Print the DEM runs of a sample set (--states × samples) as shell command lines, one
    /// per run, and run nothing: for GNU parallel or a job array (docs/batch.md). Protocol
    /// and pressures are the states' (Tables 1–2); --n and --quiet are passed on.
    #[arg(long)]
    pub emit_jobs: bool,
    /// With --emit-jobs: paper states 1–8, comma-separated.
    #[arg(
        long,
        value_delimiter = ',',
        requires = "emit_jobs",
        default_value = "1,2,3,4,5,6,7,8"
    )]
    pub states: Vec<u8>,
    /// With --emit-jobs: samples per state (seeds 10·g + 1 + k as for the shipped states).
    #[arg(
        long,
        default_value_t = 5,
        requires = "emit_jobs",
        conflicts_with = "seeds"
    )]
    pub samples: usize,
    /// With --emit-jobs: one seed per sample, comma-separated (instead of --samples).
    #[arg(long, value_delimiter = ',', requires = "emit_jobs")]
    pub seeds: Vec<u64>,
    /// With --emit-jobs: directory of the state files s{state}_{sample}.cpk.
    #[arg(long, default_value = "states", requires = "emit_jobs")]
    pub out_dir: PathBuf,
    /// With --emit-jobs: the program each line runs.
    #[arg(long, default_value = "cempack", requires = "emit_jobs")]
    pub program: String,
}

/// Checkpoint path for output `out`.
pub fn checkpoint_path(out: &Path) -> PathBuf {
    let mut s = out.as_os_str().to_owned();
    s.push(".ckpt");
    PathBuf::from(s)
}

/// File name of level `k` of the path (`out` itself for the first).
pub fn level_path(out: &Path, k: usize, pressure_pa: f64) -> PathBuf {
    if k == 0 {
        return out.to_path_buf();
    }
    let stem = out
        .file_stem()
        .map(|s| s.to_string_lossy().into_owned())
        .unwrap_or_default();
    let ext = out
        .extension()
        .map(|s| s.to_string_lossy().into_owned())
        .unwrap_or_else(|| "cpk".into());
    out.with_file_name(format!("{stem}_p{pressure_pa:.0}.{ext}"))
}

/// `--protocol` values: the assembly protocols of [`Protocol`] (section 3.1).
#[derive(Clone, Copy, Debug, PartialEq, Eq, clap::ValueEnum)]
pub enum ProtocolArg {
    /// Compressed with μ = 0, then μ = 0.3 switched on (state 5).
    #[value(name = "A")]
    A,
    /// As A with μ = 0.02 during assembly (state 4).
    #[value(name = "B")]
    B,
    /// Frictionless, dilated, mixed, then compressed with μ = 0.3 (state 3).
    #[value(name = "C")]
    C,
    /// Direct compression from the gas with μ = 0.3 (states 2, 6, 7, 8).
    #[value(name = "D")]
    D,
    /// Compressed with capillary cohesion, dried, then compressed (state 1).
    #[value(name = "L")]
    L,
}

impl From<ProtocolArg> for Protocol {
    fn from(p: ProtocolArg) -> Protocol {
        match p {
            ProtocolArg::A => Protocol::A,
            ProtocolArg::B => Protocol::B,
            ProtocolArg::C => Protocol::C,
            ProtocolArg::D => Protocol::D,
            ProtocolArg::L => Protocol::L,
        }
    }
}

/// Run `cempack generate`.
pub fn run(a: GenerateArgs) -> Result<()> {
    if a.emit_jobs {
        return emit_jobs(&a);
    }
    let protocol: Protocol = a.protocol.into();
    let params = params_of(&a)?;
    let mut path = vec![a.pressure];
    path.extend(&a.path);
    let ck = checkpoint_path(&a.out);
    let run = if a.resume && ck.exists() {
        resume(&ck, &params, a.tangential_damping)?
    } else {
        Run::new(params, protocol, a.n, &path, a.seed)?
    };
    assemble(run, &a, &ck)
}

/// The DEM parameters of the arguments, each checked.
fn params_of(a: &GenerateArgs) -> Result<DemParams> {
    if !(a.friction.is_finite() && a.friction >= 0.0) {
        return Err(Error::param("friction", a.friction, "must be ≥ 0"));
    }
    for (name, v) in [("inertial", a.inertial), ("gas-factor", a.gas_factor)] {
        if !(v.is_finite() && v > 0.0) {
            return Err(Error::param(name, v, "must be > 0"));
        }
    }
    let mut params = DemParams {
        friction: a.friction,
        ..DemParams::default()
    };
    for (name, v) in [
        ("damping", a.damping),
        ("tangential-damping", a.tangential_damping),
        ("gas-speed", a.gas_speed),
        ("c-mix-speed", a.c_mix_speed),
        ("c-mix-duration", a.c_mix_duration),
    ] {
        if let Some(v) = v
            && !(v.is_finite() && v >= 0.0)
        {
            return Err(Error::param(name, v, "must be ≥ 0"));
        }
    }
    if let Some(z) = a.damping {
        params.damping = z;
    }
    if let Some(x) = a.tangential_damping {
        params.tangential_damping = x;
    }
    params.controller.inertial_max = a.inertial;
    params.controller.gas_factor = a.gas_factor;
    if let Some(v) = a.gas_speed {
        // m/s → R/τ.
        params.gas_speed = v * params.tau_s() / params.radius_m;
    }
    if let Some(f) = a.c_dilation {
        if !(f.is_finite() && f >= 1.0) {
            return Err(Error::param("c-dilation", f, "must be ≥ 1"));
        }
        params.c_mix.dilation = f;
    }
    if let Some(v) = a.c_mix_speed {
        params.c_mix.speed = v;
    }
    if let Some(t) = a.c_mix_duration {
        params.c_mix.duration = t;
    }
    if let Some(t) = &a.pre_tolerance {
        if t.len() != 3 || t.iter().any(|v| !(v.is_finite() && *v > 0.0)) {
            return Err(Error::param(
                "pre-tolerance",
                format!("{t:?}"),
                "expected three positive numbers FORCE,PRESSURE,KINETIC",
            ));
        }
        params.pre_tolerance = Some(crate::dem::control::Equilibrium {
            force_tol: t[0],
            pressure_tol: t[1],
            kinetic_tol: t[2],
        });
    }
    Ok(params)
}

/// The run saved in checkpoint `ck`, continued with this binary's criterion and stage
/// definitions (and `tangential_damping` if given).
fn resume(ck: &Path, params: &DemParams, tangential_damping: Option<f64>) -> Result<Run> {
    let mut r = checkpoint::load(ck)?;
    // The equilibrium criterion is that of this binary (it may have been tightened or
    // relaxed since the checkpoint); everything else continues as saved.
    r.params.equilibrium = params.equilibrium;
    // Stage definitions are also this binary's (same protocol, path and seed), so that
    // a protocol's intermediate-stage settings apply to a resumed run.
    let scales = r.params.scales();
    let p: Vec<f64> = r
        .path_pa
        .iter()
        .map(|&x| scales.stress_internal(x))
        .collect();
    let fresh = crate::dem::protocol::stages(r.protocol, &p, &r.params, r.seed);
    if fresh.len() == r.stages.len() {
        r.stages = fresh;
    }
    if let Some(x) = tangential_damping {
        r.params.tangential_damping = x;
        r.sim.law.tangential_damping = x;
    }
    eprintln!(
        "resuming from {} at step {} (stage {})",
        ck.display(),
        r.sim.steps,
        r.stage + 1
    );
    Ok(r)
}

/// Run the assembly to its end: progress on stderr, each level saved when reached, a
/// checkpoint every `--checkpoint-every` seconds (removed at the end).
fn assemble(mut run: Run, a: &GenerateArgs, ck: &Path) -> Result<()> {
    let mut progress = Progress::new(a.quiet);
    let t0 = Instant::now();
    let mut last_ck = Instant::now();
    let mut written = run.levels.len();
    while !run.done() {
        run.advance(2000, 500, &mut |s| progress.update(s));
        while written < run.levels.len() {
            write_level(&run, written, &a.out, &progress)?;
            written += 1;
        }
        if last_ck.elapsed().as_secs_f64() >= a.checkpoint_every && !run.done() {
            checkpoint::save(&run, ck)?;
            last_ck = Instant::now();
        }
    }
    progress.finish();
    let _ = std::fs::remove_file(ck);
    eprintln!(
        "done: {} steps, {:.1} s wall (this run), τ = {:.3e} s, dt = {:.3} τ",
        run.sim.steps,
        t0.elapsed().as_secs_f64(),
        run.params.tau_s(),
        run.sim.dt
    );
    Ok(())
}

fn write_level(run: &Run, k: usize, out: &Path, progress: &Progress) -> Result<()> {
    let lv = &run.levels[k];
    let p = level_path(out, k, lv.pack.meta.pressure_pa);
    crate::pack::save(&lv.pack, &p)?;
    let st = stats(&lv.pack);
    let m = &lv.measures;
    progress.println(&format!(
        "saved {}: P {:.4e} Pa Φ {:.4} z {:.3} z* {:.3} x0 {:.2} % | criterion: unbalanced {:.2e} |P/Pt-1| {:.1e} Ek/Ee {:.1e} {} in {} steps",
        p.display(),
        lv.pack.meta.pressure_pa,
        st.phi,
        st.z,
        st.z_star,
        100.0 * st.x0,
        m.unbalanced,
        (m.pressure_ratio - 1.0).abs(),
        m.kinetic,
        if lv.converged { "met" } else { "NOT MET" },
        lv.steps
    ));
    Ok(())
}

/// `--emit-jobs`: the sample set's command lines on standard output.
fn emit_jobs(a: &GenerateArgs) -> Result<()> {
    use std::io::Write;
    if a.n == 0 {
        return Err(Error::param("n", 0, "must be ≥ 1"));
    }
    let extra: Vec<String> = if a.quiet {
        vec!["--quiet".into()]
    } else {
        Vec::new()
    };
    let set = jobs::SampleSet {
        states: &a.states,
        seeds: &a.seeds,
        samples: a.samples,
        n: a.n,
        out_dir: &a.out_dir,
        program: &a.program,
        extra: &extra,
    };
    let mut out = std::io::stdout().lock();
    for line in jobs::lines(&set)? {
        writeln!(out, "{line}").map_err(|e| Error::io("<stdout>", e))?;
    }
    Ok(())
}
