//! `cempack states [--json]`: the shipped initial states beside the paper's Tables 1–2.

use clap::Args;

/// Arguments of `cempack states`.
///
/// The spread is the sample standard deviation over the shipped samples; with one sample
/// there is none: the text prints `(n=1)` and the JSON `*_std` keys are `null` (always
/// present).
#[derive(Debug, Args)]
pub struct StatesArgs {
    /// JSON output (one object per state).
    #[arg(long)]
    pub json: bool,
}

/// `mean±std`, or `mean (n=1)` without a spread.
/// A spread too small for `digits` decimals is printed with one significant digit
/// (`±4e-5`), so that a real spread never reads as `±0.0000`.
fn pm(m: f64, s: Option<f64>, digits: usize) -> String {
    match s {
        Some(s) if s > 0.0 && s < 0.5 * 10f64.powi(-(digits as i32)) => {
            format!("{m:.digits$}±{s:.0e}")
        }
        Some(s) => format!("{m:.digits$}±{s:.digits$}"),
        None => format!("{m:.digits$} (n=1)"),
    }
}

/// Run `cempack states`.
pub fn run(a: StatesArgs) -> crate::Result<()> {
    let rows = crate::states::summary()?;
    if a.json {
        // NaN (unshipped) becomes null.
        println!(
            "{}",
            serde_json::to_string_pretty(&rows).unwrap_or_default()
        );
        return Ok(());
    }
    for r in &rows {
        if r.samples == 0 {
            println!(
                "state {} ({}, {:.0} Pa): not shipped | paper Φ {} z* {} x0 {} %",
                r.state, r.protocol, r.pressure_pa, r.paper_phi, r.paper_z_star, r.paper_x0
            );
        } else {
            println!(
                "state {} ({}, {:.0} Pa, κ {:.0}): Φ {} z* {} x0 {} % | paper Φ {} z* {} x0 {} % | N {} samples {}",
                r.state,
                r.protocol,
                r.pressure_pa,
                r.kappa,
                pm(r.phi, r.phi_std, 4),
                pm(r.z_star, r.z_star_std, 3),
                pm(r.x0, r.x0_std, 2),
                r.paper_phi,
                r.paper_z_star,
                r.paper_x0,
                r.n_grains,
                r.samples
            );
        }
    }
    Ok(())
}
