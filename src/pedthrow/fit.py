"""Fitting the throw model to multibody (Type III) results and to Type I throw distances.

:func:`fit_throw` finds ``e``, ``μ`` (the paper's f_pc) and ``f_p`` by bounded least
squares (``scipy.optimize.least_squares``, trust-region reflective) so that the model's
launch speed (m/s), launch angle (degrees) and throw distance (m) match a multibody
result. The residuals are in those units, unweighted, as in Brach (2016): "the sum of
squares of differences between MADYMO and the throw-distance impact model launch speed,
launch angle and throw distance is minimized". The only constraint the paper imposes is
``0 <= e <= 1``; here also ``μ >= 0`` and ``f_p > 0``.

:func:`solve_restitution` finds ``e`` alone so that the throw distance equals a target
with everything else fixed (``scipy.optimize.brentq``), as in the paper's OneBox-Toor
section.
"""

from __future__ import annotations

from dataclasses import dataclass, field

import numpy as np
from scipy.optimize import brentq, least_squares

from ._validate import ParameterError, check
from .impact import GRAVITY, check_impact_inputs, max_energy_impulse_ratio
from .throw import ThrowResult, _throw, check_throw_inputs, throw

__all__ = [
    "FitResult",
    "RestitutionSolution",
    "fit_cases",
    "fit_throw",
    "restitution_series",
    "round_trip",
    "solve_restitution",
]

PARAMETERS = ("restitution", "impulse_ratio", "ground_drag")
# Box bounds of the fit. f_p must be > 0: its lower bound is a small positive number, and a
# fit that ends on it is reported as bound-active.
LOWER = np.array([0.0, 0.0, 1e-3])
UPPER = np.array([1.0, np.inf, np.inf])
EXACT_SSQ = 1e-10  # residual sum of squares below which a match is called exact


@dataclass(frozen=True)
class FitResult:
    """Result of :func:`fit_throw`.

    Attributes
    ----------
    restitution, impulse_ratio, ground_drag : float
        Fitted ``e``, ``μ = f_pc``, ``f_p``.
    launch_speed, launch_angle_deg, throw_distance : float
        The model's outputs at the fitted values (m/s, deg, m).
    targets : tuple of float
        The multibody values matched (m/s, deg, m).
    residuals : ndarray
        Model minus target, in m/s, deg, m.
    residual_ssq : float
        Sum of squared residuals (mixed units, as in the paper).
    active_bounds : tuple of str
        Parameters that ended on a bound, e.g. ``("restitution=1 (upper)",)``.
    exact : bool
        ``residual_ssq < 1e-10``: the model reproduces the three targets.
    critical_impulse_ratio : float
        ``μ_c`` at the fitted values (braking during contact included).
    below_critical : bool
        ``μ <= μ_c``: the paper's finding for every MADYMO fit.
    result : ThrowResult
        The full model run at the fitted values.
    starts : int
        Number of starting points tried (multi-start; the best is kept).
    """

    restitution: float
    impulse_ratio: float
    ground_drag: float
    launch_speed: float
    launch_angle_deg: float
    throw_distance: float
    targets: tuple[float, float, float]
    residuals: np.ndarray
    residual_ssq: float
    active_bounds: tuple[str, ...]
    exact: bool
    critical_impulse_ratio: float
    below_critical: bool
    result: ThrowResult = field(repr=False)
    starts: int = 0

    def as_dict(self) -> dict:
        """Plain-JSON summary (the keys of ``pedthrow fit --json``)."""
        return {
            "restitution": self.restitution,
            "impulse_ratio": self.impulse_ratio,
            "ground_drag": self.ground_drag,
            "launch_speed": self.launch_speed,
            "launch_angle_deg": self.launch_angle_deg,
            "throw_distance": self.throw_distance,
            "targets": {
                "launch_speed": self.targets[0],
                "launch_angle_deg": self.targets[1],
                "throw_distance": self.targets[2],
            },
            "residuals": [float(r) for r in self.residuals],
            "residual_ssq": self.residual_ssq,
            "active_bounds": list(self.active_bounds),
            "exact": self.exact,
            "critical_impulse_ratio": self.critical_impulse_ratio,
            "below_critical": self.below_critical,
        }


def _fixed_inputs(kw: dict) -> dict:
    """Check and convert the inputs a fit holds fixed."""
    v_c, m_c, m_p, gamma, _, _ = check_impact_inputs(
        kw["vehicle_speed"], kw["vehicle_mass"], kw["pedestrian_mass"], kw["impact_angle"], 0.5, 0.0
    )
    _, h, a_2, x_l, s_1, g, f_c = check_throw_inputs(
        1.0,
        kw["launch_height"],
        kw["vehicle_decel"],
        kw.get("contact_distance", 0.0),
        kw.get("uniform_distance", 0.0),
        kw.get("gravity", GRAVITY),
        kw.get("contact_decel"),
    )
    for name, value in (("vehicle_speed", v_c), ("vehicle_mass", m_c), ("impact_angle", gamma)):
        if np.ndim(value):
            raise ValueError(f"a fit is for one case: {name} must be a scalar")
    return dict(
        v_c=float(v_c),
        m_c=float(m_c),
        m_p=float(m_p),
        gamma=float(gamma),
        h=float(h),
        a_2=float(a_2),
        x_l=float(x_l),
        s_1=float(s_1),
        g=float(g),
        f_c=float(f_c),
    )


def _args(p, fx) -> tuple:
    """Positional arguments of ``throw``/``_throw`` for parameters ``p = (e, μ, f_p)``."""
    e, mu, f_p = p
    return (
        fx["v_c"],
        fx["m_c"],
        fx["m_p"],
        fx["gamma"],
        e,
        mu,
        f_p,
        fx["h"],
        fx["a_2"],
        fx["x_l"],
        fx["s_1"],
        fx["g"],
        fx["f_c"],
    )


def _run(p, fx) -> ThrowResult:
    return _throw(*_args(p, fx))


def _analytic_start(targets, fx) -> np.ndarray:
    """Parameters that match the targets exactly if the bounds allow (clipped to them).

    The launch angle is ``γ - atan μ`` whatever ``e``; the launch speed is linear in
    ``1 + e``; with both fixed, the slide ``(V_px - f_p v_y)² / (2 f_p g)`` falls
    monotonically from infinity to zero as ``f_p`` rises to ``V_px / v_y``, so ``f_p``
    follows from the throw distance by Brent's method.
    """
    v_t, th_t, s_t = targets
    mu = max(np.tan(fx["gamma"] - np.radians(th_t)), 0.0)
    c = np.cos(fx["gamma"]) * np.sqrt(1.0 + mu**2) / (fx["m_c"] + fx["m_p"])
    p_b = -fx["f_c"] * fx["m_c"] * fx["g"] * fx["x_l"] / fx["v_c"]
    e = float(np.clip((v_t / c - p_b) / (fx["m_c"] * fx["v_c"]) - 1.0, 0.0, 1.0))
    r = _run((e, mu, 1.0), fx)
    vpx, v_y = float(r.impact.pedestrian_vx), float(r.landing_vertical_speed)
    f_stop = vpx / v_y if v_y > 0 else 1e3  # f_p at which the ground impact stops the slide
    slide_needed = s_t - fx["x_l"] - float(r.range)
    if slide_needed <= 0 or f_stop <= LOWER[2]:
        f_p = max(f_stop, LOWER[2])
    else:

        def gap(f):
            return (vpx - f * v_y) ** 2 / (2.0 * f * fx["g"]) - slide_needed

        f_p = brentq(gap, LOWER[2] if gap(LOWER[2]) > 0 else 1e-9, f_stop)
    return np.array([e, mu, max(f_p, LOWER[2])])


def fit_throw(
    launch_speed,
    launch_angle_deg,
    throw_distance,
    *,
    vehicle_speed,
    vehicle_mass,
    pedestrian_mass,
    impact_angle,
    launch_height,
    vehicle_decel,
    contact_distance=0.0,
    uniform_distance=0.0,
    gravity=GRAVITY,
    contact_decel=None,
    start=None,
) -> FitResult:
    """Fit ``e``, ``μ``, ``f_p`` to a multibody launch speed, launch angle and throw distance.

    Parameters
    ----------
    launch_speed : float
        Target pedestrian launch speed, m/s, > 0.
    launch_angle_deg : float
        Target launch angle above the horizontal, degrees, in (-90, 90).
    throw_distance : float
        Target throw distance, m, > 0.
    vehicle_speed, vehicle_mass, pedestrian_mass, impact_angle, launch_height, vehicle_decel,
    contact_distance, uniform_distance, gravity, contact_decel
        The fixed inputs, as in :func:`pedthrow.throw.throw` (SI units, γ in radians).
    start : sequence of 3 floats, optional
        A starting point ``(e, μ, f_p)``. Without it the fit starts from the analytic
        match (clipped to the bounds) and from a grid of points, and keeps the best:
        the residual is flat where the slide is clipped to zero, so a single start there
        could stall. With it, that start is added to the others.

    Returns
    -------
    FitResult

    Notes
    -----
    The slide is clipped at zero (the ground impact cannot reverse the pedestrian), so
    the unphysical second root of the unclipped slide formula, at ``f_p > V_px / v_y``,
    does not exist in this model and cannot be returned.
    """
    targets = (
        float(check("launch_speed", launch_speed, 0, lower_closed=False, unit="m/s")),
        float(
            check(
                "launch_angle_deg",
                launch_angle_deg,
                -90,
                90,
                lower_closed=False,
                upper_closed=False,
                unit="deg",
            )
        ),
        float(check("throw_distance", throw_distance, 0, lower_closed=False, unit="m")),
    )
    fx = _fixed_inputs(
        dict(
            vehicle_speed=vehicle_speed,
            vehicle_mass=vehicle_mass,
            pedestrian_mass=pedestrian_mass,
            impact_angle=impact_angle,
            launch_height=launch_height,
            vehicle_decel=vehicle_decel,
            contact_distance=contact_distance,
            uniform_distance=uniform_distance,
            gravity=gravity,
            contact_decel=contact_decel,
        )
    )
    goal = np.array(targets)

    def outputs(r):
        return np.array(
            [float(r.launch_speed), float(np.degrees(r.launch_angle)), float(r.throw_distance)]
        )

    def residuals(p):
        return outputs(_run(p, fx)) - goal

    starts = [_analytic_start(targets, fx)]
    starts += [np.array([e, mu, fp]) for e in (0.2, 0.8) for mu in (0.1, 1.0) for fp in (0.1, 0.6)]
    if start is not None:
        starts.append(
            np.clip(np.asarray(start, dtype=float), LOWER, np.where(np.isinf(UPPER), 1e6, UPPER))
        )
    best = None
    for x0 in starts:
        sol = least_squares(
            residuals,
            x0,
            bounds=(LOWER, UPPER),
            method="trf",
            x_scale=[0.1, 0.1, 0.1],
            xtol=1e-15,
            ftol=1e-15,
            gtol=1e-15,
            max_nfev=2000,
        )
        if best is None or sol.cost < best.cost - 1e-15:
            best = sol
    # least_squares stays strictly inside the box; a value within 1e-12 of a bound is on it.
    x = np.where(np.abs(best.x - LOWER) < 1e-12, LOWER, best.x)
    x = np.where(np.abs(x - UPPER) < 1e-12, UPPER, x)
    e, mu, f_p = (float(v) for v in x)
    active = []
    for name, xi, lo, hi in zip(PARAMETERS, x, LOWER, UPPER, strict=True):
        if np.isclose(xi, lo, rtol=0, atol=1e-9):
            active.append(f"{name}={lo:g} (lower)")
        elif np.isfinite(hi) and np.isclose(xi, hi, rtol=0, atol=1e-9):
            active.append(f"{name}={hi:g} (upper)")
    mu_max = float(max_energy_impulse_ratio(fx["gamma"], e))
    if mu > mu_max + 1e-9:
        raise ParameterError(
            "impulse_ratio",
            mu,
            f"[0, {mu_max:.4g}]",
            "the best fit needs a contact that creates energy: these targets are outside the model",
        )
    res = throw(*_args(x, fx))  # the checked model, run once at the optimum
    resid = outputs(res) - goal
    ssq = float(resid @ resid)
    mu_c = float(res.critical_impulse_ratio)
    return FitResult(
        restitution=e,
        impulse_ratio=mu,
        ground_drag=f_p,
        launch_speed=float(res.launch_speed),
        launch_angle_deg=float(np.degrees(res.launch_angle)),
        throw_distance=float(res.throw_distance),
        targets=targets,
        residuals=resid,
        residual_ssq=ssq,
        active_bounds=tuple(active),
        exact=ssq < EXACT_SSQ,
        critical_impulse_ratio=mu_c,
        below_critical=mu <= mu_c + 1e-12,
        result=res,
        starts=len(starts),
    )


@dataclass(frozen=True)
class RestitutionSolution:
    """Result of :func:`solve_restitution`.

    ``restitution`` is NaN when no ``e`` in the search interval reaches the target;
    ``physical`` is False when the root lies below 0 (possible only with ``lower < 0``,
    an extrapolation of the equations used to show how far the target is out of reach).
    """

    restitution: float
    target: float
    physical: bool
    reachable: bool
    lowest_distance: float
    highest_distance: float
    result: ThrowResult | None = field(repr=False, default=None)


def solve_restitution(
    throw_distance,
    *,
    vehicle_speed,
    vehicle_mass,
    pedestrian_mass,
    impact_angle,
    impulse_ratio,
    ground_drag,
    launch_height,
    vehicle_decel,
    contact_distance=0.0,
    uniform_distance=0.0,
    gravity=GRAVITY,
    contact_decel=None,
    lower=0.0,
) -> RestitutionSolution:
    """Coefficient of restitution that makes the throw distance equal ``throw_distance``.

    Everything else fixed; ``scipy.optimize.brentq`` on ``[lower, 1]`` (the throw
    distance rises monotonically with ``e``). ``lower`` defaults to 0, the physical
    limit; a negative ``lower`` extrapolates the impact equations below it, only to show
    what an unreachable target would need (``physical`` is then False).

    Returns
    -------
    RestitutionSolution
    """
    target = float(check("throw_distance", throw_distance, 0, lower_closed=False, unit="m"))
    lower = float(check("lower", lower, -1, 1, lower_closed=False, upper_closed=False))
    fx = _fixed_inputs(
        dict(
            vehicle_speed=vehicle_speed,
            vehicle_mass=vehicle_mass,
            pedestrian_mass=pedestrian_mass,
            impact_angle=impact_angle,
            launch_height=launch_height,
            vehicle_decel=vehicle_decel,
            contact_distance=contact_distance,
            uniform_distance=uniform_distance,
            gravity=gravity,
            contact_decel=contact_decel,
        )
    )
    mu = float(check("impulse_ratio", impulse_ratio, 0))
    f_p = float(check("ground_drag", ground_drag, 0, lower_closed=False))

    def gap(e):
        return float(_run((e, mu, f_p), fx).throw_distance) - target

    lo, hi = gap(lower) + target, gap(1.0) + target
    if not lo <= target <= hi:
        return RestitutionSolution(np.nan, target, False, False, lo, hi)
    e = brentq(gap, lower, 1.0, xtol=1e-14, rtol=1e-14)
    physical = e >= 0.0
    p = (e, mu, f_p)
    res = throw(*_args(p, fx)) if physical else _run(p, fx)  # unchecked below e = 0
    return RestitutionSolution(float(e), target, physical, True, lo, hi, res)


def _missing(preset, keys) -> list[str]:
    return [k for k in keys if preset.get(k) is None]


def fit_cases(cases, *, vehicle_decel, contact_distance, uniform_distance=0.0, gravity=GRAVITY):
    """Fit every multibody case that has data; say why each other case cannot be fitted.

    Parameters
    ----------
    cases : pandas.DataFrame
        Rows of ``data/madymo_hamacher2012.csv``: ``vehicle``, ``pedestrian`` (preset names),
        ``speed_kmh``, ``launch_speed_m_per_s``, ``launch_angle_deg``, ``throw_distance_m``
        (NaN where missing).
    vehicle_decel, contact_distance, uniform_distance, gravity : float
        Used where the vehicle preset does not print ``decel_g``, ``contact_distance_m``
        or ``uniform_distance_m`` (the paper does not print them for the average vehicle);
        the ``assumed`` column names the ones used.

    Returns
    -------
    pandas.DataFrame
        One row per case: ``status`` ("fitted" or "missing: ..."), the fitted ``restitution``,
        ``impulse_ratio``, ``ground_drag``, ``critical_impulse_ratio``, ``ke_loss``,
        ``ke_loss_percent``, ``residual_ssq``, ``exact``, ``active_bounds`` (NaN/empty if missing).
    """
    import pandas as pd

    from .data import pedestrian, vehicle

    out = []
    for case in cases.itertuples(index=False):
        row = {"vehicle": case.vehicle, "pedestrian": case.pedestrian, "speed_kmh": case.speed_kmh}
        veh, ped = vehicle(case.vehicle), pedestrian(case.pedestrian)
        missing = [f"{case.vehicle} {k}" for k in _missing(veh, ("mass_kg", "impact_angle_deg"))]
        missing += [f"{case.pedestrian} {k}" for k in _missing(ped, ("mass_kg", "cg_height_m"))]
        targets = (case.launch_speed_m_per_s, case.launch_angle_deg, case.throw_distance_m)
        if any(pd.isna(t) for t in targets):
            missing.insert(0, "MADYMO launch speed/angle/throw distance")
        if missing:
            out.append({**row, "status": "missing: " + ", ".join(missing)})
            continue
        post, assumed = {}, []
        for key, column, default in (
            ("vehicle_decel", "decel_g", vehicle_decel),
            ("contact_distance", "contact_distance_m", contact_distance),
            ("uniform_distance", "uniform_distance_m", uniform_distance),
        ):
            post[key] = veh.get(column) if veh.get(column) is not None else default
            if veh.get(column) is None:
                assumed.append(f"{key}={default:g}")
        fit = fit_throw(
            *targets,
            vehicle_speed=case.speed_kmh / 3.6,
            vehicle_mass=veh.get("mass_kg"),
            pedestrian_mass=ped.get("mass_kg"),
            impact_angle=np.radians(veh.get("impact_angle_deg")),
            launch_height=ped.get("cg_height_m"),
            gravity=gravity,
            **post,
        )
        out.append(
            {
                **row,
                "status": "fitted",
                "restitution": fit.restitution,
                "impulse_ratio": fit.impulse_ratio,
                "ground_drag": fit.ground_drag,
                "critical_impulse_ratio": fit.critical_impulse_ratio,
                "ke_loss": float(fit.result.ke_loss),
                "ke_loss_percent": float(fit.result.ke_loss_percent),
                "residual_ssq": fit.residual_ssq,
                "exact": fit.exact,
                "active_bounds": "; ".join(fit.active_bounds),
                "assumed": "; ".join(assumed),
            }
        )
    columns = [
        "vehicle",
        "pedestrian",
        "speed_kmh",
        "status",
        "restitution",
        "impulse_ratio",
        "ground_drag",
        "critical_impulse_ratio",
        "ke_loss",
        "ke_loss_percent",
        "residual_ssq",
        "exact",
        "active_bounds",
        "assumed",
    ]
    return pd.DataFrame(out, columns=columns)


def round_trip(speeds, *, restitution, impulse_ratio, ground_drag, **fixed):
    """Self-check of the fit: run the model forward from known ``e, μ, f_p``, then fit back.

    ``speeds`` in m/s; ``fixed`` as the keyword arguments of :func:`fit_throw`
    (without ``vehicle_speed``). Returns a DataFrame with the model's launch speed, angle
    and throw distance, the fitted parameters and their errors. This checks the method,
    not the paper.
    """
    import pandas as pd

    rows = []
    for v in np.atleast_1d(np.asarray(speeds, dtype=float)):
        fwd = throw(
            v,
            fixed["vehicle_mass"],
            fixed["pedestrian_mass"],
            fixed["impact_angle"],
            restitution,
            impulse_ratio,
            ground_drag,
            fixed["launch_height"],
            fixed["vehicle_decel"],
            fixed.get("contact_distance", 0.0),
            fixed.get("uniform_distance", 0.0),
            fixed.get("gravity", GRAVITY),
        )
        fit = fit_throw(
            float(fwd.launch_speed),
            float(fwd.launch_angle_deg),
            float(fwd.throw_distance),
            vehicle_speed=v,
            **fixed,
        )
        rows.append(
            {
                "speed_kmh": v * 3.6,
                "launch_speed": float(fwd.launch_speed),
                "launch_angle_deg": float(fwd.launch_angle_deg),
                "throw_distance": float(fwd.throw_distance),
                "restitution_fitted": fit.restitution,
                "impulse_ratio_fitted": fit.impulse_ratio,
                "ground_drag_fitted": fit.ground_drag,
                "max_abs_error": max(
                    abs(fit.restitution - restitution),
                    abs(fit.impulse_ratio - impulse_ratio),
                    abs(fit.ground_drag - ground_drag),
                ),
                "residual_ssq": fit.residual_ssq,
            }
        )
    return pd.DataFrame(rows)


def restitution_series(
    speeds,
    target_distances,
    *,
    vehicle_mass,
    pedestrian_mass,
    impact_angle,
    impulse_ratio,
    ground_drag,
    launch_height,
    vehicle_decel,
    contact_distance=0.0,
    contact_time=None,
    uniform_distance=0.0,
    gravity=GRAVITY,
    contact_decel=None,
    lower=0.0,
):
    """:func:`solve_restitution` at each speed, for a target throw distance at each speed.

    ``speeds`` in m/s and ``target_distances`` in m (e.g. from a Type I formula). With
    ``contact_time`` (s) the contact distance grows with speed, ``x_L = v_c t_0``; otherwise
    ``contact_distance`` is used at every speed. Returns a DataFrame with ``speed_kmh``,
    ``target_distance``, ``restitution`` (NaN where unreachable), ``physical``,
    ``contact_distance``, ``ke_loss_percent``, ``throw_distance``, ``launch_angle_deg``.
    """
    import pandas as pd

    rows = []
    speeds = np.atleast_1d(np.asarray(speeds, dtype=float))
    targets = np.broadcast_to(np.asarray(target_distances, dtype=float), speeds.shape)
    for v, target in zip(speeds, targets, strict=True):
        x_l = v * contact_time if contact_time is not None else contact_distance
        sol = solve_restitution(
            target,
            vehicle_speed=v,
            vehicle_mass=vehicle_mass,
            pedestrian_mass=pedestrian_mass,
            impact_angle=impact_angle,
            impulse_ratio=impulse_ratio,
            ground_drag=ground_drag,
            launch_height=launch_height,
            vehicle_decel=vehicle_decel,
            contact_distance=x_l,
            uniform_distance=uniform_distance,
            gravity=gravity,
            contact_decel=contact_decel,
            lower=lower,
        )
        res = sol.result
        rows.append(
            {
                "speed_kmh": v * 3.6,
                "target_distance": target,
                "restitution": sol.restitution,
                "physical": sol.physical,
                "contact_distance": x_l,
                "ke_loss_percent": float(res.ke_loss_percent) if res is not None else np.nan,
                "throw_distance": float(res.throw_distance) if res is not None else np.nan,
                "launch_angle_deg": float(np.degrees(res.launch_angle))
                if res is not None
                else np.nan,
            }
        )
    return pd.DataFrame(rows)
