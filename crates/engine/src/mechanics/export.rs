//! The pack and its bonds, with their forces when known, in the formats of the field's
//! tools: one CSV row per bond, VTK PolyData (`.vtp`, ParaView) and a LAMMPS data file with
//! a Bonds section plus a LAMMPS "dump local" file of per-bond properties (OVITO).
//!
//! Everything is SI: positions, radii, gaps in m, stiffnesses in N/m and N·m/rad, forces in
//! N and moments in N·m **per unit strain** of the load ([`super::Load::strain`]).
//!
//! **Periodic images.** Grains are written at their positions in the cell [0, L)³. A bond
//! joins grain i to the nearest image of grain j (the minimum-image branch vector of the
//! solve). In the VTK file a bond whose nearest image of j lies outside the cell ends on an
//! extra point at x_i + r (point array `image` = 1, `grain` = j), so that every bond is drawn
//! at its true length, from the grain inside the cell to an image outside it. The LAMMPS
//! files name the two grains only: OVITO draws such a bond as two halves, one at each side
//! of the cell (its minimum-image convention, the same as the solve's).

use super::BondForce;
use crate::bond::BondGeometry;
use crate::error::{Error, Result};
use crate::network::BondNetwork;
use crate::pack::Pack;
use crate::units::Scales;
use std::fmt::Write as _;
use std::path::{Path, PathBuf};

/// What an export writes: a pack, the bonds of one of its networks, and optionally their
/// forces under one load (same order as `network.bonds`, internal units).
#[derive(Clone, Copy, Debug)]
pub struct Scene<'a> {
    pub pack: &'a Pack,
    pub network: &'a BondNetwork,
    pub forces: Option<&'a [BondForce]>,
    pub scales: Scales,
    /// What the forces are, in words (the load and its normalisation), for the files'
    /// headers.
    pub label: &'a str,
}

/// The per-bond columns of the CSV, in order, as catalogue ids (the unit comes from the
/// catalogue: `crate::catalogue::header`). The force columns are present only with forces.
pub const CSV_COLUMNS: [&str; 11] = [
    "bond_i",
    "bond_j",
    "branch_x_m",
    "branch_y_m",
    "branch_z_m",
    "gap_m",
    "bond_a_m",
    "bond_kn_n_m",
    "bond_kt_n_m",
    "bond_kr_nm_rad",
    "bond_kp_nm_rad",
];

/// The force columns of the CSV, after [`CSV_COLUMNS`].
pub const CSV_FORCE_COLUMNS: [&str; 8] = [
    "bond_f_n_n",
    "bond_f_t_n",
    "bond_f_tx_n",
    "bond_f_ty_n",
    "bond_f_tz_n",
    "bond_m_twist_nm",
    "bond_m_roll_nm",
    "bond_tension",
];

/// One bond's geometry and stiffnesses in SI.
struct Row {
    branch: [f64; 3],
    gap: f64,
    a: f64,
    kn: f64,
    kt: f64,
    kr: f64,
    kp: f64,
    contact: bool,
}

impl Scene<'_> {
    fn rows(&self) -> impl Iterator<Item = Row> + '_ {
        let s = self.scales;
        self.network.bonds.iter().map(move |b| {
            let len = b.branch.iter().map(|x| x * x).sum::<f64>().sqrt();
            Row {
                branch: b.branch.map(|x| s.length_m(x)),
                gap: s.length_m(len - 2.0),
                a: s.length_m(b.a),
                kn: s.stiffness_n_per_m(b.kn),
                kt: s.stiffness_n_per_m(b.kt),
                kr: s.angular_stiffness_nm(b.kr),
                kp: s.angular_stiffness_nm(b.kp),
                contact: matches!(b.geometry, BondGeometry::Contact { .. }),
            }
        })
    }

    fn force_n(&self, f: f64) -> f64 {
        self.scales.force_n(f)
    }

    fn moment_nm(&self, m: f64) -> f64 {
        self.scales.force_n(m) * self.scales.radius_m
    }

    /// The bonds as CSV: a header row with units in brackets, one row per bond (grains by
    /// pack index, 0-based), the force columns when the scene has forces.
    pub fn csv(&self) -> String {
        let mut cols: Vec<&str> = CSV_COLUMNS.to_vec();
        if self.forces.is_some() {
            cols.extend(CSV_FORCE_COLUMNS);
        }
        let head: Vec<String> = cols.iter().map(|c| crate::catalogue::header(c)).collect();
        let mut out = head.join(",") + "\n";
        for (k, (b, r)) in self.network.bonds.iter().zip(self.rows()).enumerate() {
            let _ = write!(
                out,
                "{},{},{:e},{:e},{:e},{:e},{:e},{:e},{:e},{:e},{:e}",
                b.i, b.j, r.branch[0], r.branch[1], r.branch[2], r.gap, r.a, r.kn, r.kt, r.kr, r.kp
            );
            if let Some(f) = self.forces.map(|f| f[k]) {
                let ft = f.f_t.map(|x| self.force_n(x));
                let _ = write!(
                    out,
                    ",{:e},{:e},{:e},{:e},{:e},{:e},{:e},{}",
                    self.force_n(f.f_n),
                    self.force_n(f.f_t_norm()),
                    ft[0],
                    ft[1],
                    ft[2],
                    self.moment_nm(f.twist),
                    self.moment_nm(f.roll_norm()),
                    u8::from(f.tension())
                );
            }
            out.push('\n');
        }
        out
    }

    /// The end of each bond: the point of grain j, or an image point at x_i + r when the
    /// nearest image of j lies outside the cell. Returns, per bond, the end's point index,
    /// and the image points (grain j, position in R).
    fn bond_ends(&self) -> (Vec<usize>, Vec<(usize, [f64; 3])>) {
        let (pos, cell) = (&self.pack.positions, self.pack.cell);
        let n = pos.len();
        let mut images = Vec::new();
        let ends = self
            .network
            .bonds
            .iter()
            .map(|b| {
                let (i, j) = (b.i as usize, b.j as usize);
                let end: [f64; 3] = std::array::from_fn(|k| pos[i][k] + b.branch[k]);
                let wraps = (0..3).any(|k| ((end[k] - pos[j][k]) / cell).round() != 0.0);
                if wraps {
                    images.push((j, end));
                    n + images.len() - 1
                } else {
                    j
                }
            })
            .collect();
        (ends, images)
    }

    /// VTK XML PolyData (ASCII): the grains as points (`radius`, `grain`, `kept`, `image`),
    /// the bonds as lines (stiffnesses, radius, gap, contact flag, `crosses_boundary`, and
    /// with forces `f_n`, `f_t`, `f_t_vector`, `m_twist`, `m_roll`, `abs_f_n`, `tension`),
    /// the cell as field data (`cell_origin`, `cell_lengths`, m).
    pub fn vtp(&self) -> String {
        let (ends, images) = self.bond_ends();
        let s = self.scales;
        let n = self.pack.n();
        let n_points = n + images.len();
        let n_lines = ends.len();
        let mut x = String::new();
        let _ = writeln!(x, "<?xml version=\"1.0\"?>");
        let _ = writeln!(
            x,
            "<!-- cempack: grains as points, bonds as lines. {} Units: SI (m, N/m, N·m/rad); forces in N and moments in N·m per unit strain. Periodic cell [0, L)^3: a bond runs from grain i to the nearest image of grain j; when that image lies outside the cell the line ends on an extra point (image = 1, grain = j) at x_i + r. -->",
            xml_text(self.label)
        );
        let _ = writeln!(
            x,
            "<VTKFile type=\"PolyData\" version=\"1.0\" byte_order=\"LittleEndian\" header_type=\"UInt64\">\n<PolyData>"
        );
        let l = s.length_m(self.pack.cell);
        x += "<FieldData>\n";
        for (name, v) in [("cell_origin", 0.0), ("cell_lengths", l)] {
            let _ = writeln!(
                x,
                "<DataArray type=\"Float64\" Name=\"{name}\" NumberOfComponents=\"3\" NumberOfTuples=\"1\" format=\"ascii\">{v:e} {v:e} {v:e}</DataArray>"
            );
        }
        x += "</FieldData>\n";
        let _ = writeln!(
            x,
            "<Piece NumberOfPoints=\"{n_points}\" NumberOfVerts=\"0\" NumberOfLines=\"{n_lines}\" NumberOfStrips=\"0\" NumberOfPolys=\"0\">"
        );
        x += "<PointData Scalars=\"radius\">\n";
        let radius = s.length_m(1.0);
        array(
            &mut x,
            "Float64",
            "radius",
            1,
            (0..n_points).map(|_| radius),
        );
        let grain = (0..n).chain(images.iter().map(|(j, _)| *j));
        array(&mut x, "Int64", "grain", 1, grain.map(|g| g as f64));
        let kept = (0..n)
            .map(|g| self.network.kept[g])
            .chain(images.iter().map(|(j, _)| self.network.kept[*j]));
        array(
            &mut x,
            "UInt8",
            "kept",
            1,
            kept.map(|k| f64::from(u8::from(k))),
        );
        let image = (0..n_points).map(|p| if p < n { 0.0 } else { 1.0 });
        array(&mut x, "UInt8", "image", 1, image);
        x += "</PointData>\n<CellData>\n";
        self.vtp_cell_data(&mut x, &ends);
        x += "</CellData>\n<Points>\n";
        let pts = self
            .pack
            .positions
            .iter()
            .chain(images.iter().map(|(_, p)| p))
            .flat_map(|p| p.map(|v| s.length_m(v)));
        array(&mut x, "Float64", "Points", 3, pts);
        x += "</Points>\n<Lines>\n";
        let conn = self
            .network
            .bonds
            .iter()
            .zip(&ends)
            .flat_map(|(b, &e)| [b.i as f64, e as f64]);
        array(&mut x, "Int64", "connectivity", 1, conn);
        array(
            &mut x,
            "Int64",
            "offsets",
            1,
            (1..=n_lines).map(|k| (2 * k) as f64),
        );
        x += "</Lines>\n</Piece>\n</PolyData>\n</VTKFile>\n";
        x
    }

    /// The cell data of the VTK file: one value per line (the only cells: the grains are
    /// points, drawn by a glyph filter scaled by `radius`).
    fn vtp_cell_data(&self, x: &mut String, ends: &[usize]) {
        let per_line = |x: &mut String, name: &str, ty: &str, v: Vec<f64>| {
            array(x, ty, name, 1, v.into_iter());
        };
        let rows: Vec<Row> = self.rows().collect();
        let col = |f: fn(&Row) -> f64| rows.iter().map(f).collect::<Vec<f64>>();
        per_line(x, "k_n", "Float64", col(|r| r.kn));
        per_line(x, "k_t", "Float64", col(|r| r.kt));
        per_line(x, "k_r", "Float64", col(|r| r.kr));
        per_line(x, "k_p", "Float64", col(|r| r.kp));
        per_line(x, "a", "Float64", col(|r| r.a));
        per_line(x, "gap", "Float64", col(|r| r.gap));
        per_line(
            x,
            "contact",
            "UInt8",
            col(|r| f64::from(u8::from(r.contact))),
        );
        let n = self.pack.n();
        let crosses = ends
            .iter()
            .map(|&e| if e >= n { 1.0 } else { 0.0 })
            .collect();
        per_line(x, "crosses_boundary", "UInt8", crosses);
        let Some(forces) = self.forces else {
            return;
        };
        let fc = |g: &dyn Fn(&BondForce) -> f64| forces.iter().map(g).collect::<Vec<f64>>();
        per_line(x, "f_n", "Float64", fc(&|f| self.force_n(f.f_n)));
        per_line(x, "abs_f_n", "Float64", fc(&|f| self.force_n(f.f_n.abs())));
        per_line(x, "f_t", "Float64", fc(&|f| self.force_n(f.f_t_norm())));
        per_line(x, "m_twist", "Float64", fc(&|f| self.moment_nm(f.twist)));
        per_line(
            x,
            "m_roll",
            "Float64",
            fc(&|f| self.moment_nm(f.roll_norm())),
        );
        let tension = fc(&|f| f64::from(u8::from(f.tension())));
        per_line(x, "tension", "UInt8", tension);
        let vec = forces.iter().flat_map(|f| f.f_t.map(|v| self.force_n(v)));
        array(x, "Float64", "f_t_vector", 3, vec);
    }

    /// LAMMPS data file (`atom_style hybrid sphere bond`, SI): every grain an atom (type 1
    /// on the bond network, 2 off it; diameter and density), every bond a bond (type 1 a
    /// cemented contact or an uncemented contact, 2 a cemented gap). Atom ids are pack
    /// indices + 1.
    pub fn lammps_data(&self) -> String {
        let s = self.scales;
        let l = s.length_m(self.pack.cell);
        let density = self.pack.meta.grain.density_kg_m3;
        let mut x = format!(
            "cempack pack and bond network (LAMMPS data, units si). {}\n\n{} atoms\n{} bonds\n2 atom types\n2 bond types\n\n0 {l:e} xlo xhi\n0 {l:e} ylo yhi\n0 {l:e} zlo zhi\n\nAtoms # hybrid sphere bond\n\n",
            self.label.replace('\n', " "),
            self.pack.n(),
            self.network.bonds.len()
        );
        let d = s.length_m(2.0);
        for (g, p) in self.pack.positions.iter().enumerate() {
            let ty = if self.network.kept[g] { 1 } else { 2 };
            let p = p.map(|v| s.length_m(v));
            let _ = writeln!(
                x,
                "{} {ty} {:e} {:e} {:e} {d:e} {density} 0",
                g + 1,
                p[0],
                p[1],
                p[2]
            );
        }
        x += "\nBonds\n\n";
        for (k, (b, r)) in self.network.bonds.iter().zip(self.rows()).enumerate() {
            let ty = if r.contact { 1 } else { 2 };
            let _ = writeln!(x, "{} {ty} {} {}", k + 1, b.i + 1, b.j + 1);
        }
        x
    }

    /// The columns of [`Scene::lammps_bonds`] after `index batom1 batom2 btype`, with forces.
    pub fn lammps_bond_columns(&self) -> Vec<&'static str> {
        let mut c = vec!["k_n", "k_t", "k_r", "k_p", "a", "gap"];
        if self.forces.is_some() {
            c.extend(["f_n", "abs_f_n", "f_t", "m_twist", "m_roll", "tension"]);
        }
        c
    }

    /// LAMMPS "dump local" file of per-bond properties (one entry per bond, in the order of
    /// the data file's Bonds section), for OVITO's Load trajectory modifier.
    pub fn lammps_bonds(&self) -> String {
        let l = self.scales.length_m(self.pack.cell);
        let mut x = format!(
            "ITEM: TIMESTEP\n0\nITEM: NUMBER OF ENTRIES\n{}\nITEM: BOX BOUNDS pp pp pp\n0 {l:e}\n0 {l:e}\n0 {l:e}\nITEM: ENTRIES index batom1 batom2 btype {}\n",
            self.network.bonds.len(),
            self.lammps_bond_columns().join(" ")
        );
        for (k, (b, r)) in self.network.bonds.iter().zip(self.rows()).enumerate() {
            let ty = if r.contact { 1 } else { 2 };
            let _ = write!(
                x,
                "{} {} {} {ty} {:e} {:e} {:e} {:e} {:e} {:e}",
                k + 1,
                b.i + 1,
                b.j + 1,
                r.kn,
                r.kt,
                r.kr,
                r.kp,
                r.a,
                r.gap
            );
            if let Some(f) = self.forces.map(|f| f[k]) {
                let _ = write!(
                    x,
                    " {:e} {:e} {:e} {:e} {:e} {}",
                    self.force_n(f.f_n),
                    self.force_n(f.f_n.abs()),
                    self.force_n(f.f_t_norm()),
                    self.moment_nm(f.twist),
                    self.moment_nm(f.roll_norm()),
                    u8::from(f.tension())
                );
            }
            x.push('\n');
        }
        x
    }

    /// The files of a 3D export to `path` ([`check_3d_path`]): `.vtp` → the VTK file;
    /// `.data` → the LAMMPS data file and, beside it with the extension `.bonds`, the dump
    /// local file.
    pub fn files_3d(&self, path: &Path) -> Result<Vec<(PathBuf, String)>> {
        Ok(if check_3d_path(path)? {
            vec![
                (path.to_path_buf(), self.lammps_data()),
                (path.with_extension("bonds"), self.lammps_bonds()),
            ]
        } else {
            vec![(path.to_path_buf(), self.vtp())]
        })
    }
}

/// Whether `path` names a 3D export cempack writes: `false` for `.vtp` (VTK PolyData),
/// `true` for `.data` (LAMMPS); any other extension is refused.
pub fn check_3d_path(path: &Path) -> Result<bool> {
    match path.extension().and_then(|e| e.to_str()) {
        Some("vtp") => Ok(false),
        Some("data") => Ok(true),
        _ => Err(Error::param(
            "export-3d",
            path.display(),
            "must end in .vtp (VTK PolyData, ParaView) or .data (LAMMPS data file with a .bonds dump local beside it, OVITO)",
        )),
    }
}

/// `text` safe inside an XML comment.
fn xml_text(text: &str) -> String {
    text.replace("--", "- -").replace('\n', " ")
}

/// One `<DataArray>` in ASCII.
fn array(x: &mut String, ty: &str, name: &str, comps: usize, v: impl Iterator<Item = f64>) {
    let _ = write!(
        x,
        "<DataArray type=\"{ty}\" Name=\"{name}\" NumberOfComponents=\"{comps}\" format=\"ascii\">"
    );
    for (k, value) in v.enumerate() {
        if k > 0 {
            x.push(' ');
        }
        if ty == "Float64" {
            let _ = write!(x, "{value:e}");
        } else {
            let _ = write!(x, "{}", value as i64);
        }
    }
    x.push_str("</DataArray>\n");
}

/// Write every `(path, text)` atomically and together: each goes to a temporary file
/// beside its target first, and the targets are replaced only once every temporary file is
/// complete; a failure leaves the targets as they were (and no temporary file).
pub fn write_all(files: &[(PathBuf, String)]) -> Result<()> {
    use std::io::Write;
    let mut tmps = Vec::with_capacity(files.len());
    for (path, text) in files {
        let dir = path
            .parent()
            .filter(|d| !d.as_os_str().is_empty())
            .unwrap_or(Path::new("."));
        let mut tmp = tempfile::Builder::new()
            .prefix(".cempack-export.")
            .suffix(".tmp")
            .tempfile_in(dir)
            .map_err(|e| Error::io(path.display(), e))?;
        tmp.write_all(text.as_bytes())
            .map_err(|e| Error::io(path.display(), e))?;
        #[cfg(unix)]
        {
            use std::os::unix::fs::PermissionsExt;
            let perm = std::fs::Permissions::from_mode(0o644);
            tmp.as_file()
                .set_permissions(perm)
                .map_err(|e| Error::io(path.display(), e))?;
        }
        tmp.as_file()
            .sync_all()
            .map_err(|e| Error::io(path.display(), e))?;
        tmps.push(tmp);
    }
    for (tmp, (path, _)) in tmps.into_iter().zip(files) {
        tmp.persist(path)
            .map_err(|e| Error::io(path.display(), e.error))?;
    }
    Ok(())
}
