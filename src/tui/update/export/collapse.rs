//! The collapse picture's export (Fig. 12): one row per point drawn (the current
//! scenario, each pin, the curve's points), with the report fields the point is made of
//! beside it, and the figure's two panels as the paper draws them.

use super::col;
use crate::figures::plot::{Panel, Series};
use crate::scenario::SampleValues;
use crate::tui::state::app::App;
use crate::tui::state::collapse::{Point, drawn, of_values};
use crate::tui::state::compare::{PIN_MARKS, pin_name};

/// The CSV file and the figure's panels; nothing without a point to draw.
pub(super) fn collapse(app: &App, title: &str) -> (Vec<(String, String)>, Vec<Panel>) {
    let d = drawn(app);
    if d.now.is_none() && d.pins.is_empty() {
        return (vec![], vec![]);
    }
    let sc = &app.edit.scenario;
    // (name in the file and the legend, the values the point is made of, the point)
    let mut rows: Vec<(String, SampleValues, Point)> = Vec::new();
    // The report the picture's current point was read from (the same pick).
    if let Some((p, _)) = d.now
        && let Some((_, o, true)) = app.results.pick(|o| o.report.values.bulk_pa.is_some())
    {
        rows.push(("now".into(), o.report.values.clone(), p));
    }
    let level = d
        .now
        .map_or(crate::tui::worker::compute::Level::Full, |(_, l)| l);
    for (i, p) in &d.pins {
        let b = &app.results.pins[*i];
        if let Some(r) = b.report(level, |r| r.values.bulk_pa.is_some()) {
            let name = format!("pinned {}: {}", PIN_MARKS[*i], pin_name(sc, &b.scenario));
            rows.push((name, r.values.clone(), *p));
        }
    }
    let mut path = Vec::new();
    if let Some(c) = &app.results.curve
        && c.key.materials == sc.materials
    {
        let e = sc.materials.grain.e_tilde_pa();
        for (v, x) in c.points.iter().zip(&c.xs) {
            if let Some(v) = v
                && let Some(p) = of_values(v, e)
            {
                let name = format!("curve {} {}", c.control.short_label(), x);
                rows.push((name, v.clone(), p));
                path.push(p);
            }
        }
    }
    let header = [
        "point".to_string(),
        "z_phi [1]".into(),
        "kd_over_kn [1]".into(),
        "gd_over_kn [1]".into(),
        col("bulk_pa", "bulk_pa"),
        col("shear_pa", "shear_pa"),
        col("kn_mean_egr", "kn_mean_egr"),
        col("z", "z"),
        col("phi", "phi"),
    ];
    let mut text = header.join(",");
    text.push('\n');
    for (name, v, p) in &rows {
        let nums = [
            p.z_phi,
            p.k,
            p.g,
            v.bulk_pa.unwrap_or(f64::NAN),
            v.shear_pa.unwrap_or(f64::NAN),
            v.network.kn_mean_egr,
            v.network.z,
            v.network.phi,
        ];
        let cells: Vec<String> = nums.iter().map(|x| format!("{x:e}")).collect();
        text.push_str(&format!(
            "\"{}\",{}\n",
            name.replace('"', "'"),
            cells.join(",")
        ));
    }
    let panel_of = |sub: &str, y_label: &str, y: fn(&Point) -> f64| {
        let mut series = Vec::new();
        for (k, (name, _, p)) in rows.iter().enumerate() {
            if name.starts_with("curve ") {
                continue;
            }
            series.push(Series::markers(name.clone(), vec![(p.z_phi, y(p))]).colored(k));
        }
        if !path.is_empty() {
            let label = app.results.curve.as_ref().map_or("curve".to_string(), |c| {
                format!("curve along {} (one sample each)", c.control.short_label())
            });
            let pts = path.iter().map(|p| (p.z_phi, y(p))).collect();
            series.push(Series::markers(label, pts).colored(7));
        }
        let mut p = super::panel(&format!("{title} {sub}"), "z Φ", y_label, series, false);
        p.x_zero = true;
        p
    };
    let panels = vec![
        panel_of("(a) bulk", "K d / ⟨k_n⟩", |p| p.k),
        panel_of("(b) shear", "G d / ⟨k_n⟩", |p| p.g),
    ];
    (vec![("collapse.csv".into(), text)], panels)
}
