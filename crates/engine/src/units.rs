//! One unit policy for the whole engine.
//!
//! **SI at the edges** (files, command line, screen): metres, pascals, newtons.
//!
//! **Inside the engine** every length is in units of the grain radius `R`, and every
//! elastic quantity is scaled by the grain normal contact modulus
//! $\tilde E_g = E_g/(1-\nu_g^2)$ (eq. 4):
//!
//! | quantity | internal unit |
//! |---|---|
//! | length (positions, gaps, bond radius `a`, contact radius `b`) | `R` |
//! | linear stiffness `k_n`, `k_t` | $\tilde E_g R$ |
//! | angular stiffness `k_r`, `k_p` | $\tilde E_g R^3$ |
//! | force | $\tilde E_g R^2$ |
//! | stress, elastic moduli | $\tilde E_g$ |
//!
//! In these units the rigid-punch stiffness (eq. 7) is simply $k_n^R = a$.
//! Conversion happens in one place: [`Scales`].

use serde::{Deserialize, Serialize};

/// The two scales that turn internal numbers into SI.
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
pub struct Scales {
    /// Grain radius `R`, m.
    pub radius_m: f64,
    /// Grain normal contact modulus $\tilde E_g$, Pa (eq. 4).
    pub e_tilde_pa: f64,
}

impl Scales {
    /// Length in R → metres.
    pub fn length_m(&self, x: f64) -> f64 {
        x * self.radius_m
    }
    /// Linear stiffness in Ẽ_g R → N/m.
    pub fn stiffness_n_per_m(&self, k: f64) -> f64 {
        k * self.e_tilde_pa * self.radius_m
    }
    /// Angular stiffness in Ẽ_g R³ → N·m/rad.
    pub fn angular_stiffness_nm(&self, k: f64) -> f64 {
        k * self.e_tilde_pa * self.radius_m.powi(3)
    }
    /// Force in Ẽ_g R² → N.
    pub fn force_n(&self, f: f64) -> f64 {
        f * self.e_tilde_pa * self.radius_m * self.radius_m
    }
    /// Moment in Ẽ_g R³ → N·m.
    pub fn moment_nm(&self, m: f64) -> f64 {
        self.force_n(m) * self.radius_m
    }
    /// Force in N → Ẽ_g R².
    pub fn force_internal(&self, f_n: f64) -> f64 {
        f_n / (self.e_tilde_pa * self.radius_m * self.radius_m)
    }
    /// Stress or modulus in Ẽ_g → Pa.
    pub fn modulus_pa(&self, m: f64) -> f64 {
        m * self.e_tilde_pa
    }
    /// Stress in Pa → Ẽ_g.
    pub fn stress_internal(&self, p_pa: f64) -> f64 {
        p_pa / self.e_tilde_pa
    }
}
