//! `cempack lesson`: the lessons of the terminal application (`L`): list the shipped ones,
//! or check a lesson file before sharing it.

use crate::error::Result;
use crate::tui::lessons;
use clap::{Args, Subcommand};
use std::path::PathBuf;

/// List the shipped lessons or check a lesson file.
#[derive(Debug, Args)]
pub struct LessonArgs {
    #[command(subcommand)]
    pub action: LessonAction,
}

#[derive(Debug, Subcommand)]
pub enum LessonAction {
    /// The shipped lessons: file, number of steps, title and the paper's section or figure.
    List,
    /// Check a lesson file (RON): syntax, every step's scenario against the parameter
    /// ranges, text lengths, the quantities it names. One line per error, exit status 2.
    Check {
        /// The lesson file.
        file: PathBuf,
    },
}

/// Run `cempack lesson`.
pub fn run(a: LessonArgs) -> Result<()> {
    match a.action {
        LessonAction::List => {
            for (name, text) in lessons::SHIPPED {
                let l = lessons::parse(text, name)?;
                println!(
                    "{name:<26} {} steps  {} ({})",
                    l.steps.len(),
                    l.title,
                    l.cites
                );
            }
        }
        LessonAction::Check { file } => {
            let l = lessons::load(&file)?;
            println!(
                "{}: ok, {} steps, \"{}\" ({})",
                file.display(),
                l.steps.len(),
                l.title,
                l.cites
            );
        }
    }
    Ok(())
}
