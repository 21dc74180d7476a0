//! The application's files and the headless mode: export (`x`) and its handout, the results table copied (`c`), presets (shipped and the
//! user's, atomic save), the first-start overlay's flag and the solve printed when there is no terminal.

pub mod copy;
pub mod export;
pub mod handout;
pub mod headless;
pub mod last;
pub mod packs;
pub mod presets;
pub mod terminal;
pub mod welcome;
