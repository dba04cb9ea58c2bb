"""pedthrow.model.throw: the enhanced Han-Brach throw model's phases and invariants."""

import numpy as np
import pytest
from hypothesis import given
from hypothesis import strategies as st

from pedthrow.model.impact import critical_impulse_ratio
from pedthrow.model.throw import throw, trajectory, vehicle_path

from .. import strategies as S

BASE = dict(
    vehicle_speed=11.0,
    vehicle_mass=1700.0,
    pedestrian_mass=75.7,
    impact_angle=np.radians(76.6),
    restitution=0.6,
    impulse_ratio=1.0,
    ground_drag=0.5,
    launch_height=0.95,
    vehicle_decel=0.8,
    contact_distance=0.5,
    uniform_distance=1.0,
)


@given(
    S.speed,
    st.floats(0.5, 10.0),
    S.vehicle_mass,
    S.pedestrian_mass,
    S.angle,
    S.restitution,
    S.fraction,
    S.ground_drag,
    S.height,
    S.decel,
)
def test_throw_distance_grows_with_speed(v, dv, mc, mp, gamma, e, f, fp, h, a2):
    mu = f * float(critical_impulse_ratio(v, mc, gamma, e))
    kw = dict(
        vehicle_mass=mc,
        pedestrian_mass=mp,
        impact_angle=gamma,
        restitution=e,
        impulse_ratio=mu,
        ground_drag=fp,
        launch_height=h,
        vehicle_decel=a2,
    )
    slow, fast = throw(v, **kw), throw(v + dv, **kw)
    assert float(fast.throw_distance) > float(slow.throw_distance)
    assert float(fast.vehicle_travel) > float(slow.vehicle_travel)


@given(
    st.floats(5.0, 30.0),
    S.angle,
    S.restitution,
    S.fraction,
    S.ground_drag,
    S.height,
    st.floats(0.0, 1.0),
)
def test_phases_add_up(v, gamma, e, f, fp, h, x_l):
    mu = f * float(critical_impulse_ratio(v, 1500.0, gamma, e))
    r = throw(v, 1500.0, 70.0, gamma, e, mu, fp, h, 0.8, x_l, 0.5)
    assert float(r.throw_distance) == pytest.approx(float(x_l + r.range + r.slide_distance))
    assert float(r.pedestrian_time) == pytest.approx(
        float(r.contact_time + r.flight_time + r.slide_time)
    )
    assert float(r.vehicle_travel) == pytest.approx(float(x_l + 0.5 + r.vehicle_braking_distance))
    assert float(r.rest_gap) == pytest.approx(float(r.vehicle_travel - r.throw_distance))
    # The flight ends on the ground: h + V_py t - g t²/2 = 0.
    t, vy = float(r.flight_time), float(r.impact.pedestrian_vy)
    assert h + vy * t - 0.5 * 9.81 * t**2 == pytest.approx(0.0, abs=1e-9)
    assert float(r.ground_speed_after_landing) >= 0.0


def test_ground_impact_never_reverses_the_pedestrian():
    # A steep landing with a large drag: V_px - f_p v_y < 0, so the slide is zero, not negative.
    r = throw(5.0, 1500.0, 70.0, np.radians(60.0), 1.0, 0.0, 3.0, 1.0, 0.8)
    assert float(r.impact.pedestrian_vx) < 3.0 * float(r.landing_vertical_speed)
    assert float(r.ground_speed_after_landing) == 0.0
    assert float(r.slide_distance) == 0.0
    assert float(r.throw_distance) == pytest.approx(float(r.range))


def test_ground_impact_removes_fp_times_vertical_speed():
    r = throw(**BASE)
    expected = float(r.impact.pedestrian_vx - 0.5 * r.landing_vertical_speed)
    assert float(r.ground_speed_after_landing) == pytest.approx(expected)
    assert float(r.slide_distance) == pytest.approx(expected**2 / (2 * 0.5 * 9.81))


def test_contact_time_and_braking_impulse():
    r = throw(**BASE)
    assert float(r.contact_time) == pytest.approx(0.5 / 11.0)
    assert float(r.braking_impulse) == pytest.approx(-0.8 * 1700.0 * 9.81 * 0.5 / 11.0)
    off = throw(**BASE, contact_decel=0.0)
    assert float(off.braking_impulse) == 0.0
    assert float(off.vehicle_speed_after) > float(r.vehicle_speed_after)


def test_sweep_broadcasts():
    v = np.linspace(3.0, 20.0, 50)[:, None]
    e = np.linspace(0.0, 1.0, 11)[None, :]
    r = throw(v, 1500.0, 70.0, 0.0, e, 0.0, 0.6, 0.9, 0.7)
    assert r.throw_distance.shape == (50, 11)
    assert np.all(np.diff(r.throw_distance, axis=0) > 0)
    assert np.all(np.diff(r.throw_distance, axis=1) > 0)


def test_trajectory_and_vehicle_path_end_at_rest_positions():
    r = throw(**BASE)
    tr = trajectory(r)
    assert tr["x"][-1] == pytest.approx(float(r.throw_distance))
    assert tr["y"][-1] == 0.0 and tr["y"][0] == pytest.approx(0.95)
    assert tr["t"][-1] == pytest.approx(float(r.pedestrian_time))
    vp = vehicle_path(r)
    assert vp["x"][-1] == pytest.approx(float(r.vehicle_travel))
    assert np.all(np.diff(vp["x"]) >= -1e-12)
    with pytest.raises(ValueError, match="single case"):
        trajectory(throw(**{**BASE, "vehicle_speed": np.array([10.0, 12.0])}))


BAD = [
    ("ground_drag", 0.0, "(0, inf)"),
    ("ground_drag", -0.5, "(0, inf)"),
    ("launch_height", -0.1, "[0, inf)"),
    ("vehicle_decel", 0.0, "(0, inf)"),
    ("contact_distance", -1.0, "[0, inf)"),
    ("uniform_distance", -1.0, "[0, inf)"),
    ("gravity", 0.0, "(0, inf)"),
    ("launch_height", np.nan, "finite"),
    ("ground_drag", np.inf, "finite"),
    ("vehicle_speed", -3.0, "(0, inf)"),
    ("restitution", 2.0, "[0, 1]"),
    ("impact_angle", 2.0, "[0, 1.5708)"),
]


@pytest.mark.parametrize(("name", "value", "allowed"), BAD)
def test_bad_input(name, value, allowed):
    with pytest.raises(ValueError, match=name) as info:
        throw(**{**BASE, name: value})
    assert allowed in str(info.value)


def test_vehicle_stopped_during_contact_raises():
    with pytest.raises(ValueError, match="contact_distance=0.5 .*stop during contact"):
        throw(
            **{
                **BASE,
                "vehicle_speed": 2.0,
                "contact_distance": 0.5,
                "vehicle_decel": 1.0,
                "contact_decel": 4.0,
            }
        )


def test_vehicle_pushed_backwards_by_the_impact_raises():
    """A light 'vehicle' (50 kg) on a 75 kg pedestrian, e = 1: V'_c = v_c (1 - 2·75/125) < 0,
    while P_n > 0; the model must refuse it rather than return V'_c < 0."""
    with pytest.raises(ValueError, match="stop during contact"):
        throw(10.0, 50.0, 75.0, 0.0, 1.0, 0.0, 0.6, 0.9, 0.7)


def test_the_kernels_use_the_momentum_convention_unless_told():
    """`_throw` and `_throw_distance` (what the fit and the sweeps call) give, by default,
    the vehicle speed after contact of `throw`'s default, the x-momentum balance (with
    braking during contact, where the two conventions differ)."""
    from pedthrow.model.throw import _throw, _throw_distance

    checked = throw(**BASE)
    args = (11.0, 1700.0, 75.7, np.radians(76.6), 0.6, 1.0, 0.5, 0.95)
    res = _throw(*args, 0.8, 0.5, 1.0, 9.81, 0.8)
    assert float(res.vehicle_speed_after) == float(checked.vehicle_speed_after)
    assert float(res.vehicle_speed_after) == float(res.impact.vehicle_vx)
    sheet = _throw(*args, 0.8, 0.5, 1.0, 9.81, 0.8, vehicle_convention="sheet")
    assert float(sheet.vehicle_speed_after) > float(res.vehicle_speed_after)
    c, s = np.cos(np.radians(76.6)), np.sin(np.radians(76.6))
    s_p, p_n, v_after = _throw_distance(
        11.0, 1700.0, 75.7, c, s, 0.6, 1.0, 0.5, 0.95, 0.5, 9.81, 0.8
    )
    assert float(v_after) == pytest.approx(float(checked.vehicle_speed_after), rel=1e-14)
    assert float(s_p) == pytest.approx(float(checked.throw_distance), rel=1e-14)
    assert float(p_n) == pytest.approx(float(checked.impact.normal_impulse), rel=1e-14)


def test_a_trajectory_of_several_cases_is_refused_naming_the_field_and_its_shape():
    res = throw(**{**BASE, "vehicle_speed": np.array([10.0, 11.0])})
    with pytest.raises(ValueError) as exc:
        trajectory(res)
    assert str(exc.value) == "trajectory needs a single case; contact_time has shape (2,)"
    with pytest.raises(ValueError) as exc:
        vehicle_path(res)
    assert str(exc.value) == "vehicle_path needs a single case; contact_time has shape (2,)"


def test_the_defaults_of_throw_and_its_helpers_are_the_documented_ones():
    """No contact or uniform travel, g = 9.81 m/s², f_c = a_2, the momentum convention, a level
    road; vehicle_speed_after: no braking, momentum; x_L from P_B: g = 9.81 m/s²."""
    from pedthrow.model.throw import contact_distance_from_braking_impulse, vehicle_speed_after

    core = {k: BASE[k] for k in list(BASE)[:9]}
    got = throw(**core)
    given_all = throw(
        **core,
        contact_distance=0.0,
        uniform_distance=0.0,
        gravity=9.81,
        contact_decel=0.8,
        vehicle_convention="momentum",
        road_grade=0.0,
    )
    for name in ("throw_distance", "vehicle_travel", "vehicle_time", "contact_time"):
        assert float(getattr(got, name)) == float(getattr(given_all, name))
    braked = throw(**BASE)
    assert float(braked.braking_impulse) == float(throw(**BASE, contact_decel=0.8).braking_impulse)
    assert float(braked.braking_impulse) != float(throw(**BASE, contact_decel=0.4).braking_impulse)
    args = (11.0, 1700.0, 75.7, np.radians(76.6), 0.6, 1.0)
    assert float(vehicle_speed_after(*args)) == float(vehicle_speed_after(*args, 0.0, "momentum"))
    assert float(vehicle_speed_after(*args, -100.0)) == float(
        vehicle_speed_after(*args, -100.0, "momentum")
    )
    x_l = contact_distance_from_braking_impulse(-100.0, 11.0, 1700.0, 0.8)
    assert float(x_l) == float(
        contact_distance_from_braking_impulse(-100.0, 11.0, 1700.0, 0.8, 9.81)
    )
