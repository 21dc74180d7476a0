//! `cempack sweep --sensitivity`: the central differences recover the exponent of a power
//! law exactly, the base value is read from the scenario, and unusable parameters are
//! refused with a one-line error (exit 2).

use cempack::network::Morphology;
use cempack::scenario::{Report, SampleValues, Scenario};
use cempack::sweep::Param;
use cempack::sweep::sensitivity::{base_value, slopes, values};
use std::process::Command;

#[test]
fn power_law_exponents_are_recovered_at_both_steps() {
    let x0 = 0.2;
    let xs = values(x0, 5.0).unwrap();
    let want = [0.95 * x0, 1.05 * x0, 0.975 * x0, 1.025 * x0];
    for (x, w) in xs.iter().zip(want) {
        assert!((x - w).abs() <= 1e-15, "{x} vs {w}");
    }
    // K = 3 x^1.7, G = 2 x^-0.4: the log-log central difference is exact for a power law
    // (up to rounding, 1e-12).
    let reports: Vec<Report> = xs
        .iter()
        .map(|x: &f64| Report {
            values: SampleValues {
                bulk_pa: Some(3.0 * x.powf(1.7)),
                shear_pa: Some(2.0 * x.powf(-0.4)),
                ..SampleValues::default()
            },
            ..Report::default()
        })
        .collect();
    let s = slopes(5.0, &xs, &reports).unwrap();
    assert_eq!(s.len(), 2);
    assert_eq!((s[0].step_pct, s[1].step_pct), (5.0, 2.5));
    for sl in &s {
        assert!((sl.dlnk_dlnx - 1.7).abs() < 1e-12, "{sl:?}");
        assert!((sl.dlng_dlnx + 0.4).abs() < 1e-12, "{sl:?}");
    }
}

#[test]
fn base_values_come_from_the_scenario() {
    let s = Scenario::default();
    assert_eq!(base_value(Param::Alpha, &s).unwrap(), 0.2);
    assert_eq!(base_value(Param::H0, &s).unwrap(), 0.01);
    assert_eq!(base_value(Param::CementG, &s).unwrap(), 3.55e9);
    assert_eq!(base_value(Param::C0, &s).unwrap(), 1.0);
    assert!(
        base_value(Param::Delta, &s).is_err(),
        "Δ of a bridging scenario"
    );
    assert!(base_value(Param::State, &s).is_err());
    let c = Scenario {
        morphology: Morphology::Coating { delta: 0.01 },
        ..Scenario::default()
    };
    assert_eq!(base_value(Param::Delta, &c).unwrap(), 0.01);
    assert!(
        base_value(Param::Alpha, &c).is_err(),
        "α of a coating scenario"
    );
    let zero = Scenario {
        c0: 0.0,
        ..Scenario::default()
    };
    assert!(base_value(Param::C0, &zero).is_err(), "ln 0");
    assert!(values(1.0, 0.0).is_err() && values(1.0, 60.0).is_err());
}

#[test]
fn unusable_parameters_exit_2_with_one_line() {
    for args in [
        &["--param", "state", "--sensitivity", "5"][..],
        &["--param", "delta", "--bridging", "--sensitivity", "5"],
        &["--param", "gc", "--sensitivity", "-1"],
    ] {
        let o = Command::new(env!("CARGO_BIN_EXE_cempack"))
            .arg("sweep")
            .args(args)
            .output()
            .unwrap();
        assert_eq!(o.status.code(), Some(2), "{args:?}");
        let err = String::from_utf8_lossy(&o.stderr);
        assert_eq!(err.trim().lines().count(), 1, "{args:?}: {err}");
    }
}

/// `cempack sweep ARGS --jsonl` (default scenario with c0 = 0): one JSON value per line.
fn jsonl(args: &[&str]) -> Vec<serde_json::Value> {
    let o = Command::new(env!("CARGO_BIN_EXE_cempack"))
        .arg("sweep")
        .args(args)
        .args(["--c0", "0", "--jsonl"])
        .output()
        .unwrap();
    assert!(o.status.success(), "{}", String::from_utf8_lossy(&o.stderr));
    String::from_utf8(o.stdout)
        .unwrap()
        .lines()
        .map(|l| serde_json::from_str(l).unwrap())
        .collect()
}

#[test]
fn all_parameters_are_ranked_with_the_single_parameter_numbers_and_reasons() {
    let all = jsonl(&["--param", "all", "--sensitivity", "5"]);
    // Bridging: alpha, h0, cement-g, cement-nu with two steps each; c0 = 0 has no log
    // slope, and says why.
    let names: Vec<&str> = all.iter().filter_map(|v| v["param"].as_str()).collect();
    assert_eq!(
        names,
        [
            "alpha",
            "alpha",
            "h0",
            "h0",
            "cement-g",
            "cement-g",
            "cement-nu",
            "cement-nu",
            "c0"
        ]
    );
    let c0 = all.last().unwrap();
    assert!(
        c0["error"].as_str().unwrap().contains("base value > 0"),
        "{c0}"
    );
    // The same numbers as the parameter's own run (named by its older alias here).
    let gc = jsonl(&["--param", "gc", "--sensitivity", "5"]);
    let mine: Vec<&serde_json::Value> = all.iter().filter(|v| v["param"] == "cement-g").collect();
    for (a, b) in mine.iter().zip(&gc) {
        for k in ["dlnk_dlnx", "dlng_dlnx", "x_lo", "x_hi"] {
            let (x, y) = (a[k].as_f64().unwrap(), b[k].as_f64().unwrap());
            assert!((x - y).abs() <= 1e-9 * y.abs().max(1.0), "{k}: {x} vs {y}");
        }
    }
    assert_eq!(mine[0]["x0"].as_f64(), Some(3.55e9));
}
