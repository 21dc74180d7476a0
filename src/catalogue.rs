//! One catalogue of the reported quantities and the scenario parameters: for each, its id
//! (the JSON key of `cempack solve --json`, or the CLI/preset name of a parameter), the
//! symbol shown on screen, the unit, a one-line definition, the formula, where the paper
//! defines it, and validity notes; parameters also carry their valid range.
//!
//! Everything that names or bounds a value reads it from here: the validator
//! ([`check`], used by `Scenario::validate`), the `--help` text of the scenario flags
//! ([`help`]), CSV headers with units ([`header`]), the terminal application's labels and
//! explain pane, and the generated `docs/quantities.md` ([`markdown`]).

use crate::error::{Error, Result};

/// One quantity or parameter.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Entry {
    /// The JSON key (quantities) or the CLI flag / preset name (parameters).
    pub id: &'static str,
    /// The symbol as shown on screen.
    pub symbol: &'static str,
    /// Unit ("1" for dimensionless).
    pub unit: &'static str,
    /// One-line definition.
    pub definition: &'static str,
    /// How it is computed.
    pub formula: &'static str,
    /// Where the paper defines it (equation, figure, section) or the external source.
    pub reference: &'static str,
    /// Validity notes ("" if none).
    pub validity: &'static str,
    /// Allowed values (parameters only).
    pub range: Option<Range>,
}

/// An interval of allowed values; an infinite end means "unbounded" (values stay finite).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Range {
    pub min: f64,
    pub max: f64,
    pub min_inclusive: bool,
    pub max_inclusive: bool,
}

impl Range {
    /// Whether `v` lies in the range (NaN never does).
    pub fn contains(&self, v: f64) -> bool {
        let lo = if self.min_inclusive {
            v >= self.min
        } else {
            v > self.min
        };
        let hi = if self.max_inclusive {
            v <= self.max
        } else {
            v < self.max
        };
        lo && hi && v.is_finite()
    }
}

impl std::fmt::Display for Range {
    /// Interval notation: `[0, 0.2]`, `(0, 1]`, `[0, ∞)`.
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        let end = |x: f64| {
            if x == f64::INFINITY {
                "∞".to_string()
            } else if x == f64::NEG_INFINITY {
                "-∞".to_string()
            } else {
                number(x)
            }
        };
        let open = if self.min_inclusive { '[' } else { '(' };
        let close = if self.max_inclusive { ']' } else { ')' };
        write!(f, "{open}{}, {}{close}", end(self.min), end(self.max))
    }
}

/// A bound as written in messages: `0.2`, `8`, `1e-10`.
fn number(x: f64) -> String {
    if x != 0.0 && (x.abs() < 1e-3 || x.abs() >= 1e6) {
        format!("{x:e}")
    } else {
        format!("{x}")
    }
}

const fn range(min: f64, max: f64, min_inclusive: bool, max_inclusive: bool) -> Option<Range> {
    Some(Range {
        min,
        max,
        min_inclusive,
        max_inclusive,
    })
}

const INF: f64 = f64::INFINITY;

/// Largest bonding range h0, in d: half the neighbour list's cap
/// ([`crate::pack::neighbors::DEFAULT_CAP`] = 0.4 R = 0.2 d): wider gaps are not candidates.
pub const MAX_H0_D: f64 = crate::pack::neighbors::DEFAULT_CAP / 2.0;

/// Largest coating thickness Δ, in R ([`crate::network::cementation::MAX_DELTA`]).
pub const MAX_DELTA_R: f64 = crate::network::cementation::MAX_DELTA;

/// The paper's initial states are numbered 1 to this (Tables 1, 2).
pub const N_STATES: u8 = 8;

/// The scenario parameters, by CLI flag / preset name.
pub static PARAMETERS: &[Entry] = &[
    Entry {
        id: "alpha",
        symbol: "α",
        unit: "1",
        definition: "bond radius over grain radius, a/R (bridging)",
        formula: "α = a/R",
        reference: "section 2.1, Fig. 1",
        validity: "paper range 0.06–0.6",
        range: range(0.0, 1.0, false, true),
    },
    Entry {
        id: "h0",
        symbol: "h₀",
        unit: "d",
        definition: "bonding range of bridging cementation: pairs with gap h < h0 are bonded",
        formula: "bond if h < h0",
        reference: "section 2.1, Fig. 5",
        validity: "paper range 0–0.1 d; the neighbour list holds gaps up to 0.2 d",
        range: range(0.0, MAX_H0_D, true, true),
    },
    Entry {
        id: "delta",
        symbol: "Δ",
        unit: "R",
        definition: "cement coating thickness on every grain",
        formula: "bond if h < 2Δ; radius from eqs. 14, 15",
        reference: "section 2.1, eqs. 14–15",
        validity: "paper range 0.001–0.055 R",
        range: range(0.0, MAX_DELTA_R, false, true),
    },
    Entry {
        id: "c0",
        symbol: "c₀",
        unit: "1",
        definition: "angular stiffness coefficient",
        formula: "k_r = c0 a² k_n, k_p = c0 a² k_t",
        reference: "eq. 13",
        validity: "paper default 1",
        range: range(0.0, INF, true, false),
    },
    Entry {
        id: "tol",
        symbol: "tol",
        unit: "1",
        definition: "relative residual at which the moduli solve stops",
        formula: "‖b − A u‖ ≤ tol ‖b‖ for each of the 6 strains",
        reference: "",
        validity: "below 1e-10 the residual reaches the round-off floor",
        range: range(crate::solver::MIN_TOL, 1.0, true, false),
    },
    Entry {
        id: "state",
        symbol: "state",
        unit: "1",
        definition: "the paper's initial state (protocol and pressure)",
        formula: "",
        reference: "Tables 1, 2",
        validity: "",
        range: range(1.0, N_STATES as f64, true, true),
    },
    Entry {
        id: "grain-e",
        symbol: "E_g",
        unit: "Pa",
        definition: "Young modulus of the grains",
        formula: "",
        reference: "section 3.3 (glass: 70 GPa)",
        validity: "",
        range: range(0.0, INF, false, false),
    },
    Entry {
        id: "grain-nu",
        symbol: "ν_g",
        unit: "1",
        definition: "Poisson ratio of the grains",
        formula: "",
        reference: "section 3.3 (glass: 0.3)",
        validity: "",
        range: range(-1.0, 0.5, false, false),
    },
    Entry {
        id: "grain-density",
        symbol: "ρ_g",
        unit: "kg/m³",
        definition: "density of the grains (velocities only)",
        formula: "",
        reference: "",
        validity: "",
        range: range(0.0, INF, false, false),
    },
    Entry {
        id: "cement-g",
        symbol: "G_c",
        unit: "Pa",
        definition: "shear modulus of the cement",
        formula: "",
        reference: "section 3.3 (hydrate: 3.55 GPa)",
        validity: "",
        range: range(0.0, INF, false, false),
    },
    Entry {
        id: "cement-nu",
        symbol: "ν_c",
        unit: "1",
        definition: "Poisson ratio of the cement",
        formula: "",
        reference: "section 3.3 (hydrate: 0.3)",
        validity: "",
        range: range(-1.0, 0.5, false, false),
    },
    Entry {
        id: "cement-density",
        symbol: "ρ_c",
        unit: "kg/m³",
        definition: "density of the cement (velocities only)",
        formula: "",
        reference: "",
        validity: "",
        range: range(0.0, INF, false, false),
    },
];

/// The scenario's choices (no numeric range): what the terminal application's choice
/// controls explain.
pub static CHOICES: &[Entry] = &[
    Entry {
        id: "samples",
        symbol: "samples",
        unit: "",
        definition: "which shipped samples of a state to cement: one, or all (means ± std)",
        formula: "",
        reference: "section 3.1 (5 samples per state)",
        validity: "",
        range: None,
    },
    Entry {
        id: "morphology",
        symbol: "morphology",
        unit: "",
        definition: "where the cement sits: bridges between close pairs, or a coating on every grain",
        formula: "",
        reference: "section 2.1, Fig. 1",
        validity: "",
        range: None,
    },
    Entry {
        id: "model",
        symbol: "bond model",
        unit: "",
        definition: "how a bond's stiffness follows its geometry: Appendix A fits, the bond problem solved (slab), or its table",
        formula: "k_n, k_t from β_n, β_t and the gap (eqs. 4–12)",
        reference: "section 2.2, Appendix A, Fig. 3",
        validity: "fit = the paper's numbers; slab/table = the solved bond problem (docs/bond-model.md)",
        range: None,
    },
];

macro_rules! q {
    ($id:expr, $sym:expr, $unit:expr, $def:expr, $formula:expr, $ref:expr, $valid:expr) => {
        Entry {
            id: $id,
            symbol: $sym,
            unit: $unit,
            definition: $def,
            formula: $formula,
            reference: $ref,
            validity: $valid,
            range: None,
        }
    };
}

const DN_VALIDITY: &str = "Dvorkin-Nur: calibrated for cemented contacts at h0 = 0";

/// The reported quantities, by JSON key.
pub static QUANTITIES: &[Entry] = &[
    q!(
        "n_grains",
        "N",
        "1",
        "grains in the pack",
        "",
        "section 3.1",
        ""
    ),
    q!(
        "n_kept",
        "N_kept",
        "1",
        "grains on the main cluster after pruning",
        "N (1 − x₁)",
        "section 3.2",
        ""
    ),
    q!(
        "x0",
        "x₀",
        "1",
        "rattler fraction of the contact network before cementation",
        "",
        "section 3.1, Table 2",
        ""
    ),
    q!(
        "x1",
        "x₁",
        "1",
        "fraction of grains removed by pruning the cemented network",
        "",
        "section 3.2",
        ""
    ),
    q!(
        "z",
        "z",
        "1",
        "coordination number of the pruned bond network",
        "z = 2 N_bonds / N",
        "section 3.2",
        ""
    ),
    q!(
        "z_star",
        "z*",
        "1",
        "rattler-corrected coordination number",
        "z* = z / (1 − x₁)",
        "eq. 17",
        ""
    ),
    q!(
        "z_c",
        "z_c",
        "1",
        "contact coordination before cementation (no pruning)",
        "2 N_contacts / N",
        "section 3.1",
        ""
    ),
    q!(
        "z_unpruned",
        "z(h₀)",
        "1",
        "coordination of all bonds before pruning",
        "2 N_bonds,unpruned / N",
        "Fig. 5a",
        ""
    ),
    q!(
        "n_bonds",
        "N_bonds",
        "1",
        "bonds after pruning",
        "",
        "section 3.2",
        ""
    ),
    q!(
        "n_contact_bonds",
        "N_contact",
        "1",
        "bonds at precompressed contacts",
        "",
        "section 3.2",
        ""
    ),
    q!(
        "n_gap_bonds",
        "N_gap",
        "1",
        "bonds across gaps",
        "",
        "section 3.2",
        ""
    ),
    q!(
        "n_b_exceeds_a",
        "N_b>a",
        "1",
        "contact bonds whose Hertz radius b exceeds the cement radius",
        "rigid punch of radius b",
        "section 2.2",
        ""
    ),
    q!(
        "n_extrapolated",
        "N_extrap",
        "1",
        "bonds outside the bond model's validity range",
        "",
        "Appendix A",
        "their stiffness is extrapolated"
    ),
    q!(
        "saturation",
        "S",
        "1",
        "cement volume over pore volume, from the exact geometry of every bond",
        "S = V_cement / V_pores",
        "Appendix B",
        ""
    ),
    q!(
        "saturation_appendix_b",
        "S_B",
        "1",
        "saturation from Appendix B",
        "(B.4) bridging, S₀ of (B.6) coating",
        "Appendix B",
        ""
    ),
    q!(
        "saturation_appendix_b_direct",
        "S_B,direct",
        "1",
        "bridging: (B.1)+(B.2) with the gap integral from the actual gaps",
        "",
        "Appendix B",
        "bridging only"
    ),
    q!(
        "power_law_m",
        "m",
        "1",
        "exponent of z(h) = z_c + A h^m fitted on the pack",
        "",
        "eq. B.3",
        ""
    ),
    q!(
        "kn_mean_egr",
        "⟨k_n⟩",
        "Ẽ_g R",
        "mean normal bond stiffness",
        "",
        "Figs. 7, 8",
        ""
    ),
    q!(
        "kt_mean_egr",
        "⟨k_t⟩",
        "Ẽ_g R",
        "mean tangential bond stiffness",
        "",
        "Figs. 7, 8",
        ""
    ),
    q!(
        "kt_over_kn",
        "⟨k_t⟩/⟨k_n⟩",
        "1",
        "ratio of the mean bond stiffnesses",
        "",
        "Fig. 8",
        ""
    ),
    q!(
        "kn_r2_ratio",
        "⟨k_n r²⟩/4R²⟨k_n⟩",
        "1",
        "branch-length weighting of k_n (1 if every bond had r = 2R)",
        "⟨k_n r²⟩ / (4R² ⟨k_n⟩)",
        "section 3.4",
        ""
    ),
    q!(
        "kt_r2_ratio",
        "⟨k_t r²⟩/4R²⟨k_t⟩",
        "1",
        "branch-length weighting of k_t",
        "⟨k_t r²⟩ / (4R² ⟨k_t⟩)",
        "section 3.4",
        ""
    ),
    q!(
        "kn",
        "k_n",
        "Ẽ_g R",
        "distribution of k_n: mean, std, min, max, histogram",
        "",
        "Fig. 7",
        ""
    ),
    q!(
        "kt",
        "k_t",
        "Ẽ_g R",
        "distribution of k_t: mean, std, min, max, histogram",
        "",
        "Fig. 7",
        ""
    ),
    q!(
        "a_mean",
        "⟨a⟩",
        "R",
        "mean bond radius after the b ≥ a rule",
        "",
        "section 2.2",
        ""
    ),
    q!(
        "phi",
        "Φ",
        "1",
        "solid fraction of the pack",
        "N (4/3) π R³ / V",
        "Table 1",
        ""
    ),
    q!(
        "time_ms",
        "t_net",
        "ms",
        "wall time of the network build",
        "",
        "",
        "machine-dependent"
    ),
    q!(
        "bulk_pa",
        "K",
        "Pa",
        "bulk modulus of the isotropic projection of the computed tensor",
        "",
        "section 3.4",
        ""
    ),
    q!(
        "shear_pa",
        "G",
        "Pa",
        "shear modulus of the isotropic projection",
        "",
        "section 3.4",
        ""
    ),
    q!(
        "bulk_voigt_pa",
        "K^V",
        "Pa",
        "Voigt estimate of K (affine displacements)",
        "",
        "eq. 19",
        "an upper bound"
    ),
    q!(
        "shear_voigt_pa",
        "G^V",
        "Pa",
        "Voigt estimate of G",
        "",
        "eq. 19",
        "an upper bound"
    ),
    q!(
        "bulk_reuss_pa",
        "K^R",
        "Pa",
        "Reuss estimate of K from the pre-cementation contact forces",
        "",
        "eq. 20 (corrected)",
        "a lower bound"
    ),
    q!(
        "bulk_dn_pa",
        "K_DN",
        "Pa",
        "Dvorkin-Nur K with the network's coordination z and saturation S",
        "K = (1/6) C (1−φ₀) M_c S_n",
        "Dvorkin & Nur, Geophysics 61(5), 1996",
        DN_VALIDITY
    ),
    q!(
        "shear_dn_pa",
        "G_DN",
        "Pa",
        "Dvorkin-Nur G with z and S",
        "G = (3/5) K + (3/20) C (1−φ₀) G_c S_τ",
        "Dvorkin & Nur, Geophysics 61(5), 1996",
        DN_VALIDITY
    ),
    q!(
        "bulk_dn_zc_pa",
        "K_DN(z_c)",
        "Pa",
        "Dvorkin-Nur K with the contact coordination z_c",
        "",
        "Dvorkin & Nur, Geophysics 61(5), 1996",
        DN_VALIDITY
    ),
    q!(
        "shear_dn_zc_pa",
        "G_DN(z_c)",
        "Pa",
        "Dvorkin-Nur G with z_c",
        "",
        "Dvorkin & Nur, Geophysics 61(5), 1996",
        DN_VALIDITY
    ),
    q!(
        "bulk_uncemented_pa",
        "K₀",
        "Pa",
        "K of the uncemented contact network (Hertz-Mindlin, same solver)",
        "k_n = Ẽ_g b, k_t = E*_g b",
        "section 3.4",
        ""
    ),
    q!(
        "shear_uncemented_pa",
        "G₀",
        "Pa",
        "G of the uncemented contact network",
        "",
        "section 3.4",
        ""
    ),
    q!(
        "bulk_stiff_cement_pa",
        "K^rigid",
        "Pa",
        "K of the same network and bond model with a cement as stiff as the grain",
        "G_c = G_g, ν_c = 0.125 (Λ_n ≈ 0.52, Λ_t(1−ν_g/2) ≈ 0.27)",
        "Fig. 14, section 3.4",
        "on request (--rigid)"
    ),
    q!(
        "shear_stiff_cement_pa",
        "G^rigid",
        "Pa",
        "G of the same network and bond model with a cement as stiff as the grain",
        "G_c = G_g, ν_c = 0.125",
        "Fig. 14, section 3.4",
        "on request (--rigid)"
    ),
    q!(
        "bulk_rigid_punch_pa",
        "K^punch",
        "Pa",
        "K with rigid-punch bond stiffnesses (the β → 0 limit of every bond model)",
        "k_n = Ẽ_g a, k_t = E*_g a",
        "eqs. 7, 11",
        "on request (--rigid-punch)"
    ),
    q!(
        "shear_rigid_punch_pa",
        "G^punch",
        "Pa",
        "G with rigid-punch bond stiffnesses",
        "k_n = Ẽ_g a, k_t = E*_g a",
        "eqs. 7, 11",
        "on request (--rigid-punch)"
    ),
    q!(
        "bulk_rigid_pa",
        "K^punch",
        "Pa",
        "deprecated alias of bulk_rigid_punch_pa, kept for one release",
        "",
        "eqs. 7, 11",
        "on request (--rigid-punch)"
    ),
    q!(
        "shear_rigid_pa",
        "G^punch",
        "Pa",
        "deprecated alias of shear_rigid_punch_pa, kept for one release",
        "",
        "eqs. 7, 11",
        "on request (--rigid-punch)"
    ),
    q!(
        "dn_saturation",
        "S_DN",
        "",
        "which saturation the Dvorkin-Nur values used: S0 (coating) or S (bridging)",
        "",
        "Appendix B",
        ""
    ),
    q!(
        "dn_alpha",
        "α_DN",
        "1",
        "bond radius a/R fed to Dvorkin-Nur",
        "coating: a₀ = √(2Δ + Δ²) (eq. 15); bridging: scheme 1's α from S",
        "eq. 15, Appendix B",
        DN_VALIDITY
    ),
    q!(
        "dn_alpha_exact_s",
        "α_DN(S)",
        "1",
        "coating only: bond radius a/R of the exact-S Dvorkin-Nur variant",
        "scheme 2's α from the exact saturation",
        "Appendix B",
        DN_VALIDITY
    ),
    q!(
        "bulk_dn_exact_s_pa",
        "K_DN(S)",
        "Pa",
        "coating only: Dvorkin-Nur K fed the exact saturation instead of S0",
        "",
        "Dvorkin & Nur, Geophysics 61(5), 1996",
        DN_VALIDITY
    ),
    q!(
        "shear_dn_exact_s_pa",
        "G_DN(S)",
        "Pa",
        "coating only: Dvorkin-Nur G fed the exact saturation instead of S0",
        "",
        "Dvorkin & Nur, Geophysics 61(5), 1996",
        DN_VALIDITY
    ),
    q!(
        "bulk_dn_zc_exact_s_pa",
        "K_DN(z_c, S)",
        "Pa",
        "coating only: exact-S Dvorkin-Nur K with the contact coordination z_c",
        "",
        "Dvorkin & Nur, Geophysics 61(5), 1996",
        DN_VALIDITY
    ),
    q!(
        "shear_dn_zc_exact_s_pa",
        "G_DN(z_c, S)",
        "Pa",
        "coating only: exact-S Dvorkin-Nur G with the contact coordination z_c",
        "",
        "Dvorkin & Nur, Geophysics 61(5), 1996",
        DN_VALIDITY
    ),
    q!(
        "saturation_union",
        "S_∪",
        "1",
        "cement volume over pore volume with overlapping bridges counted once",
        "seeded Monte Carlo on bridges that can meet (sin(θ/2) < α)",
        "Appendix B (docs/saturation.md)",
        "on request (--saturation-union); equals S where no two bridges meet (α ≤ 0.45)"
    ),
    q!(
        "saturation_union_error",
        "σ(S_∪)",
        "1",
        "standard error of saturation_union",
        "",
        "docs/saturation.md",
        "on request (--saturation-union)"
    ),
    q!(
        "k1_over_k0c",
        "K₁/K₀c",
        "1",
        "bulk modulus with c0 = 1 over that with c0 = 0",
        "",
        "section 3.4.1",
        "on request (--c0-sensitivity)"
    ),
    q!(
        "g1_over_g0c",
        "G₁/G₀c",
        "1",
        "shear modulus with c0 = 1 over that with c0 = 0",
        "",
        "section 3.4.1",
        "on request (--c0-sensitivity)"
    ),
    q!(
        "poisson",
        "ν*",
        "1",
        "macroscopic Poisson ratio",
        "ν* = (3K − 2G) / (2(3K + G))",
        "section 3.4",
        ""
    ),
    q!(
        "g_over_k",
        "G/K",
        "1",
        "shear over bulk modulus",
        "",
        "section 3.4",
        ""
    ),
    q!(
        "anisotropy",
        "A",
        "1",
        "distance of the tensor to its isotropic projection (Kelvin norm)",
        "‖C − C_iso‖ / ‖C‖",
        "",
        "0 for an isotropic tensor"
    ),
    q!(
        "elastic_tensor_pa",
        "C",
        "Pa",
        "full elastic tensor, Voigt order xx yy zz yz xz xy, engineering shear strains",
        "",
        "section 3.4",
        ""
    ),
    q!(
        "k_over_k0",
        "K/K₀",
        "1",
        "stiffening of K by the cement",
        "",
        "Figs. 9–12",
        ""
    ),
    q!(
        "g_over_g0",
        "G/G₀",
        "1",
        "stiffening of G by the cement",
        "",
        "Figs. 9–12",
        ""
    ),
    q!(
        "k_over_kv",
        "K/K^V",
        "1",
        "K over its Voigt estimate",
        "",
        "eq. 19",
        ""
    ),
    q!(
        "g_over_gv",
        "G/G^V",
        "1",
        "G over its Voigt estimate",
        "",
        "eq. 19",
        ""
    ),
    q!(
        "kr_over_k",
        "K^R/K",
        "1",
        "Reuss estimate over K",
        "",
        "eq. 20",
        ""
    ),
    q!(
        "vp_m_s",
        "V_p",
        "m/s",
        "P-wave velocity from K, G and the dry density",
        "√((K + 4G/3)/ρ), ρ = (1−φ₀) ρ_g + S φ₀ ρ_c",
        "Dvorkin & Nur, Geophysics 61(5), 1996",
        ""
    ),
    q!(
        "vs_m_s",
        "V_s",
        "m/s",
        "S-wave velocity",
        "√(G/ρ)",
        "Dvorkin & Nur, Geophysics 61(5), 1996",
        ""
    ),
];

/// The entry of a quantity or parameter by id.
pub fn entry(id: &str) -> Option<&'static Entry> {
    PARAMETERS
        .iter()
        .chain(CHOICES)
        .chain(QUANTITIES)
        .find(|e| e.id == id)
}

/// Check a parameter value against its catalogue range: the one validator of every user
/// value (CLI flags, presets, sweeps, the terminal application's typed values). The
/// message names the parameter and its allowed range, e.g.
/// `invalid parameter h0 = 0.3: must lie in [0, 0.2] (d)`.
pub fn check(id: &str, value: f64) -> Result<()> {
    let Some(r) = entry(id).and_then(|e| e.range.map(|r| (e, r))) else {
        return Err(Error::param(id, value, "is not a known parameter"));
    };
    if r.1.contains(value) {
        Ok(())
    } else {
        Err(Error::param(id, value, &range_text(r.0)))
    }
}

/// The allowed values of a parameter: "must lie in [0, 0.2] (d)", "must be > 0 Pa".
pub fn range_text(e: &Entry) -> String {
    let Some(r) = e.range else {
        return String::new();
    };
    let unit = |sep: &str, close: &str| match e.unit {
        "1" => String::new(),
        u => format!("{sep}{u}{close}"),
    };
    if r.max == f64::INFINITY {
        let op = if r.min_inclusive { "≥" } else { ">" };
        format!("must be {op} {}{}", number(r.min), unit(" ", ""))
    } else {
        format!("must lie in {r}{}", unit(" (", ")"))
    }
}

/// The `--help` line of a scenario flag: definition, unit, range, reference.
pub fn help(id: &str) -> String {
    let Some(e) = entry(id) else {
        return String::new();
    };
    let unit = if e.unit == "1" {
        String::new()
    } else {
        format!(", in {}", e.unit)
    };
    let range = e.range.map_or(String::new(), |r| format!("; allowed {r}"));
    let reference = if e.reference.is_empty() {
        String::new()
    } else {
        format!(" ({})", e.reference)
    };
    format!("{} {}{unit}{range}{reference}", e.symbol, e.definition)
}

/// A CSV column header with the unit: `bulk_pa [Pa]`, `z [1]`; unknown keys stay as they are.
pub fn header(key: &str) -> String {
    let base = key.strip_suffix("_std").unwrap_or(key);
    match entry(base) {
        Some(e) => format!("{key} [{}]", e.unit),
        None => key.to_string(),
    }
}

/// `docs/quantities.md`: every entry as a table row (written by
/// `cempack catalogue --markdown`).
pub fn markdown() -> String {
    let mut s = String::from(
        "# Quantities and parameters\n\n\
         Generated from `src/catalogue.rs` by `cempack catalogue --markdown > docs/quantities.md`; \
         do not edit by hand. Ids are the JSON keys of `cempack solve --json` and \
         `cempack network --json` (quantities) and the CLI flags / preset names (parameters); \
         averaged reports add `<id>_std`. Internal units: Ẽ_g = E_g/(1 − ν_g²), R the grain \
         radius, d = 2R.\n\n## Parameters\n\n\
         | id | symbol | unit | allowed | definition | formula | reference | notes |\n\
         |---|---|---|---|---|---|---|---|\n",
    );
    for e in PARAMETERS {
        let r = e.range.map_or(String::new(), |r| r.to_string());
        s += &row(e, &r);
    }
    s += "\n## Choices\n\n\
          | id | definition | formula | reference | notes |\n\
          |---|---|---|---|---|\n";
    for e in CHOICES {
        s += &format!(
            "| `{}` | {} | {} | {} | {} |\n",
            e.id, e.definition, e.formula, e.reference, e.validity
        );
    }
    s += "\n## Quantities\n\n\
          | id | symbol | unit | definition | formula | reference | notes |\n\
          |---|---|---|---|---|---|---|\n";
    for e in QUANTITIES {
        s += &row(e, "").replacen(" |  |", " |", 1);
    }
    s
}

fn row(e: &Entry, range: &str) -> String {
    let cells = [
        format!("`{}`", e.id),
        e.symbol.into(),
        e.unit.into(),
        range.into(),
        e.definition.into(),
        e.formula.into(),
        e.reference.into(),
        e.validity.into(),
    ];
    let cells: Vec<String> = cells.iter().map(|c| c.replace('|', "\\|")).collect();
    format!("| {} |\n", cells.join(" | "))
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn ids_are_unique_and_ranges_well_formed() {
        let mut ids: Vec<&str> = PARAMETERS
            .iter()
            .chain(CHOICES)
            .chain(QUANTITIES)
            .map(|e| e.id)
            .collect();
        ids.sort();
        let n = ids.len();
        ids.dedup();
        assert_eq!(ids.len(), n, "duplicate ids");
        for e in PARAMETERS {
            let r = e.range.expect("every parameter has a range");
            assert!(r.min < r.max, "{}", e.id);
        }
        assert!(QUANTITIES.iter().chain(CHOICES).all(|e| e.range.is_none()));
    }

    #[test]
    fn check_names_the_field_and_its_range() {
        assert!(check("h0", MAX_H0_D).is_ok());
        let e = check("h0", 0.3).unwrap_err().to_string();
        assert_eq!(e, "invalid parameter h0 = 0.3: must lie in [0, 0.2] (d)");
        assert!(check("alpha", 0.0).is_err() && check("alpha", 1.0).is_ok());
        assert!(check("c0", f64::INFINITY).is_err() && check("c0", f64::NAN).is_err());
        assert!(check("nope", 1.0).is_err());
        let e = check("grain-e", 0.0).unwrap_err().to_string();
        assert_eq!(e, "invalid parameter grain-e = 0: must be > 0 Pa");
        let e = check("tol", 1.0).unwrap_err().to_string();
        assert_eq!(e, "invalid parameter tol = 1: must lie in [1e-10, 1)");
    }

    #[test]
    fn headers_carry_units() {
        assert_eq!(header("bulk_pa"), "bulk_pa [Pa]");
        assert_eq!(header("bulk_pa_std"), "bulk_pa_std [Pa]");
        assert_eq!(header("whatever"), "whatever");
    }
}
