//! The contact law ([`super::contact`]) on four contacts at once, with run-time SIMD dispatch.
//!
//! The scalar law is bound by the latency of its chain of square roots and divisions
//! (|r|, 1/|r|, √h, √(m* K_N), the rotation of the stored force), about four roots and
//! three divisions a contact, one after the other. Four contacts side by side put four
//! independent chains in one vector register (`vsqrtpd`, `vdivpd` on four lanes).
//!
//! The lanes compute the scalar law's operations in its order, without fused
//! multiply-adds, and turn each of its branches into a select of both sides: every lane's
//! result is bitwise [`ContactLaw::force`]'s (tests/dem/dem_lanes.rs checks it on contacts
//! that take every branch). The same generic code is compiled in a `#[target_feature(enable
//! = "avx2")]` function, chosen at run time when the CPU has AVX2 ([`Width::detect`]), and
//! as the portable build.

use super::contact::{ContactLaw, FRAME_EPS2, HERTZ_K};

/// Contacts per batch.
pub const LANES: usize = 4;

/// One value per lane.
pub type V = [f64; LANES];

/// The inputs of up to [`LANES`] contacts, one array of lanes per component (the fields of
/// [`super::contact::PairState`] and [`super::contact::History`]).
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct Inputs {
    /// Branch vector from i to j, R.
    pub r: [V; 3],
    /// |r|², R².
    pub r2: V,
    /// v_j − v_i including the affine part, R/τ.
    pub dv: [V; 3],
    /// ω_i + ω_j, 1/τ.
    pub wsum: [V; 3],
    /// Stored elastic tangential force, Ẽ_g R².
    pub ft: [V; 3],
    /// K_T of the previous step, Ẽ_g R.
    pub kt: V,
}

/// What [`LANES`] contacts do in one step: the fields of [`super::contact::PairForce`] and
/// the updated history.
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct Outputs {
    /// Total force on j, Ẽ_g R².
    pub f: [V; 3],
    /// Torque on each of i and j, Ẽ_g R³.
    pub torque: [V; 3],
    /// f · r, Ẽ_g R³.
    pub virial: V,
    /// Elastic normal force, Ẽ_g R².
    pub f_n: V,
    /// New stored elastic tangential force, Ẽ_g R².
    pub ft: [V; 3],
    /// New K_T, Ẽ_g R.
    pub kt: V,
}

/// Which build of the lanes runs.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Width {
    /// The portable build (SSE2 on x86-64: two lanes a register).
    Portable,
    /// The AVX2 build (four lanes a register), on CPUs that have it.
    Avx2,
}

impl Width {
    /// Both builds, the portable one first.
    pub const ALL: [Width; 2] = [Width::Portable, Width::Avx2];

    /// The widest build this CPU runs.
    pub fn detect() -> Width {
        if Width::Avx2.available() {
            Width::Avx2
        } else {
            Width::Portable
        }
    }

    /// Whether this CPU runs this build (checked at run time).
    pub fn available(self) -> bool {
        match self {
            Width::Portable => true,
            #[cfg(target_arch = "x86_64")]
            Width::Avx2 => std::is_x86_feature_detected!("avx2"),
            #[cfg(not(target_arch = "x86_64"))]
            Width::Avx2 => false,
        }
    }

    /// "avx2" or "portable".
    pub fn name(self) -> &'static str {
        match self {
            Width::Portable => "portable",
            Width::Avx2 => "avx2",
        }
    }
}

/// The contact law on the lanes of `x` over a step `dt` (τ), by the build `w` (the portable
/// one when the CPU lacks `w`'s features). Lanes out of contact (h ≤ 0) give zero force and a
/// cleared history, as [`ContactLaw::force`].
pub fn force(w: Width, law: &ContactLaw, dt: f64, x: &Inputs) -> Outputs {
    #[cfg(target_arch = "x86_64")]
    if w == Width::Avx2 && w.available() {
        // SAFETY: the CPU has AVX2 (checked just above).
        return unsafe { force_avx2(law, dt, x) };
    }
    let _ = w;
    lanes(law, dt, x)
}

#[cfg(target_arch = "x86_64")]
#[target_feature(enable = "avx2")]
fn force_avx2(law: &ContactLaw, dt: f64, x: &Inputs) -> Outputs {
    lanes(law, dt, x)
}

// Arrays written out rather than `array::map` / `from_fn`, which are not always inlined
// into the target-feature build (a call per use, in code compiled without AVX2).
#[inline(always)]
fn map(f: impl Fn(usize) -> f64) -> V {
    [f(0), f(1), f(2), f(3)]
}

#[inline(always)]
fn map3(f: impl Fn(usize) -> V) -> [V; 3] {
    [f(0), f(1), f(2)]
}

#[inline(always)]
fn dot(a: &[V; 3], b: &[V; 3]) -> V {
    map(|k| a[0][k] * b[0][k] + a[1][k] * b[1][k] + a[2][k] * b[2][k])
}

/// `m ? a : b` on each lane.
#[inline(always)]
fn select(m: [bool; LANES], a: V, b: V) -> V {
    map(|k| if m[k] { a[k] } else { b[k] })
}

#[inline(always)]
fn select3(m: [bool; LANES], a: [V; 3], b: [V; 3]) -> [V; 3] {
    [
        select(m, a[0], b[0]),
        select(m, a[1], b[1]),
        select(m, a[2], b[2]),
    ]
}

#[inline(always)]
fn mask(f: impl Fn(usize) -> bool) -> [bool; LANES] {
    [f(0), f(1), f(2), f(3)]
}

/// [`ContactLaw::force`] and its tangential part, lane by lane, in the same operations.
#[inline(always)]
fn lanes(law: &ContactLaw, dt: f64, x: &Inputs) -> Outputs {
    let zero = [0.0; LANES];
    let dist = map(|k| x.r2[k].sqrt());
    let h = map(|k| 2.0 - dist[k]);
    let touch = mask(|k| h[k] > 0.0);
    let inv = map(|k| 1.0 / dist[k]);
    let n = map3(|d| map(|k| x.r[d][k] * inv[k]));
    let sqh = map(|k| h[k].sqrt());
    let fel = map(|k| HERTZ_K * h[k] * sqh[k]);
    let kn = map(|k| std::f64::consts::FRAC_1_SQRT_2 * sqh[k]);
    let vn = dot(&x.dv, &n);
    let c = map(|k| 2.0 * law.damping * (0.5 * kn[k]).sqrt());
    let fnorm = map(|k| (fel[k] - c[k] * vn[k]).max(0.0));
    let (ft, hist_ft, hist_kt) = if law.friction > 0.0 {
        tangential(law, x, &n, kn, fel, c, dt)
    } else {
        ([zero; 3], [zero; 3], zero)
    };
    let f = map3(|d| map(|k| fnorm[k] * n[d][k] + ft[d][k]));
    let t = [
        map(|k| n[1][k] * ft[2][k] - n[2][k] * ft[1][k]),
        map(|k| n[2][k] * ft[0][k] - n[0][k] * ft[2][k]),
        map(|k| n[0][k] * ft[1][k] - n[1][k] * ft[0][k]),
    ];
    let torque = map3(|d| map(|k| -t[d][k]));
    let virial = dot(&f, &x.r);
    Outputs {
        f: select3(touch, f, [zero; 3]),
        torque: select3(touch, torque, [zero; 3]),
        virial: select(touch, virial, zero),
        f_n: select(touch, fel, zero),
        ft: select3(touch, hist_ft, [zero; 3]),
        kt: select(touch, hist_kt, zero),
    }
}

/// The tangential force of the lanes (returned first), and their new stored force and K_T:
/// `ContactLaw::tangential` with each branch a select.
#[inline(always)]
fn tangential(
    law: &ContactLaw,
    x: &Inputs,
    n: &[V; 3],
    kn: V,
    fel: V,
    c: V,
    dt: f64,
) -> ([V; 3], [V; 3], V) {
    let kt = map(|k| law.kt_over_kn * kn[k]);
    let mut f = x.ft;
    let old2 = dot(&f, &f);
    let stored = mask(|k| old2[k] > 0.0);
    let fn_ = dot(&f, n);
    let turn = mask(|k| stored[k] && fn_[k] * fn_[k] > FRAME_EPS2 * old2[k]);
    let proj = map3(|d| map(|k| f[d][k] - fn_[k] * n[d][k]));
    let new2 = dot(&proj, &proj);
    let s = map(|k| (old2[k] / new2[k]).sqrt());
    let keep = mask(|k| new2[k] > 0.0);
    let turned = select3(keep, map3(|d| map(|k| proj[d][k] * s[k])), proj);
    f = select3(turn, turned, f);
    let shrinks = mask(|k| stored[k] && kt[k] < x.kt[k]);
    let s = map(|k| kt[k] / x.kt[k]);
    f = select3(shrinks, map3(|d| map(|k| f[d][k] * s[k])), f);
    let w = &x.wsum;
    let wn = [
        map(|k| w[1][k] * n[2][k] - w[2][k] * n[1][k]),
        map(|k| w[2][k] * n[0][k] - w[0][k] * n[2][k]),
        map(|k| w[0][k] * n[1][k] - w[1][k] * n[0][k]),
    ];
    let mut vt = map3(|d| map(|k| x.dv[d][k] - wn[d][k]));
    let vtn = dot(&vt, n);
    for d in 0..3 {
        vt[d] = map(|k| vt[d][k] - vtn[k] * n[d][k]);
        f[d] = map(|k| f[d][k] - kt[k] * vt[d][k] * dt);
    }
    let cap = map(|k| law.friction * fel[k]);
    let eta_t = map(|k| law.tangential_damping * c[k]);
    let fd = map3(|d| map(|k| -eta_t[k] * vt[d][k]));
    let tot = map3(|d| map(|k| f[d][k] + fd[d][k]));
    let m2 = dot(&tot, &tot);
    let slides = mask(|k| m2[k] > cap[k] * cap[k]);
    let s = map(|k| cap[k] / m2[k].sqrt());
    let capped = map3(|d| map(|k| tot[d][k] * s[k]));
    let f_capped = map3(|d| map(|k| capped[d][k] - fd[d][k]));
    (
        select3(slides, capped, tot),
        select3(slides, f_capped, f),
        kt,
    )
}
