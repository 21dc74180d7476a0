//! The application's state: the [`app::App`] that the update changes and the view draws,
//! the actions that change it and the keymap that makes them from keys, the controls, the
//! results table, the curve's axes, the sensitivities, the pinned comparison and the
//! lesson being followed. No I/O.

pub mod action;
pub mod app;
pub mod collapse;
pub mod compare;
pub mod controls;
pub mod curve;
pub mod keymap;
pub mod lesson;
pub mod mode;
pub mod quantities;
pub mod sensitivity;
