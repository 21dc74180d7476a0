//! The result of a solve ([`Solution`], [`SolverReport`]) and the warm-start mapping of a
//! previous solution onto a new system's rows.

use crate::solver::assembly::{Block, System};
use crate::solver::tensor::{self, Isotropic, Voigt};
use serde::Serialize;
use std::borrow::Cow;
use std::time::Instant;

/// What the solver did: the `solver` object of `cempack solve --json`.
#[derive(Clone, Debug, PartialEq, Serialize)]
pub struct SolverReport {
    /// "pcg-" and the preconditioner's name ("pcg-deflated-sgs", "pcg-sgs", "pcg-two-level",
    /// "pcg-block-jacobi"), "block-pcg-sgs" or "block-pcg-deflated-sgs" (block CG over the
    /// 6 strains), "direct-cholesky" or "none" (nothing to solve).
    pub method: String,
    pub iterations: usize,
    /// Largest true relative residual over the 6 strains, dimensionless.
    pub rel_residual: f64,
    /// Wall time of the solve (assembly included), ms.
    pub time_ms: f64,
    /// Threads the solve ran on (1 for the direct solver); over several samples, the most
    /// any sample used.
    pub threads: usize,
    pub converged: bool,
    /// Zero-energy single-grain modes found in the diagonal blocks (e.g. spinning 2-bond
    /// grains with c0 = 0).
    pub floppy_modes: usize,
    /// Kept grains and bonds in the solve.
    pub n_grains: usize,
    pub n_bonds: usize,
    /// Explanation when the moduli are zero or otherwise special.
    #[serde(skip_serializing_if = "Option::is_none")]
    pub note: Option<String>,
}

/// Moduli of one network.
#[derive(Clone, Debug)]
pub struct Solution {
    /// Elastic tensor, Voigt 6×6, in Ẽ_g (`tensor` conventions).
    pub tensor: Voigt,
    /// Isotropic projection of `tensor` (K, G in Ẽ_g).
    pub iso: Isotropic,
    pub report: SolverReport,
    /// Number of independent directions in which the network wraps the cell (0–3).
    pub percolation_dims: usize,
    /// Pack grain index of each solved row, and the fluctuations (for warm starts).
    pub grain_of: Vec<usize>,
    pub x: Vec<Block>,
    /// Earlier solutions (newest first, in this solution's rows) kept for the next warm
    /// start: at most `SolveOptions::warm_history` − 1 of them.
    pub history: Vec<Vec<Block>>,
}

impl Solution {
    /// Warm-start vector for `sys`, taken from this solution by pack grain index (grains not
    /// in this solution start at 0).
    pub fn warm_start_for(&self, sys: &System, n_grains: usize) -> Vec<Block> {
        self.warm_starts_for(sys, n_grains, 1).remove(0)
    }

    /// [`Solution::warm_starts_for`] without copies when `sys` has this solution's rows
    /// (a network of the same topology: every stiffness-only move): the vectors are then
    /// borrowed as they are.
    pub fn warm_starts_in(
        &self,
        sys: &System,
        n_grains: usize,
        depth: usize,
    ) -> Vec<Cow<'_, [Block]>> {
        if sys.grain_of == self.grain_of {
            std::iter::once(&self.x)
                .chain(&self.history)
                .take(depth.max(1))
                .map(|v| Cow::Borrowed(v.as_slice()))
                .collect()
        } else {
            self.warm_starts_for(sys, n_grains, depth)
                .into_iter()
                .map(Cow::Owned)
                .collect()
        }
    }

    /// This solution and up to `depth` − 1 earlier ones (newest first), mapped to the rows
    /// of `sys` by pack grain index (grains absent from this solution get 0).
    pub fn warm_starts_for(&self, sys: &System, n_grains: usize, depth: usize) -> Vec<Vec<Block>> {
        let mut by_grain = vec![usize::MAX; n_grains];
        for (row, &g) in self.grain_of.iter().enumerate() {
            if g < n_grains {
                by_grain[g] = row;
            }
        }
        let rows: Vec<usize> = sys
            .grain_of
            .iter()
            .map(|&g| by_grain.get(g).copied().unwrap_or(usize::MAX))
            .collect();
        std::iter::once(&self.x)
            .chain(&self.history)
            .take(depth.max(1))
            .map(|v| {
                rows.iter()
                    .map(|&r| v.get(r).copied().unwrap_or([0.0; 36]))
                    .collect()
            })
            .collect()
    }
}

/// The solution of a network with nothing to solve: C = 0 with the reason `note`.
pub(crate) fn zero_solution(sys: &System, n: usize, note: Option<String>, t0: Instant) -> Solution {
    let c = [[0.0; 6]; 6];
    Solution {
        iso: tensor::isotropic(&c),
        tensor: c,
        report: SolverReport {
            method: "none".into(),
            iterations: 0,
            rel_residual: 0.0,
            time_ms: t0.elapsed().as_secs_f64() * 1e3,
            threads: 1,
            converged: true,
            floppy_modes: 0,
            n_grains: n,
            n_bonds: sys.elements.len(),
            note,
        },
        percolation_dims: 0,
        grain_of: sys.grain_of.clone(),
        x: vec![[0.0; 36]; n],
        history: Vec::new(),
    }
}
