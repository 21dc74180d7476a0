//! What a solve can reuse from the previous one when only the bond stiffnesses changed.
//!
//! A G_c, ν_c, c0 or bond-model move keeps the bonds (which grain pairs, their branch
//! vectors, the kept grains): the network builder already reuses the geometry and pruning
//! ([`crate::network::NetworkBuilder`]); here the solver keeps the row order (and its sweep parts),
//! the percolation rank and the coarse aggregates of the two-level preconditioner
//! ([`crate::solver::coarse::Layout`]). An a, h0 or Δ move changes the bonds, and everything is
//! rebuilt. The key is the exact list of kept bonds (grain pairs and branch vectors, bit for
//! bit) and the kept flags, so a reused topology is the one the uncached path would compute.

use crate::network::BondNetwork;
use crate::solver::coarse::Layout;
use crate::solver::kernels::operator::Operator;

/// Topology-only data of one network (see the module docs).
#[derive(Clone, Debug)]
pub struct Topology {
    n_grains: usize,
    cell: u64,
    kept: Vec<bool>,
    bonds: Vec<(u32, u32, [u64; 3])>,
    /// Pack grain of each row (breadth-first order within the parts of
    /// `solver::split`).
    pub grain_of: Vec<usize>,
    /// The sweep parts: slab interiors, then separators (`solver::split`).
    pub parts: crate::solver::precond::split::Parts,
    /// Directions in which the network wraps the cell (0–3).
    pub dims: usize,
    /// Coarse aggregates, by the grid they were made for (`None`: the default grid).
    layouts: Vec<(Option<usize>, Option<Layout>)>,
}

impl Topology {
    /// The topology of `net`.
    pub fn of(net: &BondNetwork) -> Topology {
        Topology::on(net, 1)
    }

    /// [`Topology::of`], with the row order and the percolation rank (independent walks
    /// of the bond graph) built side by side when `threads` ≥ 2.
    pub fn on(net: &BondNetwork, threads: usize) -> Topology {
        let order = || {
            crate::solver::precond::split::sweep_order(
                net,
                crate::solver::assembly::breadth_first_rows(net),
            )
        };
        let rank = || crate::solver::floppy::percolation_dims(net);
        let ((grain_of, parts), dims) = if threads >= 2 {
            crate::solver::team::join(order, rank)
        } else {
            (order(), rank())
        };
        Topology {
            n_grains: net.n_grains,
            cell: net.cell.to_bits(),
            kept: net.kept.clone(),
            bonds: key(net).collect(),
            grain_of,
            parts,
            dims,
            layouts: Vec::new(),
        }
    }

    /// Whether `net` has exactly this topology.
    pub fn matches(&self, net: &BondNetwork) -> bool {
        net.n_grains == self.n_grains
            && net.cell.to_bits() == self.cell
            && net.kept == self.kept
            && net.bonds.len() == self.bonds.len()
            && key(net).zip(&self.bonds).all(|(a, b)| a == *b)
    }

    /// The coarse aggregates for operator `a` (of a network with this topology), made on
    /// first use.
    pub fn layout(&mut self, a: &Operator, cell: f64, boxes: Option<usize>) -> Option<&Layout> {
        let k = match self.layouts.iter().position(|(b, _)| *b == boxes) {
            Some(k) => k,
            None => {
                self.layouts.push((boxes, Layout::new(a, cell, boxes)));
                self.layouts.len() - 1
            }
        };
        self.layouts[k].1.as_ref()
    }
}

fn key(net: &BondNetwork) -> impl Iterator<Item = (u32, u32, [u64; 3])> + '_ {
    net.bonds
        .iter()
        .map(|b| (b.i, b.j, b.branch.map(f64::to_bits)))
}
