//! A reader that closes the pipe early (`cempack states | head -1`) must not make cempack
//! panic: it ends by SIGPIPE, like a Unix filter, with nothing on stderr.

use std::process::{Command, Stdio};

#[test]
fn closed_stdout_pipe_is_not_a_panic() {
    for args in [&["states"][..], &["states", "--json"][..]] {
        let mut child = Command::new(env!("CARGO_BIN_EXE_cempack"))
            .args(args)
            .stdout(Stdio::piped())
            .stderr(Stdio::piped())
            .spawn()
            .unwrap();
        // Close the read end before the child (which first loads every shipped state) writes.
        drop(child.stdout.take());
        let out = child.wait_with_output().unwrap();
        let err = String::from_utf8_lossy(&out.stderr);
        assert!(!err.contains("panicked"), "{args:?}: {err}");
        assert_ne!(out.status.code(), Some(101), "{args:?}: {err}");
        #[cfg(unix)]
        {
            use std::os::unix::process::ExitStatusExt;
            assert_eq!(
                out.status.signal(),
                Some(13),
                "{args:?}: {:?} {err}",
                out.status
            );
        }
    }
}
