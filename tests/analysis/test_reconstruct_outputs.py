"""What a reconstruction reports beyond its speeds: the standard error of a percentile from
two samples up, NaN where it cannot be estimated (one sample, a sample beyond the search
limit, in memory or in the float32 store), and the launch-angle percentiles in degrees."""

import numpy as np
import pytest

import pedthrow.analysis.reconstruct as rec
from pedthrow.analysis.reconstruct import percentile_standard_error, reconstruct
from tests.cases import APPENDIX_B_RANGES

FIXED = dict(
    vehicle_mass=1500.0,
    pedestrian_mass=75.0,
    impact_angle=0.0,
    launch_height=0.9,
    restitution=0.2,
    impulse_ratio=0.0,
    ground_drag=0.5,
    vehicle_decel=0.8,
)


def test_the_standard_error_of_a_percentile_needs_two_finite_samples():
    assert percentile_standard_error(np.array([1.0, 2.0]), 50) == 0.5
    assert percentile_standard_error(np.array([1.0, 2.0, 4.0, 8.0]), 50) == 3.0
    assert np.isnan(percentile_standard_error(np.array([1.0]), 50))
    assert np.isnan(percentile_standard_error(np.array([1.0, np.inf]), 50))


@pytest.mark.parametrize("retain", [1_000_000, 0])
def test_one_sample_has_percentiles_but_no_standard_error(monkeypatch, retain):
    """The same in memory and, above RETAIN samples, from the float32 store."""
    monkeypatch.setattr(rec, "RETAIN", retain)
    r = reconstruct(20.0, **FIXED, samples=1)
    assert r.percentiles == {q: pytest.approx(43.6233, abs=1e-3) for q in (5, 50, 95)}
    assert all(np.isnan(v) for v in r.percentile_se.values())
    assert list(r.percentile_se) == [5, 50, 95]


def test_launch_angle_percentiles_in_degrees():
    r = reconstruct(18.76, **APPENDIX_B_RANGES, samples=2000, seed=1)
    got = r.launch_angle_percentiles_deg()
    assert list(got) == [0, 5, 50, 95, 100]
    assert [got[q] for q in got] == pytest.approx(
        [0.0764, 0.6785, 3.7033, 7.9683, 9.8365], abs=1e-3
    )
    assert r.launch_angle_percentiles_deg((50,)) == {50: got[50]}
    assert r.launch_angle_percentiles_deg() == got  # cached, the same values
