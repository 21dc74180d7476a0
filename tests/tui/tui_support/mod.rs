//! Shared helpers for the TUI tests: synthetic outcomes (test data, not an engine) and
//! key events.
#![allow(dead_code)]

use cempack::scenario::{Report, SampleValues, Scenario};
use cempack::tui::state::action::Action;
use cempack::tui::state::app::App;
use cempack::tui::state::controls::Control;
use cempack::tui::state::keymap;
use cempack::tui::update::Effect;
use cempack::tui::worker::compute::{Histogram, Level, Outcome, Pictures, Slice};
use cempack::tui::worker::{Job, Msg, Reply};
use ratatui::crossterm::event::{KeyCode, KeyEvent, KeyModifiers};

/// A key press.
pub fn key(code: KeyCode) -> KeyEvent {
    KeyEvent::new(code, KeyModifiers::NONE)
}

/// The action the keymap gives for `code` in the app's current mode.
pub fn act(app: &App, code: KeyCode) -> Action {
    keymap::action_for(app.view.mode.context(), &key(code))
        .unwrap_or_else(|| panic!("{code:?} is unbound in {:?}", app.view.mode))
}

/// Press `code`: its action in the app's mode, through the update; the effects.
pub fn press(app: &mut App, code: KeyCode) -> Vec<Effect> {
    let a = act(app, code);
    cempack::tui::update(app, a)
}

/// Type `text` one character at a time.
pub fn typed(app: &mut App, text: &str) {
    for c in text.chars() {
        press(app, KeyCode::Char(c));
    }
}

/// Select control `c` (it must be shown).
pub fn select(app: &mut App, c: Control) {
    app.view.selected = app
        .controls()
        .iter()
        .position(|x| *x == c)
        .expect("a visible control");
}

/// The solve jobs among `effects`.
pub fn solve_jobs(effects: &[Effect]) -> Vec<&Job> {
    effects
        .iter()
        .filter_map(|e| match e {
            Effect::Solve(j) => Some(&**j),
            _ => None,
        })
        .collect()
}

/// `app` with a job submitted and every level of it delivered ([`outcome_for`] its
/// scenario), then the job done.
pub fn with_all_levels(mut app: App) -> App {
    cempack::tui::update::resubmit(&mut app);
    for l in Level::ALL {
        let o = outcome_for(&app.edit.scenario, l);
        deliver(&mut app, Reply::Level(l, Box::new(o)));
    }
    deliver(&mut app, Reply::Done);
    app
}

/// A fresh app on the default scenario, no shipped states, presets in `dir`.
pub fn app_in(dir: &std::path::Path) -> App {
    let mut a = App::new(Scenario::default(), vec![], dir.to_path_buf());
    a.view.colour = false;
    a
}

/// Offsets of the synthetic samples, in units of the spread: their mean is 0 and their
/// sample standard deviation 1 + 1e-12, so that a spread on a rounding tie (16.5 shown
/// as an integer) always rounds up, whatever the last bits of the samples' arithmetic.
const SAMPLE_OFFSETS: [f64; 5] = [-1.0 - 1e-12, -1.0 - 1e-12, 0.0, 1.0 + 1e-12, 1.0 + 1e-12];

/// Set one value of `o`'s report to `v` (its mean), each of its samples' to `v` plus
/// `std` times an offset so that their spread is `std` (`put` writes the value into one
/// sample's values); without samples the report has no spread.
pub fn set(o: &mut Outcome, v: f64, std: Option<f64>, put: impl Fn(&mut SampleValues, f64)) {
    put(&mut o.report.values, v);
    for (s, c) in o.report.per_sample.iter_mut().zip(SAMPLE_OFFSETS) {
        put(s, v + std.unwrap_or(0.0) * c);
    }
}

/// Synthetic numbers for view tests: plausible magnitudes for hydrate bridging; at the
/// full level a report of 5 samples, K and G spread by 2 %; with the warnings the
/// engine's rules give for the default scenario ([`outcome_for`]).
pub fn outcome(level: Level) -> Outcome {
    outcome_for(&Scenario::default(), level)
}

/// [`outcome`] with the warnings the engine's rules of validity give for scenario `s` and
/// these values (`cempack::scenario::validity::warnings`).
pub fn outcome_for(s: &Scenario, level: Level) -> Outcome {
    let mut v = SampleValues {
        bulk_voigt_pa: Some(1.9e9),
        shear_voigt_pa: Some(1.5e9),
        bulk_dn_pa: Some(2.2e9),
        shear_dn_pa: Some(2.0e9),
        ..SampleValues::default()
    };
    let n = &mut v.network;
    (n.z, n.z_star, n.x1, n.saturation) = (5.1, 5.4, 0.041, 0.031);
    (n.kn_mean_egr, n.kt_mean_egr, n.phi) = (0.0912, 0.0311, 0.64);
    if level >= Level::OneSample {
        v.bulk_uncemented_pa = Some(0.11e9);
        v.shear_uncemented_pa = Some(0.06e9);
        v.bulk_reuss_pa = Some(1.0e9);
        v.poisson = Some(0.24);
        v.vp_m_s = Some(1650.0);
        v.vs_m_s = Some(950.0);
    }
    let full = level == Level::Full;
    let samples = if full { 5 } else { 1 };
    let mut o = Outcome {
        report: Report {
            per_sample: if full { vec![v.clone(); 5] } else { Vec::new() },
            values: v,
            n_samples: samples,
            samples: (0..samples).collect(),
            ..Report::default()
        },
        pack: Some("embedded: synthetic test pack, N = 4000".into()),
        note: format!("synthetic {}", level.tag()),
        ..Outcome::default()
    };
    if level >= Level::OneSample {
        let spread = |x: f64| full.then_some(0.02 * x);
        set(&mut o, 1.2e9, spread(1.2e9), |s, x| s.bulk_pa = Some(x));
        set(&mut o, 0.75e9, spread(0.75e9), |s, x| s.shear_pa = Some(x));
    }
    o.pictures = pictures();
    warn(&mut o, s);
    o
}

/// Give `o`'s report the warnings of the engine's rules of validity for scenario `s`.
pub fn warn(o: &mut Outcome, s: &Scenario) {
    let r = &mut o.report;
    r.warnings = cempack::scenario::validity::warnings(s, &r.values, &r.per_sample);
}

/// Synthetic picture data: z(h), a k_n histogram and a slice (no pressure profile).
fn pictures() -> Pictures {
    let z_of_h = (0..=20)
        .map(|i| {
            let h = i as f64 * 0.005;
            (h, 4.6 + 30.0 * h)
        })
        .collect();
    let slice = Slice {
        cell: 10.0,
        z: 5.0,
        grains: vec![
            [2.0, 2.0, 1.0],
            [4.0, 2.2, 0.8],
            [3.0, 4.0, 0.9],
            [7.5, 7.0, 1.0],
        ],
        bonds: vec![[2.0, 2.0, 4.0, 2.2], [4.0, 2.2, 3.0, 4.0]],
    };
    Pictures {
        z_of_h: Some(z_of_h),
        kn_hist: Some(Histogram {
            edges: (0..=8).map(|i| 0.02 * i as f64).collect(),
            counts: vec![3, 10, 25, 40, 31, 18, 6, 2],
        }),
        slice: Some(slice),
        pressure: None,
        bond: None,
    }
}

/// The outcomes of `app`'s current generation, to change their synthetic values.
pub fn current_outcomes(app: &mut App) -> impl Iterator<Item = &mut Outcome> {
    let g = app.results.generation;
    app.results
        .levels
        .iter_mut()
        .flatten()
        .filter(move |(k, _)| *k == g)
        .map(|(_, o)| o.as_mut())
}

/// Deliver a worker reply for `app`'s current generation.
pub fn deliver(app: &mut App, r: Reply) {
    let generation = app.results.generation;
    cempack::tui::update(
        app,
        Action::Worker(Msg {
            generation,
            reply: r,
        }),
    );
}

/// The whole screen of `app` drawn on a `w`×`h` TestBackend, one line per row.
pub fn render(app: &App, w: u16, h: u16) -> String {
    let mut t = ratatui::Terminal::new(ratatui::backend::TestBackend::new(w, h)).unwrap();
    t.draw(|f| cempack::tui::view::view(app, f)).unwrap();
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

/// [`render`] with each row's trailing blanks trimmed (the form the snapshots store).
pub fn screen(app: &App, w: u16, h: u16) -> String {
    render(app, w, h)
        .lines()
        .map(|l| format!("{}\n", l.trim_end()))
        .collect()
}

/// Synthetic slopes (d ln K, d ln G) of the sliders, in panel order of the default
/// bridging scenario: a/R, h0/d, G_c, ν_c, c0.
pub const SLOPES: [(f64, f64); 5] = [
    (0.9, 1.1),
    (0.12, 0.2),
    (0.35, 0.45),
    (-0.05, 0.1),
    (0.6, 0.8),
];

/// Deliver every sensitivity point of the current job with moduli K = 1.2 GPa · x^sK,
/// G = 0.75 GPa · x^sG, so that each slider's slopes are [`SLOPES`].
pub fn fill_sensitivity(app: &mut App) {
    let entries = app
        .results
        .sensitivity
        .as_ref()
        .expect("planned")
        .entries
        .clone();
    for (i, e) in entries.iter().enumerate() {
        let (sk, sg) = SLOPES[i % SLOPES.len()];
        for side in 0..2 {
            let x = e.xs[side];
            let kg = (1.2e9 * x.powf(sk), 0.75e9 * x.powf(sg));
            deliver(app, Reply::SensitivityPoint(2 * i + side, Ok(kg)));
        }
    }
}
