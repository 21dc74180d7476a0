//! Every number in the "ours" columns of REPRODUCTION.md's tables is printed by
//! `python3 docs/figures/summarise.py docs/figures/grid.csv` on the committed CSVs (with this
//! build's `cempack` for the bond, Dvorkin-Nur and state lines), so the page cannot quote a
//! number that no command prints. Skipped, with the reason printed, when python3 is absent,
//! unless `CEMPACK_REQUIRE_PYTHON=1`.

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

#[test]
fn every_number_of_the_page_tables_is_printed_by_summarise() {
    let root = Path::new(env!("CARGO_MANIFEST_DIR"));
    let python = Command::new("python3").arg("--version").output();
    if python.is_err() || !python.as_ref().unwrap().status.success() {
        assert!(
            std::env::var("CEMPACK_REQUIRE_PYTHON").as_deref() != Ok("1"),
            "python3 is required (CEMPACK_REQUIRE_PYTHON=1) but not found"
        );
        eprintln!("skipped: python3 not found (set CEMPACK_REQUIRE_PYTHON=1 to fail instead)");
        return;
    }
    let o = Command::new("python3")
        .current_dir(root)
        .args(["docs/figures/summarise.py", "docs/figures/grid.csv"])
        .env("CEMPACK", env!("CARGO_BIN_EXE_cempack"))
        .output()
        .unwrap();
    assert!(o.status.success(), "{}", String::from_utf8_lossy(&o.stderr));
    let printed = String::from_utf8_lossy(&o.stdout).replace('−', "-");
    assert!(
        !printed.contains("skipped ("),
        "summarise.py skipped a part:\n{printed}"
    );
    let page = std::fs::read_to_string(root.join("REPRODUCTION.md")).unwrap();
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
