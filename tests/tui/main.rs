//! The terminal application: key map, presets, state updates, rendered views (insta
//! snapshots in `snapshots/`), the background worker and end-to-end sessions under tmux.

#[path = "../common/busy.rs"]
mod busy;
mod e2e_homework;
mod e2e_last;
mod e2e_lessons;
mod e2e_tui;
mod fault_files;
#[path = "../common/tmux.rs"]
mod tmux_check;
mod tui_axes;
mod tui_bond_pane;
mod tui_c0_ratio;
mod tui_charts;
mod tui_collapse;
mod tui_compare;
mod tui_explain;
mod tui_explain_plain;
mod tui_export;
mod tui_export_curve;
mod tui_export_slides;
mod tui_forces;
mod tui_glossary;
mod tui_keymap;
mod tui_lesson_files;
mod tui_lesson_steps;
mod tui_lesson_symbols;
mod tui_lessons;
mod tui_log_steps;
mod tui_mouse;
mod tui_open_packs;
mod tui_pins;
mod tui_pins_pictures;
mod tui_pins_rows;
mod tui_preset_files;
mod tui_presets;
mod tui_results;
mod tui_sensitivity;
mod tui_slab;
mod tui_status;
mod tui_support;
mod tui_teaching;
mod tui_typing;
mod tui_update;
mod tui_views;
mod tui_welcome;
mod tui_worker;
