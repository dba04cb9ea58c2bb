"""The fit's solvers (pedthrow.analysis.fit: solve_restitution, closed_form, round_trip,
restitution_series, fit_throw's multi-start) against forward runs of the model.

Expected values come from forward runs of the model at known parameters (the solver and the
inversion must give them back), from the ballistic and constant-deceleration formulas of the
module docstring of :mod:`pedthrow.model.throw`, from the paper's printed OneBox-Toor
restitutions, or from an independent brute-force grid (the multi-start case).
"""

import numpy as np
import pytest

from pedthrow.analysis.fit import (
    closed_form,
    fit_throw,
    restitution_series,
    round_trip,
    solve_restitution,
)
from pedthrow.data import round_printed
from pedthrow.model._validate import ParameterError
from pedthrow.model.formulas import toor_araszewski_distance
from pedthrow.model.throw import throw
from tests.cases import ROUND_TRIP_COLUMNS

# OneBox + child (the paper's OneBox-Toor section), with every optional input non-default so
# that an input dropped on its way to the model changes the answer.
ONEBOX = dict(
    vehicle_mass=2350.0,
    pedestrian_mass=23.0,
    impulse_ratio=0.3,
    ground_drag=0.6,
    launch_height=0.666,
    vehicle_decel=0.7,
)
EXTRA = dict(contact_distance=0.4, uniform_distance=1.5, gravity=9.5, contact_decel=0.2)
V_ONEBOX = 30 / 3.6
GAMMA = np.radians(20.0)


def _forward(e, **kw):
    """The checked model at restitution e for the OneBox case (keyword inputs as in EXTRA)."""
    p = {**ONEBOX, **kw}
    return throw(
        V_ONEBOX,
        p["vehicle_mass"],
        p["pedestrian_mass"],
        GAMMA,
        e,
        p["impulse_ratio"],
        p["ground_drag"],
        p["launch_height"],
        p["vehicle_decel"],
        p.get("contact_distance", 0.0),
        p.get("uniform_distance", 0.0),
        p.get("gravity", 9.81),
        p.get("contact_decel"),
    )


def _solve(target, **kw):
    return solve_restitution(target, vehicle_speed=V_ONEBOX, impact_angle=GAMMA, **{**ONEBOX, **kw})


# ---------------------------------------------------------------------------------------------
# solve_restitution


def test_solve_restitution_inverts_a_forward_run_with_every_input():
    """The e of a forward run is found again, and the run it returns is that forward run:
    contact distance, uniform travel, gravity and braking during contact all reach the model."""
    fwd = _forward(0.37, **EXTRA)
    target = float(fwd.throw_distance)
    sol = _solve(target, **EXTRA)
    assert sol.reachable and sol.physical is True
    assert sol.restitution == pytest.approx(0.37, abs=1e-13)
    assert sol.target == target
    assert sol.lowest_distance == pytest.approx(float(_forward(0.0, **EXTRA).throw_distance))
    assert sol.highest_distance == pytest.approx(float(_forward(1.0, **EXTRA).throw_distance))
    r = sol.result
    assert float(r.throw_distance) == pytest.approx(target, rel=1e-12)
    for name in ("uniform_distance", "gravity", "braking_impulse", "vehicle_travel", "range"):
        assert float(getattr(r, name)) == pytest.approx(float(getattr(fwd, name)), rel=1e-12)
    assert float(r.uniform_distance) == 1.5 and float(r.gravity) == 9.5


@pytest.mark.parametrize("e0", [0.66, 0.67])
def test_solve_restitution_finds_the_root_to_about_1e_14(e0):
    """Brent's method run to xtol = rtol = 1e-14: the e of a forward run comes back to a few
    1e-15 (scipy's default xtol of 2e-12 leaves errors of 4e-13 at these e)."""
    sol = _solve(float(_forward(e0).throw_distance))
    assert abs(sol.restitution - e0) < 5e-14


def test_solve_restitution_defaults():
    """Without the optional inputs: no contact distance, no uniform travel, g = 9.81, braking
    during contact at vehicle_decel (here irrelevant, as x_L = 0)."""
    fwd = _forward(0.6)
    sol = _solve(float(fwd.throw_distance))
    assert sol.restitution == pytest.approx(0.6, abs=1e-13)
    assert float(sol.result.uniform_distance) == 0.0
    assert float(sol.result.contact_distance) == 0.0
    assert float(sol.result.vehicle_travel) == pytest.approx(float(fwd.vehicle_travel))
    # braking during contact defaults to vehicle_decel: with x_L > 0 it gives P_B = -a_2 m_c g t_0
    fwd = _forward(0.6, contact_distance=0.5)
    sol = _solve(float(fwd.throw_distance), contact_distance=0.5)
    assert sol.restitution == pytest.approx(0.6, abs=1e-13)
    p_b = -0.7 * 2350.0 * 9.81 * 0.5 / V_ONEBOX
    assert float(sol.result.braking_impulse) == pytest.approx(p_b, rel=1e-12)


def test_solve_restitution_at_the_ends_of_the_bracket():
    """A target equal to the throw at e = 1 (or at e = lower) is reachable and gives that end
    exactly; e = 0 is physical."""
    d1 = float(_forward(1.0).throw_distance)
    top = _solve(d1)
    assert top.reachable and top.restitution == 1.0 and top.physical
    assert top.highest_distance == d1
    d0 = float(_forward(0.0).throw_distance)
    bottom = _solve(d0)
    assert bottom.reachable and bottom.restitution == 0.0 and bottom.physical is True
    assert bottom.lowest_distance == d0
    assert float(bottom.result.throw_distance) == d0


@pytest.mark.parametrize("factor", [0.5, 2.0])
def test_solve_restitution_unreachable(factor):
    """No e in [0, 1] gives the target: NaN, not physical, not reachable, the bracket's
    distances (the throws at e = 0 and e = 1) and no result."""
    d0, d1 = float(_forward(0.0).throw_distance), float(_forward(1.0).throw_distance)
    target = factor * (d0 if factor < 1 else d1)
    sol = _solve(target)
    assert np.isnan(sol.restitution)
    assert sol.target == target
    assert sol.physical is False and sol.reachable is False
    assert sol.lowest_distance == pytest.approx(d0, rel=1e-12)
    assert sol.highest_distance == pytest.approx(d1, rel=1e-12)
    assert sol.result is None


def test_solve_restitution_below_zero_is_not_physical():
    """With lower < 0 a target below the e = 0 throw is reached by extrapolation, flagged."""
    d0 = float(_forward(0.0).throw_distance)
    sol = _solve(0.97 * d0, lower=-0.5)
    assert sol.reachable and sol.physical is False and -0.5 < sol.restitution < 0.0
    assert float(sol.result.throw_distance) == pytest.approx(0.97 * d0, rel=1e-12)


def test_solve_restitution_refuses_a_contact_that_creates_energy():
    """At a physical root the model is run with its checks: μ above the energy limit at
    every e (μ_max <= 1 for a vertical front) is refused."""
    kw = dict(ONEBOX, impulse_ratio=1.05)
    probe = solve_restitution(1.0, vehicle_speed=V_ONEBOX, impact_angle=0.0, **kw)
    target = 0.5 * (probe.lowest_distance + probe.highest_distance)
    with pytest.raises(ParameterError) as err:
        solve_restitution(target, vehicle_speed=V_ONEBOX, impact_angle=0.0, **kw)
    assert err.value.parameter == "impulse_ratio"


@pytest.mark.parametrize(
    ("name", "value", "allowed"),
    [
        ("throw_distance", 0.0, "(0, inf) m"),
        ("throw_distance", -1.0, "(0, inf) m"),
        ("lower", -1.0, "(-1, 1)"),
        ("lower", 1.0, "(-1, 1)"),
        ("lower", -1.5, "(-1, 1)"),
        ("impulse_ratio", -0.1, "[0, inf)"),
        ("ground_drag", 0.0, "(0, inf)"),
        ("ground_drag", -0.2, "(0, inf)"),
    ],
)
def test_solve_restitution_checks(name, value, allowed):
    kw = dict(ONEBOX, throw_distance=5.0)
    kw[name] = value
    with pytest.raises(ParameterError) as err:
        solve_restitution(
            kw.pop("throw_distance"), vehicle_speed=V_ONEBOX, impact_angle=GAMMA, **kw
        )
    assert err.value.parameter == name
    assert err.value.allowed == allowed
    assert err.value.value == value


def test_solve_restitution_accepts_inputs_inside_the_ranges():
    """Small positive targets, lower just inside (-1, 1), μ = 0 are accepted."""
    assert not _solve(0.5).reachable  # a 0.5 m throw is below the e = 0 throw, but allowed
    sol = _solve(float(_forward(0.5).throw_distance), lower=-0.99)
    assert sol.restitution == pytest.approx(0.5, abs=1e-12)
    sol = _solve(float(_forward(0.5).throw_distance), lower=0.99)
    assert not sol.reachable and sol.lowest_distance == pytest.approx(
        float(_forward(0.99).throw_distance)
    )
    fwd = _forward(0.5, impulse_ratio=0.0)
    sol = _solve(float(fwd.throw_distance), impulse_ratio=0.0)
    assert sol.restitution == pytest.approx(0.5, abs=1e-12)


# ---------------------------------------------------------------------------------------------
# closed_form


def test_closed_form_recovers_a_forward_run_with_every_input():
    kw = dict(contact_distance=0.4, gravity=9.5, contact_decel=0.2)
    fwd = _forward(0.45, ground_drag=0.55, **kw)
    cf = closed_form(
        float(fwd.launch_speed),
        float(fwd.launch_angle_deg),
        float(fwd.throw_distance),
        vehicle_speed=V_ONEBOX,
        vehicle_mass=2350.0,
        pedestrian_mass=23.0,
        impact_angle=GAMMA,
        launch_height=0.666,
        vehicle_decel=0.7,
        uniform_distance=1.5,
        **kw,
    )
    assert cf.inside and cf.reasons == ()
    assert (cf.restitution, cf.impulse_ratio, cf.ground_drag) == pytest.approx(
        (0.45, 0.3, 0.55), abs=1e-10
    )


def test_closed_form_defaults_and_checks():
    """Defaults x_L = 0 (and s_1 = 0, g = 9.81, f_c = a_2); a negative uniform_distance is
    refused although it does not enter the inversion."""
    fwd = _forward(0.45)
    args = (float(fwd.launch_speed), float(fwd.launch_angle_deg), float(fwd.throw_distance))
    fixed = dict(
        vehicle_speed=V_ONEBOX,
        vehicle_mass=2350.0,
        pedestrian_mass=23.0,
        impact_angle=GAMMA,
        launch_height=0.666,
        vehicle_decel=0.7,
    )
    cf = closed_form(*args, **fixed)
    assert (cf.restitution, cf.impulse_ratio, cf.ground_drag) == pytest.approx(
        (0.45, 0.3, 0.6), abs=1e-10
    )
    with pytest.raises(ParameterError) as err:
        closed_form(*args, **fixed, uniform_distance=-1.0)
    assert err.value.parameter == "uniform_distance"


# ---------------------------------------------------------------------------------------------
# round_trip and restitution_series (used by notebooks 02-04)

TRIP = dict(
    vehicle_mass=1500.0,
    pedestrian_mass=75.0,
    impact_angle=np.radians(60.0),
    launch_height=1.0,
    vehicle_decel=0.8,
    contact_distance=0.5,
)


@pytest.mark.parametrize("extra", [{}, {"uniform_distance": 2.0, "gravity": 9.6}])
def test_round_trip_recovers_the_parameters(extra):
    speeds = np.array([8.0, 12.0, 16.0])
    df = round_trip(speeds, restitution=0.5, impulse_ratio=0.8, ground_drag=0.6, **TRIP, **extra)
    assert len(df) == 3
    np.testing.assert_allclose(df.speed_kmh, speeds * 3.6, rtol=1e-15)
    for v, row in zip(speeds, df.itertuples(), strict=True):
        fwd = throw(
            v, 1500.0, 75.0, np.radians(60.0), 0.5, 0.8, 0.6, 1.0, 0.8, 0.5,
            extra.get("uniform_distance", 0.0), extra.get("gravity", 9.81),
        )  # fmt: skip
        assert row.launch_speed == pytest.approx(float(fwd.launch_speed), rel=1e-12)
        assert row.launch_angle_deg == pytest.approx(float(fwd.launch_angle_deg), rel=1e-12)
        assert row.throw_distance == pytest.approx(float(fwd.throw_distance), rel=1e-12)
    np.testing.assert_allclose(df.restitution_fitted, 0.5, atol=1e-8)
    np.testing.assert_allclose(df.impulse_ratio_fitted, 0.8, atol=1e-8)
    np.testing.assert_allclose(df.ground_drag_fitted, 0.6, atol=1e-8)
    assert (df.max_abs_error < 1e-8).all() and (df.residual_ssq < 1e-10).all()


def test_round_trip_with_braking_during_contact_given():
    """Regression (bug fixed in fit.round_trip): ``contact_decel`` among the fixed inputs was
    passed to the fit but not to the forward run, so the trip fitted a different model and
    reported e wrong by 0.06 at 8 m/s."""
    df = round_trip(
        [8.0, 12.0], restitution=0.5, impulse_ratio=0.8, ground_drag=0.6, **TRIP, contact_decel=0.0
    )
    fwd = throw(
        8.0, 1500.0, 75.0, np.radians(60.0), 0.5, 0.8, 0.6, 1.0, 0.8, 0.5, contact_decel=0.0
    )
    assert df.throw_distance[0] == pytest.approx(float(fwd.throw_distance), rel=1e-12)
    np.testing.assert_allclose(df.restitution_fitted, 0.5, atol=1e-8)
    assert (df.max_abs_error < 1e-8).all()


def test_round_trip_one_speed():
    df = round_trip(10.0, restitution=0.3, impulse_ratio=0.5, ground_drag=0.7, **TRIP)
    assert list(df.columns) == ROUND_TRIP_COLUMNS
    assert len(df) == 1 and df.speed_kmh[0] == pytest.approx(36.0)
    assert df.restitution_fitted[0] == pytest.approx(0.3, abs=1e-8)


TOOR_FIXED = dict(
    vehicle_mass=2350.0,
    pedestrian_mass=23.0,
    impulse_ratio=0.0,
    ground_drag=0.6,
    launch_height=0.666,
    vehicle_decel=0.7,
)


def test_restitution_series_matches_eq8_and_the_printed_values():
    """OneBox-Toor, 0° grille: e = 0.220 at 20 km/h and 0.069 at 50 km/h (the paper's text);
    at every speed the model's throw equals Eq 8's distance."""
    speeds = np.array([20.0, 35.0, 50.0]) / 3.6
    toor = toor_araszewski_distance(speeds)
    df = restitution_series(speeds, toor, impact_angle=0.0, **TOOR_FIXED)
    assert round_printed(df.restitution[0], 3) == "0.220"
    assert round_printed(df.restitution[2], 3) == "0.069"
    np.testing.assert_allclose(df.speed_kmh, [20.0, 35.0, 50.0], rtol=1e-14)
    np.testing.assert_allclose(df.target_distance, toor, rtol=1e-15)
    np.testing.assert_allclose(df.throw_distance, toor, rtol=1e-10)
    assert df.physical.tolist() == [True, True, True]
    assert (df.contact_distance == 0.0).all()
    for v, row in zip(speeds, df.itertuples(), strict=True):
        r = throw(v, 2350.0, 23.0, 0.0, row.restitution, 0.0, 0.6, 0.666, 0.7)
        assert float(r.throw_distance) == pytest.approx(row.throw_distance, rel=1e-10)
        assert row.ke_loss_percent == pytest.approx(float(r.ke_loss_percent), rel=1e-9)
        assert row.launch_angle_deg == pytest.approx(float(r.launch_angle_deg), abs=1e-9)


def test_restitution_series_contact_time_and_unreachable_rows():
    """With contact_time the contact distance is v t_0 at each speed; a target no e in
    [lower, 1] reaches gives NaN in every model column; lower < 0 extrapolates, flagged."""
    speeds = np.array([20.0, 50.0]) / 3.6
    toor = toor_araszewski_distance(speeds)
    df = restitution_series(
        speeds, toor, impact_angle=np.radians(10.0), contact_time=0.05, **TOOR_FIXED
    )
    np.testing.assert_allclose(df.contact_distance, speeds * 0.05, rtol=1e-15)
    sol = solve_restitution(
        toor[0],
        vehicle_speed=speeds[0],
        impact_angle=np.radians(10.0),
        contact_distance=speeds[0] * 0.05,
        **TOOR_FIXED,
    )
    assert df.restitution[0] == sol.restitution
    # 10°, 50 km/h: Eq 8's throw is shorter than the model's at e = 0 (the paper's finding)
    plain = restitution_series(speeds, toor, impact_angle=np.radians(10.0), **TOOR_FIXED)
    assert np.isnan(plain.restitution[1]) and not plain.physical[1]
    for col in ("ke_loss_percent", "throw_distance", "launch_angle_deg"):
        assert np.isnan(plain[col][1]) and np.isfinite(plain[col][0])
    ext = restitution_series(speeds, toor, impact_angle=np.radians(10.0), lower=-0.5, **TOOR_FIXED)
    assert ext.restitution[1] < 0 and not ext.physical[1]
    assert ext.throw_distance[1] == pytest.approx(toor[1], rel=1e-10)


def test_restitution_series_passes_the_other_inputs_on():
    """A scalar target at every speed; uniform travel, gravity and braking during contact as
    in solve_restitution."""
    speeds = np.array([8.0, 9.0])
    kw = dict(EXTRA, impact_angle=GAMMA, **ONEBOX)
    df = restitution_series(speeds, 10.0, **kw)
    np.testing.assert_array_equal(df.target_distance, [10.0, 10.0])
    for v, row in zip(speeds, df.itertuples(), strict=True):
        sol = solve_restitution(10.0, vehicle_speed=v, **kw)
        assert sol.reachable and row.restitution == sol.restitution and row.physical
        assert row.contact_distance == 0.4
        assert row.throw_distance == pytest.approx(10.0, rel=1e-12)
        assert row.ke_loss_percent == float(sol.result.ke_loss_percent)


# ---------------------------------------------------------------------------------------------
# fit_throw's multi-start

# Regression case for the multi-start, found once by a seeded random search (numpy
# default_rng(5), 200 draws: v_c ~ U(8, 30) m/s, γ ~ U(10°, 80°), m_c 1500 kg, m_p 75 kg,
# h 1 m, a_2 0.8 g, x_L 0.5 m; θ = γ − U(0°, 30°); V = U(1, 1.8) × the model's launch speed at
# e = 1; s = U(0.3, 1.5) × its no-slide throw), keeping the targets where least squares from the
# clipped closed-form start alone ends at a larger cost than the multi-start; values rounded.
# The targets are outside the model (the closed form needs e = 2.56, and a throw shorter than
# the no-slide throw): from the clipped closed form (e = 1, μ = 0.05) the fit slides down to a
# local minimum near e = 0.60, μ = 0.20 (residual sum of squares 1320.9), while the best fit is
# e = 1, μ = 0.60 (1297.4).
MULTI = dict(
    vehicle_speed=25.84,
    vehicle_mass=1500.0,
    pedestrian_mass=75.0,
    impact_angle=np.radians(43.07),
    launch_height=1.0,
    vehicle_decel=0.8,
    contact_distance=0.5,
)
MULTI_TARGETS = (63.89, 40.12, 72.97)


def _grid_cost(e, mu):
    """Brute force, independent of the fit: the model on an (e, μ) grid. The throw's residual
    is taken at its best over f_p: zero if the target is at or beyond the no-slide throw (a
    slide can make up the rest), else the no-slide throw minus the target."""
    v, th, s = MULTI_TARGETS
    r = throw(
        MULTI["vehicle_speed"], 1500.0, 75.0, MULTI["impact_angle"], e, mu, 1e6, 1.0, 0.8, 0.5
    )
    assert np.all(r.slide_distance == 0)
    short = np.maximum(r.throw_distance - s, 0.0)
    return (r.launch_speed - v) ** 2 + (r.launch_angle_deg - th) ** 2 + short**2


def test_fit_throw_multi_start_reaches_the_better_optimum():
    fit = fit_throw(*MULTI_TARGETS, **MULTI)
    assert not fit.closed_form.inside and fit.closed_form.restitution > 1
    e = np.linspace(0.0, 1.0, 201)[:, None]
    mu_max = np.tan(MULTI["impact_angle"])  # the energy limit at e = 1, its least over e
    mu = np.linspace(0.0, 0.9 * mu_max, 301)[None, :]  # inside the energy limit at every e
    cost = _grid_cost(e, mu)
    i, j = np.unravel_index(np.argmin(cost), cost.shape)
    # the fit is at least as good as the grid's best point, and is at the same place
    assert fit.residual_ssq <= cost[i, j] * (1 + 1e-9)
    assert fit.restitution == pytest.approx(float(e[i, 0]), abs=0.005)
    assert fit.impulse_ratio == pytest.approx(float(mu[0, j]), abs=0.005)
    assert fit.active_bounds == ("restitution=1 (upper)",)
    # the local minimum the single start ends in is worse: the grid confirms it is not the best
    assert float(_grid_cost(0.596, 0.2037)) > cost[i, j] + 10.0


def test_an_unbounded_start_is_clipped_to_a_finite_point_and_tried_with_the_others():
    """A start of (e, μ, f_p) = (0.5, inf, inf) is clipped (μ, f_p to 1e6): one more start,
    the same fit as without it."""
    from tests.cases import SUV, forward, targets

    goal = targets(forward(0.3, 0.5, 0.6))
    alone = fit_throw(*goal, **SUV)
    more = fit_throw(*goal, **SUV, start=(0.5, np.inf, np.inf))
    assert more.starts == alone.starts + 1
    assert (more.restitution, more.impulse_ratio, more.ground_drag) == pytest.approx(
        (alone.restitution, alone.impulse_ratio, alone.ground_drag), abs=1e-9
    )


def test_a_start_where_the_gradient_vanishes_stops_there_without_numpy_warnings():
    """The search from a start of (0.5, inf, inf) (clipped to μ = f_p = 1e6) reaches a point
    where the residual's gradient is zero: it stops there (gtol) instead of stepping on with
    NaN arithmetic, so the fit prints no RuntimeWarning ("invalid value encountered in
    divide") and still gives the exact e and μ of the targets."""
    import warnings

    from tests.cases import SUV, forward, targets

    goal = targets(forward(0.3, 0.5, 0.6))
    with warnings.catch_warnings():
        warnings.simplefilter("error")
        fit = fit_throw(*goal, **SUV, start=(0.5, np.inf, np.inf))
    assert (fit.restitution, fit.impulse_ratio) == pytest.approx((0.3, 0.5), abs=1e-9)
    assert fit.exact and fit.starts == 10


def test_a_closed_form_within_a_quarter_of_the_exact_residual_is_the_fit(monkeypatch):
    """fit_throw returns the closed form itself (one start) when its residual sum of squares
    is below EXACT_SSQ / 4; just above that it searches from every start. The closed form is
    moved off the exact answer by a small δ in e to put its residual on either side."""
    import dataclasses

    from pedthrow.analysis import fit
    from tests.cases import SUV, forward, targets

    goal = targets(forward(0.3, 0.5, 0.3))
    exact = fit._closed_form

    def moved(d):
        return lambda t, fx: dataclasses.replace(
            exact(t, fx), restitution=exact(t, fx).restitution + d
        )

    monkeypatch.setattr(fit, "_closed_form", moved(1e-6))
    probe = fit_throw(*goal, **SUV)
    per_d2 = float(np.sum(np.square(probe.residuals))) / 1e-12  # ssq = k δ² near the answer
    for share, starts in ((0.9, 1), (1.1, 9)):
        d = np.sqrt(share * fit.EXACT_SSQ / 4 / per_d2)
        monkeypatch.setattr(fit, "_closed_form", moved(d))
        got = fit_throw(*goal, **SUV)
        assert got.starts == starts
        assert got.restitution == pytest.approx(0.3 + d if starts == 1 else 0.3, abs=1e-12)


@pytest.mark.parametrize("contact_distance", [0.0, 0.3])
def test_round_trip_without_a_slide_reports_f_p_undetermined_and_not_as_an_error(contact_distance):
    """SUV, 50th male, 30 km/h, e 0.3, μ 0.6, f_p 0.42: V_px / v_y = 0.410 < 0.42, so the
    pedestrian does not slide and every f_p from 0.410 up gives the same throw. The fit
    reports 0.410 (the smallest) as not determined; the round trip passes (notebook 03 rerun
    with the SUV at 30 and 40 km/h stopped on it, the slide speed at 0.410 being +round-off).
    With braking over a contact distance of 0.3 m, the braking impulse lowers V_px and the
    smallest f_p to 0.402: the slide test must launch with that impulse too."""
    fixed = dict(
        vehicle_mass=1700.0,
        pedestrian_mass=75.7,
        impact_angle=np.radians(76.6),
        launch_height=0.959,
        vehicle_decel=0.7,
        contact_distance=contact_distance,
    )
    df = round_trip(
        np.array([30.0, 40.0]) / 3.6, restitution=0.3, impulse_ratio=0.6, ground_drag=0.42, **fixed
    )
    assert list(df.ground_drag_determined) == [False, True]
    # the smallest f_p that gives the throw: V_px / v_y of the forward run's launch
    angle = np.radians(df.launch_angle_deg[0])
    v_px, v_py = df.launch_speed[0] * np.cos(angle), df.launch_speed[0] * np.sin(angle)
    lowest = v_px / np.sqrt(v_py**2 + 2.0 * 9.81 * 0.959)
    assert 0.40 < lowest < 0.42 - 1e-3
    assert df.ground_drag_fitted[0] == pytest.approx(lowest, abs=1e-9)
    assert df.ground_drag_fitted[1] == pytest.approx(0.42, abs=1e-8)
    assert (df.max_abs_error < 1e-8).all()
    # the fit itself says so: no slide at the reported f_p
    fit = fit_throw(
        df.launch_speed[0], df.launch_angle_deg[0], df.throw_distance[0],
        vehicle_speed=30.0 / 3.6, **fixed,
    )  # fmt: skip
    assert fit.ground_drag_determined is False and fit.exact


@pytest.mark.parametrize(
    ("field", "moved_by", "error"),
    [
        ("restitution", 0.1, 0.1),
        ("impulse_ratio", -0.05, 0.05),
        ("ground_drag", -0.2, 0.2),  # f_p determined: below the true one is an error too
    ],
)
def test_round_trip_counts_the_error_of_each_fitted_parameter(monkeypatch, field, moved_by, error):
    """A fit that misses one parameter (moved by hand) makes the round trip's error that miss,
    whichever parameter it is, and the self-check then fails."""
    import dataclasses

    from pedthrow.analysis import fit
    from pedthrow.paper.checks import round_trip_check

    exact = fit.fit_throw

    def missed(*args, **kw):
        got = exact(*args, **kw)
        return dataclasses.replace(got, **{field: getattr(got, field) + moved_by})

    monkeypatch.setattr(fit, "fit_throw", missed)
    df = round_trip([12.0], restitution=0.5, impulse_ratio=0.3, ground_drag=0.6, **TRIP)
    assert bool(df.ground_drag_determined[0]) is True
    assert df.max_abs_error[0] == pytest.approx(error, abs=1e-8)
    assert round_trip_check(df).outcome == "differs"


def test_round_trip_speeds_in_float32_are_computed_in_float64():
    """Speeds given as float32 (a column read as such) run and are reported in float64:
    8 m/s is 28.8 km/h, not float32's 28.7999992."""
    df = round_trip(
        np.float32([8.0, 12.5]), restitution=0.5, impulse_ratio=0.8, ground_drag=0.6, **TRIP
    )
    assert list(df.speed_kmh) == [8.0 * 3.6, 12.5 * 3.6]
    assert (df.max_abs_error < 1e-8).all()
