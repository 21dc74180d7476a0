"""network(): arrays with the command line's counts."""

import numpy as np
import pytest

import cempack
from conftest import cli_json


@pytest.mark.parametrize(
    "kw, flags",
    [
        (dict(), []),
        (dict(state=4, sample=1, h0=0.02), ["--state", "4", "--sample", "1", "--h0", "0.02"]),
        (dict(delta=0.02), ["--delta", "0.02"]),
    ],
)
def test_network_arrays_have_the_command_lines_counts(kw, flags):
    net = cempack.network(cempack.Scenario(**kw))
    want = cli_json("network", "--json", *flags)
    n, m = want["n_grains"], want["n_bonds"]
    assert net.positions.shape == (n, 3) and net.radii.shape == (n,) and net.kept.shape == (n,)
    assert net.bonds.shape == (m, 2) and net.bonds.dtype == np.int64
    for k in ("gaps", "k_n", "k_t", "k_r", "k_p", "a", "contact", "contact_radius", "f_n"):
        assert getattr(net, k).shape == (m,), k
    assert int(net.kept.sum()) == want["n_kept"]
    assert int(net.contact.sum()) == want["n_contact_bonds"]
    assert int((~net.contact).sum()) == want["n_gap_bonds"]
    assert int(net.extrapolated.sum()) == want["n_extrapolated"]
    assert net.stats.n_bonds == m and net.stats.z == pytest.approx(want["z"], rel=1e-12)
    assert net.k_n.mean() == pytest.approx(want["kn_mean_egr"], rel=1e-12)
    # Bonds join kept grains, i < j, and the positions lie in the cell.
    assert np.all(net.bonds[:, 0] < net.bonds[:, 1])
    assert net.kept[net.bonds].all()
    assert np.all((net.positions >= 0) & (net.positions < net.cell))
    assert np.all(net.gaps[net.contact] == 0) and np.all(net.gaps >= 0)


def test_network_sample_is_the_scenarios_unless_given():
    s = cempack.Scenario(state=4, samples="all")
    assert cempack.network(s).sample == 0
    assert cempack.network(s, sample=2).sample == 2
    a, b = cempack.network(s, 0), cempack.network(s, 2)
    assert not np.array_equal(a.positions, b.positions)
    assert "grains=" in repr(a)
