//! Shared helpers for the TUI tests: synthetic outcomes (test data, not an engine) and
//! key events.
#![allow(dead_code)]

use cempack::scenario::Scenario;
use cempack::tui::state::action::Action;
use cempack::tui::state::app::App;
use cempack::tui::update::keymap::{self};
use cempack::tui::worker::compute::{Histogram, Level, Numbers, Outcome, Pictures, Slice, Val};
use cempack::tui::worker::{Msg, Reply};
use crossterm::event::{KeyCode, KeyEvent, KeyModifiers};

/// A key press.
pub fn key(code: KeyCode) -> KeyEvent {
    KeyEvent::new(code, KeyModifiers::NONE)
}

/// The action the keymap gives for `code` in the app's current mode.
pub fn act(app: &App, code: KeyCode) -> Action {
    keymap::action_for(app.mode.context(), &key(code))
        .unwrap_or_else(|| panic!("{code:?} is unbound in {:?}", app.mode))
}

/// A fresh app on the default scenario, no shipped states, presets in `dir`.
pub fn app_in(dir: &std::path::Path) -> App {
    let mut a = App::new(Scenario::default(), vec![], dir.to_path_buf());
    a.colour = false;
    a
}

/// Synthetic numbers for view tests: plausible magnitudes for hydrate bridging, with a
/// spread at the full level.
pub fn outcome(level: Level) -> Outcome {
    let spread = |v: f64| Val {
        v,
        std: (level == Level::Full).then_some(0.02 * v),
    };
    let mut n = Numbers {
        z: Some(Val::one(5.1)),
        z_star: Some(Val::one(5.4)),
        x1: Some(Val::one(0.041)),
        saturation: Some(Val::one(0.031)),
        kn_mean: Some(Val::one(0.0912)),
        kt_mean: Some(Val::one(0.0311)),
        bulk_voigt_pa: Some(Val::one(1.9e9)),
        shear_voigt_pa: Some(Val::one(1.5e9)),
        bulk_dn_pa: Some(Val::one(2.2e9)),
        shear_dn_pa: Some(Val::one(2.0e9)),
        ..Numbers::default()
    };
    if level >= Level::OneSample {
        n.bulk_pa = Some(spread(1.2e9));
        n.shear_pa = Some(spread(0.75e9));
        n.bulk0_pa = Some(Val::one(0.11e9));
        n.shear0_pa = Some(Val::one(0.06e9));
        n.bulk_reuss_pa = Some(Val::one(1.0e9));
        n.poisson = Some(Val::one(0.24));
        n.vp_m_s = Some(Val::one(1650.0));
        n.vs_m_s = Some(Val::one(950.0));
    }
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
    Outcome {
        numbers: n,
        pictures: Pictures {
            z_of_h: Some(z_of_h),
            kn_hist: Some(Histogram {
                edges: (0..=8).map(|i| 0.02 * i as f64).collect(),
                counts: vec![3, 10, 25, 40, 31, 18, 6, 2],
            }),
            slice: Some(slice),
            pressure: None,
        },
        samples: if level == Level::Full { 5 } else { 1 },
        pack: Some("embedded: synthetic test pack, N = 4000".into()),
        note: format!("synthetic {}", level.tag()),
        report: None,
    }
}

/// Deliver a worker reply for `app`'s current generation.
pub fn deliver(app: &mut App, r: Reply) {
    let generation = app.generation;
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
    let entries = app.sensitivity.as_ref().expect("planned").entries.clone();
    for (i, e) in entries.iter().enumerate() {
        let (sk, sg) = SLOPES[i % SLOPES.len()];
        for side in 0..2 {
            let x = e.xs[side];
            let kg = (1.2e9 * x.powf(sk), 0.75e9 * x.powf(sg));
            deliver(app, Reply::SensitivityPoint(2 * i + side, Ok(kg)));
        }
    }
}
