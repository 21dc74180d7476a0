use super::*;

fn given(v: &[(&str, FlagValue)]) -> Result<Given> {
    let pairs: Vec<(String, FlagValue)> =
        v.iter().map(|(n, x)| (n.to_string(), x.clone())).collect();
    Given::from_pairs(&pairs)
}

fn applied(base: Scenario, v: &[(&str, FlagValue)]) -> Result<Scenario> {
    apply(base, &given(v)?)
}

#[test]
fn of_then_apply_gives_the_scenario_back() {
    let mut coat = Scenario {
        source: PackSource::State(4),
        samples: Samples::All,
        morphology: Morphology::Coating { delta: 0.02 },
        model: BondModelKind::Slab,
        c0: 0.5,
        ..Scenario::default()
    };
    coat.references.rigid = true;
    coat.references.uncemented = false;
    coat.materials.grain.density_kg_m3 = 2650.0;
    for s in [Scenario::default(), coat] {
        let f: Vec<(String, FlagValue)> = of(&s).into_iter().map(|(n, v)| (n.into(), v)).collect();
        assert_eq!(
            apply(Scenario::default(), &Given::from_pairs(&f).unwrap()).unwrap(),
            s
        );
    }
}

#[test]
fn flags_combine_as_on_the_command_line() {
    use FlagValue::{Number as N, Switch as B, Text as T};
    let coat = applied(Scenario::default(), &[("delta", N(0.01))]).unwrap();
    assert_eq!(coat.morphology, Morphology::Coating { delta: 0.01 });
    let back = applied(coat.clone(), &[("alpha", N(0.3))]).unwrap();
    assert_eq!(
        back.morphology,
        Morphology::Bridging {
            alpha: 0.3,
            h0_d: 0.01
        }
    );
    let msg = |r: Result<Scenario>| r.unwrap_err().to_string();
    assert_eq!(
        msg(applied(Scenario::default(), &[("coating", B(true))])),
        "invalid parameter coating = : needs --delta"
    );
    assert_eq!(
        msg(applied(
            Scenario::default(),
            &[("alpha", N(0.3)), ("delta", N(0.01))]
        )),
        "invalid parameter morphology = --alpha --delta: --alpha ask for bridging and \
         --delta for coating: choose one"
    );
    assert_eq!(
        msg(applied(Scenario::default(), &[("h0", N(0.3))])),
        "invalid parameter h0 = 0.3: must lie in [0, 0.2] (d)"
    );
    assert_eq!(
        msg(applied(Scenario::default(), &[("state", N(9.0))])),
        "invalid parameter state = 9: must lie in [1, 8]"
    );
    assert!(msg(applied(Scenario::default(), &[("state", N(2.5))])).contains("whole"));
    assert!(
        msg(applied(
            Scenario::default(),
            &[("sample", N(1.0)), ("samples", T("all".into()))]
        ))
        .contains("conflicts with --sample 1")
    );
    assert!(
        msg(applied(
            Scenario::default(),
            &[("state", N(2.0)), ("pack", T("p.cpk".into()))]
        ))
        .contains("conflicts with --state 2")
    );
    let e = given(&[("samples", T("two".into()))]).unwrap_err();
    assert!(e.to_string().contains("the only value is `all`"));
    let e = given(&[("sample", N(-1.0))]).unwrap_err();
    assert!(e.to_string().contains("whole number"));
    let e = given(&[("alpha", B(true))]).unwrap_err();
    assert!(e.to_string().contains("must be a number"));
    let e = given(&[("beta", N(1.0))]).unwrap_err();
    assert!(e.to_string().contains("is not a scenario flag"));
    let off = applied(Scenario::default(), &[("no-uncemented", B(true))]).unwrap();
    assert!(!off.references.uncemented);
    let on = applied(off, &[("no-uncemented", B(false))]).unwrap();
    assert!(on.references.uncemented);
}

#[test]
fn every_flag_has_help_a_kind_and_one_name() {
    let flags = all();
    for f in &flags {
        assert!(!f.help().is_empty(), "{}", f.name());
        assert_eq!(find(f.name()), Some(*f));
    }
    let mut names: Vec<&str> = flags.iter().map(|f| f.name()).collect();
    names.sort();
    names.dedup();
    assert_eq!(names.len(), flags.len(), "a flag named twice");
    assert_eq!(find("state").map(Flag::kind), Some(FlagKind::Whole));
    assert_eq!(find("alpha").map(Flag::kind), Some(FlagKind::Number));
    assert_eq!(Reference::NoUncemented.name(), "no-uncemented");
}
