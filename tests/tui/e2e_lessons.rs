//! End-to-end sessions of the real binary under tmux for the lessons (`L`, a lesson walked
//! forward and back, Esc) and the export (`x` and its folder prompt: the folder's files exist and parse).

use crate::e2e_tui::Session;

#[test]
fn walk_a_lesson_forward_and_back() {
    let d = tempfile::tempdir().unwrap();
    let Some(s) = Session::start("lesson", d.path(), 80, 24, "NO_COLOR=1", "") else {
        return;
    };
    s.wait_for("controls ──");
    s.keys(&["L"]);
    s.wait_for("▶ Bonds raise the coordination");
    s.keys(&["Enter"]);
    let scr = s.wait_for("step 1/5");
    assert!(scr.contains("State 4, a/R 0.2, h0 = 0"), "{scr}");
    // The step's scenario reaches the results: state 4's pack line, final numbers.
    s.wait("state 4 results", |x| {
        x.contains("state 4 (") && x.contains(" final")
    });
    s.keys(&["Right"]);
    s.wait("step 2", |x| {
        x.contains("step 2/5") && x.contains("sets h0/d 0.020")
    });
    s.keys(&["b"]);
    s.wait_for("step 1/5");
    // Esc asks whether to restore the scenario the lesson started from; n keeps the step's.
    s.keys(&["Escape"]);
    s.wait_for("restore the scenario you had?");
    s.keys(&["n"]);
    let scr = s.wait_for("left the lesson");
    assert!(scr.contains("controls ──"), "{scr}");
    // The lesson's scenario is not saved: `q` asks first.
    s.keys(&["q"]);
    s.wait_for("quit?");
    s.quit_and_check_restored(&["y"], 0);
}

#[test]
fn export_writes_a_folder_whose_files_parse() {
    let d = tempfile::tempdir().unwrap();
    let Some(s) = Session::start("export", d.path(), 100, 30, "NO_COLOR=1", "") else {
        return;
    };
    s.wait_for("controls ──");
    s.wait_for(" final");
    s.keys(&["Tab"]);
    s.keys(&["x"]);
    // The prompt names the working directory as an absolute path.
    s.wait_for("export into /");
    s.keys(&["Enter"]);
    s.wait_for("cempack-export-1");
    let dir = d.path().join("cempack-export-1");
    let json: serde_json::Value =
        serde_json::from_str(&std::fs::read_to_string(dir.join("report.json")).unwrap()).unwrap();
    assert!(json["bulk_pa"].as_f64().unwrap() > 0.0, "{json}");
    // Each CSV: the provenance block, then the header and the rows.
    let csv = std::fs::read_to_string(dir.join("report.csv")).unwrap();
    assert!(csv.starts_with("# program: cempack\n"), "{csv}");
    let csv = cempack::provenance::strip_comments(&csv);
    assert!(csv.lines().next().unwrap().contains("shear_pa [Pa]"));
    assert_eq!(csv.lines().count(), 2);
    let z = std::fs::read_to_string(dir.join("z_of_h.csv")).unwrap();
    let z = cempack::provenance::strip_comments(&z);
    assert!(
        z.starts_with("h [d],z [1]\n") && z.lines().count() > 3,
        "{z}"
    );
    for l in z.lines().skip(1) {
        for c in l.split(',') {
            c.parse::<f64>().unwrap_or_else(|e| panic!("{c}: {e}"));
        }
    }
    assert!(
        std::fs::read_to_string(dir.join("picture.svg"))
            .unwrap()
            .contains("<svg")
    );
    cempack::preset::load(&dir.join("preset.ron")).unwrap();
    s.keys(&["x"]);
    s.wait_for("export into /");
    s.keys(&["Enter"]);
    s.wait_for("cempack-export-2");
    s.quit_and_check_restored(&["q"], 0);
}
