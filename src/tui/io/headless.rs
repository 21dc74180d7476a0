//! Without a terminal: solve the scenario once at every level and print the results as
//! text, with a hint on how to get the interactive application.

use crate::tui::view::panels::sig;
use crate::tui::worker::compute::{Compute, Level, Numbers, Outcome, Val};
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
            out.push_str(&numbers_text(&o.numbers));
        }
        None => out.push_str("no results: the engine could not evaluate this scenario\n"),
    }
    out
}

/// The numbers, one `name value unit` per line; missing ones say "not available".
pub fn numbers_text(n: &Numbers) -> String {
    let rows: [(&str, Option<Val>, f64, &str); 18] = [
        ("z", n.z, 1.0, ""),
        ("z*", n.z_star, 1.0, ""),
        ("x1", n.x1, 1.0, ""),
        ("S", n.saturation, 1.0, ""),
        ("<kn>", n.kn_mean, 1.0, "Eg~ R"),
        ("<kt>", n.kt_mean, 1.0, "Eg~ R"),
        ("K", n.bulk_pa, 1e6, "MPa"),
        ("G", n.shear_pa, 1e6, "MPa"),
        ("K0", n.bulk0_pa, 1e6, "MPa"),
        ("G0", n.shear0_pa, 1e6, "MPa"),
        ("K_Voigt", n.bulk_voigt_pa, 1e6, "MPa"),
        ("G_Voigt", n.shear_voigt_pa, 1e6, "MPa"),
        ("K_Reuss", n.bulk_reuss_pa, 1e6, "MPa"),
        ("K_DN", n.bulk_dn_pa, 1e6, "MPa"),
        ("G_DN", n.shear_dn_pa, 1e6, "MPa"),
        ("nu*", n.poisson, 1.0, ""),
        ("Vp", n.vp_m_s, 1.0, "m/s"),
        ("Vs", n.vs_m_s, 1.0, "m/s"),
    ];
    let mut s = String::new();
    for (name, v, scale, unit) in rows {
        let _ = match v {
            Some(v) => match v.std {
                Some(sd) => writeln!(
                    s,
                    "  {name:<8} {} ± {} {unit}",
                    sig(v.v / scale),
                    sig(sd / scale)
                ),
                None => writeln!(s, "  {name:<8} {} {unit}", sig(v.v / scale)),
            },
            None => writeln!(s, "  {name:<8} not available"),
        };
    }
    s
}
