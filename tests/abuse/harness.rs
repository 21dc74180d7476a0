//! The application driven as its runtime drives it, without a terminal: terminal events
//! go through the keymap and the mouse mapping to `update`, file effects run for real
//! (inside a temporary root), and solve jobs run on the real engine when the user pauses
//! (the worker runs the latest job only; a pause lets it finish). On the scenario's own
//! (small) pack a pause runs every level of the job and the first points of its curve and
//! sensitivities; on the shipped 4000-grain packs (a
//! state or a preset chosen on the way) only the instant level, so that the test stays
//! fast. Everything the tests read from the application goes through the few functions at
//! the top of this file.

use cempack::scenario::Scenario;
use cempack::tui::state::action::Action;
use cempack::tui::state::app::App;
use cempack::tui::state::keymap;
use cempack::tui::update::{Effect, mouse};
use cempack::tui::worker::compute::{Compute, Level};
use cempack::tui::worker::engine::EngineCompute;
use cempack::tui::worker::{Job, Msg, Reply, Stage};
use ratatui::crossterm::event::{Event, KeyEvent, MouseEvent};
use std::path::{Path, PathBuf};
use std::sync::atomic::AtomicBool;

// --- what the tests read from the application ------------------------------------------

/// The scenario being edited.
pub fn scenario(app: &App) -> &Scenario {
    &app.edit.scenario
}

/// The status line: (text, is an error).
pub fn status(app: &App) -> Option<(String, bool)> {
    app.view.status.as_ref().map(|s| (s.text.clone(), s.error))
}

/// The control being edited in the value prompt and the text typed so far.
pub fn editing(app: &App) -> Option<(cempack::tui::state::controls::Control, String)> {
    match &app.view.mode {
        cempack::tui::state::app::Mode::Edit {
            control, buffer, ..
        } => Some((*control, buffer.clone())),
        _ => None,
    }
}

/// True once the user quit.
pub fn quit(app: &App) -> bool {
    app.view.quit
}

fn new_app(scenario: Scenario, presets: &Path, exports: &Path) -> App {
    let mut app = App::new(
        scenario,
        vec![1, 2, 3, 4, 5, 6, 7, 8],
        presets.to_path_buf(),
    );
    app.edit.export_dir = exports.to_path_buf();
    app.view.colour = false;
    app
}

fn action_of(app: &App, ev: &Event) -> Option<Action> {
    match ev {
        Event::Key(k) => keymap::action_for(app.view.mode.context(), k),
        Event::Mouse(m) => mouse::action_for(app, m),
        Event::Resize(w, h) => Some(Action::Resize(*w, *h)),
        _ => None,
    }
}

/// Curve and sensitivity points a pause solves.
const PAUSE_POINTS: usize = 2;

// --- the runtime --------------------------------------------------------------------------

/// The application with its temporary root: `presets/` (user presets), `lessons/` (user
/// lessons, beside the presets as the application looks for them), `exports/` (the
/// default export folder).
pub struct Harness {
    pub app: App,
    pub root: PathBuf,
    pub presets: PathBuf,
    pub exports: PathBuf,
    engine: EngineCompute,
    /// The scenario's pack source at the start (solved in full at a pause).
    own_source: cempack::scenario::PackSource,
    pending: Option<Job>,
    pub size: (u16, u16),
    /// Jobs the engine ran.
    pub solved: usize,
}

impl Harness {
    pub fn new(root: &Path, scenario: Scenario) -> Harness {
        let presets = root.join("presets");
        let exports = root.join("exports");
        std::fs::create_dir_all(&presets).unwrap();
        std::fs::create_dir_all(&exports).unwrap();
        let own_source = scenario.source.clone();
        let mut h = Harness {
            own_source,
            app: new_app(scenario, &presets, &exports),
            root: root.to_path_buf(),
            presets,
            exports,
            engine: EngineCompute::new(),
            pending: None,
            size: (100, 32),
            solved: 0,
        };
        let first = cempack::tui::update::resubmit(&mut h.app);
        h.effects(vec![first]);
        h.event(&Event::Resize(100, 32));
        h
    }

    /// One terminal event, as the runtime handles it.
    pub fn event(&mut self, ev: &Event) {
        if let Event::Resize(w, h) = ev {
            self.size = (*w, *h);
        }
        if let Some(a) = action_of(&self.app, ev) {
            self.action(a);
        }
    }

    pub fn key(&mut self, k: KeyEvent) {
        self.event(&Event::Key(k));
    }

    pub fn mouse(&mut self, m: MouseEvent) {
        self.event(&Event::Mouse(m));
    }

    /// One action and the effects it asks for.
    pub fn action(&mut self, a: Action) {
        let e = cempack::tui::update(&mut self.app, a);
        self.effects(e);
    }

    fn effects(&mut self, effects: Vec<Effect>) {
        let mut queue = effects;
        while let Some(e) = queue.pop() {
            let answer = match e {
                Effect::Solve(job) => {
                    self.pending = Some(*job);
                    continue;
                }
                Effect::SavePreset { ref path, .. } => {
                    assert_eq!(
                        path.parent(),
                        Some(self.presets.as_path()),
                        "a preset saved outside the preset folder: {}",
                        path.display()
                    );
                    cempack::tui::run_file_effect(&self.presets, e)
                }
                Effect::Export(ref job) => {
                    // The user may type any folder; the test only lets exports into its root
                    // happen (an absolute or relative path elsewhere is answered as refused).
                    if inside(&job.parent, &self.root) {
                        cempack::tui::run_file_effect(&self.presets, e)
                    } else {
                        Action::FileError(format!(
                            "test: export to {} skipped",
                            job.parent.display()
                        ))
                    }
                }
                other => cempack::tui::run_file_effect(&self.presets, other),
            };
            queue.extend(cempack::tui::update(&mut self.app, answer));
        }
    }

    /// The user pauses: the worker runs the latest job to its end, as the real worker does
    /// (levels in order, a failed level ends the levels, then the curve, then the
    /// sensitivity points, then `Done`).
    pub fn pause(&mut self) {
        let Some(job) = self.pending.take() else {
            return;
        };
        self.solved += 1;
        let cancel = AtomicBool::new(false);
        let g = job.generation;
        let send = |h: &mut Harness, reply: Reply| {
            let e = cempack::tui::update(
                &mut h.app,
                Action::Worker(Msg {
                    generation: g,
                    reply,
                }),
            );
            h.effects(e);
        };
        let full = job.scenario.source == self.own_source;
        let levels = if full {
            job.levels.clone()
        } else {
            vec![Level::Instant]
        };
        for &level in &levels {
            send(self, Reply::Started(Stage::Level(level)));
            match self.engine.evaluate(&job.scenario, level, &cancel) {
                Ok(o) => send(self, Reply::Level(level, Box::new(o))),
                Err(e) => {
                    send(self, Reply::Failed(level, e.to_string()));
                    break;
                }
            }
        }
        // The first points of the curve and of the sensitivities only: the rest costs time
        // and no new code path (the real worker also stops part-way when a newer job
        // cancels it).
        let (curve, sensitivity) = if full {
            (
                &job.curve[..job.curve.len().min(PAUSE_POINTS)],
                &job.sensitivity[..job.sensitivity.len().min(PAUSE_POINTS)],
            )
        } else {
            (&[][..], &[][..])
        };
        for (k, (i, sc)) in curve.iter().enumerate() {
            send(self, Reply::Started(Stage::Curve(k, curve.len())));
            if let Ok(o) = self.engine.evaluate(sc, Level::OneSample, &cancel) {
                send(self, Reply::CurvePoint(*i, Box::new(o)));
            }
        }
        for (k, (i, sc)) in sensitivity.iter().enumerate() {
            send(
                self,
                Reply::Started(Stage::Sensitivity(k, sensitivity.len())),
            );
            let r = self
                .engine
                .evaluate(sc, Level::Full, &cancel)
                .map_err(|e| e.to_string())
                .and_then(
                    |o| match (o.report.values.bulk_pa, o.report.values.shear_pa) {
                        (Some(k), Some(g)) => Ok((k, g)),
                        _ => Err("no K, G".to_string()),
                    },
                );
            send(self, Reply::SensitivityPoint(*i, r));
        }
        send(self, Reply::Done);
    }

    /// The screen at the current size (also what a resize to it draws).
    pub fn screen(&self) -> String {
        let (w, h) = self.size;
        let mut t = ratatui::Terminal::new(ratatui::backend::TestBackend::new(w, h)).unwrap();
        t.draw(|f| cempack::tui::view(&self.app, f)).unwrap();
        let buf = t.backend().buffer().clone();
        let mut s = String::new();
        for y in 0..buf.area.height {
            for x in 0..buf.area.width {
                s.push_str(buf[(x, y)].symbol());
            }
            s.push('\n');
        }
        s
    }

    /// Every file under the root that is not in the preset or export folders or a file the
    /// test put there.
    pub fn stray_files(&self, own: &[PathBuf]) -> Vec<PathBuf> {
        let mut out = Vec::new();
        walk(&self.root, &mut |p| {
            if !(p.starts_with(&self.presets)
                || p.starts_with(&self.exports)
                || own.contains(&p.to_path_buf()))
            {
                out.push(p.to_path_buf());
            }
        });
        out
    }
}

/// Whether `p` (relative paths are the working directory's) lies inside `root`.
fn inside(p: &Path, root: &Path) -> bool {
    p.is_absolute()
        && !p
            .components()
            .any(|c| matches!(c, std::path::Component::ParentDir))
        && p.starts_with(root)
}

fn walk(dir: &Path, f: &mut dyn FnMut(&Path)) {
    let Ok(rd) = std::fs::read_dir(dir) else {
        return;
    };
    for e in rd.flatten() {
        let p = e.path();
        if p.is_dir() {
            walk(&p, f);
        } else {
            f(&p);
        }
    }
}
