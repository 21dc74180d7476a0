//! Kill safety of the application's saved scenario (`last.ron` in the state folder, written
//! when the application quits): the real binary under tmux, killed (SIGKILL) at random
//! instants after `q`, leaves the file old or new byte for byte, and the next start leaves no
//! temporary file beside it.

use crate::kill_safety::{Runs, kill_while_writing, temporaries};
use crate::tmux::{self, Session};
use std::path::{Path, PathBuf};
use std::sync::atomic::{AtomicUsize, Ordering};
use std::time::{Duration, Instant};

/// Runs started so far, to name their tmux sockets.
static RUN: AtomicUsize = AtomicUsize::new(0);

/// The application in `dir` on a pack of 27 grains (its solves take milliseconds, so a run
/// is mostly its start and its quit), its state, data and home folders in `dir` too,
/// started on an α that differs between the two runs, so that their saved scenarios differ.
struct Application {
    dir: PathBuf,
    /// `CEMPACK_TEST_FAULT` of the runs: the instant at which a debug build aborts.
    fault: Option<&'static str>,
}

impl Application {
    /// Run `k` started and idle (its first result drawn), the clock started just before
    /// `q` is sent: from then on it may write.
    fn quitting(&self, k: usize) -> (Session, Instant) {
        let s = self.started(k);
        let t = Instant::now();
        // Unchanged since it started: `q` quits at once, saving the scenario.
        s.keys(&["q"]);
        (s, t)
    }

    /// Run `k` started and idle: its first result drawn.
    fn started(&self, k: usize) -> Session {
        let alpha = ["0.3", "0.45"][k];
        let (st, data, home) = (
            self.dir.join("st"),
            self.dir.join("data"),
            self.dir.join("home"),
        );
        let fault = Path::new(self.fault.unwrap_or(""));
        let s = Session::start(
            // A socket of its own per run: a new server never meets the one just killed.
            &format!("kill{}", RUN.fetch_add(1, Ordering::Relaxed)),
            &self.dir,
            80,
            24,
            &[
                ("XDG_STATE_HOME", &st),
                ("XDG_DATA_HOME", &data),
                ("HOME", &home),
                ("CEMPACK_TEST_FAULT", fault),
            ],
            &format!("--pack pack.cpk --alpha {alpha}"),
        );
        s.wait("the main screen", Duration::from_secs(60), |x| {
            x.contains("controls ──")
        });
        s.idle(0.05, Duration::from_millis(200), Duration::from_secs(60));
        s
    }
}

impl Runs for Application {
    fn complete(&self, k: usize) -> Duration {
        let (s, t) = self.quitting(k);
        s.wait_ended();
        let took = t.elapsed();
        let status = s.reaped_status(crate::busy::bound(Duration::from_secs(20)));
        assert_eq!(
            status,
            Some(0),
            "run {k} failed: {}\n{}",
            s.end_state(),
            s.screen()
        );
        took
    }

    fn killed(&self, k: usize, at: Duration) {
        let (s, t) = self.quitting(k);
        std::thread::sleep(at.saturating_sub(t.elapsed()));
        if !s.ended() {
            // SAFETY: kill(2) has no memory preconditions; the pid is still the pane's
            // process (not reaped, so not reused).
            unsafe { libc::kill(s.pid as i32, libc::SIGKILL) };
        }
        s.wait_ended();
    }
}

#[test]
fn a_saved_scenario_killed_at_any_instant_of_the_quit_is_old_or_new() {
    if !tmux::available() {
        return;
    }
    let d = tempfile::tempdir().unwrap();
    std::fs::write(
        d.path().join("pack.cpk"),
        include_bytes!("../../fuzz/seeds/cpk/touching27.cpk"),
    )
    .unwrap();
    let mut app = Application {
        dir: d.path().to_path_buf(),
        fault: None,
    };
    let last = d.path().join("st/cempack/last.ron");
    kill_while_writing(&app, std::slice::from_ref(&last), 20);
    // The worst instant, which random kills seldom meet: half of the new file written.
    let old = std::fs::read(&last).unwrap();
    app.fault = Some("save-mid-write");
    let (s, _) = app.quitting(1);
    s.wait_ended();
    assert_eq!(
        std::fs::read(&last).unwrap(),
        old,
        "a save aborted half-way changed the saved scenario"
    );
    assert_eq!(
        temporaries(&last).len(),
        1,
        "the save was not aborted half-way"
    );
    // The next start removes that orphan (older than a write in progress could be) before
    // anything is saved.
    for t in temporaries(&last) {
        let h = std::fs::File::options().write(true).open(&t).unwrap();
        h.set_modified(std::time::SystemTime::now() - Duration::from_secs(120))
            .unwrap();
    }
    app.fault = None;
    let s = app.started(0);
    let left = temporaries(&last);
    s.keys(&["q"]);
    s.wait_ended();
    assert_eq!(left, Vec::<PathBuf>::new(), "the start left the orphan");
}
