//! The DEM state and its velocity-Verlet step in a periodic, affinely strained cubic cell.
//!
//! Reduced units (see [`super`]): lengths in R, forces in Ẽ_g R², masses in the grain mass
//! m, time in τ = √(m/(Ẽ_g R)). Moment of inertia of a sphere I = 2/5 m R² = 0.4.
//! Velocities are fluctuations about the affine field ε̇ x (the cell strains at rate ε̇,
//! positive in expansion).

use super::contact::ContactLaw;
use super::forces::{Buffers, Chunks, Ctx, evaluate};
use super::neighbor::{Pair, min_image, rebuild};
use rayon::prelude::*;
use serde::{Deserialize, Serialize};

/// Capillary cohesion (protocol L): a meniscus forms when two grains touch and pulls them
/// together with force `f0` (Ẽ_g R²) while in contact, decreasing linearly with the gap to zero
/// at the rupture distance `rupture` (in R), where it breaks. A simplification of the
/// meniscus laws of Than et al. (2016), documented in [`super::protocol`].
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
pub struct Cohesion {
    pub f0: f64,
    pub rupture: f64,
}

/// The complete dynamical state (everything a checkpoint needs).
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct Sim {
    /// Cell side L, in R.
    pub cell: f64,
    /// Positions in [0, L), in R.
    pub pos: Vec<[f64; 3]>,
    /// Velocities (fluctuations), R/τ.
    pub vel: Vec<[f64; 3]>,
    /// Angular velocities, 1/τ.
    pub omega: Vec<[f64; 3]>,
    /// Forces of the last evaluation, Ẽ_g R².
    pub force: Vec<[f64; 3]>,
    /// Torques of the last evaluation, Ẽ_g R³.
    pub torque: Vec<[f64; 3]>,
    /// Contact law in force.
    pub law: ContactLaw,
    /// Optional capillary cohesion.
    pub cohesion: Option<Cohesion>,
    /// Time step, τ.
    pub dt: f64,
    /// Verlet skin, R.
    pub skin: f64,
    /// Cell strain rate ε̇ = L̇/L, 1/τ.
    pub strain_rate: f64,
    /// Verlet list with contact histories.
    pub pairs: Vec<Pair>,
    /// Positions and cell side at the last list build.
    pub build_pos: Vec<[f64; 3]>,
    pub build_cell: f64,
    /// Steps done, and simulated time (τ).
    pub steps: u64,
    pub time: f64,
    /// Measures of the last force evaluation.
    pub obs: Observables,
    /// Optional external force per grain (tests: loaded pairs), Ẽ_g R².
    pub external: Option<Vec<[f64; 3]>>,
    /// Number of neighbour-list rebuilds.
    pub rebuilds: u64,
    /// Scratch: the pair list by grain range and the pairs' virials and normal forces
    /// (not part of the state).
    #[serde(skip)]
    scratch: Scratch,
}

/// The force loop's work space, reused between steps; never compared nor saved.
#[derive(Clone, Debug, Default)]
struct Scratch {
    chunks: Chunks,
    buf: Buffers,
}

impl PartialEq for Scratch {
    fn eq(&self, _: &Self) -> bool {
        true
    }
}

/// Quantities measured at each force evaluation.
#[derive(Clone, Copy, Debug, Default, PartialEq, Serialize, Deserialize)]
pub struct Observables {
    /// Pressure (virial + kinetic), Ẽ_g.
    pub pressure: f64,
    /// Number of touching pairs (h > 0).
    pub contacts: usize,
    /// Sum of elastic normal forces over touching pairs, Ẽ_g R².
    pub sum_fn: f64,
}

impl Sim {
    /// A new state from positions, with zero velocities; the list is built immediately.
    pub fn new(cell: f64, pos: Vec<[f64; 3]>, law: ContactLaw, dt: f64, skin: f64) -> Self {
        let n = pos.len();
        let mut s = Sim {
            cell,
            pos,
            vel: vec![[0.0; 3]; n],
            omega: vec![[0.0; 3]; n],
            force: vec![[0.0; 3]; n],
            torque: vec![[0.0; 3]; n],
            law,
            cohesion: None,
            dt,
            skin,
            strain_rate: 0.0,
            pairs: Vec::new(),
            build_pos: Vec::new(),
            build_cell: cell,
            steps: 0,
            time: 0.0,
            obs: Observables::default(),
            external: None,
            rebuilds: 0,
            scratch: Scratch::default(),
        };
        s.wrap();
        s.rebuild();
        s.compute_forces();
        s
    }

    /// Number of grains.
    pub fn n(&self) -> usize {
        self.pos.len()
    }

    /// Cell volume, R³.
    pub fn volume(&self) -> f64 {
        self.cell.powi(3)
    }

    /// Solid fraction Φ.
    pub fn solid_fraction(&self) -> f64 {
        self.n() as f64 * 4.0 / 3.0 * std::f64::consts::PI / self.volume()
    }

    /// Interaction range (centre distance), R.
    pub fn range(&self) -> f64 {
        2.0 + self.cohesion.map_or(0.0, |c| c.rupture)
    }

    fn wrap(&mut self) {
        let l = self.cell;
        for p in &mut self.pos {
            for x in p.iter_mut() {
                if *x >= l || *x < 0.0 {
                    *x -= l * (*x / l).floor();
                }
                if *x >= l {
                    *x = 0.0;
                }
            }
        }
    }

    /// Rebuild the Verlet list now.
    pub fn rebuild(&mut self) {
        let cutoff = self.range() + self.skin;
        rebuild(&mut self.pairs, &self.pos, self.cell, cutoff);
        self.build_pos = self.pos.clone();
        self.build_cell = self.cell;
        self.rebuilds += 1;
    }

    /// Evaluate forces, torques and observables at the current state.
    ///
    /// The pair loop runs on the rayon pool's threads, its pairs cut by grain range
    /// ([`super::forces`]); every grain receives its pairs' forces in list order, so the
    /// result is bitwise the same for any thread count.
    pub fn compute_forces(&mut self) {
        let n = self.pos.len();
        let mut force = std::mem::take(&mut self.force);
        let mut torque = std::mem::take(&mut self.torque);
        let mut sc = std::mem::take(&mut self.scratch);
        // Cleared by the pair loop, each range by its own task.
        force.resize(n, [0.0; 3]);
        torque.resize(n, [0.0; 3]);
        let k = self.threads();
        let key = (self.pairs.len(), self.rebuilds, k);
        if sc.chunks.key != key {
            sc.chunks = Chunks::new(&self.pairs, n, k, key);
        }
        let ctx = Ctx {
            pos: &self.pos,
            vel: &self.vel,
            omega: &self.omega,
            cell: self.cell,
            rate: self.strain_rate,
            dt: self.dt,
            law: self.law,
            cohesion: self.cohesion,
            range2: self.range() * self.range(),
            lanes: Some(super::lanes::Width::detect()),
        };
        let a = evaluate(
            &mut self.pairs,
            &ctx,
            &sc.chunks,
            &mut force,
            &mut torque,
            &mut sc.buf,
        );
        if let Some(ext) = &self.external {
            for (f, e) in force.iter_mut().zip(ext) {
                for k in 0..3 {
                    f[k] += e[k];
                }
            }
        }
        let kin: f64 = self
            .vel
            .iter()
            .map(|v| v[0] * v[0] + v[1] * v[1] + v[2] * v[2])
            .sum();
        self.obs = Observables {
            pressure: (a.virial + kin) / (3.0 * self.volume()),
            contacts: a.contacts,
            sum_fn: a.sum_fn,
        };
        self.force = force;
        self.torque = torque;
        self.scratch = sc;
    }

    /// The number of parts the grains and pairs are cut into: the pool's threads, or one
    /// below a few thousand pairs, where a thread's share does not pay for the hand-over.
    fn threads(&self) -> usize {
        if self.pairs.len() >= 4096 {
            rayon::current_num_threads()
        } else {
            1
        }
    }

    /// One velocity-Verlet step of length `dt` with the cell strained at `strain_rate`.
    ///
    /// One pass over the grains does the first half kick, the drift, the affine strain, the
    /// periodic wrap and the largest non-affine displacement |u| since the last list build;
    /// the list is rebuilt unless 2 max|u| + (range + skin)(1 − λ) < skin ([`super::neighbor`]).
    pub fn step(&mut self) {
        if self.threads() > 1 && rayon::current_thread_index().is_none() {
            // On a thread of the pool: one hand-over a step instead of one a parallel pass
            // (a pass from outside the pool queues its work and sleeps until it is done).
            return rayon::scope(|_| self.step_here());
        }
        self.step_here()
    }

    /// [`Sim::step`] on the calling thread.
    fn step_here(&mut self) {
        let dt = self.dt;
        let h = 0.5 * dt;
        let hi = h / 0.4;
        let lam = 1.0 + self.strain_rate * dt;
        self.cell *= lam;
        let l = self.cell;
        let lb = l / self.build_cell;
        // Each grain on its own: on one thread, or in k equal parts on the pool's threads (k
        // as in the pair loop); the largest displacement is the same whatever the parts.
        let drift = |p: &mut [f64; 3],
                     v: &mut [f64; 3],
                     w: &mut [f64; 3],
                     f: &[f64; 3],
                     t: &[f64; 3],
                     q: &[f64; 3]| {
            let mut u2 = 0.0;
            for k in 0..3 {
                v[k] += h * f[k];
                w[k] += hi * t[k];
                let mut x = (p[k] + dt * v[k]) * lam;
                if !(0.0..l).contains(&x) {
                    x -= l * (x / l).floor();
                    if x >= l {
                        x = 0.0;
                    }
                }
                p[k] = x;
                let d = min_image(x - q[k] * lb, l);
                u2 += d * d;
            }
            u2
        };
        let k = self.threads();
        let part = self.pos.len().div_ceil(k).max(1);
        let umax2 = if k == 1 {
            (self.pos.iter_mut())
                .zip(self.vel.iter_mut())
                .zip(self.omega.iter_mut())
                .zip(self.force.iter().zip(&self.torque))
                .zip(&self.build_pos)
                .map(|((((p, v), w), (f, t)), q)| drift(p, v, w, f, t, q))
                .fold(0.0, f64::max)
        } else {
            (self.pos.par_iter_mut())
                .zip(self.vel.par_iter_mut())
                .zip(self.omega.par_iter_mut())
                .zip(self.force.par_iter().zip(&self.torque))
                .zip(&self.build_pos)
                .with_min_len(part)
                .map(|((((p, v), w), (f, t)), q)| drift(p, v, w, f, t, q))
                .reduce(|| 0.0, f64::max)
        };
        if 2.0 * umax2.sqrt() + (self.range() + self.skin) * (1.0 - lb) >= self.skin {
            self.rebuild();
        }
        self.compute_forces();
        let kick = |v: &mut [f64; 3], w: &mut [f64; 3], f: &[f64; 3], t: &[f64; 3]| {
            for k in 0..3 {
                v[k] += h * f[k];
                w[k] += hi * t[k];
            }
        };
        let k = self.threads();
        let part = self.vel.len().div_ceil(k).max(1);
        if k == 1 {
            (self.vel.iter_mut())
                .zip(self.omega.iter_mut())
                .zip(self.force.iter().zip(&self.torque))
                .for_each(|((v, w), (f, t))| kick(v, w, f, t));
        } else {
            (self.vel.par_iter_mut())
                .zip(self.omega.par_iter_mut())
                .zip(self.force.par_iter().zip(&self.torque))
                .with_min_len(part)
                .for_each(|((v, w), (f, t))| kick(v, w, f, t));
        }
        self.steps += 1;
        self.time += dt;
    }

    /// Elastic energy stored in the contacts (normal + tangential,
    /// [`super::contact::contact_energy`]), Ẽ_g R³. Computed on demand (not in the step loop).
    pub fn elastic_energy(&self) -> f64 {
        self.pairs
            .iter()
            .map(|p| {
                let d2 = super::neighbor::dist2(
                    self.pos[p.i as usize],
                    self.pos[p.j as usize],
                    self.cell,
                );
                super::contact::contact_energy(2.0 - d2.sqrt(), &p.hist)
            })
            .sum()
    }

    /// Translational + rotational kinetic energy, m R²/τ² = Ẽ_g R³.
    pub fn kinetic_energy(&self) -> f64 {
        let t: f64 = self
            .vel
            .iter()
            .map(|v| v[0] * v[0] + v[1] * v[1] + v[2] * v[2])
            .sum();
        let r: f64 = self
            .omega
            .iter()
            .map(|w| w[0] * w[0] + w[1] * w[1] + w[2] * w[2])
            .sum();
        0.5 * t + 0.5 * 0.4 * r
    }

    /// Touching pairs (i, j) at the current positions.
    pub fn touching(&self) -> Vec<(u32, u32)> {
        self.pairs
            .iter()
            .filter(|p| {
                super::neighbor::dist2(self.pos[p.i as usize], self.pos[p.j as usize], self.cell)
                    < 4.0
            })
            .map(|p| (p.i, p.j))
            .collect()
    }

    /// Kinetic energy (translation about the mean velocity + rotation) of the force-carrying
    /// network: rattlers
    /// removed by the network module's rule ([`crate::network::prune::prune`]). Rattlers may
    /// roll in their cages for ever (no rolling resistance) and carry no force. Ẽ_g R³.
    pub fn kinetic_energy_network(&self) -> f64 {
        let kept = crate::network::prune::prune(self.n(), &self.touching());
        // Translations relative to the network's mean velocity: a uniform drift of a
        // periodic pack is no motion of the packing, and no contact damps it.
        let (mut mean, mut nk) = ([0.0; 3], 0usize);
        for (v, _) in self.vel.iter().zip(&kept).filter(|(_, k)| **k) {
            for k in 0..3 {
                mean[k] += v[k];
            }
            nk += 1;
        }
        for m in &mut mean {
            *m /= nk.max(1) as f64;
        }
        let mut e = 0.0;
        for ((v, w), &k) in self.vel.iter().zip(&self.omega).zip(&kept) {
            if k {
                let d = [v[0] - mean[0], v[1] - mean[1], v[2] - mean[2]];
                e += 0.5 * (d[0] * d[0] + d[1] * d[1] + d[2] * d[2])
                    + 0.2 * (w[0] * w[0] + w[1] * w[1] + w[2] * w[2]);
            }
        }
        e
    }

    /// Mean elastic normal force over touching pairs, Ẽ_g R² (0 if none).
    pub fn mean_contact_force(&self) -> f64 {
        if self.obs.contacts == 0 {
            0.0
        } else {
            self.obs.sum_fn / self.obs.contacts as f64
        }
    }

    /// Mean |net force| per grain (torques counted as |T|/R), Ẽ_g R².
    pub fn mean_net_force(&self) -> f64 {
        let s: f64 = self
            .force
            .iter()
            .zip(&self.torque)
            .map(|(f, t)| {
                let a = (f[0] * f[0] + f[1] * f[1] + f[2] * f[2]).sqrt();
                let b = (t[0] * t[0] + t[1] * t[1] + t[2] * t[2]).sqrt();
                a.max(b)
            })
            .sum();
        s / self.n().max(1) as f64
    }
}
