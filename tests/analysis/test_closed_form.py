"""The closed-form inversion (:func:`pedthrow.analysis.fit.closed_form`) case by case: inside the
bounds, and each way a target can fall outside the model's reach, each checked against a
forward run of :func:`pedthrow.model.throw.throw` (tests added for mutants a mutation run left
alive in ``fit._closed_form_arrays``; issue 9, item 11)."""

import numpy as np
import pytest
from hypothesis import assume, given
from hypothesis import strategies as st

from pedthrow.analysis.fit import closed_form
from pedthrow.model.impact import critical_impulse_ratio, max_energy_impulse_ratio

from .. import strategies as S
from ..cases import SUV, forward, targets

G = 9.81
_forward = forward
_targets = targets


@given(
    S.speed,
    st.floats(np.radians(20.0), np.radians(80.0)),
    S.restitution,
    S.fraction,
    st.floats(0.2, 1.0),
    S.height,
    S.distance,
)
def test_closed_form_recovers_the_parameters_of_a_forward_run(v, gamma, e, f, fp, h, x_l):
    """Targets made by the forward model at (e, μ, f_p) inside the bounds invert to exactly
    those values, with no reason given."""
    kw = dict(vehicle_speed=v, impact_angle=gamma, launch_height=h, contact_distance=x_l)
    mu = f * float(critical_impulse_ratio(v, SUV["vehicle_mass"], gamma, e))
    try:
        r = _forward(e, mu, fp, **kw)
    except ValueError:
        assume(False)
    assume(float(r.slide_distance) > 1e-3)  # f_p is determined only by a slide
    cf = closed_form(*_targets(r), **{**SUV, **kw})
    assert cf.inside and cf.reasons == ()
    assert cf.restitution == pytest.approx(e, abs=1e-9)
    assert cf.impulse_ratio == pytest.approx(mu, abs=1e-9)
    assert cf.ground_drag == pytest.approx(fp, rel=1e-7)


def test_launch_angle_above_gamma_gives_a_negative_mu_and_f_p_at_mu_zero():
    """θ = 80° > γ = 76.6°: μ = tan(γ − θ) < 0, returned unclipped, with the reason; e and
    f_p then follow at μ clipped to 0, so a forward run at (e, 0, f_p) gives the speed and
    the throw distance."""
    speed, theta, s = 4.0, 80.0, 12.4  # at μ = 0, 4 m/s needs e in (0, 1)
    cf = closed_form(speed, theta, s, **SUV)
    assert 0.0 < cf.restitution < 1.0
    assert cf.impulse_ratio == pytest.approx(np.tan(SUV["impact_angle"] - np.radians(theta)))
    assert cf.impulse_ratio < 0 and not cf.inside
    assert any("above γ = 76.6 deg" in r for r in cf.reasons)
    r = _forward(cf.restitution, 0.0, cf.ground_drag)
    assert float(r.launch_speed) == pytest.approx(speed, rel=1e-12)
    assert float(r.throw_distance) == pytest.approx(s, rel=1e-9)


def test_launch_angle_at_or_below_gamma_minus_90_has_no_mu():
    """θ ≤ γ − 90°: no μ ≥ 0 (nor any μ) gives it; μ is NaN and the reason says why; the
    later steps use μ = 0."""
    cf = closed_form(4.0, -20.0, 12.4, **SUV)  # γ − 90° = −13.4°
    assert np.isnan(cf.impulse_ratio) and not cf.inside and 0.0 < cf.restitution < 1.0
    assert any("at or below γ − 90° = -13.4 deg" in r for r in cf.reasons)
    r = _forward(cf.restitution, 0.0, cf.ground_drag)
    assert float(r.launch_speed) == pytest.approx(4.0, rel=1e-12)
    assert float(r.throw_distance) == pytest.approx(12.4, rel=1e-9)
    assert cf.as_dict()["impulse_ratio"] is None


def test_launch_angle_exactly_at_gamma_minus_90_has_no_mu():
    """θ = γ − 90° itself (−13.4° for γ = 76.6°, equal in floating point): atan μ would be
    90°, so there is no μ; μ is NaN (not tan(π/2) ≈ 1.6e16) and the one reason says why."""
    cf = closed_form(4.0, -13.4, 12.4, **SUV)
    assert np.isnan(cf.impulse_ratio) and not cf.inside
    assert cf.reasons == (
        "launch angle -13.4 deg at or below γ − 90° = -13.4 deg (θ = γ − atan μ)",
    )
    r = _forward(cf.restitution, 0.0, cf.ground_drag)
    assert float(r.launch_speed) == pytest.approx(4.0, rel=1e-12)


def test_launch_speed_above_the_model_at_e_one_needs_e_above_one():
    """A launch speed beyond e = 1: e > 1 returned with the reach at e = 1 in the reason; f_p
    is found at e clipped to 1."""
    mu = 1.673
    reach = float(_forward(1.0, mu, 0.5).launch_speed)
    theta = float(_forward(1.0, mu, 0.5).launch_angle_deg)
    cf = closed_form(reach * 1.05, theta, 14.0, **SUV)
    assert cf.restitution > 1.0 and not cf.inside
    assert any(f"above the model's {reach:.4g} m/s at e = 1" in r for r in cf.reasons)
    # linear in 1 + e: 5 % more speed is 5 % more (1 + e) v_c m_c + P_B
    assert cf.impulse_ratio == pytest.approx(mu, abs=1e-9)
    r = _forward(1.0, mu, cf.ground_drag)
    assert float(r.throw_distance) == pytest.approx(14.0, rel=1e-9)


def test_launch_speed_below_the_model_at_e_zero_needs_e_below_zero():
    mu = 0.3
    low = _forward(0.0, mu, 0.5)
    cf = closed_form(float(low.launch_speed) * 0.9, float(low.launch_angle_deg), 8.0, **SUV)
    assert cf.restitution < 0.0 and not cf.inside
    assert any("below the model's" in r and "at e = 0 " in r for r in cf.reasons)
    r = _forward(0.0, mu, cf.ground_drag)
    assert float(r.throw_distance) == pytest.approx(8.0, rel=1e-9)


def test_throw_shorter_than_the_landing_point_has_no_f_p():
    r = _forward(0.5, 1.0, 0.5)
    landing = float(r.contact_distance + r.range)
    cf = closed_form(float(r.launch_speed), float(r.launch_angle_deg), landing - 0.5, **SUV)
    assert np.isnan(cf.ground_drag) and not cf.inside
    assert any(f"below x_L + airborne range = {landing:.4g} m" in x for x in cf.reasons)
    assert cf.restitution == pytest.approx(0.5, abs=1e-12)


def test_throw_ending_at_the_landing_point_leaves_f_p_undetermined():
    """No slide: every f_p ≥ V_px / v_y stops the pedestrian where it lands; the smallest is
    returned with the reason."""
    r = _forward(0.5, 1.0, 0.5)
    landing = float(r.contact_distance + r.range)
    cf = closed_form(float(r.launch_speed), float(r.launch_angle_deg), landing, **SUV)
    f_stop = float(r.impact.pedestrian_vx) / float(r.landing_vertical_speed)
    assert cf.ground_drag == pytest.approx(f_stop, rel=1e-12)
    assert any("f_p not determined" in x for x in cf.reasons) and not cf.inside
    assert float(_forward(0.5, 1.0, f_stop).slide_distance) == pytest.approx(0.0, abs=1e-12)


def test_a_long_slide_needs_f_p_below_its_bound():
    r = _forward(0.5, 1.0, 0.5)
    cf = closed_form(float(r.launch_speed), float(r.launch_angle_deg), 5000.0, **SUV)
    assert 0.0 < cf.ground_drag < 1e-3 and not cf.inside
    assert any("below the bound 0.001" in x for x in cf.reasons)
    assert float(_forward(0.5, 1.0, cf.ground_drag).throw_distance) == pytest.approx(
        5000.0, rel=1e-9
    )


def test_mu_that_would_create_energy_is_named():
    """A launch angle that needs μ above μ_max(e): the reason gives μ_max."""
    gamma = SUV["impact_angle"]
    e = 0.5
    mu_max = float(max_energy_impulse_ratio(gamma, e))
    mu = mu_max * 1.2
    theta = np.degrees(gamma - np.arctan(mu))
    # the speed a (hypothetical) μ with e = 0.5 would give, from the launch-speed formula
    m_c, m_p, v = SUV["vehicle_mass"], SUV["pedestrian_mass"], SUV["vehicle_speed"]
    p_b = -SUV["vehicle_decel"] * m_c * G * SUV["contact_distance"] / v
    speed = np.cos(gamma) * np.sqrt(1 + mu**2) * (m_c * (1 + e) * v + p_b) / (m_c + m_p)
    cf = closed_form(speed, theta, 30.0, **SUV)
    assert cf.impulse_ratio == pytest.approx(mu, rel=1e-12)
    assert cf.restitution == pytest.approx(e, abs=1e-12)
    assert any(f"above {mu_max:.4g}, the most that does not create energy" in x for x in cf.reasons)
