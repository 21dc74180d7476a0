//! The application's state: the [`app::App`] that [`crate::tui::update()`] changes and
//! [`crate::tui::view()`] draws, the actions that change it, the controls, the pinned
//! comparison and the results table. No I/O.

pub mod action;
pub mod app;
pub mod compare;
pub mod controls;
pub mod quantities;
