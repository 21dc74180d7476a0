//! What the application is showing: the picture of the lower panel ([`Picture`]), the mode
//! that decides what keys mean ([`Mode`]) and what a confirmation would discard
//! ([`Discard`]).

use crate::tui::io::presets::Item;
use crate::tui::state::controls::Control;
use crate::tui::state::keymap::Context;
use crate::tui::state::lesson::LessonState;

/// The pictures of the lower panel, in Tab order (lessons name them by these variant
/// names).
#[derive(Clone, Copy, Debug, PartialEq, Eq, serde::Serialize, serde::Deserialize)]
pub enum Picture {
    /// K and G against saturation along the active slider.
    Curve,
    /// z(h) with the current bonding range marked (Fig. 5).
    ZofH,
    /// Histogram of k_n over the bonds.
    Histogram,
    /// A slice of the pack with grains and bonds.
    Slice,
    /// The bond forces under one load: P(f/⟨f⟩) of the cemented bonds and the uncemented
    /// contacts, and the force slice.
    Forces,
    /// Pressure under one bond (slab model).
    Pressure,
    /// The sliders ranked by d ln K/d ln x and d ln G/d ln x (a tornado chart).
    Sensitivity,
    /// Fig. 12's collapse: K d/⟨k_n⟩ and G d/⟨k_n⟩ against z Φ.
    Collapse,
}

impl Picture {
    pub const ALL: [Picture; 8] = [
        Picture::Curve,
        Picture::ZofH,
        Picture::Histogram,
        Picture::Slice,
        Picture::Forces,
        Picture::Pressure,
        Picture::Sensitivity,
        Picture::Collapse,
    ];
    /// Tab title.
    pub fn title(self) -> &'static str {
        match self {
            Picture::Curve => "K,G vs S",
            Picture::ZofH => "z(h)",
            Picture::Histogram => "k_n hist",
            Picture::Slice => "slice",
            Picture::Forces => "forces",
            Picture::Pressure => "p(r) bond",
            Picture::Sensitivity => "sensitivity",
            Picture::Collapse => "zΦ",
        }
    }
}

/// What the keyboard is talking to.
#[derive(Clone, Debug, PartialEq)]
pub enum Mode {
    /// The main screen.
    Normal,
    /// The `?` overlay.
    Help,
    /// The `i` pane: the catalogue entry of the selected control or result.
    Explain,
    /// Typing a value for a slider. `fresh`: the pre-filled text is selected, so the
    /// first typed character replaces it (Backspace clears it).
    Edit {
        control: Control,
        buffer: String,
        fresh: bool,
    },
    /// Typing a preset name to save as (`fresh` as for [`Mode::Edit`]).
    SaveAs { buffer: String, fresh: bool },
    /// Typing the folder an export is written into (`fresh` as for [`Mode::Edit`]).
    ExportTo { buffer: String, fresh: bool },
    /// Typing a pack file, a folder or a pattern to open as the scenario's pack or sample
    /// set (`fresh` as for [`Mode::Edit`]).
    OpenPack { buffer: String, fresh: bool },
    /// Asking whether to replace the existing user preset `name` (y / n).
    ConfirmOverwrite { name: String },
    /// Asking whether to leave a scenario changed since it was opened, saved or restored
    /// (y / n), before `then` replaces or ends it.
    ConfirmDiscard { then: Discard },
    /// Choosing a preset to open; `None` while the directory is being listed.
    Open {
        items: Option<Vec<Item>>,
        cursor: usize,
    },
    /// Choosing or walking a lesson (`L`).
    Lesson(Box<LessonState>),
}

impl Mode {
    /// The keymap context of this mode.
    pub fn context(&self) -> Context {
        match self {
            Mode::Normal | Mode::Explain => Context::Main,
            Mode::Help => Context::Help,
            Mode::Edit { .. }
            | Mode::SaveAs { .. }
            | Mode::ExportTo { .. }
            | Mode::OpenPack { .. } => Context::Prompt,
            Mode::Lesson(st) if st.prompt.is_some() => Context::Prompt,
            Mode::Lesson(st) if st.leaving => Context::Confirm,
            Mode::ConfirmOverwrite { .. } | Mode::ConfirmDiscard { .. } => Context::Confirm,
            Mode::Open { .. } => Context::List,
            Mode::Lesson(_) => Context::Lesson,
        }
    }
}

/// What would replace or end a changed scenario, once the user agrees.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Discard {
    /// `q`: quit (the scenario is still kept for the next start).
    Quit,
    /// `o`: open a preset in its place.
    Open,
    /// `L`: a lesson sets its own scenarios.
    Lesson,
}
