//! The real engine behind [`Compute`]: packs ([`crate::assets`]), neighbour lists and
//! cementation ([`crate::network`]), estimates ([`crate::estimates`]) and the moduli
//! solver ([`crate::solver`]), driven level by level with caches:
//!
//! - per pack: the neighbour list and the [`NetworkBuilder`] (topology reused when only
//!   materials, bond model or c0 move; a prefix of the sorted pairs when h0, a or Δ move),
//!   the last solution (warm start of the next solve) and the uncemented reference;
//! - per bond model: the model itself (the table is built once per process).
//!
//! Numbers are converted to SI here (moduli × Ẽ_g of the scenario's grain, see
//! [`crate::units`]) and nowhere else in the app.

use super::compute::{Compute, Level, Numbers, Outcome, Val};
use super::engine_pictures as pictures;
use crate::assets;
use crate::bond::{BondModel, BondModelKind};
use crate::estimates::{self, dvorkin_nur::DnScheme};
use crate::material::Materials;
use crate::network::{Morphology, NetworkBuilder, NetworkStats, contact_network};
use crate::pack::{NeighborList, Pack};
use crate::scenario::{PackSource, Samples, Scenario};
use crate::solver::{self, Solution, SolveOptions};
use crate::{Error, Result};
use std::collections::HashMap;
use std::sync::Arc;
use std::sync::atomic::{AtomicBool, Ordering};

/// Neighbour search cap, in R: the h0 slider reaches 0.2 d = 0.4 R, coating 2Δ ≤ 0.11 R.
const NEIGHBOUR_CAP: f64 = 0.4;
/// Relative residual of the one-sample level (loose: K, G to about 1e-4 relative).
pub const LOOSE_TOL: f64 = 1e-4;
/// Packs kept in memory (5 samples of one state plus the embedded pack).
const MAX_PACKS: usize = 6;

/// One loaded pack with everything cached on it.
struct Loaded {
    source: PackSource,
    sample: usize,
    pack: Pack,
    neighbors: NeighborList,
    builder: NetworkBuilder,
    /// Last cemented solution (warm start).
    warm: Option<Solution>,
    /// Uncemented K0, G0 in Ẽ_g, keyed by the grain material's bits.
    uncemented: Option<(u64, f64, f64)>,
}

/// The engine adapter owned by the worker thread.
#[derive(Default)]
pub struct EngineCompute {
    packs: Vec<Loaded>,
    models: HashMap<BondModelKind, Arc<dyn BondModel>>,
    slab: Option<crate::bond::slab::SlabSolver>,
}

/// Per-sample values in SI (Pa, m/s) or dimensionless, before averaging.
#[derive(Clone, Copy, Default)]
struct One {
    z: f64,
    z_star: f64,
    x1: f64,
    s: f64,
    kn: f64,
    kt: f64,
    kv: f64,
    gv: f64,
    kr: f64,
    kdn: Option<f64>,
    gdn: Option<f64>,
    solved: Option<Solved>,
}

#[derive(Clone, Copy, Default)]
struct Solved {
    k: f64,
    g: f64,
    k0: f64,
    g0: f64,
    nu: f64,
    vp: f64,
    vs: f64,
}

impl EngineCompute {
    pub fn new() -> EngineCompute {
        EngineCompute::default()
    }

    /// Sample indices a level uses.
    fn samples(s: &Scenario, level: Level) -> Vec<usize> {
        let all = match (&s.source, s.samples) {
            (_, Samples::One(i)) => vec![i],
            (PackSource::State(n), Samples::All) => assets::available_samples(*n),
            (_, Samples::All) => vec![0],
        };
        match level {
            Level::Full => all,
            _ => all.into_iter().take(1).collect(),
        }
    }

    fn loaded(&mut self, source: &PackSource, sample: usize) -> Result<usize> {
        if let Some(i) = self
            .packs
            .iter()
            .position(|l| l.source == *source && l.sample == sample)
        {
            return Ok(i);
        }
        let pack = assets::source_pack(source, sample)?;
        let neighbors = NeighborList::build(&pack, NEIGHBOUR_CAP)?;
        let builder = NetworkBuilder::new(&pack, &neighbors)?;
        if self.packs.len() >= MAX_PACKS {
            self.packs.remove(0);
        }
        self.packs.push(Loaded {
            source: source.clone(),
            sample,
            pack,
            neighbors,
            builder,
            warm: None,
            uncemented: None,
        });
        Ok(self.packs.len() - 1)
    }

    fn model(&mut self, kind: BondModelKind) -> Arc<dyn BondModel> {
        self.models
            .entry(kind)
            .or_insert_with(|| kind.build())
            .clone()
    }

    /// Evaluate one sample at `level`; also the pictures when `pics` is given.
    fn one(
        &mut self,
        s: &Scenario,
        sample: usize,
        level: Level,
        cancel: &AtomicBool,
        pics: Option<&mut Outcome>,
    ) -> Result<(One, Option<String>)> {
        let model = self.model(s.model);
        let idx = self.loaded(&s.source, sample)?;
        let l = &mut self.packs[idx];
        let (net, st) = l
            .builder
            .build(s.morphology, &s.materials, model.as_ref(), s.c0)?;
        let e = s.materials.grain.e_tilde_pa();
        let phi = l.pack.solid_fraction();
        let v = estimates::voigt_network(&net, phi);
        let mut one = One {
            z: st.z,
            z_star: st.z_star,
            x1: st.x1,
            s: st.saturation,
            kn: st.kn_mean_egr,
            kt: st.kt_mean_egr,
            kv: v.bulk * e,
            gv: v.shear * e,
            kr: estimates::reuss_network(&net) * e,
            ..One::default()
        };
        if let Some((k, g)) = dn(&s.materials, s.morphology, phi, &st) {
            (one.kdn, one.gdn) = (Some(k), Some(g));
        }
        if let Some(o) = pics {
            o.pack = Some(describe(&l.pack, &st));
            o.pictures.z_of_h = Some(pictures::z_of_h(&l.neighbors));
            o.pictures.kn_hist = Some(pictures::kn_histogram(&st));
            o.pictures.slice = Some(pictures::slice(&l.pack, &net));
        }
        if level == Level::Instant {
            return Ok((one, Some(format!("network built in {:.1} ms", st.time_ms))));
        }
        let tol = if level == Level::OneSample {
            LOOSE_TOL.max(s.tol)
        } else {
            s.tol
        };
        let opts = SolveOptions {
            tol,
            ..SolveOptions::default()
        };
        let sol = solver::solve(&net, &opts, l.warm.as_ref(), Some(cancel))?;
        if cancel.load(Ordering::Relaxed) {
            return Err(Error::Cancelled);
        }
        let grain_key = s.materials.grain.young_pa.to_bits() ^ s.materials.grain.poisson.to_bits();
        let (k0, g0) = match l.uncemented {
            Some((key, k0, g0)) if key == grain_key => (k0, g0),
            _ => {
                let cn = contact_network(&l.pack, &s.materials);
                let u = solver::solve(&cn, &opts, None, Some(cancel))?;
                l.uncemented = Some((grain_key, u.iso.bulk, u.iso.shear));
                (u.iso.bulk, u.iso.shear)
            }
        };
        let (k, g) = (sol.iso.bulk * e, sol.iso.shear * e);
        let rho = estimates::dry_density(
            1.0 - phi,
            st.saturation,
            s.materials.grain.density_kg_m3,
            s.materials.cement.density_kg_m3,
        );
        let (vp, vs) = estimates::velocities_m_s(k, g, rho);
        one.solved = Some(Solved {
            k,
            g,
            k0: k0 * e,
            g0: g0 * e,
            nu: sol.iso.poisson,
            vp,
            vs,
        });
        let r = &sol.report;
        let note = format!(
            "{} · {} it · residual {:.1e} · {:.0} ms{}",
            r.method,
            r.iterations,
            r.rel_residual,
            r.time_ms,
            r.note
                .as_deref()
                .map(|n| format!(" · {n}"))
                .unwrap_or_default()
        );
        l.warm = Some(sol);
        Ok((one, Some(note)))
    }

    /// Normal traction p(ρ) under a bond of the scenario's radius between two grains
    /// touching at one point (γ = 0: a bridging bond at a contact, or a coating bond with
    /// a_0 of eq. 15), from the slab model of section 4: points (ρ = r/a, p), p in the
    /// normalisation of the slab equation (unit relative approach).
    pub fn pressure_profile(&mut self, s: &Scenario) -> Vec<(f64, f64)> {
        pictures::pressure(&mut self.slab, s)
    }
}

/// Dvorkin-Nur K, G (Pa) with the network's z and saturation: scheme 1 for bridging,
/// scheme 2 for coating (PHYSICS-NOTES §5); `None` where the scheme is undefined (z = 0).
fn dn(m: &Materials, morph: Morphology, phi: f64, st: &NetworkStats) -> Option<(f64, f64)> {
    let scheme = match morph {
        Morphology::Bridging { .. } => DnScheme::Contact,
        Morphology::Coating { .. } => DnScheme::Coating,
    };
    let s = st.saturation.clamp(0.0, 1.0);
    estimates::dvorkin_nur::dvorkin_nur(m, scheme, 1.0 - phi, st.z, s)
        .ok()
        .map(|r| (r.bulk_pa, r.shear_pa))
}

fn describe(p: &Pack, st: &NetworkStats) -> String {
    format!(
        "{} N={} Φ {:.3} P {} kPa x0 {:.1}%",
        p.meta.protocol,
        p.n(),
        p.solid_fraction(),
        super::panels::sig(p.meta.pressure_pa / 1e3),
        100.0 * st.x0
    )
}

/// Mean and (n − 1) standard deviation; no spread for one sample.
fn mean(xs: &[f64]) -> Val {
    let n = xs.len() as f64;
    let m = xs.iter().sum::<f64>() / n;
    let std = (xs.len() > 1)
        .then(|| (xs.iter().map(|x| (x - m) * (x - m)).sum::<f64>() / (n - 1.0)).sqrt());
    Val { v: m, std }
}

fn aggregate(all: &[One]) -> Numbers {
    let v = |f: fn(&One) -> f64| Some(mean(&all.iter().map(f).collect::<Vec<_>>()));
    let opt = |f: fn(&One) -> Option<f64>| {
        let xs: Option<Vec<f64>> = all.iter().map(f).collect();
        xs.map(|x| mean(&x))
    };
    let sv = |f: fn(&Solved) -> f64| {
        let xs: Option<Vec<f64>> = all.iter().map(|o| o.solved.as_ref().map(f)).collect();
        xs.map(|x| mean(&x))
    };
    Numbers {
        z: v(|o| o.z),
        z_star: v(|o| o.z_star),
        x1: v(|o| o.x1),
        saturation: v(|o| o.s),
        kn_mean: v(|o| o.kn),
        kt_mean: v(|o| o.kt),
        bulk_voigt_pa: v(|o| o.kv),
        shear_voigt_pa: v(|o| o.gv),
        bulk_reuss_pa: v(|o| o.kr),
        bulk_dn_pa: opt(|o| o.kdn),
        shear_dn_pa: opt(|o| o.gdn),
        bulk_pa: sv(|x| x.k),
        shear_pa: sv(|x| x.g),
        bulk0_pa: sv(|x| x.k0),
        shear0_pa: sv(|x| x.g0),
        poisson: sv(|x| x.nu),
        vp_m_s: sv(|x| x.vp),
        vs_m_s: sv(|x| x.vs),
    }
}

impl Compute for EngineCompute {
    fn evaluate(&mut self, s: &Scenario, level: Level, cancel: &AtomicBool) -> Result<Outcome> {
        s.validate()?;
        let samples = Self::samples(s, level);
        if samples.is_empty() {
            return Err(Error::NotYet(format!(
                "no shipped samples for {:?} (assets/)",
                s.source
            )));
        }
        let mut out = Outcome::default();
        let mut all = Vec::with_capacity(samples.len());
        let mut notes = Vec::new();
        for (k, &i) in samples.iter().enumerate() {
            if cancel.load(Ordering::Relaxed) {
                return Err(Error::Cancelled);
            }
            let pics = (k == 0).then_some(&mut out);
            let (one, note) = self.one(s, i, level, cancel, pics)?;
            all.push(one);
            notes.extend(note);
        }
        out.numbers = aggregate(&all);
        out.samples = all.len();
        out.note = match notes.len() {
            0 => String::new(),
            1 => notes.remove(0),
            n => format!("{} (first of {n} samples)", notes.remove(0)),
        };
        if level == Level::Instant {
            out.pictures.pressure = Some(self.pressure_profile(s));
        }
        Ok(out)
    }

    fn reset(&mut self) {
        *self = EngineCompute::default();
    }
}

/// The paper's states (1–8) with at least one shipped sample.
pub fn shipped_states() -> Vec<u8> {
    (1..=8)
        .filter(|&n| !assets::available_samples(n).is_empty())
        .collect()
}
