//! `cempack bench`: the speed-against-error ladder of the moduli engine's fidelity levels.
//!
//! Every level is timed with a warmed [`Engine`] (pack, neighbour list and uncemented
//! reference cached; warm starts dropped before each cold row) and compared with the
//! reference: slab bonds, PCG to 1e-10, on the same pack (the embedded pack, cempack's DEM
//! state 2, or the state named by `--state`).
//!
//! Size rows: N = 500, 1000, 2000 are DEM packs of their own (protocol D at 100 kPa like
//! state 2, `assets/bench/`, made as `assets/bench/README.md` says); 8000, 16000 and 32000
//! are the 1000-, 2000- and 4000-grain packs replicated 2×2×2 (same structure: their moduli
//! must equal their base pack's). Their errors against the 4000-grain reference mix the
//! fit-bond error with the sample-to-sample and finite-size scatter. The 1-vs-5-samples
//! rows use five 1000-grain packs (seeds 1–5).

use crate::bond::BondModelKind;
use crate::error::{Error, Result};
use crate::scenario::{Engine, Fidelity, PackSource, Samples, Scenario};
use clap::Args;
use serde::Serialize;
use std::time::Instant;

mod packs;
use crate::pack::replicate;
pub use packs::{bench_pack_file, bench_pack_path};

/// Print the speed-against-error table of the moduli engine.
#[derive(Debug, Args)]
pub struct BenchArgs {
    /// Paper state to use (default: the embedded pack).
    #[arg(long)]
    pub state: Option<u8>,
    /// Largest replication factor k for the size rows (N = 4000 k³); 1 skips them.
    #[arg(long, default_value_t = 2)]
    pub replicate: usize,
    /// Skip the slab rows (the reference then uses table bonds).
    #[arg(long)]
    pub no_slab: bool,
    /// Skip the size rows other than the replicated base pack, and the 5-sample rows.
    #[arg(long)]
    pub no_sizes: bool,
    /// Print the table as JSON.
    #[arg(long)]
    pub json: bool,
}

/// One row of the ladder.
#[derive(Clone, Debug, Serialize)]
pub struct Row {
    pub level: String,
    pub n_grains: usize,
    pub time_ms: f64,
    pub iterations: usize,
    pub bulk_pa: f64,
    pub shear_pa: f64,
    /// |K − K_ref|/K_ref, |G − G_ref|/G_ref.
    pub err_bulk: f64,
    pub err_shear: f64,
}

/// Grains in the pack of a report (its network's `n_grains`; 0 if absent).
fn n_grains(r: &crate::scenario::Report) -> usize {
    r.values.network.n_grains.value() as usize
}

/// Run `cempack bench`.
pub fn run(a: BenchArgs) -> Result<()> {
    let rows = ladder(&a)?;
    if a.json {
        let t = serde_json::to_string_pretty(&rows)
            .map_err(|e| Error::Numerical(format!("cannot print JSON: {e}")))?;
        println!("{t}");
        return Ok(());
    }
    println!("| level | N | time (ms) | PCG it. | K (GPa) | G (GPa) | err K | err G |");
    println!("|---|---|---|---|---|---|---|---|");
    for r in &rows {
        println!(
            "| {} | {} | {:.1} | {} | {:.4} | {:.4} | {:.1e} | {:.1e} |",
            r.level,
            r.n_grains,
            r.time_ms,
            r.iterations,
            r.bulk_pa * 1e-9,
            r.shear_pa * 1e-9,
            r.err_bulk,
            r.err_shear
        );
    }
    Ok(())
}

/// Evaluate `s` at `level` on `e` (dropping previous solutions first if `cold`): the time
/// in ms and the report.
fn timed(
    e: &mut Engine,
    s: &Scenario,
    level: Fidelity,
    cold: bool,
) -> Result<(f64, crate::scenario::Report)> {
    if cold {
        e.forget_solutions();
    }
    let t = Instant::now();
    let r = e.evaluate(s, level, None)?;
    Ok((t.elapsed().as_secs_f64() * 1e3, r))
}

/// The ladder being measured: its base scenario, the reference moduli and the rows so far.
struct Ladder {
    engine: Engine,
    base: Scenario,
    ref_model: BondModelKind,
    kref: f64,
    gref: f64,
    /// Grains of the base pack.
    n0: usize,
    rows: Vec<Row>,
}

impl Ladder {
    fn with_model(&self, m: BondModelKind) -> Scenario {
        Scenario {
            model: m,
            ..self.base.clone()
        }
    }

    /// Fit bonds on `source`, without the uncemented reference (the size rows).
    fn fit_on(&self, source: PackSource) -> Scenario {
        Scenario {
            source,
            references: crate::scenario::References {
                uncemented: false,
                ..Default::default()
            },
            ..self.with_model(BondModelKind::Fit)
        }
    }

    fn push(
        &mut self,
        level: String,
        n: usize,
        t: f64,
        r: &crate::scenario::Report,
        k: f64,
        g: f64,
    ) {
        let err = |x: f64, r: f64| if r > 0.0 { (x - r).abs() / r } else { 0.0 };
        self.rows.push(Row {
            level,
            n_grains: n,
            time_ms: t,
            iterations: r.solver.as_ref().map_or(0, |s| s.iterations),
            bulk_pa: k,
            shear_pa: g,
            err_bulk: err(k, self.kref),
            err_shear: err(g, self.gref),
        });
    }

    /// A row of the solved K, G of `r`.
    fn push_moduli(&mut self, level: String, n: usize, t: f64, r: &crate::scenario::Report) {
        let v = &r.values;
        let (k, g) = (v.bulk_pa.unwrap_or(0.0), v.shear_pa.unwrap_or(0.0));
        self.push(level, n, t, r, k, g);
    }

    /// Voigt and Dvorkin-Nur (the instant level, fit bonds).
    fn estimates(&mut self) -> Result<()> {
        let s = self.with_model(BondModelKind::Fit);
        let (t, r) = timed(&mut self.engine, &s, Fidelity::Instant, true)?;
        let v = r.values.clone();
        let n0 = self.n0;
        let (kv, gv) = (v.bulk_voigt_pa, v.shear_voigt_pa);
        self.push(
            "Voigt (fit bonds)".into(),
            n0,
            t,
            &r,
            kv.unwrap_or(0.0),
            gv.unwrap_or(0.0),
        );
        let (kd, gd) = (v.bulk_dn_pa, v.shear_dn_pa);
        self.push(
            "Dvorkin-Nur".into(),
            n0,
            t,
            &r,
            kd.unwrap_or(0.0),
            gd.unwrap_or(0.0),
        );
        Ok(())
    }

    /// Every bond model at PCG 1e-8, then the reference model at tolerances 1e-2 to 1e-8.
    fn models_and_tolerances(&mut self, slab: bool) -> Result<()> {
        let mut models = vec![BondModelKind::Fit, BondModelKind::Table];
        if slab {
            models.push(BondModelKind::Slab);
        }
        for m in models {
            let s = self.with_model(m);
            let (t, r) = timed(
                &mut self.engine,
                &s,
                Fidelity::OneSample { tol: 1e-8 },
                true,
            )?;
            self.push_moduli(format!("{} bonds, PCG 1e-8", m.name()), self.n0, t, &r);
        }
        for tol in [1e-2, 1e-4, 1e-6, 1e-8] {
            let s = self.with_model(self.ref_model);
            let (t, r) = timed(&mut self.engine, &s, Fidelity::OneSample { tol }, true)?;
            let label = format!("{} bonds, PCG {tol:.0e}", self.ref_model.name());
            self.push_moduli(label, self.n0, t, &r);
        }
        Ok(())
    }

    /// Slider update: c0 1 → 0.9 from the previous solution, plain and Galerkin warm start,
    /// at the CLI tolerance and the TUI's one-sample tolerance.
    fn updates(&mut self) -> Result<()> {
        let s1 = self.with_model(BondModelKind::Fit);
        let moved = Scenario {
            c0: 0.9,
            ..s1.clone()
        };
        for tol in [1e-8, 1e-4] {
            for (label, hist) in [("plain", 0), ("Galerkin", crate::solver::WARM_HISTORY)] {
                self.engine.set_warm_history(hist);
                timed(&mut self.engine, &s1, Fidelity::OneSample { tol }, true)?;
                let (t, r) = timed(&mut self.engine, &moved, Fidelity::OneSample { tol }, false)?;
                let label = format!("fit, update c0 1→0.9, {label} warm start, PCG {tol:.0e}");
                self.push_moduli(label, self.n0, t, &r);
            }
        }
        self.engine.set_warm_history(crate::solver::WARM_HISTORY);
        Ok(())
    }

    /// Every sample of the base state, when it is a state.
    fn all_samples(&mut self) -> Result<()> {
        let PackSource::State(st) = self.base.source else {
            return Ok(());
        };
        let all = Scenario {
            samples: Samples::All,
            ..self.with_model(BondModelKind::Fit)
        };
        let (t, r) = timed(
            &mut self.engine,
            &all,
            Fidelity::AllSamples { tol: 1e-8 },
            true,
        )?;
        let label = format!("fit, all samples of state {st} ({})", r.n_samples);
        self.push_moduli(label, self.n0, t, &r);
        Ok(())
    }

    /// One sample vs five: five 1000-grain packs (seeds 1–5), if shipped.
    fn five_samples(&mut self) -> Result<()> {
        let five: Vec<_> = (1..=5).filter_map(|s| bench_pack_path(1000, s)).collect();
        if five.len() != 5 {
            return Ok(());
        }
        let (mut ks, mut gs, mut total, mut last) = (Vec::new(), Vec::new(), 0.0, None);
        for path in &five {
            let mut e = Engine::new();
            let s = self.fit_on(PackSource::File(path.clone()));
            timed(&mut e, &s, Fidelity::Instant, true)?;
            let (t, r) = timed(&mut e, &s, Fidelity::OneSample { tol: 1e-8 }, true)?;
            total += t;
            ks.push(r.values.bulk_pa.unwrap_or(0.0));
            gs.push(r.values.shear_pa.unwrap_or(0.0));
            last = Some((t, r));
        }
        let (t1, r1) = last.expect("five packs");
        let mean = |v: &[f64]| v.iter().sum::<f64>() / v.len() as f64;
        let sd = |v: &[f64]| {
            let m = mean(v);
            (v.iter().map(|x| (x - m) * (x - m)).sum::<f64>() / (v.len() - 1) as f64).sqrt() / m
        };
        let (k1, g1) = (*ks.last().expect("five"), *gs.last().expect("five"));
        self.push(
            "fit, PCG 1e-8, 1 sample (N = 1000, seed 5)".into(),
            1000,
            t1,
            &r1,
            k1,
            g1,
        );
        let label = format!(
            "fit, PCG 1e-8, mean of 5 samples (N = 1000; sample std K {:.1} %, G {:.1} %)",
            100.0 * sd(&ks),
            100.0 * sd(&gs)
        );
        self.push(label, 1000, total, &r1, mean(&ks), mean(&gs));
        Ok(())
    }

    /// Sizes: own DEM packs below 4000, and each replicated 2×2×2.
    fn sizes(&mut self) -> Result<()> {
        for n in [500, 1000, 2000] {
            let Some(path) = bench_pack_path(n, 1) else {
                continue;
            };
            let label = format!("fit, PCG 1e-8, DEM pack of {n}");
            self.size_row(label, PackSource::File(path.clone()), None)?;
            let dir = tempfile::tempdir().map_err(|e| Error::io("temporary directory", e))?;
            let p = dir.path().join(format!("rep{n}.cpk"));
            crate::pack::save(&replicate(&crate::pack::load(&path)?, 2), &p)?;
            let label = format!("fit, PCG 1e-8, DEM pack of {n} replicated 2×2×2");
            self.size_row(label, PackSource::File(p), None)?;
        }
        Ok(())
    }

    /// Fit bonds on `source` at PCG 1e-8 on a fresh engine; `n` grains, else the pack's.
    /// Timed as the base pack's rows are: a cold solve (no warm start) with the solver's
    /// set-up for this network (ordering, aggregates) already made, so that sizes compare
    /// like with like; the first solve, set-up included, gets a row of its own.
    fn size_row(&mut self, label: String, source: PackSource, n: Option<usize>) -> Result<()> {
        let s = self.fit_on(source);
        let mut e = Engine::new();
        let (_, inst) = timed(&mut e, &s, Fidelity::Instant, true)?;
        let n = n.unwrap_or_else(|| n_grains(&inst));
        let tol = Fidelity::OneSample { tol: 1e-8 };
        let (t_first, r_first) = timed(&mut e, &s, tol, true)?;
        let (t, r) = timed(&mut e, &s, tol, true)?;
        self.push_moduli(
            format!("{label}, first solve (set-up included)"),
            n,
            t_first,
            &r_first,
        );
        self.push_moduli(label, n, t, &r);
        Ok(())
    }

    /// The base pack replicated k×k×k, fit bonds, 1e-8 (compared with the fit 1e-8 row).
    fn replicated(&mut self, max_k: usize) -> Result<()> {
        let pack = self.base.source.load(0)?;
        let dir = tempfile::tempdir().map_err(|e| Error::io("temporary directory", e))?;
        for k in 2..=max_k {
            let path = dir.path().join(format!("rep{k}.cpk"));
            crate::pack::save(&replicate(&pack, k), &path)?;
            let label = format!("fit, PCG 1e-8, base pack replicated {k}×{k}×{k}");
            self.size_row(label, PackSource::File(path), Some(self.n0 * k * k * k))?;
        }
        Ok(())
    }
}

/// Compute the ladder's rows.
pub fn ladder(a: &BenchArgs) -> Result<Vec<Row>> {
    let base = Scenario {
        source: a.state.map_or(PackSource::Embedded, PackSource::State),
        samples: Samples::One(0),
        ..Scenario::default()
    };
    let ref_model = if a.no_slab {
        BondModelKind::Table
    } else {
        BondModelKind::Slab
    };
    let mut engine = Engine::new();
    let reference = Scenario {
        model: ref_model,
        ..base.clone()
    };
    // Warm the caches (pack, neighbours, uncemented reference, table/slab set-up).
    timed(
        &mut engine,
        &reference,
        Fidelity::OneSample { tol: 1e-4 },
        true,
    )?;
    let (_, r) = timed(
        &mut engine,
        &reference,
        Fidelity::OneSample { tol: 1e-10 },
        true,
    )?;
    let mut l = Ladder {
        engine,
        base,
        ref_model,
        kref: r.values.bulk_pa.unwrap_or(0.0),
        gref: r.values.shear_pa.unwrap_or(0.0),
        n0: n_grains(&r),
        rows: Vec::new(),
    };
    l.estimates()?;
    l.models_and_tolerances(!a.no_slab)?;
    l.updates()?;
    l.all_samples()?;
    if !a.no_sizes {
        l.five_samples()?;
        l.sizes()?;
    }
    l.replicated(a.replicate)?;
    Ok(l.rows)
}
