//! The solve job for the current scenario, the K, G vs S curve along a slider that its
//! points fill in, and the worker's replies coming back.

use crate::scenario::Scenario;
use crate::tui::state::app::{App, Curve, Running};
use crate::tui::state::controls::Control;
use crate::tui::update::Effect;
use crate::tui::worker::compute::Level;
use crate::tui::worker::{Job, Reply};
use std::time::Instant;

/// Number of points of the K, G vs S curve along a slider.
pub const CURVE_POINTS: usize = 9;

/// Build the job for the current scenario (new generation) and mark the app refining.
pub fn resubmit(app: &mut App) -> Effect {
    app.results.generation += 1;
    app.results.failures.clear();
    app.results.refining = true;
    let curve = refresh_curve(app);
    let (plan, sensitivity) = crate::tui::state::sensitivity::Sensitivity::plan(
        &app.edit.scenario,
        &app.controls(),
        app.results.generation,
        app.results.sensitivity.as_ref(),
    );
    app.results.sensitivity = Some(plan);
    Effect::Solve(Box::new(Job {
        generation: app.results.generation,
        scenario: app.edit.scenario.clone(),
        levels: Level::ALL.to_vec(),
        curve,
        sensitivity,
    }))
}

pub(super) fn on_reply(app: &mut App, generation: u64, reply: Reply) {
    if let Some(b) = &mut app.results.baseline {
        b.on_reply(generation, &reply, app.results.curve.as_ref());
    }
    match reply {
        Reply::CurvePoint(i, out) => {
            if let Some(c) = &mut app.results.curve
                && c.generation == generation
                && i < c.points.len()
            {
                c.points[i] = Some(out.report.values);
            }
        }
        _ if generation != app.results.generation => {} // stale: a newer job superseded it
        Reply::SensitivityPoint(i, r) => {
            if let Some(sens) = &mut app.results.sensitivity
                && sens.generation == generation
            {
                sens.on_point(i, r);
            }
        }
        Reply::Started(stage) => {
            app.results.running = Some(Running {
                stage,
                since: Instant::now(),
            })
        }
        Reply::Level(level, out) => app.results.levels[level as usize] = Some((generation, out)),
        Reply::Failed(level, m) => app.results.failures.push((level, m)),
        Reply::Done => {
            app.results.refining = false;
            app.results.running = None;
        }
    }
}

/// Keep or rebuild the curve for the current scenario; returns the points to solve.
fn refresh_curve(app: &mut App) -> Vec<(usize, Scenario)> {
    let visible = app.controls();
    let sel = app.selected_control();
    let control = if sel.range().is_some() {
        sel
    } else {
        match &app.results.curve {
            Some(c) if visible.contains(&c.control) => c.control,
            _ => visible
                .iter()
                .copied()
                .find(|c| matches!(c, Control::Alpha | Control::Delta))
                .unwrap_or(Control::CementShear),
        }
    };
    let range = control.range().expect("curve controls are sliders");
    let mut key = app.edit.scenario.clone();
    control.set(&mut key, range.min);
    let keep = matches!(&app.results.curve, Some(c) if c.control == control && c.key == key);
    if !keep {
        let xs = (0..CURVE_POINTS)
            .map(|i| range.at(i as f64 / (CURVE_POINTS - 1) as f64))
            .collect();
        app.results.curve = Some(Curve {
            control,
            key,
            xs,
            points: vec![None; CURVE_POINTS],
            generation: 0,
        });
    }
    let curve = app.results.curve.as_mut().expect("curve set above");
    curve.generation = app.results.generation;
    curve
        .points
        .iter()
        .enumerate()
        .filter(|(_, p)| p.is_none())
        .map(|(i, _)| {
            let mut s = curve.key.clone();
            control.set(&mut s, curve.xs[i]);
            (i, s)
        })
        .collect()
}
