//! The contact law between two identical spheres (paper section 3.1; docs/dem.md, "Contact law").
//!
//! Reduced units ([`super`]): lengths in R, forces in Ẽ_g R², masses in the grain mass m.
//! With h the overlap (2R − |r|):
//!
//! * Hertz normal force (Ẽ_g = 1, d = 2): $F_N = \frac{\sqrt{d}}{3} h^{3/2}$, contact radius
//!   $b = \sqrt{R h/2}$, incremental normal stiffness $K_N = dF_N/dh = b$;
//! * Mindlin tangential stiffness $K_T = \frac{2(1-\nu)}{2-\nu} K_N$ (no-slip), the elastic
//!   tangential force rescaled by $K_T^{new}/K_T^{old}$ when the contact shrinks (otherwise
//!   unloading would create energy), Coulomb cap $|F_T| \le \mu F_N$;
//! * viscous normal damping $c = 2\zeta\sqrt{m^* K_N}$, $m^* = m/2$, a fraction ζ of the critical
//!   value of the linearised contact (velocity-independent restitution for Hertz);
//! * no rolling resistance.

/// Hertz prefactor for identical spheres in reduced units: F_N = HERTZ_K h^{3/2}, √d/3 with d = 2.
pub const HERTZ_K: f64 = std::f64::consts::SQRT_2 / 3.0;

/// Elastic Hertz normal force at overlap `h` (in R), Ẽ_g R². Zero for h ≤ 0.
#[inline]
pub fn hertz_force(h: f64) -> f64 {
    if h <= 0.0 {
        0.0
    } else {
        HERTZ_K * h * h.sqrt()
    }
}

/// Hertz contact radius b = √(R h/2), in R (equals the normal stiffness K_N in Ẽ_g R).
#[inline]
pub fn contact_radius(h: f64) -> f64 {
    if h <= 0.0 { 0.0 } else { (0.5 * h).sqrt() }
}

/// Overlap (in R) at which the Hertz force equals `f` (Ẽ_g R²): h = (f/HERTZ_K)^{2/3}.
pub fn overlap_for_force(f: f64) -> f64 {
    (f / HERTZ_K).powf(2.0 / 3.0)
}

/// Parameters of the contact law (all dimensionless).
#[derive(Clone, Copy, Debug, PartialEq, serde::Serialize, serde::Deserialize)]
pub struct ContactLaw {
    /// Coulomb friction coefficient μ (paper: 0.3).
    pub friction: f64,
    /// K_T/K_N = 2(1-ν)/(2-ν) (0.8235 for glass, ν = 0.3).
    pub kt_over_kn: f64,
    /// Normal damping as a fraction ζ of critical (default 0.98, almost critical).
    pub damping: f64,
    /// Tangential viscous damping η_t as a multiple of the normal coefficient η_n = 2ζ√(m*K_N)
    /// (0: none, the default; LAMMPS's `damping tsuji` with x_γt = 1 is 1). As in LAMMPS's
    /// Mindlin model, the Coulomb cap applies to elastic + viscous force, and on sliding the
    /// stored elastic part is what remains after the viscous part is removed.
    #[serde(default)]
    pub tangential_damping: f64,
}

impl ContactLaw {
    /// Glass (ν = 0.3), friction μ, damping ζ.
    pub fn glass(friction: f64, damping: f64) -> Self {
        let nu = 0.3;
        ContactLaw {
            friction,
            kt_over_kn: 2.0 * (1.0 - nu) / (2.0 - nu),
            damping,
            tangential_damping: 0.0,
        }
    }
}

/// Per-pair history carried from step to step: the elastic tangential force and the tangential
/// stiffness it was built with.
#[derive(Clone, Copy, Debug, Default, PartialEq, serde::Serialize, serde::Deserialize)]
pub struct History {
    /// Tangential force on j from i, Ẽ_g R², ⊥ to the normal.
    pub ft: [f64; 3],
    /// K_T of the previous step, Ẽ_g R (0 when not in contact).
    pub kt: f64,
}

/// What one contact does in one step.
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct PairForce {
    /// Total force on j (the opposite acts on i), Ẽ_g R².
    pub f: [f64; 3],
    /// Torque on each of i and j (the same vector for both), Ẽ_g R³.
    pub torque: [f64; 3],
    /// f · r_ij, for the virial (pressure), Ẽ_g R³.
    pub virial: f64,
    /// Elastic normal force, Ẽ_g R² (0 if not touching).
    pub f_n: f64,
}

/// Squared relative size of the normal component of the stored tangential force below which
/// it is not projected out (LAMMPS's `EPSILON` = 1e-10 in its Mindlin model, squared).
pub const FRAME_EPS2: f64 = 1e-20;

/// Elastic energy stored in one contact at overlap `h` (R) with stored tangential force
/// `hist`: (2/5) F_N h + |F_T|²/(2 K_T), Ẽ_g R³ (0 for h ≤ 0).
pub fn contact_energy(h: f64, hist: &History) -> f64 {
    if h <= 0.0 {
        return 0.0;
    }
    let et = if hist.kt > 0.0 {
        dot(hist.ft, hist.ft) / (2.0 * hist.kt)
    } else {
        0.0
    };
    0.4 * hertz_force(h) * h + et
}

#[inline]
fn dot(a: [f64; 3], b: [f64; 3]) -> f64 {
    a[0] * b[0] + a[1] * b[1] + a[2] * b[2]
}
#[inline]
fn cross(a: [f64; 3], b: [f64; 3]) -> [f64; 3] {
    [
        a[1] * b[2] - a[2] * b[1],
        a[2] * b[0] - a[0] * b[2],
        a[0] * b[1] - a[1] * b[0],
    ]
}

/// Kinematics of one pair for [`ContactLaw::force`].
#[derive(Clone, Copy, Debug)]
pub struct PairState {
    /// Branch vector from i to j (minimum image), in R.
    pub r: [f64; 3],
    /// |r|² (precomputed).
    pub r2: f64,
    /// v_j − v_i including the affine part ε̇ r, in R/τ.
    pub dv: [f64; 3],
    /// ω_i + ω_j, in 1/τ.
    pub wsum: [f64; 3],
}

impl ContactLaw {
    /// Force of one pair over a step `dt` (τ), updating its tangential `hist`.
    ///
    /// The tangential increment is K_T v_t dt with v_t the sliding velocity of the contact
    /// point, v_t = (Δv − R (ω_i + ω_j) × n)_⊥.
    #[inline]
    pub fn force(&self, s: &PairState, dt: f64, hist: &mut History) -> PairForce {
        let dist = s.r2.sqrt();
        let h = 2.0 - dist;
        if h <= 0.0 {
            *hist = History::default();
            return PairForce::default();
        }
        let inv = 1.0 / dist;
        let n = [s.r[0] * inv, s.r[1] * inv, s.r[2] * inv];
        let sqh = h.sqrt();
        let fel = HERTZ_K * h * sqh;
        let kn = std::f64::consts::FRAC_1_SQRT_2 * sqh; // b = sqrt(h/2)
        let vn = dot(s.dv, n);
        // Damping: c = 2 ζ sqrt(m* K_N), m* = 1/2.
        let c = 2.0 * self.damping * (0.5 * kn).sqrt();
        let fnorm = (fel - c * vn).max(0.0);
        let ft = if self.friction > 0.0 {
            self.tangential(s, n, kn, fel, c, dt, hist)
        } else {
            *hist = History::default();
            [0.0; 3]
        };
        let f = [
            fnorm * n[0] + ft[0],
            fnorm * n[1] + ft[1],
            fnorm * n[2] + ft[2],
        ];
        // Torque on each grain: (∓R n) × (∓F_T) ... both equal −R n × F_T with R = 1.
        let t = cross(n, ft);
        PairForce {
            f,
            torque: [-t[0], -t[1], -t[2]],
            virial: dot(f, s.r),
            f_n: fel,
        }
    }

    /// The tangential force of a pair in contact (normal `n`, normal stiffness `kn`, elastic
    /// normal force `fel`, normal damping coefficient `c`), updating its `hist`: the stored
    /// force turned into the current tangent plane, plus K_T v_t dt, plus viscous damping,
    /// capped by Coulomb friction.
    #[inline(always)]
    #[allow(clippy::too_many_arguments)]
    fn tangential(
        &self,
        s: &PairState,
        n: [f64; 3],
        kn: f64,
        fel: f64,
        c: f64,
        dt: f64,
        hist: &mut History,
    ) -> [f64; 3] {
        let kt = self.kt_over_kn * kn;
        // Rotate the stored force into the current tangent plane, keeping its magnitude.
        // As LAMMPS, only when the normal component is not negligible (relative size
        // FRAME_EPS): in a static pack the normal does not turn and this is skipped.
        let mut f = hist.ft;
        let old2 = dot(f, f);
        if old2 > 0.0 {
            let fn_ = dot(f, n);
            if fn_ * fn_ > FRAME_EPS2 * old2 {
                for k in 0..3 {
                    f[k] -= fn_ * n[k];
                }
                let new2 = dot(f, f);
                if new2 > 0.0 {
                    let s = (old2 / new2).sqrt();
                    for x in &mut f {
                        *x *= s;
                    }
                }
            }
            // Contact shrinks: rescale the elastic force with the stiffness.
            if kt < hist.kt {
                let s = kt / hist.kt;
                for x in &mut f {
                    *x *= s;
                }
            }
        }
        let wn = cross(s.wsum, n);
        let mut vt = [s.dv[0] - wn[0], s.dv[1] - wn[1], s.dv[2] - wn[2]];
        let vtn = dot(vt, n);
        for k in 0..3 {
            vt[k] -= vtn * n[k];
            f[k] -= kt * vt[k] * dt;
        }
        let cap = self.friction * fel;
        // Viscous tangential force (zero unless `tangential_damping` > 0).
        let eta_t = self.tangential_damping * c;
        let fd = [-eta_t * vt[0], -eta_t * vt[1], -eta_t * vt[2]];
        let mut tot = [f[0] + fd[0], f[1] + fd[1], f[2] + fd[2]];
        let m2 = dot(tot, tot);
        if m2 > cap * cap {
            let s = cap / m2.sqrt();
            for k in 0..3 {
                tot[k] *= s;
                f[k] = tot[k] - fd[k];
            }
        }
        hist.ft = f;
        hist.kt = kt;
        tot
    }
}
