"""Scenario: keywords as the command line's flags, the engine's validator, presets."""

import pickle

import pytest

import cempack
from conftest import run_cli


def test_keywords_are_the_engines_flags_and_have_help():
    names = [f[0] for f in cempack.FLAGS]
    for n in ("state", "samples", "bridging", "alpha", "h0", "cement_g", "model", "c0", "tol"):
        assert n in names
    for name, _, help_line in cempack.FLAGS:
        assert help_line, name
        assert name in cempack.Scenario.__doc__


def test_flags_combine_as_on_the_command_line():
    s = cempack.Scenario(state=4, samples="all", bridging=True, alpha=0.2, h0=0.01,
                         cement_g=3.55e9, model="fit", c0=1.0)
    assert s.state == 4 and s.samples == "all" and s.alpha == 0.2 and s.delta is None
    c = s.replace(delta=0.02)
    assert c.coating is True and c.delta == 0.02 and c.alpha is None
    b = c.replace(alpha=0.3)
    assert b.bridging and b.alpha == 0.3 and b.h0 == 0.01
    assert cempack.Scenario(**s.to_flags()) == s
    assert s != c and "state=4" in repr(s)
    assert pickle.loads(pickle.dumps(c)) == c


@pytest.mark.parametrize(
    "kw, flags",
    [
        (dict(h0=0.3), ["--h0", "0.3"]),
        (dict(alpha=-0.1), ["--alpha", "-0.1"]),
        (dict(cement_nu=0.6), ["--cement-nu", "0.6"]),
        (dict(state=9), ["--state", "9"]),
        (dict(coating=True), ["--coating"]),
        (dict(alpha=0.3, delta=0.02), ["--alpha", "0.3", "--delta", "0.02"]),
        (dict(state=2, sample=1, samples="all"), ["--state", "2", "--sample", "1", "--samples", "all"]),
        (dict(tol=0.0), ["--tol", "0"]),
    ],
)
def test_a_bad_value_raises_value_error_with_the_command_lines_line(kw, flags):
    p = run_cli("solve", "--instant", *flags, check=False)
    assert p.returncode == 2, p.stderr
    line = p.stderr.strip()
    assert line.startswith("error: ") and "\n" not in line
    with pytest.raises(ValueError) as e:
        cempack.Scenario(**kw)
    assert str(e.value) == line[len("error: "):]


def test_words_outside_their_choices_are_value_errors():
    # The command line refuses these in its argument parser, with the list of values.
    with pytest.raises(ValueError, match="samples = two: the only value is `all`"):
        cempack.Scenario(samples="two")
    with pytest.raises(ValueError, match="model = stiff: must be fit, slab or table"):
        cempack.Scenario(model="stiff")


def test_unknown_keywords_and_wrong_types_are_type_errors():
    with pytest.raises(TypeError, match="unexpected keyword argument 'beta'"):
        cempack.Scenario(beta=1)
    with pytest.raises(TypeError, match="alpha takes a number"):
        cempack.Scenario(alpha=[0.1])
    with pytest.raises(AttributeError):
        cempack.Scenario().beta


def test_preset_round_trip_and_errors(tmp_path):
    s = cempack.Scenario(state=2, delta=0.01, model="slab", rigid=True)
    path = tmp_path / "coat.ron"
    s.to_preset(path, description="state 2 coated")
    assert cempack.Scenario.from_preset(path) == s
    assert cempack.Scenario.from_preset(path, c0=0.5).c0 == 0.5
    check = run_cli("preset", "check", str(path))
    assert "ok" in check.stdout
    with pytest.raises(OSError):
        cempack.Scenario.from_preset(tmp_path / "missing.ron")
    with pytest.raises(OSError):
        s.to_preset(tmp_path / "no" / "dir.ron")
    bad = tmp_path / "bad.ron"
    bad.write_text("(version: 1, scenario: (c0: -1.0))")
    with pytest.raises(ValueError, match=r"bad.ron:1:\d+: invalid parameter c0 = -1"):
        cempack.Scenario.from_preset(bad)
