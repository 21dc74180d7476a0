//! Application state, in three parts: the scenario being edited ([`Edit`]), what the
//! worker computed for it ([`Results`]) and how it is shown ([`ViewState`]). The update
//! (`crate::tui::update`) is the only code that changes it, and the view
//! (`crate::tui::view`) draws it; nothing in here does I/O.

use crate::network::Morphology;
use crate::scenario::{PackSource, Report, Scenario};
use crate::tui::state::compare::Baseline;
use crate::tui::state::controls::Control;
use crate::tui::state::curve::{CurveX, CurveY};
use crate::tui::state::lesson::LessonState;
use crate::tui::state::quantities::{Get, Quantity, Shown, Val};
use crate::tui::state::sensitivity::Sensitivity;
use crate::tui::worker::compute::{ForcePictures, Level, Outcome, Pictures};
use std::path::PathBuf;
use std::time::{Duration, Instant};

pub use crate::tui::state::mode::{Discard, Mode, Picture};

/// Smallest terminal the layout supports: below it the screen only says "too small" and
/// keys are ignored.
pub const MIN_WIDTH: u16 = 80;
pub const MIN_HEIGHT: u16 = 24;

/// The curve along one slider, against S or the slider (`a`), filled progressively.
#[derive(Clone, Debug, PartialEq)]
pub struct Curve {
    /// The slider the curve runs along.
    pub control: Control,
    /// The x quantity it is drawn against (S or the slider itself).
    pub x: CurveX,
    /// The scenario with the slider's value normalised: the curve is valid while this
    /// does not change.
    pub key: Scenario,
    /// Slider values of the points (screen unit).
    pub xs: Vec<f64>,
    /// The values of each point once solved (one sample: S, K, G, …; the y quantity is
    /// chosen when drawing).
    pub points: Vec<Option<crate::scenario::SampleValues>>,
    /// Generation of the job computing the points.
    pub generation: u64,
}

/// One message line under the results; it gives way to the solver line after
/// [`STATUS_TTL`].
#[derive(Clone, Debug, PartialEq)]
pub struct Status {
    pub text: String,
    pub error: bool,
    /// When the message was said.
    pub at: Instant,
}

/// How long a status message stays before the solver line comes back.
pub const STATUS_TTL: Duration = Duration::from_secs(4);

/// What the worker is computing right now (progress line).
#[derive(Clone, Debug, PartialEq)]
pub struct Running {
    /// The stage: a refinement level, or the curve.
    pub stage: Stage,
    /// When the stage started.
    pub since: Instant,
}

pub use crate::tui::worker::Stage;

/// The whole application state.
#[derive(Clone, Debug)]
pub struct App {
    /// The scenario being edited, what the controls offer and where it is saved.
    pub edit: Edit,
    /// What the worker computed for the scenario (and for the pinned one).
    pub results: Results,
    /// How it is shown: mode, selection, picture, status line, terminal.
    pub view: ViewState,
}

/// The scenario being edited, with what the controls offer and where it is saved.
#[derive(Clone, Debug)]
pub struct Edit {
    /// The scenario being explored.
    pub scenario: Scenario,
    /// Pack sources offered by the state control, in order.
    pub sources: Vec<PackSource>,
    /// States 1–8 that are shipped (others are shown as unavailable).
    pub shipped_states: Vec<u8>,
    /// Sample indices shipped per state (1–8); other sources have sample 0 only.
    pub sample_sets: Vec<(u8, Vec<usize>)>,
    /// Parameters of the other morphology, restored when switching back.
    pub other_morphology: Option<Morphology>,
    /// The scenario as last opened or saved: the title marks "modified" when it differs.
    pub saved: Option<Scenario>,
    /// The scenario the application started on (the default, a preset, or the one
    /// restored from the last run): without a preset, changes are counted from it.
    pub start: Scenario,
    /// File name of the last preset saved or opened.
    pub preset_name: Option<String>,
    /// Description written into saved presets.
    pub description: String,
    /// Directory of presets (s / o).
    pub presets_dir: PathBuf,
    /// Where `x` makes its `cempack-export-<n>` folders (the export prompt's default).
    pub export_dir: PathBuf,
}

/// What the worker computed: the levels of the current generation (and older ones while
/// refining), the curve, the sensitivities and the pinned baseline.
#[derive(Clone, Debug, Default)]
pub struct Results {
    /// Generation of the latest job sent to the worker.
    pub generation: u64,
    /// Best outcome per level, with the generation that produced it.
    pub levels: [Option<(u64, Box<Outcome>)>; 3],
    /// Levels that failed for the current generation, with the message.
    pub failures: Vec<(Level, String)>,
    /// True from submitting a job until its `Done` arrives.
    pub refining: bool,
    /// What the worker is computing (for the progress line).
    pub running: Option<Running>,
    pub curve: Option<Curve>,
    /// d ln K/d ln x, d ln G/d ln x of each slider at the current point, filled once the
    /// user stops moving.
    pub sensitivity: Option<Sensitivity>,
    /// The pinned scenarios, in pinning order (`p`, `P`; at most
    /// [`crate::tui::state::compare::MAX_PINS`]): the first is the baseline the results'
    /// Δ are against, the pictures overlay them all.
    pub pins: Vec<Baseline>,
    /// The bond forces (the forces picture): the generation they were asked for, and
    /// once they arrive what the engine gave or why it gave none.
    pub forces: Option<ForcesOf>,
    /// The generation whose job asked for the c0 ratio (the row shown while the c0
    /// control is selected), if the latest did.
    pub c0_asked: Option<u64>,
}

/// The bond forces asked for one generation of the scenario.
#[derive(Clone, Debug, PartialEq)]
pub struct ForcesOf {
    pub generation: u64,
    pub load: crate::mechanics::Load,
    /// `None` while the worker computes them.
    pub outcome: Option<Result<Box<ForcePictures>, String>>,
}

/// How the state is shown.
#[derive(Clone, Debug)]
pub struct ViewState {
    pub mode: Mode,
    /// Index into [`Control::visible`] of the selected control.
    pub selected: usize,
    pub picture: Picture,
    /// The y quantity of the curve picture (`y`).
    pub curve_y: CurveY,
    /// The x quantity of the curve picture (`a`): it changes only when the user picks it.
    pub curve_x: CurveX,
    /// The load of the forces picture.
    pub force_load: crate::mechanics::Load,
    /// The picture fills the screen (`f`).
    pub full_picture: bool,
    /// Cursor (row, column) in the results table while the results have the focus (`v`).
    pub result_cursor: Option<(usize, usize)>,
    /// First line of the help overlay shown (it scrolls when the terminal is too small).
    pub help_scroll: usize,
    /// Lines the explain pane (`i`) is scrolled by (0 when it opens).
    pub explain_scroll: usize,
    /// The first-start overlay ("what am I looking at"), shown while this is set: the
    /// flag file to write when it is dismissed ([`crate::tui::io::welcome`]).
    pub welcome: Option<PathBuf>,
    /// Spinner frame (advanced by ticks while refining).
    pub spinner: usize,
    pub status: Option<Status>,
    /// Colour allowed (false under NO_COLOR): selection is then reverse/bold only.
    pub colour: bool,
    /// Terminal size (columns, rows) when known; keys are ignored while it is below the
    /// supported minimum (the screen only says "too small" then).
    pub size: Option<(u16, u16)>,
    /// Set by `Quit`; the runtime leaves its loop.
    pub quit: bool,
    /// The lesson an overlay (`?`, `i`, `g`, `x`) was opened from: closing the overlay
    /// goes back to it instead of the main screen.
    pub lesson_behind: Option<Box<LessonState>>,
}

impl App {
    /// A new app on `scenario`; `shipped_states` are the states 1–8 the engine has.
    pub fn new(scenario: Scenario, shipped_states: Vec<u8>, presets_dir: PathBuf) -> App {
        // Every state is offered; those not shipped are marked unavailable and the
        // engine says so when asked for them.
        let mut sources = vec![PackSource::Embedded];
        if let PackSource::File(_) | PackSource::Files(_) = &scenario.source {
            sources.insert(0, scenario.source.clone());
        }
        sources.extend((1..=8).map(PackSource::State));
        App {
            edit: Edit {
                start: scenario.clone(),
                scenario,
                sources,
                shipped_states,
                sample_sets: Vec::new(),
                other_morphology: None,
                saved: None,
                preset_name: None,
                description: "saved from the cempack application".into(),
                presets_dir,
                export_dir: PathBuf::from("."),
            },
            results: Results::default(),
            view: ViewState {
                mode: Mode::Normal,
                selected: 0,
                picture: Picture::Curve,
                curve_y: CurveY::Moduli,
                curve_x: CurveX::S,
                force_load: crate::mechanics::Load::Shear,
                full_picture: false,
                result_cursor: None,
                help_scroll: 0,
                explain_scroll: 0,
                welcome: None,
                spinner: 0,
                status: None,
                colour: true,
                size: None,
                quit: false,
                lesson_behind: None,
            },
        }
    }

    /// The visible controls, in panel order.
    pub fn controls(&self) -> Vec<Control> {
        Control::visible(&self.edit.scenario)
    }

    /// The selected control.
    pub fn selected_control(&self) -> Control {
        let c = self.controls();
        c[self.view.selected.min(c.len() - 1)]
    }

    /// The best outcome for the current generation: (level, outcome, fresh). Falls back
    /// to the best outcome of an older generation (`fresh` = false) while refining.
    pub fn best(&self) -> Option<(Level, &Outcome, bool)> {
        self.results.best()
    }

    /// True while the c0 ratio K₁/K₀, G₁/G₀ is on screen (and asked of the engine): while
    /// the c0 control is selected, the slider whose effect the ratio measures.
    pub fn c0_ratio_shown(&self) -> bool {
        self.selected_control() == Control::C0
    }

    /// True when results cell `q` is on screen ([`Shown`]).
    pub fn cell_shown(&self, q: &Quantity) -> bool {
        match q.shown {
            Shown::Always => true,
            Shown::WhenComputed => self.value_of(q).is_some(),
            Shown::WithC0 => self.c0_ratio_shown(),
        }
    }

    /// True when results row `r` has a cell on screen.
    pub fn row_shown(&self, r: usize) -> bool {
        crate::tui::state::quantities::ROWS[r]
            .iter()
            .any(|q| self.cell_shown(q))
    }

    /// The best value of one report field: (value, level, fresh).
    pub fn number(&self, get: Get) -> Option<(Val, Level, bool)> {
        self.results
            .pick(|o| Val::defined(&o.report, get))
            .and_then(|(l, o, fresh)| Val::of(&o.report, get).map(|v| (v, l, fresh)))
    }

    /// The best value of a results cell, from one outcome: (value in the cell's unit,
    /// level, fresh).
    pub fn value_of(&self, q: &Quantity) -> Option<(Val, Level, bool)> {
        self.results
            .pick(|o| q.present(&o.report))
            .and_then(|(l, o, fresh)| q.of(&o.report).map(|v| (v, l, fresh)))
    }

    /// The report behind the value of results cell `q` (the one [`App::value_of`] reads).
    pub fn report_of(&self, q: &Quantity) -> Option<&Report> {
        self.results
            .pick(|o| q.present(&o.report))
            .map(|(_, o, _)| &o.report)
    }

    /// True while the terminal is smaller than the layout supports.
    pub fn too_small(&self) -> bool {
        self.view
            .size
            .is_some_and(|(w, h)| w < MIN_WIDTH || h < MIN_HEIGHT)
    }

    /// True when the scenario differs from the one last opened or saved.
    pub fn modified(&self) -> bool {
        self.edit
            .saved
            .as_ref()
            .is_some_and(|s| *s != self.edit.scenario)
    }

    /// True when the scenario differs from the one last opened or saved, or (none opened)
    /// from the one the application started on: leaving it asks first.
    pub fn unsaved(&self) -> bool {
        self.edit.scenario != *self.edit.saved.as_ref().unwrap_or(&self.edit.start)
    }

    /// Sample indices the current source offers (at least sample 0).
    pub fn samples_offered(&self) -> Vec<usize> {
        let set = match self.edit.scenario.source {
            PackSource::State(n) => self
                .edit
                .sample_sets
                .iter()
                .find(|(s, _)| *s == n)
                .map(|(_, v)| v.clone()),
            PackSource::Files(ref v) => Some((0..v.len()).collect()),
            _ => None,
        };
        set.filter(|v| !v.is_empty()).unwrap_or_else(|| vec![0])
    }

    /// The best available picture data: (data, level, fresh).
    pub fn picture_data<T>(
        &self,
        f: impl Fn(&Pictures) -> Option<&T>,
    ) -> Option<(&T, Level, bool)> {
        self.results
            .pick(|o| f(&o.pictures).is_some())
            .and_then(|(l, o, fresh)| f(&o.pictures).map(|v| (v, l, fresh)))
    }

    /// True when the current generation's full level has arrived (numbers are final).
    pub fn is_final(&self) -> bool {
        self.results.is_final()
    }

    /// The samples and the solver tolerance behind `level`'s numbers: (samples, tolerance),
    /// tolerance `None` at the instant level (no solve). The samples are those of the
    /// level's latest outcome (before it arrives, those asked for), the tolerance the worker's for the
    /// scenario being edited ([`crate::tui::worker::engine::LOOSE_TOL`] below the full
    /// level).
    pub fn level_basis(&self, level: Level) -> (usize, Option<f64>) {
        let i = Level::ALL.iter().position(|l| *l == level).unwrap_or(0);
        // Before the level's outcome: the samples the scenario asks for.
        let asked = match self.edit.scenario.samples {
            crate::scenario::Samples::One(_) => 1,
            crate::scenario::Samples::All => self.samples_offered().len().max(1),
        };
        let n = self.results.levels[i]
            .as_ref()
            .map_or(asked, |(_, o)| o.report.n_samples.max(1));
        let tol = self.edit.scenario.tol;
        match level {
            Level::Instant => (1, None),
            Level::OneSample => (1, Some(crate::tui::worker::engine::LOOSE_TOL.max(tol))),
            Level::Full => (n, Some(tol)),
        }
    }

    /// The tag beside a number of `level`: `inst` (network only, no solve), or samples
    /// and tolerance, `1s 1e-4`, `5s 1e-8`.
    pub fn level_tag(&self, level: Level) -> String {
        match self.level_basis(level) {
            (_, None) => level.tag().to_string(),
            (n, Some(tol)) => format!("{n}s {tol:.0e}"),
        }
    }

    /// [`App::level_tag`] without the tolerance, where a row has no room for it: `inst`,
    /// `1s`, `5s`.
    pub fn level_tag_short(&self, level: Level) -> String {
        match self.level_basis(level) {
            (_, None) => level.tag().to_string(),
            (n, Some(_)) => format!("{n}s"),
        }
    }

    /// The same in words: "1 sample solved to relative residual 1e-8".
    pub fn level_words(&self, level: Level) -> String {
        match self.level_basis(level) {
            (_, None) => "instant: network statistics, Voigt, Dvorkin-Nur (no solve)".into(),
            (1, Some(tol)) => format!("1 sample solved to relative residual {tol:.0e}"),
            (n, Some(tol)) => format!("mean of {n} samples solved to relative residual {tol:.0e}"),
        }
    }

    /// Show a status message (it expires after [`STATUS_TTL`]).
    pub fn say(&mut self, text: String, error: bool) {
        self.view.status = Some(Status {
            text,
            error,
            at: Instant::now(),
        });
    }
}

impl Results {
    /// The baseline: the first pin, which the results' Δ % are against.
    pub fn baseline(&self) -> Option<&Baseline> {
        self.pins.first()
    }

    /// The best outcome for the current generation: (level, outcome, fresh). Falls back
    /// to the best outcome of an older generation (`fresh` = false) while refining.
    pub fn best(&self) -> Option<(Level, &Outcome, bool)> {
        self.pick(|_| true)
    }

    /// The best outcome that `want` accepts: the highest level of the current generation,
    /// else the most recent stale one.
    pub fn pick(&self, want: impl Fn(&Outcome) -> bool) -> Option<(Level, &Outcome, bool)> {
        let mut stale: Option<(u64, usize, &Outcome)> = None;
        for i in (0..3).rev() {
            if let Some((g, o)) = &self.levels[i]
                && want(o)
            {
                if *g == self.generation {
                    return Some((Level::ALL[i], o, true));
                }
                if stale.is_none_or(|(sg, _, _)| *g > sg) {
                    stale = Some((*g, i, o));
                }
            }
        }
        stale.map(|(_, i, o)| (Level::ALL[i], o, false))
    }

    /// True when the current generation's full level has arrived (numbers are final).
    pub fn is_final(&self) -> bool {
        matches!(&self.levels[2], Some((g, _)) if *g == self.generation)
    }
}
