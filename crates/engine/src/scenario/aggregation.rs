//! What each number of a report over several samples is: a mean (with its spread as
//! `<key>_std`, the sample standard deviation), a sum, a maximum, or the first sample's.
//! Serialised as the report's `aggregation` object, key → how it was combined.

use serde::{Serialize, Serializer};

/// The estimator of every `<key>_std`.
pub const STD_ESTIMATOR: &str =
    "sample standard deviation over the samples (n − 1 denominator; n = n_samples)";

/// How the values of a report over several samples were combined, by key (a key of the
/// report, `solver.<key>` for the solver's, `<key>_std` for the spreads). Empty for one
/// sample, where every value is that sample's.
#[derive(Clone, Debug, Default, PartialEq)]
pub struct Aggregation(pub Vec<(&'static str, String)>);

impl Aggregation {
    /// The combination rules of a report over the samples `samples` (at least two).
    pub fn over(samples: &[usize], with_solver: bool) -> Aggregation {
        if samples.len() < 2 {
            return Aggregation::default();
        }
        let first = format!("sample {} only (the first averaged)", samples[0]);
        let mut v: Vec<(&'static str, String)> = vec![
            (
                "values",
                "mean over the samples, except the keys listed here".into(),
            ),
            ("<key>_std", STD_ESTIMATOR.into()),
            (
                "elastic_tensor_pa",
                "mean over the samples, entry by entry".into(),
            ),
            ("kn", first.clone()),
            ("kt", first.clone()),
        ];
        if with_solver {
            v.extend([
                ("solver.iterations", "sum over the samples".to_string()),
                ("solver.time_ms", "sum over the samples".to_string()),
                (
                    "solver.rel_residual",
                    "maximum over the samples".to_string(),
                ),
                (
                    "solver.converged",
                    "true if every sample converged".to_string(),
                ),
                ("solver.threads", "maximum over the samples".to_string()),
                ("solver.method", first.clone()),
                ("solver.floppy_modes", first.clone()),
                ("solver.n_grains", first.clone()),
                ("solver.n_bonds", first),
            ]);
        }
        Aggregation(v)
    }

    /// Whether there is nothing to say (one sample).
    pub fn is_empty(&self) -> bool {
        self.0.is_empty()
    }

    /// The rule of `key`, if it is not a plain mean.
    pub fn get(&self, key: &str) -> Option<&str> {
        self.0
            .iter()
            .find(|(k, _)| *k == key)
            .map(|(_, r)| r.as_str())
    }
}

impl Serialize for Aggregation {
    fn serialize<S: Serializer>(&self, s: S) -> Result<S::Ok, S::Error> {
        use serde::ser::SerializeMap;
        let mut m = s.serialize_map(Some(self.0.len()))?;
        for (k, r) in &self.0 {
            m.serialize_entry(k, r)?;
        }
        m.end()
    }
}
