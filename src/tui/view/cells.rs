//! The results panel's cells: how much of the comparison with the pinned baseline a cell
//! shows ([`Detail`], the richest that fits the width), a row being built with the weakest
//! level behind it, and where each cell lies (mouse clicks).

use super::panels::WARNING_MARK;
use crate::tui::format::{pm, sig};
use crate::tui::state::app::App;
use crate::tui::state::quantities::{self, Quantity, Val};
use crate::tui::theme::Theme;
use crate::tui::worker::compute::Level;
use ratatui::text::{Line, Span};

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
/// [`super::panels::results`] draws them; cells cut off by the width are left out (mouse clicks).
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
