//! The DEM state and its velocity-Verlet step in a periodic, affinely strained cubic cell.
//!
//! Reduced units (see [`super`]): lengths in R, forces in Ẽ_g R², masses in the grain mass
//! m, time in τ = √(m/(Ẽ_g R)). Moment of inertia of a sphere I = 2/5 m R² = 0.4.
//! Velocities are fluctuations about the affine field ε̇ x (the cell strains at rate ε̇,
//! positive in expansion).

use super::contact::{ContactLaw, PairForce, PairState};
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
    /// Touching contacts per grain at the last evaluation.
    pub ncontact: Vec<u32>,
    /// Scratch: per-pair results of the last evaluation (not part of the state).
    #[serde(skip)]
    scratch: Scratch,
}

/// Per-pair scratch buffer, reused between steps; never compared nor saved.
#[derive(Clone, Debug, Default)]
struct Scratch(Vec<PairForce>);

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
    /// Elastic energy, Ẽ_g R³.
    pub elastic: f64,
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
            ncontact: vec![0; n],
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

    fn list_valid(&self) -> bool {
        let lam = self.cell / self.build_cell;
        let l = self.cell;
        let mut umax2: f64 = 0.0;
        for (p, q) in self.pos.iter().zip(&self.build_pos) {
            let mut u2 = 0.0;
            for k in 0..3 {
                let d = min_image(p[k] - q[k] * lam, l);
                u2 += d * d;
            }
            umax2 = umax2.max(u2);
        }
        2.0 * umax2.sqrt() + (self.range() + self.skin) * (1.0 - lam) < self.skin
    }

    /// Evaluate forces, torques and observables at the current state.
    pub fn compute_forces(&mut self) {
        let (pos, vel, omega) = (&self.pos, &self.vel, &self.omega);
        let (l, rate, dt, law, coh) = (
            self.cell,
            self.strain_rate,
            self.dt,
            self.law,
            self.cohesion,
        );
        let mut results = std::mem::take(&mut self.scratch.0);
        results.resize(self.pairs.len(), PairForce::default());
        self.pairs
            .par_iter_mut()
            .zip(results.par_iter_mut())
            .with_min_len(1024)
            .for_each(|(p, out)| {
                let (i, j) = (p.i as usize, p.j as usize);
                let mut r = [0.0; 3];
                for k in 0..3 {
                    r[k] = min_image(pos[j][k] - pos[i][k], l);
                }
                let r2 = r[0] * r[0] + r[1] * r[1] + r[2] * r[2];
                let range = 2.0 + coh.map_or(0.0, |c| c.rupture);
                if r2 >= range * range {
                    p.hist = Default::default();
                    p.bridge = false;
                    *out = PairForce::default();
                    return;
                }
                let mut dv = [0.0; 3];
                let mut wsum = [0.0; 3];
                for k in 0..3 {
                    dv[k] = vel[j][k] - vel[i][k] + rate * r[k];
                    wsum[k] = omega[i][k] + omega[j][k];
                }
                let st = PairState { r, r2, dv, wsum };
                let mut pf = law.force(&st, dt, &mut p.hist);
                if let Some(c) = coh {
                    super::cohesion::apply(c, &st, &mut p.bridge, &mut pf);
                }
                *out = pf;
            });
        let mut force = std::mem::take(&mut self.force);
        let mut torque = std::mem::take(&mut self.torque);
        let mut ncontact = std::mem::take(&mut self.ncontact);
        force.iter_mut().for_each(|f| *f = [0.0; 3]);
        torque.iter_mut().for_each(|f| *f = [0.0; 3]);
        ncontact.clear();
        ncontact.resize(self.pos.len(), 0);
        let mut obs = Observables::default();
        let mut virial = 0.0;
        for (p, pf) in self.pairs.iter().zip(&results) {
            if pf.virial == 0.0 && pf.f_n == 0.0 {
                continue;
            }
            let (i, j) = (p.i as usize, p.j as usize);
            for k in 0..3 {
                force[j][k] += pf.f[k];
                force[i][k] -= pf.f[k];
                torque[i][k] += pf.torque[k];
                torque[j][k] += pf.torque[k];
            }
            virial += pf.virial;
            if pf.f_n > 0.0 {
                ncontact[i] += 1;
                ncontact[j] += 1;
                obs.contacts += 1;
                obs.sum_fn += pf.f_n;
            }
            obs.elastic += pf.energy;
        }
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
        obs.pressure = (virial + kin) / (3.0 * self.volume());
        self.force = force;
        self.torque = torque;
        self.ncontact = ncontact;
        self.scratch = Scratch(results);
        self.obs = obs;
    }

    /// One velocity-Verlet step of length `dt` with the cell strained at `strain_rate`.
    pub fn step(&mut self) {
        let dt = self.dt;
        let h = 0.5 * dt;
        let ii = 1.0 / 0.4;
        for i in 0..self.n() {
            for k in 0..3 {
                self.vel[i][k] += h * self.force[i][k];
                self.omega[i][k] += h * ii * self.torque[i][k];
                self.pos[i][k] += dt * self.vel[i][k];
            }
        }
        let lam = 1.0 + self.strain_rate * dt;
        self.cell *= lam;
        for p in &mut self.pos {
            for x in p.iter_mut() {
                *x *= lam;
            }
        }
        self.wrap();
        if !self.list_valid() {
            self.rebuild();
        }
        self.compute_forces();
        for i in 0..self.n() {
            for k in 0..3 {
                self.vel[i][k] += h * self.force[i][k];
                self.omega[i][k] += h * ii * self.torque[i][k];
            }
        }
        self.steps += 1;
        self.time += dt;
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

    /// Kinetic energy (translation + rotation) of the force-carrying network: rattlers
    /// removed by the network module's rule ([`crate::network::prune::prune`]). Rattlers may
    /// roll in their cages for ever (no rolling resistance) and carry no force. Ẽ_g R³.
    pub fn kinetic_energy_network(&self) -> f64 {
        let kept = crate::network::prune::prune(self.n(), &self.touching());
        let mut e = 0.0;
        for ((v, w), &k) in self.vel.iter().zip(&self.omega).zip(&kept) {
            if k {
                e += 0.5 * (v[0] * v[0] + v[1] * v[1] + v[2] * v[2])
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
