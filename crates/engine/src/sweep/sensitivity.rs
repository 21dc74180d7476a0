//! Local sensitivities d ln K / d ln x and d ln G / d ln x of the moduli to one scenario
//! parameter x, by central differences: x₀(1 ± h) and, to check that h lies in the linear
//! range, x₀(1 ± h/2). For a smooth response the two estimates differ by O(h²); a large
//! difference means the step crosses a discontinuity (e.g. h0 adding bonds one by one) or
//! the response is strongly curved.

use super::Param;
use crate::error::{Error, Result};
use crate::scenario::{Report, Scenario};
use serde::Serialize;

/// The value of `param` in `s` (in [`Param::unit`]); an error when `s` does not have it
/// (α or h0 of a coating scenario, Δ of a bridging one) or it is not continuous (the state).
pub fn base_value(param: Param, s: &Scenario) -> Result<f64> {
    use crate::catalogue::Belongs;
    let no = |why: &str| Error::param("sensitivity", param.name(), why);
    if param.def().integer {
        return Err(no("is not a continuous parameter"));
    }
    let Some(v) = param.get(s) else {
        return Err(no(match param.def().belongs {
            Belongs::Bridging => "needs a bridging scenario",
            Belongs::Coating => "needs a coating scenario",
            Belongs::Any => "is not set in this scenario",
        }));
    };
    if !(v > 0.0 && v.is_finite()) {
        return Err(no(&format!("needs a base value > 0 (it is {v})")));
    }
    Ok(v)
}

/// The four values x₀(1 − h), x₀(1 + h), x₀(1 − h/2), x₀(1 + h/2) for a step of `pct` %.
pub fn values(x0: f64, pct: f64) -> Result<Vec<f64>> {
    if !(pct > 0.0 && pct < 50.0) {
        return Err(Error::param(
            "sensitivity",
            pct,
            "the step must lie in (0, 50) %",
        ));
    }
    let h = pct / 100.0;
    Ok(vec![
        x0 * (1.0 - h),
        x0 * (1.0 + h),
        x0 * (1.0 - h / 2.0),
        x0 * (1.0 + h / 2.0),
    ])
}

/// One central-difference estimate.
#[derive(Clone, Debug, PartialEq, Serialize)]
pub struct Slope {
    /// Relative step h, percent.
    pub step_pct: f64,
    pub x_lo: f64,
    pub x_hi: f64,
    /// (ln K(x_hi) − ln K(x_lo)) / (ln x_hi − ln x_lo), dimensionless.
    pub dlnk_dlnx: f64,
    /// The same for G.
    pub dlng_dlnx: f64,
}

impl Slope {
    /// The larger of |d ln K/d ln x| and |d ln G/d ln x|: what the rankings sort by
    /// (−1 when not finite, so such a slope ranks last).
    pub fn magnitude(&self) -> f64 {
        let m = self.dlnk_dlnx.abs().max(self.dlng_dlnx.abs());
        if m.is_finite() { m } else { -1.0 }
    }
}

/// A modulus of a report (`bulk_pa` or `shear_pa`), which must be there and > 0.
fn modulus(v: Option<f64>, key: &str) -> Result<f64> {
    v.filter(|v| *v > 0.0)
        .ok_or_else(|| Error::Numerical(format!("sensitivity: {key} is missing or ≤ 0")))
}

/// One central-difference estimate from the moduli `lo` = (K, G) at `x_lo` and `hi` at
/// `x_hi` (Pa, or any one unit): d ln y / d ln x ≈ (ln y(x_hi) − ln y(x_lo)) /
/// (ln x_hi − ln x_lo). Moduli must be > 0 and finite.
pub fn slope(step_pct: f64, x_lo: f64, x_hi: f64, lo: (f64, f64), hi: (f64, f64)) -> Result<Slope> {
    let positive = |v: f64, what: &str| {
        if v > 0.0 && v.is_finite() {
            Ok(v)
        } else {
            Err(Error::Numerical(format!(
                "sensitivity: {what} is {v}, not a positive modulus"
            )))
        }
    };
    let d = |a: f64, b: f64, what: &str| -> Result<f64> {
        let (a, b) = (positive(a, what)?, positive(b, what)?);
        Ok((b.ln() - a.ln()) / (x_hi.ln() - x_lo.ln()))
    };
    Ok(Slope {
        step_pct,
        x_lo,
        x_hi,
        dlnk_dlnx: d(lo.0, hi.0, "K")?,
        dlng_dlnx: d(lo.1, hi.1, "G")?,
    })
}

/// The slopes at steps h and h/2 from the reports of [`values`] (same order).
pub fn slopes(pct: f64, xs: &[f64], reports: &[Report]) -> Result<Vec<Slope>> {
    if xs.len() != 4 || reports.len() != 4 {
        return Err(Error::Numerical("sensitivity needs four points".into()));
    }
    let moduli = |r: &Report| -> Result<(f64, f64)> {
        Ok((
            modulus(r.values.bulk_pa, "bulk_pa")?,
            modulus(r.values.shear_pa, "shear_pa")?,
        ))
    };
    let mut v = Vec::new();
    for (i, step) in [(0, pct), (2, pct / 2.0)] {
        v.push(slope(
            step,
            xs[i],
            xs[i + 1],
            moduli(&reports[i])?,
            moduli(&reports[i + 1])?,
        )?);
    }
    Ok(v)
}

/// The continuous parameters of `s`: those with a slider in the application (catalogue
/// order) that belong to its morphology — α and h0 for bridging or Δ for coating, then
/// G_c, ν_c and c0.
pub fn params_of(s: &Scenario) -> Vec<Param> {
    Param::ALL
        .into_iter()
        .filter(|p| p.def().slider.is_some() && p.fits(s.morphology))
        .collect()
}

/// One parameter's line of the ranking: its base value and slopes at h and h/2, or why
/// it has none.
pub type Ranked = (Param, std::result::Result<(f64, Vec<Slope>), String>);

/// A plain-text table ranking the parameters by the larger of |d ln K/d ln x| and
/// |d ln G/d ln x| at step h (those without a slope last, with the reason).
pub fn ranking_table(pct: f64, rows: &[Ranked]) -> String {
    let size = |r: &Ranked| match &r.1 {
        Ok((_, sl)) => sl.first().map_or(-1.0, Slope::magnitude),
        Err(_) => -1.0,
    };
    let mut order: Vec<&Ranked> = rows.iter().collect();
    order.sort_by(|a, b| size(b).total_cmp(&size(a)));
    let mut s = format!(
        "sensitivities ranked: central differences d ln y / d ln x at ±{pct}% (±{}% in brackets)\n",
        pct / 2.0
    );
    s.push_str("param      x0            dlnK/dlnx          dlnG/dlnx\n");
    let pair = |a: f64, b: f64| format!("{a:.4} ({b:.4})");
    for (param, r) in order {
        match r {
            Ok((x0, sl)) if sl.len() == 2 => s.push_str(&format!(
                "{:<10} {:<13.6e} {:<18} {}\n",
                param.name(),
                x0,
                pair(sl[0].dlnk_dlnx, sl[1].dlnk_dlnx),
                pair(sl[0].dlng_dlnx, sl[1].dlng_dlnx)
            )),
            Ok(_) => {}
            Err(e) => s.push_str(&format!("{:<10} –  {e}\n", param.name())),
        }
    }
    s
}

/// A plain-text table of `slopes` for `param` at `x0`.
pub fn table(param: Param, x0: f64, slopes: &[Slope]) -> String {
    let unit = match param.unit() {
        "1" => String::new(),
        u => format!(" {u}"),
    };
    let mut s = format!(
        "sensitivity to {} at {} = {x0}{unit}: central differences d ln y / d ln x\n",
        param.name(),
        param.name(),
    );
    s.push_str("step      x-            x+            dlnK/dlnx   dlnG/dlnx\n");
    for sl in slopes {
        s.push_str(&format!(
            "±{:<7} {:<13.6e} {:<13.6e} {:<11.4} {:.4}\n",
            format!("{}%", sl.step_pct),
            sl.x_lo,
            sl.x_hi,
            sl.dlnk_dlnx,
            sl.dlng_dlnx
        ));
    }
    if let [a, b] = slopes {
        s.push_str(&format!(
            "linearity: |Δ| between the two steps {:.4} (K), {:.4} (G)\n",
            (a.dlnk_dlnx - b.dlnk_dlnx).abs(),
            (a.dlng_dlnx - b.dlng_dlnx).abs()
        ));
    }
    s
}
