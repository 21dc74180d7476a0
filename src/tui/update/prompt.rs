//! The prompts (a typed value, save as, export to, confirm overwrite), the preset list
//! and the results of file effects (presets, export, lessons) coming back.

use crate::scenario::{PackSource, Scenario};
use crate::tui::format;
use crate::tui::io::presets::{self, Origin};
use crate::tui::state::action::Action;
use crate::tui::state::app::{App, Mode};
use crate::tui::state::controls::Control;
use crate::tui::update::{Effect, resubmit, select_or};
use std::path::PathBuf;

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

/// The result of a file effect (presets, export, lessons) coming back.
pub(super) fn file_result(app: &mut App, action: Action) -> Vec<Effect> {
    match action {
        Action::PresetsListed(items) => {
            if let Mode::Open { items: it, cursor } = &mut app.view.mode {
                *cursor = 0;
                *it = Some(items);
            }
            vec![]
        }
        Action::PresetLoaded(name, scenario) => opened(app, name, *scenario),
        Action::PacksOpened(typed, scenario) => packs_opened(app, typed, *scenario),
        Action::PresetSaved(path) => {
            app.edit.preset_name = file_stem(&path);
            app.edit.saved = Some(app.edit.scenario.clone());
            app.view.mode = Mode::Normal;
            app.say(format!("saved {}", path.display()), false);
            vec![]
        }
        Action::Exported(path, missing) => {
            let lacks = if missing.is_empty() {
                String::new()
            } else {
                format!(" ({missing})")
            };
            app.say(format!("exported to {}{lacks}", path.display()), false);
            vec![]
        }
        Action::Copied(path) => {
            app.say(
                format!(
                    "results table copied to the clipboard and {}",
                    path.display()
                ),
                false,
            );
            vec![]
        }
        Action::LessonsListed(found, errors) => {
            crate::tui::update::lesson::listed(app, found, errors)
        }
        Action::LessonLoaded(path, lesson) => {
            crate::tui::update::lesson::loaded(app, path, *lesson)
        }
        Action::AskOverwrite(name) => {
            app.view.mode = Mode::ConfirmOverwrite { name };
            vec![]
        }
        Action::FileError(m) => {
            if matches!(
                app.view.mode,
                Mode::Open { items: None, .. } | Mode::ConfirmOverwrite { .. }
            ) {
                app.view.mode = Mode::Normal;
            }
            app.say(m, true);
            vec![]
        }
        _ => vec![],
    }
}

fn opened(app: &mut App, name: String, scenario: Scenario) -> Vec<Effect> {
    let keep = app.selected_control();
    app.edit.scenario = scenario;
    if let PackSource::File(_) | PackSource::Files(_) = &app.edit.scenario.source
        && !app.edit.sources.contains(&app.edit.scenario.source)
    {
        app.edit.sources.insert(0, app.edit.scenario.source.clone());
    }
    // "name.ron (shipped)" or a path: the preset's name is the file stem.
    let file = name.strip_suffix(" (shipped)").unwrap_or(&name);
    app.edit.preset_name = file_stem(std::path::Path::new(file));
    app.edit.saved = Some(app.edit.scenario.clone());
    app.edit.other_morphology = None;
    app.view.mode = Mode::Normal;
    select_or(app, keep, 0);
    app.say(format!("opened {name}"), false);
    vec![resubmit(app)]
}

pub(super) fn prompt(app: &mut App, action: Action) -> Vec<Effect> {
    let max = match app.view.mode {
        Mode::ExportTo { .. } | Mode::OpenPack { .. } => MAX_PATH,
        _ => MAX_TYPED,
    };
    let (buffer, fresh) = match &mut app.view.mode {
        Mode::Edit { buffer, fresh, .. }
        | Mode::SaveAs { buffer, fresh }
        | Mode::ExportTo { buffer, fresh }
        | Mode::OpenPack { buffer, fresh } => (buffer, fresh),
        _ => return vec![],
    };
    if edit_text(buffer, fresh, &action, max) {
        return vec![];
    }
    match action {
        Action::Cancel => app.view.mode = Mode::Normal,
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
    match std::mem::replace(&mut app.view.mode, Mode::Normal) {
        Mode::Edit {
            control, buffer, ..
        } => {
            match typed_value(control, &buffer, &app.edit.scenario) {
                Ok(v) => {
                    // An accepted value answers an earlier refusal: its error goes.
                    if app.view.status.as_ref().is_some_and(|s| s.error) {
                        app.view.status = None;
                    }
                    if control.set_raw(&mut app.edit.scenario, v) {
                        return vec![resubmit(app)];
                    }
                }
                Err(m) => app.say(m, true),
            }
            vec![]
        }
        Mode::SaveAs { buffer, .. } => save_as(app, buffer),
        Mode::ExportTo { buffer, .. } => export_to(app, buffer),
        Mode::OpenPack { buffer, .. } => open_pack(app, buffer),
        other => {
            app.view.mode = other;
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
        app.say(m, true);
        app.view.mode = Mode::SaveAs {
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
        app.say("export: type the folder to export into".into(), true);
        app.view.mode = Mode::ExportTo {
            buffer,
            fresh: false,
        };
        return vec![];
    }
    app.edit.export_dir = PathBuf::from(typed);
    let job = crate::tui::update::export::job(app, &app.edit.export_dir);
    vec![Effect::Export(Box::new(job))]
}

/// `O`: the pack prompt, offering the current pack file or its folder for editing.
pub(super) fn pack_prompt(app: &mut App) {
    let buffer = match app.edit.scenario.source.files() {
        [one] => one.display().to_string(),
        [first, ..] => first
            .parent()
            .map_or(String::new(), |d| d.display().to_string()),
        [] => String::new(),
    };
    app.view.mode = Mode::OpenPack {
        buffer,
        fresh: true,
    };
}

/// Enter in the pack prompt: the runtime reads and checks the packs typed; the scenario
/// changes only when they are accepted ([`Action::PacksOpened`]).
fn open_pack(app: &mut App, buffer: String) -> Vec<Effect> {
    let typed = buffer.trim().to_string();
    if typed.is_empty() {
        app.say(
            "open: type a pack file, a folder or a pattern (dir/*.cpk)".into(),
            true,
        );
        app.view.mode = Mode::OpenPack {
            buffer,
            fresh: false,
        };
        return vec![];
    }
    vec![Effect::OpenPacks {
        typed,
        scenario: Box::new(app.edit.scenario.clone()),
    }]
}

/// The packs typed were accepted: the scenario is on them (its other settings kept), the
/// controls offer the new source, and the results are recomputed.
fn packs_opened(app: &mut App, typed: String, scenario: Scenario) -> Vec<Effect> {
    let keep = app.selected_control();
    app.edit.scenario = scenario;
    let source = app.edit.scenario.source.clone();
    if !app.edit.sources.contains(&source) {
        app.edit.sources.insert(0, source);
    }
    app.view.mode = Mode::Normal;
    select_or(app, keep, 0);
    let n = app.edit.scenario.source.files().len();
    let what = if n == 1 {
        "1 pack".to_string()
    } else {
        format!("a sample set of {n} packs")
    };
    app.say(format::fit(&format!("opened {what}: {typed}"), 80), false);
    vec![resubmit(app)]
}

fn save_effect(app: &App, name: &str, overwrite: bool) -> Effect {
    Effect::SavePreset {
        path: app.edit.presets_dir.join(format!("{name}.ron")),
        scenario: Box::new(app.edit.scenario.clone()),
        description: app.edit.description.clone(),
        overwrite,
    }
}

pub(super) fn confirm_overwrite(app: &mut App, action: Action, name: String) -> Vec<Effect> {
    match action {
        Action::Yes => {
            app.view.mode = Mode::Normal;
            vec![save_effect(app, &name, true)]
        }
        Action::No | Action::Cancel => {
            app.view.mode = Mode::SaveAs {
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

pub(super) fn list(app: &mut App, action: Action) -> Vec<Effect> {
    let Mode::Open { items, cursor } = &mut app.view.mode else {
        return vec![];
    };
    let n = items.as_ref().map_or(0, Vec::len);
    match action {
        Action::SelectPrev if n > 0 => *cursor = cursor.saturating_sub(1),
        Action::SelectNext if n > 0 => *cursor = (*cursor + 1).min(n - 1),
        Action::Cancel => app.view.mode = Mode::Normal,
        Action::Confirm => {
            if let Some(item) = items.as_ref().and_then(|v| v.get(*cursor)) {
                let origin = if item.shipped {
                    Origin::Shipped(item.name.clone())
                } else {
                    Origin::File(app.edit.presets_dir.join(&item.name))
                };
                return vec![Effect::LoadPreset(origin)];
            }
        }
        _ => {}
    }
    vec![]
}

fn file_stem(p: &std::path::Path) -> Option<String> {
    p.file_stem().map(|s| s.to_string_lossy().into_owned())
}
