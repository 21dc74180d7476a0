"""sweep() and sensitivity() against `cempack sweep`."""

import json

import pytest

import cempack
from conftest import rel, run_cli, without_provenance


def _jsonl(*args):
    return [
        without_provenance(json.loads(line))
        for line in run_cli(*args).stdout.splitlines()
        if line.strip()
    ]


def _same_row(got, want, where):
    assert set(got) == set(want), (where, set(got) ^ set(want))
    for k, v in want.items():
        if "time_ms" in k:
            continue
        g = got[k]
        if isinstance(v, float) and isinstance(g, float):
            assert rel(g, v) <= 1e-12, (where, k, g, v)
        else:
            assert g == v, (where, k, g, v)


@pytest.mark.parametrize(
    "kw, flags, values",
    [
        (dict(), [], [0.005, 0.02, 0.04]),
        # Every sample of a state, asked for in both (one sample is the default of each).
        (dict(state=2, samples="all"), ["--state", "2", "--samples", "all"], [0.005, 0.02]),
    ],
)
def test_sweep_equals_the_command_line_row_for_row(kw, flags, values):
    reports = cempack.sweep(cempack.Scenario(**kw), "h0", values)
    rows = _jsonl("sweep", *flags, "--param", "h0", "--values", ",".join(map(str, values)),
                  "--jsonl", "--wide")
    assert len(reports) == len(rows) == len(values)
    for k, (r, want) in enumerate(zip(reports, rows)):
        _same_row(r.to_row(), want, k)
        assert r.to_row()["sweep_value"] == values[k]
    assert len(reports[0].samples) == (5 if kw else 1)


def test_sweep_reports_and_workers():
    one = cempack.sweep(cempack.Scenario(), "c0", [0.5, 1.0], workers=1)
    two = cempack.sweep(cempack.Scenario(), "c0", [0.5, 1.0], workers=2)
    for a, b in zip(one, two):
        assert rel(a.bulk_pa, b.bulk_pa) < 1e-9
    assert one[0].bulk_pa < one[1].bulk_pa
    single = cempack.solve(cempack.Scenario(c0=0.5))
    assert rel(single.bulk_pa, one[0].bulk_pa) <= 1e-12


def test_sweep_refuses_bad_values_before_running():
    with pytest.raises(ValueError, match="invalid parameter h0 = 0.5"):
        cempack.sweep(cempack.Scenario(), "h0", [0.01, 0.5])
    with pytest.raises(ValueError, match="invalid parameter param = beta"):
        cempack.sweep(cempack.Scenario(), "beta", [1.0])
    with pytest.raises(ValueError, match="workers"):
        cempack.sweep(cempack.Scenario(), "h0", [0.01], workers=0)


def test_sensitivity_equals_the_command_line():
    rows = cempack.sensitivity(cempack.Scenario(), params="all", step=0.05)
    want = _jsonl("sweep", "--param", "all", "--sensitivity", "5", "--one-sample", "--jsonl")
    assert len(rows) == len(want)
    for k, (g, w) in enumerate(zip(rows, want)):
        _same_row(g, w, k)
    assert {r["param"] for r in rows} >= {"h0", "c0"}


def test_to_pandas_has_the_sweep_columns():
    pd = pytest.importorskip("pandas")
    reports = cempack.sweep(cempack.Scenario(), "c0", [0.5, 1.0])
    df = cempack.to_pandas(reports)
    assert isinstance(df, pd.DataFrame) and len(df) == 2
    assert list(df["sweep_value"]) == [0.5, 1.0]
    assert df["bulk_pa"].iloc[1] == reports[1].bulk_pa
    sens = cempack.to_pandas(cempack.sensitivity(cempack.Scenario(), params="c0"))
    assert set(sens["param"]) == {"c0"}
