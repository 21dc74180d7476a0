use clap::Parser;
use std::process::ExitCode;

fn main() -> ExitCode {
    let cli = cempack::cli::Cli::parse();
    match cempack::cli::run(cli) {
        Ok(()) => ExitCode::SUCCESS,
        Err(e) => {
            eprintln!("error: {e}");
            ExitCode::from(2)
        }
    }
}
