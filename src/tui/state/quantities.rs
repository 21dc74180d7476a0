//! The results panel as a table of quantities: each cell names its catalogue entry, the
//! field of the engine's [`Report`] it shows and the unit it is printed in. The panel draws
//! this table, the `v` cursor walks it and the explain pane (`i`) explains its cells, so
//! every number on screen has a catalogue entry and is a field of the report.

use crate::scenario::{Report, SampleValues, Warning};
use crate::tui::state::action::{Action, Step};

/// Reads one field from a sample's values (the report's means, or one sample's), in the
/// report's unit.
pub type Get = fn(&SampleValues) -> Option<f64>;

/// One value as shown: the number and, when several samples were averaged, their standard
/// deviation (same unit as the value).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Val {
    pub v: f64,
    pub std: Option<f64>,
}

impl Val {
    /// A single value without spread.
    pub fn one(v: f64) -> Val {
        Val { v, std: None }
    }

    /// True when report `r` has a finite value of the field `get` reads.
    pub fn defined(r: &Report, get: Get) -> bool {
        get(&r.values).is_some_and(f64::is_finite)
    }

    /// The field `get` reads from report `r`, with its spread over the samples when
    /// several were averaged ([`Report::stat`]); `None` when undefined or not finite.
    pub fn of(r: &Report, get: Get) -> Option<Val> {
        get(&r.values).filter(|v| v.is_finite()).map(|v| Val {
            v,
            std: r.stat(get).map(|s| s.std),
        })
    }
}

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
    /// When the cell is on screen.
    pub shown: Shown,
}

/// When a results cell is on screen.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Shown {
    Always,
    /// Left out of its row while no outcome has its value (a reference computed only
    /// where it applies, such as the union saturation of overlapping bridges).
    WhenComputed,
    /// Only while the c0 control is selected, and computed only then: the c0 ratio costs
    /// two more solves per level ([`App::c0_ratio_shown`](crate::tui::state::app::App::c0_ratio_shown)).
    WithC0,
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
        shown: Shown::Always,
    }
}

const fn ratio(label: &'static str, id: &'static str, a: Get, b: Get) -> Quantity {
    Quantity {
        label,
        id,
        value: Value::Ratio(a, b),
        unit: "",
        after: "",
        shown: Shown::Always,
    }
}

const fn then(mut q: Quantity, after: &'static str) -> Quantity {
    q.after = after;
    q
}

const fn optional(mut q: Quantity) -> Quantity {
    q.shown = Shown::WhenComputed;
    q
}

const fn with_c0(mut q: Quantity) -> Quantity {
    q.shown = Shown::WithC0;
    q
}

/// The row of the c0 ratio K₁/K₀, G₁/G₀ (the last row: hiding it moves no other row).
pub const C0_ROW: usize = ROWS.len() - 1;

/// The rows of numbers under the pack line, in panel order.
pub const ROWS: &[&[Quantity]] = &[
    &[
        one("z", "z", |v| Some(v.network.z), 1.0, ""),
        then(
            one("z*", "z_star", |v| Some(v.network.z_star), 1.0, ""),
            "(bonds)",
        ),
    ],
    &[
        one("x1", "x1", |v| Some(v.network.x1), 1.0, ""),
        one("S", "saturation", |v| Some(v.network.saturation), 1.0, ""),
        optional(one(
            "S∪",
            "saturation_union",
            |v| v.saturation_union,
            1.0,
            "",
        )),
    ],
    &[
        one(
            "⟨kn⟩",
            "kn_mean_egr",
            |v| Some(v.network.kn_mean_egr),
            1.0,
            "ẼgR",
        ),
        then(
            one(
                "⟨kt⟩",
                "kt_mean_egr",
                |v| Some(v.network.kt_mean_egr),
                1.0,
                "ẼgR",
            ),
            "ẼgR",
        ),
    ],
    &[
        one("K", "bulk_pa", |v| v.bulk_pa, MPA, "MPa"),
        then(one("G", "shear_pa", |v| v.shear_pa, MPA, "MPa"), "MPa"),
    ],
    &[
        one(
            "K_u",
            "bulk_uncemented_pa",
            |v| v.bulk_uncemented_pa,
            MPA,
            "MPa",
        ),
        then(
            one(
                "G_u",
                "shear_uncemented_pa",
                |v| v.shear_uncemented_pa,
                MPA,
                "MPa",
            ),
            "MPa (uncemented)",
        ),
    ],
    &[
        ratio(
            "K/K_u",
            "k_over_k0",
            |v| v.bulk_pa,
            |v| v.bulk_uncemented_pa,
        ),
        ratio(
            "G/G_u",
            "g_over_g0",
            |v| v.shear_pa,
            |v| v.shear_uncemented_pa,
        ),
        ratio("G/K", "g_over_k", |v| v.shear_pa, |v| v.bulk_pa),
    ],
    &[
        one("Vp", "vp_m_s", |v| v.vp_m_s, 1.0, "m/s"),
        then(one("Vs", "vs_m_s", |v| v.vs_m_s, 1.0, "m/s"), "m/s  "),
        one("ν*", "poisson", |v| v.poisson, 1.0, ""),
    ],
    &[
        ratio("K/Kᵛ", "k_over_kv", |v| v.bulk_pa, |v| v.bulk_voigt_pa),
        ratio("G/Gᵛ", "g_over_gv", |v| v.shear_pa, |v| v.shear_voigt_pa),
        ratio("Kᴿ/K", "kr_over_k", |v| v.bulk_reuss_pa, |v| v.bulk_pa),
    ],
    &[
        one("Voigt K", "bulk_voigt_pa", |v| v.bulk_voigt_pa, MPA, "MPa"),
        then(
            one("G", "shear_voigt_pa", |v| v.shear_voigt_pa, MPA, "MPa"),
            "MPa",
        ),
    ],
    &[
        one("DN K", "bulk_dn_pa", |v| v.bulk_dn_pa, MPA, "MPa"),
        then(
            one("G", "shear_dn_pa", |v| v.shear_dn_pa, MPA, "MPa"),
            "MPa",
        ),
    ],
    // Moduli with c0 = 1 over c0 = 0 on the same network (section 3.4.1, Fig. 9): how
    // much the rolling and pivoting stiffness matters here.
    &[
        with_c0(one("K₁/K₀", "k1_over_k0c", |v| v.k1_over_k0c, 1.0, "")),
        with_c0(then(
            one("G₁/G₀", "g1_over_g0c", |v| v.g1_over_g0c, 1.0, ""),
            "(c0 1 vs 0)",
        )),
    ],
];

/// The cell at (row, column), clamped to the table.
pub fn cell(row: usize, col: usize) -> (usize, usize, &'static Quantity) {
    let r = row.min(ROWS.len() - 1);
    let c = col.min(ROWS[r].len() - 1);
    (r, c, &ROWS[r][c])
}

impl Quantity {
    /// The value in one report, in the printed unit (ratios need both parts and a
    /// non-zero denominator; the spread of a ratio is not shown).
    pub fn of(&self, r: &Report) -> Option<Val> {
        match self.value {
            Value::One(get, scale) => Val::of(r, get).map(|v| Val {
                v: v.v / scale,
                std: v.std.map(|s| s / scale),
            }),
            Value::Ratio(a, b) => match (Val::of(r, a), Val::of(r, b)) {
                (Some(x), Some(y)) if y.v != 0.0 => Some(Val::one(x.v / y.v)),
                _ => None,
            },
        }
    }

    /// True when the report holds every value this cell needs.
    pub fn present(&self, r: &Report) -> bool {
        match self.value {
            Value::One(get, _) => Val::defined(r, get),
            Value::Ratio(a, b) => Val::defined(r, a) && Val::defined(r, b),
        }
    }

    /// The warnings of report `r` that concern this cell's value (its rule of validity,
    /// [`crate::scenario::validity`]).
    pub fn warnings<'a>(&self, r: &'a Report) -> impl Iterator<Item = &'a Warning> {
        let id = self.id;
        r.warnings
            .iter()
            .filter(move |w| w.quantities.contains(&id))
    }
}

/// The cell `d` (±1) steps from (row, column) in reading order, staying at either end;
/// the cells in `absent` (optional cells not shown) are passed over.
fn neighbour(r: usize, c: usize, d: i64, absent: &[(usize, usize)]) -> (usize, usize) {
    let order: Vec<(usize, usize)> = ROWS
        .iter()
        .enumerate()
        .flat_map(|(r, row)| (0..row.len()).map(move |c| (r, c)))
        .filter(|x| !absent.contains(x))
        .collect();
    let (r, c, _) = cell(r, c);
    let i = order.iter().position(|x| *x == (r, c)).unwrap_or(0) as i64;
    order[(i + d).clamp(0, order.len() as i64 - 1) as usize]
}

/// Move the results cursor for `action` while the results have the focus: ↑/↓ the
/// previous / next cell in reading order, ←/→ cells of the row, Esc back to the controls. True when the action was the cursor's.
/// `absent`: the optional cells not shown (the cursor passes over them).
pub fn steer(
    cursor: &mut Option<(usize, usize)>,
    action: &Action,
    absent: &[(usize, usize)],
) -> bool {
    let Some((r, c)) = *cursor else {
        return false;
    };
    let (r, c) = match action {
        // ↑/↓ walk every cell in reading order (no row's cell is skipped).
        Action::SelectPrev => neighbour(r, c, -1, absent),
        Action::SelectNext => neighbour(r, c, 1, absent),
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
    if !absent.contains(&(r, c)) {
        *cursor = Some((r, c));
    }
    true
}
