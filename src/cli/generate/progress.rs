//! Progress display for long assemblies, the observer of [`Run::advance`]: an indicatif bar
//! with ETA and the live criterion values (P/P_t, Φ, z, unbalanced force) when stderr is a
//! terminal, plain log lines otherwise.
//!
//! [`Run::advance`]: crate::dem::run::Run::advance

use crate::dem::run::Status;
use indicatif::{ProgressBar, ProgressDrawTarget, ProgressStyle};
use std::io::IsTerminal;
use std::time::Instant;

/// A progress reporter.
pub struct Progress {
    bar: Option<ProgressBar>,
    start: Instant,
    last_log: Option<Instant>,
    /// Seconds between plain log lines.
    pub log_every_s: f64,
}

impl Progress {
    /// A bar on a terminal stderr, log lines otherwise; `quiet` prints nothing.
    pub fn new(quiet: bool) -> Self {
        let bar = if !quiet && std::io::stderr().is_terminal() {
            let b = ProgressBar::with_draw_target(Some(1000), ProgressDrawTarget::stderr());
            b.set_style(
                ProgressStyle::with_template(
                    "{elapsed_precise} [{bar:30}] {percent:>3}% ETA {eta} {msg}",
                )
                .unwrap_or_else(|_| ProgressStyle::default_bar())
                .progress_chars("=> "),
            );
            Some(b)
        } else {
            None
        };
        Progress {
            bar,
            start: Instant::now(),
            last_log: if quiet {
                Some(Instant::now() + std::time::Duration::from_secs(1 << 40))
            } else {
                None
            },
            log_every_s: 10.0,
        }
    }

    /// One line describing `s`.
    pub fn line(s: &Status) -> String {
        let m = &s.measures;
        format!(
            "stage {}/{} {} | step {} | P/Pt {:.4} Φ {:.4} z {:.3} unbalanced {:.2e} Ek/Ee {:.1e}",
            s.stage + 1,
            s.stages,
            s.label,
            s.steps,
            m.pressure_ratio,
            m.phi,
            m.z,
            m.unbalanced,
            m.kinetic
        )
    }

    /// Report a status.
    pub fn update(&mut self, s: &Status) {
        if let Some(b) = &self.bar {
            b.set_position((s.progress * 1000.0) as u64);
            b.set_message(Self::line(s));
            return;
        }
        let now = Instant::now();
        let due = self
            .last_log
            .is_none_or(|t| now >= t && now.duration_since(t).as_secs_f64() >= self.log_every_s);
        if due {
            eprintln!(
                "[{:7.1} s] {}",
                self.start.elapsed().as_secs_f64(),
                Self::line(s)
            );
            self.last_log = Some(now);
        }
    }

    /// Print a message above the bar (or as a log line).
    pub fn println(&self, msg: &str) {
        match &self.bar {
            Some(b) => b.println(msg),
            None => eprintln!("{msg}"),
        }
    }

    /// Remove the bar.
    pub fn finish(&self) {
        if let Some(b) = &self.bar {
            b.finish_and_clear();
        }
    }
}
