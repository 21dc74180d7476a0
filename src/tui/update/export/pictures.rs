//! The exports of the network's pictures, the bond forces and the sensitivities: their
//! data as CSV and each as a figure (the histogram as bars, the slice as circles and
//! segments, the sensitivities as a tornado).

use super::{col, csv, panel, pin_label, pinned_file};
use crate::figures::plot::{Panel, Series};
use crate::tui::state::app::App;
use crate::tui::state::compare::{differing_bonds, pinned_slices};
use crate::tui::state::sensitivity::{Sensitivity, State, pinned_slope};
use crate::tui::worker::compute::Slice;

pub(super) fn histogram(app: &App, title: &str) -> (Vec<(String, String)>, Option<Panel>) {
    let Some((h, _, _)) = app.picture_data(|p| p.kn_hist.as_ref()) else {
        return (vec![], None);
    };
    let rows = h
        .counts
        .iter()
        .enumerate()
        .map(|(i, &c)| vec![h.edges[i], h.edges[i + 1], c as f64]);
    let text = csv(
        &[
            col("kn_low", "kn"),
            col("kn_high", "kn"),
            "count [1]".into(),
        ],
        rows,
    );
    let bins: Vec<(f64, f64, f64)> = h
        .counts
        .iter()
        .enumerate()
        .map(|(i, &c)| (h.edges[i], h.edges[i + 1], c as f64))
        .collect();
    let s = Series::bars("bonds per bin", &bins);
    let mut p = panel(title, "k_n (Ẽ_g R)", "bonds", vec![s], false);
    p.x_zero = true;
    (vec![("kn_histogram.csv".into(), text)], Some(p))
}

/// The slice as two tables and a figure: each grain cut by the plane as its circle, each
/// bond as a segment, inside the cell's outline, one unit of R as long in x as in y.
pub(super) fn slice(app: &App, title: &str) -> (Vec<(String, String)>, Option<Panel>) {
    let Some((s, _, _)) = app.picture_data(|p| p.slice.as_ref()) else {
        return (vec![], None);
    };
    let r = |n: &str| format!("{n} [R]");
    let grains_csv = |s: &Slice| {
        csv(
            &[r("x"), r("y"), r("radius")],
            s.grains.iter().map(|g| g.to_vec()),
        )
    };
    let bonds_csv = |s: &Slice| {
        csv(
            &[r("x1"), r("y1"), r("x2"), r("y2")],
            s.bonds.iter().map(|b| b.to_vec()),
        )
    };
    let mut files = vec![
        ("slice_grains.csv".into(), grains_csv(s)),
        ("slice_bonds.csv".into(), bonds_csv(s)),
    ];
    // Each pin's bonds in its own file, its grains too when they are another pack's.
    let pinned = pinned_slices(app);
    for (i, _, p) in &pinned {
        files.push((pinned_file("slice_bonds", *i), bonds_csv(p)));
        if p.grains != s.grains || p.cell != s.cell {
            files.push((pinned_file("slice_grains", *i), grains_csv(p)));
        }
    }
    let l = s.cell;
    let outline = vec![(0.0, 0.0), (l, 0.0), (l, l), (0.0, l), (0.0, 0.0)];
    let mut series = vec![Series::line("", outline).colored(7)];
    for (k, g) in s.grains.iter().enumerate() {
        // A circle as a closed polyline: 32 chords keep it round at slide size.
        let pts = (0..=32)
            .map(|i| {
                let t = std::f64::consts::TAU * i as f64 / 32.0;
                (g[0] + g[2] * t.cos(), g[1] + g[2] * t.sin())
            })
            .collect();
        let label = if k == 0 {
            "grains cut by the plane"
        } else {
            ""
        };
        series.push(Series::line(label, pts).colored(0));
    }
    for (k, b) in s.bonds.iter().enumerate() {
        let label = if k == 0 { "bonds" } else { "" };
        series.push(Series::line(label, vec![(b[0], b[1]), (b[2], b[3])]).colored(3));
    }
    // The pins' bonds where they differ from the current ones, each pin in its colour.
    for (k, (i, _, p)) in pinned.iter().enumerate() {
        for (n, b) in differing_bonds(s, p).iter().enumerate() {
            let label = if n == 0 {
                format!("bonds of {} where they differ", pin_label(app, *i))
            } else {
                String::new()
            };
            series.push(Series::line(label, vec![(b[0], b[1]), (b[2], b[3])]).colored(4 + k));
        }
    }
    let mut p = panel(
        &format!("{title} at z = {} R", crate::tui::format::sig(s.z)),
        "x (R)",
        "y (R)",
        series,
        false,
    );
    p.equal_aspect = true;
    (files, Some(p))
}

/// The bond forces of the forces picture: P(f/⟨f⟩) of the cemented bonds and the
/// uncemented contacts (the engine's densities, one row per bin centre) and the force
/// slice's bonds; the figure plots log10 P against f/⟨f⟩.
pub(super) fn forces(app: &App, title: &str) -> (Vec<(String, String)>, Option<Panel>) {
    let Some(Some(Ok(fp))) = app
        .results
        .forces
        .as_ref()
        .filter(|f| f.generation == app.results.generation)
        .map(|f| f.outcome.as_ref())
    else {
        return (vec![], None);
    };
    let cem = fp.report.cemented.density();
    let unc = fp
        .report
        .uncemented
        .as_ref()
        .map(|u| u.density())
        .unwrap_or_default();
    let mut xs: Vec<f64> = cem.iter().chain(&unc).map(|p| p.0).collect();
    xs.sort_by(f64::total_cmp);
    xs.dedup();
    let at = |v: &[(f64, f64)], x: f64| v.iter().find(|p| p.0 == x).map_or(0.0, |p| p.1);
    let load = &fp.report.load;
    let dist = csv(
        &[
            "f_over_mean [1]".into(),
            format!("p_cemented_{load} [1]"),
            format!("p_uncemented_{load} [1]"),
        ],
        xs.iter().map(|&x| vec![x, at(&cem, x), at(&unc, x)]),
    );
    let r = |n: &str| format!("{n} [R]");
    let bonds = csv(
        &[r("x1"), r("y1"), r("x2"), r("y2"), "f_over_mean [1]".into()],
        fp.slice.bonds.iter().map(|b| {
            let mut row = b.segment.to_vec();
            row.push(b.f);
            row
        }),
    );
    let log = |v: &[(f64, f64)]| v.iter().map(|&(x, p)| (x, p.log10())).collect();
    let mut series = vec![Series::markers("cemented bonds", log(&cem)).colored(0)];
    if !unc.is_empty() {
        series.push(Series::markers("uncemented contacts", log(&unc)).colored(1));
    }
    let mut p = panel(
        &format!("{title}: P(f/⟨f⟩), {load} load"),
        "f/⟨f⟩ (< 0 tension)",
        "log10 P(f/⟨f⟩)",
        series,
        false,
    );
    // A logarithm has no natural zero: the axis spans the densities drawn, unbroken.
    p.y_zero = false;
    p.mark_breaks[1] = false;
    (
        vec![
            ("force_distribution.csv".into(), dist),
            ("force_slice.csv".into(), bonds),
        ],
        Some(p),
    )
}

/// The solved sensitivities: one row per slider (the catalogue id of its parameter, its
/// unit, the two values in that unit, the slopes), as `cempack sweep --sensitivity`
/// computes them, and the tornado: one pair of bars (d ln K/d ln x, d ln G/d ln x) per
/// slider, the largest |d ln K/d ln x| on top, as the picture ranks them.
pub(super) fn sensitivity(app: &App, title: &str) -> (Vec<(String, String)>, Option<Panel>) {
    let Some(s) = &app.results.sensitivity else {
        return (vec![], None);
    };
    let Some(text) = slopes_csv(s) else {
        return (vec![], None);
    };
    let mut files = vec![("sensitivity.csv".to_string(), text)];
    let mut bars = Vec::new();
    for e in &s.entries {
        if let State::Done(sl) = e.state() {
            bars.push((e.control, sl.dlnk_dlnx, sl.dlng_dlnx));
        }
    }
    bars.sort_by(|a, b| b.1.abs().total_cmp(&a.1.abs()));
    let n = bars.len();
    let lo = bars.iter().fold(0.0f64, |m, b| m.min(b.1).min(b.2));
    let (mut k_rects, mut g_rects, mut names) = (Vec::new(), Vec::new(), Vec::new());
    // Each pin's slopes as its markers on the bars' rows, K's beside K's bar.
    let pins = &app.results.pins;
    let mut pin_k: Vec<Vec<(f64, f64)>> = vec![Vec::new(); pins.len()];
    let mut pin_g = pin_k.clone();
    for (i, (control, k, g)) in bars.iter().enumerate() {
        // Slot i spans y ± 0.5: the name on top, K's bar above G's.
        let y = (n - 1 - i) as f64;
        k_rects.push([0.0, y - 0.05, *k, y + 0.2]);
        g_rects.push([0.0, y - 0.3, *g, y - 0.07]);
        names.push((lo, y + 0.48, control.short_label().to_string()));
        for (j, b) in pins.iter().enumerate() {
            if let Some(sl) = pinned_slope(b.sensitivity.as_ref(), *control) {
                pin_k[j].push((sl.dlnk_dlnx, y + 0.075));
                pin_g[j].push((sl.dlng_dlnx, y - 0.185));
            }
        }
    }
    let mut pin_series = Vec::new();
    for (j, b) in pins.iter().enumerate() {
        if let Some(text) = b.sensitivity.as_ref().and_then(slopes_csv) {
            files.push((pinned_file("sensitivity", j), text));
        }
        let name = pin_label(app, j);
        for (what, pts) in [("d ln K", &pin_k[j]), ("d ln G", &pin_g[j])] {
            if !pts.is_empty() {
                pin_series
                    .push(Series::markers(format!("{what}, {name}"), pts.clone()).colored(2 + j));
            }
        }
    }
    let zero = Series::line("", vec![(0.0, -0.5), (0.0, n as f64 - 0.5)]).colored(7);
    let kb = Series {
        rects: k_rects,
        ..Series::line("d ln K / d ln x", vec![])
    }
    .colored(0);
    let gb = Series {
        rects: g_rects,
        ..Series::line("d ln G / d ln x", vec![])
    }
    .colored(1);
    let mut series = vec![zero, kb, gb];
    series.extend(pin_series);
    let mut p = panel(
        title,
        "d ln K / d ln x, d ln G / d ln x (1)",
        "",
        series,
        false,
    );
    p.texts = names;
    p.hide_y_ticks = true;
    p.x_zero = true;
    (files, Some(p))
}

/// The solved slopes of `s` as CSV: one row per slider (the catalogue id of its
/// parameter, its unit, the two values in that unit, the slopes), as `cempack sweep
/// --sensitivity` computes them; `None` before any is solved.
fn slopes_csv(s: &Sensitivity) -> Option<String> {
    let mut text = String::from("param,unit,x_lo,x_hi,dlnK_dlnx [1],dlnG_dlnx [1]\n");
    let mut any = false;
    for e in &s.entries {
        if let State::Done(sl) = e.state() {
            let id = e.control.catalogue_id();
            let unit = crate::catalogue::entry(id).map_or("1", |e| e.unit);
            text.push_str(&format!(
                "{id},{unit},{:e},{:e},{:e},{:e}\n",
                sl.x_lo, sl.x_hi, sl.dlnk_dlnx, sl.dlng_dlnx
            ));
            any = true;
        }
    }
    any.then_some(text)
}
