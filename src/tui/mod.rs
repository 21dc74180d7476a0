//! The interactive terminal application (issue 6): a thin client of [`crate::scenario`].
