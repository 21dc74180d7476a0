//! The jobs of a file written by `--emit-jobs`, and running jobs with progress on the
//! terminal.

use super::point_text;
use crate::error::{Error, Result};
use crate::sweep::{self, Job};
use indicatif::{ProgressBar, ProgressStyle};
use std::io::IsTerminal;
use std::sync::atomic::{AtomicUsize, Ordering};

/// Evaluate with an indicatif bar on a terminal, plain `done k/n` lines otherwise.
pub(super) fn run_with_progress(jobs: &[Job]) -> Vec<Result<crate::scenario::Report>> {
    let n = jobs.len();
    let tty = std::io::stderr().is_terminal();
    let bar = tty.then(|| {
        let b = ProgressBar::new(n as u64);
        if let Ok(st) = ProgressStyle::with_template("{bar:40} {pos}/{len} {elapsed} eta {eta}") {
            b.set_style(st);
        }
        b
    });
    let count = AtomicUsize::new(0);
    let done = |k: usize| {
        let c = count.fetch_add(1, Ordering::Relaxed) + 1;
        match &bar {
            Some(b) => b.inc(1),
            None => eprintln!("sweep: {c}/{n} done ({})", point_text(&jobs[k])),
        }
    };
    let r = sweep::run_jobs(jobs, &done);
    if let Some(b) = bar {
        b.finish_and_clear();
    }
    r
}

pub(super) fn read_jobs(path: &std::path::Path) -> Result<Vec<Job>> {
    let text = std::fs::read_to_string(path).map_err(|e| Error::io(path.display(), e))?;
    text.lines()
        .enumerate()
        .filter(|(_, l)| !l.trim().is_empty())
        .map(|(n, l)| {
            let j: Job = serde_json::from_str(l)
                .map_err(|e| Error::format(format!("{}:{}", path.display(), n + 1), e))?;
            let place = || format!("{}:{}", path.display(), n + 1);
            j.scenario
                .validate()
                .map_err(|e| Error::format(place(), e))?;
            if let Some((p, _)) = j
                .coordinates()
                .into_iter()
                .find(|(p, _)| !p.fits(j.scenario.morphology))
            {
                return Err(Error::format(
                    place(),
                    format!(
                        "the job sweeps {}, which its scenario's morphology does not have",
                        p.name()
                    ),
                ));
            }
            crate::solver::check_threads(j.threads).map_err(|e| Error::format(place(), e))?;
            Ok(j)
        })
        .collect()
}
