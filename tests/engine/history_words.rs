//! The product's files speak to users about the product as it is: no development history.
//! This test reads README.md, REPRODUCTION.md, docs/, assets/README.md (and the other
//! README files under assets/), src/, crates/, tests/, benches/, python/ and examples/
//! and lists, as `file:line: why`,
//! every line that names a work session, an issue number, a person of the development team,
//! a time of day, a machine-load narrative, a path outside the repository, or a commit hash.
//! History belongs in CHANGELOG.md and the commit messages, measurements with their
//! conditions in the generated docs/benchmarks.md.

use std::fs;
use std::path::{Path, PathBuf};

/// Files scanned, relative to the crate root; directories are walked.
const ROOTS: &[&str] = &[
    "README.md",
    "REPRODUCTION.md",
    "docs",
    "assets",
    "src",
    "crates",
    "tests",
    "benches",
    "python",
    "examples",
];

/// Text files worth reading (everything else, e.g. packs and pictures, is skipped).
const TEXT_EXT: &[&str] = &[
    "rs", "md", "toml", "ron", "sh", "py", "pyi", "ipynb", "snap", "txt",
];

/// Not scanned: this file spells the patterns out, and the generated benchmarks page states
/// the machine, its load and the source revision of its measurements by design.
const EXEMPT: &[&str] = &["tests/engine/history_words.rs", "docs/benchmarks.md"];

/// Words after "helper(s)" that make it a piece of code, not a person.
const CODE_NOUNS: &[&str] = &[
    "fn",
    "fns",
    "function",
    "functions",
    "method",
    "methods",
    "module",
    "modules",
    "struct",
    "type",
    "types",
    "closure",
    "closures",
    "binary",
    "crate",
    "thread",
    "macro",
    "trait",
];

/// Words before "session" that make it a work session (a terminal session is "a tmux session").
const SESSION_DETERMINERS: &[&str] = &[
    "this", "that", "last", "previous", "next", "earlier", "later",
];

/// Words before "helper(s)" that make it a person.
const PERSON_DETERMINERS: &[&str] = &[
    "the", "other", "another", "each", "every", "all", "two", "three", "four", "five", "a", "one",
];

fn files() -> Vec<PathBuf> {
    let root = Path::new(env!("CARGO_MANIFEST_DIR"));
    let mut out = Vec::new();
    for r in ROOTS {
        walk(&root.join(r), &mut out);
    }
    out.sort();
    out
}

fn walk(p: &Path, out: &mut Vec<PathBuf>) {
    // Caches that tools leave beside the sources (pytest, Python bytecode) are not ours.
    let name = p.file_name().and_then(|n| n.to_str()).unwrap_or("");
    if p.is_dir() && (name.starts_with('.') || name == "__pycache__") {
        return;
    }
    if p.is_dir() {
        let mut entries: Vec<_> = fs::read_dir(p)
            .unwrap()
            .map(|e| e.unwrap().path())
            .collect();
        entries.sort();
        for e in entries {
            walk(&e, out);
        }
    } else if p.is_file() {
        let ext = p.extension().and_then(|e| e.to_str()).unwrap_or("");
        let under_assets = p.components().any(|c| c.as_os_str() == "assets");
        // In assets/ only the README files are prose; the rest is data.
        let wanted = if under_assets {
            p.file_name().is_some_and(|n| n == "README.md")
        } else {
            TEXT_EXT.contains(&ext)
        };
        if wanted {
            out.push(p.to_path_buf());
        }
    }
}

/// Lower-case words of a line (letters, digits, apostrophes), with their byte offsets.
fn words(line: &str) -> Vec<(usize, &str)> {
    let mut out = Vec::new();
    let mut start = None;
    for (i, c) in line.char_indices() {
        let word_char = c.is_alphanumeric() || c == '\'' || c == '_';
        match (word_char, start) {
            (true, None) => start = Some(i),
            (false, Some(s)) => {
                out.push((s, &line[s..i]));
                start = None;
            }
            _ => {}
        }
    }
    if let Some(s) = start {
        out.push((s, &line[s..]));
    }
    out
}

fn starts_with_digit(w: &str) -> bool {
    w.chars().next().is_some_and(|c| c.is_ascii_digit())
}

/// The first reason `line` reads as history, if any.
fn why(line: &str) -> Option<&'static str> {
    let lower = line.to_lowercase();
    if lower.contains("../shared") {
        return Some("path outside the repository (../shared)");
    }
    if lower.contains("physics-notes") {
        return Some("reference to notes outside the repository (PHYSICS-NOTES)");
    }
    if lower.contains("load average") {
        return Some("load narrative (load average)");
    }
    if let Some(r) = hash_number(&lower) {
        return Some(r);
    }
    if let Some(r) = time_of_day(&lower) {
        return Some(r);
    }
    let ws = words(&lower);
    for (k, &(at, w)) in ws.iter().enumerate() {
        let next = ws.get(k + 1).map(|x| x.1).unwrap_or("");
        let prev = if k > 0 { ws[k - 1].1 } else { "" };
        let after = &lower[at + w.len()..];
        match w {
            "session" | "sessions" | "session's" if starts_with_digit(next) => {
                return Some("work session number");
            }
            "session" if SESSION_DETERMINERS.contains(&prev) => {
                return Some("work session (this / last session)");
            }
            "issue" | "issues" | "issue's"
                if starts_with_digit(next) || after.trim_start().starts_with('#') =>
            {
                return Some("issue number");
            }
            "lead" | "lead's" if prev == "the" => return Some("a person (the lead)"),
            "engineer" | "engineers" | "engineer's" | "engineers'" => {
                return Some("a person (engineer)");
            }
            "helper" | "helpers" | "helper's" | "helpers'"
                if PERSON_DETERMINERS.contains(&prev) && !CODE_NOUNS.contains(&next) =>
            {
                return Some("a person (helper)");
            }
            "load" | "loads" if load_figure(after) => return Some("load narrative (load N)"),
            _ => {}
        }
        if is_commit_hash(&lower, at, w) {
            return Some("commit hash");
        }
    }
    None
}

/// `#N` (an issue or pull request) not part of a word, an HTML entity or a hex colour.
fn hash_number(s: &str) -> Option<&'static str> {
    let b = s.as_bytes();
    for i in 0..b.len() {
        if b[i] != b'#' {
            continue;
        }
        let before_ok = i == 0 || !(b[i - 1].is_ascii_alphanumeric() || b[i - 1] == b'&');
        let digits = b[i + 1..].iter().take_while(|c| c.is_ascii_digit()).count();
        let end = i + 1 + digits;
        let after_ok = end >= b.len() || !(b[end].is_ascii_alphanumeric() || b[end] == b'_');
        if before_ok && (1..=5).contains(&digits) && after_ok {
            return Some("issue number (#N)");
        }
    }
    None
}

/// `hh:mm` followed by UTC (also a range `hh:mm–hh:mm UTC`), or `at hh:mm`.
fn time_of_day(s: &str) -> Option<&'static str> {
    let b = s.as_bytes();
    for i in 0..b.len().saturating_sub(4) {
        let hh = (i + 1 < b.len()) && b[i].is_ascii_digit() && b[i + 1].is_ascii_digit();
        if !hh || b.get(i + 2) != Some(&b':') {
            continue;
        }
        if i > 0 && (b[i - 1].is_ascii_digit() || b[i - 1] == b':') {
            continue;
        }
        let mm = b.get(i + 3).is_some_and(|c| c.is_ascii_digit())
            && b.get(i + 4).is_some_and(|c| c.is_ascii_digit());
        if !mm
            || b.get(i + 5)
                .is_some_and(|c| c.is_ascii_digit() || *c == b':')
        {
            continue;
        }
        let rest = &s[i + 5..];
        let rest = rest.trim_start_matches(|c: char| c == '–' || c == '-' || c.is_ascii_digit());
        let rest = rest
            .trim_start_matches(':')
            .trim_start_matches(|c: char| c.is_ascii_digit());
        if rest.trim_start().starts_with("utc") || s[..i].ends_with("at ") {
            return Some("time of day (hh:mm)");
        }
    }
    None
}

/// Whether the text after the word "load" is a figure: `load 2`, `load ≈ 10`, `load 0.4–8`.
fn load_figure(after: &str) -> bool {
    let t = after.trim_start();
    let t = t.trim_start_matches(['≈', '~', '<', '>']).trim_start();
    if !starts_with_digit(t) {
        return false;
    }
    // A figure ends the word (`load 2`, `load 0.4–8`); `load 4000-grain packs` is a verb.
    let rest = t.trim_start_matches(|c: char| c.is_ascii_digit() || c == '.');
    let mut cs = rest.chars();
    match cs.next() {
        None => true,
        Some('–') | Some('-') => cs.next().is_some_and(|c| c.is_ascii_digit()),
        Some(c) => !c.is_alphanumeric(),
    }
}

/// A 7–40 character run of lower-case hex with both a digit and a letter, standing alone
/// (not `0x…`, not inside a longer word): what a commit hash looks like in prose.
fn is_commit_hash(line: &str, at: usize, w: &str) -> bool {
    let hex = w.chars().all(|c| c.is_ascii_hexdigit());
    let has_digit = w.chars().any(|c| c.is_ascii_digit());
    let letters = w.chars().filter(|c| c.is_ascii_alphabetic()).count();
    if !(hex && has_digit && letters >= 1 && (7..=40).contains(&w.len())) {
        return false;
    }
    // A float like 1e10 or a decimal tail is not a hash; neither is 0xdeadbeef.
    let prev = line[..at].chars().next_back();
    let exponent_like = w.chars().filter(|c| *c == 'e').count() == letters && letters == 1;
    !exponent_like && !matches!(prev, Some('.') | Some('x') | Some('-') | Some('+'))
}

#[test]
fn pattern_detector_catches_each_kind_and_spares_code() {
    let hits = [
        "re-measured in session 5, quiet machine",
        "not separated further this session",
        "see issue 4 for the ladder",
        "kept by the solver work (#12)",
        "the lead's quiet-machine series",
        "with four other engineers compiling",
        "beside the other helpers' builds",
        "10:10–10:19 UTC",
        "stopped at 05:51, resumed",
        "load average 11.7 before",
        "(load ≈ 1 on 2 cores)",
        "wall 556 s (load 10–11)",
        "read ../shared/packs/x.dump",
        "PHYSICS-NOTES §3",
        "the 1 kPa-route sample since 36746fd",
    ];
    for h in hits {
        assert!(why(h).is_some(), "not caught: {h}");
    }
    let clean = [
        "#[derive(Debug)]",
        "colour #1f77b4 for K",
        "error at preset.ron:3:14: bad value",
        "a helper function for the tests",
        "the load scale of the right-hand side",
        "load 4000-grain packs from disk",
        "tolerance 1e-10 and 1.0e-8",
        "the leading term of eq. (5)",
        "let x = 0xdeadbeef1;",
        "state 2 sample 0, 4000 grains",
        "starts a tmux session of fixed size",
    ];
    for c in clean {
        assert_eq!(why(c), None, "false hit: {c}");
    }
}

/// Every hit as `file:line: why`, one per line; empty when the files are clean.
fn hits() -> Vec<String> {
    let root = Path::new(env!("CARGO_MANIFEST_DIR"));
    let mut out = Vec::new();
    for f in files() {
        let rel = f
            .strip_prefix(root)
            .unwrap()
            .to_string_lossy()
            .replace('\\', "/");
        if EXEMPT.contains(&rel.as_str()) {
            continue;
        }
        let Ok(text) = fs::read_to_string(&f) else {
            continue;
        };
        let code = rel.ends_with(".rs");
        let bench = rel.starts_with("benches/");
        for (n, line) in text.lines().enumerate() {
            let comment = line.trim_start().starts_with("//");
            let r = why(line).filter(|r| {
                // Benches print the load beside their numbers, as docs/benchmarks.md does;
                // a program's own message may speak of "this session" (the current run).
                let bench_load = bench && r.starts_with("load");
                let run_message = code && !comment && r.starts_with("work session (");
                !(bench_load || run_message)
            });
            if let Some(r) = r {
                out.push(format!("{rel}:{}: {r}: {}", n + 1, line.trim()));
            }
        }
    }
    out
}

/// Run alone: `cargo test --test engine history_words`.
#[test]
fn product_files_carry_no_history() {
    let hits = hits();
    assert!(
        hits.is_empty(),
        "{} history lines in product files (move history to CHANGELOG.md, measurements \
         to docs/benchmarks.md):\n{}",
        hits.len(),
        hits.join("\n")
    );
}
