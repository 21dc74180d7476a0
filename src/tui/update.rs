//! The pure state transition: `update(&mut App, Action) -> Vec<Effect>`. No I/O here:
//! whatever needs the outside world (a solve, a file) is returned as an [`Effect`] for
//! the runtime (`super::run`) to carry out, which answers with another [`Action`].

use super::action::{Action, Step};
use super::app::{App, Curve, Mode, Picture, Status};
use super::compute::Level;
use super::controls::{self, Control};
use super::worker::{Job, Reply};
use crate::scenario::{PackSource, Scenario};
use std::path::PathBuf;

/// Number of points of the K, G vs S curve along a slider.
pub const CURVE_POINTS: usize = 9;

/// Work for the runtime.
#[derive(Debug)]
pub enum Effect {
    /// Send this job to the worker (latest wins).
    Solve(Box<Job>),
    /// Write the scenario as a preset at `path` (atomically).
    SavePreset {
        path: PathBuf,
        scenario: Box<Scenario>,
    },
    /// Read the preset at `path`.
    LoadPreset(PathBuf),
    /// List the preset directory.
    ListPresets,
}

/// Apply `action` to `app`; returns the effects to run.
pub fn update(app: &mut App, action: Action) -> Vec<Effect> {
    match action {
        Action::Quit => {
            app.quit = true;
            vec![]
        }
        Action::Worker(msg) => {
            on_reply(app, msg.generation, msg.reply);
            vec![]
        }
        Action::Tick => {
            if app.refining {
                app.spinner = app.spinner.wrapping_add(1);
            }
            vec![]
        }
        Action::Resize => vec![],
        Action::PresetsListed(items) => {
            if let Mode::Open { items: it, cursor } = &mut app.mode {
                *cursor = 0;
                *it = Some(items);
            }
            vec![]
        }
        Action::PresetLoaded(path, scenario) => {
            app.scenario = *scenario;
            if let PackSource::File(_) = &app.scenario.source
                && !app.sources.contains(&app.scenario.source)
            {
                app.sources.insert(0, app.scenario.source.clone());
            }
            app.preset_name = file_stem(&path);
            app.other_morphology = None;
            app.mode = Mode::Normal;
            clamp_selection(app);
            say(app, format!("opened {}", path.display()), false);
            vec![resubmit(app)]
        }
        Action::PresetSaved(path) => {
            app.preset_name = file_stem(&path);
            say(app, format!("saved {}", path.display()), false);
            vec![]
        }
        Action::FileError(m) => {
            if matches!(app.mode, Mode::Open { items: None, .. }) {
                app.mode = Mode::Normal;
            }
            say(app, m, true);
            vec![]
        }
        other => match app.mode.clone() {
            Mode::Help => {
                if matches!(other, Action::ToggleHelp | Action::Cancel) {
                    app.mode = Mode::Normal;
                }
                vec![]
            }
            Mode::Normal => normal(app, other),
            Mode::Edit { .. } | Mode::SaveAs { .. } => prompt(app, other),
            Mode::Open { .. } => list(app, other),
        },
    }
}

/// Build the job for the current scenario (new generation) and mark the app refining.
pub fn resubmit(app: &mut App) -> Effect {
    app.generation += 1;
    app.failures.clear();
    app.refining = true;
    let curve = refresh_curve(app);
    Effect::Solve(Box::new(Job {
        generation: app.generation,
        scenario: app.scenario.clone(),
        levels: Level::ALL.to_vec(),
        curve,
    }))
}

fn normal(app: &mut App, action: Action) -> Vec<Effect> {
    let n = app.controls().len();
    match action {
        Action::ToggleHelp => app.mode = Mode::Help,
        Action::SelectPrev => app.selected = (app.selected + n - 1) % n,
        Action::SelectNext => app.selected = (app.selected + 1) % n,
        Action::Adjust(step) => return adjust(app, step),
        Action::ToggleMorphology => {
            let here = app.scenario.morphology;
            controls::toggle_morphology(&mut app.scenario, app.other_morphology);
            app.other_morphology = Some(here);
            clamp_selection(app);
            return vec![resubmit(app)];
        }
        Action::NextPicture => app.picture = cycle_picture(app.picture, 1),
        Action::PrevPicture => app.picture = cycle_picture(app.picture, -1),
        Action::BeginEdit => {
            let c = app.selected_control();
            if c.range().is_some() {
                app.mode = Mode::Edit {
                    control: c,
                    buffer: c.display(&app.scenario),
                };
            } else {
                return adjust(app, Step::Fine(1));
            }
        }
        Action::SavePrompt => {
            app.mode = Mode::SaveAs {
                buffer: app
                    .preset_name
                    .clone()
                    .unwrap_or_else(|| "my-scenario".into()),
            }
        }
        Action::OpenPrompt => {
            app.mode = Mode::Open {
                items: None,
                cursor: 0,
            };
            return vec![Effect::ListPresets];
        }
        Action::Recompute => {
            app.curve = None;
            return vec![resubmit(app)];
        }
        _ => {}
    }
    vec![]
}

fn adjust(app: &mut App, step: Step) -> Vec<Effect> {
    let c = app.selected_control();
    let changed = if let Some(r) = c.range() {
        let v = c.value(&app.scenario).unwrap_or(r.min);
        let nv = r.step(v, step);
        nv != v && c.set(&mut app.scenario, nv)
    } else {
        let dir = match step {
            Step::Fine(d) | Step::Coarse(d) => d,
            Step::Min | Step::Max => return vec![],
        };
        if c == Control::Morphology {
            return normal(app, Action::ToggleMorphology);
        }
        c.cycle(&mut app.scenario, dir, &app.sources)
    };
    if changed {
        if c == Control::State {
            say_state(app);
        }
        vec![resubmit(app)]
    } else {
        vec![]
    }
}

fn prompt(app: &mut App, action: Action) -> Vec<Effect> {
    let (buffer, is_edit) = match &mut app.mode {
        Mode::Edit { buffer, .. } => (buffer, true),
        Mode::SaveAs { buffer } => (buffer, false),
        _ => return vec![],
    };
    match action {
        Action::Char(c) => {
            let ok = if is_edit {
                c.is_ascii_digit() || matches!(c, '.' | 'e' | 'E' | '-' | '+')
            } else {
                c.is_ascii_alphanumeric() || matches!(c, '-' | '_' | '.')
            };
            if ok && buffer.len() < 40 {
                buffer.push(c);
            }
        }
        Action::Backspace => {
            buffer.pop();
        }
        Action::Cancel => app.mode = Mode::Normal,
        Action::Confirm => return confirm_prompt(app),
        _ => {}
    }
    vec![]
}

fn confirm_prompt(app: &mut App) -> Vec<Effect> {
    match std::mem::replace(&mut app.mode, Mode::Normal) {
        Mode::Edit { control, buffer } => {
            let r = control.range().expect("edit only on sliders");
            match buffer.trim().parse::<f64>() {
                Ok(v) if v.is_finite() && v >= r.min && v <= r.max => {
                    if control.set(&mut app.scenario, v) {
                        return vec![resubmit(app)];
                    }
                }
                Ok(v) => say(
                    app,
                    format!("{} = {v}: outside {}–{}", control.label(), r.min, r.max),
                    true,
                ),
                Err(_) => say(
                    app,
                    format!("{} = {buffer:?}: not a number", control.label()),
                    true,
                ),
            }
            vec![]
        }
        Mode::SaveAs { buffer } => {
            let name = buffer.trim().trim_end_matches(".ron").to_string();
            if name.is_empty() || name.starts_with('.') {
                say(
                    app,
                    "preset name: give a file name (letters, digits, - _)".into(),
                    true,
                );
                app.mode = Mode::SaveAs { buffer };
                return vec![];
            }
            vec![Effect::SavePreset {
                path: app.presets_dir.join(format!("{name}.ron")),
                scenario: Box::new(app.scenario.clone()),
            }]
        }
        other => {
            app.mode = other;
            vec![]
        }
    }
}

fn list(app: &mut App, action: Action) -> Vec<Effect> {
    let Mode::Open { items, cursor } = &mut app.mode else {
        return vec![];
    };
    let n = items.as_ref().map_or(0, Vec::len);
    match action {
        Action::SelectPrev if n > 0 => *cursor = (*cursor + n - 1) % n,
        Action::SelectNext if n > 0 => *cursor = (*cursor + 1) % n,
        Action::Cancel => app.mode = Mode::Normal,
        Action::Confirm => {
            if let Some(name) = items.as_ref().and_then(|v| v.get(*cursor)) {
                let path = app.presets_dir.join(name);
                return vec![Effect::LoadPreset(path)];
            }
        }
        _ => {}
    }
    vec![]
}

fn on_reply(app: &mut App, generation: u64, reply: Reply) {
    match reply {
        Reply::CurvePoint(i, out) => {
            if let Some(c) = &mut app.curve
                && c.generation == generation
                && i < c.points.len()
            {
                let n = &out.numbers;
                if let (Some(s), Some(k), Some(g)) = (n.saturation, n.bulk_pa, n.shear_pa) {
                    c.points[i] = Some((s.v, k.v, g.v));
                }
            }
        }
        _ if generation != app.generation => {} // stale: a newer job superseded it
        Reply::Level(level, out) => app.results[level as usize] = Some((generation, out)),
        Reply::Failed(level, m) => app.failures.push((level, m)),
        Reply::Done => app.refining = false,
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

fn cycle_picture(p: Picture, dir: i8) -> Picture {
    let all = Picture::ALL;
    let i = all.iter().position(|x| *x == p).unwrap_or(0) as i64 + i64::from(dir);
    all[i.rem_euclid(all.len() as i64) as usize]
}

fn clamp_selection(app: &mut App) {
    let n = app.controls().len();
    app.selected = app.selected.min(n - 1);
}

fn say(app: &mut App, text: String, error: bool) {
    app.status = Some(Status { text, error });
}

fn say_state(app: &mut App) {
    if let PackSource::State(n) = app.scenario.source
        && !app.shipped_states.contains(&n)
    {
        say(app, format!("state {n} is not shipped yet (assets/)"), true);
    }
}

fn file_stem(p: &std::path::Path) -> Option<String> {
    p.file_stem().map(|s| s.to_string_lossy().into_owned())
}
