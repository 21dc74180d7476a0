//! The bond forces under one load: on the left the distribution P(f/⟨f⟩) of the normal
//! forces of the cemented bonds (bars) against the uncemented pack's contacts (dots), on
//! a log axis; on the right the force slice, the bonds of a slab of the pack drawn with a
//! glyph whose weight grows with |f_n| and whose kind says compression or tension (the
//! glyphs alone tell them apart; colour only adds to them). Every number is the engine's
//! ([`crate::mechanics::ForceStats`], the statistics `cempack solve --bond-forces` prints).

use crate::tui::format::{fit, sig};
use crate::tui::pictures::{header, header_tagged, labels, unavailable};
use crate::tui::state::app::App;
use crate::tui::state::compare::PIN_MARKS;
use crate::tui::theme::Theme;
use crate::tui::worker::compute::{ForcePictures, ForceSlice};
use ratatui::Frame;
use ratatui::layout::{Constraint, Layout, Rect};
use ratatui::style::{Color, Style};
use ratatui::symbols::Marker;
use ratatui::text::{Line, Span};
use ratatui::widgets::{Axis, Chart, Dataset, GraphType, Paragraph};

/// Glyphs of a bond in compression, by |f_n|/⟨|f_n|⟩ class ([`class`]): lightest first.
pub const COMPRESSION: [&str; 4] = ["░", "▒", "▓", "█"];
/// Glyphs of a bond in tension, by the same classes.
pub const TENSION: [&str; 4] = ["·", "-", "=", "≡"];
/// Lower ends of the classes 1, 2, 3 of |f_n|/⟨|f_n|⟩ (class 0 below the first).
pub const CLASS_EDGES: [f64; 3] = [0.5, 1.0, 2.0];

/// The weight class of a force f/⟨|f|⟩: 0 (below ½ the mean) to 3 (twice the mean or more).
pub fn class(f: f64) -> usize {
    CLASS_EDGES.iter().filter(|&&e| f.abs() >= e).count()
}

/// The glyph of a bond of force f/⟨|f|⟩ (negative: tension).
pub fn glyph(f: f64) -> &'static str {
    if f < 0.0 {
        TENSION[class(f)]
    } else {
        COMPRESSION[class(f)]
    }
}

/// Draw the forces picture.
pub fn draw(app: &App, frame: &mut Frame, head: Rect, body: Rect, th: Theme) {
    let load = app.view.force_load;
    let title = format!("bond forces, {} load", load.name());
    let forces = app
        .results
        .forces
        .as_ref()
        .filter(|f| f.generation == app.results.generation && f.load == load);
    let fp = match forces.and_then(|f| f.outcome.as_ref()) {
        Some(Ok(fp)) => fp,
        Some(Err(m)) => {
            header(frame, head, th, title, None);
            return unavailable(frame, body, th, &fit(m, body.width as usize));
        }
        None => {
            header(frame, head, th, title, None);
            let what = format!(
                "computing the bond forces of the {} load (one sample, full tolerance)…",
                load.name()
            );
            return unavailable(frame, body, th, &what);
        }
    };
    // The forces are the first sample's at the scenario's tolerance: the rows' form of
    // that basis (`1s 1e-8`), not the full level's, which may average several samples.
    // Where the header has no room for the tolerance, the samples alone (as the rows).
    let text = summary(fp);
    let long = format!("1s {:.0e}", app.edit.scenario.tol);
    let tag = if text.chars().count() + 4 + long.chars().count() <= head.width as usize {
        long
    } else {
        "1s".to_string()
    };
    header_tagged(frame, head, th, text, Some((tag, true)));
    let [left, right] =
        Layout::horizontal([Constraint::Percentage(50), Constraint::Percentage(50)]).areas(body);
    // The pins whose forces are of the same load: their cemented P(f/⟨f⟩), each marked.
    let pinned: Vec<(usize, Vec<(f64, f64)>)> = app
        .results
        .pins
        .iter()
        .enumerate()
        .filter_map(|(i, p)| {
            let f = p.forces.as_ref().filter(|f| f.load == load)?;
            Some((i, f.report.cemented.density()))
        })
        .collect();
    distribution(frame, left, fp, &pinned, th);
    slice(frame, right, &fp.slice, th);
}

/// The header: the load, the share of Σ|f_n| the strongest 10 % of the bonds carry and
/// the fraction in tension, for the cemented bonds and (in brackets) the uncemented
/// contacts.
pub fn summary(fp: &ForcePictures) -> String {
    let pct = |x: f64| format!("{} %", sig(100.0 * x));
    let r = &fp.report;
    // A Voigt strain by its component (ε_xx), the others by their names.
    let load = match fp.load {
        crate::mechanics::Load::Voigt(_) => format!("ε_{}", fp.load.name()),
        l => l.name().to_string(),
    };
    let c = &r.cemented;
    match &r.uncemented {
        Some(u) => format!(
            "{}: top 10 % carry {} (uncem. {}) · tension {} ({})",
            load,
            pct(c.top10_share),
            pct(u.top10_share),
            pct(c.tension_fraction),
            pct(u.tension_fraction)
        ),
        None => format!(
            "{}: top 10 % carry {} · tension {}",
            load,
            pct(c.top10_share),
            pct(c.tension_fraction)
        ),
    }
}

/// The points P(f/⟨f⟩) the distribution draws: the engine's densities
/// ([`crate::mechanics::ForceStats::density`]), cemented and (when computed) uncemented.
pub fn densities(fp: &ForcePictures) -> [Vec<(f64, f64)>; 2] {
    let r = &fp.report;
    [
        r.cemented.density(),
        r.uncemented
            .as_ref()
            .map(|u| u.density())
            .unwrap_or_default(),
    ]
}

/// P(f/⟨f⟩) on a log axis: the cemented bonds as bars, the uncemented contacts as dots.
fn distribution(
    frame: &mut Frame,
    area: Rect,
    fp: &ForcePictures,
    pinned: &[(usize, Vec<(f64, f64)>)],
    th: Theme,
) {
    let [cem, unc] = densities(fp);
    let [key, chart_area] =
        Layout::vertical([Constraint::Length(1), Constraint::Min(1)]).areas(area);
    let n = fp.report.cemented.n_bonds;
    let text = match &fp.report.uncemented {
        Some(u) => [
            format!(
                "log P(f/⟨f⟩) against f/⟨f⟩: ⡇ cemented ({n} bonds) • uncemented ({} contacts)",
                u.n_bonds
            ),
            "log P(f/⟨f⟩): ⡇ cemented • uncemented".into(),
            "log P: ⡇ cemented • uncemented".into(),
        ],
        None => [
            format!("log P(f/⟨f⟩) against f/⟨f⟩: ⡇ cemented ({n} bonds)"),
            "log P(f/⟨f⟩): ⡇ cemented".into(),
            "log P: ⡇ cemented".into(),
        ],
    };
    // The pins drawn, by their marks, after the key.
    let marks: String = pinned.iter().map(|(i, _)| PIN_MARKS[*i]).collect();
    let text = text.map(|t| {
        if marks.is_empty() {
            t
        } else {
            format!("{t} · pinned {marks}")
        }
    });
    key_line(frame, key, &text, th);
    let all = || {
        cem.iter()
            .chain(&unc)
            .chain(pinned.iter().flat_map(|(_, d)| d))
    };
    let lo = all().map(|p| p.1).fold(f64::INFINITY, f64::min);
    let hi = all().map(|p| p.1).fold(0.0, f64::max);
    if !lo.is_finite() || hi <= 0.0 {
        return unavailable(frame, chart_area, th, "no bond carries a force");
    }
    // Bars rise from the axis floor, half a decade under the smallest density.
    let floor = lo.log10() - 0.5;
    let top = hi.log10() + 0.1;
    let lift = |v: &[(f64, f64)]| -> Vec<(f64, f64)> {
        v.iter().map(|&(x, p)| (x, p.log10() - floor)).collect()
    };
    let (cem_l, unc_l) = (lift(&cem), lift(&unc));
    let pin_l: Vec<(usize, Vec<(f64, f64)>)> = pinned.iter().map(|(i, d)| (*i, lift(d))).collect();
    let xb = [
        all().map(|p| p.0).fold(f64::INFINITY, f64::min) - 0.25,
        all().map(|p| p.0).fold(f64::NEG_INFINITY, f64::max) + 0.25,
    ];
    let yb = [0.0, top - floor];
    let mut ds = vec![
        Dataset::default()
            .marker(Marker::Braille)
            .graph_type(GraphType::Bar)
            .style(th.bulk())
            .data(&cem_l),
        Dataset::default()
            .marker(Marker::Dot)
            .graph_type(GraphType::Scatter)
            .style(th.shear())
            .data(&unc_l),
    ];
    for (i, d) in &pin_l {
        ds.push(
            Dataset::default()
                .marker(Marker::Custom(PIN_MARKS[*i].chars().next().unwrap_or('∘')))
                .graph_type(GraphType::Scatter)
                .style(th.dim())
                .data(d),
        );
    }
    let ylabels = [yb[0], yb[1]]
        .iter()
        .map(|y| Line::raw(sig(10f64.powf(y + floor))))
        .collect::<Vec<_>>();
    // Titles would sit on the bars of a small chart: the key line names the axes.
    let chart = Chart::new(ds)
        .legend_position(None)
        .x_axis(Axis::default().bounds(xb).labels(labels(xb)))
        .y_axis(Axis::default().bounds(yb).labels(ylabels));
    frame.render_widget(chart, chart_area);
    // The y axis is logarithmic (no zero to reach); the x axis may leave zero out.
    crate::tui::pictures::mark_breaks(frame, chart_area, [Some(xb), None], th);
}

/// The force slice: a key line, then the slab's bonds on a grid of cells, each cell
/// showing the strongest bond through it.
fn slice(frame: &mut Frame, area: Rect, s: &ForceSlice, th: Theme) {
    let [key, grid_area] =
        Layout::vertical([Constraint::Length(1), Constraint::Min(1)]).areas(area);
    let (c, t) = (COMPRESSION.concat(), TENSION.concat());
    let text = [
        format!(
            "{c} compression {t} tension, |f|/⟨f⟩ from ½ 1 2; {} bonds of the {} grains \
             within R of z = {} R",
            s.bonds.len(),
            s.grains,
            sig(s.z),
        ),
        format!("{c} compression {t} tension, |f|/⟨f⟩ from ½ 1 2"),
        format!("{c} compression {t} tension"),
    ];
    key_line(frame, key, &text, th);
    let lines = grid(s, grid_area.width as usize, grid_area.height as usize)
        .into_iter()
        .map(|row| {
            Line::from(
                row.into_iter()
                    .map(|c| match c {
                        Some(f) => Span::styled(glyph(f), style_of(f, th)),
                        None => Span::raw(" "),
                    })
                    .collect::<Vec<_>>(),
            )
        })
        .collect::<Vec<_>>();
    frame.render_widget(Paragraph::new(lines), grid_area);
}

/// The first of `texts` (longest first) that fits `area`, dim; the last one cut if none.
fn key_line(frame: &mut Frame, area: Rect, texts: &[String], th: Theme) {
    let w = area.width as usize;
    let text = texts
        .iter()
        .find(|t| t.chars().count() <= w)
        .unwrap_or(&texts[texts.len() - 1]);
    frame.render_widget(Paragraph::new(Line::styled(fit(text, w), th.dim())), area);
}

fn style_of(f: f64, th: Theme) -> Style {
    match (th.colour, f < 0.0) {
        (false, _) => Style::default(),
        (true, true) => Style::default().fg(Color::Red),
        (true, false) => Style::default().fg(Color::Yellow),
    }
}

/// The slice on `w` × `h` cells: the force f/⟨|f|⟩ of the strongest bond through each
/// cell. The cell's full width in x; in y a strip about its middle of height L·(2h/w)
/// (cells are about twice as tall as wide), so that the picture is not distorted.
pub fn grid(s: &ForceSlice, w: usize, h: usize) -> Vec<Vec<Option<f64>>> {
    let mut g = vec![vec![None::<f64>; w]; h];
    if w == 0 || h == 0 || s.cell <= 0.0 {
        return g;
    }
    let l = s.cell;
    let aspect = (2.0 * h as f64 / w as f64).min(1.0);
    let (y0, y1) = (0.5 * l * (1.0 - aspect), 0.5 * l * (1.0 + aspect));
    let at = |x: f64, y: f64| -> Option<(usize, usize)> {
        let fx = x / l;
        let fy = (y1 - y) / (y1 - y0);
        ((0.0..1.0).contains(&fx) && (0.0..1.0).contains(&fy))
            .then_some(((fx * w as f64) as usize, (fy * h as f64) as usize))
    };
    for b in &s.bonds {
        let [xa, ya, xb, yb] = b.segment;
        let cells = (xb - xa).abs() / l * w as f64 + (yb - ya).abs() / (y1 - y0) * h as f64;
        let n = (2.0 * cells).ceil().max(1.0) as usize;
        for i in 0..=n {
            let t = i as f64 / n as f64;
            if let Some((c, r)) = at(xa + t * (xb - xa), ya + t * (yb - ya)) {
                let cell = &mut g[r][c];
                if cell.is_none_or(|f| f.abs() < b.f.abs()) {
                    *cell = Some(b.f);
                }
            }
        }
    }
    g
}

/// The `i` pane of the forces picture: what it shows, how to read it, the numbers.
pub fn explain_rows(app: &App) -> Vec<(String, String)> {
    let load = app.view.force_load;
    let mut rows = vec![
        (
            String::new(),
            format!("bond forces under the {} load", load.name()),
        ),
        ("load".into(), load.description()),
        (
            "what".into(),
            "the normal force f_n each cement bond carries when the pack is strained, from \
             the moduli solve itself (no second solve); per unit strain, positive in \
             compression"
                .into(),
        ),
        (
            "left".into(),
            "P(f/⟨f⟩): how many bonds carry a given multiple of the mean force, log scale; \
             bars the cemented bonds, dots the uncemented pack's contacts under the same \
             strain. A narrow distribution shares the load evenly; a long tail means force \
             chains"
                .into(),
        ),
        (
            "right".into(),
            format!(
                "the bonds of a slab one grain thick through the middle of the pack: {} \
                 compression and {} tension, below ½, ½–1, 1–2 and over 2 times ⟨|f_n|⟩",
                COMPRESSION.join(" "),
                TENSION.join(" ")
            ),
        ),
    ];
    if let Some(Some(Ok(fp))) = app.results.forces.as_ref().map(|f| f.outcome.as_ref()) {
        rows.push(("numbers".into(), summary(fp)));
        rows.push((
            "mean".into(),
            format!(
                "⟨|f_n|⟩ {} N per unit strain; the load's stress from the forces {} Pa",
                sig(fp.report.cemented.mean_abs_f_n_n),
                sig(fp.report.cemented.load_stress_pa)
            ),
        ));
    }
    rows.push((
        "paper".into(),
        "section 3.4, eqs. 1–3 (the bond forces of the stiffness matrix)".into(),
    ));
    rows
}
