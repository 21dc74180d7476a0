//! The pure state transition: `update(&mut App, Action) -> Vec<Effect>`. No I/O here:
//! whatever needs the outside world (a solve, a file) is returned as an [`Effect`] for
//! the runtime (`super::run`) to carry out, which answers with another [`Action`].

use super::action::{Action, Step};
use super::app::{App, Curve, Mode, Picture, Running, STATUS_TTL, Status};
use super::compute::Level;
use super::controls::{self, Control};
use super::format;
use super::presets::{self, Origin};
use super::worker::{Job, Reply};
use crate::scenario::{PackSource, Scenario};
use std::path::PathBuf;
use std::time::Instant;

/// Number of points of the K, G vs S curve along a slider.
pub const CURVE_POINTS: usize = 9;

/// Work for the runtime.
#[derive(Debug)]
pub enum Effect {
    /// Send this job to the worker (latest wins).
    Solve(Box<Job>),
    /// Write the scenario as a preset at `path` (atomically). Without `overwrite`, an
    /// existing file is not replaced: the runtime answers [`Action::AskOverwrite`].
    SavePreset {
        path: PathBuf,
        scenario: Box<Scenario>,
        description: String,
        overwrite: bool,
    },
    /// Read a preset.
    LoadPreset(Origin),
    /// List the shipped presets and the user's preset directory.
    ListPresets,
    /// Write an export folder.
    Export(Box<super::export::ExportJob>),
    /// List and check the lessons in the user's lesson folder.
    ListLessons(PathBuf),
    /// Read and check a lesson file.
    LoadLesson(PathBuf),
}

/// Typing into a prompt's `buffer` (at most `max` characters): a character is added, or
/// Backspace removes one; while `fresh` (the pre-filled text is selected) either first
/// clears it. Every printable character is kept, so that a refusal can show what was
/// typed. True when `action` was one of those keys.
pub fn edit_text(buffer: &mut String, fresh: &mut bool, action: &Action, max: usize) -> bool {
    match action {
        Action::Char(c) => {
            if std::mem::take(fresh) {
                buffer.clear();
            }
            if !c.is_control() && buffer.chars().count() < max {
                buffer.push(*c);
            }
            true
        }
        Action::Backspace => {
            if std::mem::take(fresh) {
                buffer.clear();
            } else {
                buffer.pop();
            }
            true
        }
        _ => false,
    }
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
            expire_status(app, Instant::now());
            vec![]
        }
        Action::Resize(w, h) => {
            app.size = Some((w, h));
            vec![]
        }
        result @ (Action::PresetsListed(_)
        | Action::PresetLoaded(..)
        | Action::PresetSaved(_)
        | Action::Exported(..)
        | Action::LessonsListed(..)
        | Action::LessonLoaded(..)
        | Action::AskOverwrite(_)
        | Action::FileError(_)) => file_result(app, result),
        // Nothing acts while the screen only says "terminal too small".
        _ if app.too_small() => vec![],
        other => by_mode(app, other),
    }
}

/// The result of a file effect (presets, export, lessons) coming back.
fn file_result(app: &mut App, action: Action) -> Vec<Effect> {
    match action {
        Action::PresetsListed(items) => {
            if let Mode::Open { items: it, cursor } = &mut app.mode {
                *cursor = 0;
                *it = Some(items);
            }
            vec![]
        }
        Action::PresetLoaded(name, scenario) => opened(app, name, *scenario),
        Action::PresetSaved(path) => {
            app.preset_name = file_stem(&path);
            app.saved = Some(app.scenario.clone());
            app.mode = Mode::Normal;
            say(app, format!("saved {}", path.display()), false);
            vec![]
        }
        Action::Exported(path, missing) => {
            let lacks = if missing.is_empty() {
                String::new()
            } else {
                format!(" ({missing})")
            };
            say(app, format!("exported to {}{lacks}", path.display()), false);
            vec![]
        }
        Action::LessonsListed(found, errors) => super::lesson_mode::listed(app, found, errors),
        Action::LessonLoaded(path, lesson) => super::lesson_mode::loaded(app, path, *lesson),
        Action::AskOverwrite(name) => {
            app.mode = Mode::ConfirmOverwrite { name };
            vec![]
        }
        Action::FileError(m) => {
            if matches!(
                app.mode,
                Mode::Open { items: None, .. } | Mode::ConfirmOverwrite { .. }
            ) {
                app.mode = Mode::Normal;
            }
            say(app, m, true);
            vec![]
        }
        _ => vec![],
    }
}

/// A key's action in the current mode.
fn by_mode(app: &mut App, action: Action) -> Vec<Effect> {
    match app.mode.clone() {
        Mode::Help => super::help::update(app, action),
        Mode::Explain => {
            if matches!(action, Action::ToggleExplain | Action::Cancel) {
                app.mode = Mode::Normal;
            }
            vec![]
        }
        Mode::Normal => normal(app, action),
        Mode::Edit { .. } | Mode::SaveAs { .. } | Mode::ExportTo { .. } => prompt(app, action),
        Mode::ConfirmOverwrite { name } => confirm_overwrite(app, action, name),
        Mode::Open { .. } => list(app, action),
        Mode::Lesson(_) => super::lesson_mode::update(app, action),
    }
}

fn opened(app: &mut App, name: String, scenario: Scenario) -> Vec<Effect> {
    let keep = app.selected_control();
    app.scenario = scenario;
    if let PackSource::File(_) = &app.scenario.source
        && !app.sources.contains(&app.scenario.source)
    {
        app.sources.insert(0, app.scenario.source.clone());
    }
    // "name.ron (shipped)" or a path: the preset's name is the file stem.
    let file = name.strip_suffix(" (shipped)").unwrap_or(&name);
    app.preset_name = file_stem(std::path::Path::new(file));
    app.saved = Some(app.scenario.clone());
    app.other_morphology = None;
    app.mode = Mode::Normal;
    select_or(app, keep, 0);
    say(app, format!("opened {name}"), false);
    vec![resubmit(app)]
}

/// Clear a status message older than [`STATUS_TTL`] at `now`.
pub fn expire_status(app: &mut App, now: Instant) {
    if app
        .status
        .as_ref()
        .is_some_and(|s| now.saturating_duration_since(s.at) >= STATUS_TTL)
    {
        app.status = None;
    }
}

/// Build the job for the current scenario (new generation) and mark the app refining.
pub fn resubmit(app: &mut App) -> Effect {
    app.generation += 1;
    app.failures.clear();
    app.refining = true;
    let curve = refresh_curve(app);
    let (plan, sensitivity) = super::sensitivity::Sensitivity::plan(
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

fn normal(app: &mut App, action: Action) -> Vec<Effect> {
    let n = app.controls().len();
    if super::quantities::steer(&mut app.result_cursor, &action) {
        return vec![];
    }
    if matches!(action, Action::SelectControl(_) | Action::SelectAndSet(..)) {
        app.result_cursor = None;
    }
    match action {
        Action::FocusResults => {
            app.result_cursor = app.result_cursor.xor(Some((0, 0)));
        }
        Action::Pin => super::compare::pin(app),
        Action::Unpin => super::compare::unpin(app),
        Action::CycleCurveY => app.curve_y = app.curve_y.next(),
        Action::ToggleFullPicture => app.full_picture = !app.full_picture,
        Action::ToggleHelp => super::help::open(app),
        // The mouse gives a cell of the table (`super::mouse::result_at`).
        Action::SelectResult(r, c) => app.result_cursor = Some((r, c)),
        Action::ToggleExplain => app.mode = Mode::Explain,
        // No wrap-around: from the first row, ↑ stays there.
        Action::SelectPrev => app.selected = app.selected.saturating_sub(1),
        Action::SelectNext => app.selected = (app.selected + 1).min(n - 1),
        Action::Adjust(step) => return adjust(app, step),
        Action::ToggleMorphology => return toggle_morphology(app),
        Action::SelectControl(i) => app.selected = i.min(n - 1),
        Action::SelectAndSet(i, f) => {
            app.selected = i.min(n - 1);
            return set_fraction(app, f);
        }
        Action::SetFraction(f) => return set_fraction(app, f),
        Action::ShowPicture(p) => app.picture = p,
        Action::NextPicture => app.picture = cycle_picture(app.picture, 1),
        Action::PrevPicture => app.picture = cycle_picture(app.picture, -1),
        Action::BeginEdit => begin_edit(app),
        Action::SavePrompt => {
            let name = app
                .preset_name
                .clone()
                .unwrap_or_else(|| "my-scenario".into());
            // A shipped preset is read-only: offer a copy's name.
            let buffer = if presets::is_shipped(&name) {
                format!("my-{name}")
            } else {
                name
            };
            app.mode = Mode::SaveAs {
                buffer,
                fresh: true,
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
        Action::OpenLessons => return super::lesson_mode::open(app),
        Action::Export => {
            app.mode = Mode::ExportTo {
                buffer: app.export_dir.display().to_string(),
                fresh: true,
            }
        }
        _ => {}
    }
    vec![]
}

/// Set the selected slider at fraction `f` of its bar, on its step grid.
fn set_fraction(app: &mut App, f: f64) -> Vec<Effect> {
    let c = app.selected_control();
    let Some(r) = c.range() else { return vec![] };
    let v = r.snap(r.at(f.clamp(0.0, 1.0)));
    if c.value(&app.scenario) == Some(v) || !c.set(&mut app.scenario, v) {
        return vec![];
    }
    vec![resubmit(app)]
}

/// `e`/Enter: a slider opens the value prompt with its text selected; a choice is not
/// changed (that takes ←/→), a hint says so.
fn begin_edit(app: &mut App) {
    let c = app.selected_control();
    if c.range().is_some() && c.value(&app.scenario).is_some() {
        app.mode = Mode::Edit {
            control: c,
            buffer: c.display(&app.scenario),
            fresh: true,
        };
    } else {
        say(
            app,
            format!("{} is a choice: ←/→ change it", c.label()),
            false,
        );
    }
}

/// Switch bridging ↔ coating. The selection stays on the same control when it is still
/// shown, else moves to the new morphology's geometric slider (never onto another row
/// by index).
fn toggle_morphology(app: &mut App) -> Vec<Effect> {
    let keep = app.selected_control();
    let here = app.scenario.morphology;
    controls::toggle_morphology(&mut app.scenario, app.other_morphology);
    app.other_morphology = Some(here);
    let geometric = match app.scenario.morphology {
        crate::network::Morphology::Bridging { .. } => Control::Alpha,
        crate::network::Morphology::Coating { .. } => Control::Delta,
    };
    let target = if app.controls().contains(&keep) {
        keep
    } else {
        geometric
    };
    select_or(app, target, 0);
    vec![resubmit(app)]
}

/// Select control `c` if shown, else row `fallback` (clamped).
fn select_or(app: &mut App, c: Control, fallback: usize) {
    let v = app.controls();
    app.selected = v
        .iter()
        .position(|x| *x == c)
        .unwrap_or(fallback.min(v.len() - 1));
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
            return toggle_morphology(app);
        }
        let samples = app.samples_offered();
        let changed = c.cycle(&mut app.scenario, dir, &app.sources, &samples);
        if c == Control::State {
            // A sample the new state does not ship falls back to its first one.
            let offered = app.samples_offered();
            if let crate::scenario::Samples::One(i) = app.scenario.samples
                && !offered.contains(&i)
            {
                app.scenario.samples = crate::scenario::Samples::One(offered[0]);
            }
        }
        changed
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
    let max = match app.mode {
        Mode::ExportTo { .. } => MAX_PATH,
        _ => MAX_TYPED,
    };
    let (buffer, fresh) = match &mut app.mode {
        Mode::Edit { buffer, fresh, .. }
        | Mode::SaveAs { buffer, fresh }
        | Mode::ExportTo { buffer, fresh } => (buffer, fresh),
        _ => return vec![],
    };
    if edit_text(buffer, fresh, &action, max) {
        return vec![];
    }
    match action {
        Action::Cancel => app.mode = Mode::Normal,
        Action::Confirm => return confirm_prompt(app),
        _ => {}
    }
    vec![]
}

/// Longest text a prompt takes.
pub const MAX_TYPED: usize = 40;
/// Longest path a folder or file prompt takes.
pub const MAX_PATH: usize = 240;

fn confirm_prompt(app: &mut App) -> Vec<Effect> {
    match std::mem::replace(&mut app.mode, Mode::Normal) {
        Mode::Edit {
            control, buffer, ..
        } => {
            match typed_value(control, &buffer, &app.scenario) {
                Ok(v) => {
                    if control.set_raw(&mut app.scenario, v) {
                        return vec![resubmit(app)];
                    }
                }
                Err(m) => say(app, m, true),
            }
            vec![]
        }
        Mode::SaveAs { buffer, .. } => save_as(app, buffer),
        Mode::ExportTo { buffer, .. } => export_to(app, buffer),
        other => {
            app.mode = other;
            vec![]
        }
    }
}

fn save_as(app: &mut App, buffer: String) -> Vec<Effect> {
    let name = buffer.trim().trim_end_matches(".ron").to_string();
    let problem = presets::name_problem(&name).or_else(|| {
        presets::is_shipped(&name)
            .then(|| format!("{name} is a shipped preset (read-only): choose another name"))
    });
    if let Some(m) = problem {
        say(app, m, true);
        app.mode = Mode::SaveAs {
            buffer,
            fresh: false,
        };
        return vec![];
    }
    vec![save_effect(app, &name, false)]
}

/// Enter in the export prompt: export into the typed folder, which becomes the default.
fn export_to(app: &mut App, buffer: String) -> Vec<Effect> {
    let typed = buffer.trim();
    if typed.is_empty() {
        say(app, "export: type the folder to export into".into(), true);
        app.mode = Mode::ExportTo {
            buffer,
            fresh: false,
        };
        return vec![];
    }
    app.export_dir = PathBuf::from(typed);
    let job = super::export::job(app, &app.export_dir);
    vec![Effect::Export(Box::new(job))]
}

fn save_effect(app: &App, name: &str, overwrite: bool) -> Effect {
    Effect::SavePreset {
        path: app.presets_dir.join(format!("{name}.ron")),
        scenario: Box::new(app.scenario.clone()),
        description: app.description.clone(),
        overwrite,
    }
}

fn confirm_overwrite(app: &mut App, action: Action, name: String) -> Vec<Effect> {
    match action {
        Action::Yes => {
            app.mode = Mode::Normal;
            vec![save_effect(app, &name, true)]
        }
        Action::No | Action::Cancel => {
            app.mode = Mode::SaveAs {
                buffer: name,
                fresh: true,
            };
            vec![]
        }
        _ => vec![],
    }
}

/// The value typed for `control`, or the one-line refusal (fits 80 columns). A comma is
/// read as the decimal mark; the range is the engine's ([`Scenario::validate`] on the
/// scenario with the value set).
pub fn typed_value(control: Control, typed: &str, scenario: &Scenario) -> Result<f64, String> {
    let t = typed.trim();
    let shown = format::fit(t, 14);
    let label = control.label();
    let refuse = |why: &str| Err(format::fit(&format!("{label} = {shown:?}: {why}"), 80));
    let commas = t.matches(',').count();
    if commas > 1 || (commas == 1 && t.contains('.')) {
        return refuse("one decimal mark please (1.5 or 1,5)");
    }
    let Some(v) = t
        .replace(',', ".")
        .parse::<f64>()
        .ok()
        .filter(|v| v.is_finite())
    else {
        return refuse("not a number");
    };
    let mut s = scenario.clone();
    if !control.set_raw(&mut s, v) {
        return refuse("not a slider");
    }
    match s.validate() {
        Ok(()) => Ok(v),
        Err(crate::Error::Param { why, .. }) => Err(format::fit(
            &format!("{label} = {shown}: out of range, {why}"),
            80,
        )),
        Err(e) => Err(format::fit(&format!("{label} = {shown}: {e}"), 80)),
    }
}

fn list(app: &mut App, action: Action) -> Vec<Effect> {
    let Mode::Open { items, cursor } = &mut app.mode else {
        return vec![];
    };
    let n = items.as_ref().map_or(0, Vec::len);
    match action {
        Action::SelectPrev if n > 0 => *cursor = cursor.saturating_sub(1),
        Action::SelectNext if n > 0 => *cursor = (*cursor + 1).min(n - 1),
        Action::Cancel => app.mode = Mode::Normal,
        Action::Confirm => {
            if let Some(item) = items.as_ref().and_then(|v| v.get(*cursor)) {
                let origin = if item.shipped {
                    Origin::Shipped(item.name.clone())
                } else {
                    Origin::File(app.presets_dir.join(&item.name))
                };
                return vec![Effect::LoadPreset(origin)];
            }
        }
        _ => {}
    }
    vec![]
}

fn on_reply(app: &mut App, generation: u64, reply: Reply) {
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

fn cycle_picture(p: Picture, dir: i8) -> Picture {
    let all = Picture::ALL;
    let i = all.iter().position(|x| *x == p).unwrap_or(0) as i64 + i64::from(dir);
    all[i.rem_euclid(all.len() as i64) as usize]
}

/// Show a status message (it expires after [`STATUS_TTL`]).
pub fn say(app: &mut App, text: String, error: bool) {
    app.status = Some(Status {
        text,
        error,
        at: Instant::now(),
    });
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
