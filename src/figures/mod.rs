//! The paper's figures that cempack can compute, regenerated as SVG and PNG.
//!
//! One file per figure family: [`bond`] (Figs. 3, 6: single bonds, no pack), [`network`]
//! (Figs. 5, 7, 8: cementation statistics), [`grid`] (the moduli solves behind Figs. 9–18),
//! [`moduli`] (Figs. 9, 12–17: scatter over every pack) and [`saturation`] (Figs. 10, 11,
//! 18: moduli vs cement saturation on the paper's states). Every figure's caption names its
//! bond model and the packs it used; packs are the DEM states shipped in `assets/states/`
//! (the embedded default pack only when none is shipped: it is a copy of state 2 sample 0).
//! Each figure is written as SVG, PNG and the CSV of its plotted points; the moduli grid's
//! every solve goes to `grid.csv`.

pub mod bond;
pub mod csv;
pub mod grid;
pub mod legend;
pub mod moduli;
pub mod network;
pub mod plot;
pub mod saturation;

use crate::assets;
use crate::error::{Error, Result};
use crate::scenario::PackSource;
use std::path::{Path, PathBuf};
use std::time::Instant;

/// Every figure id `cempack figures` knows, in output order.
pub const ALL: [&str; 15] = [
    "fig3", "fig5", "fig6", "fig7", "fig8", "fig9", "fig10", "fig11", "fig12", "fig13", "fig14",
    "fig15", "fig16", "fig17", "fig18",
];

/// The figures drawn from the moduli grid ([`grid`]).
pub const GRID_IDS: [&str; 10] = [
    "fig9", "fig10", "fig11", "fig12", "fig13", "fig14", "fig15", "fig16", "fig17", "fig18",
];

/// The paper's states of the figures drawn on named states (sections 3.4.2, 4.3).
pub fn paper_states(id: &str) -> &'static [u8] {
    match id {
        "fig10" => &[4],
        "fig11" => &[6, 2, 7, 8],
        "fig14" => &[1, 3, 5],
        "fig18" => &[4, 3],
        _ => &[],
    }
}

/// A pack and its samples, as one curve family of a figure.
#[derive(Clone, Debug)]
pub struct PackSet {
    pub label: String,
    pub source: PackSource,
    pub samples: Vec<usize>,
}

/// The embedded pack as a set.
pub fn embedded_set() -> PackSet {
    PackSet {
        label: "embedded".into(),
        source: PackSource::Embedded,
        samples: vec![0],
    }
}

/// State `s` with all its shipped samples, if any is shipped.
pub fn state_set(s: u8) -> Option<PackSet> {
    let samples = assets::available_samples(s);
    (!samples.is_empty()).then(|| PackSet {
        label: format!("state {s}"),
        source: PackSource::State(s),
        samples,
    })
}

/// The packs available now: each shipped state 1–8 with all its samples (the embedded pack
/// when no state is shipped).
pub fn pack_sets() -> Vec<PackSet> {
    let v: Vec<PackSet> = (1..=assets::N_STATES).filter_map(state_set).collect();
    if v.is_empty() {
        vec![embedded_set()]
    } else {
        v
    }
}

/// Parse `--packs`: comma-separated `embedded`, state numbers 1–8 (all their shipped
/// samples), `STATE:SAMPLE` (that one sample, e.g. `4:0`, labelled "state 4 sample 0") or
/// pack files (a path with a `/` or ending in `.cpk`, labelled by its file name); each
/// state must be shipped and each file must exist.
pub fn parse_packs(list: &str) -> Result<Vec<PackSet>> {
    list.split(',')
        .map(str::trim)
        .filter(|t| !t.is_empty())
        .map(|t| {
            if t == "embedded" {
                return Ok(embedded_set());
            }
            if t.contains('/') || t.ends_with(".cpk") {
                return file_set(t);
            }
            let (state, sample) = match t.split_once(':') {
                Some((s, k)) => (s, Some(k)),
                None => (t, None),
            };
            let s: u8 = state
                .parse()
                .ok()
                .filter(|s| (1..=assets::N_STATES).contains(s))
                .ok_or_else(|| {
                    Error::param("packs", t, "must be embedded, a state 1–8 or STATE:SAMPLE")
                })?;
            let mut set = state_set(s).ok_or_else(|| {
                Error::param(
                    "packs",
                    t,
                    "this state has no shipped sample (see cempack states)",
                )
            })?;
            if let Some(k) = sample {
                let k: usize = k
                    .parse()
                    .ok()
                    .filter(|k| set.samples.contains(k))
                    .ok_or_else(|| {
                        Error::param(
                            "packs",
                            t,
                            &format!(
                                "state {s} ships samples {:?} (see cempack states)",
                                set.samples
                            ),
                        )
                    })?;
                set.samples = vec![k];
                set.label = format!("state {s} sample {k}");
            }
            Ok(set)
        })
        .collect()
}

/// A pack file as a set of its one sample, labelled by its file name; a missing file is
/// refused here, before any figure is computed.
fn file_set(t: &str) -> Result<PackSet> {
    let path = std::path::Path::new(t);
    if !path.is_file() {
        return Err(Error::param("packs", t, "no such pack file"));
    }
    let label = path
        .file_name()
        .map_or_else(|| t.to_string(), |f| f.to_string_lossy().into_owned());
    Ok(PackSet {
        label,
        source: PackSource::File(path.to_path_buf()),
        samples: vec![0],
    })
}

/// The indices of `sets` holding the paper's states `want`, and a caption note naming the
/// missing ones. With none of them present every set is used, and the note says so.
/// At most `limit` sets are used.
pub fn designated(sets: &[PackSet], want: &[u8], limit: usize) -> (Vec<usize>, String) {
    let mut found: Vec<usize> = want
        .iter()
        .filter_map(|&s| sets.iter().position(|p| p.source == PackSource::State(s)))
        .collect();
    found.truncate(limit);
    let name = |v: &[u8]| {
        v.iter()
            .map(|s| s.to_string())
            .collect::<Vec<_>>()
            .join(", ")
    };
    let missing: Vec<u8> = want
        .iter()
        .copied()
        .filter(|&s| !sets.iter().any(|p| p.source == PackSource::State(s)))
        .collect();
    if found.is_empty() {
        let n = sets.len().min(limit);
        let all: Vec<&str> = sets[..n].iter().map(|s| s.label.as_str()).collect();
        return (
            (0..n).collect(),
            format!(
                "The paper's states {} are not shipped: drawn on {} instead.",
                name(want),
                all.join(", ")
            ),
        );
    }
    let used: Vec<u8> = found
        .iter()
        .filter_map(|&i| match sets[i].source {
            PackSource::State(s) => Some(s),
            _ => None,
        })
        .collect();
    let mut note = format!(
        "The paper draws state(s) {}; drawn here on state(s) {}",
        name(want),
        name(&used)
    );
    if !missing.is_empty() {
        note.push_str(&format!("; not shipped yet: {}", name(&missing)));
    }
    note.push('.');
    (found, note)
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
    /// The comment block every CSV written starts with (the provenance, `# key: value`
    /// lines; may be empty).
    pub comments: String,
}

/// One written figure.
#[derive(Clone, Debug)]
pub struct Written {
    pub id: String,
    pub files: Vec<PathBuf>,
    /// Wall time of this figure, s; for figures drawn from one shared solve grid, an equal
    /// share of the grid's time.
    pub seconds: f64,
    /// How many figures share the solves behind this one (1: its own).
    pub shared_by: usize,
    pub caption: String,
}

/// Compute and write the figures `ids` into `out` (created if missing).
pub fn run(out: &Path, ids: &[String], o: &Options) -> Result<Vec<Written>> {
    std::fs::create_dir_all(out).map_err(|e| Error::io(out.display(), e))?;
    let want = |id: &str| ids.iter().any(|x| x == id);
    let (n_slab, n_h, n_a) = if o.quick { (3, 5, 3) } else { (8, 21, 10) };
    let mut done = Vec::new();
    let mut emit = |fig: plot::Figure, t: Instant| -> Result<()> {
        let files = plot::render(&fig, out, &o.comments)?;
        done.push(Written {
            id: fig.id.clone(),
            files,
            seconds: t.elapsed().as_secs_f64(),
            shared_by: 1,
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
    let mods: Vec<&str> = GRID_IDS.iter().copied().filter(|id| want(id)).collect();
    if !mods.is_empty() {
        let t = Instant::now();
        let (figs, fams) = grid_figures(&mods, &o.sets, o.quick)?;
        write_grid(out, &fams, &o.sets, &o.comments)?;
        let per = figs.len().max(1) as f64;
        for fig in figs {
            let files = plot::render(&fig, out, &o.comments)?;
            done.push(Written {
                id: fig.id.clone(),
                files,
                // The grid is shared: each figure gets an equal share of its time.
                seconds: t.elapsed().as_secs_f64() / per,
                shared_by: per as usize,
                caption: fig.caption.clone(),
            });
        }
    }
    Ok(done)
}

/// Write every solve of the grid to `DIR/grid.csv` ([`csv::grid_rows`]; header `key [unit]`):
/// the numbers REPRODUCTION.md quotes that no figure plots (K/K0 at its maximum, …).
fn write_grid(out: &Path, fams: &[grid::Family], sets: &[PackSet], comments: &str) -> Result<()> {
    let path = out.join("grid.csv");
    let mut buf = comments.as_bytes().to_vec();
    crate::sweep::rows::write_csv(&csv::grid_rows(fams, sets), &mut buf)
        .map_err(|e| Error::io(path.display(), e))?;
    crate::atomic::write(&path, &buf)
}

/// Solve the grid once and draw the grid figures among `ids` (in `GRID_IDS` order); the
/// solved grid is returned too.
fn grid_figures(
    ids: &[&str],
    sets: &[PackSet],
    quick: bool,
) -> Result<(Vec<plot::Figure>, Vec<grid::Family>)> {
    let has = |id: &str| ids.contains(&id);
    let (rigid_packs, note14) = designated(sets, paper_states("fig14"), usize::MAX);
    let (slab_packs, _) = designated(sets, paper_states("fig10"), 1);
    let needs = grid::Needs {
        c0_zero: has("fig9") || has("fig13") || has("fig16"),
        rigid_packs: if has("fig14") {
            rigid_packs.clone()
        } else {
            Vec::new()
        },
        slab_packs: if has("fig10") { slab_packs } else { Vec::new() },
    };
    let fams = grid::compute(sets, quick, &needs)?;
    let all: Vec<&grid::Family> = fams.iter().collect();
    let on = |packs: &[usize]| -> Vec<&grid::Family> {
        // In the order of `packs` (the paper's order, e.g. state 4 above state 3).
        packs
            .iter()
            .flat_map(|&p| fams.iter().filter(move |f| f.pack == p))
            .collect()
    };
    let mut v = Vec::new();
    for &id in &GRID_IDS {
        if !has(id) {
            continue;
        }
        let fig = match id {
            "fig9" => moduli::fig9(&all, quick),
            "fig12" => moduli::fig12(&all, quick),
            "fig13" => moduli::fig13(&all, quick),
            "fig14" => moduli::fig14(&on(&rigid_packs), quick, &note14),
            "fig15" => moduli::fig15_16(&all, quick, false),
            "fig16" => moduli::fig15_16(&all, quick, true),
            "fig17" => moduli::fig17(&all, quick),
            "fig10" | "fig11" | "fig18" => {
                // Fig. 10 is drawn on one state.
                let limit = if id == "fig10" { 1 } else { usize::MAX };
                let (packs, note) = designated(sets, paper_states(id), limit);
                let f = on(&packs);
                match id {
                    "fig10" => saturation::fig10(&f, &note),
                    "fig11" => saturation::fig11(&f, quick, &note),
                    _ => saturation::fig18(&f, &note),
                }
            }
            _ => continue,
        };
        v.push(fig);
    }
    Ok((v, fams))
}
