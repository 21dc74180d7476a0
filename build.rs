//! Records the source commit the program is built from as `CEMPACK_COMMIT` (what
//! `cempack --version` and every output's provenance print): `$CEMPACK_COMMIT` when it is
//! set at build time (a build from a source archive), else `git rev-parse HEAD`, else
//! `unknown`. The commit is HEAD's: uncommitted changes are not recorded.

use std::process::Command;

fn git(args: &[&str]) -> Option<String> {
    let out = Command::new("git").args(args).output().ok()?;
    if !out.status.success() {
        return None;
    }
    let s = String::from_utf8(out.stdout).ok()?.trim().to_string();
    (!s.is_empty()).then_some(s)
}

/// Rerun when `path` changes; a path that does not exist is not watched (cargo would rerun
/// on every build).
fn watch(path: &str) {
    if std::path::Path::new(path).exists() {
        println!("cargo:rerun-if-changed={path}");
    }
}

fn main() {
    println!("cargo:rerun-if-env-changed=CEMPACK_COMMIT");
    println!("cargo:rerun-if-changed=build.rs");
    let given = std::env::var("CEMPACK_COMMIT")
        .ok()
        .map(|s| s.trim().to_string())
        .filter(|s| !s.is_empty());
    let commit = match given {
        Some(c) => c,
        None => {
            // Rebuild when HEAD moves: HEAD itself, the branch it points to, packed refs.
            for p in ["HEAD", "packed-refs"] {
                if let Some(path) = git(&["rev-parse", "--git-path", p]) {
                    watch(&path);
                }
            }
            if let Some(r) = git(&["symbolic-ref", "-q", "HEAD"])
                && let Some(path) = git(&["rev-parse", "--git-path", &r])
            {
                watch(&path);
            }
            git(&["rev-parse", "HEAD"])
                .filter(|c| c.len() == 40 && c.bytes().all(|b| b.is_ascii_hexdigit()))
                .unwrap_or_else(|| "unknown".into())
        }
    };
    println!("cargo:rustc-env=CEMPACK_COMMIT={commit}");
}
