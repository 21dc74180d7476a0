//! REPRODUCTION.md against `python3 docs/figures/summarise.py docs/figures/grid.csv`, run on
//! the committed CSVs and `runs.json` (with this build's `cempack` for the bond, Dvorkin-Nur
//! and state lines):
//!
//! * every row of the verdict table (the rows with `V:<id>` in their last cell) is, character
//!   for character, a row summarise.py prints, and every such row it prints is on the page:
//!   the claim, the paper's numbers, the rule, our numbers and the verdict the rule gives;
//! * every decimal number anywhere on the page, and every number in the other tables' "ours"
//!   columns, is printed by it, so the page cannot quote a number that no command prints;
//! * the rules of `docs/figures/verdicts.py` hold at their boundaries (its self-test).
//!
//! Skipped, with the reason printed, when python3 is absent, unless `CEMPACK_REQUIRE_PYTHON=1`.

use std::path::Path;
use std::process::Command;

/// Decimal numbers (with a '.') in `text`: sign and unit dropped, "−" read as "-".
fn decimals(text: &str) -> Vec<String> {
    let t = text.replace('−', "-");
    let b: Vec<char> = t.chars().collect();
    let mut out = Vec::new();
    let mut i = 0;
    while i < b.len() {
        if b[i].is_ascii_digit() && (i == 0 || !(b[i - 1].is_ascii_digit() || b[i - 1] == '.')) {
            let start = i;
            while i < b.len() && (b[i].is_ascii_digit() || b[i] == '.') {
                i += 1;
            }
            let s: String = b[start..i].iter().collect::<String>();
            let s = s.trim_end_matches('.').to_string();
            if s.contains('.') {
                out.push(s);
            }
        } else {
            i += 1;
        }
    }
    out
}

/// Whether `hay` holds `num` as a whole number: no digit or '.' right before it, no digit
/// right after it, and no '.' followed by a digit after it.
fn holds(hay: &str, num: &str) -> bool {
    let mut from = 0;
    while let Some(k) = hay[from..].find(num) {
        let (a, e) = (from + k, from + k + num.len());
        let before = hay[..a].chars().next_back();
        let mut after = hay[e..].chars();
        let (c1, c2) = (after.next(), after.next());
        let digit = |c: Option<char>| c.is_some_and(|c| c.is_ascii_digit());
        let clean_before = !(digit(before) || before == Some('.'));
        let clean_after = !(digit(c1) || (c1 == Some('.') && digit(c2)));
        if clean_before && clean_after {
            return true;
        }
        from = a + 1;
    }
    false
}

/// The cells of the columns whose header starts with "ours", with their row's first cell.
fn ours_cells(page: &str) -> Vec<(String, String)> {
    let mut out = Vec::new();
    let mut cols: Vec<usize> = Vec::new();
    let mut in_table = false;
    for line in page.lines() {
        let l = line.trim();
        if !l.starts_with('|') {
            in_table = false;
            continue;
        }
        let cells: Vec<&str> = l.trim_matches('|').split('|').map(str::trim).collect();
        if !in_table {
            in_table = true;
            cols = (0..cells.len())
                .filter(|&k| cells[k].to_lowercase().starts_with("ours"))
                .collect();
            continue;
        }
        if cells
            .iter()
            .all(|c| c.chars().all(|ch| ch == '-' || ch == ':'))
        {
            continue;
        }
        for &k in &cols {
            if let Some(c) = cells.get(k) {
                out.push((cells[0].to_string(), c.to_string()));
            }
        }
    }
    out
}

/// Whether python3 runs; if not, the reason to skip (a failure under
/// `CEMPACK_REQUIRE_PYTHON=1`).
fn python_available() -> bool {
    let python = Command::new("python3").arg("--version").output();
    if python.is_err() || !python.as_ref().unwrap().status.success() {
        assert!(
            std::env::var("CEMPACK_REQUIRE_PYTHON").as_deref() != Ok("1"),
            "python3 is required (CEMPACK_REQUIRE_PYTHON=1) but not found"
        );
        eprintln!("skipped: python3 not found (set CEMPACK_REQUIRE_PYTHON=1 to fail instead)");
        return false;
    }
    true
}

/// The output of summarise.py on the committed grid (run once per test binary), with "−"
/// read as "-"; `None` when python3 is absent.
fn summarise() -> Option<&'static str> {
    static OUT: std::sync::OnceLock<Option<String>> = std::sync::OnceLock::new();
    OUT.get_or_init(|| {
        if !python_available() {
            return None;
        }
        let root = Path::new(env!("CARGO_MANIFEST_DIR"));
        let o = Command::new("python3")
            .current_dir(root)
            .args(["docs/figures/summarise.py", "docs/figures/grid.csv"])
            .env("CEMPACK", env!("CARGO_BIN_EXE_cempack"))
            .output()
            .unwrap();
        assert!(o.status.success(), "{}", String::from_utf8_lossy(&o.stderr));
        let printed = String::from_utf8_lossy(&o.stdout).into_owned();
        assert!(
            !printed.contains("skipped ("),
            "summarise.py skipped a part:\n{printed}"
        );
        Some(printed)
    })
    .as_deref()
}

fn page() -> String {
    std::fs::read_to_string(Path::new(env!("CARGO_MANIFEST_DIR")).join("REPRODUCTION.md")).unwrap()
}

/// The rows of `text` that end in a `V:<id>` cell, by id (in order).
fn verdict_rows(text: &str) -> Vec<(String, String)> {
    text.lines()
        .map(str::trim_end)
        .filter(|l| l.starts_with('|') && l.ends_with("` |"))
        .filter_map(|l| {
            let k = l.rfind("| `V:")?;
            let id = l[k + 5..l.len() - 3].to_string();
            Some((id, l.to_string()))
        })
        .collect()
}

/// The verdict word that opens a verdict cell.
fn verdict_word(cell: &str) -> Option<&'static str> {
    let c = cell.trim_start_matches('*');
    ["yes", "partly", "no", "not tested", "not a check"]
        .into_iter()
        .find(|w| {
            c.strip_prefix(w)
                .is_some_and(|rest| rest.is_empty() || rest.starts_with([':', '*']))
        })
}

#[test]
fn every_verdict_row_of_the_page_is_a_row_summarise_prints() {
    let Some(printed) = summarise() else { return };
    let page = page();
    let ours = verdict_rows(&page);
    let theirs = verdict_rows(printed);
    assert!(
        theirs.len() >= 60,
        "summarise.py printed only {} verdict rows",
        theirs.len()
    );
    let mut ids = std::collections::BTreeSet::new();
    for (id, _) in &theirs {
        assert!(ids.insert(id.clone()), "summarise.py prints V:{id} twice");
    }
    let mut seen = std::collections::BTreeSet::new();
    let mut wrong = Vec::new();
    for (id, line) in &ours {
        assert!(seen.insert(id.clone()), "REPRODUCTION.md has V:{id} twice");
        match theirs.iter().find(|(i, _)| i == id) {
            None => wrong.push(format!("V:{id} is not printed by summarise.py")),
            Some((_, want)) if want != line => wrong.push(format!(
                "V:{id}\n  page:       {line}\n  summarise:  {want}"
            )),
            Some(_) => {}
        }
        let cells: Vec<&str> = line.trim_matches('|').split(" | ").map(str::trim).collect();
        assert_eq!(cells.len(), 6, "V:{id}: {line}");
        assert!(
            verdict_word(cells[4]).is_some(),
            "V:{id}: the verdict cell does not open with a verdict: {}",
            cells[4]
        );
    }
    for (id, _) in &theirs {
        if !seen.contains(id) {
            wrong.push(format!(
                "V:{id} is printed by summarise.py but not on the page"
            ));
        }
    }
    assert!(
        wrong.is_empty(),
        "REPRODUCTION.md's verdict table differs from summarise.py's:\n{}",
        wrong.join("\n")
    );
    // The rows sit in the verdict table, in summarise.py's order.
    let header = "| claim (paper section) | paper | rule | ours | verdict | source |";
    let start = page.find(header).expect("the verdict table's header");
    let block: Vec<&str> = page[start..].lines().skip(2).take(ours.len()).collect();
    let want: Vec<&str> = theirs.iter().map(|(_, l)| l.as_str()).collect();
    assert_eq!(
        block, want,
        "the verdict table's rows are not summarise.py's, in order"
    );
}

#[test]
fn every_decimal_on_the_page_is_printed_by_summarise() {
    let Some(printed) = summarise() else { return };
    let printed = printed.replace('−', "-");
    let page = page();
    let mut missing = Vec::new();
    let mut n = 0;
    for (k, line) in page.lines().enumerate() {
        for x in decimals(line) {
            n += 1;
            if !holds(&printed, &x) {
                missing.push(format!("{x} (line {})", k + 1));
            }
        }
    }
    assert!(n > 500, "only {n} numbers on the page");
    assert!(
        missing.is_empty(),
        "{} of {n} numbers of REPRODUCTION.md are not printed by summarise.py: {}",
        missing.len(),
        missing.join("; ")
    );
}

#[test]
fn every_number_of_the_page_tables_is_printed_by_summarise() {
    let Some(printed) = summarise() else { return };
    let printed = printed.replace('−', "-");
    let page = page();
    let cells = ours_cells(&page);
    assert!(cells.len() > 30, "found only {} 'ours' cells", cells.len());
    let mut missing = Vec::new();
    let mut n = 0;
    for (row, cell) in &cells {
        for x in decimals(cell) {
            n += 1;
            if !holds(&printed, &x) {
                missing.push(format!("{x} (row \"{row}\")"));
            }
        }
    }
    assert!(n > 50, "only {n} numbers checked");
    assert!(
        missing.is_empty(),
        "{} of {n} numbers in REPRODUCTION.md's 'ours' columns are not printed by \
         summarise.py: {}",
        missing.len(),
        missing.join("; ")
    );
}

#[test]
fn the_verdict_rules_hold_at_their_boundaries() {
    if !python_available() {
        return;
    }
    let o = Command::new("python3")
        .current_dir(env!("CARGO_MANIFEST_DIR"))
        .args(["docs/figures/verdicts.py", "--selftest"])
        .output()
        .unwrap();
    assert!(
        o.status.success(),
        "{}{}",
        String::from_utf8_lossy(&o.stdout),
        String::from_utf8_lossy(&o.stderr)
    );
    assert!(String::from_utf8_lossy(&o.stdout).contains("selftest: ok"));
}

#[test]
fn verdict_rows_and_words_are_found() {
    let t = "| a | b | c | d | **partly**: x 1.5 | `V:fig-1` |\n| a | `V:x` |\ntext `V:y` |";
    let r = verdict_rows(t);
    assert_eq!(r.len(), 2);
    assert_eq!((r[0].0.as_str(), r[1].0.as_str()), ("fig-1", "x"));
    assert_eq!(verdict_word("**partly**: x"), Some("partly"));
    assert_eq!(verdict_word("yes"), Some("yes"));
    assert_eq!(verdict_word("not a check: because"), Some("not a check"));
    assert_eq!(verdict_word("**no**: 2 of 6"), Some("no"));
    assert_eq!(verdict_word("nowhere"), None);
    assert_eq!(verdict_word("roughly"), None);
}

#[test]
fn number_matching_is_whole_number_only() {
    assert_eq!(
        decimals("0.556–0.884 (12–44 %), −8.2 %"),
        ["0.556", "0.884", "8.2"]
    );
    assert!(holds("K 0.556 ± 0.002", "0.556"));
    assert!(!holds("K 0.5561", "0.556"));
    assert!(!holds("K 10.556", "0.556"));
    assert!(holds("at 0.55.", "0.55"));
}
