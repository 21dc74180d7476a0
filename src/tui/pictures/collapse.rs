//! The collapse picture (Fig. 12): K d/⟨k_n⟩ (left) and G d/⟨k_n⟩ (right) against z Φ,
//! the current scenario's point, each pin's with its mark, and the current curve's points
//! as the path the scenario takes along its slider. Both axes start at zero, so that a
//! point's distance from the origin reads as the proportionality the paper finds.

use crate::tui::format::sig;
use crate::tui::pictures::{labels, unavailable};
use crate::tui::state::app::App;
use crate::tui::state::collapse::{Drawn, Point, drawn};
use crate::tui::state::compare::PIN_MARKS;
use crate::tui::theme::Theme;
use ratatui::Frame;
use ratatui::layout::{Constraint, Layout, Rect};
use ratatui::style::Style;
use ratatui::symbols::Marker;
use ratatui::widgets::{Axis, Chart, Dataset, GraphType};

/// The current scenario's mark, and the curve's points' (one sample each).
pub const NOW_MARK: &str = "◆";
pub const PATH_MARK: &str = "•";

/// The header: the current point's numbers with its mark, then the other marks (the
/// panels' axis titles name the quantities).
pub fn caption(app: &App, d: &Drawn) -> String {
    let mut s = match d.now {
        Some((p, _)) => format!(
            "Fig. 12: {NOW_MARK} zΦ {} K {} G {}",
            sig(p.z_phi),
            sig(p.k),
            sig(p.g)
        ),
        None => "Fig. 12: K, G d/⟨kn⟩ vs zΦ".to_string(),
    };
    let pins: String = d.pins.iter().map(|(i, _)| PIN_MARKS[*i]).collect();
    if !pins.is_empty() {
        s.push_str(&format!(" · pinned {pins}"));
    }
    if !d.path.is_empty()
        && let Some(c) = &app.results.curve
    {
        s.push_str(&format!(" · {PATH_MARK} along {}", c.control.short_label()));
    }
    s
}

pub(super) fn draw(app: &App, frame: &mut Frame, head: Rect, body: Rect, th: Theme) {
    let d = drawn(app);
    let tag = d.now.map(|(_, l)| (app.level_tag(l), true));
    crate::tui::pictures::header_tagged(frame, head, th, caption(app, &d), tag);
    if d.now.is_none() && d.pins.is_empty() {
        return unavailable(frame, body, th, "waiting for a solve: K and G are needed");
    }
    let all = || {
        d.now
            .map(|(p, _)| p)
            .into_iter()
            .chain(d.pins.iter().map(|(_, p)| *p))
            .chain(d.path.iter().copied())
    };
    let top = |f: fn(&Point) -> f64| all().map(|p| f(&p)).fold(0.0, f64::max) * 1.1;
    let xb = [0.0, top(|p| p.z_phi).max(1e-12)];
    // One y scale for both panels, so that G's panel reads against K's.
    let yb = [0.0, top(|p| p.k.max(p.g)).max(1e-12)];
    let [left, right] =
        Layout::horizontal([Constraint::Percentage(50), Constraint::Percentage(50)])
            .spacing(1)
            .areas(body);
    panel(
        &d,
        |p| p.k,
        "K d/⟨kn⟩",
        th.bulk(),
        [xb, yb],
        frame,
        left,
        th,
    );
    panel(
        &d,
        |p| p.g,
        "G d/⟨kn⟩",
        th.shear(),
        [xb, yb],
        frame,
        right,
        th,
    );
}

/// One panel: the path, the pins' points, the current point, on bounds `[x, y]`.
#[allow(clippy::too_many_arguments)]
fn panel(
    d: &Drawn,
    y: fn(&Point) -> f64,
    title: &str,
    style: Style,
    [xb, yb]: [[f64; 2]; 2],
    frame: &mut Frame,
    area: Rect,
    th: Theme,
) {
    let xy = |p: &Point| (p.z_phi, y(p));
    let path: Vec<(f64, f64)> = d.path.iter().map(xy).collect();
    let pins: Vec<(usize, [(f64, f64); 1])> = d.pins.iter().map(|(i, p)| (*i, [xy(p)])).collect();
    let now: Vec<(f64, f64)> = d.now.iter().map(|(p, _)| xy(p)).collect();
    let mut ds = vec![mark_ds(&path, PATH_MARK, th.dim())];
    for (i, p) in &pins {
        ds.push(mark_ds(p, PIN_MARKS[*i], th.dim()));
    }
    ds.push(mark_ds(&now, NOW_MARK, style));
    let chart = Chart::new(ds)
        .legend_position(None)
        .x_axis(Axis::default().title("zΦ").bounds(xb).labels(labels(xb)))
        .y_axis(Axis::default().title(title).bounds(yb).labels(labels(yb)));
    frame.render_widget(chart, area);
}

fn mark_ds<'a>(d: &'a [(f64, f64)], mark: &'static str, style: Style) -> Dataset<'a> {
    Dataset::default()
        .marker(Marker::Custom(mark.chars().next().unwrap_or('•')))
        .graph_type(GraphType::Scatter)
        .style(style)
        .data(d)
}

/// The explain pane's rows for the collapse picture (`i` with it on the whole screen).
pub fn explain_rows(app: &App) -> Vec<(String, String)> {
    let d = drawn(app);
    let mut rows = vec![
        (
            String::new(),
            "Fig. 12: the moduli over the bond stiffness, against the bond density".into(),
        ),
        (
            "what".into(),
            "K d/⟨k_n⟩ and G d/⟨k_n⟩: each modulus times the grain diameter d = 2R, over \
             the mean normal stiffness of the bonds ⟨k_n⟩ (a stiffness per length, as a \
             modulus is); zΦ: bonds per grain times the solid fraction, the number of bonds \
             per unit volume in grain units"
                .into(),
        ),
        (
            "why".into(),
            "the paper finds every state and both morphologies near one nearly linear \
             curve here (section 3.4): the moduli are set by how stiff the bonds are and \
             how many there are. What remains, K/Kᵛ and G/Gᵛ, is set mostly by z* \
             (Fig. 15): the less coordinated, the further K and G fall below those estimates"
                .into(),
        ),
        (
            "marks".into(),
            format!(
                "{NOW_MARK} this scenario (its report's K, G, ⟨k_n⟩, z, Φ), ∘ × + the pinned \
                 ones, {PATH_MARK} the curve's points along its slider (one sample each)"
            ),
        ),
    ];
    if let Some((p, l)) = d.now {
        rows.push((
            "numbers".into(),
            format!(
                "zΦ {}, K d/⟨k_n⟩ {}, G d/⟨k_n⟩ {} ({})",
                sig(p.z_phi),
                sig(p.k),
                sig(p.g),
                app.level_words(l)
            ),
        ));
    }
    rows
}
