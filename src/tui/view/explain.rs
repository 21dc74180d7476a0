//! The explain pane's text for a results cell: its catalogue entry (what it is, the
//! formula, the paper's equation or figure, the unit), the current value with the level
//! and the samples behind it, the pinned baseline's value, and where the value stands
//! against its validity (Dvorkin-Nur's calibration, pruned grains, extrapolated bonds).

use crate::scenario::Rule;
use crate::scenario::validity::DN_QUANTITIES;
use crate::tui::format::{pm, sig};
use crate::tui::state::app::App;
use crate::tui::state::controls::Control;
use crate::tui::state::quantities::Quantity;
use crate::tui::state::sensitivity::{STEP_PCT, Sensitivity, State, param_of};
use crate::tui::worker::compute::Level;

/// Rows (key, text) of the pane for results cell `q`.
pub fn quantity_lines(app: &App, q: &Quantity) -> Vec<(String, String)> {
    let e = crate::catalogue::entry(q.id);
    let mut rows = vec![(
        String::new(),
        format!("{} ({})", e.map_or(q.label, |e| e.symbol), q.id),
    )];
    rows.push(("value".into(), value_text(app, q)));
    if let Some(b) = app.results.baseline() {
        let level = app.value_of(q).map_or(Level::Full, |(_, l, _)| l);
        let text = match (b.value(q, level), app.value_of(q)) {
            (Some(bv), Some((v, _, fresh))) => format!(
                "{}{} · Δ {}",
                pm(bv.v, bv.std),
                unit_suffix(q),
                // A stale value is of an earlier scenario, not the one compared.
                if fresh {
                    crate::tui::state::compare::delta(v.v, bv.v)
                } else {
                    "… (waiting for this scenario's value)".into()
                }
            ),
            (Some(bv), None) => {
                format!("{}{}", sig(bv.v), unit_suffix(q))
            }
            (None, _) => "– (not computed for the pinned scenario)".into(),
        };
        rows.push(("pinned".into(), text));
    }
    if let Some(e) = e {
        let unit = match (e.unit, q.unit) {
            ("1" | "", _) => "dimensionless".to_string(),
            (u, s) if s.is_empty() || s == u => u.to_string(),
            (u, s) => format!("{u} (shown in {s})"),
        };
        for (k, v) in [
            ("what", e.definition.to_string()),
            ("formula", e.formula.to_string()),
            ("paper", e.reference.to_string()),
            ("unit", unit),
        ] {
            if !v.is_empty() {
                rows.push((k.into(), v));
            }
        }
    }
    let validity = validity_text(app, q, e.map_or("", |e| e.validity));
    if !validity.is_empty() {
        rows.push(("validity".into(), validity));
    }
    rows
}

fn unit_suffix(q: &Quantity) -> String {
    if q.unit.is_empty() {
        String::new()
    } else {
        format!(" {}", q.unit)
    }
}

/// `1200±24 MPa · full level, 5 samples`, or why there is no value yet.
fn value_text(app: &App, q: &Quantity) -> String {
    let Some((v, level, fresh)) = app.value_of(q) else {
        return "– (not computed yet)".into();
    };
    let spread = if v.std.is_some() {
        ", ± = spread over the samples"
    } else {
        ""
    };
    format!(
        "{}{} · {} ({}){}{}",
        pm(v.v, v.std),
        unit_suffix(q),
        app.level_words(level),
        app.level_tag(level),
        spread,
        if fresh { "" } else { " (previous scenario)" }
    )
}

/// The catalogue's validity note with what applies here: the warnings of the report the
/// value comes from (the engine's rules of validity, `crate::scenario::validity`), and
/// what x1 means for the pack.
fn validity_text(app: &App, q: &Quantity, note: &str) -> String {
    let mut parts: Vec<String> = Vec::new();
    let report = app.report_of(q);
    if DN_QUANTITIES.contains(&q.id)
        && let Some(r) = report
    {
        parts.push(match q.warnings(r).find(|w| w.rule == Rule::DvorkinNur) {
            Some(w) => format!("OUTSIDE its calibration here: {}", w.reason),
            None => "inside its calibration here (cement at contacts, Λn ≥ 0.05)".into(),
        });
    }
    if q.id == "x1"
        && let Some(x) = report
            .map(|r| r.values.network.x1)
            .filter(|x| x.is_finite())
    {
        parts.push(format!(
            "x1 = fraction of grains pruned: {} % of the grains carry no load",
            sig(100.0 * x)
        ));
    }
    if let Some(r) = report {
        parts.extend(
            q.warnings(r)
                .filter(|w| w.rule != Rule::DvorkinNur)
                .map(|w| w.reason.clone()),
        );
    }
    if !note.is_empty() {
        parts.push(note.to_string());
    }
    parts.join("; ")
}

/// The explain pane's line for slider `c`: its slopes with the step and the command that
/// gives the same numbers, or why there are none; `None` for a control without one.
pub fn slope_line(s: Option<&Sensitivity>, c: Control) -> Option<String> {
    let param = param_of(c)?;
    let s = s?;
    let e = s.entry(c)?;
    let cmd = format!(
        "`cempack sweep --param {} --sensitivity {STEP_PCT}`",
        param.name()
    );
    Some(match e.state() {
        State::Done(sl) => format!(
            "d lnK/d lnx {}, d lnG/d lnx {} (central difference x {} → {} {}, sample {}{}; \
             as {cmd})",
            sig(sl.dlnk_dlnx),
            sig(sl.dlng_dlnx),
            sig(sl.x_lo),
            sig(sl.x_hi),
            param.unit(),
            s.key.first_sample() + 1,
            if s.table_for_slab {
                ", table bonds for slab"
            } else {
                ""
            }
        ),
        State::Pending(_) => format!("being solved (d lnK/d lnx, d lnG/d lnx as {cmd})"),
        State::Failed(m) => format!("none here: {m}"),
    })
}
