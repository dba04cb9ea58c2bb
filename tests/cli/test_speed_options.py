"""What ``pedthrow speed`` passes to the reconstruction for its options, defaults included
(100000 samples, seed 0, tolerances 0.5 m, the rule by projection, the momentum convention):
the reconstruction is a stand-in that records its keywords and stops the command."""

import math

import pytest

from pedthrow.cli import main
from tests.cli.conftest import ReconstructionStopped

ONEBOX = [
    *("speed", "--vehicle", "OneBox", "--pedestrian", "child6", "--throw-distance", "18.76"),
    *("--restitution", "0.1", "--impulse-ratio", "0.05", "--ground-drag", "0.6"),
]


def _fixed(d):
    """The one value of a fixed input (a float, or a Distribution of kind "fixed")."""
    if not hasattr(d, "kind"):
        return d
    assert d.kind == "fixed", d
    return d.params[0]


def _kw(reconstruct_calls, argv):
    with pytest.raises(ReconstructionStopped):
        main(argv)
    [(distance, kw)] = reconstruct_calls
    return distance, kw


def test_speed_defaults_reach_the_reconstruction(reconstruct_calls):
    distance, kw = _kw(reconstruct_calls, ONEBOX)
    assert (distance.kind, distance.params) == ("fixed", (18.76,))
    assert {k: kw[k] for k in ("samples", "seed", "vehicle_convention")} == {
        "samples": 100_000,
        "seed": 0,
        "vehicle_convention": "momentum",
    }
    assert {k: kw[k] for k in ("vehicle_travel", "rest_gap", "allow_sliding_reversal")} == {
        "vehicle_travel": None,
        "rest_gap": None,
        "allow_sliding_reversal": None,  # by the projection type
    }
    assert (kw["vehicle_travel_tolerance"], kw["rest_gap_tolerance"]) == (0.5, 0.5)
    assert kw["bonnet_edge_height"] == 1.021  # OneBox's preset
    given = ("vehicle_mass", "pedestrian_mass", "restitution", "impulse_ratio", "ground_drag")
    assert [_fixed(kw[k]) for k in given] == [2350.0, 23.0, 0.1, 0.05, 0.6]


def test_speed_options_reach_the_reconstruction(reconstruct_calls):
    argv = [
        *ONEBOX,
        *("--samples", "1234", "--seed", "9", "--vehicle-travel", "11", "--rest-gap", "-2"),
        *("--vehicle-travel-tolerance", "1.5", "--rest-gap-tolerance", "2.5"),
        *("--vehicle-convention", "sheet", "--bonnet-edge-height", "0.7"),
        *("--road-grade", "2", "--contact-decel", "0.3", "--allow-sliding-reversal"),
    ]
    _, kw = _kw(reconstruct_calls, argv)
    assert {
        k: kw[k]
        for k in (
            *("samples", "seed", "vehicle_travel", "vehicle_travel_tolerance", "rest_gap"),
            *("rest_gap_tolerance", "vehicle_convention", "bonnet_edge_height"),
            "allow_sliding_reversal",
        )
    } == {
        "samples": 1234,
        "seed": 9,
        "vehicle_travel": 11.0,
        "vehicle_travel_tolerance": 1.5,
        "rest_gap": -2.0,
        "rest_gap_tolerance": 2.5,
        "vehicle_convention": "sheet",
        "bonnet_edge_height": 0.7,
        "allow_sliding_reversal": True,
    }
    assert _fixed(kw["contact_decel"]) == 0.3
    assert _fixed(kw["road_grade"]) == pytest.approx(math.radians(2))


def test_requiring_the_rule_passes_false(reconstruct_calls):
    _, kw = _kw(reconstruct_calls, [*ONEBOX, "--require-no-sliding-reversal"])
    assert kw["allow_sliding_reversal"] is False


@pytest.mark.parametrize("option", ["--launch-angle", "--launch-angle-deg"])
def test_a_launch_angle_in_degrees_reaches_the_reconstruction_in_radians(reconstruct_calls, option):
    argv = [a for a in ONEBOX if a not in ("--impulse-ratio", "0.05")]
    _, kw = _kw(reconstruct_calls, [*argv, option, "5:10"])
    angle = kw["launch_angle"]
    assert (angle.kind, angle.params) == (
        "uniform",
        pytest.approx((math.radians(5), math.radians(10))),
    )
    assert kw["impulse_ratio"] == 0.0  # replaced per sample by tan(γ - θ)
