//! The elastic solver: kernels, lattices and random networks with known answers, warm starts,
//! the two-level preconditioner and the hard cases.

mod hard_cases_packs;
mod matrix_export;
mod solver_block;
mod solver_hard_cases;
mod solver_kernels;
mod solver_lattice;
mod solver_parallel;
mod solver_random;
mod solver_residual;
mod solver_scaling;
mod solver_support;
mod solver_tuner;
mod solver_two_level;
mod solver_warm;
