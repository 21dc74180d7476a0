//! The README's keys table is the keymap's rendering: the section between
//! `<!-- keys:start -->` and `<!-- keys:end -->` must equal
//! `cempack::tui::state::keymap::markdown_table()`, so the guide cannot drift from the application.
//! After a keymap change, regenerate the section with
//! `CEMPACK_UPDATE_README=1 cargo test --test cli readme_keys` and review the diff.

use cempack::tui::state::keymap::{BINDINGS, MOUSE, markdown_table};
use std::path::Path;

const START: &str = "<!-- keys:start -->";
const END: &str = "<!-- keys:end -->";

fn readme_path() -> std::path::PathBuf {
    Path::new(env!("CARGO_MANIFEST_DIR")).join("README.md")
}

/// The README split around the keys section: (before, section, after).
fn split(readme: &str) -> (String, String, String) {
    let a = readme
        .find(START)
        .unwrap_or_else(|| panic!("README.md: no {START} marker"));
    let body = a + START.len();
    let b = readme[body..]
        .find(END)
        .map(|i| body + i)
        .unwrap_or_else(|| panic!("README.md: no {END} marker after {START}"));
    (
        readme[..body].to_string(),
        readme[body..b].trim_matches('\n').to_string(),
        readme[b..].to_string(),
    )
}

#[test]
fn readme_keys_section_is_the_keymap() {
    let readme = std::fs::read_to_string(readme_path()).expect("README.md readable");
    let (before, section, after) = split(&readme);
    let want = markdown_table();
    if std::env::var_os("CEMPACK_UPDATE_README").is_some() && section != want.trim_end() {
        std::fs::write(readme_path(), format!("{before}\n{want}{after}")).unwrap();
        return;
    }
    assert_eq!(
        section,
        want.trim_end(),
        "README.md's keys section differs from the keymap; regenerate it with \
         CEMPACK_UPDATE_README=1 cargo test --test cli readme_keys"
    );
}

#[test]
fn table_has_every_binding_and_key_two_to_a_row() {
    let t = markdown_table();
    assert_eq!(
        t.lines().count(),
        2 + cempack::tui::state::keymap::markdown_rows()
    );
    assert!(2 * (t.lines().count() - 2) >= BINDINGS.len() + MOUSE.len());
    assert!(MOUSE.iter().all(|(g, d)| t.contains(g) && t.contains(d)));
    for b in BINDINGS {
        for k in b.keys {
            assert!(t.contains(&format!("`{}`", k.label())), "{:?} missing", k);
        }
        assert!(t.contains(b.help), "{} missing", b.help);
    }
}

/// The README is a user guide that fits on a few screens; reference material lives in docs/.
#[test]
fn readme_stays_within_150_lines() {
    let readme = std::fs::read_to_string(readme_path()).expect("README.md readable");
    let n = readme.lines().count();
    assert!(
        n <= 150,
        "README.md has {n} lines; move detail into docs/ (limit 150)"
    );
}
