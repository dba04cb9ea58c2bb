"""What a reconstruction reports beyond its speeds: the standard error of a percentile from
two samples up, NaN where it cannot be estimated (one sample, a sample beyond the search
limit, in memory or in the float32 store), and the launch-angle percentiles in degrees."""

import numpy as np
import pytest

import pedthrow.analysis.reconstruct as rec
from pedthrow.analysis.reconstruct import percentile_standard_error, reconstruct, uniform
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


def test_the_standard_error_near_an_end_stops_at_the_first_or_last_sample():
    """The order statistics one sd either side are clipped to the samples: at the 95th of 5
    both are the largest (0); at the 5th the first and second (half their gap)."""
    x = np.array([1.0, 2.0, 4.0, 8.0, 16.0])
    assert [percentile_standard_error(x, q) for q in (5, 50, 95)] == [0.5, 7.0, 0.0]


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


def test_the_json_summary_of_a_fixed_case_in_full():
    from pedthrow.analysis.plausibility import NOT_COVERED, classify_projection
    from pedthrow.analysis.reconstruct import INTERVAL_MEANING, PERCENTILE_METHOD

    d = reconstruct(20.0, **FIXED, samples=3).as_dict()
    v = pytest.approx(43.6233, abs=1e-3)
    formulas = d.pop("formulas")
    assert d == {
        "speed_kmh_p05": v,
        "speed_kmh_p50": v,
        "speed_kmh_p95": v,
        "speed_kmh_p05_se": 0.0,
        "speed_kmh_p50_se": 0.0,
        "speed_kmh_p95_se": 0.0,
        "interval_meaning": INTERVAL_MEANING,
        "interval_conditioning": "3 of 3 samples accepted (100.0 %): no sample rejected, the "
        "inputs are distributed as stated",
        "samples_accepted": 3,
        "percentile_method": PERCENTILE_METHOD,
        "percentile_se_method": "order statistics: half the spread between the order "
        "statistics one binomial sd of the rank either side of the percentile",
        "percentiles_at_search_limit": [],
        "search_limit_kmh": 1000.0,
        "samples_above_search_limit": 0,
        "samples": 3,
        "samples_without_solution": 0,
        "reasons_without_solution": {},
        "sliding_rule_applied": True,
        "sliding_rule_not_applied": None,
        "seed": 0,
        "inputs": {
            "contact_distance": "0 m",
            "ground_drag": "0.5",
            "impact_angle": "0 rad",
            "impulse_ratio": "0",
            "launch_height": "0.9 m",
            "pedestrian_mass": "75 kg",
            "restitution": "0.2",
            "road_grade": "0 rad",
            "throw_distance": "20 m",
            "uniform_distance": "0 m",
            "vehicle_decel": "0.8 g",
            "vehicle_mass": "1500 kg",
        },
        "projection": "unknown",
        "projection_detail": classify_projection(0.9, None).as_dict(),
        "launch_angle_deg_accepted": {"min": 0.0, "p05": 0.0, "p50": 0.0, "p95": 0.0, "max": 0.0},
        "warnings": [
            "projection unknown: no bonnet leading-edge height b; give --bonnet-edge-height"
        ],
        "not_covered": NOT_COVERED,
    }
    assert formulas == {
        "throw_distance": 20.0,
        "toor_araszewski_kmh": pytest.approx(51.9854, abs=1e-3),
        "toor_araszewski_applies": "forward projection only; projection unknown (no "
        "leading-edge height b)",
        "searle_min_kmh": pytest.approx(44.5918, abs=1e-3),
        "searle_max_kmh": pytest.approx(49.8552, abs=1e-3),
        "searle_is": "bounds on the pedestrian's projection (launch) speed over all launch "
        "angles, not the vehicle's impact speed",
        "searle_impact_kmh": None,
        "searle_impact_note": "forward projection only",
        "searle_distance_m": 20.0,
        "searle_friction": [0.5, 0.5],
        "searle_launch_height_m": [0.9, 0.9],
    }


def test_rejected_samples_are_counted_by_reason_and_the_conditioning_said():
    r = reconstruct(18.76, **APPENDIX_B_RANGES, samples=200, seed=1)
    assert r.acceptance() == (
        "140 of 200 samples accepted (70.0 %): the percentiles are conditional on "
        "admissibility and the scene constraints; the accepted inputs are neither independent "
        "nor distributed as stated"
    )
    assert r.reasons == {
        "μ above the critical impulse ratio μ_c (tangential sliding reverses; "
        "--allow-sliding-reversal keeps these)": 60
    }
    unknown = "projection unknown: no bonnet leading-edge height b; give --bonnet-edge-height"
    plastic = "e range reaches a bound: 0 (perfectly plastic)"
    assert r.warnings == [
        unknown,
        plastic,
        "60 of 200 samples (30.0 %) rejected: μ above the critical impulse ratio μ_c (the "
        "paper's regime is μ <= μ_c; --allow-sliding-reversal keeps them)",
        r.acceptance(),
    ]
    kept = reconstruct(18.76, **APPENDIX_B_RANGES, allow_sliding_reversal=True, samples=200, seed=1)
    assert kept.warnings == [
        unknown,
        plastic,
        "sliding reversal allowed: samples with μ > μ_c are kept",
    ]


@pytest.mark.parametrize(
    ("scene", "message"),
    [
        (
            dict(vehicle_travel=30.0, vehicle_travel_tolerance=0.0),
            "vehicle_travel_tolerance=0.0 is outside the allowed range (0, inf) m",
        ),
        (
            dict(rest_gap=5.0, rest_gap_tolerance=-1.0),
            "rest_gap_tolerance=-1.0 is outside the allowed range (0, inf) m",
        ),
    ],
)
def test_a_scene_tolerance_must_be_positive(scene, message):
    with pytest.raises(ValueError) as exc:
        reconstruct(20.0, **FIXED, **scene, samples=3)
    assert str(exc.value) == message


def test_a_scene_measure_rejects_samples_beyond_its_tolerance_naming_it():
    r = reconstruct(20.0, **FIXED, vehicle_travel=30.0, samples=3)
    assert r.accepted == 0
    assert r.reasons == {"the vehicle's travel is more than 0.5 m from the measured 30 m": 3}
    r = reconstruct(20.0, **FIXED, rest_gap=5.0, rest_gap_tolerance=0.3, samples=3)
    assert r.reasons == {"the rest gap d is more than 0.3 m from the measured 5 m": 3}


@pytest.mark.parametrize(
    ("kind", "params", "message"),
    [
        ("lognormal", (1.0, 2.0), "unknown distribution 'lognormal'"),
        ("uniform", (1.0,), "uniform needs 2 finite numbers, got (1.0,)"),
        ("fixed", (float("nan"),), "fixed needs 1 finite numbers, got (nan,)"),
        ("uniform", (0.3, 0.1), "uniform range 0.3:0.1 needs low <= high"),
        ("triangular", (0.1, 0.5, 0.3), "triangular (0.1, 0.5, 0.3) needs low <= mode <= high"),
        ("normal", (0.5, 0.0), "normal standard deviation must be > 0, got 0"),
    ],
)
def test_a_distribution_that_cannot_be_is_refused_in_one_line(kind, params, message):
    from pedthrow.analysis.reconstruct import Distribution

    with pytest.raises(ValueError) as err:
        Distribution(kind, params)
    assert str(err.value) == message


@pytest.mark.parametrize(
    ("name", "message"),
    [
        (
            "impact_angle",
            "impact_angle=1.5707963267948966 is outside the allowed range [0, 1.5708) rad",
        ),
        (
            "launch_angle",
            "launch_angle=1.5707963267948966 is outside the allowed range (-1.5708, 1.5708) rad",
        ),
    ],
)
def test_an_angle_of_90_degrees_given_as_a_number_is_refused_with_its_open_end(name, message):
    with pytest.raises(ValueError) as exc:
        reconstruct(20.0, **{**FIXED, "impact_angle": 0.3, name: np.pi / 2}, samples=3)
    assert str(exc.value) == message


def test_a_launch_angle_equal_to_the_surface_angle_is_mu_zero_not_steep():
    r = reconstruct(20.0, **{**FIXED, "impact_angle": 0.3}, launch_angle=0.3, samples=4)
    assert (r.accepted, r.reasons) == (4, {})
    assert r.fixed_inputs["impulse_ratio"] == 0.0


def test_a_launch_angle_above_the_surface_angle_keeps_mu_zero_in_the_draws():
    """μ = tan(γ - θ) of each sample, 0 (not negative) for the rejected θ > γ."""
    r = reconstruct(
        20.0, **{**FIXED, "impact_angle": 0.3}, launch_angle=uniform(0.2, 0.4), samples=6, seed=1
    )
    steep = r.draws["launch_angle"] > 0.3
    assert r.reasons == {"the launch angle is above the surface angle (μ would be < 0)": 3}
    assert steep.sum() == 3 and (r.draws["impulse_ratio"][steep] == 0.0).all()
    assert r.draws["impulse_ratio"][~steep] == pytest.approx(
        np.tan(0.3 - r.draws["launch_angle"][~steep]), rel=1e-12
    )


def test_the_rank_correlation_of_a_constant_input_is_nan_without_a_warning():
    import warnings

    from pedthrow.analysis.reconstruct import _spearman

    with warnings.catch_warnings():
        warnings.simplefilter("error")
        assert np.isnan(_spearman(np.ones(4), np.arange(4.0)))


def test_a_launch_angle_replaces_the_impulse_ratio_which_may_be_left_none():
    kw = dict(FIXED, impact_angle=0.3, launch_angle=uniform(0.2, 0.4), samples=6, seed=1)
    given = reconstruct(20.0, **kw)
    kw["impulse_ratio"] = None
    left_out = reconstruct(20.0, **kw)
    assert np.array_equal(left_out.speed_kmh, given.speed_kmh, equal_nan=True)
    assert left_out.reasons == given.reasons
