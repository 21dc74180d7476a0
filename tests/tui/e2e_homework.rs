//! A student's homework, end to end under tmux at 80×24: the first start's overlay, the
//! lesson on why cement stiffens, its bridging step pinned against its coating step, two
//! exports into the working folder, and the files a report is made from (SVG titles that
//! name the scenario, the pinned one named in the pictures, the handout's table).

use crate::e2e_tui::Session;

/// The `<title>` of an SVG file.
fn svg_title(svg: &str) -> String {
    let a = svg
        .find("<title>")
        .map(|i| i + "<title>".len())
        .unwrap_or(0);
    let b = svg[a..].find("</title>").map_or(a, |i| a + i);
    svg[a..b].to_string()
}

/// The SVG files of an export folder: (name, text).
fn svgs(dir: &std::path::Path) -> Vec<(String, String)> {
    let mut v: Vec<(String, String)> = std::fs::read_dir(dir)
        .unwrap_or_else(|e| panic!("{}: {e}", dir.display()))
        .map(|e| e.unwrap().path())
        .filter(|p| p.extension().is_some_and(|x| x == "svg"))
        .map(|p| {
            let name = p.file_name().unwrap().to_string_lossy().into_owned();
            (name, std::fs::read_to_string(&p).unwrap())
        })
        .collect();
    v.sort();
    v
}

#[test]
fn homework_why_cement_stiffens_with_a_pin_and_two_exports_at_80x24() {
    let d = tempfile::tempdir().unwrap();
    let Some(s) = Session::first_start("homework", d.path(), 80, 24, "NO_COLOR=1", "") else {
        return;
    };
    // The first start says what the screen is; any key closes it, for good.
    // Its last line drawn: a terminal is painted in pieces, and a capture can fall between.
    let scr = s.wait("the overlay drawn", |x| {
        x.contains("what am I looking at") && x.contains("L lessons")
    });
    assert!(
        scr.contains("i explain it") && scr.contains("L lessons"),
        "{scr}"
    );
    s.keys(&["Escape"]);
    s.wait("the overlay closed", |x| {
        !x.contains("what am I looking at") && x.contains("controls ──")
    });
    assert!(d.path().join(".state/cempack/welcomed").is_file());
    // The lesson on why cement stiffens (the seventh shipped one).
    s.keys(&["L"]);
    s.wait_for("Why cement stiffens the pack");
    for _ in 0..6 {
        s.keys(&["Down"]);
    }
    s.wait_for("▶ Why cement stiffens the pack");
    s.keys(&["Enter"]);
    s.wait("step 1, solved", |x| {
        x.contains("step 1/5") && x.contains("state 4 (") && x.contains(" final")
    });
    // Bridging at the contacts, pinned.
    s.keys(&["p"]);
    s.wait_for("(pinned)");
    for k in 2..=5 {
        s.keys(&["Right"]);
        s.wait_for(&format!("step {k}/5"));
    }
    let scr = s.wait("step 5, coating, solved", |x| {
        x.contains("sets coating") && x.lines().next().is_some_and(|l| l.contains(" final"))
    });
    assert!(scr.contains("K "), "{scr}");
    // Two exports: the picture the step shows, then the next one.
    s.keys(&["x"]);
    s.wait_for("export into /");
    s.keys(&["Enter"]);
    s.wait_for("cempack-export-1");
    s.keys(&["Tab", "x"]);
    s.wait_for("export into /");
    s.keys(&["Enter"]);
    s.wait_for("cempack-export-2");
    s.keys(&["Escape"]);
    s.wait_for("restore the scenario you had?");
    s.keys(&["n"]);
    s.wait_for("left the lesson");
    s.keys(&["q"]);
    s.wait_for("quit?");
    s.quit_and_check_restored(&["y"], 0);
    for n in [1, 2] {
        let dir = d.path().join(format!("cempack-export-{n}"));
        let pictures = svgs(&dir);
        assert!(!pictures.is_empty(), "no SVG in {}", dir.display());
        for (name, svg) in &pictures {
            let title = svg_title(svg);
            assert!(
                title.contains("state 4") && title.contains("coating"),
                "{n}/{name}: title {title:?}"
            );
        }
        // The pinned bridging scenario is drawn and named in a picture.
        assert!(
            pictures.iter().any(|(_, svg)| svg.contains("bridging")),
            "export {n}: no picture names the pinned bridging scenario"
        );
        let handout = std::fs::read_to_string(dir.join("handout.md")).unwrap();
        assert!(
            handout.contains("| symbol | value | unit | meaning |"),
            "{handout}"
        );
        for row in ["| K_u |", "| K/K_u |", "| S |"] {
            assert!(
                handout.contains(row),
                "{row} not in the handout:\n{handout}"
            );
        }
    }
    // The picture shown differs between the two exports (Tab moved on).
    let shown = |n: u32| {
        let svg = std::fs::read_to_string(d.path().join(format!("cempack-export-{n}/picture.svg")))
            .unwrap();
        svg_title(&svg)
    };
    assert_ne!(shown(1), shown(2));
}
