//! The results panel as a table of quantities: each cell names its catalogue entry, how to
//! read it from an outcome's [`Numbers`] and the unit it is printed in. The panel draws
//! this table, the `v` cursor walks it and the explain pane (`i`) explains its cells, so
//! every number on screen has a catalogue entry.

use crate::tui::state::action::{Action, Step};
use crate::tui::worker::compute::{Numbers, Val};

/// Reads one number from an outcome.
pub type Get = fn(&Numbers) -> Option<Val>;

/// How a cell's value is obtained.
#[derive(Clone, Copy, Debug)]
pub enum Value {
    /// A number, printed divided by `scale` (1e6: Pa → MPa).
    One(Get, f64),
    /// The ratio a / b of two numbers of the same outcome (never across scenarios).
    Ratio(Get, Get),
}

/// One cell of the results panel.
#[derive(Clone, Copy, Debug)]
pub struct Quantity {
    /// Label on screen.
    pub label: &'static str,
    /// Id of its entry in [`crate::catalogue`].
    pub id: &'static str,
    pub value: Value,
    /// Unit of the printed value ("" when dimensionless).
    pub unit: &'static str,
    /// Text printed after the cell (a unit shared by the cells before it).
    pub after: &'static str,
}

const MPA: f64 = 1e6;

const fn one(
    label: &'static str,
    id: &'static str,
    get: Get,
    scale: f64,
    unit: &'static str,
) -> Quantity {
    Quantity {
        label,
        id,
        value: Value::One(get, scale),
        unit,
        after: "",
    }
}

const fn ratio(label: &'static str, id: &'static str, a: Get, b: Get) -> Quantity {
    Quantity {
        label,
        id,
        value: Value::Ratio(a, b),
        unit: "",
        after: "",
    }
}

const fn then(mut q: Quantity, after: &'static str) -> Quantity {
    q.after = after;
    q
}

/// The rows of numbers under the pack line, in panel order.
pub const ROWS: &[&[Quantity]] = &[
    &[
        one("z", "z", |n| n.z, 1.0, ""),
        then(one("z*", "z_star", |n| n.z_star, 1.0, ""), "(bonds)"),
    ],
    &[
        one("x1", "x1", |n| n.x1, 1.0, ""),
        one("S", "saturation", |n| n.saturation, 1.0, ""),
    ],
    &[
        one("⟨kn⟩", "kn_mean_egr", |n| n.kn_mean, 1.0, "ẼgR"),
        then(one("⟨kt⟩", "kt_mean_egr", |n| n.kt_mean, 1.0, "ẼgR"), "ẼgR"),
    ],
    &[
        one("K", "bulk_pa", |n| n.bulk_pa, MPA, "MPa"),
        then(one("G", "shear_pa", |n| n.shear_pa, MPA, "MPa"), "MPa"),
    ],
    &[
        ratio("K/K0", "k_over_k0", |n| n.bulk_pa, |n| n.bulk0_pa),
        ratio("G/G0", "g_over_g0", |n| n.shear_pa, |n| n.shear0_pa),
        ratio("G/K", "g_over_k", |n| n.shear_pa, |n| n.bulk_pa),
    ],
    &[
        one("Vp", "vp_m_s", |n| n.vp_m_s, 1.0, "m/s"),
        then(one("Vs", "vs_m_s", |n| n.vs_m_s, 1.0, "m/s"), "m/s  "),
        one("ν*", "poisson", |n| n.poisson, 1.0, ""),
    ],
    &[
        ratio("K/Kᵛ", "k_over_kv", |n| n.bulk_pa, |n| n.bulk_voigt_pa),
        ratio("G/Gᵛ", "g_over_gv", |n| n.shear_pa, |n| n.shear_voigt_pa),
        ratio("Kᴿ/K", "kr_over_k", |n| n.bulk_reuss_pa, |n| n.bulk_pa),
    ],
    &[
        one("Voigt K", "bulk_voigt_pa", |n| n.bulk_voigt_pa, MPA, "MPa"),
        then(
            one("G", "shear_voigt_pa", |n| n.shear_voigt_pa, MPA, "MPa"),
            "MPa",
        ),
    ],
    &[
        one("DN K", "bulk_dn_pa", |n| n.bulk_dn_pa, MPA, "MPa"),
        then(
            one("G", "shear_dn_pa", |n| n.shear_dn_pa, MPA, "MPa"),
            "MPa",
        ),
    ],
];

/// The cell at (row, column), clamped to the table.
pub fn cell(row: usize, col: usize) -> (usize, usize, &'static Quantity) {
    let r = row.min(ROWS.len() - 1);
    let c = col.min(ROWS[r].len() - 1);
    (r, c, &ROWS[r][c])
}

impl Quantity {
    /// The value in one outcome's numbers, in the printed unit (ratios need both parts
    /// and a non-zero denominator; the spread of a ratio is not shown).
    pub fn of(&self, n: &Numbers) -> Option<Val> {
        match self.value {
            Value::One(get, scale) => get(n).map(|v| Val {
                v: v.v / scale,
                std: v.std.map(|s| s / scale),
            }),
            Value::Ratio(a, b) => match (a(n), b(n)) {
                (Some(x), Some(y)) if y.v != 0.0 => Some(Val::one(x.v / y.v)),
                _ => None,
            },
        }
    }

    /// True when the outcome holds every number this cell needs.
    pub fn present(&self, n: &Numbers) -> bool {
        match self.value {
            Value::One(get, _) => get(n).is_some(),
            Value::Ratio(a, b) => a(n).is_some() && b(n).is_some(),
        }
    }

    /// True for the Dvorkin-Nur cells (validity: [`crate::tui::worker::validity::dvorkin_nur`]).
    pub fn is_dvorkin_nur(&self) -> bool {
        self.id.contains("_dn")
    }
}

/// Move the results cursor for `action` while the results have the focus: ↑/↓ rows,
/// ←/→ cells, Esc back to the controls. True when the action was the cursor's.
pub fn steer(cursor: &mut Option<(usize, usize)>, action: &Action) -> bool {
    let Some((r, c)) = *cursor else {
        return false;
    };
    let (r, c) = match action {
        Action::SelectPrev => (r.saturating_sub(1), c),
        Action::SelectNext => (r + 1, c),
        Action::Adjust(Step::Fine(d) | Step::Coarse(d)) => {
            (r, (c as i64 + i64::from(*d)).max(0) as usize)
        }
        // The results are read-only: nothing to type or jump to.
        Action::Adjust(_) | Action::BeginEdit => (r, c),
        Action::Cancel => {
            *cursor = None;
            return true;
        }
        _ => return false,
    };
    let (r, c, _) = cell(r, c);
    *cursor = Some((r, c));
    true
}
