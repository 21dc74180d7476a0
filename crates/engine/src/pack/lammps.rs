//! Import of LAMMPS text dumps (`dump custom` / `write_dump`) of a periodic sphere pack.
//!
//! Read: the last snapshot of the file; `ITEM: BOX BOUNDS pp pp pp` with three `lo hi` lines;
//! `ITEM: ATOMS` with columns `id`, positions (`x y z`, or unwrapped `xu yu zu`, or scaled
//! `xs ys zs`), and `radius` (or `diameter`), in any order, with any extra columns. Lengths
//! are taken to be metres (LAMMPS `units si`); only the grain radius R in [`PackMeta`] and
//! the pressure depend on that.
//!
//! Refused, with a message naming the problem: non-periodic boundaries, triclinic or
//! non-cubic boxes, unequal radii, missing columns, duplicate ids, unparsable numbers.
//!
//! Contact forces are not in a dump: each overlapping pair (h = 2R − |r| > 0) becomes a
//! contact with the Hertz normal force F_N = (Ẽ_g √d / 3) h^{3/2} (docs/dem.md), which in
//! internal units (R = Ẽ_g = 1, d = 2) is F_N = (√2/3) h^{3/2}; the tangential force is
//! set to zero (unknown), which matters only for the Reuss bound.

use super::{Pack, PackMeta};
use crate::error::{Error, Result};
use crate::material::Grain;

/// What a dump does not say: material, friction and seed of the assembly.
#[derive(Clone, Debug, PartialEq)]
pub struct ImportOptions {
    /// Grain material (sets Ẽ_g, hence the pressure in Pa); default glass.
    pub grain: Grain,
    /// Friction coefficient during and after assembly; default 0.3 (the paper's μ).
    pub friction: f64,
    /// RNG seed of the run, 0 if unknown.
    pub seed: u64,
}

impl Default for ImportOptions {
    fn default() -> Self {
        ImportOptions {
            grain: Grain::GLASS,
            friction: 0.3,
            seed: 0,
        }
    }
}

/// Relative tolerance on equal box sides and equal radii (dumps print 10+ digits).
const REL_TOL: f64 = 1e-8;

/// Parse the dump `text` (named `place` in errors) into a validated pack.
pub fn import(text: &str, place: &str, opts: &ImportOptions) -> Result<Pack> {
    // Last snapshot: from the last "ITEM: TIMESTEP" (or the whole text if there is none).
    let start = text.rfind("ITEM: TIMESTEP").unwrap_or(0);
    let line0 = text[..start].matches('\n').count();
    let mut lines = text[start..]
        .lines()
        .enumerate()
        .map(|(k, l)| (line0 + k + 1, l));
    let at = |line: usize, why: String| Error::format(format!("{place}:{line}"), why);

    let mut n_atoms: Option<usize> = None;
    let mut bounds: Option<[(f64, f64); 3]> = None;
    let mut atoms: Option<Atoms> = None;
    while let Some((ln, line)) = lines.next() {
        let Some(item) = line.trim().strip_prefix("ITEM:") else {
            continue;
        };
        let item = item.trim();
        if item.starts_with("NUMBER OF ATOMS") {
            let (ln2, l) = lines
                .next()
                .ok_or_else(|| at(ln, "truncated after NUMBER OF ATOMS".into()))?;
            n_atoms = Some(
                l.trim()
                    .parse()
                    .map_err(|_| at(ln2, format!("bad atom count {:?}", l.trim())))?,
            );
        } else if let Some(rest) = item.strip_prefix("BOX BOUNDS") {
            bounds = Some(parse_box(rest, ln, &mut lines, &at)?);
        } else if let Some(cols) = item.strip_prefix("ATOMS") {
            let n = n_atoms.ok_or_else(|| at(ln, "ATOMS before NUMBER OF ATOMS".into()))?;
            let b = bounds.ok_or_else(|| at(ln, "ATOMS before BOX BOUNDS".into()))?;
            let rest = text.len() - start;
            atoms = Some(parse_atoms(cols, n, b, ln, rest, &mut lines, &at)?);
            break;
        }
    }
    let (Some(b), Some((ids, xs, radii))) = (bounds, atoms) else {
        return Err(Error::format(
            place,
            "no complete snapshot (needs NUMBER OF ATOMS, BOX BOUNDS and ATOMS)",
        ));
    };
    build_pack(b, ids, xs, radii, place, opts)
}

type Lines<'a> = dyn Iterator<Item = (usize, &'a str)> + 'a;

fn parse_box<'a>(
    rest: &str,
    ln: usize,
    lines: &mut Lines<'a>,
    at: &dyn Fn(usize, String) -> Error,
) -> Result<[(f64, f64); 3]> {
    let flags: Vec<&str> = rest.split_whitespace().collect();
    if flags
        .iter()
        .any(|f| matches!(*f, "xy" | "xz" | "yz" | "abc"))
    {
        return Err(at(
            ln,
            "triclinic box: the engine models cubic cells only".into(),
        ));
    }
    if flags.len() != 3 || flags.iter().any(|f| *f != "pp") {
        return Err(at(
            ln,
            format!(
                "boundaries {:?} are not periodic (need `pp pp pp`): the engine models periodic cells only",
                flags.join(" ")
            ),
        ));
    }
    let mut b = [(0.0, 0.0); 3];
    for (k, bk) in b.iter_mut().enumerate() {
        let (lk, l) = lines
            .next()
            .ok_or_else(|| at(ln, "truncated box bounds".into()))?;
        let v: Vec<f64> = l
            .split_whitespace()
            .map(|t| t.parse::<f64>())
            .collect::<std::result::Result<_, _>>()
            .map_err(|_| at(lk, format!("bad box bounds line {:?}", l.trim())))?;
        if v.len() != 2 || !v.iter().all(|x| x.is_finite()) || v[1] <= v[0] {
            return Err(at(
                lk,
                format!("bad bounds for axis {} (need `lo hi`, lo < hi)", k + 1),
            ));
        }
        *bk = (v[0], v[1]);
    }
    let s: Vec<f64> = b.iter().map(|(lo, hi)| hi - lo).collect();
    if (s[0] - s[1]).abs() > REL_TOL * s[0] || (s[0] - s[2]).abs() > REL_TOL * s[0] {
        return Err(at(
            ln,
            format!(
                "box {} × {} × {} is not cubic: the engine models cubic cells only",
                s[0], s[1], s[2]
            ),
        ));
    }
    Ok(b)
}

type Atoms = (Vec<u64>, Vec<[f64; 3]>, Vec<f64>);

/// Where the atom lines keep each value: column indices of the `ITEM: ATOMS` header.
struct Columns {
    id: usize,
    /// x, y, z (or xs, ys, zs when `scaled`: fractions of the box).
    pos: [usize; 3],
    scaled: bool,
    /// radius (or diameter when `diameter`).
    rad: usize,
    diameter: bool,
}

/// The [`Columns`] of the header columns `cols` (line `ln`).
fn columns(cols: &[&str], ln: usize, at: &dyn Fn(usize, String) -> Error) -> Result<Columns> {
    let find = |names: &[&str]| {
        names
            .iter()
            .find_map(|nm| cols.iter().position(|c| c == nm))
    };
    let id = find(&["id"]).ok_or_else(|| at(ln, "missing column `id`".into()))?;
    let (pos, scaled) = if let Some(x) = find(&["x", "xu"]) {
        let y = find(&["y", "yu"]).ok_or_else(|| at(ln, "missing column `y`".into()))?;
        let z = find(&["z", "zu"]).ok_or_else(|| at(ln, "missing column `z`".into()))?;
        ([x, y, z], false)
    } else if let Some(x) = find(&["xs"]) {
        let y = find(&["ys"]).ok_or_else(|| at(ln, "missing column `ys`".into()))?;
        let z = find(&["zs"]).ok_or_else(|| at(ln, "missing column `zs`".into()))?;
        ([x, y, z], true)
    } else {
        return Err(at(
            ln,
            "missing position columns (`x y z`, `xu yu zu` or `xs ys zs`)".into(),
        ));
    };
    let (rad, diameter) = match (find(&["radius"]), find(&["diameter"])) {
        (Some(r), _) => (r, false),
        (None, Some(d)) => (d, true),
        _ => return Err(at(ln, "missing column `radius` (or `diameter`)".into())),
    };
    Ok(Columns {
        id,
        pos,
        scaled,
        rad,
        diameter,
    })
}

fn parse_atoms<'a>(
    cols: &str,
    n: usize,
    b: [(f64, f64); 3],
    ln: usize,
    rest_bytes: usize,
    lines: &mut Lines<'a>,
    at: &dyn Fn(usize, String) -> Error,
) -> Result<Atoms> {
    let cols: Vec<&str> = cols.split_whitespace().collect();
    let Columns {
        id,
        pos,
        scaled,
        rad,
        diameter,
    } = columns(&cols, ln, at)?;
    if n > 100_000_000 {
        return Err(at(ln, format!("implausible atom count {n}")));
    }
    // Reserve for what the header announces only as far as the text can hold it (an atom
    // line has at least two bytes per column): a header claiming 10⁸ atoms in a short file
    // must not reserve gigabytes before the truncation is found.
    let cap = n.min(rest_bytes / (2 * cols.len()).max(1));
    let mut ids = Vec::with_capacity(cap);
    let mut xs = Vec::with_capacity(cap);
    let mut radii = Vec::with_capacity(cap);
    let mut toks: Vec<&str> = Vec::with_capacity(cols.len());
    for k in 0..n {
        let (lk, l) = lines
            .next()
            .ok_or_else(|| at(ln, format!("truncated: {k} of {n} atom lines")))?;
        toks.clear();
        toks.extend(l.split_whitespace());
        if toks.len() < cols.len() {
            return Err(at(
                lk,
                format!("{} values for {} columns", toks.len(), cols.len()),
            ));
        }
        let num = |c: usize| -> Result<f64> {
            toks[c]
                .parse::<f64>()
                .ok()
                .filter(|x| x.is_finite())
                .ok_or_else(|| {
                    at(
                        lk,
                        format!("column `{}`: bad number {:?}", cols[c], toks[c]),
                    )
                })
        };
        ids.push(
            toks[id]
                .parse::<u64>()
                .map_err(|_| at(lk, format!("bad id {:?}", toks[id])))?,
        );
        let mut p = [0.0; 3];
        for a in 0..3 {
            let v = num(pos[a])?;
            p[a] = if scaled {
                b[a].0 + v * (b[a].1 - b[a].0)
            } else {
                v
            };
        }
        xs.push(p);
        radii.push(if diameter { 0.5 * num(rad)? } else { num(rad)? });
    }
    Ok((ids, xs, radii))
}

fn build_pack(
    b: [(f64, f64); 3],
    ids: Vec<u64>,
    xs: Vec<[f64; 3]>,
    radii: Vec<f64>,
    place: &str,
    opts: &ImportOptions,
) -> Result<Pack> {
    let bad = |why: String| Error::format(place, why);
    if xs.len() < 2 {
        return Err(bad(format!("{} atoms: a pack needs at least 2", xs.len())));
    }
    let (rmin, rmax) = radii
        .iter()
        .fold((f64::INFINITY, 0.0f64), |(a, c), &r| (a.min(r), c.max(r)));
    if rmin <= 0.0 {
        return Err(bad(format!("radius {rmin} ≤ 0")));
    }
    if rmax - rmin > REL_TOL * rmax {
        return Err(bad(format!(
            "unequal radii ({rmin:e} to {rmax:e}): the engine models identical spheres only (polydisperse packs are not supported)"
        )));
    }
    let r = radii[0];
    let mut order: Vec<usize> = (0..ids.len()).collect();
    order.sort_by_key(|&k| ids[k]);
    if let Some(w) = order.windows(2).find(|w| ids[w[0]] == ids[w[1]]) {
        return Err(bad(format!("duplicate atom id {}", ids[w[0]])));
    }
    let cell = (b[0].1 - b[0].0) / r;
    let positions: Vec<[f64; 3]> = order
        .iter()
        .map(|&k| std::array::from_fn(|a| wrap((xs[k][a] - b[a].0) / r, cell)))
        .collect();
    let mut pack = Pack {
        cell,
        positions,
        contacts: Vec::new(),
        meta: PackMeta {
            protocol: "lammps".into(),
            pressure_pa: 0.0,
            radius_m: r,
            grain: opts.grain,
            friction_assembly: opts.friction,
            friction_final: opts.friction,
            seed: opts.seed,
            generator: "LAMMPS text dump (cempack import)".into(),
            // The file name only, so that the same dump imports to the same bytes from any
            // directory.
            source: std::path::Path::new(place)
                .file_name()
                .map_or(place.to_string(), |f| f.to_string_lossy().into_owned()),
        },
    };
    let sorted_ids: Vec<u64> = order.iter().map(|&k| ids[k]).collect();
    let explain = |p: super::Problem| {
        let mut why = p.why;
        for &g in &p.grains {
            let x = xs[order[g]];
            if let Some(a) = (0..3).find(|&a| !(b[a].0..b[a].1).contains(&x[a])) {
                why += &format!(
                    "; atom {} lies outside the box on {} ({} not in [{}, {}))",
                    sorted_ids[g],
                    ["x", "y", "z"][a],
                    x[a],
                    b[a].0,
                    b[a].1
                );
            }
        }
        if let Some(h) = super::size_hint(pack.solid_fraction()) {
            why += &format!("; {h}");
        }
        bad(why)
    };
    super::check_named(&pack, super::GrainNames::Ids(&sorted_ids)).map_err(explain)?;
    pack.contacts = super::hertz_contacts(&pack).map_err(|e| bad(e.to_string()))?;
    pack.meta.pressure_pa = pack.meta.scales().modulus_pa(pack.pressure());
    super::check_named(&pack, super::GrainNames::Ids(&sorted_ids)).map_err(|p| bad(p.why))?;
    Ok(pack)
}

/// `x` wrapped into [0, l).
fn wrap(x: f64, l: f64) -> f64 {
    let w = x.rem_euclid(l);
    if w >= l { 0.0 } else { w }
}
