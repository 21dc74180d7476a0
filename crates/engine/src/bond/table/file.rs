//! The file of the shipped slab table (`assets/bond/slab-table.bin`, embedded in the binary),
//! written by `cempack table build --out FILE`.
//!
//! Layout, little-endian: the magic `CEMPKTAB`; u32 format version ([`TABLE_FORMAT_VERSION`]);
//! u32 nodes along β, γ, δ; u32 gap rings, contact rings and Richardson flag of the slab model
//! tabulated; f64 β_max, γ_max, β scale, γ scale of the axes; the gap table's node values
//! ln(k/k^R) (β × γ, β-major), the contact table's (β × δ); u32 CRC-32 of everything before.
//! A table is accepted only if every header field equals this build's constants, so a change
//! of the axes or of the default slab model needs a rebuilt table
//! (tests/engine/bond_table_shipped.rs rebuilds random nodes with the slab and compares).

use super::{
    BETA_SCALE, GAMMA_SCALE, Grid2, N_BETA, N_DELTA, N_GAMMA, TABLE_BETA_MAX, TABLE_GAMMA_MAX,
    TableModel, x_of, y_of,
};
use crate::bond::slab::SlabModel;
use crate::error::{Error, Result};
use std::sync::OnceLock;

/// The shipped table's bytes.
pub static EMBEDDED: &[u8] = include_bytes!("../../../../../assets/bond/slab-table.bin");

/// Version of the table file layout.
pub const TABLE_FORMAT_VERSION: u32 = 1;

const MAGIC: &[u8; 8] = b"CEMPKTAB";
/// Bytes before the node values: magic, 7 u32, 4 f64.
const HEADER: usize = 8 + 7 * 4 + 4 * 8;

/// The header fields this build expects (after the magic), as u32 and f64.
fn expected_header() -> ([u32; 7], [f64; 4]) {
    let slab = SlabModel::default();
    (
        [
            TABLE_FORMAT_VERSION,
            N_BETA as u32,
            N_GAMMA as u32,
            N_DELTA as u32,
            slab.rings as u32,
            slab.contact_rings as u32,
            slab.richardson as u32,
        ],
        [TABLE_BETA_MAX, TABLE_GAMMA_MAX, BETA_SCALE, GAMMA_SCALE],
    )
}

const U32_NAMES: [&str; 7] = [
    "format version",
    "nodes along β",
    "nodes along γ",
    "nodes along δ",
    "slab gap rings",
    "slab contact rings",
    "slab Richardson flag",
];
const F64_NAMES: [&str; 4] = ["β_max", "γ_max", "β scale", "γ scale"];

impl TableModel {
    /// The table file of this table (module docs).
    pub fn to_bytes(&self) -> Vec<u8> {
        let (u, f) = expected_header();
        let mut out = Vec::with_capacity(HEADER + 8 * (N_BETA * (N_GAMMA + N_DELTA)) + 4);
        out.extend_from_slice(MAGIC);
        u.iter()
            .for_each(|v| out.extend_from_slice(&v.to_le_bytes()));
        f.iter()
            .for_each(|v| out.extend_from_slice(&v.to_le_bytes()));
        for v in self.gap.nodes().into_iter().chain(self.contact.nodes()) {
            out.extend_from_slice(&v.to_le_bytes());
        }
        let crc = crc32fast::hash(&out);
        out.extend_from_slice(&crc.to_le_bytes());
        out
    }

    /// Decode and check a table file; `name` names it in errors (one line each: bad magic,
    /// wrong size, checksum mismatch, a header field that differs from this build's, a
    /// non-finite value).
    pub fn from_bytes(bytes: &[u8], name: &str) -> Result<TableModel> {
        let bad = |why: String| Error::Format {
            place: name.to_string(),
            why,
        };
        let n_values = N_BETA * (N_GAMMA + N_DELTA);
        if bytes.len() < HEADER + 4 || &bytes[..8] != MAGIC {
            return Err(bad(
                "not a cempack slab table (bad magic or too short)".into()
            ));
        }
        let (body, tail) = bytes.split_at(bytes.len() - 4);
        let stored = u32::from_le_bytes(tail.try_into().expect("4 bytes"));
        let computed = crc32fast::hash(body);
        if stored != computed {
            return Err(bad(format!(
                "checksum mismatch (stored {stored:08x}, computed {computed:08x}): the file is \
                 corrupt; rebuild it with `cempack table build --out FILE`"
            )));
        }
        let u32_at = |k: usize| u32::from_le_bytes(body[8 + 4 * k..12 + 4 * k].try_into().unwrap());
        let f64_at = |off: usize| f64::from_le_bytes(body[off..off + 8].try_into().unwrap());
        let (eu, ef) = expected_header();
        for (k, (want, what)) in eu.iter().zip(U32_NAMES).enumerate() {
            if u32_at(k) != *want {
                return Err(bad(format!(
                    "{what} is {}, this build expects {want}: rebuild the table",
                    u32_at(k)
                )));
            }
        }
        for (k, (want, what)) in ef.iter().zip(F64_NAMES).enumerate() {
            let got = f64_at(8 + 7 * 4 + 8 * k);
            if got.to_bits() != want.to_bits() {
                return Err(bad(format!(
                    "{what} is {got}, this build expects {want}: rebuild the table"
                )));
            }
        }
        if body.len() != HEADER + 8 * n_values {
            return Err(bad(format!(
                "{} bytes of node values, expected {}",
                body.len() - HEADER,
                8 * n_values
            )));
        }
        let values: Vec<f64> = (0..n_values).map(|k| f64_at(HEADER + 8 * k)).collect();
        if let Some(k) = values.iter().position(|v| !v.is_finite()) {
            return Err(bad(format!("node value {k} is not finite")));
        }
        let (g, c) = values.split_at(N_BETA * N_GAMMA);
        Ok(TableModel {
            gap: Grid2::from_nodes(N_BETA, N_GAMMA, 1.0, y_of(TABLE_GAMMA_MAX), g),
            contact: Grid2::from_nodes(N_BETA, N_DELTA, x_of(TABLE_BETA_MAX), 1.0, c),
            slab: OnceLock::new(),
        })
    }

    /// [`TableModel::from_bytes`] of the file at `path`.
    pub fn load(path: &std::path::Path) -> Result<TableModel> {
        let bytes = std::fs::read(path).map_err(|e| Error::io(path.display(), e))?;
        TableModel::from_bytes(&bytes, &path.display().to_string())
    }
}
