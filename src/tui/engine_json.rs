//! The app's [`Outcome`] from the engine's report in its `cempack solve --json` shape,
//! for clients that get a report rather than the engine's parts.

use super::compute::Outcome;

/// The app's [`Outcome`] from the engine's report in its `cempack solve --json` shape
/// (issue 4: the `network` keys plus `bulk_pa`, `shear_pa`, …, `<key>_std` with several
/// samples, `solver` {method, iterations, rel_residual, time_ms}). Reading the documented
/// keys keeps the app independent of the report's Rust layout. Missing or null keys stay
/// `None` (shown as not available).
pub fn outcome_from_json(report: &serde_json::Value) -> Outcome {
    use super::compute::{Numbers, Val};
    let n_samples = report
        .get("n_samples")
        .and_then(serde_json::Value::as_u64)
        .unwrap_or(1) as usize;
    let num = |k: &str| report.get(k).and_then(serde_json::Value::as_f64);
    let val = |k: &str| {
        num(k).filter(|v| v.is_finite()).map(|v| Val {
            v,
            std: num(&format!("{k}_std")).filter(|_| n_samples > 1),
        })
    };
    let numbers = Numbers {
        z: val("z"),
        z_star: val("z_star"),
        x1: val("x1"),
        saturation: val("saturation"),
        kn_mean: val("kn_mean_egr"),
        kt_mean: val("kt_mean_egr"),
        bulk_pa: val("bulk_pa"),
        shear_pa: val("shear_pa"),
        bulk0_pa: val("bulk_uncemented_pa"),
        shear0_pa: val("shear_uncemented_pa"),
        bulk_voigt_pa: val("bulk_voigt_pa"),
        shear_voigt_pa: val("shear_voigt_pa"),
        bulk_reuss_pa: val("bulk_reuss_pa"),
        bulk_dn_pa: val("bulk_dn_pa"),
        shear_dn_pa: val("shear_dn_pa"),
        poisson: val("poisson"),
        vp_m_s: val("vp_m_s"),
        vs_m_s: val("vs_m_s"),
    };
    let note = match report.get("solver") {
        Some(s) if s.is_object() => {
            let f = |k: &str| s.get(k).and_then(serde_json::Value::as_f64);
            format!(
                "{} · {} it · residual {:.1e} · {:.0} ms",
                s.get("method").and_then(|m| m.as_str()).unwrap_or("solver"),
                f("iterations").unwrap_or(f64::NAN),
                f("rel_residual").unwrap_or(f64::NAN),
                f("time_ms").unwrap_or(f64::NAN),
            )
        }
        _ => String::new(),
    };
    let notes: Vec<&str> = report
        .get("notes")
        .and_then(|n| n.as_array())
        .map(|a| a.iter().filter_map(|x| x.as_str()).collect())
        .unwrap_or_default();
    let note = match (note.is_empty(), notes.first()) {
        (true, Some(n)) => n.to_string(),
        (false, Some(n)) => format!("{note} · {n}"),
        _ => note,
    };
    Outcome {
        numbers,
        samples: n_samples,
        note,
        ..Outcome::default()
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn report_keys_map_onto_the_results_panel() {
        let r = serde_json::json!({
            "z": 5.2, "z_star": 5.5, "x1": 0.04, "saturation": 0.03,
            "kn_mean_egr": 0.09, "kt_mean_egr": 0.03,
            "bulk_pa": 1.0e9, "bulk_pa_std": 2.0e7, "shear_pa": null,
            "bulk_uncemented_pa": 1.0e8, "n_samples": 5,
            "solver": {"method": "pcg", "iterations": 42, "rel_residual": 1e-8, "time_ms": 55.0},
            "notes": ["3 bonds extrapolated"]
        });
        let o = outcome_from_json(&r);
        let n = &o.numbers;
        assert_eq!(n.bulk_pa.unwrap().std, Some(2.0e7));
        assert_eq!(n.z.unwrap().v, 5.2);
        assert!(n.shear_pa.is_none(), "null stays not available");
        assert!(n.vp_m_s.is_none(), "absent stays not available");
        assert_eq!(o.samples, 5);
        assert!(
            o.note.contains("pcg") && o.note.contains("42 it") && o.note.contains("extrapolated")
        );
    }
}
