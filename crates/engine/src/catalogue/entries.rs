//! The catalogue's data: every choice and every reported quantity, one [`Entry`] each (the
//! scenario parameters are in `params`). The functions that read them are in the parent
//! module.

use super::Entry;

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
        "distribution of k_n: mean, std, min, max, histogram (over several samples: the first sample's)",
        "",
        "Fig. 7",
        ""
    ),
    q!(
        "kt",
        "k_t",
        "Ẽ_g R",
        "distribution of k_t: mean, std, min, max, histogram (over several samples: the first sample's)",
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
        "K^R = z_c Φ ⟨k_n⟩_c / (6π Z̃ R), Z̃ of eq. 20",
        "eq. 21 (Z̃ of eq. 20 corrected)",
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
        "K_u",
        "Pa",
        "K of the same pack before cementation: its grains touch on Hertz contacts (Hertz-Mindlin, same solver); not the paper's K0, which is the cemented K with c0 = 0",
        "k_n = Ẽ_g b, k_t = E*_g b",
        "section 3.4.2 (Fig. 10's ratios to the uncemented material)",
        ""
    ),
    q!(
        "shear_uncemented_pa",
        "G_u",
        "Pa",
        "G of the same pack before cementation (Hertz-Mindlin contacts); not the paper's G0 (cemented, c0 = 0)",
        "k_n = Ẽ_g b, k_t = E*_g b",
        "section 3.4.2 (Fig. 10's ratios to the uncemented material)",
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
        "K₁/K₀",
        "1",
        "bulk modulus with c0 = 1 (rolling and pivoting stiffness) over that with c0 = 0, the paper's K1/K0",
        "K₁/K₀ = K(c0 = 1)/K(c0 = 0)",
        "section 3.4.1, Fig. 9a",
        "on request (--c0-sensitivity)"
    ),
    q!(
        "g1_over_g0c",
        "G₁/G₀",
        "1",
        "shear modulus with c0 = 1 over that with c0 = 0, the paper's G1/G0",
        "G₁/G₀ = G(c0 = 1)/G(c0 = 0)",
        "section 3.4.1, Fig. 9b",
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
        "K/K_u",
        "1",
        "stiffening of K by the cement: K over the uncemented pack's K_u",
        "K/K_u",
        "section 3.4.2 (Fig. 10: from 1 to over 50); section 5: ≈ a/b at fixed coordination",
        ""
    ),
    q!(
        "g_over_g0",
        "G/G_u",
        "1",
        "stiffening of G by the cement: G over the uncemented pack's G_u",
        "G/G_u",
        "section 3.4.2 (Fig. 10: from 1 to over 50); section 5: ≈ a/b at fixed coordination",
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
        "eq. 21, Fig. 17",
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
    q!(
        "bond_forces",
        "f",
        "N per unit strain",
        "statistics of the bond forces under one macroscopic strain (`--bond-forces LOAD`): the cemented bonds and the uncemented contacts",
        "F = −D_u δu, δu = ε r + ũ_j − ũ_i + ℓ n × (θ_i + θ_j)",
        "section 3.4, eqs. 1–3",
        "forces are per unit strain of the load (`--bond-forces`: isotropic ε = −I/3, shear ε_xx = ½, ε_yy = −½, or a unit Voigt strain)"
    ),
    q!(
        "mean_abs_f_n_n",
        "⟨|f_n|⟩",
        "N per unit strain",
        "mean magnitude of the normal bond force",
        "⟨|F·n|⟩",
        "section 3.4",
        "forces are per unit strain of the load (`--bond-forces`: isotropic ε = −I/3, shear ε_xx = ½, ε_yy = −½, or a unit Voigt strain)"
    ),
    q!(
        "max_f_n_over_mean",
        "max f/⟨f⟩",
        "1",
        "largest normal force over the mean",
        "max |f_n| / ⟨|f_n|⟩",
        "",
        ""
    ),
    q!(
        "tension_fraction",
        "x_tens",
        "1",
        "fraction of bonds in tension (f_n < 0)",
        "",
        "",
        "for the uncemented contacts an unloading increment: the contact stays closed while the strain is small"
    ),
    q!(
        "top10_share",
        "s₁₀",
        "1",
        "share of Σ|f_n| carried by the 10 % strongest bonds",
        "Σ_top 10 % |f_n| / Σ |f_n|",
        "",
        "0.1 when every bond carries the same force"
    ),
    q!(
        "f_t_over_f_n",
        "⟨|f_t|⟩/⟨|f_n|⟩",
        "1",
        "mean tangential over mean normal bond force",
        "",
        "",
        ""
    ),
    q!(
        "mean_twist_nm",
        "⟨|M_p|⟩",
        "N·m per unit strain",
        "mean twisting (pivoting) moment of the bonds",
        "M_p = −k_p (Δθ·n)",
        "eq. 13",
        "forces are per unit strain of the load (`--bond-forces`: isotropic ε = −I/3, shear ε_xx = ½, ε_yy = −½, or a unit Voigt strain)"
    ),
    q!(
        "mean_roll_nm",
        "⟨|M_r|⟩",
        "N·m per unit strain",
        "mean rolling moment of the bonds",
        "M_r = −k_r (Δθ − (Δθ·n) n)",
        "eq. 13",
        "forces are per unit strain of the load (`--bond-forces`: isotropic ε = −I/3, shear ε_xx = ½, ε_yy = −½, or a unit Voigt strain)"
    ),
    q!(
        "load_stress_pa",
        "σ_load",
        "Pa per unit strain",
        "the load's conjugate stress carried by the bond forces: its modulus",
        "σ = (1/V) Σ r ⊗ F; p = −tr σ/3, τ = (σ_xx − σ_yy)/2 or σ_m",
        "section 3.4",
        "p = K, τ = G for an isotropic tensor"
    ),
    q!(
        "max_imbalance",
        "max |ΣF|/⟨|f_n|⟩",
        "1",
        "largest net bond force on a grain over the mean normal force: the equilibrium residual",
        "",
        "",
        "of the order of the solver's tolerance"
    ),
    q!(
        "f_n_histogram",
        "P(f/⟨f⟩)",
        "1",
        "counts of f_n/⟨|f_n|⟩ in bins of width 0.25 (tension below 0)",
        "P = count / (n_bonds × 0.25)",
        "",
        ""
    ),
    q!(
        "bond_i",
        "i",
        "1",
        "first grain of a bond (pack index, 0-based)",
        "",
        "",
        ""
    ),
    q!(
        "bond_j",
        "j",
        "1",
        "second grain of a bond (pack index, 0-based)",
        "",
        "",
        ""
    ),
    q!(
        "branch_x_m",
        "r_x",
        "m",
        "branch vector from grain i to the nearest image of grain j, x",
        "",
        "section 3.4",
        ""
    ),
    q!(
        "branch_y_m",
        "r_y",
        "m",
        "branch vector, y",
        "",
        "section 3.4",
        ""
    ),
    q!(
        "branch_z_m",
        "r_z",
        "m",
        "branch vector, z",
        "",
        "section 3.4",
        ""
    ),
    q!(
        "gap_m",
        "h",
        "m",
        "surface gap of the bond's grains before cementation (negative: overlap of a contact)",
        "h = |r| − 2R",
        "section 2.1",
        ""
    ),
    q!(
        "bond_a_m",
        "a",
        "m",
        "radius over which the bond acts",
        "",
        "section 2.1",
        ""
    ),
    q!(
        "bond_kn_n_m",
        "k_n",
        "N/m",
        "normal stiffness of the bond",
        "",
        "eqs. 4–7",
        ""
    ),
    q!(
        "bond_kt_n_m",
        "k_t",
        "N/m",
        "tangential stiffness of the bond",
        "",
        "eqs. 8–11",
        ""
    ),
    q!(
        "bond_kr_nm_rad",
        "k_r",
        "N·m/rad",
        "rolling stiffness of the bond",
        "k_r = c0 a² k_n",
        "eq. 13",
        ""
    ),
    q!(
        "bond_kp_nm_rad",
        "k_p",
        "N·m/rad",
        "pivoting stiffness of the bond",
        "k_p = c0 a² k_t",
        "eq. 13",
        ""
    ),
    q!(
        "bond_f_n_n",
        "f_n",
        "N per unit strain",
        "normal force of the bond on grain j, positive in compression",
        "f_n = F·n",
        "section 3.4",
        "forces are per unit strain of the load (`--bond-forces`: isotropic ε = −I/3, shear ε_xx = ½, ε_yy = −½, or a unit Voigt strain)"
    ),
    q!(
        "bond_f_t_n",
        "|f_t|",
        "N per unit strain",
        "magnitude of the tangential force",
        "f_t = F − f_n n",
        "section 3.4",
        "forces are per unit strain of the load (`--bond-forces`: isotropic ε = −I/3, shear ε_xx = ½, ε_yy = −½, or a unit Voigt strain)"
    ),
    q!(
        "bond_f_tx_n",
        "f_t,x",
        "N per unit strain",
        "tangential force on grain j, x",
        "",
        "section 3.4",
        "forces are per unit strain of the load (`--bond-forces`: isotropic ε = −I/3, shear ε_xx = ½, ε_yy = −½, or a unit Voigt strain)"
    ),
    q!(
        "bond_f_ty_n",
        "f_t,y",
        "N per unit strain",
        "tangential force on grain j, y",
        "",
        "section 3.4",
        "forces are per unit strain of the load (`--bond-forces`: isotropic ε = −I/3, shear ε_xx = ½, ε_yy = −½, or a unit Voigt strain)"
    ),
    q!(
        "bond_f_tz_n",
        "f_t,z",
        "N per unit strain",
        "tangential force on grain j, z",
        "",
        "section 3.4",
        "forces are per unit strain of the load (`--bond-forces`: isotropic ε = −I/3, shear ε_xx = ½, ε_yy = −½, or a unit Voigt strain)"
    ),
    q!(
        "bond_m_twist_nm",
        "M_p",
        "N·m per unit strain",
        "twisting moment of the bond on grain j (signed, about n)",
        "M_p = −k_p (Δθ·n)",
        "eq. 13",
        "forces are per unit strain of the load (`--bond-forces`: isotropic ε = −I/3, shear ε_xx = ½, ε_yy = −½, or a unit Voigt strain)"
    ),
    q!(
        "bond_m_roll_nm",
        "|M_r|",
        "N·m per unit strain",
        "magnitude of the rolling moment",
        "M_r = −k_r (Δθ − (Δθ·n) n)",
        "eq. 13",
        "forces are per unit strain of the load (`--bond-forces`: isotropic ε = −I/3, shear ε_xx = ½, ε_yy = −½, or a unit Voigt strain)"
    ),
    q!(
        "bond_tension",
        "tension",
        "1",
        "1 if the bond is in tension (f_n < 0), else 0",
        "",
        "",
        ""
    ),
];
