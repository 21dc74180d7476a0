//! The slab model tabulated once over (β, γ) and (β, δ) and interpolated (the fast path of
//! [`super::slab`]).
//!
//! k/k^R is a universal function of β and the shape number (the tangential problem is the same
//! equation with β_t in Johnson's approximation, so one table serves both and does not depend
//! on ν_g). Axes: x = ln(1 + β/[`BETA_SCALE`]) up to β = [`TABLE_BETA_MAX`], y = ln(1 + γ/[`GAMMA_SCALE`])
//! on [0, ln(1 + [`TABLE_GAMMA_MAX`]/γ_s)] (log-spaced: the stiffness varies over decades of
//! β and γ), Interpolation is bicubic Catmull-Rom (C¹, error
//! O(h³)) of k/k^R. The table is built once at development time (`cempack table build --out
//! assets/bond/slab-table.bin`, versioned and checksummed: [`file`]) and embedded in the
//! binary; [`TableModel::shared`] decodes it once per process. Outside its axes the model
//! falls back to a slab solve and reports the slab's extrapolation flag.

use super::slab::{SlabModel, slab_extrapolates};
use super::{BondModel, BondModelKind, Ratio, Shape};
use std::sync::{Arc, OnceLock};

mod file;
pub use file::{EMBEDDED, TABLE_FORMAT_VERSION};

/// Largest β tabulated (= the slab's validated range).
pub const TABLE_BETA_MAX: f64 = super::slab::SLAB_BETA_MAX;
/// Largest γ tabulated (covers the fits' γ ≤ 750).
pub const TABLE_GAMMA_MAX: f64 = 1000.0;
/// Scale of the β axis: x = ln(1 + β/BETA_SCALE) (k/k^R ≈ 1 - Cβ ln(1/β) at small β needs
/// nodes below β ~ 0.1).
pub const BETA_SCALE: f64 = 0.05;
/// Scale of the γ axis: y = ln(1 + γ/GAMMA_SCALE).
pub const GAMMA_SCALE: f64 = 0.01;
/// Nodes along β.
pub const N_BETA: usize = 64;
/// Nodes along γ.
pub const N_GAMMA: usize = 64;
/// Nodes along δ.
pub const N_DELTA: usize = 48;

/// A function tabulated on a uniform 2-D grid, interpolated by bicubic Catmull-Rom.
///
/// Stored with one ghost node on every side (linear extension of the edge), so evaluation
/// is branch-free indexing.
#[derive(Clone, Debug)]
pub struct Grid2 {
    /// Upper end of the x axis (the lower end is 0).
    pub x_max: f64,
    /// Upper end of the y axis (the lower end is 0).
    pub y_max: f64,
    nx: usize,
    ny: usize,
    /// (nx-1)/x_max and (ny-1)/y_max: node index per unit of x and y.
    sx: f64,
    sy: f64,
    /// values[(i + 1) * (ny + 2) + j + 1] = f(x_i, y_j), i in -1..=nx, j in -1..=ny.
    values: Vec<f64>,
}

impl Grid2 {
    /// Tabulate `f(x, y)` on nx × ny nodes over [0, x_max] × [0, y_max].
    pub fn build(
        nx: usize,
        ny: usize,
        x_max: f64,
        y_max: f64,
        mut f: impl FnMut(f64, f64) -> f64,
    ) -> Grid2 {
        let mut v = vec![0.0; nx * ny];
        for i in 0..nx {
            for j in 0..ny {
                let x = x_max * i as f64 / (nx - 1) as f64;
                let y = y_max * j as f64 / (ny - 1) as f64;
                v[i * ny + j] = f(x, y);
            }
        }
        Grid2::from_nodes(nx, ny, x_max, y_max, &v)
    }

    /// The grid of node values `v[i * ny + j]` = f(x_i, y_j) over [0, x_max] × [0, y_max].
    pub fn from_nodes(nx: usize, ny: usize, x_max: f64, y_max: f64, v: &[f64]) -> Grid2 {
        assert_eq!(v.len(), nx * ny, "Grid2::from_nodes: {nx} × {ny} values");
        let (nxi, nyi) = (nx as isize, ny as isize);
        let at = |i: isize, j: isize| v[(i * nyi + j) as usize];
        let mut values = Vec::with_capacity((nx + 2) * (ny + 2));
        for i in -1..=nxi {
            for j in -1..=nyi {
                let ci = i.clamp(0, nxi - 1);
                let cj = j.clamp(0, nyi - 1);
                let base = at(ci, cj);
                let mut out = base;
                if i != ci {
                    out += base - at(if i < 0 { 1 } else { nxi - 2 }, cj);
                }
                if j != cj {
                    out += base - at(ci, if j < 0 { 1 } else { nyi - 2 });
                }
                values.push(out);
            }
        }
        Grid2 {
            x_max,
            y_max,
            nx,
            ny,
            sx: (nx - 1) as f64 / x_max,
            sy: (ny - 1) as f64 / y_max,
            values,
        }
    }

    /// Node value f(x_i, y_j).
    pub fn node(&self, i: usize, j: usize) -> f64 {
        self.values[(i + 1) * (self.ny + 2) + j + 1]
    }

    /// Every node value, `[i * ny + j]`.
    pub fn nodes(&self) -> Vec<f64> {
        (0..self.nx)
            .flat_map(|i| (0..self.ny).map(move |j| self.node(i, j)))
            .collect()
    }

    /// Interpolated value at (x, y), clamped to the axes.
    #[inline]
    pub fn eval(&self, x: f64, y: f64) -> f64 {
        let fx = (x * self.sx).max(0.0).min((self.nx - 1) as f64);
        let fy = (y * self.sy).max(0.0).min((self.ny - 1) as f64);
        let i = (fx as usize).min(self.nx - 2);
        let j = (fy as usize).min(self.ny - 2);
        let wx = catmull_rom(fx - i as f64);
        let wy = catmull_rom(fy - j as f64);
        let stride = self.ny + 2;
        // Node (i-1, j-1) sits at padded index (i, j).
        let mut s = 0.0;
        for (a, wa) in wx.iter().enumerate() {
            let row = &self.values[(i + a) * stride + j..(i + a) * stride + j + 4];
            s += wa * (wy[0] * row[0] + wy[1] * row[1] + wy[2] * row[2] + wy[3] * row[3]);
        }
        s
    }
}

/// Catmull-Rom weights of the nodes -1, 0, 1, 2 at fraction t ∈ [0, 1].
#[inline]
fn catmull_rom(t: f64) -> [f64; 4] {
    let t2 = t * t;
    let t3 = t2 * t;
    [
        0.5 * (-t3 + 2.0 * t2 - t),
        0.5 * (3.0 * t3 - 5.0 * t2 + 2.0),
        0.5 * (-3.0 * t3 + 4.0 * t2 + t),
        0.5 * (t3 - t2),
    ]
}

/// The table model: gap and contact tables of the slab model, and the slab for fall-back
/// (made on first use: a table loaded from its file needs no slab inside its axes).
#[derive(Debug)]
pub struct TableModel {
    gap: Grid2,
    contact: Grid2,
    slab: OnceLock<SlabModel>,
}

/// β axis of the contact table.
#[inline]
fn x_of(beta: f64) -> f64 {
    (1.0 + beta / BETA_SCALE).ln()
}
/// γ axis of the gap table.
#[inline]
fn y_of(gamma: f64) -> f64 {
    (1.0 + gamma / GAMMA_SCALE).ln()
}
/// β axis of the gap table at γ: the slab term is β(γ + ρ²), so k/k^R changes where β(1+γ)
/// is of order 1; u = ln(1 + β(1+γ)) / ln(1 + β_max(1+γ)) ∈ [0, 1] follows that scale.
#[inline]
fn u_of(beta: f64, gamma: f64) -> f64 {
    u_scaled(beta, gamma, 1.0 / u_norm(gamma))
}
/// ln(1 + β_max(1+γ)/β_s), the length of the gap table's β axis at γ.
#[inline]
fn u_norm(gamma: f64) -> f64 {
    (1.0 + TABLE_BETA_MAX * (1.0 + gamma) / BETA_SCALE).ln()
}
/// [`u_of`] with 1/[`u_norm`] precomputed.
#[inline]
fn u_scaled(beta: f64, gamma: f64, inv_norm: f64) -> f64 {
    (1.0 + beta * (1.0 + gamma) / BETA_SCALE).ln() * inv_norm
}
/// δ axis of the contact table: δ = sin²(πv/2), refined at both ends (k/k^R changes fast
/// at small δ when β is large, and as (1-δ)^p near the full contact δ = 1).
fn delta_of_v(v: f64) -> f64 {
    (0.5 * std::f64::consts::PI * v).sin().powi(2)
}
/// Inverse of [`delta_of_v`].
fn v_of(delta: f64) -> f64 {
    delta.sqrt().asin() * std::f64::consts::FRAC_2_PI
}
/// β and shape of the gap table's point (u, y).
fn gap_point(u: f64, y: f64) -> (f64, Shape) {
    let gamma = GAMMA_SCALE * y.exp_m1();
    (beta_of_u(u, gamma), Shape::Gamma(gamma))
}
/// Inverse of [`u_of`] at fixed γ.
fn beta_of_u(u: f64, gamma: f64) -> f64 {
    BETA_SCALE * (u * (TABLE_BETA_MAX * (1.0 + gamma) / BETA_SCALE).ln_1p()).exp_m1()
        / (1.0 + gamma)
}

impl TableModel {
    /// Tabulate `slab` (every node is one slab solve: seconds in a release build; the shipped
    /// table, [`TableModel::shared`], is built once by `cempack table build`).
    pub fn build(slab: SlabModel) -> TableModel {
        let gap = Grid2::build(N_BETA, N_GAMMA, 1.0, y_of(TABLE_GAMMA_MAX), |u, y| {
            let (beta, shape) = gap_point(u, y);
            slab.ratio(beta, shape).ln()
        });
        let contact = build_contact(&slab, x_of(TABLE_BETA_MAX));
        TableModel {
            gap,
            contact,
            slab: OnceLock::from(slab),
        }
    }

    /// The process-wide table of the default slab model: the shipped table ([`EMBEDDED`],
    /// `assets/bond/slab-table.bin`), decoded and checked on first use; built from the slab
    /// only if the shipped bytes do not decode (tests/engine/bond_table_shipped.rs checks they do).
    pub fn shared() -> Arc<TableModel> {
        static TABLE: OnceLock<Arc<TableModel>> = OnceLock::new();
        TABLE
            .get_or_init(|| {
                let t = TableModel::from_bytes(EMBEDDED, "embedded slab table")
                    .unwrap_or_else(|_| TableModel::build(SlabModel::default()));
                Arc::new(t)
            })
            .clone()
    }

    /// The slab model the table was built from (the default one), made on first use.
    pub fn slab(&self) -> &SlabModel {
        self.slab.get_or_init(SlabModel::default)
    }

    /// The gap table's node (i, j): its β and shape, and the stored ln(k/k^R).
    pub fn gap_node(&self, i: usize, j: usize) -> (f64, Shape, f64) {
        let u = i as f64 / (N_BETA - 1) as f64;
        let y = self.gap.y_max * j as f64 / (N_GAMMA - 1) as f64;
        let (beta, shape) = gap_point(u, y);
        (beta, shape, self.gap.node(i, j))
    }

    /// The contact table's node (i, j): its β and shape, and the stored ln(k/k^R).
    pub fn contact_node(&self, i: usize, j: usize) -> (f64, Shape, f64) {
        let x = self.contact.x_max * i as f64 / (N_BETA - 1) as f64;
        let d = delta_of_v(j as f64 / (N_DELTA - 1) as f64);
        (
            BETA_SCALE * x.exp_m1(),
            Shape::Delta(d),
            self.contact.node(i, j),
        )
    }

    /// k/k^R from the table, or from a slab solve outside the axes.
    #[inline]
    pub fn ratio(&self, beta: f64, shape: Shape) -> Ratio {
        let inside_beta = (0.0..=TABLE_BETA_MAX).contains(&beta);
        let value = match shape {
            Shape::Gamma(g) if inside_beta && (0.0..=TABLE_GAMMA_MAX).contains(&g) => {
                Some(self.gap.eval(u_of(beta, g), y_of(g)).exp())
            }
            Shape::Delta(d) if inside_beta && (0.0..=1.0).contains(&d) => {
                Some(self.contact.eval(x_of(beta), v_of(d)).exp().min(1.0))
            }
            _ => None,
        };
        match value {
            Some(value) => Ratio {
                value,
                extrapolated: false,
            },
            None => Ratio {
                value: self.slab().ratio(beta, shape),
                extrapolated: slab_extrapolates(beta, shape),
            },
        }
    }
}

/// The (β, δ) table: the contact mesh depends on δ, so build one column of β per δ node
/// with a reused pair of solvers.
fn build_contact(slab: &SlabModel, x_max: f64) -> Grid2 {
    let mut cols: Vec<Vec<f64>> = Vec::with_capacity(N_DELTA);
    for j in 0..N_DELTA {
        let d = delta_of_v(j as f64 / (N_DELTA - 1) as f64);
        cols.push(slab.column(
            d,
            (0..N_BETA).map(|i| BETA_SCALE * (x_max * i as f64 / (N_BETA - 1) as f64).exp_m1()),
        ));
    }
    Grid2::build(N_BETA, N_DELTA, x_max, 1.0, |x, y| {
        let i = (x / x_max * (N_BETA - 1) as f64).round() as usize;
        let j = (y * (N_DELTA - 1) as f64).round() as usize;
        cols[j][i].ln()
    })
}

impl BondModel for TableModel {
    fn kind(&self) -> BondModelKind {
        BondModelKind::Table
    }
    /// The shape axis (and the gap table's β normalisation) computed once for both ratios.
    #[inline]
    fn ratios(&self, beta_n: f64, beta_t: f64, shape: Shape) -> (Ratio, Ratio) {
        let inside = |b: f64| (0.0..=TABLE_BETA_MAX).contains(&b);
        let ok = |value: f64| Ratio {
            value,
            extrapolated: false,
        };
        if inside(beta_n) && inside(beta_t) {
            match shape {
                Shape::Gamma(g) if (0.0..=TABLE_GAMMA_MAX).contains(&g) => {
                    let (y, inv) = (y_of(g), 1.0 / u_norm(g));
                    let n = self.gap.eval(u_scaled(beta_n, g, inv), y).exp();
                    let t = self.gap.eval(u_scaled(beta_t, g, inv), y).exp();
                    return (ok(n), ok(t));
                }
                Shape::Delta(d) if (0.0..=1.0).contains(&d) => {
                    let v = v_of(d);
                    let n = self.contact.eval(x_of(beta_n), v).exp().min(1.0);
                    let t = self.contact.eval(x_of(beta_t), v).exp().min(1.0);
                    return (ok(n), ok(t));
                }
                _ => {}
            }
        }
        (self.ratio(beta_n, shape), self.ratio(beta_t, shape))
    }
    fn normal_ratio(&self, beta_n: f64, shape: Shape) -> Ratio {
        self.ratio(beta_n, shape)
    }
    fn tangential_ratio(&self, beta_t: f64, shape: Shape) -> Ratio {
        self.ratio(beta_t, shape)
    }
}
