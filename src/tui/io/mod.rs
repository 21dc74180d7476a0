//! The application's files and the headless mode: export (`x`), presets (shipped and the
//! user's, atomic save) and the solve printed when there is no terminal.

pub mod export;
pub mod headless;
pub mod last;
pub mod presets;
