//! The moduli problem written out for other solvers: the assembled stiffness matrix K, the 6
//! right-hand sides and the rigid-body near-nullspace in Matrix Market format, with a JSON
//! file saying what they are (`cempack solve --export-matrix DIR`).
//!
//! Files in the directory:
//! - `K.mtx`: K (6n × 6n, n kept grains), `coordinate real symmetric`, lower triangle,
//!   exact zeros left out (diagonal entries always written);
//! - `rhs.mtx`: the right-hand sides b_m = −Σ Bᵀ D a(ε_m) of the 6 unit strains
//!   (xx, yy, zz, yz, xz, xy, engineering shear), `array real general`, 6n × 6;
//! - `rigid_body_modes.mtx`: 6n × 6, the translations along x, y, z and the rotations about
//!   x, y, z through the centroid of the grain centres of `coordinates.mtx`;
//! - `coordinates.mtx`: n × 3 grain centres (R), rebuilt from the branch vectors (unwrapped);
//! - `pack_grain.txt`: the pack index of the grain on each block row, one per line;
//! - `meta.json`: sizes, DOF ordering, units, the scenario and the affine tensor.
//!
//! DOF 6r + k is component k of grain row r: k = 0..2 the fluctuating translation ũ (R),
//! k = 3..5 the rotation θ (rad), as in [`crate::solver::assembly`]. Internal units
//! ([`crate::units`]): K entries are Ẽ_g R (translation–translation), Ẽ_g R² (mixed) and
//! Ẽ_g R³ (rotation–rotation); b entries Ẽ_g R² (forces) and Ẽ_g R³ (moments) per unit strain.
//!
//! The translations are exact null vectors of K (the cell is periodic). A rotation is a
//! rigid-body mode of the grains at their rebuilt positions (breadth-first over the bonds,
//! not wrapped into the cell): K annihilates it except at the bonds that close a loop around
//! the periodic cell (their branch vector differs from the difference of the two centres by
//! a cell vector), which is what an algebraic multigrid needs of its near-nullspace.
//!
//! With the solution X of K X = B, the elastic tensor is C_mn = C^aff_mn − b_mᵀ x_n / V
//! (in Ẽ_g), C^aff = `affine_tensor` of `meta.json`, V its `volume_r3`.

// Index loops over the 3 coordinates and 6 dofs mirror the formulas.
#![allow(clippy::needless_range_loop)]

use crate::error::{Error, Result};
use crate::network::BondNetwork;
use crate::solver::assembly::blockmatrix::BlockMatrix;
use crate::solver::assembly::{Block, System};
use serde::Serialize;
use std::io::Write;
use std::path::Path;

/// Version of the export layout (`meta.json` key `version`).
pub const EXPORT_VERSION: u32 = 1;

/// Names of the 6 right-hand-side columns (unit strains, Voigt order).
pub const STRAINS: [&str; 6] = ["xx", "yy", "zz", "yz", "xz", "xy"];
/// Names of the 6 near-nullspace columns.
pub const MODES: [&str; 6] = ["tx", "ty", "tz", "rx", "ry", "rz"];

/// What was written (also the body of `meta.json`, with the caller's `scenario`).
#[derive(Clone, Debug, Serialize)]
pub struct ExportInfo {
    pub format: &'static str,
    pub version: u32,
    /// Kept grains n (block rows).
    pub n_grains: usize,
    /// Grains of the pack, kept or not.
    pub n_grains_pack: usize,
    /// Unknowns 6n.
    pub n_dofs: usize,
    pub block_size: usize,
    pub n_bonds: usize,
    /// Entries written to `K.mtx` (lower triangle, zeros left out).
    pub nnz_lower: usize,
    /// Cell side L, R.
    pub cell_r: f64,
    /// Cell volume V, R³.
    pub volume_r3: f64,
    /// C^aff_mn = (1/V) Σ (ε_m r)·D_u (ε_n r), Ẽ_g (Voigt).
    pub affine_tensor: [[f64; 6]; 6],
    pub files: Files,
    pub dof_ordering: &'static str,
    pub units: Units,
    pub rhs_columns: [&'static str; 6],
    pub near_nullspace_columns: [&'static str; 6],
    pub nullspace: &'static str,
    pub moduli: &'static str,
}

/// File names in the export directory.
#[derive(Clone, Debug, Serialize)]
pub struct Files {
    pub matrix: &'static str,
    pub rhs: &'static str,
    pub near_nullspace: &'static str,
    pub coordinates: &'static str,
    pub pack_grain: &'static str,
}

/// Unit of each exported quantity, and the SI value of the internal units.
#[derive(Clone, Debug, Serialize)]
pub struct Units {
    pub length: &'static str,
    pub matrix: &'static str,
    pub rhs: &'static str,
    pub tensor: &'static str,
    /// Grain radius R, m.
    pub radius_m: f64,
    /// Ẽ_g, Pa.
    pub e_tilde_pa: f64,
}

/// Write the files of the module docs for `net` into `dir` (created if missing). `scenario`
/// is stored as `meta.json`'s `scenario`; `radius_m`, `e_tilde_pa` are the SI scales.
pub fn export(
    net: &BondNetwork,
    dir: &Path,
    scenario: serde_json::Value,
    radius_m: f64,
    e_tilde_pa: f64,
) -> Result<ExportInfo> {
    std::fs::create_dir_all(dir).map_err(|e| Error::io(dir.display(), e))?;
    let sys = System::assemble(net);
    let n = sys.n();
    let op = crate::solver::kernels::operator::Operator::new(n, &sys.elements, 0.0);
    let pos = crate::solver::coarse::aggregates::tree_positions(n, &op.bonds);
    let files = Files {
        matrix: "K.mtx",
        rhs: "rhs.mtx",
        near_nullspace: "rigid_body_modes.mtx",
        coordinates: "coordinates.mtx",
        pack_grain: "pack_grain.txt",
    };
    let nnz_lower = write_file(&dir.join(files.matrix), |w| write_matrix(w, sys.matrix()))?;
    write_file(&dir.join(files.rhs), |w| write_columns(w, &sys.rhs))?;
    let rbm = rigid_body_modes(&pos);
    write_file(&dir.join(files.near_nullspace), |w| write_columns(w, &rbm))?;
    write_file(&dir.join(files.coordinates), |w| write_coordinates(w, &pos))?;
    write_file(&dir.join(files.pack_grain), |w| {
        sys.grain_of.iter().try_for_each(|g| writeln!(w, "{g}"))?;
        Ok(0)
    })?;
    let info = ExportInfo {
        format: "cempack-matrix-export",
        version: EXPORT_VERSION,
        n_grains: n,
        n_grains_pack: net.n_grains,
        n_dofs: 6 * n,
        block_size: 6,
        n_bonds: sys.elements.len(),
        nnz_lower,
        cell_r: net.cell,
        volume_r3: sys.volume,
        affine_tensor: sys.tensor(&vec![[0.0; 36]; n]),
        files,
        dof_ordering: "dof 6 r + k (0-based): block row r is the kept grain pack_grain[r]; \
            k = 0, 1, 2 translation u_x, u_y, u_z; k = 3, 4, 5 rotation θ_x, θ_y, θ_z",
        units: Units {
            length: "R (grain radius)",
            matrix: "Ẽ_g R (translation rows and columns), Ẽ_g R² (mixed), Ẽ_g R³ (rotations)",
            rhs: "Ẽ_g R² (forces), Ẽ_g R³ (moments), per unit strain",
            tensor: "Ẽ_g",
            radius_m,
            e_tilde_pa,
        },
        rhs_columns: STRAINS,
        near_nullspace_columns: MODES,
        nullspace: "tx, ty, tz are exact null vectors of K (periodic cell); rx, ry, rz are \
            rigid rotations about the centroid of coordinates.mtx, annihilated by K except at \
            bonds that close a loop around the periodic cell (r_ij != x_j - x_i)",
        moduli: "C_mn = affine_tensor_mn - b_m . x_n / volume_r3 (Ẽ_g; x_n solves K x = b_n, \
            Voigt order, engineering shear); K = (C11+C22+C33 + 2(C12+C13+C23))/9, \
            G = (C11+C22+C33 - (C12+C13+C23) + 3(C44+C55+C66))/15, times e_tilde_pa in Pa",
    };
    let mut meta = serde_json::to_value(&info)
        .map_err(|e| Error::Numerical(format!("cannot write JSON: {e}")))?;
    meta["scenario"] = scenario;
    let text = serde_json::to_string_pretty(&meta)
        .map_err(|e| Error::Numerical(format!("cannot write JSON: {e}")))?;
    let path = dir.join("meta.json");
    crate::atomic::write(&path, (text + "\n").as_bytes())?;
    Ok(info)
}

/// The 6 rigid-body modes of grains at `pos` (R), laid out `[dof * 6 + mode]` per grain:
/// translations along x, y, z, then rotations ω = e_k about the centroid c (u = e_k × (x − c),
/// θ = e_k).
pub fn rigid_body_modes(pos: &[[f64; 3]]) -> Vec<Block> {
    let n = pos.len().max(1) as f64;
    let c: [f64; 3] = std::array::from_fn(|k| pos.iter().map(|p| p[k]).sum::<f64>() / n);
    pos.iter()
        .map(|p| {
            let d: [f64; 3] = std::array::from_fn(|k| p[k] - c[k]);
            let mut b = [0.0; 36];
            for k in 0..3 {
                b[k * 6 + k] = 1.0;
                b[(k + 3) * 6 + k + 3] = 1.0;
                let mut e = [0.0; 3];
                e[k] = 1.0;
                let u = crate::solver::assembly::cross(&e, &d);
                for a in 0..3 {
                    b[a * 6 + k + 3] = u[a];
                }
            }
            b
        })
        .collect()
}

type Writer<'a> = std::io::BufWriter<&'a mut std::fs::File>;

/// Create `path` and fill it with `body` (which returns a count passed through).
fn write_file(
    path: &Path,
    body: impl FnOnce(&mut Writer) -> std::io::Result<usize>,
) -> Result<usize> {
    let mut f = std::fs::File::create(path).map_err(|e| Error::io(path.display(), e))?;
    let mut w = std::io::BufWriter::new(&mut f);
    let n = body(&mut w).map_err(|e| Error::io(path.display(), e))?;
    w.flush().map_err(|e| Error::io(path.display(), e))?;
    Ok(n)
}

/// The lower triangle of `m` (1-based, column by column within a row); returns the count.
fn write_matrix(w: &mut Writer, m: &BlockMatrix) -> std::io::Result<usize> {
    let mut entries = Vec::new();
    for r in 0..m.n {
        for k in m.row_ptr[r]..m.row_ptr[r + 1] {
            let c = m.col[k] as usize;
            if c > r {
                continue;
            }
            for a in 0..6 {
                for b in 0..6 {
                    let (gi, gj) = (6 * r + a, 6 * c + b);
                    let v = m.val[k][a * 6 + b];
                    if gj <= gi && (v != 0.0 || gi == gj) {
                        entries.push((gi, gj, v));
                    }
                }
            }
        }
    }
    writeln!(w, "%%MatrixMarket matrix coordinate real symmetric")?;
    writeln!(w, "% cempack stiffness matrix K: see meta.json")?;
    writeln!(w, "{} {} {}", 6 * m.n, 6 * m.n, entries.len())?;
    for (i, j, v) in &entries {
        writeln!(w, "{} {} {v:e}", i + 1, j + 1)?;
    }
    Ok(entries.len())
}

/// A 6n × 6 array of block vectors `[dof * 6 + column]`, column-major.
fn write_columns(w: &mut Writer, x: &[Block]) -> std::io::Result<usize> {
    writeln!(w, "%%MatrixMarket matrix array real general")?;
    writeln!(w, "{} 6", 6 * x.len())?;
    for col in 0..6 {
        for b in x {
            for dof in 0..6 {
                writeln!(w, "{:e}", b[dof * 6 + col])?;
            }
        }
    }
    Ok(6 * x.len())
}

/// An n × 3 array of positions, column-major.
fn write_coordinates(w: &mut Writer, pos: &[[f64; 3]]) -> std::io::Result<usize> {
    writeln!(w, "%%MatrixMarket matrix array real general")?;
    writeln!(w, "{} 3", pos.len())?;
    for k in 0..3 {
        for p in pos {
            writeln!(w, "{:e}", p[k])?;
        }
    }
    Ok(pos.len())
}
