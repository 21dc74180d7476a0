//! The bond-force flags of `cempack solve` and the 3D export of `solve` and `network`:
//! which bonds carry the load, as statistics, one CSV row per bond, or files for ParaView
//! and OVITO (`cempack_engine::mechanics`).

use crate::error::{Error, Result};
use crate::mechanics::export::{Scene, write_all};
use crate::mechanics::{ForceStats, Load};
use crate::scenario::{Engine, ForceSet, ForceView, NetworkView, Report, Scenario};
use clap::Args;
use std::path::PathBuf;

/// The 3D export flag, shared by `solve` and `network`.
#[derive(Debug, Default, Args)]
pub struct Export3dArgs {
    /// Write the pack and its bonds for 3D viewers: FILE.vtp (VTK PolyData for ParaView:
    /// grains as points with a radius, bonds as lines with k_n, k_t, and with
    /// --bond-forces their forces and tension flag; the cell as field data) or FILE.data (a
    /// LAMMPS data file for OVITO, with FILE.bonds beside it: a LAMMPS dump local of the
    /// per-bond properties). Repeat the flag for both. A bond runs to the nearest image of
    /// its second grain (docs/pack-3d.md). Written atomically.
    #[arg(long = "export-3d", value_name = "FILE")]
    pub files: Vec<PathBuf>,
}

impl Export3dArgs {
    /// Refuse an extension cempack does not write, before anything is computed.
    pub fn check(&self) -> Result<()> {
        for p in &self.files {
            crate::mechanics::export::check_3d_path(p)?;
        }
        Ok(())
    }
}

/// The bond-force flags of `cempack solve`.
#[derive(Debug, Default, Args)]
pub struct ForceArgs {
    /// Bond forces under one macroscopic strain, per unit strain (N): isotropic
    /// (compression ε = −I/3), shear (pure shear γ = 1 in xy: ε_xx = ½, ε_yy = −½), or a
    /// unit Voigt strain xx, yy, zz, yz, xz, xy. Their statistics (P(f/⟨f⟩), fraction in
    /// tension, share of the 10 % strongest) for the cemented bonds and the uncemented
    /// contacts go to the table and to --json (`bond_forces`). One sample; no extra solve.
    #[arg(long, value_name = "LOAD")]
    pub bond_forces: Option<String>,
    /// With --bond-forces: write one row per bond (i, j, branch vector, gap, a, k_n, k_t,
    /// k_r, k_p, f_n, f_t, moments, tension) to this CSV file, atomically; units in the
    /// header, forces in N per unit strain.
    #[arg(long, value_name = "FILE.csv")]
    pub bond_forces_out: Option<PathBuf>,
    /// Which bonds --bond-forces-out and --export-3d describe: cemented (the bond network,
    /// default) or uncemented (the pack's force-carrying contacts, Hertz-Mindlin).
    #[arg(long, value_name = "WHICH")]
    pub bond_forces_of: Option<String>,
    #[command(flatten)]
    pub export: Export3dArgs,
}

impl ForceArgs {
    /// The load asked for, refusing the output flags without it and unknown names.
    pub fn load(&self) -> Result<Option<Load>> {
        let load = match &self.bond_forces {
            Some(s) => Some(Load::parse("bond-forces", s)?),
            None => None,
        };
        if load.is_none() {
            let needs = if self.bond_forces_out.is_some() {
                Some("--bond-forces-out")
            } else if !self.export.files.is_empty() {
                Some("--export-3d")
            } else if self.bond_forces_of.is_some() {
                Some("--bond-forces-of")
            } else {
                None
            };
            if let Some(flag) = needs {
                return Err(Error::Numerical(format!(
                    "{flag} needs --bond-forces LOAD (the network alone: cempack network --export-3d FILE)"
                )));
            }
        }
        self.uncemented()?;
        self.export.check()?;
        Ok(load)
    }

    /// Whether the files describe the uncemented contacts.
    fn uncemented(&self) -> Result<bool> {
        match self.bond_forces_of.as_deref() {
            None | Some("cemented") => Ok(false),
            Some("uncemented") => Ok(true),
            Some(other) => Err(Error::param(
                "bond-forces-of",
                other,
                "must be cemented or uncemented",
            )),
        }
    }
}

/// After the evaluation of `s` (whose report carries the statistics): write the per-bond
/// files asked for, from the solutions the evaluation kept.
pub fn write_outputs(a: &ForceArgs, load: Load, engine: &mut Engine, s: &Scenario) -> Result<()> {
    if a.bond_forces_out.is_none() && a.export.files.is_empty() {
        return Ok(());
    }
    let view = engine.bond_forces(s, s.first_sample(), load, None)?;
    let set = if a.uncemented()? {
        view.uncemented.as_ref().ok_or_else(|| {
            Error::Numerical(
                "--bond-forces-of uncemented needs the uncemented reference (drop --no-uncemented)"
                    .into(),
            )
        })?
    } else {
        &view.cemented
    };
    let label = format!(
        "Bonds of the {} network under {}; forces in N per unit strain.",
        if a.uncemented()? {
            "uncemented contact"
        } else {
            "cemented"
        },
        load.description()
    );
    let scene = scene_of(&view, set, &label);
    if let Some(path) = &a.bond_forces_out {
        let digest = engine.pack_digest(&s.source, s.first_sample())?;
        let block = super::provenance::of(vec![s.clone()], &[digest]).comment_block();
        write_all(&[(path.clone(), block + &scene.csv())])?;
        eprintln!(
            "bond forces: {} bonds written to {} (N per unit strain)",
            set.forces.len(),
            path.display()
        );
    }
    write_3d(&a.export, &scene)
}

fn scene_of<'a>(view: &'a ForceView, set: &'a ForceSet, label: &'a str) -> Scene<'a> {
    Scene {
        pack: &view.pack,
        network: &set.network,
        forces: Some(&set.forces),
        scales: view.scales,
        label,
    }
}

/// Write the 3D files of `a` for `scene` (every file of every flag, all or none).
fn write_3d(a: &Export3dArgs, scene: &Scene) -> Result<()> {
    let mut files = Vec::new();
    for path in &a.files {
        files.extend(scene.files_3d(path)?);
    }
    write_all(&files)?;
    for (path, _) in &files {
        eprintln!("3D export: {}", path.display());
    }
    Ok(())
}

/// `cempack network --export-3d`: the network of `view` (of scenario `s`) without forces.
pub fn export_network(a: &Export3dArgs, view: &NetworkView, s: &Scenario) -> Result<()> {
    if a.files.is_empty() {
        return Ok(());
    }
    let pack = &view.pack;
    let scene = Scene {
        pack,
        network: &view.network,
        forces: None,
        scales: crate::units::Scales {
            radius_m: pack.meta.radius_m,
            e_tilde_pa: s.materials.grain.e_tilde_pa(),
        },
        label: "Cemented bond network, without forces.",
    };
    write_3d(a, &scene)
}

/// The statistics of the report's bond forces as text (nothing when not asked for).
pub fn print_stats(r: &Report) {
    let Some(f) = &r.bond_forces else {
        return;
    };
    println!(
        "bond forces under {}: {}; per unit strain, sample {}:",
        f.load, f.strain, f.sample
    );
    println!(
        "                 bonds   ⟨|f_n|⟩ N   max f/⟨f⟩  in tension  top 10 % share  ⟨|f_t|⟩/⟨|f_n|⟩  σ_load GPa  imbalance"
    );
    print_row("cemented", &f.cemented);
    if let Some(u) = &f.uncemented {
        print_row("uncemented", u);
    }
}

fn print_row(what: &str, s: &ForceStats) {
    println!(
        "  {what:<12} {:>8}   {:>9.4e}   {:>9.3}  {:>9.2} %  {:>14.3}  {:>15.3}  {:>10.4}  {:>9.1e}",
        s.n_bonds,
        s.mean_abs_f_n_n,
        s.max_f_n_over_mean,
        100.0 * s.tension_fraction,
        s.top10_share,
        s.f_t_over_f_n,
        s.load_stress_pa * 1e-9,
        s.max_imbalance
    );
}
