//! The engine never depends on a user interface (STYLE.md, "Engine without UI"; issue 2):
//! every module of the library except `cli` and `tui` must be free of ratatui, crossterm
//! and clap, so that the TUI and the CLI stay thin clients of one engine API.

use std::path::{Path, PathBuf};

fn rust_files(dir: &Path, out: &mut Vec<PathBuf>) {
    for entry in std::fs::read_dir(dir).expect("read src/") {
        let p = entry.expect("dir entry").path();
        if p.is_dir() {
            rust_files(&p, out);
        } else if p.extension().is_some_and(|e| e == "rs") {
            out.push(p);
        }
    }
}

#[test]
fn engine_modules_do_not_import_ui_crates() {
    let src = Path::new(env!("CARGO_MANIFEST_DIR")).join("src");
    let mut files = Vec::new();
    rust_files(&src, &mut files);
    let clients = [
        src.join("cli"),
        src.join("tui"),
        src.join("cli.rs"),
        src.join("tui.rs"),
        src.join("main.rs"),
    ];
    let mut checked = 0;
    let mut offenders = Vec::new();
    for f in &files {
        if clients.iter().any(|c| f.starts_with(c)) {
            continue;
        }
        checked += 1;
        let text = std::fs::read_to_string(f).expect("read source");
        for (n, line) in text.lines().enumerate() {
            let l = line.trim_start();
            if l.starts_with("//") {
                continue;
            }
            for krate in ["ratatui", "crossterm", "clap"] {
                if l.contains(&format!("{krate}::")) || l.contains(&format!("use {krate}")) {
                    offenders.push(format!("{}:{}: {}", f.display(), n + 1, line.trim()));
                }
            }
        }
    }
    assert!(
        checked >= 5,
        "expected to scan the engine modules, scanned {checked}"
    );
    assert!(
        offenders.is_empty(),
        "engine imports a UI crate:\n{}",
        offenders.join("\n")
    );
}
