//! The paper's figures that cempack can compute, regenerated as SVG and PNG (issue 7).
//!
//! One file per figure family: [`bond`] (Figs. 3, 6: single bonds, no pack), [`network`]
//! (Figs. 5, 7, 8: cementation statistics), [`moduli`] (Figs. 12, 13, 15–17: moduli solves).
//! Every figure's caption names its bond model and the packs it used; packs are the
//! embedded default pack plus whatever DEM states are shipped in `assets/states/`.

pub mod bond;
pub mod moduli;
pub mod network;
pub mod plot;

use crate::assets;
use crate::error::{Error, Result};
use crate::scenario::PackSource;
use std::path::{Path, PathBuf};
use std::time::Instant;

/// Every figure id `cempack figures` knows, in output order.
pub const ALL: [&str; 9] = [
    "fig3", "fig5", "fig6", "fig7", "fig8", "fig12", "fig13", "fig15", "fig17",
];

/// A pack and its samples, as one curve family of a figure.
#[derive(Clone, Debug)]
pub struct PackSet {
    pub label: String,
    pub source: PackSource,
    pub samples: Vec<usize>,
}

/// The packs available now: the embedded pack, then each shipped state 1–8 with all its
/// samples.
pub fn pack_sets() -> Vec<PackSet> {
    let mut v = vec![PackSet {
        label: "embedded".into(),
        source: PackSource::Embedded,
        samples: vec![0],
    }];
    for s in 1..=assets::N_STATES {
        let samples = assets::available_samples(s);
        if !samples.is_empty() {
            v.push(PackSet {
                label: format!("state {s}"),
                source: PackSource::State(s),
                samples,
            });
        }
    }
    v
}

/// Mean and standard deviation (n − 1 denominator; 0 for one value).
pub fn mean_std(x: &[f64]) -> (f64, f64) {
    let n = x.len().max(1) as f64;
    let m = x.iter().sum::<f64>() / n;
    let s = if x.len() > 1 {
        (x.iter().map(|v| (v - m).powi(2)).sum::<f64>() / (n - 1.0)).sqrt()
    } else {
        0.0
    };
    (m, s)
}

/// How much to compute.
#[derive(Clone, Debug)]
pub struct Options {
    /// Fewer points per curve (smoke tests); the full setting follows the paper's ranges.
    pub quick: bool,
    /// Packs to use (default: [`pack_sets`]).
    pub sets: Vec<PackSet>,
}

/// One written figure.
#[derive(Clone, Debug)]
pub struct Written {
    pub id: String,
    pub files: Vec<PathBuf>,
    pub seconds: f64,
    pub caption: String,
}

/// Check `--only` ids.
pub fn parse_only(list: &str) -> Result<Vec<String>> {
    list.split(',')
        .map(|s| s.trim().to_lowercase())
        .filter(|s| !s.is_empty())
        .map(|s| {
            if ALL.contains(&s.as_str()) {
                Ok(s)
            } else {
                Err(Error::param(
                    "only",
                    &s,
                    &format!("known figures: {}", ALL.join(",")),
                ))
            }
        })
        .collect()
}

/// Compute and write the figures `ids` into `out` (created if missing).
pub fn run(out: &Path, ids: &[String], o: &Options) -> Result<Vec<Written>> {
    std::fs::create_dir_all(out).map_err(|e| Error::io(out.display(), e))?;
    let want = |id: &str| ids.iter().any(|x| x == id);
    let (n_slab, n_h, n_a) = if o.quick { (3, 5, 3) } else { (8, 21, 10) };
    let mut done = Vec::new();
    let mut emit = |fig: plot::Figure, t: Instant| -> Result<()> {
        let files = plot::render(&fig, out)?;
        done.push(Written {
            id: fig.id.clone(),
            files,
            seconds: t.elapsed().as_secs_f64(),
            caption: fig.caption.clone(),
        });
        Ok(())
    };
    for id in ALL {
        if !want(id) {
            continue;
        }
        let t = Instant::now();
        match id {
            "fig3" => emit(bond::fig3(n_slab), t)?,
            "fig6" => emit(bond::fig6(n_slab), t)?,
            "fig5" => emit(network::fig5(&o.sets, n_h)?, t)?,
            "fig7" | "fig8" => {
                // Computed together; emit whichever was asked (once).
                if id == "fig8" && want("fig7") {
                    continue;
                }
                let (f7, f8) = network::fig7_8(&o.sets, n_a)?;
                if want("fig7") {
                    emit(f7, t)?;
                }
                if want("fig8") {
                    emit(f8, Instant::now())?;
                }
            }
            _ => {}
        }
    }
    let mods: Vec<&str> = moduli::IDS.iter().copied().filter(|id| want(id)).collect();
    let t = Instant::now();
    let figs = moduli::figures(&mods, &o.sets, o.quick)?;
    let per = figs.len().max(1) as f64;
    for fig in figs {
        let files = plot::render(&fig, out)?;
        done.push(Written {
            id: fig.id.clone(),
            files,
            // The grid is shared: each figure gets an equal share of its time.
            seconds: t.elapsed().as_secs_f64() / per,
            caption: fig.caption.clone(),
        });
    }
    Ok(done)
}
