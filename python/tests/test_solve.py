"""solve() against `cempack solve --json`, the report's attributes and the tensor."""

import numpy as np
import pytest

import cempack
from conftest import ROOT, cli_json, rel

CASES = {
    "bridging": (dict(alpha=0.3, h0=0.02), ["--alpha", "0.3", "--h0", "0.02"]),
    "coating": (dict(delta=0.02), ["--delta", "0.02"]),
}


@pytest.mark.parametrize("case", sorted(CASES))
def test_solve_equals_the_command_line(case):
    kw, flags = CASES[case]
    r = cempack.solve(cempack.Scenario(**kw))
    want = cli_json("solve", "--json", *flags)
    for key in ("bulk_pa", "shear_pa", "z", "saturation"):
        got = getattr(r, key)
        assert rel(got, want[key]) <= 1e-12, (case, key, got, want[key])
    assert r.n_bonds == want["n_bonds"]
    # Every key of the command line's report is an attribute, with its value.
    for key, v in want.items():
        if key in ("time_ms", "solver", "kn", "kt", "elastic_tensor_pa"):
            continue
        got = getattr(r, key)
        if isinstance(v, float):
            assert rel(got, v) <= 1e-10, (case, key, got, v)
        else:
            assert r.to_dict()[key] == v, (case, key)
    # The warnings of the command line, as records.
    assert [w.reason for w in r.warnings] == [w["reason"] for w in want["warnings"]]


def test_report_tensor_dict_and_repr():
    r = cempack.solve()
    t = r.elastic_tensor_pa
    assert isinstance(t, np.ndarray) and t.shape == (6, 6)
    iso_k = (t[:3, :3].sum()) / 9.0
    assert rel(iso_k, r.bulk_pa) < 1e-9
    d = r.to_dict()
    assert d["bulk_pa"] == r.bulk_pa and isinstance(d["elastic_tensor_pa"], list)
    assert r.solver.iterations > 0 and r.solver.converged
    assert "K = " in repr(r) and "GPa" in repr(r)
    assert r.std("bulk_pa") is None and r.per_sample == []
    with pytest.raises(AttributeError):
        r.no_such_key


def test_instant_fidelity_has_estimates_and_no_moduli():
    r = cempack.solve(cempack.Scenario(), fidelity="instant")
    assert r.bulk_pa is None and r.solver is None and r.elastic_tensor_pa is None
    assert r.bulk_voigt_pa > 0 and r.fidelity == "instant"
    with pytest.raises(ValueError, match="invalid parameter fidelity = fast"):
        cempack.solve(cempack.Scenario(), fidelity="fast")


def test_all_samples_gives_means_and_spreads():
    s = cempack.Scenario(state=4, samples="all")
    r = cempack.solve(s, fidelity="instant")
    assert r.n_samples == len(r.per_sample) >= 2
    zs = [p.z for p in r.per_sample]
    assert rel(r.z, sum(zs) / len(zs)) < 1e-12
    assert r.std("z") == pytest.approx(np.std(zs, ddof=1), rel=1e-12)


def test_tol_overrides_the_scenario_and_is_checked():
    r = cempack.solve(cempack.Scenario(), tol=1e-4)
    assert r.solver.rel_residual <= 1e-4
    with pytest.raises(ValueError, match=r"invalid parameter tol = 2: must lie in"):
        cempack.solve(cempack.Scenario(), tol=2.0)


def test_a_sample_set_of_pack_files_is_the_command_lines():
    packs = [str(ROOT / "assets" / "states" / f"s1_{k}.cpk") for k in range(3)]
    s = cempack.Scenario(pack=packs, samples="all", tol=1e-4, no_uncemented=True)
    assert s.to_flags()["pack"] == packs
    assert cempack.Scenario(**s.to_flags()) == s
    r = cempack.solve(s)
    flags = [f for p in packs for f in ("--pack", p)]
    want = cli_json("solve", "--json", "--samples", "all", "--tol", "1e-4",
                    "--no-uncemented", *flags)
    assert r.n_samples == 3 == want["n_samples"]
    for key in ("bulk_pa", "shear_pa", "bulk_pa_std"):
        assert rel(getattr(r, key), want[key]) <= 1e-12, key
    with pytest.raises(ValueError, match="sample set"):
        cempack.Scenario(pack=packs[:2])
