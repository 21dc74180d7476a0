//! The figures' files say where they come from and what they hold: the provenance block
//! in the SVG's `<desc>` and the PNG's text chunks, the scenario values of every point in
//! the CSV, legends that name only what is drawn, and `--packs` with pack files.

use cempack::figures::plot::{Figure, LegendEntry, Marker, Panel, Series};

fn figure() -> Figure {
    let mut s = Series::markers("", vec![(1.0, 2.0), (2.0, 3.0)]).colored(2);
    s.columns = vec![
        ("series".into(), vec!["state 4 | coating".into()]),
        ("pack".into(), vec!["state 4".into()]),
        ("delta_r".into(), vec!["0.01".into(), "0.02".into()]),
    ];
    Figure {
        id: "figx".into(),
        caption: "a caption naming the cement".into(),
        panels: vec![Panel {
            title: "(a) bulk".into(),
            x_label: "z*".into(),
            y_label: "K1 / K0".into(),
            series: vec![s],
            ..Panel::default()
        }],
        cols: 1,
        legend: vec![
            LegendEntry::heading("colour:"),
            LegendEntry {
                label: "drawn".into(),
                color: Some(2),
                shape: Some(Marker::Circle),
                line: false,
            },
            LegendEntry {
                label: "never drawn".into(),
                color: Some(5),
                shape: Some(Marker::Circle),
                line: false,
            },
            LegendEntry::heading("marker:"),
            LegendEntry {
                label: "a square nobody drew".into(),
                color: None,
                shape: Some(Marker::Square),
                line: false,
            },
        ],
    }
}

const BLOCK: &str =
    "# program: cempack\n# version: 9.9.9\n# commit: abc\n# command: cempack figures --out 'é x'\n";

#[test]
fn the_svg_and_the_png_carry_the_provenance_block() {
    let dir = tempfile::tempdir().unwrap();
    let files = cempack::figures::plot::render(&figure(), dir.path(), BLOCK).unwrap();
    let svg = std::fs::read_to_string(&files[0]).unwrap();
    assert!(
        svg.contains("<title>(a) bulk: a caption naming the cement</title>"),
        "{svg}"
    );
    assert!(
        svg.contains("<desc># program: cempack\n# version: 9.9.9"),
        "{svg}"
    );
    assert!(svg.contains("--out &apos;é x&apos;"), "escaped for XML");
    let png = std::fs::File::open(&files[1]).unwrap();
    let reader = png::Decoder::new(std::io::BufReader::new(png))
        .read_info()
        .unwrap();
    let info = reader.info();
    let mut text: Vec<(String, String)> = info
        .uncompressed_latin1_text
        .iter()
        .map(|c| (c.keyword.clone(), c.text.clone()))
        .collect();
    for c in &info.utf8_text {
        text.push((c.keyword.clone(), c.get_text().unwrap()));
    }
    for want in [
        ("Title", "(a) bulk: a caption naming the cement"),
        ("program", "cempack"),
        ("version", "9.9.9"),
        ("commit", "abc"),
        ("command", "cempack figures --out 'é x'"),
    ] {
        assert!(
            text.iter().any(|(k, v)| (k.as_str(), v.as_str()) == want),
            "{want:?} in {text:?}"
        );
    }
}

#[test]
fn every_csv_row_carries_the_scenario_values_of_its_point() {
    let text = cempack::figures::csv::data_csv(&figure()).unwrap();
    let mut lines = text.lines();
    assert_eq!(
        lines.next(),
        Some("panel,series,x_label,x,y_label,y,y_std,pack,delta_r")
    );
    let rows: Vec<&str> = lines.collect();
    assert_eq!(rows.len(), 2);
    assert!(
        rows[0].starts_with("\"(a) bulk\",\"state 4 | coating\",")
            && rows[0].ends_with(",\"state 4\",0.01"),
        "{}",
        rows[0]
    );
    assert!(rows[1].ends_with(",\"state 4\",0.02"), "{}", rows[1]);
}

#[test]
fn a_legend_names_only_what_is_drawn() {
    let labels: Vec<String> = figure()
        .legend_entries()
        .into_iter()
        .map(|e| e.label)
        .collect();
    assert_eq!(labels, ["colour:", "drawn"]);
}

#[test]
fn packs_takes_pack_files_and_names_one_sample_of_a_state() {
    let one = cempack::figures::parse_packs("4:0").unwrap();
    assert_eq!(one[0].label, "state 4 sample 0");
    let dir = tempfile::tempdir().unwrap();
    let path = dir.path().join("mine.cpk");
    std::fs::copy(
        std::path::Path::new(env!("CARGO_MANIFEST_DIR")).join("assets/default.cpk"),
        &path,
    )
    .unwrap();
    let sets = cempack::figures::parse_packs(&format!("{}, 2", path.display())).unwrap();
    assert_eq!(sets[0].label, "mine.cpk");
    assert_eq!(
        sets[0].source,
        cempack::scenario::PackSource::File(path.clone())
    );
    assert_eq!(sets[0].samples, [0]);
    // The file is read as the figures will read it.
    assert!(sets[0].source.read(0).is_ok());
    let missing = dir.path().join("absent.cpk");
    let e = cempack::figures::parse_packs(&missing.display().to_string()).unwrap_err();
    assert!(e.to_string().contains("absent.cpk"), "{e}");
}
