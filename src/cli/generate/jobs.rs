//! `cempack generate --emit-jobs`: the DEM runs of a sample set (paper states × samples) as
//! shell command lines, one per run, for GNU parallel or a batch scheduler (docs/batch.md).
//!
//! States made at one pressure by their own protocol (1, 3, 4, 5) take one run per sample.
//! The states that share protocol D (2, 6, 7, 8: one compression curve, Tables 1–2) take one
//! run per sample that is assembled at the lowest of their pressures and then compressed
//! through the others; its levels are renamed to the state files, and levels not asked for
//! are removed.

use crate::dem::protocol::Protocol;
use crate::error::{Error, Result};
use crate::states::{PAPER, PaperState};
use std::path::Path;

/// What a sample set is made of.
#[derive(Debug, Clone)]
pub struct SampleSet<'a> {
    /// Paper states 1–8.
    pub states: &'a [u8],
    /// Seeds, one per sample (sample k uses `seeds[k]`); empty: [`default_seed`].
    pub seeds: &'a [u64],
    /// Number of samples when `seeds` is empty.
    pub samples: usize,
    /// Grains per pack.
    pub n: usize,
    /// Directory of the state files `s{state}_{sample}.cpk`.
    pub out_dir: &'a Path,
    /// Program run by each line (`cempack` on the `PATH` by default).
    pub program: &'a str,
    /// Extra arguments for every run (e.g. `--quiet`).
    pub extra: &'a [String],
}

/// Rate-cap multiplier of the gas phase for the low-pressure assembly of the protocol-D curve:
/// 10 at 1 kPa gives the same compression rate in s⁻¹ as a direct 100 kPa assembly (the cap
/// scales as √P; see assets/README.md).
const CURVE_GAS_FACTOR: f64 = 10.0;

/// Seed of sample `k` of `state` when none is given: 10·g + 1 + k, where g is the state for
/// the one-pressure states and 2 for the protocol-D curve (seeds of the shipped samples).
pub fn default_seed(state: u8, k: usize) -> u64 {
    let g = if on_curve(paper_row(state)) { 2 } else { state };
    10 * u64::from(g) + 1 + k as u64
}

fn paper_row(state: u8) -> &'static PaperState {
    PAPER
        .iter()
        .find(|p| p.state == state)
        .expect("state checked to be 1–8")
}

fn on_curve(p: &PaperState) -> bool {
    p.protocol == Protocol::D
}

/// Quote `s` for a POSIX shell (unchanged when it holds only safe characters).
pub fn sh_quote(s: &str) -> String {
    let safe = |c: char| c.is_ascii_alphanumeric() || "_./-=:,+".contains(c);
    if !s.is_empty() && s.chars().all(safe) {
        s.to_string()
    } else {
        format!("'{}'", s.replace('\'', "'\\''"))
    }
}

/// One shell command line per DEM run of the set, in state then sample order.
pub fn lines(set: &SampleSet) -> Result<Vec<String>> {
    for &s in set.states {
        if !(1..=crate::assets::N_STATES).contains(&s) {
            return Err(Error::param(
                "states",
                s,
                "the paper's states are 1 to 8 (Tables 1, 2)",
            ));
        }
    }
    let samples = if set.seeds.is_empty() {
        set.samples
    } else {
        set.seeds.len()
    };
    if samples == 0 {
        return Err(Error::param("samples", 0, "must be ≥ 1"));
    }
    let mut wanted: Vec<u8> = set.states.to_vec();
    wanted.sort_unstable();
    wanted.dedup();
    let curve: Vec<&PaperState> = PAPER.iter().filter(|p| on_curve(p)).collect();
    let mut out = Vec::new();
    let mut curve_done = false;
    for &s in &wanted {
        let p = paper_row(s);
        if on_curve(p) {
            if !curve_done {
                curve_done = true;
                for k in 0..samples {
                    out.push(curve_line(set, &curve, &wanted, k));
                }
            }
            continue;
        }
        for k in 0..samples {
            let seed = seed_of(set, s, k);
            let file = state_out(set.out_dir, s, k);
            let args = format!(
                "generate --protocol {} --n {} --pressure {} --seed {seed} --out {}",
                p.protocol,
                set.n,
                p.pressure_pa,
                sh_quote(&file)
            );
            out.push(command(set, &args));
        }
    }
    Ok(out)
}

fn seed_of(set: &SampleSet, state: u8, k: usize) -> u64 {
    set.seeds
        .get(k)
        .copied()
        .unwrap_or_else(|| default_seed(state, k))
}

fn state_out(dir: &Path, state: u8, k: usize) -> String {
    dir.join(format!("s{state}_{k}.cpk")).display().to_string()
}

/// `mkdir -p DIR && PROGRAM ARGS EXTRA…`: each line makes its output directory, so that any
/// line runs on its own (a job array task on a fresh node).
fn command(set: &SampleSet, args: &str) -> String {
    let mut line = format!(
        "mkdir -p {} && {} {args}",
        sh_quote(&set.out_dir.display().to_string()),
        sh_quote(set.program)
    );
    for e in set.extra {
        line.push(' ');
        line.push_str(&sh_quote(e));
    }
    line
}

/// The protocol-D run of sample `k`: assembled at the lowest pressure of the curve, then
/// compressed through the others; each level renamed to its state file or removed.
fn curve_line(set: &SampleSet, curve: &[&PaperState], wanted: &[u8], k: usize) -> String {
    let mut levels: Vec<&PaperState> = curve.to_vec();
    levels.sort_by(|a, b| a.pressure_pa.total_cmp(&b.pressure_pa));
    let first = levels[0];
    let seed = seed_of(set, first.state, k);
    let run_out = set
        .out_dir
        .join(format!("curve_seed{seed}.cpk"))
        .display()
        .to_string();
    let path: Vec<String> = levels[1..]
        .iter()
        .map(|p| p.pressure_pa.to_string())
        .collect();
    let args = format!(
        "generate --protocol D --n {} --pressure {} --path {} --gas-factor {CURVE_GAS_FACTOR} --seed {seed} --out {}",
        set.n,
        first.pressure_pa,
        path.join(","),
        sh_quote(&run_out)
    );
    let mut line = command(set, &args);
    for (i, p) in levels.iter().enumerate() {
        let level = super::level_path(Path::new(&run_out), i, p.pressure_pa);
        let level = sh_quote(&level.display().to_string());
        if wanted.contains(&p.state) {
            let to = sh_quote(&state_out(set.out_dir, p.state, k));
            line.push_str(&format!(" && mv {level} {to}"));
        } else {
            line.push_str(&format!(" && rm {level}"));
        }
    }
    line
}
