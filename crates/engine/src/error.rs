//! The engine's error type. Every message is one line that names the problem and the place
//! (file, field, parameter). The binary prints it as `error: …` and exits with status 2.

use thiserror::Error;

/// Everything that can go wrong in cempack, as one-line messages.
#[derive(Debug, Error)]
pub enum Error {
    /// A parameter outside its physical or supported range: `name` is the parameter
    /// as the user knows it (CLI flag or preset field).
    #[error("invalid parameter {name} = {value}: {why}")]
    Param {
        name: String,
        value: String,
        why: String,
    },
    /// A file that could not be read or written.
    #[error("{path}: {why}")]
    Io { path: String, why: String },
    /// A file whose content is malformed; `place` is e.g. `file:line:col` or `file: record 12`.
    #[error("{place}: {why}")]
    Format { place: String, why: String },
    /// A computation that could not produce a result (explained).
    #[error("{0}")]
    Numerical(String),
    /// A background computation was cancelled because a newer one superseded it.
    #[error("cancelled")]
    Cancelled,
    /// A feature that exists in the interface but is not built yet (names the feature).
    #[error("not available yet: {0}")]
    NotYet(String),
}

impl Error {
    /// Shorthand for [`Error::Param`].
    pub fn param(name: &str, value: impl std::fmt::Display, why: &str) -> Self {
        Error::Param {
            name: name.to_string(),
            value: value.to_string(),
            why: why.to_string(),
        }
    }
    /// Shorthand for [`Error::Io`] from a std error.
    pub fn io(path: impl std::fmt::Display, e: impl std::fmt::Display) -> Self {
        Error::Io {
            path: path.to_string(),
            why: e.to_string(),
        }
    }
    /// Shorthand for [`Error::Format`].
    pub fn format(place: impl std::fmt::Display, why: impl std::fmt::Display) -> Self {
        Error::Format {
            place: place.to_string(),
            why: why.to_string(),
        }
    }
}

/// Result with the engine's [`Error`](enum@Error).
pub type Result<T> = std::result::Result<T, Error>;
