//! The solve job for the current scenario, the K, G vs S curve along a slider that its
//! points fill in, and the worker's replies coming back.

use crate::mechanics::Load;
use crate::scenario::Scenario;
use crate::tui::state::app::{App, Curve, ForcesOf, Picture, Running};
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
    // The c0 ratio costs two more solves per level: asked only while its row is shown.
    let mut scenario = app.edit.scenario.clone();
    scenario.references.c0_sensitivity = app.c0_ratio_shown();
    app.results.c0_asked = app.c0_ratio_shown().then_some(app.results.generation);
    Effect::Solve(Box::new(Job {
        generation: app.results.generation,
        scenario,
        levels: Level::ALL.to_vec(),
        curve,
        sensitivity,
        forces: ask_forces(app),
    }))
}

/// The load whose bond forces the current generation needs: only while the forces
/// picture is shown, and once per generation and load (recorded as asked).
fn ask_forces(app: &mut App) -> Option<Load> {
    let load = app.view.force_load;
    let asked = app
        .results
        .forces
        .as_ref()
        .is_some_and(|f| f.generation == app.results.generation && f.load == load);
    if app.view.picture != Picture::Forces || asked {
        return None;
    }
    app.results.forces = Some(ForcesOf {
        generation: app.results.generation,
        load,
        outcome: None,
    });
    Some(load)
}

/// When the c0 ratio's row is shown without the current generation having asked for it,
/// the job that computes it (a new generation: every level again, with the ratio, so that
/// its row has the level of the others); `None` otherwise.
pub fn c0_job(app: &mut App) -> Option<Effect> {
    let asked = app.results.c0_asked == Some(app.results.generation);
    (app.c0_ratio_shown() && !asked).then(|| resubmit(app))
}

/// When the forces picture is shown without the current generation's forces, the job that
/// adds them (same generation: the worker merges it into a queued job, or runs it after
/// the running one); `None` otherwise.
pub fn forces_job(app: &mut App) -> Option<Effect> {
    let load = ask_forces(app)?;
    app.results.refining = true;
    Some(Effect::Solve(Box::new(Job {
        generation: app.results.generation,
        scenario: app.edit.scenario.clone(),
        levels: Vec::new(),
        curve: Vec::new(),
        sensitivity: Vec::new(),
        forces: Some(load),
    })))
}

pub(super) fn on_reply(app: &mut App, generation: u64, reply: Reply) {
    for b in &mut app.results.pins {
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
        Reply::Forces(r) => {
            if let Some(f) = &mut app.results.forces
                && f.generation == generation
            {
                f.outcome = Some(r);
            }
        }
        Reply::Failed(level, m) => app.results.failures.push((level, m)),
        Reply::Done => {
            app.results.refining = false;
            app.results.running = None;
        }
    }
}

/// Keep or rebuild the curve for the current scenario along the x quantity the user
/// picked ([`crate::tui::state::curve::CurveX`]; selecting or moving a slider does not
/// change it); returns the points to solve. No curve when the morphology has no such
/// parameter: the picture says so.
fn refresh_curve(app: &mut App) -> Vec<(usize, Scenario)> {
    let x = app.view.curve_x;
    let Some(control) = x.control(&app.edit.scenario) else {
        app.results.curve = None;
        return vec![];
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
            x,
            key,
            xs,
            points: vec![None; CURVE_POINTS],
            generation: 0,
        });
    }
    let curve = app.results.curve.as_mut().expect("curve set above");
    curve.x = x;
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

/// `a`: the curve's next x quantity. Along the same slider (S and a/R run along a/R for
/// bridging) only the axis changes; along another one the points are solved anew.
pub fn next_curve_x(app: &mut App) -> Vec<Effect> {
    app.view.curve_x = app.view.curve_x.next();
    let x = app.view.curve_x;
    let want = x.control(&app.edit.scenario);
    let Some(want) = want else {
        app.results.curve = None;
        return vec![];
    };
    if let Some(c) = &mut app.results.curve
        && c.control == want
    {
        c.x = x;
        return vec![];
    }
    vec![resubmit(app)]
}
