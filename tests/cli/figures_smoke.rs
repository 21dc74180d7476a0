//! `cempack figures` smoke test on one fixed pack (state 4 sample 0, `--packs 4:0`, quick
//! settings), so neither its time nor its numbers change as states and samples are shipped: every figure is written as SVG, PNG and CSV; the
//! SVG is a complete document, the PNG has a valid header and at least one panel's size,
//! the CSV parses with finite numbers; one plotted point equals `cempack solve --json`
//! for the same scenario with fit and with slab (table) bonds; grid.csv holds every solve.

use std::path::Path;
use std::process::Command;

fn png_size(bytes: &[u8]) -> (u32, u32) {
    assert_eq!(&bytes[..8], b"\x89PNG\r\n\x1a\n", "PNG signature");
    assert_eq!(&bytes[12..16], b"IHDR");
    let be = |o: usize| u32::from_be_bytes(bytes[o..o + 4].try_into().unwrap());
    (be(16), be(20))
}

/// Split one CSV line (fields may be double-quoted, `""` inside quotes is a quote).
fn fields(line: &str) -> Vec<String> {
    let (mut out, mut cur, mut quoted) = (Vec::new(), String::new(), false);
    let mut it = line.chars().peekable();
    while let Some(c) = it.next() {
        match (c, quoted) {
            ('"', true) if it.peek() == Some(&'"') => {
                cur.push('"');
                it.next();
            }
            ('"', _) => quoted = !quoted,
            (',', false) => out.push(std::mem::take(&mut cur)),
            _ => cur.push(c),
        }
    }
    out.push(cur);
    out
}

/// Rows of a figure CSV: (panel, series, x, y).
fn rows(dir: &Path, id: &str) -> Vec<(String, String, f64, f64)> {
    let text = std::fs::read_to_string(dir.join(format!("{id}.csv"))).unwrap();
    assert!(
        text.starts_with("# program: cempack\n"),
        "{id}.csv provenance"
    );
    let mut lines = cempack::provenance::strip_comments(&text).lines();
    // The plotted columns, then the scenario values of the points (pack, cementation …).
    let header = lines.next().unwrap_or_default();
    assert!(
        header.starts_with("panel,series,x_label,x,y_label,y,y_std"),
        "{id}.csv header"
    );
    let n = fields(header).len();
    let v: Vec<_> = lines
        .map(|l| {
            let f = fields(l);
            assert_eq!(f.len(), n, "{id}.csv: {l}");
            let x: f64 = f[3].parse().unwrap();
            let y: f64 = f[5].parse().unwrap();
            assert!(x.is_finite() && y.is_finite(), "{id}.csv: {l}");
            (f[0].clone(), f[1].clone(), x, y)
        })
        .collect();
    assert!(!v.is_empty(), "{id}.csv has data");
    v
}

/// `cempack solve` of coating Δ = 0.01 R on state 4 sample 0 with bond `model` and angular
/// coefficient `c0`: (S, K in GPa).
fn solve_coating_state4(model: &str, c0: &str) -> (f64, f64) {
    let s = Command::new(env!("CARGO_BIN_EXE_cempack"))
        .args([
            "solve",
            "--state",
            "4",
            "--sample",
            "0",
            "--coating",
            "--delta",
            "0.01",
            "--model",
        ])
        .args([
            model,
            "--c0",
            c0,
            "--tol",
            "1e-10",
            "--no-uncemented",
            "--json",
        ])
        .output()
        .unwrap();
    assert!(s.status.success(), "{}", String::from_utf8_lossy(&s.stderr));
    let r: serde_json::Value = serde_json::from_slice(&s.stdout).unwrap();
    (
        r["saturation"].as_f64().unwrap(),
        r["bulk_pa"].as_f64().unwrap() * 1e-9,
    )
}

/// The K (GPa) that fig10's panel (a) plots for the series ending in `series` at S = `sat`.
fn fig10_bulk(dir: &Path, series: &str, sat: f64) -> f64 {
    rows(dir, "fig10")
        .into_iter()
        .find(|(p, l, x, _)| {
            p == "(a) bulk" && l.ends_with(series) && (x - sat).abs() <= 1e-12 * sat
        })
        .unwrap_or_else(|| panic!("fig10 has the {series} point at S = {sat}"))
        .3
}

/// Every figure of `dir` is an SVG with labels and data, a PNG of whole panels and a CSV
/// of its points.
fn check_figure_files(dir: &std::path::Path) {
    for id in cempack::figures::ALL {
        let svg = std::fs::read_to_string(dir.join(format!("{id}.svg"))).unwrap();
        assert!(
            svg.starts_with("<svg") && svg.trim_end().ends_with("</svg>"),
            "{id}.svg"
        );
        assert!(svg.contains("<text"), "{id}.svg has axis labels");
        assert!(
            svg.contains("<polyline") || svg.contains("<circle"),
            "{id}.svg has data"
        );
        let png = std::fs::read(dir.join(format!("{id}.png"))).unwrap();
        let (w, h) = png_size(&png);
        let (pw, ph) = (
            cempack::figures::plot::PANEL_W,
            cempack::figures::plot::PANEL_H,
        );
        assert!(w >= pw && w % pw == 0 && h > ph, "{id}.png is {w}×{h}");
        rows(dir, id);
    }
}

/// grid.csv of `dir`: one row per solve with a units header; its Δ = 0.01 coating row
/// carries `cempack solve`'s K (`k_gpa`, GPa), its c0 = 0 slab column the c0 = 0 solve's
/// (softer than `k_slab`, the c0 = 1 slab K), and its slab bridging rows the fit rows'
/// rigid-punch reference (which does not depend on the bond model).
fn check_grid(dir: &std::path::Path, k_gpa: f64, k_slab: f64) {
    let grid = std::fs::read_to_string(dir.join("grid.csv")).unwrap();
    assert!(
        grid.contains("\n# pack: sample 0 sha256 "),
        "grid.csv provenance"
    );
    let mut lines = cempack::provenance::strip_comments(&grid).lines();
    let head = fields(lines.next().unwrap());
    let col = |name: &str| {
        head.iter()
            .position(|h| h.split(' ').next() == Some(name))
            .unwrap_or_else(|| panic!("grid.csv has {name}"))
    };
    assert!(head.iter().any(|h| h == "bulk_pa [Pa]"), "{head:?}");
    let (cs, cv, ck) = (col("series"), col("value"), col("bulk_pa"));
    let rows_g: Vec<Vec<String>> = lines.map(fields).collect();
    assert!(rows_g.iter().all(|r| r.len() == head.len()));
    let row = rows_g
        .iter()
        .find(|r| r[cs] == "coating" && r[cv].parse::<f64>().unwrap() == 0.01)
        .expect("grid.csv has the Δ = 0.01 coating row");
    let k_grid = row[ck].parse::<f64>().unwrap() * 1e-9;
    assert!(
        (k_grid - k_gpa).abs() <= 1e-4 * k_gpa,
        "{k_grid} vs {k_gpa}"
    );
    // The slab pack's c0 = 0 slab solve (`slab_c0_0.`) is the same scenario as cempack
    // solve --model table --c0 0, and softer than the c0 = 1 one.
    let (_, k_slab0) = solve_coating_state4("table", "0");
    let k_grid0 = row[col("slab_c0_0.bulk_pa")].parse::<f64>().unwrap() * 1e-9;
    assert!(
        (k_grid0 - k_slab0).abs() <= 1e-4 * k_slab0,
        "{k_grid0} vs {k_slab0}"
    );
    assert!(k_slab0 < k_slab, "c0 = 0 {k_slab0} vs c0 = 1 {k_slab}");
    // State 4 is also Fig. 14's pack here, as the only pack given.
    let (kr, skr) = (col("bulk_rigid_punch_pa"), col("slab.bulk_rigid_punch_pa"));
    let bridging: Vec<&Vec<String>> = rows_g
        .iter()
        .filter(|r| r[cs].starts_with("bridging"))
        .collect();
    assert!(!bridging.is_empty());
    for r in bridging {
        let (a, b): (f64, f64) = (r[kr].parse().unwrap(), r[skr].parse().unwrap());
        assert!(
            a > 0.0 && (a - b).abs() <= 1e-9 * a,
            "rigid K {a} vs slab row {b}"
        );
    }
}

/// Long (several seconds of solves or DEM steps), not in the default run:
/// `cargo test --test cli figures_smoke::every_figure_is_written_as_svg_png_and_csv -- --ignored`.
#[test]
#[ignore]
fn every_figure_is_written_as_svg_png_and_csv() {
    let dir = tempfile::tempdir().unwrap();
    let o = Command::new(env!("CARGO_BIN_EXE_cempack"))
        .args(["figures", "--quick", "--packs", "4:0", "--out"])
        .arg(dir.path())
        .output()
        .unwrap();
    assert!(o.status.success(), "{}", String::from_utf8_lossy(&o.stderr));
    let out = String::from_utf8(o.stdout).unwrap();
    assert!(out.lines().any(|l| l.starts_with("total ")), "{out}");
    check_figure_files(dir.path());
    // Fig. 10, coating at Δ = 0.01 R on state 4: the plotted K equals cempack solve's. Both
    // solves stop at relative residual ≤ 1e-6 (the figure's grid starts warm), so K agrees
    // to well within 1e-4 relative.
    let (sat, k_gpa) = solve_coating_state4("fit", "1");
    let pt = fig10_bulk(dir.path(), "coating", sat);
    assert!(
        (pt - k_gpa).abs() <= 1e-4 * k_gpa,
        "fig10 K {pt} GPa vs solve {k_gpa} GPa"
    );
    // The same point with slab bonds (the tabulated slab model): fig10's "coating slab"
    // cross equals cempack solve --model table, and differs from the fit point.
    let (_, k_slab) = solve_coating_state4("table", "1");
    let pt = fig10_bulk(dir.path(), "coating slab", sat);
    assert!(
        (pt - k_slab).abs() <= 1e-4 * k_slab,
        "fig10 slab K {pt} GPa vs solve {k_slab} GPa"
    );
    assert!((k_slab - k_gpa).abs() > 1e-3 * k_gpa, "slab and fit differ");
    check_grid(dir.path(), k_gpa, k_slab);
}

#[test]
fn unknown_figure_or_pack_is_refused() {
    for args in [
        ["--only", "fig99"],
        ["--packs", "9"],
        ["--packs", "4:99"],
        ["--packs", "4:x"],
    ] {
        let o = Command::new(env!("CARGO_BIN_EXE_cempack"))
            .args(["figures", "--out", "/tmp/never"])
            .args(args)
            .output()
            .unwrap();
        assert_eq!(o.status.code(), Some(2), "{args:?}");
        let err = String::from_utf8_lossy(&o.stderr);
        assert_eq!(err.trim().lines().count(), 1, "one-line error: {err}");
    }
}

/// `--packs STATE:SAMPLE` keeps one sample; `--packs STATE` keeps all shipped ones.
#[test]
fn packs_option_selects_one_sample_or_all() {
    let all = cempack::figures::parse_packs("2").unwrap();
    let shipped = cempack::assets::available_samples(2);
    assert!(
        shipped.len() > 1,
        "state 2 ships several samples: {shipped:?}"
    );
    assert_eq!(all[0].samples, shipped);
    let one = cempack::figures::parse_packs("2:1, 4:0").unwrap();
    assert_eq!(one.len(), 2);
    assert_eq!(
        (one[0].label.as_str(), &one[0].samples[..]),
        ("state 2 sample 1", &[1][..])
    );
    assert_eq!(
        (one[1].label.as_str(), &one[1].samples[..]),
        ("state 4 sample 0", &[0][..])
    );
}
