"""bond() and dn() over arrays: the scalar calls, the command line and rockphypy."""

import numpy as np
import pytest

import cempack
from conftest import cli_json, rel

GRAIN = dict(grain_e=70e9, grain_nu=0.3)


def test_dn_over_1000_elements_equals_the_scalar_calls():
    rng = np.random.default_rng(7)
    phi = rng.uniform(0.3, 0.45, 1000)
    c = rng.uniform(4.0, 9.0, 1000)
    s = rng.uniform(0.01, 1.0, 1000)
    for scheme in (1, 2):
        arr = cempack.dn(phi, c, s, scheme=scheme)
        assert arr.bulk_pa.shape == (1000,) and arr.scheme == scheme
        for k in range(0, 1000, 37):
            one = cempack.dn(phi[k], c[k], s[k], scheme=scheme)
            assert isinstance(one.bulk_pa, float)
            assert one.bulk_pa == arr.bulk_pa[k] and one.shear_pa == arr.shear_pa[k]
            assert one.alpha == arr.alpha[k] and one.vp_m_s == arr.vp_m_s[k]


def test_dn_broadcasts():
    r = cempack.dn(0.36, np.array([6.0, 8.0])[:, None], np.linspace(0.1, 1.0, 5))
    assert r.bulk_pa.shape == (2, 5)
    assert r.bulk_pa[1, 4] == cempack.dn(0.36, 8.0, 1.0).bulk_pa
    g = cempack.dn(0.36, 6.0, 0.5, cement_g=np.array([1e9, 3.55e9, 10e9]))
    assert g.shear_pa.shape == (3,) and np.all(np.diff(g.shear_pa) > 0)


@pytest.mark.parametrize("scheme, eq15", [(1, False), (2, False), (2, True)])
def test_dn_equals_the_command_line(scheme, eq15):
    flags = ["--porosity", "0.37", "--coordination", "7.8", "--saturation", "0.2",
             "--scheme", str(scheme)] + (["--eq15"] if eq15 else [])
    want = cli_json("dn", "--json", *flags)
    got = cempack.dn(0.37, 7.8, 0.2, scheme=scheme, eq15=eq15).to_dict()
    assert set(got) == set(want)
    for k, v in want.items():
        assert got[k] == v, k


def test_dn_says_when_its_inputs_are_outside_its_validity():
    one = cempack.dn(0.37, 7.8, 1.0)
    assert not one.valid
    assert isinstance(one.invalid_reason, str) and one.invalid_reason
    assert one.inputs == "given" and one.saturation == 1.0
    arr = cempack.dn(0.37, 7.8, np.array([0.2, 1.0]))
    assert list(arr.valid) == [True, False]
    assert arr.invalid_reason.shape == (2,)
    assert arr.invalid_reason[0] is None and arr.invalid_reason[1] == one.invalid_reason


def _rockphypy_moduli(phi0, c, s, scheme, e_g, nu_g, g_c, nu_c):
    """rockphypy's contact-cement model for the same inputs: grain K0, G0 and cement Kc
    from (E, ν) and (G, ν); rockphypy reads the cement as the porosity lost,
    φ = φ₀(1 − S) with the critical porosity φ_c = φ₀."""
    GM = pytest.importorskip("rockphypy").GM
    k0 = e_g / (3 * (1 - 2 * nu_g))
    g0 = e_g / (2 * (1 + nu_g))
    kc = 2 * g_c * (1 + nu_c) / (3 * (1 - 2 * nu_c))
    return GM.contactcement(k0, g0, kc, g_c, phi0 * (1 - s), phi0, c, scheme)


@pytest.mark.parametrize("scheme", [1, 2])
def test_dn_agrees_with_rockphypy_contact_cement(scheme):
    rng = np.random.default_rng(11)
    phi = rng.uniform(0.3, 0.45, 1000)
    c = rng.uniform(4.0, 9.0, 1000)
    s = rng.uniform(0.05, 1.0, 1000)
    g_c, nu_c = 3.55e9, 0.3
    ours = cempack.dn(phi, c, s, scheme=scheme, cement_g=g_c, cement_nu=nu_c, **GRAIN)
    k, g = _rockphypy_moduli(phi, c, s, scheme, 70e9, 0.3, g_c, nu_c)
    k, g = np.asarray(k), np.asarray(g)
    worst = max(np.max(np.abs(ours.bulk_pa / k - 1)), np.max(np.abs(ours.shear_pa / g - 1)))
    assert worst <= 1e-12, worst


def test_dn_refuses_a_bad_element_by_its_index():
    with pytest.raises(ValueError, match=r"invalid parameter saturation\[2\] = 1.5: must lie in \[0, 1\]"):
        cempack.dn(0.36, 6.0, [0.1, 0.2, 1.5])
    with pytest.raises(ValueError, match="invalid parameter scheme = 3"):
        cempack.dn(0.36, 6.0, 0.1, scheme=3)


def test_bond_over_arrays_equals_the_scalar_calls_and_the_command_line():
    alpha = np.linspace(0.05, 0.6, 12)
    r = cempack.bond(alpha, gamma=0.5)
    assert r.kn_over_knr.shape == (12,) and r.model == "fit"
    for k in (0, 5, 11):
        assert cempack.bond(alpha[k], gamma=0.5).kn_over_knr == r.kn_over_knr[k]
    want = cli_json("bond", "--alpha", "0.3", "--b-over-a", "0.4", "--json")
    got = cempack.bond(0.3, b_over_a=0.4).to_dict()
    assert set(got) == set(want)
    for k, v in want.items():
        assert got[k] == v, k
    grid = cempack.bond(np.array([0.1, 0.3])[:, None], gamma=np.array([0.0, 1.0, 4.0]))
    assert grid.kn_over_knr.shape == (2, 3) and grid.extrapolated.dtype == bool


def test_bond_refuses_bad_inputs():
    with pytest.raises(ValueError, match=r"invalid parameter alpha\[1\] = -0.1"):
        cempack.bond([0.2, -0.1], gamma=0.0)
    with pytest.raises(ValueError, match=r"give --gamma G \(gap bond\) or --b-over-a D"):
        cempack.bond(0.2)
    with pytest.raises(ValueError, match="must be fit, slab or table"):
        cempack.bond(0.2, gamma=0.0, model="exact")


def test_states_and_catalogue():
    st = cempack.states()
    want = cli_json("states", "--json")
    assert [r["state"] for r in st] == list(range(1, 9))
    for g, w in zip(st, want):
        for k, v in w.items():
            if isinstance(v, float):
                assert rel(g[k], v) <= 1e-12, k
            else:
                assert g[k] == v, k
    cat = cempack.catalogue()
    ids = {e["id"]: e for e in cat}
    assert ids["h0"]["unit"] == "d" and ids["h0"]["range"] == (0.0, 0.2, True, True)
    assert ids["bulk_pa"]["kind"] == "quantity" and ids["bulk_pa"]["unit"] == "Pa"
    assert "bulk_pa [Pa]" in cempack.Report.__doc__
