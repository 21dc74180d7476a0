//! The terminal application: key map, presets, state updates, rendered views (insta
//! snapshots in `snapshots/`), the background worker and end-to-end sessions under tmux.

mod tui_support;

mod e2e_tui;
mod tui_keymap;
mod tui_presets;
mod tui_update;
mod tui_views;
mod tui_worker;
