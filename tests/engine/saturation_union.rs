//! The union saturation (overlapping bridges counted once) against the paper's pairwise
//! sum: equal where no two bridges on a grain can meet (α ≤ 0.5), a few per cent lower at
//! α = 0.6, with a stated Monte Carlo error well below the difference.

use crate::cli_json::cempack;

fn network(alpha: &str, h0: &str) -> serde_json::Value {
    let args = [
        "solve",
        "--bridging",
        "--alpha",
        alpha,
        "--h0",
        h0,
        "--instant",
        "--saturation-union",
        "--json",
    ];
    cempack(&args)
}

#[test]
fn union_equals_the_sum_without_overlaps_and_is_lower_with_them() {
    let v = network("0.45", "0.05");
    let (s, u) = (
        v["saturation"].as_f64().unwrap(),
        v["saturation_union"].as_f64().unwrap(),
    );
    assert_eq!(v["saturation_union_error"].as_f64(), Some(0.0));
    assert!((u / s - 1.0).abs() < 1e-12, "α 0.45: {u} vs {s}");

    let v = network("0.6", "0.05");
    let s = v["saturation"].as_f64().unwrap();
    let u = v["saturation_union"].as_f64().unwrap();
    let e = v["saturation_union_error"].as_f64().unwrap();
    let over = s / u - 1.0;
    assert!(
        over > 0.01 && over < 0.15,
        "α 0.6: pairwise over-counts by {over}"
    );
    assert!(
        e > 0.0 && e < 0.05 * (s - u),
        "error {e} vs difference {}",
        s - u
    );
}

#[test]
fn union_is_reproducible() {
    let a = network("0.6", "0.01");
    let b = network("0.6", "0.01");
    assert_eq!(a["saturation_union"], b["saturation_union"]);
}
