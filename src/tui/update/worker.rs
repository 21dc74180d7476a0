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
    app.generation += 1;
    app.failures.clear();
    app.refining = true;
    let curve = refresh_curve(app);
    let (plan, sensitivity) = crate::tui::worker::sensitivity::Sensitivity::plan(
        &app.scenario,
        &app.controls(),
        app.generation,
        app.sensitivity.as_ref(),
    );
    app.sensitivity = Some(plan);
    Effect::Solve(Box::new(Job {
        generation: app.generation,
        scenario: app.scenario.clone(),
        levels: Level::ALL.to_vec(),
        curve,
        sensitivity,
    }))
}

pub(super) fn on_reply(app: &mut App, generation: u64, reply: Reply) {
    if let Some(b) = &mut app.baseline {
        b.on_reply(generation, &reply, app.curve.as_ref());
    }
    match reply {
        Reply::CurvePoint(i, out) => {
            if let Some(c) = &mut app.curve
                && c.generation == generation
                && i < c.points.len()
            {
                c.points[i] = Some(out.numbers);
            }
        }
        _ if generation != app.generation => {} // stale: a newer job superseded it
        Reply::SensitivityPoint(i, r) => {
            if let Some(sens) = &mut app.sensitivity
                && sens.generation == generation
            {
                sens.on_point(i, r);
            }
        }
        Reply::Started(stage) => {
            app.running = Some(Running {
                stage,
                since: Instant::now(),
            })
        }
        Reply::Level(level, out) => app.results[level as usize] = Some((generation, out)),
        Reply::Failed(level, m) => app.failures.push((level, m)),
        Reply::Done => {
            app.refining = false;
            app.running = None;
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
        match &app.curve {
            Some(c) if visible.contains(&c.control) => c.control,
            _ => visible
                .iter()
                .copied()
                .find(|c| matches!(c, Control::Alpha | Control::Delta))
                .unwrap_or(Control::CementShear),
        }
    };
    let range = control.range().expect("curve controls are sliders");
    let mut key = app.scenario.clone();
    control.set(&mut key, range.min);
    let keep = matches!(&app.curve, Some(c) if c.control == control && c.key == key);
    if !keep {
        let xs = (0..CURVE_POINTS)
            .map(|i| range.at(i as f64 / (CURVE_POINTS - 1) as f64))
            .collect();
        app.curve = Some(Curve {
            control,
            key,
            xs,
            points: vec![None; CURVE_POINTS],
            generation: 0,
        });
    }
    let curve = app.curve.as_mut().expect("curve set above");
    curve.generation = app.generation;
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
