//! The command line: one file per subcommand, each a thin client of the engine.
//! Every error reaches `main` as one line and exit status 2.

use clap::{Parser, Subcommand};

// Parsing goes through [`parse_args`] (negative numbers allowed, one-line errors).

pub mod args;
pub mod bench;
pub mod bond;
pub mod catalogue;
pub mod dem_bench;
pub mod dn;
pub mod export;
pub mod figures;
pub mod forces;
pub mod generate;
pub mod import;
pub mod lesson;
pub mod network;
pub mod preset;
/// This program's provenance (the application shares it: [`crate::origin`]).
pub use crate::origin as provenance;
pub mod solve;
pub mod states;
pub mod sweep;
pub mod table;

/// cempack: elasticity of cemented granular packs (Theocharis, Roux, Langlois 2020).
#[derive(Debug, Parser)]
#[command(
    name = "cempack",
    version = provenance::VERSION,
    about,
    args_conflicts_with_subcommands = true
)]
pub struct Cli {
    #[command(subcommand)]
    pub command: Option<Command>,
    /// Without a subcommand: the scenario the application opens on, the same flags as
    /// `solve` (a preset, then flags that override its fields).
    #[command(flatten)]
    pub scenario: args::ScenarioArgs,
    /// Without a subcommand: where the application saves and lists your presets (default
    /// $XDG_DATA_HOME/cempack/presets, else ~/.local/share/cempack/presets).
    #[arg(long, value_name = "DIR")]
    pub preset_dir: Option<std::path::PathBuf>,
    /// Without a subcommand: the folder the application's `x` offers for its
    /// `cempack-export-<n>` folders (default: the working directory).
    #[arg(long, value_name = "DIR")]
    pub export_dir: Option<std::path::PathBuf>,
    /// Without a subcommand: start the application from the default scenario, not the
    /// last run's (kept in $XDG_STATE_HOME/cempack/last.ron, else
    /// ~/.local/state/cempack/last.ron, and restored when no preset, pack or scenario
    /// flag is given).
    #[arg(long)]
    pub fresh: bool,
}

/// Subcommands. Without one, cempack opens the terminal application (or, with no
/// terminal, prints a headless solve) on the scenario of the scenario flags.
#[derive(Debug, Subcommand)]
pub enum Command {
    /// Stiffness of one cement bond (paper section 2, Appendix A).
    Bond(bond::BondArgs),
    /// Convert a LAMMPS text dump into a native pack file (Hertz forces from overlaps).
    Import(import::ImportArgs),
    /// Cement a pack (bridging or coating) and describe the bond network (section 3.2).
    ///
    /// Units: h0 in units of the grain diameter d, Δ in units of the grain radius R,
    /// α = a/R; stiffnesses are printed in Ẽ_g R (Ẽ_g = E_g/(1−ν_g²)). Values not given on
    /// the command line come from --preset FILE, else from the default scenario (hydrate
    /// bridging, α = 0.2, h0 = 0.01 d, fit bonds, c0 = 1, embedded pack).
    Network(network::NetworkArgs),
    /// Check a preset file, or write one atomically (the TUI's save, for scripts).
    Preset(preset::PresetArgs),
    /// Dvorkin-Nur cemented-sand moduli and velocities (Dvorkin & Nur 1996; docs/quantities.md).
    Dn(dn::DnArgs),
    /// Assemble a pack by DEM (paper section 3.1): protocols A, B, C, D, L and pressure paths.
    Generate(generate::GenerateArgs),
    /// Time DEM steps on a dense pack, µs per particle-step (the LAMMPS side-by-side benchmark).
    DemBench(dem_bench::DemBenchArgs),
    /// The shipped initial states (mean ± std over samples) beside the paper's Tables 1–2.
    States(states::StatesArgs),
    /// Elastic tensor, K and G of a cemented pack, with estimates and references (section 3.4).
    Solve(solve::SolveArgs),
    /// Speed against error of the moduli engine (a ladder of fidelities): a table or --json.
    Bench(bench::BenchArgs),
    /// Sweep one scenario parameter; one flat solve row per value (CSV or JSON lines).
    Sweep(sweep::SweepArgs),
    /// Regenerate the paper's figures (SVG and PNG) that cempack can compute.
    Figures(figures::FiguresArgs),
    /// The catalogue of reported quantities and scenario parameters (units, ranges, references).
    Catalogue(catalogue::CatalogueArgs),
    /// Build (development time) or check the shipped table of the slab bond model.
    Table(table::TableArgs),
    /// The application's lessons on the paper's findings: list them, or check a lesson file.
    Lesson(lesson::LessonArgs),
}

/// The command line as clap sees it, with negative numbers accepted as values of every
/// subcommand's options (`--alpha -0.1` reaches our range check instead of being read as an
/// unknown flag).
pub fn command() -> clap::Command {
    use clap::CommandFactory;
    Cli::command()
        // The launcher resolves a preset as the application does: a file or a shipped name.
        .mut_arg("preset", |a| {
            a.help(
                "Open the application on this preset (a RON file, or the name of a shipped \
                 preset such as `default`); the scenario flags override its fields",
            )
        })
        .allow_negative_numbers(true)
        .mut_subcommands(|s| s.allow_negative_numbers(true))
}

/// Parse `args` (program name first) into a [`Cli`].
pub fn parse_args<I, T>(args: I) -> Result<Cli, clap::Error>
where
    I: IntoIterator<Item = T>,
    T: Into<std::ffi::OsString> + Clone,
{
    use clap::FromArgMatches;
    let mut cmd = command();
    let m = cmd.try_get_matches_from_mut(args)?;
    Cli::from_arg_matches(&m).map_err(|e| e.format(&mut cmd))
}

/// Whether a clap error is a usage error (exit 2) rather than help or version output.
pub fn is_usage_error(e: &clap::Error) -> bool {
    use clap::error::ErrorKind as K;
    !matches!(
        e.kind(),
        K::DisplayHelp | K::DisplayVersion | K::DisplayHelpOnMissingArgumentOrSubcommand
    )
}

/// A clap usage error as one line: the problem, clap's tip if any, and the usage line.
pub fn one_line(e: &clap::Error) -> String {
    let text = e.render().to_string();
    // clap's layout: paragraphs separated by blank lines; the first is the problem (with
    // indented continuation lines), then tips, the usage line and a pointer to --help.
    let paragraphs: Vec<String> = text
        .split("\n\n")
        .map(|p| p.split_whitespace().collect::<Vec<_>>().join(" "))
        .filter(|p| !p.is_empty())
        .collect();
    let Some((first, rest)) = paragraphs.split_first() else {
        return "invalid command line".into();
    };
    let problem = first.trim_start_matches("error:").trim();
    let extra: Vec<String> = rest
        .iter()
        .filter(|p| !p.starts_with("For more information"))
        .map(|p| match p.strip_prefix("Usage:") {
            Some(u) => format!("usage: {}", u.trim()),
            None => p.clone(),
        })
        .collect();
    if extra.is_empty() {
        problem.to_string()
    } else {
        format!("{problem} ({})", extra.join("; "))
    }
}

/// Run the parsed command line.
pub fn run(cli: Cli) -> crate::Result<()> {
    match cli.command {
        Some(Command::Bond(a)) => bond::run(a),
        Some(Command::Import(a)) => import::run(a),
        Some(Command::Network(a)) => network::run(a),
        Some(Command::Preset(a)) => preset::run(a),
        Some(Command::Dn(a)) => dn::run(a),
        Some(Command::Generate(a)) => generate::run(a),
        Some(Command::DemBench(a)) => dem_bench::run(a),
        Some(Command::States(a)) => states::run(a),
        Some(Command::Solve(a)) => solve::run(a),
        Some(Command::Bench(a)) => bench::run(a),
        Some(Command::Sweep(a)) => sweep::run(a),
        Some(Command::Figures(a)) => figures::run(a),
        Some(Command::Catalogue(a)) => catalogue::run(a),
        Some(Command::Table(a)) => table::run(a),
        Some(Command::Lesson(a)) => lesson::run(a),
        None => launch(cli),
    }
}

/// `cempack` without a subcommand: the application (or, without a terminal, its headless
/// solve) on the preset (a file or a shipped preset's name, else the embedded default) with
/// the scenario flags applied, validated like every other command's scenario.
fn launch(cli: Cli) -> crate::Result<()> {
    let a = &cli.scenario;
    // `--pack` takes several values (a shell glob's files), so a subcommand written after
    // it reads as one more pack: say so rather than report a missing file.
    let command = <Cli as clap::CommandFactory>::command();
    if let Some(p) = a.pack.iter().find(|p| {
        !p.exists()
            && command
                .get_subcommands()
                .any(|c| std::ffi::OsStr::new(c.get_name()) == p.as_os_str())
    }) {
        return Err(crate::Error::param(
            "pack",
            p.display(),
            "is a subcommand: write it first (cempack SUBCOMMAND --pack FILE …)",
        ));
    }
    // One pack file opens on it; a sample set (several, a folder or a pattern) is the
    // flags' source.
    let one = match a.pack.as_slice() {
        [p] if !p.is_dir() && !crate::scenario::flags::is_pattern(p) => Some(p.as_path()),
        _ => None,
    };
    let base = crate::tui::initial_scenario(a.preset.as_deref(), one)?;
    let scenario = args::scenario_from(a, base)?;
    let name = a
        .preset
        .as_deref()
        .and_then(|p| p.file_stem())
        .map(|s| s.to_string_lossy().into_owned());
    // The last run's scenario is restored only when nothing on the command line chose
    // one: a preset, a pack or a flag that changes the default takes effect instead.
    let restore = !cli.fresh
        && a.preset.is_none()
        && a.pack.is_empty()
        && scenario == crate::tui::initial_scenario(None, None)?;
    let options = crate::tui::Options {
        preset_dir: cli.preset_dir,
        export_dir: cli.export_dir,
        restore,
    };
    crate::tui::launch(scenario, name, options)
}

/// Print `value` as one line of compact JSON on stdout (the `--json` output of a command).
pub(crate) fn print_json<T: serde::Serialize>(value: &T) -> crate::Result<()> {
    let line = serde_json::to_string(value).map_err(|e| crate::Error::Numerical(e.to_string()))?;
    println!("{line}");
    Ok(())
}
