//! `cempack figures` smoke test on the embedded pack (quick settings): every figure is
//! written as SVG and PNG, the SVG is a complete document and the PNG has a valid header
//! with the expected size.

use std::process::Command;

fn png_size(bytes: &[u8]) -> (u32, u32) {
    assert_eq!(&bytes[..8], b"\x89PNG\r\n\x1a\n", "PNG signature");
    assert_eq!(&bytes[12..16], b"IHDR");
    let be = |o: usize| u32::from_be_bytes(bytes[o..o + 4].try_into().unwrap());
    (be(16), be(20))
}

#[test]
fn every_figure_is_written_as_svg_and_png() {
    let dir = tempfile::tempdir().unwrap();
    let o = Command::new(env!("CARGO_BIN_EXE_cempack"))
        .args(["figures", "--quick", "--out"])
        .arg(dir.path())
        .output()
        .unwrap();
    assert!(o.status.success(), "{}", String::from_utf8_lossy(&o.stderr));
    let out = String::from_utf8(o.stdout).unwrap();
    assert!(out.lines().any(|l| l.starts_with("total ")), "{out}");
    for id in cempack::figures::ALL {
        let svg = std::fs::read_to_string(dir.path().join(format!("{id}.svg"))).unwrap();
        assert!(
            svg.starts_with("<svg") && svg.trim_end().ends_with("</svg>"),
            "{id}.svg"
        );
        assert!(svg.contains("<text"), "{id}.svg has axis labels");
        assert!(
            svg.contains("<polyline") || svg.contains("<circle"),
            "{id}.svg has data"
        );
        let png = std::fs::read(dir.path().join(format!("{id}.png"))).unwrap();
        let (w, h) = png_size(&png);
        assert!(w >= 560 && h == 470, "{id}.png is {w}×{h}");
    }
}

#[test]
fn unknown_figure_is_refused() {
    let o = Command::new(env!("CARGO_BIN_EXE_cempack"))
        .args(["figures", "--out", "/tmp/never", "--only", "fig99"])
        .output()
        .unwrap();
    assert_eq!(o.status.code(), Some(2));
}
