//! The controls panel (left) and the results panel (right).

use crate::scenario::PackSource;
use crate::tui::format::{fit, pm, sig, slope};
use crate::tui::state::app::App;
use crate::tui::state::controls::{self, Control};
use crate::tui::state::quantities::Val;
use crate::tui::state::quantities::{self, Quantity};
use crate::tui::theme::Theme;
use crate::tui::worker::compute::Level;
use ratatui::Frame;
use ratatui::layout::Rect;
use ratatui::text::{Line, Span};
use ratatui::widgets::{Block, Borders, Paragraph};

/// The mark after a value (results cell or control) that a rule of validity concerns
/// (`crate::scenario::validity`): outside the paper's range, a model's validity, or not
/// physical; `i` explains it.
pub const WARNING_MARK: &str = "!";

/// Columns before a slider's bar: marker (2), label (8), value (10).
pub const BAR_X: usize = 20;

/// Columns of the sensitivity column beside the bars in a controls panel `panel_w` wide:
/// d ln K/d ln x alone (6), or with d ln G/d ln x (12) from 46 columns.
pub fn sensitivity_width(panel_w: usize) -> usize {
    if panel_w >= 46 { 12 } else { 6 }
}

/// Cells of a slider's bar in a controls panel `panel_w` wide.
pub fn bar_width(panel_w: usize) -> usize {
    panel_w.saturating_sub(BAR_X + sensitivity_width(panel_w))
}

/// Draw the controls: label, value, a slider bar for the sliders and, beside it, the
/// slider's sensitivity d ln K/d ln x (and d ln G/d ln x when there is room).
pub fn controls(app: &App, frame: &mut Frame, area: Rect, th: Theme) {
    let inner_w = area.width as usize;
    let bar_w = bar_width(inner_w);
    let sens_w = sensitivity_width(inner_w);
    let mut lines = Vec::new();
    let sel = app.selected_control();
    for c in app.controls() {
        if c == Control::Grain {
            lines.push(Line::styled(
                format!("{:─^w$}", " advanced ", w = inner_w),
                th.dim(),
            ));
        }
        // While the results have the cursor (`v`), no control is marked.
        let selected = c == sel && app.view.result_cursor.is_none();
        let marker = if selected { "▶ " } else { "  " };
        let mut value = c.display(&app.edit.scenario);
        let mut value_style = ratatui::style::Style::new();
        if c == Control::State
            && let PackSource::State(n) = app.edit.scenario.source
            && !app.edit.shipped_states.contains(&n)
        {
            value.push_str(" n/a");
            value_style = th.dim();
        }
        if control_warned(app, c) {
            value.push_str(WARNING_MARK);
            value_style = th.error();
        }
        let bar = match (c.range(), c.value(&app.edit.scenario)) {
            (Some(r), Some(v)) => slider_bar(r.fraction(v), bar_w),
            _ => String::new(),
        };
        // The pins that differ here, after the value (their values: the status line).
        let marks = super::compare::differing_marks(app, c);
        let marks = if marks.is_empty() {
            marks
        } else {
            format!(" {marks}")
        };
        let pad = 10usize.saturating_sub(value.chars().count() + marks.chars().count());
        let label = Span::raw(format!("{marker}{:<8}", c.label()));
        let mut spans = vec![
            label,
            Span::styled(value, value_style),
            Span::styled(format!("{marks}{}", " ".repeat(pad)), th.bulk()),
            Span::styled(bar, th.dim()),
        ];
        if selected {
            for s in &mut spans[..2] {
                s.style = th.selected();
            }
        }
        if c.range().is_some() {
            spans.push(sensitivity_cell(app, c, sens_w, th));
        }
        lines.push(Line::from(spans));
    }
    // Right-aligned over the column: `dlnK  dlnG` sits over `+0.90 +1.10`.
    let head = if sens_w >= 12 {
        " per dlnx:  dlnK  dlnG"
    } else {
        " dlnK/dlnx"
    };
    let block = panel_block(" controls ").title_top(Line::from(head).right_aligned());
    frame.render_widget(Paragraph::new(lines).block(block), area);
}

/// True when control `c`'s parameter lies outside the paper's range in the scenario being
/// edited (the engine's rule, [`crate::scenario::validity::paper_range`]).
pub fn control_warned(app: &App, c: Control) -> bool {
    let Some(p) = c.param() else {
        return false;
    };
    crate::scenario::validity::paper_range(&app.edit.scenario)
        .iter()
        .any(|(keys, _)| keys.contains(&p.id()))
}

/// The sensitivity of slider `c`, right-aligned in `w` columns: the slope(s), dimmed while
/// they are the previous scenario's, `…` while being solved, `–` where there is none.
fn sensitivity_cell<'a>(app: &App, c: Control, w: usize, th: Theme) -> Span<'a> {
    use crate::tui::state::sensitivity::State;
    let entry = app.results.sensitivity.as_ref().and_then(|s| s.entry(c));
    let (text, style) = match entry.map(|e| e.state()) {
        Some(State::Done(s)) => (pair(&s, w), ratatui::style::Style::new()),
        Some(State::Pending(Some(s))) => (pair(&s, w), th.dim()),
        Some(State::Pending(None)) => ("…".to_string(), th.dim()),
        Some(State::Failed(_)) | None => ("–".to_string(), th.dim()),
    };
    fn pair(s: &crate::sweep::sensitivity::Slope, w: usize) -> String {
        if w >= 12 {
            format!("{} {}", slope(s.dlnk_dlnx), slope(s.dlng_dlnx))
        } else {
            slope(s.dlnk_dlnx)
        }
    }
    Span::styled(format!("{text:>w$}"), style)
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

/// How much of a comparison with the pinned baseline a results cell shows: the richest
/// that fits the panel's width is used for every row.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Detail {
    /// No baseline: value ± spread.
    Plain,
    /// Value ± spread, the baseline's value in brackets, Δ %.
    Full,
    /// Value and Δ %.
    Delta,
    /// Value and Δ % to two digits, one space between cells: at 80 columns the rows of
    /// three ratios keep their values.
    Compact,
    /// Δ % only.
    DeltaOnly,
}

/// A results row being built: text spans and the weakest level behind them.
pub(super) struct Row<'a> {
    spans: Vec<Span<'a>>,
    level: Option<Level>,
    stale: bool,
    /// The span of the cell under the results cursor.
    selected: Option<usize>,
    app: &'a App,
}

impl<'a> Row<'a> {
    fn new(app: &'a App) -> Self {
        Row {
            spans: Vec::new(),
            level: None,
            stale: false,
            selected: None,
            app,
        }
    }
    fn note(&mut self, l: Level, fresh: bool) {
        self.level = Some(self.level.map_or(l, |x| x.min(l)));
        self.stale |= !fresh;
    }
    /// One cell: `label value` (with the baseline's value and Δ at `detail`), then the
    /// text the cell is followed by.
    fn cell(mut self, q: &Quantity, detail: Detail, selected: bool) -> Self {
        let value = self.app.value_of(q);
        if !self.app.cell_shown(q) {
            return self;
        }
        let text = match value {
            Some((v, l, fresh)) => {
                self.note(l, fresh);
                // A stale value belongs to an earlier scenario: its Δ against the
                // baseline would not be the difference the title names.
                let base = match self.app.results.baseline() {
                    Some(b) if !fresh => Against::Pending(b.value(q, l)),
                    Some(b) => b.value(q, l).map_or(Against::Missing, Against::Of),
                    None => Against::Missing,
                };
                cell_text(v, base, detail)
            }
            None => "–".into(),
        };
        // A value a rule of validity concerns carries the mark, not colour alone; `i`
        // gives the rule's reason.
        let mark = if self
            .app
            .report_of(q)
            .is_some_and(|r| q.warnings(r).next().is_some())
        {
            WARNING_MARK
        } else {
            ""
        };
        let text = format!("{text}{mark}");
        if selected {
            self.selected = Some(self.spans.len());
        }
        self.spans.push(Span::raw(format!("{} {text}", q.label)));
        self.spans.push(Span::raw(if detail == Detail::Compact {
            " "
        } else {
            "  "
        }));
        if !q.after.is_empty() {
            self.spans.push(Span::raw(q.after));
        }
        self
    }
    pub(super) fn used(&self) -> usize {
        self.spans.iter().map(|s| s.content.chars().count()).sum()
    }
    /// The finished line with the level tag right-aligned at `width`.
    pub(super) fn line(self, width: usize, th: Theme) -> Line<'a> {
        let used = self.used();
        let (tags, style) = match self.level {
            None => ([String::new(), String::new()], th.dim()),
            Some(l) => {
                let [long, short] = [self.app.level_tag(l), self.app.level_tag_short(l)];
                let style = match l {
                    _ if self.stale => th.dim(),
                    Level::Full => th.good(),
                    _ => th.accent(),
                };
                let mark = if self.stale { "~" } else { "" };
                ([format!("{mark}{long}"), format!("{mark}{short}")], style)
            }
        };
        // The tag shortens (samples only; the levels line keeps the tolerance), then gives
        // way, when the row needs the width.
        let tag = tags
            .into_iter()
            .find(|t| used + 1 + t.chars().count() <= width)
            .unwrap_or_default();
        let pad = width.saturating_sub(used + tag.chars().count());
        let mut spans = self.spans;
        if self.stale {
            for s in &mut spans {
                s.style = th.dim();
            }
        }
        if let Some(i) = self.selected {
            spans[i].style = th.selected();
        }
        spans.push(Span::raw(" ".repeat(pad)));
        spans.push(Span::styled(tag, style));
        Line::from(spans)
    }
}

/// What a results cell is compared with.
#[derive(Clone, Copy, Debug)]
pub enum Against {
    /// The pinned scenario's value at the same level.
    Of(Val),
    /// The pinned scenario has no value there.
    Missing,
    /// The shown value is stale (of an earlier scenario): its Δ waits for the new one;
    /// the pinned value, if any, is still shown.
    Pending(Option<Val>),
}

/// The value text of one cell at `detail`: `1200±24 (1140) +5.3%`, `1200 +5.3%`, `+5.3%`;
/// `Δ –` without a baseline value, `Δ …` while the value shown is stale.
pub fn cell_text(v: Val, base: Against, detail: Detail) -> String {
    let value = pm(v.v, v.std);
    let d = match base {
        Against::Of(b) => crate::tui::state::compare::delta(v.v, b.v),
        Against::Missing => "Δ –".to_string(),
        Against::Pending(_) => "Δ …".to_string(),
    };
    match detail {
        Detail::Plain => value,
        Detail::Full => format!(
            "{value} ({}) {d}",
            match base {
                Against::Of(b) | Against::Pending(Some(b)) => sig(b.v),
                Against::Missing | Against::Pending(None) => "–".to_string(),
            }
        ),
        Detail::Delta => format!("{} {d}", sig(v.v)),
        Detail::Compact => match base {
            Against::Of(b) => format!(
                "{} {}",
                sig(v.v),
                crate::tui::state::compare::delta_short(v.v, b.v)
            ),
            _ => format!("{} {d}", sig(v.v)),
        },
        Detail::DeltaOnly => d,
    }
}

/// One results row of the table at `detail`, with the results cursor's cell marked.
pub(super) fn table_row<'a>(app: &'a App, r: usize, detail: Detail, th: Theme) -> Row<'a> {
    let marked = app
        .view
        .result_cursor
        .filter(|(cr, _)| *cr == r)
        .map(|(_, c)| c);
    table_row_marking(app, r, detail, th, marked)
}

/// One results row of the table at `detail`, with cell `marked` marked.
fn table_row_marking<'a>(
    app: &'a App,
    r: usize,
    detail: Detail,
    _th: Theme,
    marked: Option<usize>,
) -> Row<'a> {
    let mut row = Row::new(app);
    for (c, q) in quantities::ROWS[r].iter().enumerate() {
        row = row.cell(q, detail, marked == Some(c));
    }
    row
}

/// Where the cells of results row `r` lie when the panel is `width` columns wide: (column
/// of the row, first and one-past-last screen column relative to the panel), as
/// [`results`] draws them; cells cut off by the width are left out (mouse clicks).
pub fn cell_spans(app: &App, r: usize, width: usize) -> Vec<(usize, u16, u16)> {
    let th = Theme {
        colour: app.view.colour,
    };
    let detail = detail_for(app, r, width, th);
    let chars = |s: &[Span]| s.iter().map(|s| s.content.chars().count()).sum::<usize>();
    (0..quantities::ROWS[r].len())
        .filter_map(|c| {
            let row = table_row_marking(app, r, detail, th, Some(c));
            let i = row.selected?;
            let x0 = chars(&row.spans[..i]);
            let x1 = (x0 + chars(&row.spans[i..=i])).min(width);
            (x0 < x1).then_some((c, x0 as u16, x1 as u16))
        })
        .collect()
}

/// The richest detail at which results row `r` fits `width` (with room for its level
/// tag, except at [`Detail::Compact`], where the tag gives way to the values): at 80
/// columns the rows of three ratios show value and Δ compactly.
pub fn detail_for(app: &App, r: usize, width: usize, th: Theme) -> Detail {
    if app.results.baseline().is_none() {
        return Detail::Plain;
    }
    let used = |d| table_row(app, r, d, th).used();
    [Detail::Full, Detail::Delta]
        .into_iter()
        .find(|&d| used(d) + 5 <= width)
        // The separator after the last cell may fall off the edge: it is a blank.
        .or_else(|| (used(Detail::Compact) <= width + 1).then_some(Detail::Compact))
        .unwrap_or(Detail::DeltaOnly)
}

/// Draw the results: numbers with the level that produced each row (and, with a pinned
/// baseline, its values and the differences).
pub fn results(app: &App, frame: &mut Frame, area: Rect, th: Theme) {
    let w = area.width as usize;
    let mut lines = vec![Line::styled(fit(&pack_line(app), w), th.accent())];
    for r in (0..quantities::ROWS.len()).filter(|&r| app.row_shown(r)) {
        let detail = detail_for(app, r, w, th);
        lines.push(table_row(app, r, detail, th).line(w, th));
    }
    lines.push(levels_line(app, th, w));
    let title = match app.results.pins.len() {
        0 => " results ",
        1 => " results (pinned) Δ % ",
        _ => " results Δ % vs ∘ ",
    };
    frame.render_widget(Paragraph::new(lines).block(panel_block(title)), area);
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
pub(super) fn pack_line(app: &App) -> String {
    let engine = app.best().and_then(|(_, o, _)| o.pack.clone());
    match &app.edit.scenario.source {
        PackSource::State(n) => {
            let paper = crate::states::paper(*n)
                .map(|p| {
                    format!(
                        "({}, {}) paper Φ {}, z*c {}",
                        p.protocol,
                        pressure(p.pressure_pa / 1e3),
                        p.phi,
                        p.z_star
                    )
                })
                .unwrap_or_default();
            if app.edit.shipped_states.contains(n) {
                format!("state {n} {paper}")
            } else {
                format!("state {n} not shipped {paper}")
            }
        }
        _ => engine.unwrap_or_else(|| controls::Control::State.display(&app.edit.scenario)),
    }
}

/// Which levels have arrived for the current scenario.
/// With a failure, the marks are followed by its message (cut to the width).
pub(super) fn levels_line<'a>(app: &App, th: Theme, width: usize) -> Line<'a> {
    let failure = app.results.failures.first();
    let mut spans = vec![Span::raw(if failure.is_some() { "" } else { "levels " })];
    for (i, l) in Level::ALL.iter().enumerate() {
        let done = matches!(&app.results.levels[i], Some((g, _)) if *g == app.results.generation);
        let failed = app.results.failures.iter().any(|(fl, _)| fl == l);
        let (mark, style) = if failed {
            ("✗", th.error())
        } else if done {
            ("✓", th.good())
        } else if app.results.refining {
            ("…", th.accent())
        } else {
            ("·", th.dim())
        };
        // With a failure the message needs the room: the levels' short names then.
        let tag = if failure.is_some() {
            l.tag().to_string()
        } else {
            app.level_tag(*l)
        };
        spans.push(Span::styled(format!("{tag} {mark} "), style));
    }
    if let Some((l, m)) = failure {
        let used: usize = spans.iter().map(|s| s.content.chars().count()).sum();
        let msg = format!("{}: {m}", l.tag());
        spans.push(Span::styled(
            fit(&msg, width.saturating_sub(used)),
            th.error(),
        ));
        return Line::from(spans);
    }
    Line::from(spans)
}
