"""Tests that kill the mutants a targeted mutation run left alive (issue 9, item 11)."""

import json

import pytest

from pedthrow.cli import main
from pedthrow.fit import fit_throw
from pedthrow.throw import throw

from .cases import SUV


def test_vehicle_pushed_backwards_by_the_impact_raises():
    """A light 'vehicle' (50 kg) on a 75 kg pedestrian, e = 1: V'_c = v_c (1 - 2·75/125) < 0,
    while P_n > 0; the model must refuse it rather than return V'_c < 0."""
    with pytest.raises(ValueError, match="stop during contact"):
        throw(10.0, 50.0, 75.0, 0.0, 1.0, 0.0, 0.6, 0.9, 0.7)


def test_fit_to_a_launch_angle_above_gamma_does_not_crash():
    """θ = γ - atan μ cannot exceed γ = 76.6°: the fit ends on μ = 0 with a residual."""
    fit = fit_throw(9.4, 80.0, 12.4, **SUV)
    assert fit.impulse_ratio == 0.0 and fit.residuals[1] == pytest.approx(76.6 - 80.0)


def test_speed_with_a_launch_angle_needs_no_impulse_ratio(capsys):
    code = main(
        [
            "speed",
            "--vehicle",
            "SUV",
            "--pedestrian",
            "male50",
            "--throw-distance",
            "12.4",
            "--launch-angle",
            "17.465",
            "--restitution",
            "1",
            "--ground-drag",
            "0.491",
            "--samples",
            "3",
            "--json",
        ]
    )
    out = json.loads(capsys.readouterr().out)
    assert code == 0 and out["speed_kmh_p50"] == pytest.approx(40.0, abs=0.1)
