//! Without a terminal: solve the scenario once at every level and print the results as
//! text, with a hint on how to get the interactive application.

use crate::scenario::{Report, SampleValues};
use crate::tui::format::sig;
use crate::tui::worker::compute::{Compute, Level, Outcome};
use std::fmt::Write;
use std::sync::atomic::AtomicBool;

/// Hint printed after a headless solve.
pub const HINT: &str = "hint: stdout is not a terminal, so cempack printed a headless solve of the \
scenario; run `cempack` in a terminal for the interactive application, or see `cempack --help`";

/// The hint printed instead of the application when `TERM=dumb`.
pub const HINT_DUMB: &str = "hint: TERM=dumb cannot draw the interactive application, so cempack \
printed a headless solve of the scenario; run it in a terminal with cursor addressing \
(e.g. TERM=xterm-256color), or see `cempack --help`";

/// Evaluate `scenario` at each level with `engine` and render the text report. Levels
/// that fail are reported as such (the engine may not provide them all).
pub fn report(engine: &mut dyn Compute, scenario: &crate::scenario::Scenario) -> String {
    let cancel = AtomicBool::new(false);
    let mut out = String::new();
    let mut best: Option<(Level, Outcome)> = None;
    let mut pack: Option<String> = None;
    for level in Level::ALL {
        let t = std::time::Instant::now();
        match engine.evaluate(scenario, level, &cancel) {
            Ok(o) => {
                let _ = writeln!(
                    out,
                    "level {:<4} ({}): ok in {:.0} ms{}",
                    level.tag(),
                    level.describe(),
                    t.elapsed().as_secs_f64() * 1e3,
                    if o.note.is_empty() {
                        String::new()
                    } else {
                        format!(" — {}", o.note)
                    }
                );
                pack = pack.or(o.pack.clone());
                best = Some((level, o));
            }
            Err(e) => {
                let _ = writeln!(out, "level {:<4} ({}): {e}", level.tag(), level.describe());
            }
        }
    }
    match best {
        Some((level, o)) => {
            let _ = writeln!(out, "results (best level: {}):", level.tag());
            if let Some(p) = &pack {
                let _ = writeln!(out, "  pack {p}");
            }
            out.push_str(&numbers_text(&o.report));
        }
        None => out.push_str("no results: the engine could not evaluate this scenario\n"),
    }
    out
}

/// One row of the headless report: label, the report field, the scale it is printed
/// divided by, the printed unit.
type Row = (
    &'static str,
    fn(&SampleValues) -> Option<f64>,
    f64,
    &'static str,
);

/// The rows of the headless report, in order.
const ROWS: [Row; 18] = [
    ("z", |v| Some(v.network.z), 1.0, ""),
    ("z*", |v| Some(v.network.z_star), 1.0, ""),
    ("x1", |v| Some(v.network.x1), 1.0, ""),
    ("S", |v| Some(v.network.saturation), 1.0, ""),
    ("<kn>", |v| Some(v.network.kn_mean_egr), 1.0, "Eg~ R"),
    ("<kt>", |v| Some(v.network.kt_mean_egr), 1.0, "Eg~ R"),
    ("K", |v| v.bulk_pa, 1e6, "MPa"),
    ("G", |v| v.shear_pa, 1e6, "MPa"),
    ("K0", |v| v.bulk_uncemented_pa, 1e6, "MPa"),
    ("G0", |v| v.shear_uncemented_pa, 1e6, "MPa"),
    ("K_Voigt", |v| v.bulk_voigt_pa, 1e6, "MPa"),
    ("G_Voigt", |v| v.shear_voigt_pa, 1e6, "MPa"),
    ("K_Reuss", |v| v.bulk_reuss_pa, 1e6, "MPa"),
    ("K_DN", |v| v.bulk_dn_pa, 1e6, "MPa"),
    ("G_DN", |v| v.shear_dn_pa, 1e6, "MPa"),
    ("nu*", |v| v.poisson, 1.0, ""),
    ("Vp", |v| v.vp_m_s, 1.0, "m/s"),
    ("Vs", |v| v.vs_m_s, 1.0, "m/s"),
];

/// The report's values, one `name value unit` per line (± the spread over samples when
/// several were averaged); missing ones say "not available".
pub fn numbers_text(r: &Report) -> String {
    let mut s = String::new();
    for (name, get, scale, unit) in ROWS {
        let value = get(&r.values).filter(|v| v.is_finite());
        let _ = match value {
            Some(v) => match r.stat(get) {
                Some(st) => writeln!(
                    s,
                    "  {name:<8} {} ± {} {unit}",
                    sig(v / scale),
                    sig(st.std / scale)
                ),
                None => writeln!(s, "  {name:<8} {} {unit}", sig(v / scale)),
            },
            None => writeln!(s, "  {name:<8} not available"),
        };
    }
    s
}
