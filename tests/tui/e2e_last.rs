//! No lost work, end to end under tmux: a changed scenario is not quit without asking
//! (`n` keeps the application), the next start restores it from the state folder, and
//! `--fresh` starts from the default instead.

use crate::e2e_tui::Session;

#[test]
fn quit_asks_restart_restores_and_fresh_starts_from_the_default() {
    let d = tempfile::tempdir().unwrap();
    let env = format!(
        "NO_COLOR=1 XDG_STATE_HOME='{}'",
        d.path().join("st").display()
    );
    let Some(s) = Session::start("last", d.path(), 80, 24, &env, "") else {
        return;
    };
    s.wait_for("controls ──");
    s.keys(&["j", "j", "j", "l"]); // a/R 0.20 → 0.21
    s.wait_for("a/R     0.21");
    s.keys(&["q"]);
    s.wait_for("scenario changed, not saved: quit?");
    s.keys(&["n"]);
    let scr = s.wait_for("kept the scenario");
    assert!(
        scr.contains("a/R     0.21") && !scr.contains("quit?"),
        "{scr}"
    );
    s.keys(&["q"]);
    s.wait_for("quit?");
    s.quit_and_check_restored(&["y"], 0);
    let kept = std::fs::read_to_string(d.path().join("st/cempack/last.ron")).expect("kept");
    assert!(kept.contains("alpha: 0.21"), "{kept}");
    drop(s);
    // The next start restores it; unchanged since, `q` quits at once.
    let Some(s) = Session::start("last2", d.path(), 80, 24, &env, "") else {
        return;
    };
    let scr = s.wait_for("restored the last scenario");
    assert!(scr.contains("a/R     0.21"), "{scr}");
    s.quit_and_check_restored(&["q"], 0);
    drop(s);
    // `--fresh`: the default, whatever was kept.
    let Some(s) = Session::start("last3", d.path(), 80, 24, &env, "--fresh") else {
        return;
    };
    let scr = s.wait_for("controls ──");
    assert!(
        scr.contains("a/R     0.20") && !scr.contains("restored"),
        "{scr}"
    );
    // The export prompt names an absolute folder.
    s.keys(&["x"]);
    let scr = s.wait_for("export into");
    let line = scr.lines().find(|l| l.contains("export into")).unwrap();
    assert!(line.contains("export into /"), "{line}");
    s.quit_and_check_restored(&["Escape", "C-c"], 0);
}
