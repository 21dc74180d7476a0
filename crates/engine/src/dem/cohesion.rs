//! Transient capillary cohesion for protocol L (wet beads, Than et al. 2016; docs/dem.md, "Protocols").
//!
//! Simplified meniscus law (documented choice): a bridge forms when two grains touch
//! (overlap h > 0); while it exists it pulls the grains together with force
//! F_c = f0 for h ≥ 0 and F_c = f0 (1 − g/D) at surface gap 0 < g < D; it breaks at g ≥ D.
//! Forces in Ẽ_g R², lengths in R.

use super::contact::PairForce;
use super::contact::PairState;
use super::sim::Cohesion;

/// Add the capillary force of one pair (updating its `bridge` flag) to `pf`.
#[inline]
pub fn apply(c: Cohesion, s: &PairState, bridge: &mut bool, pf: &mut PairForce) {
    let dist = s.r2.sqrt();
    let gap = dist - 2.0;
    if gap < 0.0 {
        *bridge = true;
    } else if gap >= c.rupture {
        *bridge = false;
    }
    if !*bridge {
        return;
    }
    let fc = if gap <= 0.0 {
        c.f0
    } else {
        c.f0 * (1.0 - gap / c.rupture)
    };
    let inv = 1.0 / dist;
    for k in 0..3 {
        // Attraction: on j towards i.
        pf.f[k] -= fc * s.r[k] * inv;
    }
    pf.virial -= fc * dist;
}
