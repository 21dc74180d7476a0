//! A report over several samples says what each number is: means with their spread (the
//! sample standard deviation, n − 1), and the sums, maxima and first-sample values named
//! under `aggregation`.

use serde_json::Value;
use std::process::Command;

fn json(args: &[&str]) -> Value {
    let o = Command::new(env!("CARGO_BIN_EXE_cempack"))
        .args(args)
        .env_remove("CEMPACK_ASSETS")
        .output()
        .unwrap();
    assert!(
        o.status.success(),
        "{args:?}: {}",
        String::from_utf8_lossy(&o.stderr)
    );
    serde_json::from_slice(&o.stdout).unwrap()
}

fn close(a: f64, b: f64) -> bool {
    (a - b).abs() <= 1e-9 * b.abs().max(1.0)
}

#[test]
fn an_all_samples_report_names_how_it_combined_the_samples() {
    let base = ["solve", "--state", "1", "--tol", "1e-3", "--json"];
    let all = json(&[&base[..], &["--samples", "all"]].concat());
    let agg = &all["aggregation"];
    assert_eq!(agg["solver.iterations"], "sum over the samples");
    assert_eq!(agg["solver.rel_residual"], "maximum over the samples");
    assert_eq!(agg["kn"], "sample 0 only (the first averaged)");
    assert!(
        agg["<key>_std"].as_str().unwrap().contains("n − 1"),
        "{agg}"
    );
    let ones: Vec<Value> = (0..5)
        .map(|k| json(&[&base[..], &["--sample", &k.to_string()]].concat()))
        .collect();
    assert!(
        ones.iter().all(|o| o.get("aggregation").is_none()),
        "one sample: no rules"
    );
    // What the rules say holds: the iterations are the sum, the residual the maximum, the
    // distributions sample 0's, K the mean and its spread the n − 1 standard deviation.
    let its: u64 = ones
        .iter()
        .map(|o| o["solver"]["iterations"].as_u64().unwrap())
        .sum();
    assert_eq!(all["solver"]["iterations"].as_u64(), Some(its));
    let worst = ones
        .iter()
        .map(|o| o["solver"]["rel_residual"].as_f64().unwrap())
        .fold(0.0, f64::max);
    assert_eq!(all["solver"]["rel_residual"].as_f64(), Some(worst));
    assert_eq!(all["kn"], ones[0]["kn"]);
    let k: Vec<f64> = ones
        .iter()
        .map(|o| o["bulk_pa"].as_f64().unwrap())
        .collect();
    let mean = k.iter().sum::<f64>() / 5.0;
    let std = (k.iter().map(|x| (x - mean).powi(2)).sum::<f64>() / 4.0).sqrt();
    assert!(close(all["bulk_pa"].as_f64().unwrap(), mean), "{k:?}");
    assert!(close(all["bulk_pa_std"].as_f64().unwrap(), std), "{k:?}");
}
