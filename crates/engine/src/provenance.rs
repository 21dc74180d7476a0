//! Where a result comes from: the program (name, version, commit), the command line, the
//! resolved scenario and the SHA-256 of every pack file or shipped asset the engine read.
//!
//! JSON outputs carry it as a `provenance` object; CSV files start with the same as a block
//! of `# key: value` comment lines ([`Provenance::comment_block`], read back by
//! [`strip_comments`]). docs/formats.md describes both.

pub use crate::pack::digest::{PackDigest, sha256_hex};
use serde::{Deserialize, Serialize};

/// The provenance of one output. `commit` is the source commit the program was built
/// from, or `unknown` when the build could not tell (no git, no `CEMPACK_COMMIT`).
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct Provenance {
    /// The program, `cempack`.
    pub program: String,
    /// The program's version (`Cargo.toml`).
    pub version: String,
    /// The git commit the program was built from, or `unknown`.
    pub commit: String,
    /// The command line, program name first, one argument per entry.
    pub command: Vec<String>,
    /// The resolved scenarios (every default filled in), one per computed point, in the
    /// order of the output's rows (empty where the output has no scenario).
    pub scenarios: Vec<crate::scenario::Scenario>,
    /// Every pack read, in the order first read (each listed once).
    pub packs: Vec<PackDigest>,
}

impl Provenance {
    /// Add `digests` not yet listed.
    pub fn add_packs<'a>(&mut self, digests: impl IntoIterator<Item = &'a PackDigest>) {
        for d in digests {
            if !self.packs.contains(d) {
                self.packs.push(d.clone());
            }
        }
    }

    /// The command line as one shell line (arguments with spaces or quotes single-quoted).
    pub fn command_line(&self) -> String {
        self.command
            .iter()
            .map(|a| shell_word(a))
            .collect::<Vec<_>>()
            .join(" ")
    }

    /// The provenance as CSV comment lines, each `# key: value` and ending in a newline:
    /// `program`, `version`, `commit`, `command`, one `scenario` line per scenario (compact
    /// JSON, as `cempack solve --json` prints it under `provenance.scenarios`) and one
    /// `pack` line per pack (`sample <k> sha256 <hex> <file>`).
    pub fn comment_block(&self) -> String {
        let mut s = String::new();
        let mut line = |k: &str, v: &str| {
            s.push_str("# ");
            s.push_str(k);
            s.push_str(": ");
            // One line per entry, whatever a value holds.
            s.push_str(&v.replace(['\n', '\r'], " "));
            s.push('\n');
        };
        line("program", &self.program);
        line("version", &self.version);
        line("commit", &self.commit);
        line("command", &self.command_line());
        for sc in &self.scenarios {
            // A scenario is numbers, strings and enums: it always serialises.
            line("scenario", &serde_json::to_string(sc).unwrap_or_default());
        }
        for p in &self.packs {
            line(
                "pack",
                &format!("sample {} sha256 {} {}", p.sample, p.sha256, p.file),
            );
        }
        s
    }
}

/// `a` as one shell word: as it is when it holds only safe characters, else single-quoted.
fn shell_word(a: &str) -> String {
    let safe = !a.is_empty()
        && a.chars()
            .all(|c| c.is_ascii_alphanumeric() || "-_./:=,+%@".contains(c));
    if safe {
        a.to_string()
    } else {
        format!("'{}'", a.replace('\'', r"'\''"))
    }
}

/// The comment lines (`#` first) at the top of `text`, and the rest. Only a leading block
/// is a comment block: a `#` further down is data.
pub fn split_comments(text: &str) -> (Vec<&str>, &str) {
    let mut lines = Vec::new();
    let mut rest = text;
    while rest.starts_with('#') {
        let end = rest.find('\n').map_or(rest.len(), |i| i + 1);
        lines.push(rest[..end].trim_end_matches(['\n', '\r']));
        rest = &rest[end..];
    }
    (lines, rest)
}

/// `text` without its leading comment block ([`split_comments`]).
pub fn strip_comments(text: &str) -> &str {
    split_comments(text).1
}

/// The `key: value` pairs of a comment block (lines `# key: value`; other lines skipped).
pub fn parse_comment_block<'a>(lines: &[&'a str]) -> Vec<(&'a str, &'a str)> {
    lines
        .iter()
        .filter_map(|l| l.strip_prefix("# ")?.split_once(": "))
        .collect()
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn sha256_of_a_known_string() {
        assert_eq!(
            sha256_hex(b"abc"),
            "ba7816bf8f01cfea414140de5dae2223b00361a396177a9cb410ff61f20015ad"
        );
    }

    #[test]
    fn a_comment_block_reads_back_and_only_leads() {
        let p = Provenance {
            program: "cempack".into(),
            version: "1.2.3".into(),
            commit: "unknown".into(),
            command: vec![
                "cempack".into(),
                "sweep".into(),
                "--out".into(),
                "a b.csv".into(),
            ],
            scenarios: vec![crate::scenario::Scenario::default()],
            packs: vec![PackDigest::of(0, "x.cpk", b"abc")],
        };
        let text = format!("{}a,b\n# not a comment,1\n", p.comment_block());
        let (lines, rest) = split_comments(&text);
        assert_eq!(rest, "a,b\n# not a comment,1\n");
        let kv = parse_comment_block(&lines);
        assert_eq!(kv[0], ("program", "cempack"));
        assert_eq!(kv[3], ("command", "cempack sweep --out 'a b.csv'"));
        let sc: crate::scenario::Scenario = serde_json::from_str(kv[4].1).unwrap();
        assert_eq!(sc, crate::scenario::Scenario::default());
        let abc = sha256_hex(b"abc");
        assert!(
            kv[5].1.starts_with(&format!("sample 0 sha256 {abc}")),
            "{}",
            kv[5].1
        );
        assert!(kv[5].1.ends_with(" x.cpk"));
    }
}
