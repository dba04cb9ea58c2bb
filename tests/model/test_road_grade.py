"""Road grade φ in the throw model: the sheets' φ = 0 row, and a grade checked against a
direct numerical integration of the flight and the slide in world coordinates."""

import numpy as np
import pytest
from scipy.integrate import solve_ivp

from pedthrow.data import sheet
from pedthrow.model.throw import throw
from pedthrow.paper.sheet import inputs_from_sheet

G = 9.81


def _integrated_throw(vpx, vpy, h, x_l, f_p, phi, g=G):
    """Throw distance along the road, from a numerical integration in world coordinates.

    World frame: X horizontal, Y vertical, gravity (0, -g); the road is the line through
    the contact point at angle φ. The launch point is at x_L along the road and h normal to
    it; the launch velocity (V_px along, V_py normal to the road) is turned into the world
    frame, integrated (RK45, tight tolerances) to the landing event on the road line; at
    landing the ground removes f_p times the normal speed from the along-road speed; the
    slide is integrated as dv/dt = -g (f_p cos φ + sin φ) to rest.
    """
    t_hat = np.array([np.cos(phi), np.sin(phi)])  # along the road
    n_hat = np.array([-np.sin(phi), np.cos(phi)])  # normal to it
    p0 = x_l * t_hat + h * n_hat
    v0 = vpx * t_hat + vpy * n_hat

    def flight(_, y):
        return [y[2], y[3], 0.0, -g]

    def ground(_, y):
        return y[0] * n_hat[0] + y[1] * n_hat[1]

    ground.terminal, ground.direction = True, -1
    sol = solve_ivp(
        flight, (0, 20), [*p0, *v0], events=ground, rtol=1e-12, atol=1e-12, max_step=0.01
    )
    y = sol.y_events[0][0]
    landing = y[:2] @ t_hat
    v_t, v_n = y[2:] @ t_hat, y[2:] @ n_hat
    v_g = max(v_t - f_p * abs(v_n), 0.0)
    decel = g * (f_p * np.cos(phi) + np.sin(phi))

    def slide(_, y):
        return [y[1], -decel]

    def stop(_, y):
        return y[1]

    stop.terminal = True
    sl = solve_ivp(slide, (0, 60), [0.0, v_g], events=stop, rtol=1e-12, atol=1e-12)
    return landing + sl.y_events[0][0][0]


@pytest.mark.parametrize("name", ["appendix_a", "appendix_b"])
def test_zero_grade_reproduces_the_sheets(name):
    """The sheets' φ row is 0.00: road_grade=0 gives the same numbers, bit for bit."""
    rows = {r["key"]: r for r in sheet(name)}
    assert float(rows["road_grade_deg"]["printed"]) == 0.0
    kw = inputs_from_sheet(sheet(name))
    a, b = throw(**kw), throw(**kw, road_grade=0.0)
    for key, value in a.as_dict().items():
        assert np.array_equal(value, getattr(b, key)), key


@pytest.mark.parametrize("phi_deg", [-5.0, 0.0, 3.0, 8.0])
@pytest.mark.parametrize("name", ["appendix_a", "appendix_b"])
def test_grade_matches_a_direct_integration(name, phi_deg):
    kw = inputs_from_sheet(sheet(name))
    phi = np.radians(phi_deg)
    r = throw(**kw, road_grade=phi)
    expected = _integrated_throw(
        float(r.impact.pedestrian_vx),
        float(r.impact.pedestrian_vy),
        kw["launch_height"],
        kw["contact_distance"],
        kw["ground_drag"],
        phi,
    )
    # The integration's tolerances are 1e-12; its event location and the slide's end are
    # found to about 1e-9 m, far inside 1e-6 m.
    assert float(r.throw_distance) == pytest.approx(expected, abs=1e-6)


def test_uphill_shortens_and_downhill_lengthens_the_throw():
    kw = inputs_from_sheet(sheet("appendix_b"))
    s = [float(throw(**kw, road_grade=np.radians(d)).throw_distance) for d in (-4, 0, 4)]
    assert s[0] > s[1] > s[2]


def test_vehicle_braking_on_a_grade_by_hand():
    """s_2 = v'_c² / (2 g (a_2 cos φ + sin φ)), by hand for Appendix B at 5° uphill."""
    kw = inputs_from_sheet(sheet("appendix_b"))
    phi = np.radians(5.0)
    r = throw(**kw, road_grade=phi)
    v = float(r.vehicle_speed_after)
    assert float(r.vehicle_braking_distance) == pytest.approx(
        v**2 / (2 * G * (0.70 * np.cos(phi) + np.sin(phi))), rel=1e-14
    )


def test_grade_out_of_range_or_too_steep_downhill_raises():
    kw = inputs_from_sheet(sheet("appendix_b"))
    with pytest.raises(ValueError, match="road_grade"):
        throw(**kw, road_grade=np.radians(40.0))
    with pytest.raises(ValueError, match="cannot bring the motion to rest"):
        throw(**{**kw, "ground_drag": 0.2}, road_grade=np.radians(-15.0))


@pytest.mark.parametrize("phi_deg", [-4.0, 6.0])
def test_paths_on_a_grade_end_where_the_sheet_says(phi_deg):
    """The plotted paths follow the model on a grade: the pedestrian lands at x_L + R at
    t_0 + t_f and rests at s_p at t_p, its flight's highest point h + V_py² / (2 g cos φ)
    above the road; the vehicle stops at s_veh, braking at g (a_2 cos φ + sin φ)."""
    from pedthrow.model.throw import trajectory, vehicle_path

    kw = inputs_from_sheet(sheet("appendix_a"))
    phi = np.radians(phi_deg)
    r = throw(**kw, road_grade=phi)
    tr = trajectory(r, n=2001)
    flight = tr["phase"] == "flight"
    assert tr["x"][flight][-1] == pytest.approx(float(r.contact_distance + r.range), abs=1e-12)
    assert tr["t"][flight][-1] == pytest.approx(float(r.time_to_ground))
    vpy = float(r.impact.pedestrian_vy)
    apex = kw["launch_height"] + vpy**2 / (2 * G * np.cos(phi))
    assert tr["y"].max() == pytest.approx(apex, abs=1e-6)
    assert tr["x"][-1] == pytest.approx(float(r.throw_distance))
    assert tr["t"][-1] == pytest.approx(float(r.pedestrian_time))
    vp = vehicle_path(r)
    assert vp["x"][-1] == pytest.approx(float(r.vehicle_travel), rel=1e-12)
    # (the sheet's t_c counts x_L at v'_c0, t_c1 = (x_L + s_1) / v'_c0; the path takes t_0)
    v = float(r.vehicle_speed_after)
    stop = float(r.contact_time) + kw["uniform_distance"] / v
    stop += v / (G * (kw["vehicle_decel"] * np.cos(phi) + np.sin(phi)))
    assert vp["t"][-1] == pytest.approx(stop, rel=1e-12)
    assert np.all(np.diff(vp["x"]) >= -1e-12)


@pytest.mark.parametrize("name, coeff", [("ground_drag", 0.2), ("vehicle_decel", 0.1)])
def test_a_downhill_grade_that_cannot_stop_the_motion_is_refused_in_full(name, coeff):
    """φ must exceed -atan(coeff) for the slide and the vehicle's braking to end: at the
    bound it is refused naming the coefficient; just above it the case computes."""
    import math

    from pedthrow.model._validate import ParameterError

    kw = {**inputs_from_sheet(sheet("appendix_b")), name: coeff}
    bound = -math.atan(coeff)
    with pytest.raises(ParameterError) as exc:
        throw(**kw, road_grade=bound)
    assert str(exc.value) == (
        f"road_grade={bound!r} is outside the allowed range (-atan({name}), π/6] rad "
        f"(on this downhill grade {name} cannot bring the motion to rest)"
    )
    assert (exc.value.parameter, exc.value.value) == ("road_grade", bound)
    assert np.isfinite(float(throw(**kw, road_grade=bound * (1 - 1e-6)).throw_distance))


def test_a_vehicle_that_would_stop_during_contact_is_refused_in_full():
    from pedthrow.model._validate import ParameterError

    kw = {**inputs_from_sheet(sheet("appendix_b")), "contact_decel": 5.0, "contact_distance": 20.0}
    with pytest.raises(ParameterError) as exc:
        throw(**kw)
    assert str(exc.value) == (
        "contact_distance=20.0 is outside the allowed range [0, the distance the vehicle covers "
        "before braking during contact stops it) (with this speed and contact_decel the vehicle "
        "would stop during contact)"
    )
