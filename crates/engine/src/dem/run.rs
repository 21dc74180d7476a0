//! A resumable assembly: the initial gas, the stage machine, and the packs it saves.

use super::DemParams;
use super::contact::{ContactLaw, contact_radius, hertz_force};
use super::control::{Controller, Measures};
use super::protocol::{Protocol, Stage, stages};
use super::sim::Sim;
use crate::pack::{Contact, Pack, PackMeta};
use rand::{RngExt, SeedableRng};
use rand_chacha::ChaCha8Rng;

/// Status passed to observers.
#[derive(Clone, Debug)]
pub struct Status {
    /// Stage index and count.
    pub stage: usize,
    pub stages: usize,
    /// Stage label.
    pub label: String,
    /// Steps in this stage, total steps.
    pub stage_steps: u64,
    pub steps: u64,
    /// Criterion values now (pressure ratio relative to the stage target).
    pub measures: Measures,
    /// Rough overall progress in [0, 1] (for the ETA).
    pub progress: f64,
}

/// Outcome of one saved level.
#[derive(Clone, Debug, PartialEq, serde::Serialize, serde::Deserialize)]
pub struct Level {
    /// The pack at equilibrium.
    pub pack: Pack,
    /// Criterion values reached.
    pub measures: Measures,
    /// Whether the criterion was met (false: stopped at the stage's step limit).
    pub converged: bool,
    /// Steps spent in the stage.
    pub steps: u64,
}

/// A resumable assembly run.
#[derive(Clone, Debug, PartialEq, serde::Serialize, serde::Deserialize)]
pub struct Run {
    pub params: DemParams,
    pub protocol: Protocol,
    /// Pressures of the path, Pa.
    pub path_pa: Vec<f64>,
    pub seed: u64,
    pub stages: Vec<Stage>,
    /// Current stage, steps done in it, whether its start actions were done.
    pub stage: usize,
    pub stage_steps: u64,
    pub started: bool,
    pub sim: Sim,
    /// Levels saved so far.
    pub levels: Vec<Level>,
}

/// Random sequential insertion of `n` non-overlapping spheres at solid fraction `phi`, with
/// Gaussian velocities of rms `v0` per component (R/τ), zero mean.
pub fn granular_gas(n: usize, phi: f64, v0: f64, seed: u64, law: ContactLaw) -> crate::Result<Sim> {
    let mut rng = ChaCha8Rng::seed_from_u64(seed);
    let l = (n as f64 * 4.0 / 3.0 * std::f64::consts::PI / phi).cbrt();
    let mut pos: Vec<[f64; 3]> = Vec::with_capacity(n);
    let nb = ((l / 2.0).floor() as usize).max(1);
    let bs = l / nb as f64;
    let mut grid: Vec<Vec<u32>> = vec![Vec::new(); nb * nb * nb];
    let bin = |x: f64| ((x / bs) as usize).min(nb - 1);
    let mut tries = 0u64;
    while pos.len() < n {
        tries += 1;
        if tries > 1000 * n as u64 + 100_000 {
            return Err(crate::Error::param(
                "phi0",
                phi,
                "random insertion failed; too dense",
            ));
        }
        let p = [
            rng.random::<f64>() * l,
            rng.random::<f64>() * l,
            rng.random::<f64>() * l,
        ];
        let c = [bin(p[0]), bin(p[1]), bin(p[2])];
        let mut ok = true;
        'outer: for dx in 0..3 {
            for dy in 0..3 {
                for dz in 0..3 {
                    let b = (((c[0] + nb + dx - 1) % nb) * nb + (c[1] + nb + dy - 1) % nb) * nb
                        + (c[2] + nb + dz - 1) % nb;
                    for &j in &grid[b] {
                        if super::neighbor::dist2(p, pos[j as usize], l) < 4.0 {
                            ok = false;
                            break 'outer;
                        }
                    }
                }
            }
        }
        if nb < 3 {
            ok = pos.iter().all(|&q| super::neighbor::dist2(p, q, l) >= 4.0);
        }
        if ok {
            grid[(c[0] * nb + c[1]) * nb + c[2]].push(pos.len() as u32);
            pos.push(p);
        }
    }
    let pos: Vec<[f64; 3]> = super::neighbor::spatial_order(&pos, l)
        .into_iter()
        .map(|i| pos[i])
        .collect();
    let mut sim = Sim::new(l, pos, law, 1.0, 0.2);
    let mut mean = [0.0; 3];
    for v in sim.vel.iter_mut() {
        for x in v.iter_mut() {
            // Box-Muller.
            let (u1, u2): (f64, f64) = (rng.random::<f64>().max(1e-300), rng.random());
            *x = v0 * (-2.0 * u1.ln()).sqrt() * (std::f64::consts::TAU * u2).cos();
        }
        for k in 0..3 {
            mean[k] += v[k] / n as f64;
        }
    }
    for v in sim.vel.iter_mut() {
        for k in 0..3 {
            v[k] -= mean[k];
        }
    }
    Ok(sim)
}

impl Run {
    /// A new run of `protocol` for `n` grains along `path_pa` (Pa, first = assembly pressure).
    pub fn new(
        params: DemParams,
        protocol: Protocol,
        n: usize,
        path_pa: &[f64],
        seed: u64,
    ) -> crate::Result<Run> {
        if path_pa.is_empty() || path_pa.iter().any(|p| !(p.is_finite() && *p > 0.0)) {
            return Err(crate::Error::param(
                "pressure",
                format!("{path_pa:?}"),
                "pressures must be positive",
            ));
        }
        if n < 2 {
            return Err(crate::Error::param("n", n, "need at least 2 grains"));
        }
        let scales = params.scales();
        let path: Vec<f64> = path_pa.iter().map(|&p| scales.stress_internal(p)).collect();
        let law = ContactLaw {
            friction: 0.0,
            kt_over_kn: params.grain.rigid_kt_over_kn(),
            damping: params.damping,
            tangential_damping: params.tangential_damping,
        };
        let sim = granular_gas(n, params.phi0, params.gas_speed, seed, law)?;
        Ok(Run {
            stages: stages(protocol, &path, &params, seed),
            params,
            protocol,
            path_pa: path_pa.to_vec(),
            seed,
            stage: 0,
            stage_steps: 0,
            started: false,
            sim,
            levels: Vec::new(),
        })
    }

    /// Whether every stage is done.
    pub fn done(&self) -> bool {
        self.stage >= self.stages.len()
    }

    /// Time step for pressure `p` (Ẽ_g): `dt_factor` √(m*/K), K the stiffness at twice the
    /// typical contact radius of eq. (18) with zΦ = 2.7.
    pub fn dt_for(&self, p: f64) -> f64 {
        let b = 2.0 * p.cbrt() * (3.0 * std::f64::consts::PI / 2.7).cbrt();
        self.params.dt_factor * (0.5 / b).sqrt()
    }

    fn start_stage(&mut self) {
        let st = self.stages[self.stage].clone();
        match st {
            Stage::Equilibrate {
                pressure, friction, ..
            } => {
                let pnow = self.sim.obs.pressure.max(pressure);
                self.sim.dt = self.dt_for(pnow);
                self.sim.law.friction = friction;
                self.sim.law.damping = self.params.damping;
                self.sim.law.tangential_damping = self.params.tangential_damping;
                self.sim.cohesion = st.cohesion();
                self.sim.rebuild();
            }
            Stage::Dilate { factor } => {
                self.sim.cell *= factor;
                for p in &mut self.sim.pos {
                    for x in p.iter_mut() {
                        *x *= factor;
                    }
                }
                self.sim.rebuild();
                self.sim.compute_forces();
            }
            Stage::Mix { v0, seed, .. } => {
                let mut rng = ChaCha8Rng::seed_from_u64(seed);
                self.sim.law.friction = 0.0;
                self.sim.law.damping = 0.0;
                self.sim.law.tangential_damping = 0.0;
                self.sim.cohesion = None;
                self.sim.strain_rate = 0.0;
                for v in self.sim.vel.iter_mut() {
                    for x in v.iter_mut() {
                        *x = v0 * (2.0 * rng.random::<f64>() - 1.0) * 3f64.sqrt();
                    }
                }
                // Zero total momentum (nothing would ever damp a uniform drift).
                let n = self.sim.n() as f64;
                let mut mean = [0.0; 3];
                for v in &self.sim.vel {
                    for k in 0..3 {
                        mean[k] += v[k] / n;
                    }
                }
                for v in self.sim.vel.iter_mut() {
                    for k in 0..3 {
                        v[k] -= mean[k];
                    }
                }
                self.sim.rebuild();
            }
        }
        self.started = true;
        self.stage_steps = 0;
    }

    /// Advance by at most `budget` steps; `observe` is called every `every` steps.
    pub fn advance(&mut self, budget: u64, every: u64, observe: &mut dyn FnMut(&Status)) {
        let mut left = budget;
        while left > 0 && !self.done() {
            if !self.started {
                self.start_stage();
            }
            let st = self.stages[self.stage].clone();
            match st {
                Stage::Dilate { .. } => self.finish_stage(None),
                Stage::Mix { duration, .. } => {
                    let total = (duration / self.sim.dt).ceil() as u64;
                    while left > 0 && self.stage_steps < total {
                        self.sim.step();
                        self.stage_steps += 1;
                        left -= 1;
                    }
                    if self.stage_steps >= total {
                        self.sim.law.damping = self.params.damping;
                        self.sim.law.tangential_damping = self.params.tangential_damping;
                        self.finish_stage(None);
                    }
                }
                Stage::Equilibrate {
                    pressure,
                    save,
                    tolerance,
                    rate_pressure,
                    ..
                } => {
                    let mut ctrl = Controller {
                        target: pressure,
                        ..self.params.controller
                    };
                    if let Some(pr) = rate_pressure {
                        // While the pack is a gas, the cap I_max/(d√(ρ/P)) of pressure pr
                        // instead of the target's. Not once a network exists: the viscous
                        // normal forces respond at once to the affine rate, and with the cap
                        // of a pressure pr ≫ P their pressure η ε̇ exceeds P, so the
                        // saturated controller flips the rate sign every step (a period-2
                        // limit cycle with no net strain: an L wet stage stalled so at Φ 0.34,
                        // P alternating between ±1.66 P_t). With the target's own cap at
                        // I = 1e-3 the loop gain (viscous pressure change per step / P_t) is
                        // ≈ 0.4 in that stage: stable, but it exceeds 1 above I ≈ 2.5e-3
                        // (tests/dem/dem_l_wet_stage_stall.rs).
                        ctrl.gas_factor *= (pr / pressure).sqrt();
                    }
                    let eq = tolerance.unwrap_or(self.params.equilibrium);
                    while left > 0 {
                        self.sim.strain_rate = ctrl.rate(&self.sim);
                        self.sim.step();
                        self.stage_steps += 1;
                        left -= 1;
                        if self.stage_steps.is_multiple_of(self.params.check_every) {
                            let m = Measures::of(&self.sim, pressure);
                            let converged = eq.met(&m);
                            if every > 0 && self.stage_steps.is_multiple_of(every) {
                                observe(&self.status(m));
                            }
                            if converged || self.stage_steps >= self.params.max_stage_steps {
                                self.sim.strain_rate = 0.0;
                                let lv = save.then(|| Level {
                                    pack: self.pack(pressure),
                                    measures: m,
                                    converged,
                                    steps: self.stage_steps,
                                });
                                self.finish_stage(lv);
                                break;
                            }
                        }
                    }
                }
            }
        }
    }

    fn finish_stage(&mut self, level: Option<Level>) {
        if let Some(l) = level {
            self.levels.push(l);
        }
        self.stage += 1;
        self.started = false;
        self.stage_steps = 0;
    }

    fn status(&self, m: Measures) -> Status {
        let ft = self.params.equilibrium.force_tol;
        // Compression phase: solid fraction from φ0 to ~0.6; then log of the unbalanced force.
        let comp = ((m.phi - self.params.phi0) / (0.6 - self.params.phi0)).clamp(0.0, 1.0);
        let relax = if m.unbalanced.is_finite() && m.z > 1.0 {
            ((1e-1f64.ln() - m.unbalanced.ln()) / (1e-1f64.ln() - ft.ln())).clamp(0.0, 1.0)
        } else {
            0.0
        };
        let within = 0.7 * comp + 0.3 * relax;
        Status {
            stage: self.stage,
            stages: self.stages.len(),
            label: self.stages[self.stage].label(),
            stage_steps: self.stage_steps,
            steps: self.sim.steps,
            measures: m,
            progress: ((self.stage as f64 + within) / self.stages.len() as f64).clamp(0.0, 1.0),
        }
    }

    /// The current state as a [`Pack`] at nominal pressure `pressure` (Ẽ_g).
    pub fn pack(&self, pressure: f64) -> Pack {
        let s = &self.sim;
        let mut contacts = Vec::new();
        for p in &s.pairs {
            let d2 = super::neighbor::dist2(s.pos[p.i as usize], s.pos[p.j as usize], s.cell);
            let h = 2.0 - d2.sqrt();
            if h > 0.0 && contact_radius(h) > 0.0 {
                contacts.push(Contact {
                    i: p.i,
                    j: p.j,
                    f_n: hertz_force(h),
                    f_t: p.hist.ft,
                });
            }
        }
        let scales = self.params.scales();
        Pack {
            cell: s.cell,
            positions: s.pos.clone(),
            contacts,
            meta: PackMeta {
                protocol: self.protocol.to_string(),
                pressure_pa: scales.modulus_pa(pressure),
                radius_m: self.params.radius_m,
                grain: self.params.grain,
                friction_assembly: match self.protocol {
                    Protocol::A | Protocol::C => 0.0,
                    Protocol::B => super::protocol::B_FRICTION,
                    _ => self.params.friction,
                },
                friction_final: self.params.friction,
                seed: self.seed,
                generator: format!("cempack-dem {}", env!("CARGO_PKG_VERSION")),
                source: format!("protocol {} path {:?} Pa", self.protocol, self.path_pa),
            },
        }
    }
}
