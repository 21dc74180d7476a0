//! The interactive terminal application: a thin client of [`crate::scenario`].
//!
//! Data flows one way: key → [`Action`] (via the [`keymap`](state::keymap) table) → [`update()`] (pure)
//! → maybe an [`Effect`] (a job for the [`worker`], a preset file) → a result [`Action`]
//! → [`view()`]. The runtime below owns the terminal and the channels and does the I/O.
//!
//! The terminal ([`io::terminal`]) is restored on every exit path: normal quit, error,
//! Ctrl-C (a key in raw mode) and panics in the UI thread (panic hook). Panics in the worker are caught there
//! and shown in the status line; the hook leaves the terminal alone for them.

pub mod format;
pub mod io;
pub mod lessons;
pub mod pictures;
pub mod state;
pub mod theme;
pub mod update;
pub mod view;
pub mod worker;

pub use state::action::Action;
pub use state::app::App;
pub use update::{Effect, update};
pub use view::view;

use crate::Result;
use crate::scenario::Scenario;
use ratatui::crossterm::event::{self, Event};
use std::io::{Write, stdout};
use std::path::PathBuf;
use std::sync::mpsc::{self, RecvTimeoutError};
use std::time::Duration;
use worker::{Msg, Worker};

/// Spinner period while the worker is busy (the only periodic redraw).
const TICK: Duration = Duration::from_millis(120);

/// One input of the event loop: a terminal event or a worker message.
pub enum Input {
    Term(Event),
    Worker(Msg),
    /// The terminal input thread stopped (message).
    Closed(String),
}

/// Whether colour is allowed: the `NO_COLOR` convention (set and non-empty → no colour).
pub fn colour_allowed() -> bool {
    std::env::var_os("NO_COLOR").is_none_or(|v| v.is_empty())
}

/// Run the application on `scenario` (opened from preset `name`, if any) until the user
/// quits.
pub fn run(
    scenario: Scenario,
    presets_dir: PathBuf,
    name: Option<String>,
    export_dir: Option<PathBuf>,
    last: Start,
) -> Result<()> {
    let (scenario, restored) = match &last {
        Start::Restore(p) => match io::last::load(p) {
            Ok(Some(s)) => (s, Ok(true)),
            Ok(None) => (scenario, Ok(false)),
            Err(e) => (scenario, Err(e)),
        },
        Start::Given(_) => (scenario, Ok(false)),
    };
    // A run killed while it saved left an orphan temporary file beside the saved scenario:
    // gone from the start of the next run (once it is older than a write in progress).
    let _ = crate::atomic::remove_stale_temps(last.path(), crate::atomic::STALE_TMP_AGE);
    let mut app = App::new(scenario, worker::engine::shipped_states(), presets_dir);
    // The export prompt shows where its folder goes: an absolute path, not ".".
    let export_dir = export_dir.unwrap_or_else(|| PathBuf::from("."));
    app.edit.export_dir = std::path::absolute(&export_dir).unwrap_or(export_dir);
    app.view.colour = colour_allowed();
    app.edit.saved = name.as_ref().map(|_| app.edit.scenario.clone());
    app.edit.preset_name = name;
    app.edit.sample_sets = worker::samples::sample_sets();
    app.view.welcome = io::welcome::shown_at_start(&io::welcome::beside(last.path()));
    match restored {
        Ok(true) => app.say(
            "restored the last scenario (--fresh starts from the default)".into(),
            false,
        ),
        Ok(false) => {}
        // Said, not hidden: the default is used and the unreadable file is left as it is
        // until this run ends and replaces it.
        Err(e) => app.say(format!("last scenario not restored: {e}"), true),
    }
    io::terminal::install_panic_hook();
    let mut terminal = io::terminal::init()?;
    let out = event_loop(&mut terminal, &mut app);
    io::terminal::restore();
    let kept = io::last::save(last.path(), &app.edit.scenario);
    out.and(kept)
}

/// Where the application's scenario comes from and where it is kept for the next run.
#[derive(Clone, Debug)]
pub enum Start {
    /// Restore the last run's scenario from this file (nothing given on the command line).
    Restore(PathBuf),
    /// The scenario given (a preset, a pack, flags or `--fresh`); still kept in this file.
    Given(PathBuf),
}

impl Start {
    /// The file the scenario is kept in.
    pub fn path(&self) -> &std::path::Path {
        match self {
            Start::Restore(p) | Start::Given(p) => p,
        }
    }
}

fn event_loop(terminal: &mut ratatui::DefaultTerminal, app: &mut App) -> Result<()> {
    let (tx, rx) = mpsc::channel::<Input>();
    let tx_in = tx.clone();
    std::thread::Builder::new()
        .name("cempack-input".into())
        .spawn(move || {
            loop {
                match event::read() {
                    Ok(ev) => {
                        for ev in state::keymap::typed(ev) {
                            if tx_in.send(Input::Term(ev)).is_err() {
                                return;
                            }
                        }
                    }
                    Err(e) => {
                        let _ = tx_in.send(Input::Closed(e.to_string()));
                        return;
                    }
                }
            }
        })
        .map_err(|e| crate::Error::io("input thread", e))?;
    let worker = Worker::start(worker::inject::engine_for_run(), tx, Input::Worker);
    let first = update::resubmit(app);
    apply(app, vec![first], &worker);
    let draw = |t: &mut ratatui::DefaultTerminal, app: &App| {
        t.draw(|f| view(app, f))
            .map(|_| ())
            .map_err(|e| crate::Error::io("terminal", e))
    };
    if let Ok(sz) = terminal.size() {
        app.view.size = Some((sz.width, sz.height));
    }
    draw(terminal, app)?;
    while !app.view.quit {
        // Ticks only while something changes on its own: the spinner, a status message
        // waiting to expire.
        let input = if app.results.refining || app.view.status.is_some() {
            match rx.recv_timeout(TICK) {
                Ok(i) => Some(i),
                Err(RecvTimeoutError::Timeout) => None,
                Err(RecvTimeoutError::Disconnected) => break,
            }
        } else {
            match rx.recv() {
                Ok(i) => Some(i),
                Err(_) => break,
            }
        };
        let mut changed = match input {
            None => handle(app, Action::Tick, &worker),
            Some(i) => handle_input(app, i, &worker)?,
        };
        // Coalesce whatever else is already waiting (a burst of keys or results) into
        // one redraw.
        while let Ok(i) = rx.try_recv() {
            changed |= handle_input(app, i, &worker)?;
            if app.view.quit {
                break;
            }
        }
        if changed && !app.view.quit {
            draw(terminal, app)?;
        }
    }
    Ok(())
}

/// Handle one input; true if the screen must be redrawn.
fn handle_input(app: &mut App, input: Input, worker: &Worker) -> Result<bool> {
    if matches!(input, Input::Term(Event::Key(_))) && worker::inject::test_panic("ui") {
        panic!("injected by {}=ui", worker::inject::TEST_PANIC);
    }
    let action = match input {
        Input::Worker(m) => Some(Action::Worker(m)),
        // Any key closes the first-start overlay, bound or not, once it is drawn (a
        // terminal too small to draw it takes `q` as quit).
        Input::Term(Event::Key(k))
            if app.view.welcome.is_some()
                && !app.too_small()
                && k.kind == ratatui::crossterm::event::KeyEventKind::Press =>
        {
            Some(Action::DismissWelcome)
        }
        Input::Term(Event::Key(k)) => state::keymap::action_for(app.view.mode.context(), &k),
        Input::Term(Event::Resize(w, h)) => Some(Action::Resize(w, h)),
        Input::Term(Event::Mouse(m)) => update::mouse::action_for(app, &m),
        Input::Term(_) => None,
        Input::Closed(m) => return Err(crate::Error::io("terminal input", m)),
    };
    Ok(match action {
        Some(a) => handle(app, a, worker),
        None => false,
    })
}

fn handle(app: &mut App, action: Action, worker: &Worker) -> bool {
    let effects = update(app, action);
    apply(app, effects, worker);
    true
}

/// Carry out effects; file operations answer with actions, applied at once.
pub fn apply(app: &mut App, effects: Vec<Effect>, worker: &Worker) {
    let mut queue = effects;
    while let Some(e) = queue.pop() {
        let follow = match e {
            Effect::Solve(job) => {
                worker.submit(*job);
                continue;
            }
            // Not remembered: said on the status line; the overlay comes back next start.
            Effect::RememberWelcome(flag) => match io::welcome::remember(&flag) {
                Ok(()) => continue,
                Err(e) => Action::FileError(e.to_string()),
            },
            Effect::CopyResults { ref text, .. } => {
                // The terminal sets its clipboard from the sequence; a terminal without
                // OSC 52 ignores it, and the file is written either way.
                let mut out = stdout();
                let _ = out.write_all(io::copy::osc52(text).as_bytes());
                let _ = out.flush();
                run_file_effect(&app.edit.presets_dir, e)
            }
            other => run_file_effect(&app.edit.presets_dir, other),
        };
        queue.extend(update(app, follow));
    }
}

/// The file half of the effects (also used by tests): the answer as an action.
pub fn run_file_effect(presets_dir: &std::path::Path, e: Effect) -> Action {
    match e {
        Effect::SavePreset {
            path,
            scenario,
            description,
            overwrite,
        } => {
            if !overwrite && path.exists() {
                let name = path
                    .file_stem()
                    .map(|s| s.to_string_lossy().into_owned())
                    .unwrap_or_default();
                return Action::AskOverwrite(name);
            }
            match io::presets::save(&path, &scenario, &description) {
                Ok(()) => Action::PresetSaved(path),
                Err(e) => Action::FileError(e.to_string()),
            }
        }
        Effect::LoadPreset(origin) => match io::presets::open(&origin) {
            Ok(s) => {
                let name = match &origin {
                    io::presets::Origin::Shipped(n) => format!("{n} (shipped)"),
                    io::presets::Origin::File(p) => p.display().to_string(),
                };
                Action::PresetLoaded(name, Box::new(s))
            }
            Err(e) => Action::FileError(e.to_string()),
        },
        Effect::OpenPacks { typed, scenario } => match io::packs::open(&typed, *scenario) {
            Ok(s) => Action::PacksOpened(typed, Box::new(s)),
            Err(e) => Action::FileError(e.to_string()),
        },
        Effect::ListPresets => match io::presets::list(presets_dir) {
            Ok(v) => Action::PresetsListed(v),
            Err(e) => Action::FileError(e.to_string()),
        },
        Effect::CopyResults { dir, text } => match io::copy::write(&dir, &text) {
            Ok(path) => Action::Copied(path),
            Err(e) => Action::FileError(e.to_string()),
        },
        Effect::Export(job) => match io::export::write(&job) {
            Ok((dir, missing)) => Action::Exported(dir, missing),
            Err(e) => Action::FileError(e.to_string()),
        },
        Effect::ListLessons(dir) => {
            let (found, errors) = lessons::user(&dir);
            Action::LessonsListed(found, errors)
        }
        Effect::LoadLesson(path) => match lessons::load(&path) {
            Ok(l) => Action::LessonLoaded(path, Box::new(l)),
            Err(e) => Action::FileError(e.to_string()),
        },
        Effect::Solve(_) => Action::FileError("internal: solve is not a file effect".into()),
        Effect::RememberWelcome(flag) => match io::welcome::remember(&flag) {
            Ok(()) => Action::Tick,
            Err(e) => Action::FileError(e.to_string()),
        },
    }
}

/// The shipped default preset, embedded so that `cempack` works from any directory.
pub const DEFAULT_PRESET: &str = include_str!("../../presets/default.ron");

/// Options of the application beyond the scenario.
#[derive(Clone, Debug, Default)]
pub struct Options {
    /// Directory of the user's presets (default [`io::presets::default_dir`]).
    pub preset_dir: Option<PathBuf>,
    /// Where `x` makes its export folders (default: the working directory).
    pub export_dir: Option<PathBuf>,
    /// Start from the last run's scenario ([`io::last`]) rather than the one given.
    pub restore: bool,
}

/// The scenario to open: `preset` (or the embedded default), with the pack replaced by
/// `pack` if given.
pub fn initial_scenario(
    preset: Option<&std::path::Path>,
    pack: Option<&std::path::Path>,
) -> Result<Scenario> {
    let mut s = match preset {
        Some(p) if !p.exists() && io::presets::is_shipped(&p.to_string_lossy()) => {
            io::presets::open(&io::presets::Origin::Shipped(
                p.to_string_lossy().into_owned(),
            ))?
        }
        Some(p) => io::presets::load(p)?,
        None => io::presets::parse(DEFAULT_PRESET, "presets/default.ron (embedded)")?,
    };
    if let Some(p) = pack {
        if p.is_dir() {
            return Err(crate::Error::io(
                p.display(),
                "is a directory, not a pack file",
            ));
        }
        if !p.is_file() {
            return Err(crate::Error::io(p.display(), "no such file"));
        }
        s.source = crate::scenario::PackSource::File(p.to_path_buf());
    }
    Ok(s)
}

/// `cempack` without a subcommand: the application on `scenario` (opened from the preset
/// called `name`, if any) when stdin and stdout are a terminal that can draw it (not
/// `TERM=dumb`, which has no cursor addressing), else a headless solve of the scenario and
/// a hint saying why.
pub fn launch(scenario: Scenario, name: Option<String>, options: Options) -> Result<()> {
    use std::io::IsTerminal;
    let dumb = std::env::var("TERM").is_ok_and(|t| t == "dumb");
    if std::io::stdout().is_terminal() && std::io::stdin().is_terminal() && !dumb {
        let dir = options.preset_dir.unwrap_or_else(io::presets::default_dir);
        let last = if options.restore {
            Start::Restore(io::last::path())
        } else {
            Start::Given(io::last::path())
        };
        run(scenario, dir, name, options.export_dir, last)
    } else {
        let mut engine = worker::engine::EngineCompute::new();
        print!("{}", io::headless::report(&mut engine, &scenario));
        println!(
            "{}",
            if dumb {
                io::headless::HINT_DUMB
            } else {
                io::headless::HINT
            }
        );
        Ok(())
    }
}
