//! The paper's initial states (Tables 1 and 2) and how cempack makes them (the DEM protocols of Agnolin & Roux, PRE 76, 2007):
//! state 1 = protocol L at 80 kPa; 2 = D, 3 = C, 4 = B, 5 = A at 100 kPa; 6, 7, 8 on state 2's
//! compression path at 1 kPa, 1 MPa, 10 MPa.

use crate::dem::protocol::Protocol;

/// One row of Table 1 or 2.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct PaperState {
    /// State number 1–8.
    pub state: u8,
    /// Protocol that cempack uses for it.
    pub protocol: Protocol,
    /// Pressure P, Pa.
    pub pressure_pa: f64,
    /// κ printed in the table (eq. 16).
    pub kappa: f64,
    /// Solid fraction Φ (mean over 5 samples).
    pub phi: f64,
    /// Rattler-corrected coordination z* (eq. 17).
    pub z_star: f64,
    /// Rattler fraction x0, percent.
    pub x0_pct: f64,
}

/// Tables 1 and 2 of the paper.
pub const PAPER: [PaperState; 8] = [
    PaperState {
        state: 1,
        protocol: Protocol::L,
        pressure_pa: 8e4,
        kappa: 9742.0,
        phi: 0.577,
        z_star: 4.75,
        x0_pct: 7.4,
    },
    PaperState {
        state: 2,
        protocol: Protocol::D,
        pressure_pa: 1e5,
        kappa: 8395.0,
        phi: 0.594,
        z_star: 4.79,
        x0_pct: 8.6,
    },
    PaperState {
        state: 3,
        protocol: Protocol::C,
        pressure_pa: 1e5,
        kappa: 8395.0,
        phi: 0.635,
        z_star: 4.82,
        x0_pct: 12.3,
    },
    PaperState {
        state: 4,
        protocol: Protocol::B,
        pressure_pa: 1e5,
        kappa: 8395.0,
        phi: 0.627,
        z_star: 5.86,
        x0_pct: 1.4,
    },
    PaperState {
        state: 5,
        protocol: Protocol::A,
        pressure_pa: 1e5,
        kappa: 8395.0,
        phi: 0.638,
        z_star: 6.17,
        x0_pct: 1.11,
    },
    PaperState {
        state: 6,
        protocol: Protocol::D,
        pressure_pa: 1e3,
        kappa: 180900.0,
        phi: 0.593,
        z_star: 4.55,
        x0_pct: 11.1,
    },
    PaperState {
        state: 7,
        protocol: Protocol::D,
        pressure_pa: 1e6,
        kappa: 1809.0,
        phi: 0.596,
        z_star: 5.03,
        x0_pct: 6.2,
    },
    PaperState {
        state: 8,
        protocol: Protocol::D,
        pressure_pa: 1e7,
        kappa: 389.7,
        phi: 0.606,
        z_star: 5.48,
        x0_pct: 3.0,
    },
];

/// The table row of `state` (1–8).
pub fn paper(state: u8) -> Option<&'static PaperState> {
    PAPER.iter().find(|s| s.state == state)
}

/// One shipped state beside its row of Tables 1–2: what `cempack states --json` prints.
/// Means and sample standard deviations (n − 1) over the shipped samples; a std is `None`
/// with fewer than two samples, a mean NaN (JSON `null`) with none.
#[derive(Clone, Debug, PartialEq, serde::Serialize)]
pub struct StateSummary {
    pub state: u8,
    pub protocol: String,
    /// Pressure P, Pa.
    pub pressure_pa: f64,
    /// κ = (Ẽ_g/P)^(2/3) of glass at P (eq. 16).
    pub kappa: f64,
    /// Solid fraction Φ.
    pub phi: f64,
    pub phi_std: Option<f64>,
    /// Rattler-corrected coordination z* (eq. 17).
    pub z_star: f64,
    pub z_star_std: Option<f64>,
    /// Rattler fraction x0, percent.
    pub x0: f64,
    pub x0_std: Option<f64>,
    /// The paper's Φ, z*, x0 (percent).
    pub paper_phi: f64,
    pub paper_z_star: f64,
    pub paper_x0: f64,
    /// Grains per sample (of the last sample; 0 without one).
    pub n_grains: usize,
    /// Samples shipped.
    pub samples: usize,
}

/// Mean and sample standard deviation (n − 1 in the denominator); the std is `None` with
/// fewer than 2 values, the mean NaN with none.
pub fn mean_std(v: &[f64]) -> (f64, Option<f64>) {
    if v.is_empty() {
        return (f64::NAN, None);
    }
    let m = v.iter().sum::<f64>() / v.len() as f64;
    if v.len() < 2 {
        return (m, None);
    }
    let s = (v.iter().map(|x| (x - m).powi(2)).sum::<f64>() / (v.len() - 1) as f64).sqrt();
    (m, Some(s))
}

/// Every paper state with the statistics of its shipped samples.
pub fn summary() -> crate::Result<Vec<StateSummary>> {
    let mut rows = Vec::new();
    for p in &PAPER {
        let samples = crate::assets::available_samples(p.state);
        let (mut phi, mut zs, mut x0, mut n) = (vec![], vec![], vec![], 0usize);
        for &s in &samples {
            let pack = crate::assets::state_pack(p.state, s)?;
            let st = crate::dem::measure::stats(&pack);
            phi.push(st.phi);
            zs.push(st.z_star);
            x0.push(100.0 * st.x0);
            n = pack.n();
        }
        let ((phi, phi_std), (z_star, z_star_std), (x0, x0_std)) =
            (mean_std(&phi), mean_std(&zs), mean_std(&x0));
        rows.push(StateSummary {
            state: p.state,
            protocol: p.protocol.to_string(),
            pressure_pa: p.pressure_pa,
            kappa: crate::material::Grain::GLASS.kappa(p.pressure_pa),
            phi,
            phi_std,
            z_star,
            z_star_std,
            x0,
            x0_std,
            paper_phi: p.phi,
            paper_z_star: p.z_star,
            paper_x0: p.x0_pct,
            n_grains: n,
            samples: samples.len(),
        });
    }
    Ok(rows)
}
