//! Everything that can happen to the application, as data: key presses are turned into
//! [`Action`]s by the keymap, the worker's results and the outcome of file operations
//! arrive as actions too, and [`crate::tui::update::update`] is the only place that reacts.

use crate::scenario::Scenario;
use crate::tui::io::presets::Item;
use crate::tui::state::lesson::Lesson;
use crate::tui::worker::Msg;
use std::path::PathBuf;

/// One step of a slider or choice: direction and size.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Step {
    /// Fine step (arrows, h/l): `+1` up, `-1` down.
    Fine(i8),
    /// Coarse step (+/-, PgUp/PgDn): `+1` up, `-1` down.
    Coarse(i8),
    /// Jump to the lower end of the range.
    Min,
    /// Jump to the upper end of the range.
    Max,
}

/// An input to [`crate::tui::update::update`].
#[derive(Debug)]
pub enum Action {
    /// Leave the application (q, Ctrl-C).
    Quit,
    /// Any key while the first-start overlay is shown: it closes (the key does nothing
    /// else).
    DismissWelcome,
    /// `q`: quit, asking first when the scenario has unsaved changes.
    QuitAsk,
    /// Show or hide the help overlay.
    ToggleHelp,
    /// `g`: the help overlay at its glossary of the terms on screen.
    Glossary,
    /// Show or hide the explain pane of the selected control.
    ToggleExplain,
    /// Move the selection up one control (or one preset in the preset list).
    SelectPrev,
    /// Move the selection down one control (or one preset in the preset list).
    SelectNext,
    /// Change the selected control by a step.
    Adjust(Step),
    /// Switch between bridging and coating.
    ToggleMorphology,
    /// Show the next picture in the lower panel.
    NextPicture,
    /// Show the previous picture.
    PrevPicture,
    /// Start typing a value for the selected slider.
    BeginEdit,
    /// Open the "save preset as" prompt.
    SavePrompt,
    /// Open the preset list (the runtime lists `presets/`).
    OpenPrompt,
    /// Open the prompt for a pack file, folder or pattern (a new pack or sample set).
    PackPrompt,
    /// Recompute the current scenario from scratch.
    Recompute,
    /// Move the cursor to the results table, or back to the controls.
    FocusResults,
    /// Pin the current scenario's results as the baseline.
    Pin,
    /// Forget the baseline.
    Unpin,
    /// Next y quantity of the curve picture.
    CycleCurveY,
    /// Next x quantity of the curve picture (S, a/R, h0/d, Δ/R), or the next load of the
    /// forces picture.
    CycleCurveX,
    /// Show the picture full screen, or back.
    ToggleFullPicture,
    /// A typed character in a prompt.
    Char(char),
    /// Delete the last typed character.
    Backspace,
    /// Confirm the prompt or the list selection.
    Confirm,
    /// Close the prompt, list or help without doing anything.
    Cancel,
    /// The terminal was resized to (columns, rows) (the next frame redraws everything).
    Resize(u16, u16),
    /// Select the control at this row index (mouse click).
    SelectControl(usize),
    /// Select the slider at this row index and set it at this fraction (0–1) of its bar.
    SelectAndSet(usize, f64),
    /// Set the selected slider at this fraction (0–1) of its bar (mouse drag).
    SetFraction(f64),
    /// Put the results cursor on this (row, column) cell (click on a result).
    SelectResult(usize, usize),
    /// Scroll the help overlay by a line or a column.
    Scroll(Step),
    /// Show this picture (click on its tab).
    ShowPicture(crate::tui::state::app::Picture),
    /// Answer "yes" to a question (replace the preset).
    Yes,
    /// Answer "no" to a question.
    No,
    /// Spinner animation tick while the worker is busy.
    Tick,
    /// The runtime listed the shipped presets and the preset directory.
    PresetsListed(Vec<Item>),
    /// A preset was read: its name as shown, and the scenario.
    PresetLoaded(String, Box<Scenario>),
    /// The packs typed (as typed) were read and checked: the scenario on them.
    PacksOpened(String, Box<Scenario>),
    /// Saving would replace the user preset of this name: ask first.
    AskOverwrite(String),
    /// A preset file was written.
    PresetSaved(PathBuf),
    /// A file operation failed (one-line message).
    FileError(String),
    /// A result message from the worker.
    Worker(Msg),
    /// Open the list of lessons.
    OpenLessons,
    /// Next step of the lesson (next lesson in the list).
    LessonNext,
    /// Previous step of the lesson (previous lesson in the list).
    LessonPrev,
    /// Ask for the folder to export into (the export itself follows on Enter).
    Export,
    /// The export folder was written; what it lacks (empty when complete).
    Exported(PathBuf, String),
    /// Copy the results table as plain text (a file in the export folder, the clipboard).
    CopyResults,
    /// The results table was written to this file (and sent to the clipboard).
    Copied(PathBuf),
    /// The runtime read the user's lesson folder: the lessons that passed the check, by
    /// file name, and the one-line errors of those that did not.
    LessonsListed(Vec<(String, Lesson)>, Vec<String>),
    /// A lesson file opened from the lesson list passed the check.
    LessonLoaded(PathBuf, Box<Lesson>),
}
