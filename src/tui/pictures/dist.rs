//! The distributions: the coordination number z against the bonding range h, the
//! histogram of the bond stiffnesses k_n and the pressure profile under one bond.

use crate::network::Morphology;
use crate::tui::format::sig;
use crate::tui::pictures::{bounds, header, labels, line_ds, unavailable};
use crate::tui::state::app::App;
use crate::tui::state::compare::PIN_MARKS;
use crate::tui::theme::Theme;
use crate::tui::worker::compute::{BondPane, Pictures};
use ratatui::Frame;
use ratatui::layout::{Constraint, Layout, Rect};
use ratatui::symbols::Marker;
use ratatui::text::Line;
use ratatui::widgets::{Axis, Bar, BarChart, BarGroup, Chart, Dataset, GraphType, Paragraph};

pub(super) fn z_of_h(app: &App, frame: &mut Frame, head: Rect, body: Rect, th: Theme) {
    let Some((pts, level, fresh)) = app.picture_data(|p| p.z_of_h.as_ref()) else {
        header(
            frame,
            head,
            th,
            "z(h): coordination number vs bonding range".into(),
            None,
        );
        return unavailable(frame, body, th, "z(h) not available from the engine");
    };
    // The bonding range of the scenario, in d: h0 for bridging, 2Δ/d = Δ/R for coating.
    let (mark, name) = match app.edit.scenario.morphology {
        Morphology::Bridging { h0_d, .. } => (h0_d, "h0"),
        Morphology::Coating { delta } => (delta, "2Δ"),
    };
    header(
        frame,
        head,
        th,
        format!(
            "z (─) vs h/d, Fig. 5; │ marks {name} = {} d{}",
            sig(mark),
            pinned_label(app)
        ),
        Some((level, fresh)),
    );
    let base = pinned_points(app, |p| p.z_of_h.as_ref());
    let marks = pin_mark_points(&base);
    let all_base = || base.iter().flat_map(|(_, p)| p.iter());
    let xb = bounds(pts.iter().chain(all_base()).map(|p| p.0).chain([mark]));
    // z starts near the uncemented coordination, not at 0: the axis spans the data, and
    // its break mark says so.
    let yd = bounds(pts.iter().chain(all_base()).map(|p| p.1));
    let pad = 0.05 * (yd[1] - yd[0]);
    let yb = [yd[0] - pad, yd[1] + pad];
    let line = [(mark, yb[0]), (mark, yb[1])];
    let ds = vec![
        Dataset::default()
            .name("z")
            .marker(Marker::Braille)
            .graph_type(GraphType::Line)
            .style(th.bulk())
            .data(pts),
        Dataset::default()
            .name(name)
            .marker(Marker::Dot)
            .graph_type(GraphType::Line)
            .style(th.accent())
            .data(&line),
    ];
    let ds: Vec<Dataset> = ds
        .into_iter()
        .chain(pin_datasets(&base, &marks, th))
        .collect();
    let chart = Chart::new(ds)
        .legend_position(None)
        .x_axis(Axis::default().title("h/d").bounds(xb).labels(labels(xb)))
        .y_axis(Axis::default().title("z").bounds(yb).labels(labels(yb)));
    frame.render_widget(chart, body);
    crate::tui::pictures::mark_breaks(frame, body, [Some(xb), Some(yb)], th);
}

/// The header's note on the pinned scenarios' lines in a picture: dim, each marked with
/// its pin's mark.
fn pinned_label(app: &App) -> String {
    let n = app.results.pins.len();
    if n == 0 {
        return String::new();
    }
    let marks: String = PIN_MARKS[..n].concat();
    format!(" · pinned: dim {marks}")
}

/// Each pin's points of the curve `pick` chooses, by pin index (pins without it are left
/// out).
fn pinned_points(
    app: &App,
    pick: impl Fn(&Pictures) -> Option<&Vec<(f64, f64)>>,
) -> Vec<(usize, &[(f64, f64)])> {
    app.results
        .pins
        .iter()
        .enumerate()
        .filter_map(|(i, b)| b.picture(&pick).map(|v| (i, v.as_slice())))
        .collect()
}

/// A few of each pinned line's points (about `MARKS_PER_LINE`, evenly spaced) where its
/// pin's mark is drawn, so that the dim lines can be told apart.
fn pin_mark_points(base: &[(usize, &[(f64, f64)])]) -> Vec<(usize, Vec<(f64, f64)>)> {
    const MARKS_PER_LINE: usize = 6;
    base.iter()
        .map(|(i, pts)| {
            let step = (pts.len() / MARKS_PER_LINE).max(1);
            (*i, pts.iter().step_by(step).copied().collect())
        })
        .collect()
}

/// The datasets of the pinned lines: each dim, with its marks over it.
fn pin_datasets<'a>(
    base: &[(usize, &'a [(f64, f64)])],
    marks: &'a [(usize, Vec<(f64, f64)>)],
    th: Theme,
) -> Vec<Dataset<'a>> {
    let mut ds: Vec<Dataset<'a>> = base.iter().map(|(_, p)| line_ds(p, th.dim())).collect();
    for (i, m) in marks {
        ds.push(
            Dataset::default()
                .marker(Marker::Custom(PIN_MARKS[*i].chars().next().unwrap_or('∘')))
                .graph_type(GraphType::Scatter)
                .style(th.dim())
                .data(m),
        );
    }
    ds
}

/// The pinned scenarios' histograms, summed up for the header (each after its mark).
fn pinned_histogram(app: &App) -> String {
    app.results
        .pins
        .iter()
        .enumerate()
        .filter_map(|(i, b)| {
            let h = b.picture(|p| p.kn_hist.as_ref())?;
            Some(format!(
                " · pinned {}: {} bonds, tallest {}",
                PIN_MARKS[i],
                h.counts.iter().sum::<u64>(),
                h.counts.iter().copied().max().unwrap_or(0)
            ))
        })
        .collect()
}

pub(super) fn histogram(app: &App, frame: &mut Frame, head: Rect, body: Rect, th: Theme) {
    let Some((h, level, fresh)) = app.picture_data(|p| p.kn_hist.as_ref()) else {
        header(frame, head, th, "bond stiffness histogram".into(), None);
        return unavailable(
            frame,
            body,
            th,
            "k_n histogram not available from the engine",
        );
    };
    let n = h.counts.len().max(1);
    let total: u64 = h.counts.iter().sum();
    let top = h.counts.iter().copied().max().unwrap_or(0);
    header(
        frame,
        head,
        th,
        format!(
            "bonds per k_n/(ẼgR) bin: {total} bonds in {n} bins, tallest {top}{}",
            pinned_histogram(app)
        ),
        Some((level, fresh)),
    );
    // Bars with their counts on top, a y label column with the tallest count, and the
    // k_n axis (bin edges) underneath.
    let [yaxis, plot] = Layout::horizontal([Constraint::Length(6), Constraint::Min(1)]).areas(body);
    let [bars_area, xaxis] =
        Layout::vertical([Constraint::Min(1), Constraint::Length(2)]).areas(plot);
    let width = ((bars_area.width as usize / n).max(2) as u16).min(12);
    let bars: Vec<Bar> = h
        .counts
        .iter()
        .map(|&c| {
            let label = c.to_string();
            let text = if label.len() < width as usize {
                label
            } else {
                String::new()
            };
            Bar::default().value(c).text_value(text)
        })
        .collect();
    let chart = BarChart::default()
        .data(BarGroup::default().bars(&bars))
        .bar_width(width - 1)
        .bar_gap(1)
        .bar_style(th.bulk())
        .value_style(th.selected());
    frame.render_widget(chart, bars_area);
    let ylab = vec![
        Line::raw(format!("{top:>5}")),
        Line::raw(format!("{:>5}", "count")),
    ];
    frame.render_widget(Paragraph::new(ylab), yaxis);
    let lo = h.edges.first().copied().unwrap_or(0.0);
    let hi = h.edges.last().copied().unwrap_or(0.0);
    let used = (width as usize * n).min(xaxis.width as usize);
    let (a, b) = (sig(lo), sig(hi));
    let mid = "k_n/(ẼgR)";
    let gap = used.saturating_sub(a.chars().count() + b.chars().count() + mid.chars().count());
    let axis = vec![
        Line::raw("─".repeat(used)),
        Line::raw(format!(
            "{a}{}{mid}{}{b}",
            " ".repeat(gap / 2),
            " ".repeat(gap - gap / 2)
        )),
    ];
    frame.render_widget(Paragraph::new(axis), xaxis);
}

/// Width of the bond pane beside the pressure profile, in columns.
const BOND_PANE_WIDTH: u16 = 28;

/// The bond pane's lines: the bond's radius and model, Λ_n, Λ_t, β_n, β_t, and its
/// stiffness against the rigid bond at a point contact (b/a = 0).
pub fn bond_lines(b: &BondPane) -> Vec<Line<'static>> {
    let mut v = vec![
        Line::raw(format!("bond a/R {} ({})", sig(b.alpha), b.model)),
        Line::raw(format!(
            "Λn {}  Λt(1−ν/2) {}",
            sig(b.lambda_n),
            sig(b.lambda_t_eff)
        )),
        Line::raw(format!("βn {}  βt {}", sig(b.beta_n), sig(b.beta_t))),
        Line::raw("at contact γ 0, b/a 0:"),
        Line::raw(format!(
            "kn/knᴿ {}  kt/ktᴿ {}",
            sig(b.kn_over_knr),
            sig(b.kt_over_ktr)
        )),
    ];
    if b.extrapolated {
        v.push(Line::raw("⚠ outside the model's range"));
    }
    v
}

/// The `i` pane of the bond picture (the pressure profile and the bond pane).
pub fn bond_explain_rows(app: &App) -> Vec<(String, String)> {
    let mut rows = vec![
        (
            String::new(),
            "one bond: its traction and its stiffness".to_string(),
        ),
        (
            "left".into(),
            "the normal traction p(ρ) the cement exerts on a grain under a bond at a contact, \
             from the slab model (section 4): stiffest at the rim"
                .into(),
        ),
        (
            "Λn".into(),
            "2 M_c/(π Ẽ_g): cement against grain stiffness in compression (eq. 5)".into(),
        ),
        (
            "Λt(1−ν/2)".into(),
            "2 G_c/(π E*_g): the same in shear (eq. 9)".into(),
        ),
        (
            "βn, βt".into(),
            "a/R over Λn and over Λt(1−ν/2) (eqs. 6, 10): large β, a wide soft bond whose \
             stiffness the cement sets; small β, the grains set it"
                .into(),
        ),
        (
            "kn/knᴿ".into(),
            "the bond's stiffness over the rigid bond's of the same radius (Appendix A), \
             at a point contact (gap γ = 0, Hertz radius b/a = 0); kt/ktᴿ in shear"
                .into(),
        ),
    ];
    if let Some((b, _, _)) = app.picture_data(|p| p.bond.as_ref()) {
        rows.push((
            "values".into(),
            bond_lines(b)
                .iter()
                .map(|l| l.to_string())
                .collect::<Vec<_>>()
                .join(" · "),
        ));
    }
    rows.push(("same as".into(), "cempack bond --alpha α --gamma 0".into()));
    rows
}

pub(super) fn pressure(app: &App, frame: &mut Frame, head: Rect, body: Rect, th: Theme) {
    let Some((pts, level, fresh)) = app.picture_data(|p| p.pressure.as_ref()) else {
        header(
            frame,
            head,
            th,
            "pressure under one bond (slab model)".into(),
            None,
        );
        return unavailable(
            frame,
            body,
            th,
            "not available: the engine does not expose the slab pressure profile p(ρ)",
        );
    };
    header(
        frame,
        head,
        th,
        format!(
            "traction p(ρ)/(Ẽg δ/a) under a bond at a contact (γ = 0) vs ρ = r/a; slab §4{}",
            pinned_label(app)
        ),
        Some((level, fresh)),
    );
    let body = match app.picture_data(|p| p.bond.as_ref()) {
        Some((b, _, _)) => {
            let [chart, pane] =
                Layout::horizontal([Constraint::Min(20), Constraint::Length(BOND_PANE_WIDTH)])
                    .spacing(2)
                    .areas(body);
            frame.render_widget(Paragraph::new(bond_lines(b)).style(th.dim()), pane);
            chart
        }
        None => body,
    };
    let base = pinned_points(app, |p| p.pressure.as_ref());
    let marks = pin_mark_points(&base);
    let xb = [0.0, 1.0];
    let yb = [
        0.0,
        bounds(
            pts.iter()
                .chain(base.iter().flat_map(|(_, p)| p.iter()))
                .map(|p| p.1),
        )[1] * 1.05,
    ];
    let mut ds = vec![
        Dataset::default()
            .name("p")
            .marker(Marker::Braille)
            .graph_type(GraphType::Line)
            .style(th.bulk())
            .data(pts),
    ];
    ds.extend(pin_datasets(&base, &marks, th));
    let chart = Chart::new(ds)
        .legend_position(None)
        .x_axis(
            Axis::default()
                .title("ρ = r/a")
                .bounds(xb)
                .labels(labels(xb)),
        )
        .y_axis(
            Axis::default()
                .title("p/(Ẽg δ/a)")
                .bounds(yb)
                .labels(labels(yb)),
        );
    frame.render_widget(chart, body);
}
