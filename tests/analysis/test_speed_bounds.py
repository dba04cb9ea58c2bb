"""pedthrow.analysis.reconstruct: the branches of speed_bounds and sensitivity that
test_reconstruct.py
does not reach (launch angle, scene constraints, road grade, truncated normals, fraction of
μ_c, the reported inputs), and the summaries' keys and texts.

Expected values are computed here from :func:`pedthrow.model.throw.throw` with ``brentq`` (speed
for a throw distance) and, for a constrained bound, by solving for the input at which the
constraint becomes active; never from the code under test.
"""

import dataclasses

import numpy as np
import pytest
from scipy.optimize import brentq
from scipy.stats import spearmanr

from pedthrow.analysis import reconstruct as reconstruct_module
from pedthrow.analysis.reconstruct import (
    REASON_BRACKET,
    Distribution,
    fixed,
    normal,
    reconstruct,
    sensitivity,
    speed_bounds,
    triangular,
    uniform,
)
from pedthrow.model.throw import throw

KMH = 3.6
# Appendix B point values: OneBox, child, grille 0 deg, e 0.069, μ 0, f_p 0.60, a_2 0.70.
APPENDIX_B = dict(
    vehicle_mass=2350.0,
    pedestrian_mass=23.0,
    impact_angle=0.0,
    restitution=0.069,
    impulse_ratio=0.0,
    ground_drag=0.6,
    launch_height=0.666,
    vehicle_decel=0.7,
)
# Appendix A, SUV (Table 1): 40 km/h throws the adult 12.4 m.
SUV = dict(
    vehicle_mass=1700.0,
    pedestrian_mass=75.7,
    impact_angle=np.radians(76.6),
    restitution=1.0,
    impulse_ratio=1.673,
    ground_drag=0.491,
    launch_height=0.959,
    vehicle_decel=0.8,
    contact_distance=1.11,
)
BOUND_TOL_KMH = 1e-5  # two independent 1e-12 m/s root solves, plus SLSQP's 1e-12 ftol
ROOT_TOL_KMH = (1e-5 + 1e-9 * 70.0) * KMH  # reconstruct's root finder (XATOL, XRTOL)


def _throw(v, case, **kw):
    """throw() at speed ``v`` (m/s) with the inputs of ``case`` (SI, as reconstruct names them)."""
    return throw(
        v,
        case["vehicle_mass"],
        case["pedestrian_mass"],
        case["impact_angle"],
        case["restitution"],
        case["impulse_ratio"],
        case["ground_drag"],
        case["launch_height"],
        case["vehicle_decel"],
        contact_distance=case.get("contact_distance", 0.0),
        uniform_distance=case.get("uniform_distance", 0.0),
        contact_decel=case.get("contact_decel"),
        road_grade=case.get("road_grade", 0.0),
        **kw,
    )


def _speed(case, s_p, lo=5.0, hi=60.0, **kw):
    """The speed (m/s) at which throw() gives ``s_p``, by brentq to 1e-13 m/s."""
    return brentq(
        lambda v: float(_throw(v, case, **kw).throw_distance) - s_p, lo, hi, xtol=1e-13, rtol=1e-15
    )


def _case(r, at):
    """The full input set of a bound: the run's fixed inputs and the bound's inputs."""
    return {**r.fixed_inputs, **at}


def _assert_contains_samples(r, b):
    v = r.speed_kmh[r.valid]
    assert v.size > 0
    assert b.speed_kmh_min - ROOT_TOL_KMH <= v.min() and v.max() <= b.speed_kmh_max + ROOT_TOL_KMH


# --- speed_bounds: the box corners of a monotone case, truncated normals, a road grade --------


@pytest.mark.parametrize("grade_deg", [0.0, 5.0, -5.0])
def test_bounds_are_the_box_corners_of_a_monotone_case(grade_deg):
    """Appendix B with e normal (truncated at mean ± 3 sd) and f_p uniform: the speed falls
    with e and rises with f_p (μ = 0 = μ_c at γ = 0), so the least speed is at (e_max, f_min)
    and the greatest at (e_min, f_max). Each corner's speed is solved here with throw()."""
    phi = np.radians(grade_deg)
    kw = dict(APPENDIX_B, restitution=normal(0.15, 0.04), ground_drag=uniform(0.45, 0.75))
    r = reconstruct(18.76, **kw, road_grade=phi, samples=300, seed=1)
    b = speed_bounds(r, starts=1)  # one start each way: the corners need no more
    assert b.box["restitution"] == pytest.approx((0.15 - 3 * 0.04, 0.15 + 3 * 0.04), abs=1e-15)
    assert b.box["ground_drag"] == (0.45, 0.75)
    assert set(b.at_min) == set(b.at_max) == {"restitution", "ground_drag"}
    assert b.at_min["restitution"] == pytest.approx(0.27, abs=1e-9)
    assert b.at_min["ground_drag"] == pytest.approx(0.45, abs=1e-9)
    assert b.at_max["restitution"] == pytest.approx(0.03, abs=1e-9)
    assert b.at_max["ground_drag"] == pytest.approx(0.75, abs=1e-9)
    point = dict(APPENDIX_B, road_grade=phi)
    v_min = _speed(dict(point, restitution=0.27, ground_drag=0.45), 18.76)
    v_max = _speed(dict(point, restitution=0.03, ground_drag=0.75), 18.76)
    assert b.speed_kmh_min == pytest.approx(v_min * KMH, abs=BOUND_TOL_KMH)
    assert b.speed_kmh_max == pytest.approx(v_max * KMH, abs=BOUND_TOL_KMH)
    _assert_contains_samples(r, b)
    assert b.converged == (True, True)
    assert b.message == ("Optimization terminated successfully",) * 2


def test_an_uphill_grade_raises_both_bounds():
    """Gravity's along-road part shortens flight and slide uphill: the same throw needs more
    speed uphill and less downhill, at both ends of the box."""
    kw = dict(APPENDIX_B, restitution=uniform(0.0, 0.3), ground_drag=uniform(0.45, 0.75))
    b = {
        d: speed_bounds(
            reconstruct(18.76, **kw, road_grade=np.radians(d), samples=200, seed=2), starts=1
        )
        for d in (-4.0, 0.0, 4.0)
    }
    for end in ("speed_kmh_min", "speed_kmh_max"):
        lo, mid, hi = (getattr(b[d], end) for d in (-4.0, 0.0, 4.0))
        assert lo < mid - 0.5 and mid < hi - 0.5, end


@pytest.mark.parametrize("headroom_m", [None, 0.5])
def test_a_fixed_box_gives_the_forward_solution_twice(headroom_m):
    """No uncertain input, one sample: min = max = the speed throw() inverts to, with empty
    at_min, at_max and box. With ``headroom_m`` the throw distance is that far below what the
    top of the searched range (70 m/s) reaches, so the speed is near 70 m/s."""
    s_p = 18.76
    if headroom_m is not None:
        s_p = float(_throw(70.0, APPENDIX_B).throw_distance) - headroom_m
    r = reconstruct(s_p, **APPENDIX_B, samples=1)
    assert r.valid.all()
    b = speed_bounds(r)
    v = _speed(APPENDIX_B, s_p, lo=1.0, hi=70.0)
    assert b.speed_kmh_min == pytest.approx(v * KMH, abs=BOUND_TOL_KMH)
    assert b.speed_kmh_max == pytest.approx(v * KMH, abs=BOUND_TOL_KMH)
    assert abs(b.speed_kmh_min - r.speed_kmh[0]) <= ROOT_TOL_KMH
    assert b.at_min == b.at_max == b.box == {}
    # nothing to optimise: converged, and said why (the maximum ran to SLSQP's iteration limit)
    assert b.converged == (True, True) and b.at_limit == (False, False)
    assert b.message == ("every input is fixed: the box is one point",) * 2


def test_bounds_without_an_accepted_sample_raise():
    r = reconstruct(0.01, **APPENDIX_B, samples=3)  # shorter than 1.8 km/h throws
    assert r.reasons == {REASON_BRACKET: 3}
    with pytest.raises(ValueError, match="^speed_bounds needs at least one accepted sample$"):
        speed_bounds(r)


def test_bounds_with_an_unmeetable_constraint_raise():
    """The run's options are what the bounds obey: a vehicle travel no input of the box can
    give (1 km) leaves no feasible point."""
    r = reconstruct(18.76, **dict(APPENDIX_B, restitution=uniform(0.0, 0.3)), samples=50)
    bad = dataclasses.replace(
        r, options={**r.options, "vehicle_travel": 1000.0, "vehicle_travel_tolerance": 0.1}
    )
    with pytest.raises(
        RuntimeError, match="^speed_bounds: the optimiser found no point meeting the constraints$"
    ):
        speed_bounds(bad)


# --- speed_bounds: a measured launch angle ---------------------------------------------------


def _check_launch_angle_bound(r, v_kmh, at):
    """μ = tan(γ - θ) at the bound; throw() there gives the throw distance, launches at θ,
    and does not reverse sliding."""
    case = _case(r, {k: x for k, x in at.items() if k != "impulse_ratio"})
    mu = np.tan(case["impact_angle"] - case["launch_angle"])
    assert case["launch_angle"] <= case["impact_angle"] + 1e-9
    assert at["impulse_ratio"] == pytest.approx(mu, rel=1e-12, abs=1e-12)
    res = _throw(v_kmh / KMH, dict(case, impulse_ratio=mu))
    assert float(res.throw_distance) == pytest.approx(r.fixed_inputs["throw_distance"], abs=1e-9)
    assert float(res.impact.launch_angle) == pytest.approx(case["launch_angle"], abs=1e-12)
    assert mu <= float(res.critical_impulse_ratio) * (1 + 1e-9)


def test_bounds_with_a_launch_angle_derive_the_impulse_ratio():
    """SUV, θ measured 20° to 30° (γ - θ < 1 rad throughout), e 0.3 to 1: the bounds are
    corners of the box, their μ is tan(γ - θ) and is reported with the inputs."""
    kw = dict(SUV, restitution=uniform(0.3, 1.0))
    theta = (np.radians(20.0), np.radians(30.0))
    r = reconstruct(12.4, **kw, launch_angle=uniform(*theta), samples=300, seed=0)
    assert r.samples_without_solution == 0
    b = speed_bounds(r, starts=1)
    assert set(b.at_min) == set(b.at_max) == {"restitution", "launch_angle", "impulse_ratio"}
    for v, at in ((b.speed_kmh_min, b.at_min), (b.speed_kmh_max, b.at_max)):
        _check_launch_angle_bound(r, v, at)
    corners = [
        _speed(dict(SUV, restitution=e, impulse_ratio=np.tan(SUV["impact_angle"] - t)), 12.4)
        for e in (0.3, 1.0)
        for t in theta
    ]
    assert b.speed_kmh_min == pytest.approx(min(corners) * KMH, abs=BOUND_TOL_KMH)
    assert b.speed_kmh_max == pytest.approx(max(corners) * KMH, abs=BOUND_TOL_KMH)
    _assert_contains_samples(r, b)


def test_bounds_keep_the_launch_angle_below_the_surface_angle():
    """γ = 10°, θ measured 5° to 15°: θ > γ has no μ >= 0 (those samples are rejected). The
    least speed is at θ = γ (μ = 0); the reported input must not lie above γ."""
    gamma = np.radians(10.0)
    kw = dict(APPENDIX_B, impact_angle=gamma)
    r = reconstruct(
        18.76, **kw, launch_angle=uniform(np.radians(5.0), np.radians(15.0)), samples=300
    )
    assert 0 < r.samples_without_solution < 300
    b = speed_bounds(r, starts=1)
    for v, at in ((b.speed_kmh_min, b.at_min), (b.speed_kmh_max, b.at_max)):
        _check_launch_angle_bound(r, v, at)
    assert b.at_min["launch_angle"] == pytest.approx(gamma, abs=1e-9)
    assert b.at_max["launch_angle"] == pytest.approx(np.radians(5.0), abs=1e-9)
    v_min = _speed(dict(kw, impulse_ratio=0.0), 18.76)
    assert b.speed_kmh_min == pytest.approx(v_min * KMH, abs=BOUND_TOL_KMH)
    _assert_contains_samples(r, b)


def test_bounds_with_a_fraction_of_the_critical_ratio_report_mu():
    """μ = k μ_c(v): the reported μ of each bound is k times throw()'s μ_c at that speed."""
    kw = dict(APPENDIX_B, impact_angle=uniform(0.0, np.radians(10.0)))
    r = reconstruct(18.76, **kw, impulse_ratio_fraction=uniform(0.0, 1.0), samples=300, seed=1)
    b = speed_bounds(r, starts=1)
    assert set(b.at_min) == {"impact_angle", "impulse_ratio_fraction", "impulse_ratio"}
    for v, at in ((b.speed_kmh_min, b.at_min), (b.speed_kmh_max, b.at_max)):
        case = _case(r, at)
        res = _throw(v / KMH, case)
        assert float(res.throw_distance) == pytest.approx(18.76, abs=1e-9)
        k = at["impulse_ratio_fraction"]
        assert at["impulse_ratio"] == pytest.approx(k * float(res.critical_impulse_ratio))
    _assert_contains_samples(r, b)


# --- speed_bounds: the critical impulse ratio with braking during contact --------------------


def test_bounds_stop_at_the_critical_ratio_with_braking():
    """SUV (x_L = 1.11 m, f_c = a_2 = 0.8, e = 1), μ 1.6 to 2.4: the speed for 12.4 m falls
    as μ rises, so the least admissible speed is where μ reaches μ_c(v), which depends on v
    through the braking impulse. Solved here: μ* with μ* = μ_c(v(μ*)) from throw(); with
    allow_sliding_reversal the least speed is at μ = 2.4 instead."""
    kw = dict(SUV, impulse_ratio=uniform(1.6, 2.4))
    strict = reconstruct(12.4, **kw, samples=200, seed=0)
    loose = reconstruct(12.4, **kw, samples=200, seed=0, allow_sliding_reversal=True)
    assert 0 < strict.samples_without_solution < 200 and loose.samples_without_solution == 0
    b = speed_bounds(strict, starts=1)
    bl = speed_bounds(loose, starts=1)

    def v_of(mu):
        return _speed(dict(SUV, impulse_ratio=mu), 12.4)

    def excess(mu):
        return mu - float(_throw(v_of(mu), dict(SUV, impulse_ratio=mu)).critical_impulse_ratio)

    assert v_of(2.4) < v_of(2.0) < v_of(1.6)
    mu_star = brentq(excess, 1.6, 2.4, xtol=1e-13)
    assert b.at_min["impulse_ratio"] == pytest.approx(mu_star, abs=1e-8)
    assert b.speed_kmh_min == pytest.approx(v_of(mu_star) * KMH, abs=BOUND_TOL_KMH)
    assert bl.speed_kmh_min == pytest.approx(v_of(2.4) * KMH, abs=BOUND_TOL_KMH)
    assert b.speed_kmh_max == pytest.approx(v_of(1.6) * KMH, abs=BOUND_TOL_KMH)
    assert bl.speed_kmh_max == pytest.approx(b.speed_kmh_max, abs=BOUND_TOL_KMH)
    assert b.speed_kmh_min > bl.speed_kmh_min + 1.0
    _assert_contains_samples(strict, b)
    _assert_contains_samples(loose, bl)


# --- speed_bounds: vehicle travel and rest gap -----------------------------------------------

# SUV with s_1 = 0.3 m on a 4° uphill, e 0.2 to 1: the speed and the vehicle's travel both
# fall with e, so a tolerance window on s_veh (or d) is a window on e.
SCENE = dict(SUV, uniform_distance=0.3, road_grade=np.radians(4.0))
SCENE_E = (0.2, 1.0)


def _scene_bounds(key, value, tol, convention="momentum"):
    """The speeds at the two ends of the window ``|model - value| <= tol``, solved with
    throw() and brentq (speed for the throw distance inside, e for the model value outside)."""

    def at(e):
        case = dict(SCENE, restitution=e)
        v = _speed(case, 12.4)
        return v, getattr(_throw(v, case, vehicle_convention=convention), key)

    grid = np.linspace(*SCENE_E, 9)
    models = np.array([float(at(e)[1]) for e in grid])
    assert np.all(np.diff(models) < 0)  # monotone in e: the window is one interval of e
    ends = []
    for target in (value + tol, value - tol):
        if models[0] < target:
            e = SCENE_E[0]
        elif models[-1] > target:
            e = SCENE_E[1]
        else:
            e = brentq(lambda e, t=target: float(at(e)[1]) - t, *SCENE_E, xtol=1e-14)
        ends.append(at(e)[0] * KMH)
    return min(ends), max(ends)


@pytest.mark.parametrize(
    ("key", "value", "convention"),
    [
        ("vehicle_travel", 12.4, "momentum"),
        ("vehicle_travel", 12.4, "sheet"),
        ("rest_gap", 0.0, "momentum"),
    ],
)
def test_scene_constraint_bounds_are_the_window_ends(key, value, convention):
    """The bounds under a measured vehicle travel (or rest gap) are the speeds at the ends of
    the tolerance window, in the run's vehicle convention; the inputs at each bound, run
    through throw(), meet the window; and the bounds lie inside those without the scene."""
    tol = 0.3
    kw = dict(SCENE, restitution=uniform(*SCENE_E))
    r = reconstruct(
        12.4,
        **kw,
        **{key: value, f"{key}_tolerance": tol},
        vehicle_convention=convention,
        samples=400,
        seed=3,
    )
    assert r.valid.sum() > 10
    b = speed_bounds(r, starts=1)
    lo, hi = _scene_bounds(key, value, tol, convention)
    assert b.speed_kmh_min == pytest.approx(lo, abs=BOUND_TOL_KMH)
    assert b.speed_kmh_max == pytest.approx(hi, abs=BOUND_TOL_KMH)
    for v, at in ((b.speed_kmh_min, b.at_min), (b.speed_kmh_max, b.at_max)):
        res = _throw(v / KMH, _case(r, at), vehicle_convention=convention)
        assert float(res.throw_distance) == pytest.approx(12.4, abs=1e-9)
        assert abs(float(getattr(res, key)) - value) <= tol + 1e-9
    _assert_contains_samples(r, b)
    free = speed_bounds(reconstruct(12.4, **kw, samples=400, seed=3), starts=1)
    assert free.speed_kmh_min < b.speed_kmh_min - 1.0 and b.speed_kmh_max < free.speed_kmh_max - 1.0


@pytest.mark.parametrize("tight", ["vehicle_travel", "rest_gap"])
def test_the_tighter_of_two_scene_constraints_sets_the_bounds(tight):
    """A vehicle travel and a rest gap together: with s_p fixed both are windows on s_veh;
    the one with the smaller tolerance (0.2 m, against 3 m) alone decides the bounds."""
    value = {"vehicle_travel": 12.4, "rest_gap": 0.0}
    tol = {k: (0.2 if k == tight else 3.0) for k in value}
    kw = dict(SCENE, restitution=uniform(*SCENE_E))
    r = reconstruct(
        12.4,
        **kw,
        **value,
        **{f"{k}_tolerance": t for k, t in tol.items()},
        samples=400,
        seed=3,
    )
    b = speed_bounds(r, starts=1)
    lo, hi = _scene_bounds(tight, value[tight], tol[tight])
    assert b.speed_kmh_min == pytest.approx(lo, abs=BOUND_TOL_KMH)
    assert b.speed_kmh_max == pytest.approx(hi, abs=BOUND_TOL_KMH)
    _assert_contains_samples(r, b)


def test_vehicle_travel_filter_in_the_sheet_convention():
    """With braking during contact the sheet convention's vehicle travel exceeds the
    momentum one (here by about 2 cm): the filter must use the convention asked for."""
    point = dict(SCENE)
    v = reconstruct(12.4, **point, samples=1).speed_kmh[0] / KMH
    travel = {
        c: float(_throw(v, point, vehicle_convention=c).vehicle_travel)
        for c in ("momentum", "sheet")
    }
    assert travel["sheet"] - travel["momentum"] > 0.02
    for measured, kept in ((travel["sheet"], True), (travel["momentum"], False)):
        r = reconstruct(
            12.4,
            **point,
            vehicle_convention="sheet",
            vehicle_travel=measured,
            vehicle_travel_tolerance=0.005,
            samples=1,
        )
        assert bool(r.valid[0]) is kept


# --- sensitivity: the tornado against one-at-a-time reconstructions --------------------------

COLUMNS = [
    "input",
    "low_value",
    "high_value",
    "speed_kmh_at_low",
    "speed_kmh_at_high",
    "swing_kmh",
    "spearman",
]
# Appendix B with a front 0° to 10° and μ 0 to 0.15: μ <= μ_c = tan γ / (1 + e) cuts a
# corner off the box, so a bar end (least γ, greatest μ, others at their medians) can fall
# outside the admissible region.
CORNERED = dict(
    APPENDIX_B,
    impact_angle=uniform(0.0, np.radians(10.0)),
    impulse_ratio=uniform(0.0, 0.15),
    restitution=uniform(0.0, 0.3),
)


def _tornado_by_hand(r, low=5.0, high=95.0):
    """Each bar end as its own one-sample reconstruct(): that input at its ``low``/``high``
    percentile over the accepted samples, the others at their accepted medians, the run's
    own launch-angle / fraction / sliding-reversal switches."""
    ok = r.valid if r.valid.any() else np.ones_like(r.valid)
    med = {k: float(np.median(v[ok])) for k, v in r.draws.items()}
    derived = "launch_angle" in {**r.fixed_inputs, **r.draws} or r.options["impulse_ratio_fraction"]
    out = {}
    for name in r.draws:
        if derived and name == "impulse_ratio":
            continue  # set by the launch angle or the fraction, not an input of its own
        lo, hi = np.percentile(r.draws[name][ok], [low, high])
        speeds = []
        for x in (lo, hi):
            point = {**r.fixed_inputs, **med, name: float(x)}
            s_p = point.pop("throw_distance")
            one = reconstruct(
                s_p, **point, allow_sliding_reversal=r.options["allow_sliding_reversal"], samples=1
            )
            speeds.append(float(one.speed_kmh[0]))
        rho = spearmanr(r.draws[name][r.valid], r.speed_kmh[r.valid]).statistic
        out[name] = (lo, hi, *speeds, rho)
    return out


def _check_tornado(s, r, low=5.0, high=95.0):
    assert list(s.columns) == COLUMNS
    assert list(s.index) == list(range(len(s)))
    expected = _tornado_by_hand(r, low, high)
    assert sorted(s.input) == sorted(expected)
    for row in s.itertuples():
        lo, hi, v_lo, v_hi, rho = expected[row.input]
        assert row.low_value == lo and row.high_value == hi, row.input
        for got, want in ((row.speed_kmh_at_low, v_lo), (row.speed_kmh_at_high, v_hi)):
            assert np.isnan(got) == np.isnan(want), row.input
            if not np.isnan(want):
                assert got == pytest.approx(want, abs=ROOT_TOL_KMH), row.input
        assert row.swing_kmh == pytest.approx(abs(v_hi - v_lo), abs=2 * ROOT_TOL_KMH, nan_ok=True)
        assert row.spearman == pytest.approx(rho, rel=1e-12, nan_ok=True), row.input
    # Ranked by swing, largest first; a bar with an inadmissible end (NaN swing) last.
    swing = s.swing_kmh.to_numpy()
    finite = swing[np.isfinite(swing)]
    assert np.all(np.diff(finite) <= 0)
    assert np.all(np.isfinite(swing[: finite.size]))


@pytest.mark.parametrize("allow", [False, True])
def test_tornado_bars_are_one_at_a_time_reconstructions(allow):
    """Under μ <= μ_c the least-γ and greatest-μ bar ends are inadmissible (NaN), and those
    bars rank last; allowing sliding reversal, the same ends are solved."""
    r = reconstruct(18.76, **CORNERED, allow_sliding_reversal=allow, samples=600, seed=0)
    s = sensitivity(r)
    _check_tornado(s, r)
    bars = s.set_index("input")
    assert np.isnan(bars.loc["impact_angle", "speed_kmh_at_low"]) == (not allow)
    assert np.isnan(bars.loc["impulse_ratio", "speed_kmh_at_high"]) == (not allow)
    assert s.input[0] == "restitution"


def test_tornado_at_other_percentiles():
    r = reconstruct(18.76, **CORNERED, allow_sliding_reversal=True, samples=600, seed=0)
    _check_tornado(sensitivity(r, low=20.0, high=80.0), r, 20.0, 80.0)


def test_tornado_with_a_launch_angle_leaves_out_the_derived_mu():
    """θ measured 5° to 12° on a front 5° to 15°: μ = tan(γ - θ) is no input of its own; the
    least-γ bar end lies below the median θ (θ > γ: no μ >= 0), so it is NaN."""
    kw = dict(APPENDIX_B, impact_angle=uniform(np.radians(5.0), np.radians(15.0)))
    r = reconstruct(
        18.76, **kw, launch_angle=uniform(np.radians(5.0), np.radians(12.0)), samples=600
    )
    assert "impulse_ratio" in r.draws  # per sample, from the angle
    s = sensitivity(r)
    assert sorted(s.input) == ["impact_angle", "launch_angle"]
    _check_tornado(s, r)
    assert np.isnan(s.set_index("input").loc["impact_angle", "speed_kmh_at_low"])


def test_tornado_with_a_fraction_of_the_critical_ratio():
    kw = dict(CORNERED, impulse_ratio=0.0)
    r = reconstruct(18.76, **kw, impulse_ratio_fraction=uniform(0.0, 1.0), samples=600)
    s = sensitivity(r)
    assert sorted(s.input) == ["impact_angle", "impulse_ratio_fraction", "restitution"]
    _check_tornado(s, r)


def test_tornado_rank_correlation_needs_three_samples():
    """e alone uncertain: the speed falls with e, a rank correlation of -1 from three
    samples; from two there is none (NaN)."""
    kw = dict(APPENDIX_B, restitution=uniform(0.0, 0.3))
    three = sensitivity(reconstruct(18.76, **kw, samples=3, seed=1))
    assert three.spearman.tolist() == [pytest.approx(-1.0)]
    two = sensitivity(reconstruct(18.76, **kw, samples=2, seed=1))
    assert np.isnan(two.spearman[0]) and two.swing_kmh[0] > 0


def test_tornado_without_an_uncertain_input_is_empty():
    s = sensitivity(reconstruct(18.76, **APPENDIX_B, samples=2))
    assert list(s.columns) == COLUMNS and len(s) == 0


def test_tornado_without_an_accepted_sample_uses_every_draw():
    """No sample has a solution (0.01 m): the percentiles and medians are over all draws,
    each bar end is still a one-at-a-time solve, and no rank correlation exists."""
    kw = dict(APPENDIX_B, restitution=uniform(0.0, 0.3), ground_drag=uniform(0.45, 0.75))
    r = reconstruct(0.01, **kw, samples=50, seed=2)
    assert not r.valid.any()
    s = sensitivity(r)
    assert sorted(s.input) == ["ground_drag", "restitution"]
    for row in s.itertuples():
        assert row.low_value == np.percentile(r.draws[row.input], 5)
        assert row.high_value == np.percentile(r.draws[row.input], 95)
        assert np.isnan(row.speed_kmh_at_low) and np.isnan(row.spearman)


def test_tornado_rank_correlation_from_the_first_200000_samples():
    """Over 200 000 samples the correlation is taken from the first 200 000 (those accepted
    among them): the accepted sample 200 000 and the rejected ones beyond never enter it.
    (e is uncertain too, so the correlation of μ with the speed is not ±1.)"""
    kw = dict(
        APPENDIX_B,
        impact_angle=np.radians(5.0),
        impulse_ratio=uniform(0.0, 0.2),
        restitution=uniform(0.0, 0.3),
    )
    r = reconstruct(18.76, **kw, samples=200_050, seed=1, progress=False)
    assert r.valid[200_000] and not r.valid[200_000:].all()
    ok = r.valid[:200_000]
    rho = spearmanr(r.draws["impulse_ratio"][:200_000][ok], r.speed_kmh[:200_000][ok]).statistic
    assert sensitivity(r).set_index("input").spearman["impulse_ratio"] == pytest.approx(
        rho, rel=1e-12
    )


# --- the summaries: Reconstruction.as_dict, launch_angle_percentiles_deg, describe, Bounds ---


def test_reconstruction_as_dict_keys_and_values():
    kw = dict(APPENDIX_B, restitution=uniform(0.0, 0.3), launch_height=uniform(0.6, 0.7))
    r = reconstruct(18.76, **kw, samples=400, seed=5)
    d = r.as_dict()
    assert set(d) == {
        "speed_kmh_p05",
        "speed_kmh_p50",
        "speed_kmh_p95",
        "speed_kmh_p05_se",
        "speed_kmh_p50_se",
        "speed_kmh_p95_se",
        "interval_meaning",
        "interval_conditioning",
        "samples_accepted",
        "percentile_method",
        "percentile_se_method",
        "percentiles_at_search_limit",
        "search_limit_kmh",
        "samples_above_search_limit",
        "samples",
        "samples_without_solution",
        "reasons_without_solution",
        "sliding_rule_applied",
        "sliding_rule_not_applied",
        "seed",
        "inputs",
        "projection",
        "projection_detail",
        "launch_angle_deg_accepted",
        "formulas",
        "warnings",
        "not_covered",
    }
    method = d["percentile_se_method"]
    assert method.startswith("order statistics: half the spread between the order statistics")
    assert method.endswith("one binomial sd of the rank either side of the percentile")
    # each input described in its own unit (m for h; none for e)
    assert d["inputs"]["restitution"] == "uniform 0 to 0.3"
    assert d["inputs"]["launch_height"] == "uniform 0.6 to 0.7 m"
    assert d["inputs"]["vehicle_mass"] == "2350 kg"
    assert d["projection"] == r.projection.kind == "unknown"  # no leading-edge height given
    assert d["projection_detail"] == r.projection.as_dict()
    theta = np.degrees(r.launch_angle[r.valid])
    expected = {"min": 0, "p05": 5, "p50": 50, "p95": 95, "max": 100}
    assert d["launch_angle_deg_accepted"] == {
        k: pytest.approx(float(np.percentile(theta, q)), abs=1e-12) for k, q in expected.items()
    }
    assert d["warnings"] == r.warnings
    # Without a projection at all (the field's default) the summary says so.
    bare = dataclasses.replace(r, projection=None).as_dict()
    assert bare["projection"] == "unknown" and bare["projection_detail"] is None


def test_summary_without_an_accepted_sample_has_no_launch_angle():
    r = reconstruct(0.01, **dict(APPENDIX_B, restitution=uniform(0.0, 0.3)), samples=4)
    assert r.as_dict()["launch_angle_deg_accepted"] is None
    th = r.launch_angle_percentiles_deg()
    assert list(th) == [0, 5, 50, 95, 100] and all(np.isnan(x) for x in th.values())
    assert list(r.launch_angle_percentiles_deg((25, 75))) == [25, 75]


@pytest.mark.parametrize(
    ("dist", "unit", "text"),
    [
        (fixed(0.5), "", "0.5"),
        (fixed(0.5), "m", "0.5 m"),
        (uniform(0.1, 0.3), "", "uniform 0.1 to 0.3"),
        (uniform(0.1, 0.3), "m", "uniform 0.1 to 0.3 m"),
        (triangular(0.1, 0.2, 0.4), "", "triangular 0.1 to 0.4, mode 0.2"),
        (triangular(0.1, 0.2, 0.4), "g", "triangular 0.1 to 0.4 g, mode 0.2"),
        (normal(0.6, 0.05), "", "normal, mean 0.6, sd 0.05 (truncated at ±3 sd)"),
        (normal(0.6, 0.05), "rad", "normal, mean 0.6, sd 0.05 rad (truncated at ±3 sd)"),
    ],
)
def test_distribution_describe(dist, unit, text):
    assert (dist.describe(unit) if unit else dist.describe()) == text


def test_describe_of_a_kind_without_a_branch_of_its_own():
    assert Distribution("fixed", (2.0,)).describe("kg") == "2 kg"


def test_bounds_as_dict_meaning_reads_whole():
    r = reconstruct(18.76, **dict(APPENDIX_B, restitution=uniform(0.0, 0.3)), samples=50)
    b = speed_bounds(r, starts=1)
    d = b.as_dict()
    assert d["speed_kmh_min"] == float(f"{b.speed_kmh_min:.9g}")
    text = d["bounds_meaning"]
    assert text.startswith("deterministic minimum and maximum impact speed over the box of the ")
    for phrase in (
        "the box of the uncertain inputs (uniform and triangular: their range;",
        "normal: mean ± 3 sd cut to the physical range), subject to the same",
        "admissibility and scene constraints as the samples; found by",
    ):
        assert phrase in text
    assert text.endswith("found by constrained optimisation (scipy SLSQP)")


@pytest.fixture(scope="module")
def ridge_bounds():
    """Notebook 05's box (OneBox, child, e 0–0.3, μ 0–0.1, grille 0–10°): its maximum lies
    where the grille slope equals atan μ, for any such pair, so the optimiser's four starts
    end at four different (γ, μ) of the same speed."""
    inputs = dict(
        APPENDIX_B,
        impact_angle=uniform(0.0, np.radians(10.0)),
        restitution=uniform(0.0, 0.3),
        impulse_ratio=uniform(0.0, 0.1),
        ground_drag=uniform(0.40, 0.75),
        launch_height=uniform(0.6, 0.7),
    )
    r = reconstruct(fixed(18.76), **inputs, samples=20_000, seed=1, progress=False)
    return r, speed_bounds(r)


def test_inputs_on_a_ridge_of_equal_speed_are_reported_as_not_unique(ridge_bounds):
    _, b = ridge_bounds
    assert b.not_unique == ((), ("impact_angle", "impulse_ratio"))
    # the determined inputs of the maximum sit on their box ends
    assert b.at_max["restitution"] == pytest.approx(0.0, abs=1e-9)
    assert b.at_max["ground_drag"] == pytest.approx(0.75, abs=1e-9)
    assert b.at_max["launch_height"] == pytest.approx(0.6, abs=1e-9)
    # the point reported is on the ridge: γ = atan μ (to the optimiser's accuracy)
    assert b.at_max["impact_angle"] == pytest.approx(np.arctan(b.at_max["impulse_ratio"]), abs=1e-4)
    d = b.as_dict()
    assert d["not_unique_at_min"] == [] and d["not_unique_at_max"] == [
        "impact_angle",
        "impulse_ratio",
    ]


def test_a_ridge_input_is_shown_as_not_unique_and_the_others_as_numbers(ridge_bounds):
    from pedthrow.present.casereport import NOT_UNIQUE, bounds_input_rows

    _, b = ridge_bounds
    rows = {row[0]: row for row in bounds_input_rows(b)}
    assert rows["impact angle"][1:] == ["°", "10.00", NOT_UNIQUE]
    assert rows["impulse ratio"][3] == NOT_UNIQUE and rows["impulse ratio"][2] == "0"
    assert rows["restitution"][2:] == ["0.3", "0"]
    assert rows["ground drag"][2:] == ["0.4", "0.75"]


def test_the_case_report_says_what_a_ridge_input_means_and_only_then(ridge_bounds):
    from pedthrow.present.casereport import _bounds

    r, b = ridge_bounds
    note = _bounds({"bounds": b, "result": r})["ridge_note"]
    assert "not unique (ridge)" in note and "γ − atan μ" in note
    assert "launch surface angle" in note and "impulse ratio" in note
    assert "restitution" not in note
    unique = dataclasses.replace(b, not_unique=((), ()))
    assert _bounds({"bounds": unique, "result": r})["ridge_note"] == ""


def test_the_json_bounds_are_shown_to_the_accuracy_of_the_search():
    """Bounds.as_dict (the JSON of ``speed --bounds``): speeds to 9 significant digits, each
    input to the power of ten at or below 1e-9 of its box, so an end of the box is that end;
    an input the bound does not determine is None; the attributes keep the optimiser's
    values."""
    b = reconstruct_module.Bounds(
        speed_kmh_min=117.32753158447309,
        speed_kmh_max=187.9623917582821,
        at_min={"pedestrian_mass": 60.00000000000001, "restitution": 0.1000000000000051,
                "ground_drag": 0.5000000000000001},
        at_max={"pedestrian_mass": 89.99999999999999, "ground_drag": 0.7824016316070024,
                "impact_angle": 1.33571686379501},
        box={"pedestrian_mass": (60.0, 90.0), "restitution": (0.1, 0.4),
             "ground_drag": (0.5, 0.8), "impact_angle": (1.2217304763960306, 1.3962634015954636)},
        converged=(True, True),
        message=("", ""),
        not_unique=((), ("ground_drag",)),
    )  # fmt: skip
    d = b.as_dict()
    assert (d["speed_kmh_min"], d["speed_kmh_max"]) == (117.327532, 187.962392)
    # f_p is on a ridge at the maximum only: shown at the minimum
    assert d["at_min"] == {"pedestrian_mass": 60.0, "restitution": 0.1, "ground_drag": 0.5}
    # 30 kg box: to 1e-8 kg; 0.17 rad box: to 1e-10 rad; f_p on a ridge: not shown
    assert d["at_max"] == {"pedestrian_mass": 90.0, "ground_drag": None,
                           "impact_angle": 1.3357168638}  # fmt: skip
    assert b.at_min["pedestrian_mass"] == 60.00000000000001  # the attribute is the optimiser's
    assert reconstruct_module.BOUND_DIGITS == 9 and reconstruct_module.BOX_ACCURACY == 1e-9
    assert d["search_limit_kmh"] == 1000.0


def test_a_value_without_a_box_keeps_nine_significant_digits():
    f = reconstruct_module._to_box_accuracy
    assert f(1.5165796048240374, None) == 1.5165796
    assert f(-0.0, (1.0, 1.0)) == 0.0 and str(f(-0.0, (1.0, 1.0))) == "0.0"
    assert f(123456.789123, (0.0, 1000.0)) == 123456.789123  # 1e-6 of a 1000-wide box
    assert f(123456.7891234, (0.0, 1000.0)) == 123456.789123
    assert str(f(-1e-12, (0.0, 1.0))) == "0.0"  # round-off below the box's accuracy: no -0.0
    g = reconstruct_module._significant
    assert g(0.0, 9) == 0.0 and g(float("inf"), 9) == float("inf")
    assert g(-0.000123456789012, 9) == -0.000123456789
