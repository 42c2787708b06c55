"""The independent witness: PyElastica's nonlinear Cosserat rod from the sech wave's initial data (kovrod[sim]).

Skipped with a reason where PyElastica is missing, except under CI=true, where a missing simulator fails."""

import os

import numpy as np
import pytest

from kovrod.params import InputError
from kovrod.simulation import INSTALL, available, simulate
from kovrod.stability import Wave, stability


@pytest.fixture
def simulator():
    if not available():
        if os.environ.get("CI") == "true":
            pytest.fail(f"CI=true but PyElastica is missing: {INSTALL}")
        pytest.skip(f"PyElastica is not installed ({INSTALL})")


def test_normal_branch_grows_at_the_leading_eigenvalue(simulator):
    """(a, c) = (1/2, 1/2), b = 15/8: the departure from the travelling wave starts at the discretisation's size
    and grows exponentially at the rate of the collocation's leading eigenvalue (within 10 %)."""
    wave = Wave.on_branch("1/2", "1/2", "normal")
    run = simulate(wave)
    predicted = stability(wave).growth_rate
    assert np.max(run.departure[run.times <= 2]) < 1e-2
    assert run.departure[-1] > 0.1
    assert abs(run.growth_rate - predicted) < 0.1 * predicted, (run.growth_rate, predicted)


def test_binormal_branch_stays_on_the_wave(simulator):
    """(a, c) = (1/2, 1/2), b = 9/8 (no unstable eigenvalue found): after the same time the departure is still of
    the discretisation's size, and its slope is a small fraction of the normal branch's growth."""
    run = simulate(Wave.on_branch("1/2", "1/2", "binormal"))
    assert run.departure[-1] < 1e-2
    assert run.growth_rate < 0.1


def test_without_pyelastica_one_clear_error(monkeypatch):
    import kovrod.simulation

    monkeypatch.setattr(kovrod.simulation, "available", lambda: False)
    with pytest.raises(InputError, match="pip install"):
        simulate(Wave.on_branch("1/2", "1/2", "binormal"))
