//! Fault: a preset save killed mid-write. The save is simulated dying at two
//! instants through the debug-build hook `CEMPACK_TEST_FAULT` (the process aborts there,
//! so no destructor cleans up): half of the new text written to the temporary file, and
//! the whole new text synced but not yet renamed. Each time the target holds the old
//! preset byte for byte (or is still absent when there was none) — never a broken one — and
//! the next save without a fault writes the new preset. The TUI's `s` goes through the same
//! `preset::save`.

use crate::bad_input_support;
use bad_input_support::names_in;
use std::path::Path;
use std::process::{Command, Output};

const BIN: &str = env!("CARGO_BIN_EXE_cempack");

fn cempack(dir: &Path, fault: Option<&str>, args: &[&str]) -> Output {
    let mut c = Command::new(BIN);
    c.args(args)
        .current_dir(dir)
        .env_remove("CEMPACK_TEST_FAULT")
        .stdin(std::process::Stdio::null());
    if let Some(f) = fault {
        c.env("CEMPACK_TEST_FAULT", f);
    }
    c.output().expect("the binary runs")
}

/// A preset that differs from the default one in α (so old and new are told apart).
fn write_source(dir: &Path, name: &str, alpha: &str) {
    let src = Path::new(env!("CARGO_MANIFEST_DIR")).join("presets/default.ron");
    let text = std::fs::read_to_string(src).unwrap();
    assert!(
        text.contains("alpha: 0.2"),
        "default preset changed:\n{text}"
    );
    std::fs::write(
        dir.join(name),
        text.replace("alpha: 0.2", &format!("alpha: {alpha}")),
    )
    .unwrap();
}

/// `cempack preset save p.ron --from new.ron`, killed at `fault`.
fn killed_save(dir: &Path, fault: &str) {
    use std::os::unix::process::ExitStatusExt;
    let out = cempack(
        dir,
        Some(fault),
        &["preset", "save", "p.ron", "--from", "new.ron"],
    );
    assert_eq!(
        out.status.signal(),
        Some(6),
        "the save was not killed at the fault point: {out:?}"
    );
}

#[test]
fn killed_save_leaves_the_old_preset_then_a_clean_save_writes_the_new_one() {
    let d = tempfile::tempdir().unwrap();
    let dir = d.path();
    write_source(dir, "old.ron", "0.3");
    write_source(dir, "new.ron", "0.45");
    let ok = cempack(dir, None, &["preset", "save", "p.ron", "--from", "old.ron"]);
    assert!(ok.status.success(), "{ok:?}");
    let old = std::fs::read(dir.join("p.ron")).unwrap();
    assert!(String::from_utf8_lossy(&old).contains("alpha: 0.3"));
    let mut partials = vec![];
    for fault in ["save-mid-write", "save-before-rename"] {
        killed_save(dir, fault);
        assert_eq!(
            std::fs::read(dir.join("p.ron")).unwrap(),
            old,
            "{fault}: target changed"
        );
        let check = cempack(dir, None, &["preset", "check", "p.ron"]);
        assert!(check.status.success(), "{fault}: {check:?}");
        // The kill left an orphan temporary file (the save really was under way); no
        // reader looks at it, and the application's preset list ignores it.
        let orphans: Vec<String> = names_in(dir)
            .into_iter()
            .filter(|n| n.starts_with(".p.ron.") && n.ends_with(".tmp"))
            .collect();
        assert_eq!(orphans.len(), 1, "{fault}: {:?}", names_in(dir));
        partials.push((fault, std::fs::read(dir.join(&orphans[0])).unwrap()));
        std::fs::remove_file(dir.join(&orphans[0])).unwrap();
    }
    let out = cempack(dir, None, &["preset", "save", "p.ron", "--from", "new.ron"]);
    assert!(out.status.success(), "{out:?}");
    let new = std::fs::read_to_string(dir.join("p.ron")).unwrap();
    assert!(new.contains("alpha: 0.45"), "{new}");
    // What the killed saves had written: half of the new text, then all of it.
    let new = new.into_bytes();
    let (_, half) = &partials[0];
    assert!(
        !half.is_empty() && half.len() < new.len() && new.starts_with(half),
        "mid-write: {} of {} bytes, not a prefix",
        half.len(),
        new.len()
    );
    assert_eq!(partials[1].1, new, "before-rename: the full new text");
    assert_eq!(
        names_in(dir),
        ["new.ron", "old.ron", "p.ron"],
        "a clean save leaves no temporary file"
    );
}

#[test]
fn killed_first_save_leaves_no_preset_at_all() {
    let d = tempfile::tempdir().unwrap();
    let dir = d.path();
    write_source(dir, "new.ron", "0.45");
    for fault in ["save-mid-write", "save-before-rename"] {
        killed_save(dir, fault);
        assert!(
            !dir.join("p.ron").exists(),
            "{fault}: a preset appeared before the rename"
        );
    }
}

/// Set the modification time of `dir/name` to `secs` seconds ago.
fn age(dir: &Path, name: &str, secs: u64) {
    let f = std::fs::File::options()
        .write(true)
        .open(dir.join(name))
        .unwrap();
    let t = std::time::SystemTime::now() - std::time::Duration::from_secs(secs);
    f.set_modified(t).unwrap();
}

/// The orphan temporaries of p.ron (`.p.ron.<6 random>.tmp`) in `dir`, sorted.
fn orphans_of_p(dir: &Path) -> Vec<String> {
    names_in(dir)
        .into_iter()
        .filter(|n| n.starts_with(".p.ron.") && n.ends_with(".tmp") && n.len() == 17)
        .collect()
}

/// A user who killed a save does not want the litter forever: the next successful save of
/// the same preset removes its orphan once it is a minute old (`atomic::STALE_TMP_AGE`),
/// but not a younger one (it could be another process's save in progress), nor files of
/// other presets or of other shapes.
#[test]
fn next_save_removes_the_stale_orphan_of_a_killed_save_and_nothing_else() {
    let d = tempfile::tempdir().unwrap();
    let dir = d.path();
    write_source(dir, "new.ron", "0.45");
    killed_save(dir, "save-mid-write");
    let stale = orphans_of_p(dir);
    assert_eq!(stale.len(), 1, "{:?}", names_in(dir));
    age(dir, &stale[0], 120);
    killed_save(dir, "save-before-rename");
    let young: Vec<String> = orphans_of_p(dir)
        .into_iter()
        .filter(|n| *n != stale[0])
        .collect();
    assert_eq!(young.len(), 1, "{:?}", names_in(dir));
    // Old look-alikes that are not p.ron's temporaries: another preset's, the preset
    // "p.ron.x"'s, a wrong random part, and a directory of the right name.
    let decoys = [".q.ron.abcdef.tmp", ".p.ron.x.abcdef.tmp", ".p.ron.abc.tmp"];
    for n in decoys {
        std::fs::write(dir.join(n), "x").unwrap();
        age(dir, n, 3600);
    }
    std::fs::create_dir(dir.join(".p.ron.zzzzzz.tmp")).unwrap();
    let out = cempack(dir, None, &["preset", "save", "p.ron", "--from", "new.ron"]);
    assert!(out.status.success(), "{out:?}");
    assert!(!dir.join(&stale[0]).exists(), "stale orphan kept");
    assert!(
        dir.join(&young[0]).exists(),
        "a young temporary was removed"
    );
    for n in decoys.iter().chain(&[".p.ron.zzzzzz.tmp"]) {
        assert!(dir.join(n).exists(), "{n} removed");
    }
    // Once the other one is a minute old too, the next save removes it.
    age(dir, &young[0], 61);
    let out = cempack(dir, None, &["preset", "save", "p.ron", "--from", "new.ron"]);
    assert!(out.status.success(), "{out:?}");
    assert_eq!(
        orphans_of_p(dir),
        [".p.ron.zzzzzz.tmp"],
        "{:?}",
        names_in(dir)
    );
    assert!(
        std::fs::read_to_string(dir.join("p.ron"))
            .unwrap()
            .contains("alpha: 0.45")
    );
}
