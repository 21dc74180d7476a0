//! `cempack figures`: regenerate the paper's figures cempack can compute (SVG and PNG).

use crate::error::Result;
use crate::figures::{self, Options};
use clap::Args;
use std::path::PathBuf;
use std::time::Instant;

/// Regenerate the paper's figures as DIR/figN.svg, DIR/figN.png and DIR/figN.csv (the
/// plotted points), on every shipped DEM state (or --packs); prints each figure's time and
/// the total.
#[derive(Debug, Args)]
pub struct FiguresArgs {
    /// Output directory (created if missing).
    #[arg(long, value_name = "DIR")]
    pub out: PathBuf,
    /// Comma-separated subset, e.g. fig3,fig6 (default: all).
    #[arg(long, value_enum, value_delimiter = ',', ignore_case = true)]
    pub only: Vec<FigureArg>,
    /// Fewer points per curve (a quick look; the paper's ranges are kept).
    #[arg(long)]
    pub quick: bool,
    /// Comma-separated packs: states with all their samples, e.g. 2,4,5; one sample of a
    /// state as STATE:SAMPLE, e.g. 4:0; pack files (a path with a / or ending in .cpk,
    /// e.g. ./mine.cpk); or embedded (default: every shipped state).
    #[arg(long)]
    pub packs: Option<String>,
}

/// `--only` values: the figure ids of [`figures::ALL`].
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct FigureArg(pub &'static str);

impl clap::ValueEnum for FigureArg {
    fn value_variants<'a>() -> &'a [Self] {
        static ALL: std::sync::OnceLock<Vec<FigureArg>> = std::sync::OnceLock::new();
        ALL.get_or_init(|| figures::ALL.iter().map(|&id| FigureArg(id)).collect())
    }
    fn to_possible_value(&self) -> Option<clap::builder::PossibleValue> {
        Some(clap::builder::PossibleValue::new(self.0))
    }
}

/// Run `cempack figures`.
pub fn run(a: FiguresArgs) -> Result<()> {
    let t0 = Instant::now();
    let ids: Vec<String> = if a.only.is_empty() {
        figures::ALL.iter().map(|s| s.to_string()).collect()
    } else {
        figures::ALL
            .iter()
            .filter(|id| a.only.iter().any(|f| f.0 == **id))
            .map(|s| s.to_string())
            .collect()
    };
    let sets = match &a.packs {
        Some(p) => figures::parse_packs(p)?,
        None => figures::pack_sets(),
    };
    let mut digests = Vec::new();
    for set in &sets {
        for &k in &set.samples {
            digests.push(set.source.read(k)?.1);
        }
    }
    let o = Options {
        quick: a.quick,
        sets,
        comments: super::provenance::of(Vec::new(), &digests).comment_block(),
    };
    let labels: Vec<&str> = o.sets.iter().map(|s| s.label.as_str()).collect();
    eprintln!("figures: packs {}", labels.join(", "));
    for w in figures::run(&a.out, &ids, &o)? {
        let names: Vec<String> = w.files.iter().map(|f| f.display().to_string()).collect();
        let share = if w.shared_by > 1 {
            format!(" (1/{} of the shared grid)", w.shared_by)
        } else {
            String::new()
        };
        println!("{:6} {:7.1} s{share}  {}", w.id, w.seconds, names.join(" "));
    }
    println!("total {:.1} s", t0.elapsed().as_secs_f64());
    Ok(())
}
