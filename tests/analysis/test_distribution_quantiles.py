"""The exact quantiles of an input distribution (the median picks the projection and the
calibrated prior), against scipy.stats on both sides of a triangular input's mode."""

from __future__ import annotations

import numpy as np
import pytest
from scipy import stats

from pedthrow.analysis.reconstruct import triangular, uniform

QS = [0.01, 0.1, 0.3, 0.5, 0.7, 0.9, 0.99]


@pytest.mark.parametrize("low, mode, high", [(0.9, 1.15, 1.2), (0.9, 0.95, 1.2), (0.0, 0.0, 2.0)])
def test_triangular_quantiles_below_and_above_the_mode_are_scipy_s(low, mode, high):
    d = triangular(low, mode, high)
    ref = stats.triang(c=(mode - low) / (high - low), loc=low, scale=high - low)
    got = [d.quantile(q, "launch_height") for q in QS]
    np.testing.assert_allclose(got, ref.ppf(QS), rtol=1e-12)


def test_uniform_quantiles_are_scipy_s():
    d = uniform(0.8, 1.1)
    got = [d.quantile(q, "launch_height") for q in QS]
    np.testing.assert_allclose(got, stats.uniform(loc=0.8, scale=0.3).ppf(QS), rtol=1e-12)
