//! Fault: the application's file writes killed mid-way. A preset save over a user preset
//! with a comment header (the `s` key) and an export folder (the `x` key) are run in a
//! child process (this test binary, re-run on this test alone) that aborts at the
//! debug-build hook `CEMPACK_TEST_FAULT`, as a kill would: half of the new text written to
//! the temporary file, then the whole text synced but not yet renamed. The old preset stays
//! byte for byte, no file of an export is ever half-written, and the next clean save writes
//! the new preset and removes the stale orphan of the killed one (the one atomic write of
//! `cempack::atomic`, whose cleaner knows every temporary file's name).

use cempack::scenario::{Report, Scenario};
use cempack::tui::io::export::{ExportJob, write};
use cempack::tui::io::presets;
use std::path::Path;
use std::process::Command;

/// Set in the child: which write to run (`save` or `export`).
const CHILD: &str = "CEMPACK_FAULT_CHILD";
/// Set in the child: the folder to write in.
const DIR: &str = "CEMPACK_FAULT_DIR";
/// This test's full name, to re-run it alone in the child.
const NAME: &str = "fault_files::killed_writes_of_the_application_leave_whole_files";

/// The scenario a write puts down: α tells old and new apart.
fn scenario(alpha: f64) -> Scenario {
    Scenario {
        morphology: cempack::network::Morphology::Bridging { alpha, h0_d: 0.01 },
        ..Scenario::default()
    }
}

/// An export of the new scenario (α = 0.45) into a new folder under `dir`.
fn export_job(dir: &Path) -> ExportJob {
    ExportJob {
        parent: dir.to_path_buf(),
        scenario: scenario(0.45),
        description: "new".into(),
        report: Some(Report {
            notes: vec!["a note".into()],
            ..Report::default()
        }),
        picture: "z(h)".into(),
        data: vec![("z_of_h.csv".into(), "h [d],z [1]\n0,4.5\n".into())],
        figure: None,
        ..ExportJob::default()
    }
}

/// What the child writes: the new preset (α = 0.45) or an export of it.
fn child(what: &str, dir: &Path) {
    match what {
        "save" => presets::save(&dir.join("mine.ron"), &scenario(0.45), "new").unwrap(),
        "export" => {
            write(&export_job(dir)).unwrap();
        }
        other => panic!("unknown child write {other}"),
    }
}

/// Run `what` in a child killed at `fault`; true if it died there (signal 6).
fn killed(what: &str, dir: &Path, fault: &str) -> bool {
    use std::os::unix::process::ExitStatusExt;
    let out = Command::new(std::env::current_exe().unwrap())
        .args(["--exact", NAME, "--test-threads=1"])
        .env(CHILD, what)
        .env(DIR, dir)
        .env("CEMPACK_TEST_FAULT", fault)
        .output()
        .expect("the test binary runs");
    out.status.signal() == Some(6)
}

fn names_in(dir: &Path) -> Vec<String> {
    let mut v: Vec<String> = std::fs::read_dir(dir)
        .unwrap()
        .map(|e| e.unwrap().file_name().to_string_lossy().into_owned())
        .collect();
    v.sort();
    v
}

/// Set the modification time of `p` to two minutes ago (older than `STALE_TMP_AGE`).
fn age(p: &Path) {
    let f = std::fs::File::options().write(true).open(p).unwrap();
    f.set_modified(std::time::SystemTime::now() - std::time::Duration::from_secs(120))
        .unwrap();
}

#[test]
fn killed_writes_of_the_application_leave_whole_files() {
    if let (Ok(what), Ok(dir)) = (std::env::var(CHILD), std::env::var(DIR)) {
        return child(&what, Path::new(&dir));
    }
    let d = tempfile::tempdir().unwrap();
    let dir = d.path();
    let path = dir.join("mine.ron");
    presets::save(&path, &scenario(0.3), "old").unwrap();
    let text = std::fs::read_to_string(&path).unwrap();
    std::fs::write(&path, format!("// my notes\n{text}")).unwrap();
    let old = std::fs::read(&path).unwrap();
    for fault in ["save-mid-write", "save-before-rename"] {
        assert!(
            killed("save", dir, fault),
            "{fault}: the save was not killed"
        );
        assert_eq!(
            std::fs::read(&path).unwrap(),
            old,
            "{fault}: target changed"
        );
        assert_eq!(presets::load(&path).unwrap(), scenario(0.3), "{fault}");
        let orphans: Vec<String> = names_in(dir)
            .into_iter()
            .filter(|n| n.starts_with(".mine.ron.") && n.ends_with(".tmp"))
            .collect();
        assert_eq!(orphans.len(), 1, "{fault}: {:?}", names_in(dir));
        if fault == "save-mid-write" {
            std::fs::remove_file(dir.join(&orphans[0])).unwrap();
        } else {
            age(&dir.join(&orphans[0]));
        }
    }
    // The clean save: the new preset with the header kept, the stale orphan removed.
    presets::save(&path, &scenario(0.45), "new").unwrap();
    let new = std::fs::read_to_string(&path).unwrap();
    assert!(new.starts_with("// my notes\n"), "{new}");
    assert_eq!(presets::load(&path).unwrap(), scenario(0.45));
    assert_eq!(names_in(dir), ["mine.ron"], "the orphan is gone");
    // An export killed while writing its first file: that file is absent, never half-written.
    let out = dir.join("out");
    std::fs::create_dir(&out).unwrap();
    for fault in ["save-mid-write", "save-before-rename"] {
        assert!(
            killed("export", &out, fault),
            "{fault}: the export was not killed"
        );
    }
    for folder in names_in(&out) {
        let files = names_in(&out.join(&folder));
        assert!(
            files
                .iter()
                .all(|f| f.starts_with('.') && f.ends_with(".tmp")),
            "{folder}: {files:?}"
        );
    }
    // A clean export writes every file whole.
    let (job_dir, missing) = write(&export_job(&out)).unwrap();
    assert!(missing.contains("no SVG"), "{missing}");
    let report: serde_json::Value =
        serde_json::from_str(&std::fs::read_to_string(job_dir.join("report.json")).unwrap())
            .unwrap();
    assert_eq!(report["notes"][0], "a note");
    assert_eq!(
        presets::load(&job_dir.join("preset.ron")).unwrap(),
        scenario(0.45)
    );
    assert_eq!(
        names_in(&job_dir),
        [
            "handout.html",
            "handout.md",
            "preset.ron",
            "report.csv",
            "report.json",
            "z_of_h.csv"
        ]
    );
}
