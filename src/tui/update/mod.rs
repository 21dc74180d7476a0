//! The pure state transition: `update(&mut App, Action) -> Vec<Effect>`. No I/O here:
//! whatever needs the outside world (a solve, a file) is returned as an [`Effect`] for
//! the runtime (`crate::tui::run`) to carry out, which answers with another [`Action`].
//! Here: the dispatch, the normal mode and the status line; the prompts and file results
//! are in `prompt`, the solve jobs and the worker's replies in `worker`, the help overlay's
//! scrolling in `help`, the lesson mode in `lesson`, what an export gathers in `export`,
//! and the mouse (hit-testing the view's layout) in `mouse`.

pub mod export;
pub mod help;
pub mod lesson;
pub mod mouse;
pub mod prompt;
pub mod worker;

use crate::scenario::{PackSource, Scenario};
use crate::tui::io::presets::{self, Origin};
use crate::tui::state::action::{Action, Step};
use crate::tui::state::app::{App, Discard, Mode, Picture, STATUS_TTL};
use crate::tui::state::controls::{self, Control};
pub use crate::tui::update::prompt::{MAX_PATH, MAX_TYPED, edit_text, typed_value};
use crate::tui::update::prompt::{confirm_overwrite, file_result, list, prompt};
use crate::tui::update::worker::on_reply;
pub use crate::tui::update::worker::{CURVE_POINTS, resubmit};
use crate::tui::worker::Job;
use std::path::PathBuf;
use std::time::Instant;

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
    /// Read and check the packs `typed` (a file, a folder or a pattern) and put them in
    /// `scenario` as its pack or sample set.
    OpenPacks {
        typed: String,
        scenario: Box<Scenario>,
    },
    /// List the shipped presets and the user's preset directory.
    ListPresets,
    /// Write an export folder.
    Export(Box<crate::tui::io::export::ExportJob>),
    /// Write the results table `text` to a new file in `dir` and put it on the
    /// clipboard (OSC 52, by the runtime).
    CopyResults { dir: PathBuf, text: String },
    /// List and check the lessons in the user's lesson folder.
    ListLessons(PathBuf),
    /// Read and check a lesson file.
    LoadLesson(PathBuf),
    /// Remember that the first-start overlay was seen: write its flag file (atomically).
    RememberWelcome(PathBuf),
}

/// Apply `action` to `app`; returns the effects to run.
pub fn update(app: &mut App, action: Action) -> Vec<Effect> {
    // The first-start overlay takes the first key (or click) for itself: it closes and
    // is remembered; nothing else happens to that key. While the terminal is too small
    // the overlay is not drawn: it waits, unseen and not remembered, and `q` quits.
    if app.view.welcome.is_some() && is_input(&action) && !app.too_small() {
        let flag = app.view.welcome.take().expect("checked above");
        return vec![Effect::RememberWelcome(flag)];
    }
    match action {
        Action::Quit => {
            app.view.quit = true;
            vec![]
        }
        Action::Worker(msg) => {
            on_reply(app, msg.generation, msg.reply);
            lesson::record(app);
            vec![]
        }
        Action::Tick => {
            if app.results.refining {
                app.view.spinner = app.view.spinner.wrapping_add(1);
            }
            expire_status(app, Instant::now());
            vec![]
        }
        Action::Resize(w, h) => {
            app.view.size = Some((w, h));
            vec![]
        }
        result if is_file_answer(&result) => file_result(app, result),
        // Too small to ask: `q` quits (the scenario is kept for the next start).
        Action::QuitAsk if app.too_small() => {
            app.view.quit = true;
            vec![]
        }
        // Nothing acts while the screen only says "terminal too small".
        _ if app.too_small() => vec![],
        other => {
            let mut effects = by_mode(app, other);
            // An overlay opened from a lesson closes back to it.
            lesson::resume(app);
            // A resubmitted job asks for the forces and the c0 ratio itself.
            effects.extend(worker::c0_job(app));
            effects.extend(worker::forces_job(app));
            effects
        }
    }
}

/// A key's action in the current mode.
fn by_mode(app: &mut App, action: Action) -> Vec<Effect> {
    match app.view.mode.clone() {
        Mode::Help => help::update(app, action),
        Mode::Explain => {
            explain(app, action);
            vec![]
        }
        Mode::Normal => normal(app, action),
        Mode::Edit { .. } | Mode::SaveAs { .. } | Mode::ExportTo { .. } | Mode::OpenPack { .. } => {
            prompt(app, action)
        }
        Mode::ConfirmOverwrite { name } => confirm_overwrite(app, action, name),
        Mode::ConfirmDiscard { then } => confirm_discard(app, action, then),
        Mode::Open { .. } => list(app, action),
        Mode::Lesson(_) => lesson::update(app, action),
    }
}

/// True for what the user did (a key, a click), as against the worker's replies, the
/// clock, a resize and the answers of file operations.
fn is_input(action: &Action) -> bool {
    !matches!(
        action,
        Action::Worker(_) | Action::Tick | Action::Resize(..)
    ) && !is_file_answer(action)
}

/// True for the answers of file operations (listing, loading, saving, exporting, copying).
fn is_file_answer(action: &Action) -> bool {
    matches!(
        action,
        Action::PresetsListed(_)
            | Action::PresetLoaded(..)
            | Action::PacksOpened(..)
            | Action::PresetSaved(_)
            | Action::Exported(..)
            | Action::Copied(_)
            | Action::LessonsListed(..)
            | Action::LessonLoaded(..)
            | Action::AskOverwrite(_)
            | Action::FileError(_)
    )
}

/// A key while the explain pane is shown: ↑↓ scroll a line, PgUp/PgDn a page, Home/End
/// to either end (within what the pane hides), `i` or Esc close it.
fn explain(app: &mut App, action: Action) {
    use crate::tui::state::action::Step;
    let page = usize::from(crate::tui::view::explain::PANE.1 - 3);
    let now = app.view.explain_scroll;
    let next = match action {
        Action::ToggleExplain | Action::Cancel => {
            app.view.mode = Mode::Normal;
            app.view.explain_scroll = 0;
            return;
        }
        Action::SelectPrev => now.saturating_sub(1),
        Action::SelectNext => now + 1,
        // PgDn is the coarse step down (−), PgUp the coarse step up (+).
        Action::Adjust(Step::Coarse(d)) if d < 0 => now + page,
        Action::Adjust(Step::Coarse(_)) => now.saturating_sub(page),
        Action::Adjust(Step::Min) => 0,
        Action::Adjust(Step::Max) => usize::MAX,
        _ => return,
    };
    app.view.explain_scroll = next.min(crate::tui::view::explain::max_scroll(app));
}

/// Clear a status message older than [`STATUS_TTL`] at `now`.
pub fn expire_status(app: &mut App, now: Instant) {
    if app
        .view
        .status
        .as_ref()
        .is_some_and(|s| now.saturating_duration_since(s.at) >= STATUS_TTL)
    {
        app.view.status = None;
    }
}

fn normal(app: &mut App, action: Action) -> Vec<Effect> {
    let n = app.controls().len();
    let absent = absent_cells(app);
    if crate::tui::state::quantities::steer(&mut app.view.result_cursor, &action, &absent) {
        return vec![];
    }
    if matches!(action, Action::SelectControl(_) | Action::SelectAndSet(..)) {
        app.view.result_cursor = None;
    }
    match action {
        Action::FocusResults => {
            app.view.result_cursor = app.view.result_cursor.xor(Some((0, 0)));
        }
        Action::Pin => crate::tui::state::compare::pin(app),
        Action::Unpin => crate::tui::state::compare::unpin(app),
        Action::CycleCurveY => app.view.curve_y = app.view.curve_y.next(),
        // `a` picks what the picture shown is drawn against: the curve's x, the forces'
        // load.
        Action::CycleCurveX => match app.view.picture {
            Picture::Curve => return worker::next_curve_x(app),
            Picture::Forces => next_load(app),
            _ => app.say(
                "a picks the curve's x or the forces' load: Tab to that picture".into(),
                false,
            ),
        },
        Action::ToggleFullPicture => app.view.full_picture = !app.view.full_picture,
        // Esc leaves the full-screen picture.
        Action::Cancel if app.view.full_picture => app.view.full_picture = false,
        Action::ToggleHelp => help::open(app),
        Action::Glossary => help::glossary(app),
        // The mouse gives a cell of the table (`crate::tui::update::mouse::result_at`).
        Action::SelectResult(r, c) => app.view.result_cursor = Some((r, c)),
        Action::ToggleExplain => app.view.mode = Mode::Explain,
        // No wrap-around: from the first row, ↑ stays there.
        Action::SelectPrev => app.view.selected = app.view.selected.saturating_sub(1),
        Action::SelectNext => app.view.selected = (app.view.selected + 1).min(n - 1),
        Action::Adjust(step) => return adjust(app, step),
        Action::ToggleMorphology => return toggle_morphology(app),
        Action::SelectControl(i) => app.view.selected = i.min(n - 1),
        Action::SelectAndSet(i, f) => {
            app.view.selected = i.min(n - 1);
            return set_fraction(app, f);
        }
        Action::SetFraction(f) => return set_fraction(app, f),
        Action::ShowPicture(p) => app.view.picture = p,
        Action::NextPicture => app.view.picture = cycle_picture(app.view.picture, 1),
        Action::PrevPicture => app.view.picture = cycle_picture(app.view.picture, -1),
        Action::BeginEdit => begin_edit(app),
        Action::SavePrompt => {
            let name = app
                .edit
                .preset_name
                .clone()
                .unwrap_or_else(|| "my-scenario".into());
            // A shipped preset is read-only: offer a copy's name.
            let buffer = if presets::is_shipped(&name) {
                format!("my-{name}")
            } else {
                name
            };
            app.view.mode = Mode::SaveAs {
                buffer,
                fresh: true,
            }
        }
        Action::QuitAsk => return leave(app, Discard::Quit),
        Action::OpenPrompt => return leave(app, Discard::Open),
        Action::PackPrompt => prompt::pack_prompt(app),
        Action::Recompute => {
            app.results.curve = None;
            return vec![resubmit(app)];
        }
        Action::OpenLessons => return leave(app, Discard::Lesson),
        Action::Export => {
            app.view.mode = Mode::ExportTo {
                buffer: app.edit.export_dir.display().to_string(),
                fresh: true,
            }
        }
        Action::CopyResults => {
            return vec![Effect::CopyResults {
                dir: app.edit.export_dir.clone(),
                text: crate::tui::view::copy::results_text(app),
            }];
        }
        _ => {}
    }
    vec![]
}

/// `q`, `o`, `L`: go on at once when nothing would be lost, else ask first.
fn leave(app: &mut App, then: Discard) -> Vec<Effect> {
    if app.unsaved() {
        app.view.mode = Mode::ConfirmDiscard { then };
        vec![]
    } else {
        carry_out(app, then)
    }
}

/// Do what the question was about.
fn carry_out(app: &mut App, then: Discard) -> Vec<Effect> {
    app.view.mode = Mode::Normal;
    match then {
        Discard::Quit => {
            app.view.quit = true;
            vec![]
        }
        Discard::Open => {
            app.view.mode = Mode::Open {
                items: None,
                cursor: 0,
            };
            vec![Effect::ListPresets]
        }
        Discard::Lesson => lesson::open(app),
    }
}

/// The answer to "leave the changed scenario?": `y` goes on, `n` or Esc stays.
fn confirm_discard(app: &mut App, action: Action, then: Discard) -> Vec<Effect> {
    match action {
        Action::Yes => carry_out(app, then),
        Action::No | Action::Cancel => {
            app.view.mode = Mode::Normal;
            app.say("kept the scenario (s saves it as a preset)".into(), false);
            vec![]
        }
        _ => vec![],
    }
}

/// The results cells not shown (an optional cell without a value, the c0 ratio while the
/// c0 control is not selected).
fn absent_cells(app: &App) -> Vec<(usize, usize)> {
    use crate::tui::state::quantities::ROWS;
    let mut out = Vec::new();
    for (r, row) in ROWS.iter().enumerate() {
        for (c, q) in row.iter().enumerate() {
            if !app.cell_shown(q) {
                out.push((r, c));
            }
        }
    }
    out
}

/// Set the selected slider at fraction `f` of its bar, on its step grid.
fn set_fraction(app: &mut App, f: f64) -> Vec<Effect> {
    let c = app.selected_control();
    let Some(r) = c.range() else { return vec![] };
    let v = r.snap(r.at(f.clamp(0.0, 1.0)));
    if c.value(&app.edit.scenario) == Some(v) || !c.set(&mut app.edit.scenario, v) {
        return vec![];
    }
    vec![resubmit(app)]
}

/// `e`/Enter: a slider opens the value prompt with its text selected; a choice is not
/// changed (that takes ←/→), a hint says so.
fn begin_edit(app: &mut App) {
    let c = app.selected_control();
    if c.range().is_some() && c.value(&app.edit.scenario).is_some() {
        app.view.mode = Mode::Edit {
            control: c,
            buffer: c.display(&app.edit.scenario),
            fresh: true,
        };
    } else {
        app.say(format!("{} is a choice: ←/→ change it", c.label()), false);
    }
}

/// Switch bridging ↔ coating. The selection stays on the same control when it is still
/// shown, else moves to the new morphology's geometric slider (never onto another row
/// by index).
fn toggle_morphology(app: &mut App) -> Vec<Effect> {
    let keep = app.selected_control();
    let here = app.edit.scenario.morphology;
    controls::toggle_morphology(&mut app.edit.scenario, app.edit.other_morphology);
    app.edit.other_morphology = Some(here);
    let geometric = match app.edit.scenario.morphology {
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
pub(super) fn select_or(app: &mut App, c: Control, fallback: usize) {
    let v = app.controls();
    app.view.selected = v
        .iter()
        .position(|x| *x == c)
        .unwrap_or(fallback.min(v.len() - 1));
}

fn adjust(app: &mut App, step: Step) -> Vec<Effect> {
    let c = app.selected_control();
    let changed = if let Some(r) = c.range() {
        let v = c.value(&app.edit.scenario).unwrap_or(r.min);
        let nv = r.step(v, step);
        nv != v && c.set(&mut app.edit.scenario, nv)
    } else {
        let dir = match step {
            Step::Fine(d) | Step::Coarse(d) => d,
            // Home / End: the first or last pack (the other choices have no ends).
            Step::Min if c == Control::State => -(app.edit.sources.len() as i8).max(1),
            Step::Max if c == Control::State => (app.edit.sources.len() as i8).max(1),
            Step::Min | Step::Max => return vec![],
        };
        if c == Control::Morphology {
            return toggle_morphology(app);
        }
        let samples = app.samples_offered();
        let changed = c.cycle(&mut app.edit.scenario, dir, &app.edit.sources, &samples);
        if c == Control::State {
            // A sample the new state does not ship falls back to its first one.
            let offered = app.samples_offered();
            if let crate::scenario::Samples::One(i) = app.edit.scenario.samples
                && !offered.contains(&i)
            {
                app.edit.scenario.samples = crate::scenario::Samples::One(offered[0]);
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

/// `a` on the forces picture: the next load (isotropic, shear, the six Voigt strains);
/// its forces are asked for by the update's forces job, once.
fn next_load(app: &mut App) {
    use crate::mechanics::Load;
    let i = Load::ALL
        .iter()
        .position(|l| *l == app.view.force_load)
        .unwrap_or(0);
    app.view.force_load = Load::ALL[(i + 1) % Load::ALL.len()];
}

fn cycle_picture(p: Picture, dir: i8) -> Picture {
    let all = Picture::ALL;
    let i = all.iter().position(|x| *x == p).unwrap_or(0) as i64 + i64::from(dir);
    all[i.rem_euclid(all.len() as i64) as usize]
}

fn say_state(app: &mut App) {
    if let PackSource::State(n) = app.edit.scenario.source
        && !app.edit.shipped_states.contains(&n)
    {
        app.say(format!("state {n} is not shipped yet (assets/)"), true);
    }
}
