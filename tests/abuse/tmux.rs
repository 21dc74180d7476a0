//! The real binary in a detached tmux session: keys, resizes, the screen, and the process's
//! CPU time and resident memory from /proc. `.ci/run` installs tmux; without it the tests
//! skip, unless `CEMPACK_REQUIRE_TMUX=1` makes a missing tmux a failure.

use std::path::Path;
use std::process::Command;
use std::time::{Duration, Instant};

pub const BIN: &str = env!("CARGO_BIN_EXE_cempack");

const SECOND: Duration = Duration::from_secs(1);

/// Whether tmux can be run (see the module documentation).
pub use crate::tmux_check::available;

pub struct Session {
    socket: String,
    /// The application's process id (the pane runs it with `exec`).
    pub pid: u32,
}

impl Session {
    /// `cempack` (with `args`) in a w×h session in `dir`, with `env` (name, value) set; the
    /// pane stays after the process ends so that its exit status can be read.
    pub fn start(
        tag: &str,
        dir: &Path,
        w: u16,
        h: u16,
        env: &[(&str, &Path)],
        args: &str,
    ) -> Session {
        // A returning user: the first-start overlay was seen (its flag in the state
        // folder of `HOME`, or of `XDG_STATE_HOME` when given).
        let state = env
            .iter()
            .find(|(k, _)| *k == "XDG_STATE_HOME")
            .map(|(_, v)| v.to_path_buf())
            .or_else(|| {
                env.iter()
                    .find(|(k, _)| *k == "HOME")
                    .map(|(_, v)| v.join(".local/state"))
            });
        if let Some(state) = state {
            cempack::tui::io::welcome::remember(&state.join("cempack/welcomed")).unwrap();
        }
        let socket = format!("cempack-abuse-{}-{tag}", std::process::id());
        let exports: String = env
            .iter()
            .map(|(k, v)| format!("{k}='{}' ", v.display()))
            .collect();
        let script = format!("exec env {exports} TERM=xterm-256color '{BIN}' {args}");
        let tmux = |args: &[&str]| {
            let st = Command::new("tmux")
                .args(["-L", &socket, "-f", "/dev/null"])
                .args(args)
                .status()
                .expect("tmux runs");
            assert!(st.success(), "tmux {args:?} failed");
        };
        tmux(
            &[
                "new-session",
                "-d",
                "-s",
                "s",
                "-x",
                &w.to_string(),
                "-y",
                &h.to_string(),
                "-c",
            ]
            .into_iter()
            .chain([dir.to_str().unwrap(), "sleep 3600"])
            .collect::<Vec<_>>(),
        );
        tmux(&["set-option", "-t", "s", "remain-on-exit", "on"]);
        tmux(&["respawn-pane", "-k", "-t", "s", &script]);
        let mut s = Session { socket, pid: 0 };
        let pid = s.out(&["display-message", "-p", "-t", "s", "#{pane_pid}"]);
        s.pid = pid.trim().parse().expect("pane pid");
        s
    }

    fn out(&self, args: &[&str]) -> String {
        let o = Command::new("tmux")
            .args(["-L", &self.socket])
            .args(args)
            .output()
            .expect("tmux runs");
        String::from_utf8_lossy(&o.stdout).into_owned()
    }

    pub fn screen(&self) -> String {
        self.out(&["capture-pane", "-p", "-t", "s"])
    }

    /// Keys in tmux notation ("l", "Enter", "Escape"), several per call.
    pub fn keys(&self, keys: &[&str]) {
        let mut a = vec!["send-keys", "-t", "s"];
        a.extend_from_slice(keys);
        self.out(&a);
    }

    /// Literal text.
    pub fn text(&self, t: &str) {
        self.out(&["send-keys", "-t", "s", "-l", t]);
    }

    pub fn resize(&self, w: u16, h: u16) {
        self.out(&[
            "resize-window",
            "-t",
            "s",
            "-x",
            &w.to_string(),
            "-y",
            &h.to_string(),
        ]);
    }

    /// Whether the application still runs.
    pub fn alive(&self) -> bool {
        self.out(&["display-message", "-p", "-t", "s", "#{pane_dead}"])
            .trim()
            == "0"
    }

    /// Whether the application's process has ended: gone, or a zombie that tmux has not
    /// reaped yet (see [`Session::reaped_status`]), so its pane can still read as alive
    /// after the process ended.
    pub fn ended(&self) -> bool {
        stat_fields(self.pid).is_none_or(|f| f.first().is_some_and(|st| st == "Z"))
    }

    /// Wait for the process to end (bounded: a hang is a failure).
    pub fn wait_ended(&self) {
        let limit = crate::busy::bound(Duration::from_secs(20));
        let t = Instant::now();
        while !self.ended() {
            assert!(t.elapsed() < limit, "did not quit:\n{}", self.screen());
            std::thread::sleep(Duration::from_micros(200));
        }
    }

    /// The exit status tmux reports for the ended process, waiting up to `limit` for tmux
    /// to reap it; `None` when it has not by then.
    ///
    /// tmux can miss the SIGCHLD of the pane's process: seen, a pane marked dead with no
    /// status while its process stayed a zombie of the tmux server for minutes, until a
    /// second SIGCHLD made the server call waitpid(2) again. So while the process is an
    /// unreaped zombie, the server is sent SIGCHLD again (its handler only reaps).
    pub fn reaped_status(&self, limit: Duration) -> Option<i32> {
        let (t, mut nudged) = (Instant::now(), false);
        loop {
            if let Some(c) = self.exit_status() {
                return Some(c);
            }
            if t.elapsed() >= limit {
                return None;
            }
            // A second for tmux to reap it as it should, then a SIGCHLD each time round.
            if let Some(server) = self.zombie_parent().filter(|_| t.elapsed() > SECOND) {
                if !nudged {
                    eprintln!("tmux has not reaped the ended process: SIGCHLD sent again");
                    nudged = true;
                }
                // SAFETY: kill(2) has no memory preconditions; `server` is the parent of an
                // unreaped child, so it is alive and its pid not reused.
                unsafe { libc::kill(server, libc::SIGCHLD) };
            }
            std::thread::sleep(Duration::from_millis(100));
        }
    }

    /// The parent (the tmux server) of the application's process while that is a zombie.
    fn zombie_parent(&self) -> Option<i32> {
        let f = stat_fields(self.pid)?;
        (f.first()? == "Z").then(|| f.get(1)?.parse().ok())?
    }

    /// What tmux and /proc say of the application's end, for a failure's message: whether
    /// the pane is dead, its exit status or signal, and the process's state line.
    pub fn end_state(&self) -> String {
        let pane = self.out(&[
            "display-message",
            "-p",
            "-t",
            "s",
            "pane dead: #{pane_dead}, status: #{pane_dead_status}, signal: #{pane_dead_signal}",
        ]);
        let stat = std::fs::read_to_string(format!("/proc/{}/stat", self.pid))
            .unwrap_or_else(|_| "gone".into());
        format!("{}; process {}: {}", pane.trim(), self.pid, stat.trim())
    }

    /// The application's exit status once it has ended.
    pub fn exit_status(&self) -> Option<i32> {
        if self.alive() {
            return None;
        }
        self.out(&["display-message", "-p", "-t", "s", "#{pane_dead_status}"])
            .trim()
            .parse()
            .ok()
    }

    /// Poll until `pred(screen)`, or panic with the screen after `idle_limit` (on an idle
    /// machine; stretched on a busy one, [`crate::busy::bound`]).
    pub fn wait(&self, what: &str, idle_limit: Duration, pred: impl Fn(&str) -> bool) -> String {
        let (t, limit) = (Instant::now(), crate::busy::bound(idle_limit));
        loop {
            let s = self.screen();
            if pred(&s) {
                return s;
            }
            assert!(
                self.alive(),
                "the application ended while waiting for {what}:\n{s}"
            );
            assert!(
                t.elapsed() < limit,
                "timed out waiting for {what}; screen:\n{s}"
            );
            std::thread::sleep(Duration::from_millis(100));
        }
    }

    /// CPU time (user + system) of the application so far.
    pub fn cpu(&self) -> Duration {
        cpu_of(self.pid)
    }

    /// Resident memory of the application, bytes.
    pub fn rss(&self) -> u64 {
        let s = std::fs::read_to_string(format!("/proc/{}/status", self.pid)).unwrap();
        let kb: u64 = s
            .lines()
            .find_map(|l| l.strip_prefix("VmRSS:"))
            .and_then(|v| v.trim().trim_end_matches("kB").trim().parse().ok())
            .expect("VmRSS");
        kb * 1024
    }

    /// Wait until the application uses less than `fraction` of a core over `window`
    /// (measured on its CPU time, so other load on the machine does not count); returns
    /// that fraction. Panics after `idle_limit` (stretched on a busy machine,
    /// [`crate::busy::bound`]: the work left to finish runs slower there).
    pub fn idle(&self, fraction: f64, window: Duration, idle_limit: Duration) -> f64 {
        let (t, limit) = (Instant::now(), crate::busy::bound(idle_limit));
        loop {
            let (c0, w0) = (self.cpu(), Instant::now());
            std::thread::sleep(window);
            let used = (self.cpu() - c0).as_secs_f64() / w0.elapsed().as_secs_f64();
            if used < fraction {
                return used;
            }
            assert!(self.alive(), "the application ended:\n{}", self.screen());
            assert!(
                t.elapsed() < limit,
                "still using {:.1} % of a core after {limit:?}; screen:\n{}",
                100.0 * used,
                self.screen()
            );
        }
    }
}

impl Drop for Session {
    fn drop(&mut self) {
        let _ = Command::new("tmux")
            .args(["-L", &self.socket, "kill-server"])
            .status();
    }
}

/// CPU time (user + system) of process `pid`, from /proc/<pid>/stat (0 once it is gone).
pub fn cpu_of(pid: u32) -> Duration {
    let f = stat_fields(pid).unwrap_or_default();
    let tick = |i: usize| f.get(i).and_then(|x| x.parse::<u64>().ok()).unwrap_or(0);
    // SAFETY: sysconf has no preconditions.
    let hz = unsafe { libc::sysconf(libc::_SC_CLK_TCK) }.max(1) as f64;
    Duration::from_secs_f64((tick(11) + tick(12)) as f64 / hz)
}

/// The fields of /proc/<pid>/stat after the command name (in parentheses, which may hold
/// spaces): the state first, the parent's pid second, utime and stime the 12th and 13th;
/// `None` once the process is gone.
fn stat_fields(pid: u32) -> Option<Vec<String>> {
    let s = std::fs::read_to_string(format!("/proc/{pid}/stat")).ok()?;
    let (_, rest) = s.rsplit_once(')')?;
    Some(rest.split_whitespace().map(String::from).collect())
}
