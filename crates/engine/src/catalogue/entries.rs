//! The catalogue's data: every scenario parameter (with its range), every choice and every
//! reported quantity, one [`Entry`] each. The functions that read them are in the parent
//! module.

use super::{Entry, MAX_DELTA_R, MAX_H0_D, N_STATES, Range};

const fn range(min: f64, max: f64, min_inclusive: bool, max_inclusive: bool) -> Option<Range> {
    Some(Range {
        min,
        max,
        min_inclusive,
        max_inclusive,
    })
}

const INF: f64 = f64::INFINITY;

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
        validity: "the paper states no largest h0 (its Fig. 10 remark concerns h0 > 0.1 d); the neighbour list holds gaps up to 0.2 d",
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
        validity: "fit = the paper's numbers; slab/table = the solved bond problem (docs/bond-model.md); the table's k_n, k_t lie within 5e-4 of the slab's; the application shows slab bonds at its final level, table bonds before it and on the curve",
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
