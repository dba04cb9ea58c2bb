"""calibrate's defaults and what it passes on, with the optimiser and the Monte Carlo model
replaced by recorders (the real fit takes minutes): the grids of throw distances, the sample
count and seed, trust-region reflective least squares with its step, rounding to 2 decimals,
and the settings it reports."""

import types

import numpy as np
import pytest

from pedthrow.analysis import calibrate as cal_mod


@pytest.fixture
def recorded(monkeypatch):
    import scipy.optimize

    calls = {}

    def least_squares(fun, x0, **kw):
        calls["least_squares"] = dict(kw, x0=np.array(x0))
        return types.SimpleNamespace(x=np.array(x0) + 0.004321, nfev=7, status=2)

    def model(grid, dists, case, quantiles, **kw):
        calls["model"] = dict(kw, grid=np.array(grid), quantiles=quantiles)
        return np.ones((len(grid), 3))

    monkeypatch.setattr(scipy.optimize, "least_squares", least_squares)
    monkeypatch.setattr(cal_mod, "model_speed_percentiles", model)
    return calls


def test_calibrate_defaults_and_what_it_passes_on(recorded):
    cal = cal_mod.CALIBRATIONS["calibrated-wrap"]
    result = cal_mod.calibrate("calibrated-wrap")
    ls = recorded["least_squares"]
    assert ls["args"][0] is cal
    assert ls["args"][1].tolist() == [5.0, 7.5, 10.0, 12.5, 15.0, 17.5, 20.0, 22.5, 25.0]
    assert ls["kwargs"] == {"samples": 20_000, "seed": 0}
    assert (ls["bounds"], ls["diff_step"], ls["method"]) == ((cal.lower, cal.upper), 0.02, "trf")
    assert ls["x0"].tolist() == list(cal.start)
    assert recorded["model"]["grid"].tolist() == [
        *ls["args"][1],
        27.5,
        30.0,
        32.5,
        35.0,
        37.5,
        40.0,
    ]
    assert (recorded["model"]["samples"], recorded["model"]["seed"]) == (20_000, 0)
    assert recorded["model"]["quantiles"] == tuple(cal_mod.MATCH.values())
    assert result.x == tuple(round(v + 0.004321, 2) for v in cal.start)
    assert result.settings["samples"] == 20_000 and result.settings["seed"] == 0
    assert result.settings["fit_range_m"] == "5 to 25 step 2.5"
    assert result.settings["holdout_range_m"] == "27.5 to 40 step 2.5"
    assert result.settings["decimals"] == 2
    assert result.table["part"].tolist() == ["fit"] * 9 + ["holdout"] * 6
