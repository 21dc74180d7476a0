//! The bond problem of section 4 (stage i) solved numerically (docs/bond-model.md).
//!
//! # The equation
//! A thin cement slab (one strain component, assumption ii) of local thickness h(r) joins two
//! elastic half-spaces over the disk r < a. With ρ = r/a, a unit relative displacement of the
//! grains and p(ρ) the dimensionless interface traction,
//!
//! $$ 1 = \beta\, c(\rho)\, p(\rho) + \int_{|\sigma|<1} \frac{p(\sigma)}{|\rho-\sigma|}\,dA_\sigma ,
//! \qquad \frac{k}{k^R} = \frac{\pi}{2}\int_{|\sigma|<1} p\,dA , $$
//!
//! where c(ρ) = h(r) R / a² is the dimensionless slab thickness and β is β_n (eq. 6) for the
//! normal problem or β_t (eq. 10) for the tangential one:
//! * **gap bond** (Fig. 2b): h = h_m + r²/R, so c(ρ) = γ + ρ² (γ = h_m R/a²);
//! * **precompressed contact** (Fig. 2a): for ρ < δ = b/a the grains are bonded directly
//!   (c = 0, no cement term); outside, the cement fills the gap between the surfaces as
//!   deformed by the Hertz pressure p₀√(1-r²/b²) (Johnson eq. 3.41b, both grains, relative
//!   radius R/2):
//!   $$ h(r) = \frac{2}{\pi R}\Big[(r^2-2b^2)\arccos\frac{b}{r} + b\sqrt{r^2-b^2}\Big] ,
//!   \qquad c(\rho) = \frac{2}{\pi}\Big[(\rho^2-2\delta^2)\arccos\frac{\delta}{\rho} +
//!   \delta\sqrt{\rho^2-\delta^2}\Big] . $$
//!   It vanishes like (r-b)^{3/2} at the contact edge, tends to r²/R - 2b²/R far away, and is
//!   ρ² for δ = 0 (the γ = 0 gap bond). Simplifications: the prestressed (Hertz-deformed)
//!   shape is frozen and the increment is linear elastic (no change of contact radius, since
//!   the contact is bonded); the cement is taken to fill the deformed gap exactly.
//!
//! # Tangential problem
//! In Johnson's axisymmetric approximation of the Cerruti kernel (the ν x²/s³ term averaged
//! over the angle, Johnson §3.6, exact for the rigid punch), the tangential displacement of a
//! half-space under axisymmetric shear traction q is (2-ν)/(4πG) ∫ q/s dA. For two grains this
//! is 2/(π E*_g) ∫ q/s dA, and the slab shears as h q/G_c, so the tangential problem is the
//! normal equation with β_t in place of β_n: [`SlabModel`] uses one solver for both.
//!
//! # Discretisation
//! N ring (annulus) elements with constant traction, collocation at each ring's mid-radius,
//! exact ring influence from [`super::elliptic::disk_influence`]. The mesh is graded at ρ = 1
//! (inverse-square-root edge singularity of the rigid punch, ring width ∝ (1-t)³) and at
//! ρ = 0 (inner layer of width ~1/β when γ = 0). The influence matrix depends only on the
//! mesh, so it is built once per [`SlabSolver`]; each solve is one dense LU of size N.

use super::elliptic::disk_influence;
use super::{BondModel, BondModelKind, Ratio, Shape};
use std::f64::consts::PI;

/// Largest β for which the slab mesh convergence was checked (docs/bond-model.md).
pub const SLAB_BETA_MAX: f64 = 100.0;
/// Largest γ for which the slab mesh convergence was checked (docs/bond-model.md).
pub const SLAB_GAMMA_MAX: f64 = 1.0e4;

/// Dimensionless slab thickness c(ρ) = h R/a² of a precompressed contact with δ = b/a, at
/// ρ = r/a (Hertz-deformed gap, see the module doc); 0 inside the contact (ρ ≤ δ).
pub fn hertz_gap(rho: f64, delta: f64) -> f64 {
    if rho <= delta {
        return 0.0;
    }
    if delta <= 0.0 {
        return rho * rho;
    }
    let x = (delta / rho).min(1.0);
    let g = (rho * rho - 2.0 * delta * delta) * x.acos()
        + delta * (rho * rho - delta * delta).max(0.0).sqrt();
    (2.0 / PI * g).max(0.0)
}

/// Dimensionless slab thickness c(ρ) for `shape` (γ + ρ² or [`hertz_gap`]).
pub fn thickness(rho: f64, shape: Shape) -> f64 {
    match shape {
        Shape::Gamma(g) => g + rho * rho,
        Shape::Delta(d) => hertz_gap(rho, d),
    }
}

/// The ring mesh: edges 0 = ρ₀ < … < ρ_N = 1 and collocation radii.
#[derive(Clone, Debug)]
pub struct Mesh {
    /// Ring edges ρ_j, j = 0..=N.
    pub edges: Vec<f64>,
    /// Collocation radii (ring mid-radii), N of them.
    pub nodes: Vec<f64>,
    /// Ring areas π(ρ_j² - ρ_{j-1}²).
    pub areas: Vec<f64>,
}

impl Mesh {
    fn from_edges(edges: Vec<f64>) -> Mesh {
        let nodes = edges.windows(2).map(|w| 0.5 * (w[0] + w[1])).collect();
        let areas = edges
            .windows(2)
            .map(|w| PI * (w[1] * w[1] - w[0] * w[0]))
            .collect();
        Mesh {
            edges,
            nodes,
            areas,
        }
    }

    /// Gap-bond mesh of `n` rings: ρ = u^p0 with u = 1 - (1-t)^q, t uniform in [0, 1]
    /// (grading p0 at the centre for the inner layer of width ~1/β when γ = 0, q at the rim
    /// for the edge singularity).
    pub fn graded(n: usize, p0: f64, q: f64) -> Mesh {
        let n = n.max(1);
        let edges = (0..=n)
            .map(|j| {
                let t = j as f64 / n as f64;
                (1.0 - (1.0 - t).powf(q)).powf(p0)
            })
            .collect();
        Mesh::from_edges(edges)
    }

    /// Contact-bond mesh of about `n` rings with a breakpoint at ρ = δ: the contact disk
    /// [0, δ] graded towards δ (exponent q), the annulus [δ, 1] graded towards both ends
    /// (s = t^q/(t^q + (1-t)^q)). For δ ≤ 0 this is [`Mesh::graded`].
    pub fn contact(n: usize, delta: f64, q: f64) -> Mesh {
        if delta <= 0.0 {
            return Mesh::graded(n, P0, q);
        }
        let n = n.max(4);
        let d = delta.min(1.0);
        // The annulus carries the rim singularity and the layer at δ: at least 40 % of rings.
        let n_out = if d >= 1.0 {
            0
        } else {
            ((n as f64 * (1.0 - d).max(0.4)).round() as usize).clamp(2, n - 2)
        };
        let n_in = n - n_out;
        let mut edges: Vec<f64> = (0..=n_in)
            .map(|j| {
                let t = j as f64 / n_in as f64;
                d * (1.0 - (1.0 - t).powf(q))
            })
            .collect();
        for j in 1..=n_out {
            let t = j as f64 / n_out as f64;
            let (a, b) = (t.powf(q), (1.0 - t).powf(q));
            edges.push(d + (1.0 - d) * a / (a + b));
        }
        Mesh::from_edges(edges)
    }

    /// Number of rings N.
    pub fn len(&self) -> usize {
        self.nodes.len()
    }
    /// True for an empty mesh (never built by the constructors).
    pub fn is_empty(&self) -> bool {
        self.nodes.is_empty()
    }
}

/// Default mesh grading: centre exponent (ρ ∝ t^P0 near 0).
pub const P0: f64 = 3.0;
/// Default mesh grading: rim exponent (1-ρ ∝ (1-t)^Q near 1).
pub const Q: f64 = 3.0;

/// The discretised slab operator for one mesh (influence matrix built once).
#[derive(Clone, Debug)]
pub struct SlabSolver {
    mesh: Mesh,
    /// Row-major N×N: influence of unit traction on ring j at node i.
    influence: Vec<f64>,
}

impl SlabSolver {
    /// Solver with `rings` rings on the default graded mesh.
    pub fn new(rings: usize) -> SlabSolver {
        SlabSolver::with_mesh(Mesh::graded(rings, P0, Q))
    }

    /// Solver on an explicit mesh.
    pub fn with_mesh(mesh: Mesh) -> SlabSolver {
        let n = mesh.len();
        let mut influence = vec![0.0; n * n];
        for (i, &r) in mesh.nodes.iter().enumerate() {
            let mut prev = 0.0;
            for j in 0..n {
                let d = disk_influence(r, mesh.edges[j + 1]);
                influence[i * n + j] = d - prev;
                prev = d;
            }
        }
        SlabSolver { mesh, influence }
    }

    /// The mesh.
    pub fn mesh(&self) -> &Mesh {
        &self.mesh
    }

    /// k/k^R (dimensionless) for β (β_n or β_t) and `shape`: solves the ring system.
    pub fn ratio(&self, beta: f64, shape: Shape) -> f64 {
        let n = self.mesh.len();
        let mut a = self.influence.clone();
        for i in 0..n {
            a[i * n + i] += beta * thickness(self.mesh.nodes[i], shape);
        }
        let p = solve_dense(&mut a, vec![1.0; n], n);
        0.5 * PI
            * p.iter()
                .zip(&self.mesh.areas)
                .map(|(p, s)| p * s)
                .sum::<f64>()
    }

    /// Traction p(ρ) at the nodes for β and `shape` (for plots and checks).
    pub fn traction(&self, beta: f64, shape: Shape) -> Vec<f64> {
        let n = self.mesh.len();
        let mut a = self.influence.clone();
        for i in 0..n {
            a[i * n + i] += beta * thickness(self.mesh.nodes[i], shape);
        }
        solve_dense(&mut a, vec![1.0; n], n)
    }
}

/// Solve A x = b in place by Gaussian elimination with partial pivoting (A row-major n×n).
fn solve_dense(a: &mut [f64], mut b: Vec<f64>, n: usize) -> Vec<f64> {
    for k in 0..n {
        let piv = (k..n)
            .max_by(|&i, &j| a[i * n + k].abs().total_cmp(&a[j * n + k].abs()))
            .unwrap_or(k);
        if piv != k {
            for c in 0..n {
                a.swap(k * n + c, piv * n + c);
            }
            b.swap(k, piv);
        }
        let d = a[k * n + k];
        let (top, bottom) = a.split_at_mut((k + 1) * n);
        let row_k = &top[k * n..];
        for (off, row) in bottom.chunks_exact_mut(n).enumerate() {
            let i = k + 1 + off;
            let f = row[k] / d;
            if f != 0.0 {
                for c in k + 1..n {
                    row[c] -= f * row_k[c];
                }
                b[i] -= f * b[k];
            }
        }
    }
    for k in (0..n).rev() {
        let mut s = b[k];
        for c in k + 1..n {
            s -= a[k * n + c] * b[c];
        }
        b[k] = s / a[k * n + k];
    }
    b
}

/// Ring counts (gap, contact) giving relative error ≤ `tol` against the converged solution
/// (Richardson over (N/2, N)) over the validated range β ≤ 100, from the convergence sweeps
/// of docs/bond-model.md: gaps N = max(24, √(0.2/tol)), contacts N = max(28, √(0.4/tol))
/// (the breakpoint at δ makes contacts converge more slowly; measured worst errors at
/// 1e-4: 5.7e-5 gap (N = 46), 6.7e-5 contact (N = 64)).
pub fn rings_for_tolerance(tol: f64) -> (usize, usize) {
    let t = tol.clamp(1e-8, 0.1);
    let even = |n: f64| ((n.ceil() as usize) + 1) & !1;
    (
        even((0.2 / t).sqrt().max(24.0)),
        even((0.4 / t).sqrt().max(28.0)),
    )
}

/// The slab model behind the [`BondModel`] interface: `rings` ring elements, with Richardson
/// extrapolation k = (4 k_N - k_{N/2})/3 (the error is O(N⁻²), see the convergence table).
///
/// Gap bonds use one mesh for every (β, γ), so its influence matrices are built once here;
/// contact bonds need a breakpoint at δ, so each bond builds its meshes (≈ N² elliptic
/// integrals), once for its normal and tangential problems ([`BondModel::ratios`]).
#[derive(Clone, Debug)]
pub struct SlabModel {
    /// Number of rings N of the fine gap mesh.
    pub rings: usize,
    /// Number of rings N of the fine contact mesh.
    pub contact_rings: usize,
    /// Extrapolate from N/2 and N rings (true by default).
    pub richardson: bool,
    fine: SlabSolver,
    coarse: SlabSolver,
}

impl SlabModel {
    /// Slab model with `rings` ring elements (≥ 4) and Richardson extrapolation.
    pub fn with_rings(rings: usize) -> SlabModel {
        let rings = rings.max(4);
        SlabModel {
            rings,
            contact_rings: rings,
            richardson: true,
            fine: SlabSolver::new(rings),
            coarse: SlabSolver::new(rings / 2),
        }
    }
    /// Slab model whose relative error is ≤ `tol` over the validated range
    /// ([`rings_for_tolerance`]).
    pub fn with_tolerance(tol: f64) -> SlabModel {
        let (gap, contact) = rings_for_tolerance(tol);
        SlabModel {
            contact_rings: contact,
            ..SlabModel::with_rings(gap)
        }
    }
    /// Without Richardson extrapolation (plain N-ring solution), for convergence studies.
    pub fn plain(rings: usize) -> SlabModel {
        SlabModel {
            richardson: false,
            ..SlabModel::with_rings(rings)
        }
    }

    /// k/k^R for β (β_n or β_t, clamped at 0) and `shape`, dimensionless.
    pub fn ratio(&self, beta: f64, shape: Shape) -> f64 {
        self.ratios_at(&[beta], shape)[0]
    }

    /// k/k^R for each β of `betas` at one `shape`, dimensionless: a contact's meshes (the
    /// costly part, ≈ N² elliptic integrals each) are built once for all of them, so the
    /// normal and tangential problems of one bond share them. Each value equals
    /// [`SlabModel::ratio`] of its β bit for bit.
    fn ratios_at(&self, betas: &[f64], shape: Shape) -> Vec<f64> {
        let solve = |fine: &SlabSolver, coarse: &SlabSolver| -> Vec<f64> {
            betas
                .iter()
                .map(|&b| {
                    let b = b.max(0.0);
                    let f = fine.ratio(b, shape);
                    if self.richardson {
                        (4.0 * f - coarse.ratio(b, shape)) / 3.0
                    } else {
                        f
                    }
                })
                .collect()
        };
        match shape {
            Shape::Delta(d) if d >= 1.0 => vec![1.0; betas.len()],
            Shape::Delta(d) if d > 0.0 => {
                let fine = SlabSolver::with_mesh(Mesh::contact(self.contact_rings, d, Q));
                if !self.richardson {
                    return solve(&fine, &fine);
                }
                let coarse = SlabSolver::with_mesh(Mesh::contact(self.contact_rings / 2, d, Q));
                solve(&fine, &coarse)
            }
            _ => solve(&self.fine, &self.coarse),
        }
    }
}

impl SlabModel {
    /// k/k^R for every β of `betas` at one contact shape δ (builds the δ mesh once), or for a
    /// gap bond with γ = 0 when δ = 0. Used to tabulate ([`super::table`]).
    pub fn column(&self, delta: f64, betas: impl Iterator<Item = f64>) -> Vec<f64> {
        self.ratios_at(&betas.collect::<Vec<_>>(), Shape::Delta(delta))
    }
}

impl Default for SlabModel {
    /// Relative error ≤ 1e-4 ([`SlabModel::with_tolerance`]).
    fn default() -> Self {
        SlabModel::with_tolerance(1e-4)
    }
}

/// Outside the range where mesh convergence was shown (or a non-physical input).
pub fn slab_extrapolates(beta: f64, shape: Shape) -> bool {
    let bad_beta = !(0.0..=SLAB_BETA_MAX).contains(&beta);
    match shape {
        Shape::Gamma(g) => bad_beta || !(0.0..=SLAB_GAMMA_MAX).contains(&g),
        Shape::Delta(d) => bad_beta || !(0.0..=1.0).contains(&d),
    }
}

impl BondModel for SlabModel {
    fn kind(&self) -> BondModelKind {
        BondModelKind::Slab
    }
    fn normal_ratio(&self, beta_n: f64, shape: Shape) -> Ratio {
        Ratio {
            value: self.ratio(beta_n, shape),
            extrapolated: slab_extrapolates(beta_n, shape),
        }
    }
    fn tangential_ratio(&self, beta_t: f64, shape: Shape) -> Ratio {
        self.normal_ratio(beta_t, shape)
    }
    fn ratios(&self, beta_n: f64, beta_t: f64, shape: Shape) -> (Ratio, Ratio) {
        let k = self.ratios_at(&[beta_n, beta_t], shape);
        let r = |value, beta| Ratio {
            value,
            extrapolated: slab_extrapolates(beta, shape),
        };
        (r(k[0], beta_n), r(k[1], beta_t))
    }
}
