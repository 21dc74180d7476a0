//! The native pack format (`.cpk`): versioned, checksummed, little-endian binary.
//!
//! # Byte layout (version 1)
//!
//! | offset | size | field |
//! |---|---|---|
//! | 0 | 8 | magic `b"CEMPACK\0"` |
//! | 8 | 4 | `u32` format version, = [`VERSION`] |
//! | 12 | 4 | `u32` flags, must be 0 (reserved) |
//! | 16 | 4 | `u32` N, number of grains (≤ [`MAX_GRAINS`]) |
//! | 20 | 4 | `u32` C, number of contacts (≤ [`MAX_CONTACTS_PER_GRAIN`] · N) |
//! | 24 | 4 | `u32` M, length of the metadata (≤ [`MAX_META`]) |
//! | 28 | 8 | `f64` cell side L, in R |
//! | 36 | M | [`PackMeta`] as UTF-8 JSON |
//! | 36+M | 24 N | positions: N × 3 `f64` (x, y, z in R, each in [0, L)) |
//! | 36+M+24N | 40 C | contacts: `u32` i, `u32` j (i < j), `f64` F_N, 3 `f64` F_T (Ẽ_g R²) |
//! | 36+M+24N+40C | 4 | `u32` CRC-32 (IEEE, `crc32fast`) of every preceding byte |
//!
//! The size is checked against the header (with overflow-checked arithmetic) before anything
//! is allocated, so a corrupt header cannot request a huge allocation. After the checksum,
//! [`decode`] validates the physics ([`super::validate`]): finite numbers, positions in the
//! cell, contact indices in range, no overlap above [`super::MAX_OVERLAP`].
//!
//! Positions are kept in `f64`: a 4000-grain cell is ~34 R wide and overlaps are ~5·10⁻⁴ R,
//! so `f32` (relative 6·10⁻⁸, i.e. 2·10⁻⁶ R) would perturb overlaps and Hertz radii by ~1 %.
//! A 4000-grain pack with ~8700 contacts takes ~0.45 MB.

use super::{Contact, Pack, PackMeta};
use crate::error::{Error, Result};

/// File magic.
pub const MAGIC: &[u8; 8] = b"CEMPACK\0";
/// Current format version.
pub const VERSION: u32 = 1;
/// Largest grain count a file may declare.
pub const MAX_GRAINS: u32 = 10_000_000;
/// Largest mean number of contacts per grain a file may declare (a sphere has at most 12).
pub const MAX_CONTACTS_PER_GRAIN: u32 = 12;
/// Largest metadata block, bytes.
pub const MAX_META: u32 = 1 << 20;

const HEADER: usize = 36;
const POS_BYTES: usize = 24;
const CONTACT_BYTES: usize = 40;

/// Encode `pack` (not validated here; [`super::save`] validates first).
pub fn encode(pack: &Pack) -> Result<Vec<u8>> {
    let meta = serde_json::to_vec(&pack.meta)
        .map_err(|e| Error::Numerical(format!("pack metadata cannot be written: {e}")))?;
    let n = u32::try_from(pack.n()).ok().filter(|&n| n <= MAX_GRAINS);
    let c = u32::try_from(pack.contacts.len()).ok();
    let (Some(n), Some(c)) = (n, c) else {
        return Err(Error::Numerical(
            "pack too large for the native format".into(),
        ));
    };
    let mut out = Vec::with_capacity(
        HEADER + meta.len() + POS_BYTES * pack.n() + CONTACT_BYTES * pack.contacts.len() + 4,
    );
    out.extend_from_slice(MAGIC);
    out.extend_from_slice(&VERSION.to_le_bytes());
    out.extend_from_slice(&0u32.to_le_bytes());
    out.extend_from_slice(&n.to_le_bytes());
    out.extend_from_slice(&c.to_le_bytes());
    out.extend_from_slice(&(meta.len() as u32).to_le_bytes());
    out.extend_from_slice(&pack.cell.to_le_bytes());
    out.extend_from_slice(&meta);
    for p in &pack.positions {
        for x in p {
            out.extend_from_slice(&x.to_le_bytes());
        }
    }
    for k in &pack.contacts {
        out.extend_from_slice(&k.i.to_le_bytes());
        out.extend_from_slice(&k.j.to_le_bytes());
        out.extend_from_slice(&k.f_n.to_le_bytes());
        for x in k.f_t {
            out.extend_from_slice(&x.to_le_bytes());
        }
    }
    let crc = crc32fast::hash(&out);
    out.extend_from_slice(&crc.to_le_bytes());
    Ok(out)
}

/// Whether `bytes` start with the native magic.
pub fn is_native(bytes: &[u8]) -> bool {
    bytes.len() >= MAGIC.len() && &bytes[..MAGIC.len()] == MAGIC
}

/// The header of a native pack checked (magic, version, flags, plausible sizes that add up
/// to the file's length, checksum): its grain, contact and metadata byte counts.
fn check_header(bytes: &[u8], place: &str) -> Result<(u32, u32, u32)> {
    let bad = |why: String| Error::format(place, why);
    if !is_native(bytes) {
        return Err(bad("not a cempack pack (bad magic)".into()));
    }
    if bytes.len() < HEADER + 4 {
        return Err(bad(format!(
            "truncated: {} bytes, header needs {}",
            bytes.len(),
            HEADER + 4
        )));
    }
    let u32_at = |o: usize| u32::from_le_bytes(bytes[o..o + 4].try_into().expect("4 bytes"));
    let version = u32_at(8);
    if version != VERSION {
        return Err(bad(format!(
            "format version {version} is not supported (this build reads version {VERSION})"
        )));
    }
    if u32_at(12) != 0 {
        return Err(bad(format!("unknown flags {:#x} in header", u32_at(12))));
    }
    let (n, c, m) = (u32_at(16), u32_at(20), u32_at(24));
    if n > MAX_GRAINS || c > MAX_CONTACTS_PER_GRAIN.saturating_mul(n) || m > MAX_META {
        return Err(bad(format!(
            "implausible header: {n} grains, {c} contacts, {m} metadata bytes"
        )));
    }
    let expected = (n as usize)
        .checked_mul(POS_BYTES)
        .and_then(|p| (c as usize).checked_mul(CONTACT_BYTES).map(|q| (p, q)))
        .and_then(|(p, q)| p.checked_add(q))
        .and_then(|s| s.checked_add(HEADER + m as usize + 4));
    match expected {
        Some(e) if e == bytes.len() => {}
        Some(e) if e > bytes.len() => {
            return Err(bad(format!(
                "truncated: {} bytes, the header announces {e}",
                bytes.len()
            )));
        }
        Some(e) => {
            return Err(bad(format!(
                "{} bytes, the header announces {e} (trailing data)",
                bytes.len()
            )));
        }
        None => return Err(bad("header sizes overflow".into())),
    }
    let body = bytes.len() - 4;
    let stored = u32_at(body);
    let crc = crc32fast::hash(&bytes[..body]);
    if crc != stored {
        return Err(bad(format!(
            "checksum mismatch (stored {stored:#010x}, computed {crc:#010x}): file corrupted"
        )));
    }
    Ok((n, c, m))
}

/// Decode and validate a native pack; `place` names the source in errors (e.g. the path).
pub fn decode_from(bytes: &[u8], place: &str) -> Result<Pack> {
    let bad = |why: String| Error::format(place, why);
    let (n, c, m) = check_header(bytes, place)?;
    let u32_at = |o: usize| u32::from_le_bytes(bytes[o..o + 4].try_into().expect("4 bytes"));
    let f64_at = |o: usize| f64::from_le_bytes(bytes[o..o + 8].try_into().expect("8 bytes"));
    let cell = f64_at(28);
    let meta_end = HEADER + m as usize;
    let meta: PackMeta = serde_json::from_slice(&bytes[HEADER..meta_end])
        .map_err(|e| bad(format!("metadata: {e}")))?;
    check_meta(&meta).map_err(|why| bad(format!("metadata: {why}")))?;
    let mut o = meta_end;
    let mut positions = Vec::with_capacity(n as usize);
    for _ in 0..n {
        positions.push([f64_at(o), f64_at(o + 8), f64_at(o + 16)]);
        o += POS_BYTES;
    }
    let mut contacts = Vec::with_capacity(c as usize);
    for _ in 0..c {
        contacts.push(Contact {
            i: u32_at(o),
            j: u32_at(o + 4),
            f_n: f64_at(o + 8),
            f_t: [f64_at(o + 16), f64_at(o + 24), f64_at(o + 32)],
        });
        o += CONTACT_BYTES;
    }
    let pack = Pack {
        cell,
        positions,
        contacts,
        meta,
    };
    super::check(&pack).map_err(bad)?;
    Ok(pack)
}

/// The physical scales of a pack must be usable: a positive finite radius, a finite
/// pressure ≥ 0, finite frictions ≥ 0, and a valid grain material.
fn check_meta(m: &PackMeta) -> std::result::Result<(), String> {
    if !(m.radius_m.is_finite() && m.radius_m > 0.0) {
        return Err(format!(
            "grain radius {} m must be finite and > 0",
            m.radius_m
        ));
    }
    if !(m.pressure_pa.is_finite() && m.pressure_pa >= 0.0) {
        return Err(format!(
            "pressure {} Pa must be finite and ≥ 0",
            m.pressure_pa
        ));
    }
    for (name, f) in [
        ("friction_assembly", m.friction_assembly),
        ("friction_final", m.friction_final),
    ] {
        if !(f.is_finite() && f >= 0.0) {
            return Err(format!("{name} = {f} must be finite and ≥ 0"));
        }
    }
    m.grain.validate().map_err(|e| e.to_string())
}

/// Decode and validate a native pack held in memory.
pub fn decode(bytes: &[u8]) -> Result<Pack> {
    decode_from(bytes, "pack")
}
