//! The engine never depends on a user interface: the engine crate (`crates/engine`) cannot
//! name the application's crates (its manifest does not list them); on top of that its
//! sources must be free of ratatui, crossterm and clap, and must not print (no `println!`,
//! `eprintln!`, indicatif), so that the TUI and the CLI stay thin clients of one engine API;
//! every module of either crate imports only what ARCHITECTURE.md's table allows it, and the
//! terminal application's parts import one another without a cycle.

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
        // | `module` | role | may import | (the application's parts, `tui::…`, have their
        // own table: `tui_parts`)
        if cells.len() < 5 || !cells[1].starts_with('`') || cells[1].starts_with("`tui::") {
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

/// The terminal application's parts, from ARCHITECTURE.md's table of `tui::…` rows: part →
/// the parts it may import.
fn tui_parts() -> Vec<(String, Vec<String>)> {
    let doc =
        std::fs::read_to_string(Path::new(env!("CARGO_MANIFEST_DIR")).join("ARCHITECTURE.md"))
            .expect("read ARCHITECTURE.md");
    let part = |cell: &str| {
        cell.trim()
            .trim_matches('`')
            .strip_prefix("tui::")
            .map(str::to_string)
    };
    doc.lines()
        .filter_map(|line| {
            let cells: Vec<&str> = line.split('|').map(str::trim).collect();
            if cells.len() < 5 {
                return None;
            }
            let name = part(cells[1])?;
            let allowed = cells[3].split(',').filter_map(part).collect();
            Some((name, allowed))
        })
        .collect()
}

/// A cycle of `graph` (part → parts it imports) as the parts along it, if there is one.
fn find_cycle(graph: &[(String, Vec<String>)]) -> Option<Vec<String>> {
    fn visit(
        n: &str,
        graph: &[(String, Vec<String>)],
        path: &mut Vec<String>,
        done: &mut Vec<String>,
    ) -> Option<Vec<String>> {
        if let Some(i) = path.iter().position(|p| p == n) {
            let mut cycle = path[i..].to_vec();
            cycle.push(n.to_string());
            return Some(cycle);
        }
        if done.iter().any(|d| d == n) {
            return None;
        }
        path.push(n.to_string());
        let next = graph.iter().find(|(p, _)| p == n).map(|(_, e)| e.clone());
        for m in next.unwrap_or_default() {
            if let Some(c) = visit(&m, graph, path, done) {
                return Some(c);
            }
        }
        path.pop();
        done.push(n.to_string());
        None
    }
    let mut done = Vec::new();
    graph
        .iter()
        .find_map(|(n, _)| visit(n, graph, &mut Vec::new(), &mut done))
}

#[test]
fn a_cycle_is_found_where_there_is_one() {
    let g = |edges: &[(&str, &[&str])]| -> Vec<(String, Vec<String>)> {
        edges
            .iter()
            .map(|(n, e)| (n.to_string(), e.iter().map(|x| x.to_string()).collect()))
            .collect()
    };
    assert_eq!(
        find_cycle(&g(&[
            ("a", &["b"]),
            ("b", &["c"]),
            ("c", &[]),
            ("d", &["a", "c"])
        ])),
        None
    );
    let cycle = find_cycle(&g(&[("a", &["b"]), ("b", &["c"]), ("c", &["a"])])).unwrap();
    assert_eq!(cycle.first(), cycle.last());
    assert_eq!(cycle.len(), 4, "{cycle:?}");
}

/// The parts of the terminal application (its folders and leaf files under `src/tui/`:
/// state, update, view, worker, io, pictures, lessons, …) import one another only as
/// ARCHITECTURE.md's part table allows, and that table has no cycle: what the worker
/// computes never depends on how it is shown, and the state never on the code that
/// changes or draws it. The runtime (`src/tui/mod.rs`) sits above every part; no part
/// names it.
#[test]
fn the_application_parts_import_one_another_without_a_cycle() {
    let table = tui_parts();
    assert!(table.len() >= 7, "part table not found: {table:?}");
    if let Some(c) = find_cycle(&table) {
        panic!(
            "ARCHITECTURE.md's part table has a cycle: {}",
            c.join(" → ")
        );
    }
    let tui = app_src().join("tui");
    let mut parts = Vec::new();
    for entry in std::fs::read_dir(&tui).expect("read src/tui") {
        let p = entry.expect("dir entry").path();
        let name = p.file_stem().unwrap().to_string_lossy().to_string();
        if name != "mod" && (p.is_dir() || p.extension().is_some_and(|e| e == "rs")) {
            parts.push((name, p));
        }
    }
    parts.sort();
    let mut offenders = Vec::new();
    for (name, path) in &parts {
        let Some((_, allowed)) = table.iter().find(|(p, _)| p == name) else {
            offenders.push(format!(
                "src/tui/{name}: not in ARCHITECTURE.md's part table"
            ));
            continue;
        };
        let mut files = Vec::new();
        if path.is_dir() {
            rust_files(path, &mut files);
        } else {
            files.push(path.clone());
        }
        for f in &files {
            let text = std::fs::read_to_string(f).expect("read source");
            for (line, used) in tui_paths(&text) {
                let ok = used == *name || allowed.contains(&used);
                if !ok {
                    let what = if parts.iter().any(|(p, _)| *p == used) {
                        format!("imports `tui::{used}`")
                    } else {
                        format!("names `tui::{used}` of the runtime, above every part")
                    };
                    offenders.push(format!("{}:{line}: {what}", f.display()));
                }
            }
            for (n, l) in code_lines(&text) {
                if l.contains("super::super") {
                    offenders.push(format!(
                        "{}:{n}: reaches another part by `super::super` (name it `crate::tui::…`)",
                        f.display()
                    ));
                }
            }
        }
    }
    for (p, _) in &table {
        assert!(
            parts.iter().any(|(name, _)| name == p),
            "ARCHITECTURE.md lists `tui::{p}`, which is not a part of src/tui/"
        );
    }
    assert!(
        offenders.is_empty(),
        "imports outside ARCHITECTURE.md's part table:\n{}",
        offenders.join("\n")
    );
}

/// The lines of `text` with comments cut off, numbered from 1.
fn code_lines(text: &str) -> Vec<(usize, &str)> {
    text.lines()
        .enumerate()
        .map(|(n, l)| (n + 1, l.find("//").map_or(l, |i| &l[..i])))
        .collect()
}

/// The application parts named by `crate::tui::…` paths in `text` (comments skipped), with
/// the line of each; `crate::tui::{a, b::c}` names a and b.
fn tui_paths(text: &str) -> Vec<(usize, String)> {
    let mut out = Vec::new();
    let code = code_lines(text);
    for (k, (n, l)) in code.iter().enumerate() {
        let mut rest = *l;
        while let Some(i) = rest.find("crate::tui::") {
            let after = &rest[i + "crate::tui::".len()..];
            if let Some(g) = after.strip_prefix('{') {
                let mut group = g.to_string();
                for (_, more) in code.iter().skip(k + 1) {
                    if group_names(&group).is_some() {
                        break;
                    }
                    group.push(' ');
                    group.push_str(more);
                }
                out.extend(
                    group_names(&group)
                        .unwrap_or_default()
                        .into_iter()
                        .map(|p| (*n, p)),
                );
                break;
            }
            out.push((*n, ident(after)));
            rest = after;
        }
    }
    out
}
