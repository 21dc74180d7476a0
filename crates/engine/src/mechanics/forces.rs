//! The force and couple of every bond under a [`Load`], from a [`Solution`] of its network
//! (the kinematics of `solver::assembly`; see the parent module).

use super::Load;
use crate::error::{Error, Result};
use crate::network::BondNetwork;
use crate::solver::Solution;

/// What one bond exerts on its grain j (and, reversed, on grain i) under one unit of the
/// load's strain. Forces in Ẽ_g R², moments in Ẽ_g R³, per unit strain ([`crate::units`]).
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct BondForce {
    /// Normal force f_n = F·n, positive in compression (pushes the grains apart).
    pub f_n: f64,
    /// Tangential force f_t = F − f_n n (a vector ⊥ n).
    pub f_t: [f64; 3],
    /// Twisting (pivoting) moment M·n, from k_p.
    pub twist: f64,
    /// Rolling moment M − (M·n) n (a vector ⊥ n), from k_r.
    pub roll: [f64; 3],
}

impl BondForce {
    /// |f_t|.
    pub fn f_t_norm(&self) -> f64 {
        norm(&self.f_t)
    }
    /// |rolling moment|.
    pub fn roll_norm(&self) -> f64 {
        norm(&self.roll)
    }
    /// Whether the bond is in tension (f_n < 0).
    pub fn tension(&self) -> bool {
        self.f_n < 0.0
    }
    /// The force F on grain j: f_n n + f_t, for the bond's unit normal `n`.
    pub fn force(&self, n: &[f64; 3]) -> [f64; 3] {
        std::array::from_fn(|k| self.f_n * n[k] + self.f_t[k])
    }
    /// The couple M on grain j: twist n + roll.
    pub fn couple(&self, n: &[f64; 3]) -> [f64; 3] {
        std::array::from_fn(|k| self.twist * n[k] + self.roll[k])
    }
}

fn norm(v: &[f64; 3]) -> f64 {
    v.iter().map(|x| x * x).sum::<f64>().sqrt()
}

fn dot(a: &[f64; 3], b: &[f64; 3]) -> f64 {
    (0..3).map(|k| a[k] * b[k]).sum()
}

fn cross(a: &[f64; 3], b: &[f64; 3]) -> [f64; 3] {
    [
        a[1] * b[2] - a[2] * b[1],
        a[2] * b[0] - a[0] * b[2],
        a[0] * b[1] - a[1] * b[0],
    ]
}

/// Unit normal n = r/|r| and lever arm ℓ = |r|/2 of a branch vector r (in R).
fn normal_and_lever(r: &[f64; 3]) -> ([f64; 3], f64) {
    let len = norm(r);
    (r.map(|x| x / len), 0.5 * len)
}

/// The force and couple of every bond of `net` (in the order of `net.bonds`) under `load`,
/// from `sol`, the solution of `net` (its 6 unit-strain fluctuations combined as the
/// load's strain). An error when `sol` solved nothing (an empty or non-percolating network,
/// whose moduli are zero) or is not a solution of `net`.
pub fn bond_forces(net: &BondNetwork, sol: &Solution, load: Load) -> Result<Vec<BondForce>> {
    load.check()?;
    if sol.report.method == "none" {
        let why = sol.report.note.as_deref().unwrap_or("nothing was solved");
        return Err(Error::Numerical(format!("no bond forces: {why}")));
    }
    let mut row_of = vec![usize::MAX; net.n_grains];
    for (row, &g) in sol.grain_of.iter().enumerate() {
        if g < net.n_grains {
            row_of[g] = row;
        }
    }
    let mismatch = || {
        Error::Numerical(
            "bond forces: the solution is not the one of this network (different grains)".into(),
        )
    };
    if sol.x.len() != sol.grain_of.len() || sol.report.n_bonds != net.bonds.len() {
        return Err(mismatch());
    }
    let e = load.voigt();
    let eps = load.strain();
    // The load's fluctuation of one grain row: translation and rotation.
    let motion = |row: usize| -> ([f64; 3], [f64; 3]) {
        let x = &sol.x[row];
        let comb = |dof: usize| (0..6).map(|m| e[m] * x[dof * 6 + m]).sum::<f64>();
        ([0, 1, 2].map(comb), [3, 4, 5].map(comb))
    };
    net.bonds
        .iter()
        .map(|b| {
            let (ri, rj) = (row_of[b.i as usize], row_of[b.j as usize]);
            if ri == usize::MAX || rj == usize::MAX {
                return Err(mismatch());
            }
            let ((ui, ti), (uj, tj)) = (motion(ri), motion(rj));
            let r = b.branch;
            let (n, l) = normal_and_lever(&r);
            let th = [0, 1, 2].map(|k| ti[k] + tj[k]);
            let nt = cross(&n, &th);
            let du: [f64; 3] =
                std::array::from_fn(|a| dot(&eps[a], &r) + uj[a] - ui[a] + l * nt[a]);
            let dth: [f64; 3] = std::array::from_fn(|a| tj[a] - ti[a]);
            let (dun, dthn) = (dot(&du, &n), dot(&dth, &n));
            // F = −D_u δu, M = −D_θ Δθ (the bond on grain j).
            let f_n = -b.kn * dun;
            let f_t = std::array::from_fn(|k| -b.kt * (du[k] - dun * n[k]));
            let twist = -b.kp * dthn;
            let roll = std::array::from_fn(|k| -b.kr * (dth[k] - dthn * n[k]));
            Ok(BondForce {
                f_n,
                f_t,
                twist,
                roll,
            })
        })
        .collect()
}

/// The stress carried by the bond forces, σ = −(1/V) Σ F ⊗ r symmetrised (the volume
/// average of branch ⊗ force; F on grain j, so tension is positive as in the tensor), in
/// Voigt order, in Ẽ_g per unit strain; and the largest antisymmetric part relative to the
/// largest component (0 at equilibrium: the couples balance the moments of the forces).
pub fn stress(net: &BondNetwork, forces: &[BondForce]) -> ([f64; 6], f64) {
    let mut s = [[0.0; 3]; 3];
    for (b, f) in net.bonds.iter().zip(forces) {
        let (n, _) = normal_and_lever(&b.branch);
        let ff = f.force(&n);
        for (a, row) in s.iter_mut().enumerate() {
            for (c, v) in row.iter_mut().enumerate() {
                *v -= ff[a] * b.branch[c];
            }
        }
    }
    let v = net.volume();
    let sym = |a: usize, c: usize| 0.5 * (s[a][c] + s[c][a]) / v;
    let voigt = [
        sym(0, 0),
        sym(1, 1),
        sym(2, 2),
        sym(1, 2),
        sym(0, 2),
        sym(0, 1),
    ];
    let big = voigt.iter().fold(0.0f64, |m, x| m.max(x.abs()));
    let skew = [(1, 2), (0, 2), (0, 1)].iter().fold(0.0f64, |m, &(a, c)| {
        m.max((0.5 * (s[a][c] - s[c][a]) / v).abs())
    });
    (voigt, if big > 0.0 { skew / big } else { 0.0 })
}

/// The net force and moment (about the grain centre) that the bonds exert on every grain
/// of the pack, `[F_x, F_y, F_z, M_x, M_y, M_z]` in Ẽ_g R² and Ẽ_g R³ per unit strain, by
/// pack index: zero at equilibrium up to the solve's residual (K x − b of the load).
pub fn grain_balance(net: &BondNetwork, forces: &[BondForce]) -> Vec<[f64; 6]> {
    let mut g = vec![[0.0; 6]; net.n_grains];
    for (b, f) in net.bonds.iter().zip(forces) {
        let (n, l) = normal_and_lever(&b.branch);
        let ff = f.force(&n);
        let m = f.couple(&n);
        // The contact point lies at x_j − ℓ n from j and x_i + ℓ n from i; grain i gets
        // −F and −M.
        let arm_j = n.map(|x| -l * x);
        let arm_i = n.map(|x| l * x);
        let tj = cross(&arm_j, &ff);
        let fi = ff.map(|x| -x);
        let ti = cross(&arm_i, &fi);
        for k in 0..3 {
            g[b.j as usize][k] += ff[k];
            g[b.j as usize][k + 3] += tj[k] + m[k];
            g[b.i as usize][k] += fi[k];
            g[b.i as usize][k + 3] += ti[k] - m[k];
        }
    }
    g
}
