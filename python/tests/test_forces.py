"""bond_forces(): the forces of the solve, in SI, beside `cempack solve --bond-forces`."""

import csv

import numpy as np
import pytest

import cempack
from conftest import cli_json, rel, run_cli

TOL = 1e-10
LOADS = ["isotropic", "shear", "xx", "yy", "zz", "yz", "xz", "xy"]


@pytest.fixture(scope="module")
def scenario():
    return cempack.Scenario(tol=TOL)


@pytest.fixture(scope="module")
def forces(scenario):
    return {load: cempack.bond_forces(scenario, load) for load in LOADS}


@pytest.fixture(scope="module")
def tensor(scenario):
    return cempack.solve(scenario, fidelity="one-sample").elastic_tensor_pa


def strain(load):
    """The load's unit strain in Voigt order (engineering shears), as documented."""
    e = np.zeros(6)
    if load == "isotropic":
        e[:3] = -1.0 / 3.0
    elif load == "shear":
        e[:2] = [0.5, -0.5]
    else:
        e[["xx", "yy", "zz", "yz", "xz", "xy"].index(load)] = 1.0
    return e


def stress_from_arrays(f):
    """σ = −(1/V) Σ sym(F ⊗ r) over the bonds, F = f_n n + f_t on grain j, r from i to j."""
    r = f.branch_m
    n = r / np.linalg.norm(r, axis=1)[:, None]
    force = f.f_n_n[:, None] * n + f.f_t_n
    s = -np.einsum("ba,bc->ac", force, r) / f.volume_m3
    s = 0.5 * (s + s.T)
    return np.array([s[0, 0], s[1, 1], s[2, 2], s[1, 2], s[0, 2], s[0, 1]])


@pytest.mark.parametrize("load", LOADS)
def test_the_stress_of_the_forces_is_the_solves_tensor_times_the_strain(forces, tensor, load):
    f = forces[load]
    want = tensor @ strain(load)
    scale = np.abs(want).max()
    got = stress_from_arrays(f)
    assert np.abs(got - want).max() <= 1e-7 * scale, (load, got, want)
    assert np.abs(f.stress_pa - want).max() <= 1e-7 * scale
    assert f.stress_skew < 1e-7


def test_isotropic_and_shear_loads_carry_the_reported_moduli(scenario, forces, tensor):
    r = cempack.solve(scenario, fidelity="one-sample")
    p = forces["isotropic"].stats.load_stress_pa
    tau = forces["shear"].stats.load_stress_pa
    assert rel(p, tensor[:3, :3].sum() / 9.0) <= 1e-7       # K of the tensor's isotropic part
    assert rel(p, r.bulk_pa) <= 1e-7
    assert rel(tau, (tensor[0, 0] - 2 * tensor[0, 1] + tensor[1, 1]) / 4.0) <= 1e-7
    # G is the mean over five deviatoric strains: one of them is near, not equal.
    assert rel(tau, r.shear_pa) < 0.1


def test_forces_are_linear_in_the_strain(forces):
    iso = forces["isotropic"]
    combined = -(forces["xx"].f_n_n + forces["yy"].f_n_n + forces["zz"].f_n_n) / 3.0
    scale = np.abs(iso.f_n_n).max()
    assert np.abs(iso.f_n_n - combined).max() <= 1e-9 * scale


def test_the_forces_balance_at_every_grain(forces):
    f = forces["shear"]
    r = f.branch_m
    n = r / np.linalg.norm(r, axis=1)[:, None]
    force = f.f_n_n[:, None] * n + f.f_t_n
    net = np.zeros((f.bonds.max() + 1, 3))
    np.add.at(net, f.bonds[:, 1], force)
    np.add.at(net, f.bonds[:, 0], -force)
    mean = np.abs(f.f_n_n).mean()
    assert np.linalg.norm(net, axis=1).max() <= 1e-6 * mean
    assert f.stats.max_imbalance < 1e-6


def test_the_statistics_are_those_of_the_arrays(forces):
    f = forces["shear"]
    st = f.stats
    m = len(f.f_n_n)
    assert st.n_bonds == m and f.bonds.shape == (m, 2) and f.f_t_n.shape == (m, 3)
    assert f.m_roll_nm.shape == (m, 3) and f.m_twist_nm.shape == (m,)
    assert rel(st.mean_abs_f_n_n, np.abs(f.f_n_n).mean()) <= 1e-12
    assert st.tension_fraction == pytest.approx((f.f_n_n < 0).mean(), abs=1e-15)
    assert np.array_equal(f.tension, f.f_n_n < 0)
    top = np.sort(np.abs(f.f_n_n))[::-1][: max(1, round(0.1 * m))]
    assert rel(st.top10_share, top.sum() / np.abs(f.f_n_n).sum()) <= 1e-12
    assert 0.1 <= st.top10_share < 1 and 0 < st.tension_fraction < 1
    assert f.force_unit == "N per unit strain" and f.load == "shear" and f.of == "cemented"


def test_solve_reports_the_statistics_of_the_command_line(scenario, forces):
    r = cempack.solve(scenario, fidelity="one-sample", bond_forces="shear")
    want = cli_json("solve", "--json", "--tol", str(TOL), "--bond-forces", "shear")["bond_forces"]
    got = r.bond_forces.to_dict()
    assert got.keys() == want.keys() and got["load"] == "shear"
    for part in ("cemented", "uncemented"):
        for k, v in want[part].items():
            if isinstance(v, float):
                assert rel(got[part][k], v) <= 1e-10, (part, k)
            else:
                assert got[part][k] == v, (part, k)
    assert rel(r.bond_forces.cemented.mean_abs_f_n_n, forces["shear"].stats.mean_abs_f_n_n) <= 1e-10


@pytest.mark.parametrize("of", ["cemented", "uncemented"])
def test_arrays_equal_the_command_lines_csv(scenario, tmp_path, of):
    f = cempack.bond_forces(scenario, "xy", of=of)
    out = tmp_path / "forces.csv"
    run_cli("solve", "--tol", str(TOL), "--bond-forces", "xy", "--bond-forces-of", of,
            "--bond-forces-out", str(out))
    with out.open() as fh:
        # The file opens with its provenance as `# key: value` lines.
        rows = list(csv.reader(line for line in fh if not line.startswith("#")))
    head = [h.split(" [")[0] for h in rows[0]]
    data = np.array([[float(x) for x in row] for row in rows[1:]])
    col = {h: data[:, k] for k, h in enumerate(head)}
    assert data.shape[0] == len(f.f_n_n)
    assert np.array_equal(col["bond_i"], f.bonds[:, 0]) and np.array_equal(col["bond_j"], f.bonds[:, 1])
    pairs = [("bond_f_n_n", f.f_n_n), ("bond_f_tx_n", f.f_t_n[:, 0]), ("bond_f_tz_n", f.f_t_n[:, 2]),
             ("bond_m_twist_nm", f.m_twist_nm), ("bond_m_roll_nm", np.linalg.norm(f.m_roll_nm, axis=1)),
             ("branch_y_m", f.branch_m[:, 1]), ("bond_kn_n_m", f.kn_n_m), ("bond_kr_nm_rad", f.kr_nm_rad)]
    for name, arr in pairs:
        scale = np.abs(arr).max()
        assert np.abs(col[name] - arr).max() <= 1e-10 * scale, name
    assert np.array_equal(col["bond_tension"] == 1, f.tension)


def test_bad_requests_are_refused_with_the_reason(scenario):
    assert cempack.LOADS == tuple(LOADS)
    with pytest.raises(ValueError, match="bond-forces = twist: must be one of isotropic, shear, xx"):
        cempack.bond_forces(scenario, "twist")
    with pytest.raises(ValueError, match="bond-forces = twist"):
        cempack.solve(scenario, bond_forces="twist")
    with pytest.raises(ValueError, match="must be cemented or uncemented"):
        cempack.bond_forces(scenario, "shear", of="both")
    with pytest.raises(ValueError, match="uncemented reference"):
        cempack.bond_forces(scenario.replace(no_uncemented=True), "shear", of="uncemented")
    with pytest.raises(RuntimeError, match="instant fidelity solves nothing"):
        cempack.solve(scenario, fidelity="instant", bond_forces="shear")
    with pytest.raises(RuntimeError, match="bond forces are those of one pack"):
        cempack.solve(cempack.Scenario(state=4, samples="all"), bond_forces="shear")
