//! The engine never depends on a user interface: the engine crate (`crates/engine`) cannot
//! name the application's crates (its manifest does not list them); on top of that its
//! sources must be free of ratatui, crossterm and clap, and must not print (no `println!`,
//! `eprintln!`, indicatif), so that the TUI and the CLI stay thin clients of one engine API;
//! every module of either crate imports only what ARCHITECTURE.md's table allows it.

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

/// The engine crate's sources.
fn engine_src() -> PathBuf {
    Path::new(env!("CARGO_MANIFEST_DIR")).join("crates/engine/src")
}

/// The application's sources (the top-level package).
fn app_src() -> PathBuf {
    Path::new(env!("CARGO_MANIFEST_DIR")).join("src")
}

/// Every line of the engine crate's sources, comments skipped, as (file, line number, line).
fn engine_lines() -> Vec<(PathBuf, usize, String)> {
    let mut files = Vec::new();
    rust_files(&engine_src(), &mut files);
    let mut lines = Vec::new();
    for f in &files {
        let text = std::fs::read_to_string(f).expect("read source");
        for (n, line) in text.lines().enumerate() {
            if !line.trim_start().starts_with("//") {
                lines.push((f.clone(), n + 1, line.to_string()));
            }
        }
    }
    lines
}

/// The engine lines containing one of `needles`, as `file:line: text`.
fn engine_lines_with(needles: &[String]) -> Vec<String> {
    let lines = engine_lines();
    let files: std::collections::HashSet<&PathBuf> = lines.iter().map(|(f, _, _)| f).collect();
    assert!(
        files.len() >= 5,
        "expected to scan the engine modules, scanned {}",
        files.len()
    );
    lines
        .iter()
        .filter(|(_, _, l)| needles.iter().any(|n| l.contains(n.as_str())))
        .map(|(f, n, l)| format!("{}:{n}: {}", f.display(), l.trim()))
        .collect()
}

#[test]
fn engine_modules_do_not_import_ui_crates() {
    let needles: Vec<String> = ["ratatui", "crossterm", "clap"]
        .iter()
        .flat_map(|k| [format!("{k}::"), format!("use {k}")])
        .collect();
    let offenders = engine_lines_with(&needles);
    assert!(
        offenders.is_empty(),
        "engine imports a UI crate:\n{}",
        offenders.join("\n")
    );
}

/// The engine never writes to the terminal: long computations (the DEM assembly) report
/// progress to an observer the caller passes, and the binary draws the bar (indicatif).
#[test]
fn engine_modules_do_not_print_or_draw_progress_bars() {
    let needles: Vec<String> = [
        "indicatif",
        "println!",
        "print!(",
        "eprint!(",
        "dbg!(",
        "std::io::stdout",
        "std::io::stderr",
    ]
    .iter()
    .map(|s| s.to_string())
    .collect();
    let offenders = engine_lines_with(&needles);
    assert!(
        offenders.is_empty(),
        "engine module prints to the terminal:\n{}",
        offenders.join("\n")
    );
}

/// The module table of ARCHITECTURE.md: module → the crate modules it may import.
fn allowed_imports() -> Vec<(String, Vec<String>)> {
    let doc =
        std::fs::read_to_string(Path::new(env!("CARGO_MANIFEST_DIR")).join("ARCHITECTURE.md"))
            .expect("read ARCHITECTURE.md");
    let mut rows = Vec::new();
    for line in doc.lines() {
        let cells: Vec<&str> = line.split('|').map(str::trim).collect();
        // | `module` | role | may import |
        if cells.len() < 5 || !cells[1].starts_with('`') {
            continue;
        }
        let name = cells[1].trim_matches('`').to_string();
        let allowed = cells[3]
            .split(',')
            .map(|s| s.trim().trim_matches('`').to_string())
            .filter(|s| !s.is_empty() && s != "—")
            .collect();
        rows.push((name, allowed));
    }
    rows
}

/// The top-level names of a `{a, b::c, d::{e}}` group (after its `{`), or `None` if the
/// group does not close in `g`.
fn group_names(g: &str) -> Option<Vec<String>> {
    let (mut depth, mut start, mut names) = (0, true, Vec::new());
    for (k, c) in g.char_indices() {
        match c {
            '{' => depth += 1,
            '}' if depth == 0 => return Some(names),
            '}' => depth -= 1,
            ',' if depth == 0 => start = true,
            c if start && depth == 0 && (c.is_alphanumeric() || c == '_') => {
                names.push(ident(&g[k..]));
                start = false;
            }
            _ => {}
        }
    }
    None
}

fn ident(s: &str) -> String {
    s.chars()
        .take_while(|c| c.is_alphanumeric() || *c == '_')
        .collect()
}

/// The top-level crate modules named by `crate::…` paths in `text` (comments skipped), with
/// the line of each use; `crate::{a, b::c}` names a and b.
fn crate_paths(text: &str) -> Vec<(usize, String)> {
    let code: Vec<&str> = text
        .lines()
        .map(|l| l.find("//").map_or(l, |i| &l[..i]))
        .collect();
    let mut out = Vec::new();
    for (n, l) in code.iter().enumerate() {
        let mut rest = *l;
        while let Some(i) = rest.find("crate::") {
            let after = &rest[i + "crate::".len()..];
            if let Some(g) = after.strip_prefix('{') {
                let mut group = g.to_string();
                let mut m = n;
                while group_names(&group).is_none() && m + 1 < code.len() {
                    m += 1;
                    group.push(' ');
                    group.push_str(code[m]);
                }
                for name in group_names(&group).unwrap_or_default() {
                    out.push((n + 1, name));
                }
                break;
            }
            out.push((n + 1, ident(after)));
            rest = after;
        }
    }
    out
}

/// Every module's `crate::` paths stay within the imports ARCHITECTURE.md allows it
/// (`error`, re-exported as `crate::Error` / `crate::Result`, is open to every module).
#[test]
fn modules_import_only_what_the_architecture_table_allows() {
    let table = allowed_imports();
    assert!(table.len() >= 15, "module table not found: {table:?}");
    let mut offenders = Vec::new();
    let mut files = Vec::new();
    rust_files(&engine_src(), &mut files);
    rust_files(&app_src(), &mut files);
    for f in &files {
        let src = if f.starts_with(engine_src()) {
            engine_src()
        } else {
            app_src()
        };
        let rel = f.strip_prefix(&src).expect("under a crate's src/");
        let first = rel.components().next().expect("a path");
        let module = first
            .as_os_str()
            .to_string_lossy()
            .trim_end_matches(".rs")
            .to_string();
        if module == "lib" || module == "main" || module == "alloc" {
            continue;
        }
        let Some((_, allowed)) = table.iter().find(|(m, _)| *m == module) else {
            offenders.push(format!(
                "{}: module `{module}` is not in ARCHITECTURE.md's module table",
                src.display()
            ));
            continue;
        };
        let text = std::fs::read_to_string(f).expect("read source");
        for (line, used) in crate_paths(&text) {
            let used = match used.as_str() {
                "Error" | "Result" => "error".to_string(),
                _ => used,
            };
            if used != module && used != "error" && !allowed.contains(&used) {
                offenders.push(format!("{}:{line}: imports `{used}`", f.display()));
            }
        }
    }
    for (m, _) in &table {
        let exists = [engine_src(), app_src()]
            .iter()
            .any(|src| src.join(format!("{m}.rs")).exists() || src.join(m).is_dir());
        assert!(
            exists,
            "ARCHITECTURE.md lists `{m}`, which is not a module of either crate"
        );
    }
    assert!(
        offenders.is_empty(),
        "imports outside ARCHITECTURE.md's table:\n{}",
        offenders.join("\n")
    );
}

/// The solver's kernels stay crate-private: the only public module of `solver` is the
/// test and bench surface `parts` that ARCHITECTURE.md documents.
#[test]
fn solver_kernels_are_crate_private_but_for_the_documented_surface() {
    let root = Path::new(env!("CARGO_MANIFEST_DIR"));
    let text = std::fs::read_to_string(engine_src().join("solver/mod.rs")).expect("read solver");
    let public: Vec<String> = text
        .lines()
        .filter_map(|l| l.trim_start().strip_prefix("pub mod "))
        .map(ident)
        .collect();
    assert_eq!(public, ["parts"], "public modules of solver");
    let crate_private = text
        .lines()
        .filter(|l| l.trim_start().starts_with("pub(crate) mod "))
        .count();
    assert!(
        crate_private >= 10,
        "solver kernels not found: {crate_private}"
    );
    let doc = std::fs::read_to_string(root.join("ARCHITECTURE.md")).expect("read doc");
    assert!(
        doc.contains("`solver::parts`"),
        "ARCHITECTURE.md does not document the solver's test and bench surface"
    );
}

/// The engine crate's normal dependencies, as `cargo tree` resolves them from the lock file,
/// hold no user-interface crate and no allocator: a program (or the Python extension) that
/// links the engine pulls in none of them.
#[test]
fn engine_crate_depends_on_no_interface_crate() {
    let out = std::process::Command::new(env!("CARGO"))
        .args([
            "tree",
            "--offline",
            "--locked",
            "-p",
            "cempack-engine",
            "-e",
            "normal",
            "--prefix",
            "none",
            "--format",
            "{p}",
        ])
        .current_dir(env!("CARGO_MANIFEST_DIR"))
        .output()
        .expect("run cargo tree");
    assert!(
        out.status.success(),
        "cargo tree failed: {}",
        String::from_utf8_lossy(&out.stderr)
    );
    let tree = String::from_utf8_lossy(&out.stdout);
    let crates: Vec<&str> = tree
        .lines()
        .filter_map(|l| l.split_whitespace().next())
        .collect();
    assert!(
        crates.contains(&"cempack-engine") && crates.contains(&"faer"),
        "unexpected cargo tree output:\n{tree}"
    );
    for ui in [
        "clap",
        "ratatui",
        "crossterm",
        "plotters",
        "indicatif",
        "mimalloc",
    ] {
        assert!(
            !crates.contains(&ui),
            "the engine crate depends on {ui}:\n{tree}"
        );
    }
}
