//! End-to-end sessions of the real binary under tmux: start, move sliders, switch
//! morphology, save and reload a preset, resize, quit — and the terminal is restored
//! (shell back on the normal screen, `stty` not raw). Every wait polls capture-pane for
//! text with a deadline; nothing sleeps blindly. `.ci/run` installs tmux.

use std::path::Path;
use std::process::Command;
use std::time::{Duration, Instant};

const BIN: &str = env!("CARGO_BIN_EXE_cempack");
/// How long one wait may take on an idle machine (stretched on a busy one,
/// [`crate::busy::bound`]): the binary starts in milliseconds and a full result takes about a
/// second, so only a hang or a missing screen trips it.
const DEADLINE: Duration = Duration::from_secs(20);

use crate::tmux_check::available as tmux_available;

pub(crate) struct Session {
    socket: String,
    name: String,
}

impl Session {
    /// Start `cmd` (a shell command line) in a detached w×h tmux session in `dir`.
    /// After the app exits the shell prints its exit status and the tty modes, then waits.
    /// `None` (test skipped, reason printed) when tmux is not installed, unless
    /// `CEMPACK_REQUIRE_TMUX=1`, which makes a missing tmux a failure.
    /// A returning user's start: the first-start overlay was seen (its flag is written
    /// in the state folder the session uses: `env`'s `XDG_STATE_HOME`, else the test's).
    pub(crate) fn start(
        tag: &str,
        dir: &Path,
        w: u16,
        h: u16,
        env: &str,
        args: &str,
    ) -> Option<Session> {
        let state = env
            .split_whitespace()
            .find_map(|kv| kv.strip_prefix("XDG_STATE_HOME="))
            .map(|v| std::path::PathBuf::from(v.trim_matches('\'')))
            .unwrap_or_else(|| dir.join(".state"));
        cempack::tui::io::welcome::remember(&state.join("cempack/welcomed")).unwrap();
        Session::first_start(tag, dir, w, h, env, args)
    }

    /// [`Session::start`] as on the very first start: no flag, the overlay shows.
    pub(crate) fn first_start(
        tag: &str,
        dir: &Path,
        w: u16,
        h: u16,
        env: &str,
        args: &str,
    ) -> Option<Session> {
        if !tmux_available() {
            return None;
        }
        let socket = format!("cempack-e2e-{}-{tag}", std::process::id());
        let name = "s".to_string();
        // The state folder is the test's own (the last scenario is kept there), unless
        // `env` names another.
        let state = dir.join(".state");
        let script = format!(
            "XDG_STATE_HOME='{}' {env} '{BIN}' {args}; echo EXIT=$?; stty -a | tr ' ;' '\\n\\n' | grep -x -e icanon -e -icanon -e echo -e -echo | tr '\\n' ' '; echo; sleep 600",
            state.display()
        );
        let st = Command::new("tmux")
            .args([
                "-L",
                &socket,
                "-f",
                "/dev/null",
                "new-session",
                "-d",
                "-s",
                &name,
            ])
            .args(["-x", &w.to_string(), "-y", &h.to_string(), "-c"])
            .arg(dir)
            .arg(script)
            .status()
            .expect("tmux runs");
        assert!(st.success(), "tmux new-session failed");
        Some(Session { socket, name })
    }
    fn tmux(&self, args: &[&str]) -> String {
        let out = Command::new("tmux")
            .args(["-L", &self.socket])
            .args(args)
            .output()
            .expect("tmux runs");
        String::from_utf8_lossy(&out.stdout).into_owned()
    }
    pub(crate) fn screen(&self) -> String {
        self.tmux(&["capture-pane", "-p", "-t", &self.name])
    }
    /// Send keys in tmux notation (e.g. "l", "Enter", "C-c").
    pub(crate) fn keys(&self, keys: &[&str]) {
        for k in keys {
            self.tmux(&["send-keys", "-t", &self.name, k]);
        }
    }
    /// Type literal text.
    fn text(&self, t: &str) {
        self.tmux(&["send-keys", "-t", &self.name, "-l", t]);
    }
    /// Poll until `pred(screen)` holds; panic with the last screen at the deadline. The
    /// screen returned is settled where it can be: a frame reaches the terminal in pieces,
    /// so a capture can hold the awaited text and only half of the rest; up to a few more
    /// captures are taken until two agree (a screen that keeps moving, a spinner, returns
    /// the last one).
    pub(crate) fn wait(&self, what: &str, pred: impl Fn(&str) -> bool) -> String {
        let (t, limit) = (Instant::now(), crate::busy::bound(DEADLINE));
        loop {
            let mut s = self.screen();
            if pred(&s) {
                for _ in 0..5 {
                    std::thread::sleep(Duration::from_millis(30));
                    let again = self.screen();
                    if !pred(&again) {
                        break;
                    }
                    if again == s {
                        return s;
                    }
                    s = again;
                }
                if pred(&s) {
                    return s;
                }
                continue;
            }
            assert!(
                t.elapsed() < limit,
                "timed out waiting for {what} ({limit:?}); screen:\n{s}"
            );
            std::thread::sleep(Duration::from_millis(40));
        }
    }
    pub(crate) fn wait_for(&self, text: &str) -> String {
        self.wait(text, |s| s.contains(text))
    }
    /// Resize the window to w×h and wait for `text`.
    fn resize_and_wait(&self, w: u16, h: u16, text: &str) -> String {
        let (w, h) = (w.to_string(), h.to_string());
        self.tmux(&["resize-window", "-t", &self.name, "-x", &w, "-y", &h]);
        self.wait_for(text)
    }
    /// Quit with `keys` and check that the terminal was restored.
    pub(crate) fn quit_and_check_restored(&self, keys: &[&str], status: i32) {
        self.keys(keys);
        let s = self.wait_for("EXIT=");
        assert!(s.contains(&format!("EXIT={status}")), "exit status:\n{s}");
        let s = self.wait("tty modes", |s| s.contains("icanon"));
        assert!(
            s.contains(" icanon") || s.lines().any(|l| l.starts_with("icanon")),
            "terminal left in raw mode:\n{s}"
        );
        assert!(
            !s.contains("-icanon") && !s.contains("-echo"),
            "raw mode left on:\n{s}"
        );
        assert!(
            !s.contains("controls ──"),
            "alternate screen not left:\n{s}"
        );
    }
}

impl Drop for Session {
    fn drop(&mut self) {
        let _ = Command::new("tmux")
            .args(["-L", &self.socket, "kill-server"])
            .status();
    }
}

fn control_line<'a>(screen: &'a str, label: &str) -> &'a str {
    screen
        .lines()
        .find(|l| l.contains(&format!(" {label} ")))
        .unwrap_or_else(|| panic!("no {label} row:\n{screen}"))
}

#[test]
fn sliders_morphology_and_quit_restore_the_terminal() {
    let d = tempfile::tempdir().unwrap();
    let Some(s) = Session::start("sliders", d.path(), 80, 24, "NO_COLOR=1", "") else {
        return;
    };
    s.wait_for("controls ──");
    // Select a/R (state, samples, morph, a/R) and raise it by three fine steps.
    s.keys(&["j", "j", "j", "l", "l", "Right"]);
    let scr = s.wait("a/R = 0.23", |x| x.contains("a/R     0.23"));
    assert!(
        control_line(&scr, "a/R").contains('▶'),
        "a/R selected:\n{scr}"
    );
    // Coarse steps (grid of 0.05) with '+' and PgUp: 0.23 → 0.30 → 0.35.
    s.keys(&["+", "PPage"]);
    s.wait("a/R = 0.35", |x| x.contains("a/R     0.35"));
    s.keys(&["m"]);
    let scr = s.wait_for("coating");
    assert!(
        scr.contains("Δ/R") && !scr.contains("a/R     "),
        "coating sliders:\n{scr}"
    );
    s.keys(&["m"]);
    s.wait("bridging restored", |x| {
        x.contains("bridging") && x.contains("a/R     0.35")
    });
    // Help overlay from the keymap table, then close it.
    s.keys(&["?"]);
    s.wait_for("help — ? or Esc to close");
    s.keys(&["Escape"]);
    s.wait("help closed", |x| !x.contains("help — ?"));
    // The scenario changed: `q` asks first.
    s.keys(&["q"]);
    s.wait_for("quit?");
    s.quit_and_check_restored(&["y"], 0);
}

#[test]
fn save_and_reload_a_preset() {
    let d = tempfile::tempdir().unwrap();
    let Some(s) = Session::start("presets", d.path(), 80, 24, "", "--preset-dir presets") else {
        return;
    };
    s.wait_for("controls ──");
    s.keys(&["j", "j", "j", "j", "l", "l"]); // h0/d 0.010 → 0.012
    s.wait_for("h0/d    0.012");
    s.keys(&["s"]);
    s.wait_for("save as my-scenario");
    // The pre-filled name is selected: typing replaces it.
    s.text("e2e-one");
    s.keys(&["Enter"]);
    s.wait_for("saved presets/e2e-one.ron");
    let saved = d.path().join("presets/e2e-one.ron");
    let text = std::fs::read_to_string(&saved).expect("preset written");
    assert!(text.contains("h0_d: 0.012"), "{text}");
    // Move away, then open the preset again.
    s.keys(&["End"]);
    s.wait_for("h0/d    0.200");
    // Changed since the save: `o` asks first.
    s.keys(&["o"]);
    s.wait_for("open another?");
    s.keys(&["y"]);
    s.wait_for("e2e-one.ron");
    s.keys(&["Enter"]);
    let scr = s.wait_for("opened presets/e2e-one.ron");
    assert!(
        scr.contains("h0/d    0.012") && scr.contains("preset e2e-one"),
        "{scr}"
    );
    s.quit_and_check_restored(&["C-c"], 0);
}

#[test]
fn resize_to_too_small_and_back_then_ctrl_c() {
    let d = tempfile::tempdir().unwrap();
    let Some(s) = Session::start("resize", d.path(), 80, 24, "", "") else {
        return;
    };
    s.wait_for("controls ──");
    s.resize_and_wait(60, 20, "Terminal too small");
    let scr = s.resize_and_wait(100, 30, "controls ──");
    assert!(!scr.contains("too small"));
    s.quit_and_check_restored(&["C-c"], 0);
}

#[test]
fn worker_panic_is_shown_and_ui_panic_restores_the_terminal() {
    let d = tempfile::tempdir().unwrap();
    // Test-only hook: the engine panics inside the worker on every evaluation.
    let Some(s) = Session::start("wpanic", d.path(), 80, 24, "CEMPACK_TEST_PANIC=worker", "")
    else {
        return;
    };
    s.wait_for("engine panicked");
    s.keys(&["j", "j", "j", "l"]);
    s.wait_for("a/R     0.21"); // the UI still responds
    s.keys(&["q"]);
    s.wait_for("quit?");
    s.quit_and_check_restored(&["y"], 0);
    drop(s);
    // A panic on the UI thread: the hook restores the terminal before the message.
    let Some(s) = Session::start("uipanic", d.path(), 80, 24, "CEMPACK_TEST_PANIC=ui", "") else {
        return;
    };
    s.wait_for("controls ──");
    s.quit_and_check_restored(&["x"], 101);
}

#[test]
fn preset_option_opens_that_preset_and_bad_presets_fail_with_place() {
    let d = tempfile::tempdir().unwrap();
    let src = Path::new(env!("CARGO_MANIFEST_DIR")).join("presets/default.ron");
    let text = std::fs::read_to_string(src)
        .unwrap()
        .replace("alpha: 0.2", "alpha: 0.35");
    std::fs::write(d.path().join("mine.ron"), text).unwrap();
    let Some(s) = Session::start("preset", d.path(), 80, 24, "", "--preset mine.ron") else {
        return;
    };
    let scr = s.wait_for("controls ──");
    assert!(
        scr.contains("a/R     0.35") && scr.contains("preset mine"),
        "{scr}"
    );
    s.quit_and_check_restored(&["q"], 0);
    // Without a terminal, a bad preset is a one-line error with file:line:col, exit 2.
    std::fs::write(
        d.path().join("bad.ron"),
        "(version: 1, scenario: (nope: 1))",
    )
    .unwrap();
    let out = Command::new(BIN)
        .current_dir(d.path())
        .args(["--preset", "bad.ron"])
        .output()
        .unwrap();
    assert_eq!(out.status.code(), Some(2));
    let err = String::from_utf8_lossy(&out.stderr);
    assert!(
        err.starts_with("error: bad.ron:1:") && err.lines().count() == 1,
        "{err}"
    );
}

#[test]
fn no_tty_prints_a_headless_solve_and_a_hint() {
    let out = Command::new(BIN).output().unwrap();
    assert_eq!(out.status.code(), Some(0));
    let s = String::from_utf8_lossy(&out.stdout);
    assert!(s.contains("level inst") && s.contains("level full"), "{s}");
    assert!(s.contains("hint: stdout is not a terminal"), "{s}");
}

/// TERM=dumb has no cursor addressing: no application, but the headless solve and a hint
/// saying why, exit 0, and the terminal never left cooked mode.
#[test]
fn term_dumb_prints_a_headless_solve_and_says_why() {
    let d = tempfile::tempdir().unwrap();
    let Some(s) = Session::start("dumb", d.path(), 100, 40, "TERM=dumb", "") else {
        return;
    };
    let scr = s.wait_for("hint: TERM=dumb");
    assert!(scr.contains("level full"), "{scr}");
    s.quit_and_check_restored(&[], 0);
}

/// Started in a 20×5 terminal: the too-small notice (no panic, no garbled layout), the
/// application appears when the window grows, and q still quits from the notice.
#[test]
fn tiny_20x5_terminal_shows_the_notice_and_still_quits() {
    let d = tempfile::tempdir().unwrap();
    let Some(s) = Session::start("tiny", d.path(), 20, 5, "", "") else {
        return;
    };
    s.wait_for("Terminal too small");
    s.resize_and_wait(80, 24, "controls ──");
    s.resize_and_wait(20, 5, "Terminal too small");
    s.quit_and_check_restored(&["q"], 0);
}

/// A save the user asks for that cannot happen (here `presets` is a file, so the directory
/// cannot be made): the error is shown in the status line with the path, nothing is
/// written, and the application keeps responding.
#[test]
fn failed_preset_save_is_shown_and_the_app_keeps_responding() {
    let d = tempfile::tempdir().unwrap();
    std::fs::write(d.path().join("presets"), "not a directory").unwrap();
    let Some(s) = Session::start("savefail", d.path(), 100, 24, "", "--preset-dir presets") else {
        return;
    };
    s.wait_for("controls ──");
    s.keys(&["s"]);
    s.wait_for("save as my-scenario");
    s.keys(&["Enter"]);
    let scr = s.wait("save error", |x| {
        x.contains("presets:") && (x.contains("exists") || x.contains("directory"))
    });
    assert!(!scr.contains("saved presets/"), "{scr}");
    s.keys(&["j", "j", "j", "l"]);
    s.wait_for("a/R     0.21");
    s.quit_and_check_restored(&["q", "y"], 0);
    assert_eq!(
        std::fs::read_to_string(d.path().join("presets")).unwrap(),
        "not a directory"
    );
}

/// A value typed with a decimal comma: `1,5` for G_c is 1.5 GPa (not 15); the pre-filled
/// text is replaced by typing.
#[test]
fn a_typed_value_with_a_comma_is_read_as_a_decimal() {
    let d = tempfile::tempdir().unwrap();
    let Some(s) = Session::start("comma", d.path(), 80, 24, "", "") else {
        return;
    };
    s.wait_for("controls ──");
    s.keys(&["j", "j", "j", "j", "j", "Enter"]); // G_c GPa
    s.wait_for("G_c GPa = 3.55");
    s.text("1,5");
    s.keys(&["Enter"]);
    let scr = s.wait_for("G_c GPa 1.50");
    assert!(!scr.contains("G_c GPa 15"), "{scr}");
    s.quit_and_check_restored(&["q", "y"], 0);
}

/// The shipped presets are offered (read-only, marked) from a directory without any, and
/// one of them opens.
#[test]
fn shipped_presets_open_from_any_directory() {
    let d = tempfile::tempdir().unwrap();
    let Some(s) = Session::start("shipped", d.path(), 80, 24, "", "--preset-dir mine") else {
        return;
    };
    s.wait_for("controls ──");
    s.keys(&["o"]);
    s.wait_for("default.ron  shipped, read-only");
    s.keys(&["j", "Enter"]);
    let scr = s.wait_for("opened c0-zero-state4.ron (shipped)");
    assert!(scr.contains("preset c0-zero-state4"), "{scr}");
    s.quit_and_check_restored(&["q"], 0);
    assert!(!d.path().join("presets").exists() && !d.path().join("mine").exists());
}

/// The explain pane: `i` on a control shows its catalogue entry; `v` moves the cursor to
/// the results, and `i` there explains the value under it with its level.
#[test]
fn the_explain_pane_for_a_control_and_for_a_result() {
    let d = tempfile::tempdir().unwrap();
    let Some(s) = Session::start("explain", d.path(), 80, 24, "NO_COLOR=1", "") else {
        return;
    };
    s.wait_for("controls ──");
    s.keys(&["j", "j", "j", "j", "i"]); // h0/d
    let scr = s.wait_for("h0/d — i or Esc to close");
    assert!(
        scr.contains("bonding range") && scr.contains("[0, 0.2]"),
        "{scr}"
    );
    s.keys(&["Escape"]);
    s.wait("pane closed", |x| !x.contains("i or Esc to close"));
    // Results: ↓ walks the cells in reading order (z, z*, x1, S, ⟨kn⟩, ⟨kt⟩, K), then
    // K's pane once the solve has given it.
    s.keys(&["v", "j", "j", "j", "j", "j", "j"]);
    // Every level final (the header says so): K itself is solved, not only its Voigt row.
    s.wait("K solved", |x| {
        x.lines().next().is_some_and(|l| l.contains(" final"))
            && x.lines().any(|l| l.contains(" K ") && l.contains("MPa"))
    });
    s.keys(&["i"]);
    let scr = s.wait_for("K — i or Esc to close");
    assert!(
        scr.contains("(bulk_pa)") && scr.contains("bulk modulus"),
        "{scr}"
    );
    assert!(
        scr.contains("MPa ·"),
        "the value with its unit and level:\n{scr}"
    );
    s.keys(&["Escape", "v"]);
    s.quit_and_check_restored(&["q"], 0);
}

/// Compare: `p` pins the scenario, a change shows what differs in the title and Δ % in
/// the results; `P` clears the baseline.
#[test]
fn pin_change_and_see_the_differences() {
    let d = tempfile::tempdir().unwrap();
    let Some(s) = Session::start("compare", d.path(), 80, 24, "NO_COLOR=1", "") else {
        return;
    };
    s.wait_for("levels inst ✓");
    s.keys(&["p"]);
    s.wait_for("pinned: same scenario");
    s.keys(&["j", "j", "j", "j", "l", "l", "l", "l", "l"]); // h0/d 0.010 → 0.015
    s.wait_for("pinned: h0/d 0.015 vs 0.010");
    // The coordination rises with the bonding range: once this scenario's z has come
    // (a stale row shows `Δ …`), its Δ is positive.
    let scr = s.wait("z compared", |x| {
        x.lines()
            .any(|l| l.contains("(bonds)") && l.contains("z ") && l.contains("%"))
    });
    let z_row = scr.lines().find(|l| l.contains("(bonds)")).unwrap();
    assert!(z_row.contains('+'), "z rises with h0: {z_row}");
    s.keys(&["P"]);
    s.wait("baseline cleared", |x| !x.contains("pinned:"));
    s.quit_and_check_restored(&["q", "y"], 0);
}

/// The sensitivity column fills in once the levels are solved (a signed slope beside
/// a/R in the controls panel, the first 33 columns at 80×24), and the sensitivity
/// picture ranks the sliders with their K and G slopes.
#[test]
fn the_sensitivity_column_fills_in_and_the_picture_ranks_the_sliders() {
    let d = tempfile::tempdir().unwrap();
    let Some(s) = Session::start("sensitivity", d.path(), 80, 24, "NO_COLOR=1", "") else {
        return;
    };
    // The last word of the controls panel's a/R row, once the screen has one.
    let slope = |x: &str| -> Option<String> {
        let row = x.lines().find(|l| l.contains(" a/R "))?;
        let panel: String = row.chars().take(33).collect();
        panel.trim_end().rsplit(' ').next().map(str::to_string)
    };
    let scr = s.wait("a/R slope", |x| {
        slope(x).is_some_and(|w| w.starts_with('+') && w.parse::<f64>().is_ok())
    });
    // The moduli rise with the bond radius: d ln K/d ln α > 0 (checked above), and the
    // column's header names the quantity.
    assert!(scr.contains("dlnK/dlnx"), "{scr}");
    // The sensitivity picture is the last but one: two steps back from the first.
    s.keys(&["BTab", "BTab"]);
    let scr = s.wait_for("d lnK (▀) and d lnG (▄) per d ln x");
    s.wait("every slider ranked", |x| {
        x.lines()
            .filter(|l| l.contains("  K ") && l.contains(" G "))
            .count()
            >= 4
    });
    let _ = scr;
    s.quit_and_check_restored(&["q"], 0);
}
