//! Sweep engine pieces without solves: parameter parsing, job building, flattening, CSV and
//! JSON-lines round trips, merging.

use cempack::network::Morphology;
use cempack::scenario::{PackSource, Report, SampleValues, Scenario};
use cempack::sweep::{self, Param, rows};
use serde_json::json;

#[test]
fn ranges_and_lists_parse() {
    assert_eq!(
        sweep::parse_range("0:1:3", false).unwrap(),
        vec![0.0, 0.5, 1.0]
    );
    let l = sweep::parse_range("0.01:1:3", true).unwrap();
    assert!((l[1] - 0.1).abs() < 1e-12, "{l:?}");
    assert_eq!(
        sweep::parse_values("0.1, 0.2,0.4").unwrap(),
        vec![0.1, 0.2, 0.4]
    );
    assert!(
        sweep::parse_range("0:1:3", true).is_err(),
        "log range through 0"
    );
    assert!(sweep::parse_range("0:1", false).is_err());
    assert!(sweep::parse_values("0.1,x").is_err());
}

#[test]
fn params_apply_to_the_scenario_and_bad_values_are_refused() {
    let base = Scenario::default();
    let s = Param::Alpha.apply(&base, 0.4).unwrap();
    assert_eq!(
        s.morphology,
        Morphology::Bridging {
            alpha: 0.4,
            h0_d: 0.01
        }
    );
    // A parameter of the other morphology is refused, never run as that morphology.
    let e = Param::Delta.apply(&base, 0.02).unwrap_err().to_string();
    assert!(e.contains("delta") && e.contains("coating"), "{e}");
    let coating = Scenario {
        morphology: Morphology::Coating { delta: 0.01 },
        ..Scenario::default()
    };
    let s = Param::Delta.apply(&coating, 0.02).unwrap();
    assert_eq!(s.morphology, Morphology::Coating { delta: 0.02 });
    for p in [Param::Alpha, Param::H0] {
        let e = p.apply(&s, 0.05).unwrap_err().to_string();
        assert!(e.contains("bridging"), "{e}");
    }
    let s = Param::H0.apply(&base, 0.05).unwrap();
    assert_eq!(
        s.morphology,
        Morphology::Bridging {
            alpha: 0.2,
            h0_d: 0.05
        }
    );
    assert_eq!(
        Param::CementG
            .apply(&base, 1e9)
            .unwrap()
            .materials
            .cement
            .shear_pa,
        1e9
    );
    assert_eq!(Param::C0.apply(&base, 0.0).unwrap().c0, 0.0);
    assert_eq!(
        Param::State.apply(&base, 3.0).unwrap().source,
        PackSource::State(3)
    );
    assert!(Param::State.apply(&base, 2.5).is_err());
    assert!(Param::Alpha.apply(&base, 1.5).is_err());
    assert!(Param::CementNu.apply(&base, 0.7).is_err());
    // Sweep names are the flag names; the older short names stay accepted.
    assert_eq!(Param::parse("alpha").unwrap(), Param::Alpha);
    assert_eq!(Param::parse("a").unwrap(), Param::Alpha);
    assert_eq!(Param::parse("gc").unwrap(), Param::CementG);
    assert_eq!(Param::parse("cement-nu").unwrap(), Param::CementNu);
    assert!(Param::parse("b").is_err());
    let jobs = sweep::jobs(&base, Param::Alpha, &[0.1, 0.2]).unwrap();
    assert_eq!(jobs.len(), 2);
    assert!(
        sweep::jobs(&base, Param::Alpha, &[0.1, -1.0]).is_err(),
        "one bad value refuses all"
    );
}

#[test]
fn flatten_csv_and_jsonl_round_trip() {
    let report = Report {
        values: SampleValues {
            bulk_pa: Some(1.5e9),
            elastic_tensor_pa: Some([[2.0; 6]; 6]),
            ..SampleValues::default()
        },
        notes: vec!["a, \"b\"".into()],
        ..Report::default()
    };
    let job = &sweep::jobs(&Scenario::default(), Param::Alpha, &[0.3]).unwrap()[0];
    let mut row = rows::row(job, &report);
    assert_eq!(row["bulk_pa"], json!(1.5e9));
    assert_eq!(row["elastic_tensor_pa.0.1"], json!(2.0));
    assert_eq!(row["sweep_value"], json!(0.3));
    assert_eq!(row["sweep_param"], json!("alpha"));
    // Nested values flatten with dots; text with commas and quotes survives the CSV.
    rows::flatten_into(
        "",
        &json!({"kn": {"mean": 0.2}, "note": "a, \"b\"", "x": null}),
        &mut row,
    );
    assert_eq!(row["kn.mean"], json!(0.2));
    let mut csv = Vec::new();
    rows::write_csv(std::slice::from_ref(&row), &mut csv).unwrap();
    let text = String::from_utf8(csv).unwrap();
    let header = text.lines().next().unwrap();
    assert!(
        header.contains("bulk_pa [Pa]") && header.contains("in_h0_d [d]"),
        "{header}"
    );
    assert!(header.contains("note [-]"), "{header}");
    let back = rows::parse_csv(&text, "t.csv").unwrap();
    assert_eq!(back[0]["bulk_pa"], json!(1.5e9));
    assert_eq!(back[0]["note"], json!("a, \"b\""));
    assert_eq!(back[0]["x"], json!(null));
    let mut jl = Vec::new();
    rows::write_jsonl(std::slice::from_ref(&row), &mut jl).unwrap();
    let back = rows::parse_jsonl(std::str::from_utf8(&jl).unwrap(), "t.jsonl").unwrap();
    assert_eq!(back[0], row);
}

#[test]
fn merge_restores_sweep_order_across_formats() {
    let dir = tempfile::tempdir().unwrap();
    let jobs = sweep::jobs(&Scenario::default(), Param::Alpha, &[0.1, 0.2, 0.3]).unwrap();
    let r: Vec<rows::Row> = jobs
        .iter()
        .map(|j| {
            let r = Report {
                values: SampleValues {
                    bulk_pa: Some(j.value * 10.0),
                    ..SampleValues::default()
                },
                ..Report::default()
            };
            rows::row(j, &r)
        })
        .collect();
    let (p1, p2) = (dir.path().join("a.csv"), dir.path().join("b.jsonl"));
    let mut f = std::fs::File::create(&p1).unwrap();
    rows::write_csv(&[r[2].clone(), r[0].clone()], &mut f).unwrap();
    let mut f = std::fs::File::create(&p2).unwrap();
    rows::write_jsonl(&[r[1].clone()], &mut f).unwrap();
    let m = rows::merge(&[p1.as_path(), p2.as_path()]).unwrap();
    let v: Vec<f64> = m.iter().map(|r| r["bulk_pa"].as_f64().unwrap()).collect();
    assert_eq!(v, vec![1.0, 2.0, 3.0]);
}
