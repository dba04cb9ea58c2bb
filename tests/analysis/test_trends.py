"""pedthrow.analysis.trends and data.truncate_printed: the OneBox-Toor section's reasoning tools."""

import numpy as np
import pytest

from pedthrow.analysis.trends import (
    local_speed_exponent,
    parameter_for_restitution,
    restitution_for,
)
from pedthrow.data import pedestrian, round_printed, truncate_printed, vehicle
from pedthrow.model.formulas import TOOR_B, toor_araszewski_distance

ONEBOX = dict(
    vehicle_mass=vehicle("OneBox").get("mass_kg"),
    pedestrian_mass=pedestrian("child6").get("mass_kg"),
    impulse_ratio=0.0,
    ground_drag=0.6,
    launch_height=pedestrian("child6").get("cg_height_m"),
    vehicle_decel=vehicle("OneBox").get("decel_g"),
)


def test_exponent_of_a_power_law_is_recovered():
    """A model with s_p ∝ v² (a flat launch from h = 0 slides v²/(2 f_p g)) has exponent 1/2."""
    v = np.array([5.0, 10.0, 20.0])
    got = local_speed_exponent(
        v,
        vehicle_mass=1e9,
        pedestrian_mass=1.0,
        impact_angle=0.0,
        restitution=0.0,
        impulse_ratio=0.0,
        ground_drag=0.6,
        launch_height=0.0,
        vehicle_decel=0.7,
    )
    assert got == pytest.approx(0.5, abs=1e-7)


def test_onebox_exponent_is_below_eq_8():
    """OneBox section: at constant e the model's exponent is about 0.51-0.58 < 0.6147."""
    v = np.linspace(20.0, 50.0, 7) / 3.6
    for e in (0.0, 0.069, 0.22):
        got = local_speed_exponent(v, restitution=e, impact_angle=0.0, **ONEBOX)
        assert (got < TOOR_B).all() and (got > 0.5).all()
        assert (np.diff(got) < 0).all()


def test_fixed_contact_distance_needs_a_different_value_at_each_end():
    """The 10° case: x_L = 0.55 m gives the printed e at 20 km/h, 1.39 m at 50 km/h."""
    kw = dict(ONEBOX, impact_angle=np.radians(10.0))
    need = [
        parameter_for_restitution(
            "contact_distance", e, float(toor_araszewski_distance(v)), v, (0.0, 3.0), **kw
        )
        for v, e in ((20 / 3.6, 0.175), (50 / 3.6, 0.008))
    ]
    assert round(need[0], 2) == 0.55 and round(need[1], 2) == 1.39
    v = 20 / 3.6
    e = restitution_for(float(toor_araszewski_distance(v)), v, "contact_distance", need[0], **kw)
    assert e == pytest.approx(0.175, abs=1e-9)


def test_no_value_in_range_is_nan():
    kw = dict(ONEBOX, impact_angle=np.radians(10.0), contact_distance=0.0)
    kw.pop("launch_height")
    v = 50 / 3.6
    got = parameter_for_restitution(
        "launch_height", 0.008, float(toor_araszewski_distance(v)), v, (0.0, 0.666), **kw
    )
    assert np.isnan(got)


def test_truncation_and_rounding():
    assert truncate_printed(0.17561, 3) == "0.175" and round_printed(0.17561, 3) == "0.176"
    assert truncate_printed(0.93995, 2) == "0.93"
    assert truncate_printed(-0.0004, 3) == "0.000"
    assert truncate_printed(-4.979, 2) == "-4.97"


def test_a_contact_time_sets_the_contact_distance_v_times_t():
    """``"contact_time"`` t_0 is the contact distance v_c t_0 (m), not a distance itself."""
    kw = dict(ONEBOX, impact_angle=np.radians(10.0))
    v, t0 = 30 / 3.6, 0.05
    s = float(toor_araszewski_distance(v))
    by_time = restitution_for(s, v, "contact_time", t0, **kw)
    by_distance = restitution_for(s, v, "contact_distance", v * t0, **kw)
    assert np.isfinite(by_time) and by_time == by_distance
    assert by_time != restitution_for(s, v, "contact_distance", t0, **kw)


def _onebox_at(v):
    kw = dict(ONEBOX, impact_angle=np.radians(10.0))
    kw.pop("ground_drag")
    return float(toor_araszewski_distance(v)), kw


def test_the_matched_restitution_extrapolates_below_zero_to_minus_half_then_is_nan():
    """restitution_for's solver searches e in [-0.5, 1] by default: a low drag needs e < 0."""
    v = 30 / 3.6
    s, kw = _onebox_at(v)
    assert restitution_for(s, v, "ground_drag", 0.2, **kw) == pytest.approx(-0.32195, abs=1e-4)
    assert np.isnan(restitution_for(s, v, "ground_drag", 0.05, **kw))
    assert np.isnan(restitution_for(s, v, "ground_drag", 0.2, lower=0.0, **kw))
    base = restitution_for(s, v, ground_drag=0.6, **kw)
    assert base == pytest.approx(0.08115, abs=1e-4)


def test_a_bracket_with_no_match_at_one_end_is_nan():
    v = 30 / 3.6
    s, kw = _onebox_at(v)
    assert np.isnan(parameter_for_restitution("ground_drag", 0.2, s, v, (0.05, 2.0), **kw))
    assert np.isnan(parameter_for_restitution("ground_drag", 0.2, s, v, (2.0, 0.05), **kw))
    got = parameter_for_restitution("ground_drag", 0.2, s, v, (0.6, 2.0), **kw)
    assert restitution_for(s, v, "ground_drag", got, **kw) == pytest.approx(0.2, abs=1e-9)


def test_exponent_step_default_and_its_range():
    v = np.array([10.0])
    kw = dict(ONEBOX, restitution=0.1, impact_angle=0.0)
    assert local_speed_exponent(v, **kw) == pytest.approx(
        local_speed_exponent(v, step=1e-3, **kw), abs=1e-6
    )
    with pytest.raises(ValueError, match="step"):
        local_speed_exponent(v, step=0.2, **kw)
    with pytest.raises(ValueError, match="vehicle_speed"):
        local_speed_exponent(np.array([0.0]), **kw)


def test_exponent_refusals_name_the_argument_its_value_and_range_with_unit():
    """The one-line refusal a caller reads: argument, first bad value, interval, unit."""
    kw = dict(ONEBOX, restitution=0.1, impact_angle=0.0)
    with pytest.raises(ValueError) as speed:
        local_speed_exponent(np.array([12.0, -1.0]), **kw)
    assert str(speed.value) == "vehicle_speed=-1.0 is outside the allowed range (0, inf) m/s"
    with pytest.raises(ValueError) as step:
        local_speed_exponent(np.array([10.0]), step=0.0, **kw)
    assert str(step.value) == "step=0.0 is outside the allowed range (0, 0.1]"


def test_a_bracket_end_that_gives_the_restitution_exactly_is_the_answer():
    """A difference of zero at an end of the bracket is a match there, not "no match"."""
    v = 30 / 3.6
    s, kw = _onebox_at(v)
    e_at_low = restitution_for(s, v, "ground_drag", 0.6, **kw)
    got = parameter_for_restitution("ground_drag", e_at_low, s, v, (0.6, 2.0), **kw)
    assert got == 0.6


@pytest.mark.parametrize("bracket", [(0.0, 1.0), (1.0, 3.0)], ids=["upper end", "lower end"])
def test_a_bracket_end_that_gives_the_restitution_is_the_answer(bracket):
    """x_L = 1 m gives e at 20 km/h: a bracket ending at 1 m returns exactly 1 m."""
    kw = dict(ONEBOX, impact_angle=np.radians(10.0))
    v = 20 / 3.6
    s = float(toor_araszewski_distance(v))
    e = restitution_for(s, v, "contact_distance", 1.0, **kw)
    assert np.isfinite(e)
    assert parameter_for_restitution("contact_distance", e, s, v, bracket, **kw) == 1.0
