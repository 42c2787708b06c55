"""The independent witness: PyElastica's nonlinear Cosserat rod from the sech wave's initial data (kovrod[sim]).

Skipped with a reason where PyElastica is missing, except in CI (conftest.in_ci), where a missing simulator fails."""

import numpy as np
import pytest
from conftest import missing

from kovrod.core.errors import InputError
from kovrod.analysis.simulation import INSTALL, available, simulate
from kovrod.analysis.stability import Wave, stability


@pytest.fixture
def simulator():
    if not available():
        missing(f"CI is set but PyElastica is missing: {INSTALL}", f"PyElastica is not installed ({INSTALL})")


@pytest.mark.parametrize("c_value", ["1/2", "0"])
def test_normal_branch_grows_at_the_leading_eigenvalue(simulator, c_value):
    """a = 1/2 on the normal branch, a travelling wave (c = 1/2, b = 15/8) and the static localized rod (c = 0,
    b = 2): the departure from the wave starts at the discretisation's size and grows exponentially at the rate
    of the collocation's leading eigenvalue (within 5 %)."""
    wave = Wave.on_branch("1/2", c_value, "normal")
    run = simulate(wave)
    predicted = stability(wave).growth_rate
    assert np.max(run.departure[run.times <= 2]) < 1e-2
    assert run.departure[-1] > 0.05
    assert abs(run.growth_rate - predicted) < 0.05 * predicted, (run.growth_rate, predicted)


def test_binormal_branch_stays_on_the_wave(simulator):
    """(a, c) = (1/2, 1/2), b = 9/8 (no unstable eigenvalue found): after the same time the departure is still of
    the discretisation's size, and its late slope is noise, a small fraction of the normal branch's growth."""
    run = simulate(Wave.on_branch("1/2", "1/2", "binormal"))
    assert np.max(run.departure) < 1e-2
    assert abs(run.growth_rate) < 0.1


def test_without_pyelastica_one_clear_error(monkeypatch):
    import kovrod.analysis.simulation

    monkeypatch.setattr(kovrod.analysis.simulation, "available", lambda: False)
    with pytest.raises(InputError, match="pip install"):
        simulate(Wave.on_branch("1/2", "1/2", "binormal"))
