//! Whether tmux can be run, for the test binaries that drive the real application in tmux
//! sessions. `.ci/run` installs tmux; without it those tests skip with a message, unless
//! `CEMPACK_REQUIRE_TMUX=1` makes a missing tmux a failure.

use std::process::Command;

/// Whether tmux can be run; prints why a test is skipped when not, and panics instead
/// when `CEMPACK_REQUIRE_TMUX=1` (CI, where tmux is installed).
pub fn available() -> bool {
    let ok = Command::new("tmux")
        .arg("-V")
        .output()
        .is_ok_and(|o| o.status.success());
    if !ok {
        assert!(
            std::env::var("CEMPACK_REQUIRE_TMUX").as_deref() != Ok("1"),
            "tmux is required (CEMPACK_REQUIRE_TMUX=1) but cannot be run"
        );
        eprintln!("skipped: tmux is not installed (set CEMPACK_REQUIRE_TMUX=1 to fail instead)");
    }
    ok
}
