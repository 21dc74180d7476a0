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
