//! Assembly of the periodic stiffness matrix of a bond network (paper section 3.4, eqs. 1–3).
//!
//! # Kinematics
//! Each kept grain g carries 6 degrees of freedom: the fluctuating translation ũ_g (in R) and
//! a small rotation θ_g (rad). Under an imposed macroscopic strain ε (symmetric) the grain
//! centre moves by ε·x_g + ũ_g; ũ and θ are periodic. For a bond from i to j with minimum-image
//! branch vector r = x_j − x_i, n = r/|r|, the contact point is the midpoint of the branch
//! vector, so the **lever arm is ℓ = |r|/2 on each side**. The relative displacement of the
//! two material points at the contact and the relative rotation are
//!
//! $$\delta u = \varepsilon r + \tilde u_j - \tilde u_i + \ell\, n \times (\theta_i + \theta_j),
//!   \qquad \Delta\theta = \theta_j - \theta_i .$$
//!
//! # Energy (eqs. 1–3)
//! $$W = \tfrac12 \sum_{\rm bonds} \left[ k_n (\delta u\cdot n)^2 + k_t |\delta u_T|^2
//!   \right. \left. {} + k_p (\Delta\theta\cdot n)^2 + k_r |\Delta\theta_R|^2 \right] .$$
//! Writing the 6-vector w = (δu, Δθ) = B x + a(ε) with D = diag(D_u, D_θ), where
//! D_u = k_n nnᵀ + k_t (I − nnᵀ) and D_θ = k_p nnᵀ + k_r (I − nnᵀ), the stiffness matrix
//! is K = Σ Bᵀ D B (6N × 6N, 6×6 blocks) and the right-hand side of strain ε is −Σ Bᵀ D a(ε).
//!
//! Voigt order of strains and stresses: xx, yy, zz, yz, xz, xy with **engineering** shear
//! strains (γ_yz = 2ε_yz), so that σ_m = Σ_n C_mn ε_n.

pub(crate) mod blockmatrix;

use crate::network::BondNetwork;
use crate::solver::assembly::blockmatrix::pattern;
pub use crate::solver::assembly::blockmatrix::{BlockMatrix, at_m_b};

/// The 6 unit macroscopic strains in Voigt order (xx, yy, zz, yz, xz, xy; engineering shear),
/// as symmetric 3×3 tensors.
pub fn unit_strain(m: usize) -> [[f64; 3]; 3] {
    let mut e = [[0.0; 3]; 3];
    match m {
        0..=2 => e[m][m] = 1.0,
        3 => {
            e[1][2] = 0.5;
            e[2][1] = 0.5;
        }
        4 => {
            e[0][2] = 0.5;
            e[2][0] = 0.5;
        }
        5 => {
            e[0][1] = 0.5;
            e[1][0] = 0.5;
        }
        _ => panic!("Voigt index {m} out of 0..6"),
    }
    e
}

/// One bond as the solver sees it, in internal units ([`crate::units`]).
#[derive(Clone, Copy, Debug)]
pub struct Element {
    /// Row (kept-grain index) of the two grains.
    pub i: usize,
    pub j: usize,
    /// Branch vector from i to j, in R.
    pub r: [f64; 3],
    /// Unit normal r/|r|.
    pub n: [f64; 3],
    /// Lever arm ℓ = |r|/2, in R.
    pub l: f64,
    /// k_n, k_t (Ẽ_g R), k_r, k_p (Ẽ_g R³).
    pub kn: f64,
    pub kt: f64,
    pub kr: f64,
    pub kp: f64,
}

/// A 6×6 block, row-major.
pub type Block = [f64; 36];

/// The unit normal r/|r| and the lever arm ℓ = |r|/2 (in R) of a bond of branch vector `r`
/// (in R).
pub(crate) fn normal_and_lever(r: [f64; 3]) -> ([f64; 3], f64) {
    let len = r.iter().map(|x| x * x).sum::<f64>().sqrt();
    (r.map(|x| x / len), 0.5 * len)
}

impl Element {
    /// The 6×6 local constitutive matrix D = diag(D_u, D_θ) (eqs. 1–3).
    pub fn d_matrix(&self) -> Block {
        let mut d = [0.0; 36];
        let n = self.n;
        for a in 0..3 {
            for b in 0..3 {
                let nn = n[a] * n[b];
                let id = if a == b { 1.0 } else { 0.0 };
                d[a * 6 + b] = self.kn * nn + self.kt * (id - nn);
                d[(a + 3) * 6 + b + 3] = self.kp * nn + self.kr * (id - nn);
            }
        }
        d
    }

    /// The kinematic blocks B_i, B_j (6×6, row-major) with w = B_i x_i + B_j x_j.
    pub fn b_blocks(&self) -> (Block, Block) {
        let (n, l) = (self.n, self.l);
        // S θ = n × θ.
        let s = [[0.0, -n[2], n[1]], [n[2], 0.0, -n[0]], [-n[1], n[0], 0.0]];
        let mut bi = [0.0; 36];
        let mut bj = [0.0; 36];
        for a in 0..3 {
            bi[a * 6 + a] = -1.0;
            bj[a * 6 + a] = 1.0;
            bi[(a + 3) * 6 + a + 3] = -1.0;
            bj[(a + 3) * 6 + a + 3] = 1.0;
            for b in 0..3 {
                bi[a * 6 + b + 3] = l * s[a][b];
                bj[a * 6 + b + 3] = l * s[a][b];
            }
        }
        (bi, bj)
    }

    /// ε r, the affine relative displacement of strain `e`.
    pub fn affine3(&self, e: &[[f64; 3]; 3]) -> [f64; 3] {
        [0, 1, 2].map(|a| (0..3).map(|b| e[a][b] * self.r[b]).sum())
    }

    /// Bond force t = D_u δu = k_t δu + (k_n − k_t)(n·δu) n.
    pub fn force(&self, du: &[f64; 3]) -> [f64; 3] {
        let dn: f64 = (0..3).map(|k| self.n[k] * du[k]).sum();
        [0, 1, 2].map(|k| self.kt * du[k] + (self.kn - self.kt) * dn * self.n[k])
    }

    /// Affine part a(ε) of w for strain `e`: (ε r, 0).
    pub fn affine(&self, e: &[[f64; 3]; 3]) -> [f64; 6] {
        let mut w = [0.0; 6];
        for a in 0..3 {
            w[a] = (0..3).map(|b| e[a][b] * self.r[b]).sum();
        }
        w
    }
}

/// Everything the solvers need for one network: right-hand sides, elements and, for the
/// direct path and the tests, the assembled matrix.
///
/// Rows are the kept grains in breadth-first order of the bond graph (from the first kept
/// grain, neighbours in index order): neighbouring grains get nearby rows, which keeps the
/// operator's memory accesses local and lets it cut the rows into two compact halves
/// (`crate::solver::kernels::operator`). `grain_of` maps rows back to pack grains.
#[derive(Clone, Debug)]
pub struct System {
    /// `grain_of[row]`: pack index of the kept grain on this block row.
    pub grain_of: Vec<usize>,
    /// The assembled K ([`System::assemble`] only; the PCG path is matrix-free).
    pub assembled: Option<BlockMatrix>,
    /// Right-hand sides of the 6 unit strains, `[dof * 6 + strain]` per grain.
    pub rhs: Vec<Block>,
    pub elements: Vec<Element>,
    /// Cell volume V, in R³.
    pub volume: f64,
    /// Per strain, the norm of the bond contributions to the right-hand side before they
    /// cancel at the grains, ‖(Bᵀ D a)_bond‖: the scale of round-off in `rhs`.
    pub load_scale: [f64; 6],
}

impl System {
    /// Assemble K and the 6 right-hand sides of `net` (kept grains only).
    pub fn assemble(net: &BondNetwork) -> System {
        let mut sys = System::loads(net);
        let mut m = pattern(sys.grain_of.len(), &sys.elements);
        for e in &sys.elements {
            let d = e.d_matrix();
            let (bi, bj) = e.b_blocks();
            for (ra, ba) in [(e.i, &bi), (e.j, &bj)] {
                for (cb, bb) in [(e.i, &bi), (e.j, &bj)] {
                    let blk = at_m_b(ba, &d, bb);
                    let pos = m.find(ra, cb);
                    for (v, b) in m.val[pos].iter_mut().zip(blk) {
                        *v += b;
                    }
                }
            }
        }
        sys.assembled = Some(m);
        sys
    }

    /// The elements and the 6 right-hand sides of `net`, without the matrix (PCG path).
    pub fn loads(net: &BondNetwork) -> System {
        System::loads_with_rows(net, breadth_first_rows(net))
    }

    /// [`System::loads`] with the row order given (`grain_of[row]`: the order of
    /// [`super::Topology`] for a network with the same bonds, breadth-first within the
    /// sweep parts of `solver::split`).
    pub fn loads_with_rows(net: &BondNetwork, grain_of: Vec<usize>) -> System {
        let mut row_of = vec![usize::MAX; net.n_grains];
        for (row, &g) in grain_of.iter().enumerate() {
            row_of[g] = row;
        }
        let kept = || {
            net.bonds
                .iter()
                .filter(|b| net.kept[b.i as usize] && net.kept[b.j as usize])
        };
        let elements = super::counted(kept, |b| {
            let (n, l) = normal_and_lever(b.branch);
            Element {
                i: row_of[b.i as usize],
                j: row_of[b.j as usize],
                r: b.branch,
                n,
                l,
                kn: b.kn,
                kt: b.kt,
                kr: b.kr,
                kp: b.kp,
            }
        });
        let mut sys = System {
            rhs: vec![[0.0; 36]; grain_of.len()],
            grain_of,
            assembled: None,
            elements,
            volume: net.volume(),
            load_scale: [0.0; 6],
        };
        sys.fill_loads();
        sys
    }

    /// The assembled matrix.
    ///
    /// # Panics
    /// If the system came from [`System::loads`] (matrix-free).
    pub fn matrix(&self) -> &BlockMatrix {
        self.assembled
            .as_ref()
            .expect("System::matrix: only System::assemble builds the matrix")
    }

    /// rhs_a = −B_aᵀ D a(ε_m): with t = D_u ε_m r, −(−t, ℓ t × n) on i and −(t, ℓ t × n) on j.
    fn fill_loads(&mut self) {
        let strains: [[[f64; 3]; 3]; 6] = std::array::from_fn(unit_strain);
        let mut scale = [0.0; 6];
        for e in &self.elements {
            for (m, eps) in strains.iter().enumerate() {
                let t = e.force(&e.affine3(eps));
                let c = cross(&t, &e.n).map(|v| e.l * v);
                for k in 0..3 {
                    self.rhs[e.i][k * 6 + m] += t[k];
                    self.rhs[e.i][(k + 3) * 6 + m] -= c[k];
                    self.rhs[e.j][k * 6 + m] -= t[k];
                    self.rhs[e.j][(k + 3) * 6 + m] -= c[k];
                }
                let t2: f64 = t.iter().map(|v| v * v).sum();
                let c2: f64 = c.iter().map(|v| v * v).sum();
                scale[m] += 2.0 * (t2 + c2);
            }
        }
        self.load_scale = scale.map(f64::sqrt);
    }

    /// Number of block rows (kept grains).
    pub fn n(&self) -> usize {
        self.grain_of.len()
    }

    /// Elastic tensor C (Voigt, 6×6, in Ẽ_g) from the fluctuations `x` of the 6 unit strains:
    /// C_mn = (1/V) Σ a(ε_m)ᵀ D (B x_n + a(ε_n)) = (1/V) Σ (ε_m r)·t_n, i.e. the
    /// volume-averaged stress σ = (1/V) Σ t ⊗ r of strain n (t = D_u δu the bond force),
    /// read in Voigt component m.
    pub fn tensor(&self, x: &[Block]) -> [[f64; 6]; 6] {
        self.tensor_on(x, 1)
    }

    /// [`System::tensor`] with the bonds in two halves on two threads when `threads` ≥ 2
    /// (the halves' sums added in a fixed order).
    pub fn tensor_on(&self, x: &[Block], threads: usize) -> [[f64; 6]; 6] {
        let half = |es: &[Element]| Self::stress_sums(es, x);
        let c = if threads >= 2 && self.elements.len() >= 2048 {
            let (a, b) = self.elements.split_at(self.elements.len() / 2);
            let (ca, cb) = crate::solver::team::join(|| half(a), || half(b));
            std::array::from_fn(|m| std::array::from_fn(|n| ca[m][n] + cb[m][n]))
        } else {
            half(&self.elements)
        };
        c.map(|row| row.map(|v| v / self.volume))
    }

    /// Σ over `elements` of the work of their forces under each pair of unit strains (the
    /// tensor before the division by the volume).
    fn stress_sums(elements: &[Element], x: &[Block]) -> [[f64; 6]; 6] {
        let strains: [[[f64; 3]; 3]; 6] = std::array::from_fn(unit_strain);
        let mut c = [[0.0; 6]; 6];
        for e in elements {
            let aff: [[f64; 3]; 6] = std::array::from_fn(|m| e.affine3(&strains[m]));
            let (xi, xj) = (&x[e.i], &x[e.j]);
            for n in 0..6 {
                let th = [0, 1, 2].map(|k| xi[(k + 3) * 6 + n] + xj[(k + 3) * 6 + n]);
                let nt = cross(&e.n, &th);
                let du = [0, 1, 2].map(|k| aff[n][k] + xj[k * 6 + n] - xi[k * 6 + n] + e.l * nt[k]);
                let t = e.force(&du);
                for m in 0..6 {
                    c[m][n] += (0..3).map(|k| aff[m][k] * t[k]).sum::<f64>();
                }
            }
        }
        c
    }
    /// Energy W of the bonds for fluctuation `x` (one vector: 6 dofs per grain) under strain
    /// `eps`, in Ẽ_g R³. Used by the finite-difference checks.
    pub fn energy(&self, x: &[[f64; 6]], eps: &[[f64; 3]; 3]) -> f64 {
        let mut w_tot = 0.0;
        for e in &self.elements {
            let d = e.d_matrix();
            let (bi, bj) = e.b_blocks();
            let mut w = e.affine(eps);
            for (b, xg) in [(&bi, &x[e.i]), (&bj, &x[e.j])] {
                for (r, wr) in w.iter_mut().enumerate() {
                    *wr += (0..6).map(|k| b[r * 6 + k] * xg[k]).sum::<f64>();
                }
            }
            for r in 0..6 {
                for k in 0..6 {
                    w_tot += 0.5 * w[r] * d[r * 6 + k] * w[k];
                }
            }
        }
        w_tot
    }
}

/// Row order: breadth-first over the bond graph of the kept grains (see [`System`]).
pub fn breadth_first_rows(net: &BondNetwork) -> Vec<usize> {
    let n = net.n_grains;
    let mut adj: Vec<Vec<u32>> = vec![Vec::new(); n];
    for b in &net.bonds {
        let (i, j) = (b.i as usize, b.j as usize);
        if net.kept[i] && net.kept[j] {
            adj[i].push(b.j);
            adj[j].push(b.i);
        }
    }
    let mut seen = vec![false; n];
    let mut order = Vec::with_capacity(n);
    for start in 0..n {
        if !net.kept[start] || seen[start] {
            continue;
        }
        seen[start] = true;
        let mut head = order.len();
        order.push(start);
        while head < order.len() {
            let g = order[head];
            head += 1;
            adj[g].sort_unstable();
            for &h in &adj[g] {
                let h = h as usize;
                if !seen[h] {
                    seen[h] = true;
                    order.push(h);
                }
            }
        }
    }
    order
}

/// a × b.
pub fn cross(a: &[f64; 3], b: &[f64; 3]) -> [f64; 3] {
    [
        a[1] * b[2] - a[2] * b[1],
        a[2] * b[0] - a[0] * b[2],
        a[0] * b[1] - a[1] * b[0],
    ]
}
