//! The controls panel (left) and the results panel (right).

use super::app::App;
use super::compute::{Level, Numbers, Val};
use super::controls::{self, Control};
use super::view::Theme;
use crate::scenario::PackSource;
use ratatui::Frame;
use ratatui::layout::Rect;
use ratatui::text::{Line, Span};
use ratatui::widgets::{Block, Borders, Paragraph};

/// Draw the controls: label, value, and a slider bar for the sliders.
pub fn controls(app: &App, frame: &mut Frame, area: Rect, th: Theme) {
    let inner_w = area.width as usize;
    let bar_w = inner_w.saturating_sub(2 + 8 + 10);
    let mut lines = Vec::new();
    let sel = app.selected_control();
    for c in app.controls() {
        if c == Control::Grain {
            lines.push(Line::styled(
                format!("{:─^w$}", " advanced ", w = inner_w),
                th.dim(),
            ));
        }
        let selected = c == sel;
        let marker = if selected { "▶ " } else { "  " };
        let mut value = c.display(&app.scenario);
        let mut value_style = ratatui::style::Style::new();
        if c == Control::State
            && let PackSource::State(n) = app.scenario.source
            && !app.shipped_states.contains(&n)
        {
            value.push_str(" n/a");
            value_style = th.dim();
        }
        let bar = match (c.range(), c.value(&app.scenario)) {
            (Some(r), Some(v)) => slider_bar(r.fraction(v), bar_w),
            _ => String::new(),
        };
        let label = Span::raw(format!("{marker}{:<8}", c.label()));
        let mut spans = vec![
            label,
            Span::styled(format!("{value:<10}"), value_style),
            Span::styled(bar, th.dim()),
        ];
        if selected {
            for s in &mut spans[..2] {
                s.style = th.selected();
            }
        }
        lines.push(Line::from(spans));
    }
    frame.render_widget(Paragraph::new(lines).block(panel_block(" controls ")), area);
}

/// The panels' frame: a title rule on top, no sides (the picture keeps the height).
pub fn panel_block(title: &str) -> Block<'_> {
    Block::new().borders(Borders::TOP).title(title)
}

/// A text slider `──●────` of `width` cells with the knob at fraction `f` (0–1).
pub fn slider_bar(f: f64, width: usize) -> String {
    if width == 0 {
        return String::new();
    }
    let f = if f.is_nan() { 0.0 } else { f.clamp(0.0, 1.0) };
    let knob = ((f * (width - 1) as f64).round() as usize).min(width - 1);
    (0..width)
        .map(|i| match i.cmp(&knob) {
            std::cmp::Ordering::Less => '━',
            std::cmp::Ordering::Equal => '●',
            std::cmp::Ordering::Greater => '─',
        })
        .collect()
}

/// One value as the results panel prints it: `v` in `scale` units with its spread, if
/// any, to the value's precision.
fn fmt(v: Val, scale: f64) -> String {
    super::format::pm(v.v / scale, v.std.map(|s| s / scale))
}

/// Three significant digits ([`super::format::sig`]).
pub fn sig(x: f64) -> String {
    super::format::sig(x)
}

type Get = fn(&Numbers) -> Option<Val>;

/// A results row being built: text spans and the weakest level behind them.
struct Row<'a> {
    spans: Vec<Span<'a>>,
    level: Option<Level>,
    stale: bool,
    app: &'a App,
}

impl<'a> Row<'a> {
    fn new(app: &'a App) -> Self {
        Row {
            spans: Vec::new(),
            level: None,
            stale: false,
            app,
        }
    }
    fn note(&mut self, l: Level, fresh: bool) {
        self.level = Some(self.level.map_or(l, |x| x.min(l)));
        self.stale |= !fresh;
    }
    /// `label value` with the value in units of `scale`.
    fn val(mut self, label: &'a str, get: Get, scale: f64) -> Self {
        let text = match self.app.number(get) {
            Some((v, l, fresh)) => {
                self.note(l, fresh);
                fmt(v, scale)
            }
            None => "–".into(),
        };
        self.spans.push(Span::raw(format!("{label} {text}  ")));
        self
    }
    /// `label a/b`, both from one outcome (never a ratio across scenarios).
    fn ratio(mut self, label: &'a str, a: Get, b: Get) -> Self {
        let text = match self.app.pair(a, b) {
            Some((x, y, l, fresh)) if y.v != 0.0 => {
                self.note(l, fresh);
                sig(x.v / y.v)
            }
            _ => "–".into(),
        };
        self.spans.push(Span::raw(format!("{label} {text}  ")));
        self
    }
    fn text(mut self, t: &'a str) -> Self {
        self.spans.push(Span::raw(t));
        self
    }
    fn styled(mut self, t: String, style: ratatui::style::Style) -> Self {
        self.spans.push(Span::styled(t, style));
        self
    }
    /// The finished line with the level tag right-aligned at `width`.
    fn line(self, width: usize, th: Theme) -> Line<'a> {
        let used: usize = self.spans.iter().map(|s| s.content.chars().count()).sum();
        let (tag, style) = match self.level {
            None => (String::new(), th.dim()),
            Some(l) if self.stale => (format!("~{}", l.tag()), th.dim()),
            Some(Level::Full) => (Level::Full.tag().to_string(), th.good()),
            Some(l) => (l.tag().to_string(), th.accent()),
        };
        // The tag gives way when the row needs the whole width.
        let tag = if used + 1 + tag.chars().count() > width {
            String::new()
        } else {
            tag
        };
        let pad = width.saturating_sub(used + tag.chars().count());
        let mut spans = self.spans;
        if self.stale {
            for s in &mut spans {
                s.style = th.dim();
            }
        }
        spans.push(Span::raw(" ".repeat(pad)));
        spans.push(Span::styled(tag, style));
        Line::from(spans)
    }
}

const MPA: f64 = 1e6;

/// Draw the results: numbers with the level that produced each row.
pub fn results(app: &App, frame: &mut Frame, area: Rect, th: Theme) {
    let w = area.width as usize;
    let mut lines = vec![Line::styled(
        super::format::fit(&pack_line(app), w),
        th.accent(),
    )];
    let r = |a| Row::new(a);
    lines.push(
        r(app)
            .val("z", |n| n.z, 1.0)
            .val("z*", |n| n.z_star, 1.0)
            .text("(bonds)")
            .line(w, th),
    );
    lines.push(
        r(app)
            .val("x1", |n| n.x1, 1.0)
            .val("S", |n| n.saturation, 1.0)
            .line(w, th),
    );
    lines.push(
        r(app)
            .val("⟨kn⟩", |n| n.kn_mean, 1.0)
            .val("⟨kt⟩", |n| n.kt_mean, 1.0)
            .text("ẼgR")
            .line(w, th),
    );
    lines.push(
        r(app)
            .val("K", |n| n.bulk_pa, MPA)
            .val("G", |n| n.shear_pa, MPA)
            .text("MPa")
            .line(w, th),
    );
    lines.push(
        r(app)
            .ratio("K/K0", |n| n.bulk_pa, |n| n.bulk0_pa)
            .ratio("G/G0", |n| n.shear_pa, |n| n.shear0_pa)
            .ratio("G/K", |n| n.shear_pa, |n| n.bulk_pa)
            .line(w, th),
    );
    lines.push(
        r(app)
            .val("Vp", |n| n.vp_m_s, 1.0)
            .val("Vs", |n| n.vs_m_s, 1.0)
            .text("m/s  ")
            .val("ν*", |n| n.poisson, 1.0)
            .line(w, th),
    );
    lines.push(
        r(app)
            .ratio("K/Kᵛ", |n| n.bulk_pa, |n| n.bulk_voigt_pa)
            .ratio("G/Gᵛ", |n| n.shear_pa, |n| n.shear_voigt_pa)
            .ratio("Kᴿ/K", |n| n.bulk_reuss_pa, |n| n.bulk_pa)
            .line(w, th),
    );
    lines.push(
        r(app)
            .val("Voigt K", |n| n.bulk_voigt_pa, MPA)
            .val("G", |n| n.shear_voigt_pa, MPA)
            .text("MPa")
            .line(w, th),
    );
    let dn = r(app)
        .val("DN K", |n| n.bulk_dn_pa, MPA)
        .val("G", |n| n.shear_dn_pa, MPA)
        .text("MPa");
    let dn = match super::validity::dvorkin_nur(&app.scenario) {
        Some(_) => dn.styled(" outside validity".into(), th.error()),
        None => dn,
    };
    lines.push(dn.line(w, th));
    lines.push(levels_line(app, th, w));
    frame.render_widget(Paragraph::new(lines).block(panel_block(" results ")), area);
}

/// Pressure in kPa as the header shows it: kPa below 1000, else MPa.
fn pressure(kpa: f64) -> String {
    if kpa >= 1000.0 {
        format!("{} MPa", sig(kpa / 1e3))
    } else {
        format!("{} kPa", sig(kpa))
    }
}

/// What pack the numbers are on: the paper's state data (its z*c is the contact
/// coordination of Tables 1–2, not the bond network's z*), or the engine's description.
fn pack_line(app: &App) -> String {
    let engine = app.best().and_then(|(_, o, _)| o.pack.clone());
    match &app.scenario.source {
        PackSource::State(n) => {
            let paper = controls::paper_state(*n)
                .map(|(p, kpa, phi, z)| format!("({p}, {}) paper Φ {phi}, z*c {z}", pressure(kpa)))
                .unwrap_or_default();
            if app.shipped_states.contains(n) {
                format!("state {n} {paper}")
            } else {
                format!("state {n} not shipped {paper}")
            }
        }
        _ => engine.unwrap_or_else(|| controls::Control::State.display(&app.scenario)),
    }
}

/// Which levels have arrived for the current scenario.
/// With a failure, the marks are followed by its message (cut to the width).
fn levels_line<'a>(app: &App, th: Theme, width: usize) -> Line<'a> {
    let failure = app.failures.first();
    let mut spans = vec![Span::raw(if failure.is_some() { "" } else { "levels " })];
    for (i, l) in Level::ALL.iter().enumerate() {
        let done = matches!(&app.results[i], Some((g, _)) if *g == app.generation);
        let failed = app.failures.iter().any(|(fl, _)| fl == l);
        let (mark, style) = if failed {
            ("✗", th.error())
        } else if done {
            ("✓", th.good())
        } else if app.refining {
            ("…", th.accent())
        } else {
            ("·", th.dim())
        };
        spans.push(Span::styled(format!("{} {mark} ", l.tag()), style));
    }
    if let Some((l, m)) = failure {
        let used: usize = spans.iter().map(|s| s.content.chars().count()).sum();
        let msg = format!("{}: {m}", l.tag());
        spans.push(Span::styled(
            super::format::fit(&msg, width.saturating_sub(used)),
            th.error(),
        ));
        return Line::from(spans);
    }
    if let Some((_, o, true)) = app.best() {
        spans.push(Span::raw(format!(
            "({} sample{})",
            o.samples,
            if o.samples == 1 { "" } else { "s" }
        )));
    }
    Line::from(spans)
}
