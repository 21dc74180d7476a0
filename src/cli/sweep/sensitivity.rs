//! `--sensitivity`: local slopes d ln K/d ln x, d ln G/d ln x by central differences, of
//! one parameter or of every continuous one, ranked.

use super::{SweepArgs, pin, run_with_progress, write_job_rows};
use crate::error::{Error, Result};
use crate::scenario::Scenario;
use crate::sweep::{self, Param};
use std::io::Write;

/// `--sensitivity`: four jobs around the base value, the slope table on stdout.
pub(super) fn run_sensitivity(
    base: &Scenario,
    param: Param,
    pct: f64,
    a: &SweepArgs,
) -> Result<()> {
    use crate::sweep::sensitivity as sens;
    let x0 = sens::base_value(param, base)?;
    let xs = sens::values(x0, pct)?;
    let mut jobs = sweep::jobs(base, param, &xs)?;
    for j in &mut jobs {
        pin(j, a);
    }
    let t0 = std::time::Instant::now();
    let mut reports = Vec::new();
    for (j, r) in jobs.iter().zip(run_with_progress(&jobs)) {
        reports.push(r.map_err(|e| {
            Error::Numerical(format!("sweep {} = {}: {e}", j.param.name(), j.value))
        })?);
    }
    if a.out.is_some() {
        write_job_rows(&jobs, &reports, a)?;
    }
    let slopes = sens::slopes(pct, &xs, &reports)?;
    let text = if a.jsonl {
        let mut s = String::new();
        for sl in &slopes {
            let line = serde_json::to_string(sl)
                .map_err(|e| Error::Numerical(format!("cannot serialise a slope: {e}")))?;
            s.push_str(&line);
            s.push('\n');
        }
        s
    } else {
        sens::table(param, x0, &slopes)
    };
    std::io::stdout()
        .write_all(text.as_bytes())
        .map_err(|e| Error::io("<stdout>", e))?;
    eprintln!("sweep: 4 points in {:.1} s", t0.elapsed().as_secs_f64());
    Ok(())
}

/// `--param all --sensitivity`: the four points of every continuous parameter in one
/// parallel run, the parameters ranked on stdout (JSON lines: one slope per line with its
/// `param`).
pub(super) fn run_sensitivity_all(base: &Scenario, pct: f64, a: &SweepArgs) -> Result<()> {
    use crate::sweep::sensitivity as sens;
    let t0 = std::time::Instant::now();
    let mut plan = sens::plan(base, &sens::params_of(base), pct);
    for j in &mut plan.jobs {
        pin(j, a);
    }
    let jobs = &plan.jobs;
    let ranked = plan.ranked(&run_with_progress(jobs));
    let text = if a.jsonl {
        let rows: Vec<String> = sens::json_rows(&ranked)
            .iter()
            .map(|v| v.to_string() + "\n")
            .collect();
        rows.concat()
    } else {
        sens::ranking_table(pct, &ranked)
    };
    std::io::stdout()
        .write_all(text.as_bytes())
        .map_err(|e| Error::io("<stdout>", e))?;
    eprintln!(
        "sweep: {} points in {:.1} s",
        jobs.len(),
        t0.elapsed().as_secs_f64()
    );
    Ok(())
}
