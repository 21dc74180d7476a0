//! The app's [`Outcome`] from the engine's typed [`Report`]: the numbers on screen are the
//! fields `cempack solve --json` prints, with their spread over samples.

use crate::scenario::Report;
use crate::tui::worker::compute::{Numbers, Outcome, Val};

/// The app's [`Outcome`] from an engine report. Undefined values stay `None` (shown as not
/// available); the spread is shown only when several samples were averaged.
pub fn outcome_of(r: &Report) -> Outcome {
    let several = r.n_samples > 1;
    let val = |key: &str, x: Option<f64>| {
        x.filter(|v| v.is_finite()).map(|v| Val {
            v,
            std: r.std.get(key).filter(|_| several).map(|s| s.std),
        })
    };
    let (v, n) = (&r.values, &r.values.network);
    let numbers = Numbers {
        z: val("z", Some(n.z)),
        z_star: val("z_star", Some(n.z_star)),
        x1: val("x1", Some(n.x1)),
        saturation: val("saturation", Some(n.saturation)),
        kn_mean: val("kn_mean_egr", Some(n.kn_mean_egr)),
        kt_mean: val("kt_mean_egr", Some(n.kt_mean_egr)),
        bulk_pa: val("bulk_pa", v.bulk_pa),
        shear_pa: val("shear_pa", v.shear_pa),
        bulk0_pa: val("bulk_uncemented_pa", v.bulk_uncemented_pa),
        shear0_pa: val("shear_uncemented_pa", v.shear_uncemented_pa),
        bulk_voigt_pa: val("bulk_voigt_pa", v.bulk_voigt_pa),
        shear_voigt_pa: val("shear_voigt_pa", v.shear_voigt_pa),
        bulk_reuss_pa: val("bulk_reuss_pa", v.bulk_reuss_pa),
        bulk_dn_pa: val("bulk_dn_pa", v.bulk_dn_pa),
        shear_dn_pa: val("shear_dn_pa", v.shear_dn_pa),
        poisson: val("poisson", v.poisson),
        vp_m_s: val("vp_m_s", v.vp_m_s),
        vs_m_s: val("vs_m_s", v.vs_m_s),
        n_bonds: val("n_bonds", Some(n.n_bonds.value())),
        n_extrapolated: val("n_extrapolated", Some(n.n_extrapolated.value())),
    };
    let solver = r.solver.as_ref().map(|s| {
        format!(
            "{} · {} it · residual {:.1e} · {:.0} ms",
            s.method, s.iterations, s.rel_residual, s.time_ms
        )
    });
    let note = match (solver, r.notes.first()) {
        (None, Some(n)) => n.clone(),
        (Some(s), Some(n)) => format!("{s} · {n}"),
        (Some(s), None) => s,
        (None, None) => String::new(),
    };
    Outcome {
        numbers,
        samples: r.n_samples,
        note,
        report: Some(Box::new(r.clone())),
        ..Outcome::default()
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::scenario::{SampleValues, Spread, Stat};
    use crate::solver::SolverReport;

    #[test]
    fn report_fields_map_onto_the_results_panel() {
        let mut values = SampleValues {
            bulk_pa: Some(1.0e9),
            bulk_uncemented_pa: Some(1.0e8),
            ..SampleValues::default()
        };
        values.network.z = 5.2;
        let stat = Stat {
            mean: 1.0e9,
            std: 2.0e7,
            n: 5,
        };
        let r = Report {
            values,
            std: Spread(vec![("bulk_pa", stat)]),
            fidelity: "all-samples".into(),
            n_samples: 5,
            samples: vec![0, 1, 2, 3, 4],
            solver: Some(SolverReport {
                method: "pcg".into(),
                iterations: 42,
                rel_residual: 1e-8,
                time_ms: 55.0,
                converged: true,
                floppy_modes: 0,
                n_grains: 10,
                n_bonds: 20,
                note: None,
            }),
            per_sample: Vec::new(),
            notes: vec!["3 bonds extrapolated".into()],
            bond_forces: None,
        };
        let o = outcome_of(&r);
        let n = &o.numbers;
        assert_eq!(n.bulk_pa.unwrap().std, Some(2.0e7));
        assert_eq!(n.z.unwrap().v, 5.2);
        assert!(n.shear_pa.is_none(), "undefined stays not available");
        assert_eq!(o.samples, 5);
        assert!(
            o.note.contains("pcg") && o.note.contains("42 it") && o.note.contains("extrapolated")
        );
    }
}
