"""Fitting the throw model to multibody (Type III) results and to Type I throw distances.

:func:`fit_throw` finds ``e``, ``μ`` (the paper's f_pc) and ``f_p`` by bounded least
squares (``scipy.optimize.least_squares``, trust-region reflective) so that the model's
launch speed (m/s), launch angle (degrees) and throw distance (m) match a multibody
result. By default the residuals are in those units, unweighted, as in Brach (2016): "the sum
of squares of differences between MADYMO and the throw-distance impact model launch speed,
launch angle and throw distance is minimized". With ``sd=(σ_V, σ_θ, σ_s)`` each residual is
divided by its standard deviation (σ_θ = 180/π deg is the same as the angle in radians). The
only constraint the paper imposes is ``0 <= e <= 1``; here also ``μ >= 0`` and ``f_p > 0``.

Three targets and three parameters: whenever the solution lies inside the bounds the match
is exact, because the system is triangular (:func:`closed_form`): θ = γ − atan μ fixes μ
whatever e; the launch speed, linear in 1 + e, then fixes e; the throw distance, falling
monotonically with f_p, then fixes f_p. A zero residual therefore says nothing about the
model's adequacy; only a fit that ends on a bound (or cannot be done) carries information,
and only then do the weights matter. :attr:`FitResult.sensitivity` is the 3×3 Jacobian
d(e, μ, f_p)/d(targets) of the fit.

:func:`fit_table` fits every row of a table of runs (:mod:`pedthrow.analysis.runs`) independently.

:func:`solve_restitution` finds ``e`` alone so that the throw distance equals a target
with everything else fixed (``scipy.optimize.brentq``), as in the paper's OneBox-Toor
section.
"""

from __future__ import annotations

from dataclasses import dataclass, field
from types import SimpleNamespace

import numpy as np
from scipy.optimize import brentq, least_squares

from pedthrow.model._validate import ParameterError, check
from pedthrow.model.impact import GRAVITY, _launch, check_impact_inputs, max_energy_impulse_ratio
from pedthrow.model.throw import ThrowResult, _flight_and_slide, _throw, check_throw_inputs, throw

TARGET_NAMES = ("launch_speed", "launch_angle_deg", "throw_distance")
TARGET_UNITS = ("m/s", "deg", "m")

__all__ = [
    "ClosedForm",
    "FitResult",
    "RestitutionSolution",
    "closed_form",
    "fit_table",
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
# f_p outside this band is flagged by fit_table (the same band as the plausibility flags of a
# case, :func:`pedthrow.analysis.plausibility.plausibility_warnings`); no bound of the fit
USUAL_GROUND_DRAG = (0.3, 1.0)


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
        Sum of squared (weighted) residuals; unweighted: mixed units, as in the paper.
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
    sd : tuple of float
        The standard deviations the residuals were divided by (1, 1, 1 when unweighted:
        m/s, deg, m).
    sensitivity : ndarray, shape (3, 3)
        ``d(e, μ, f_p) / d(V, θ, s)``: row i parameter, column j target (per m/s, per deg,
        per m). Zero rows for parameters on a bound (they stay there for small changes);
        the Gauss-Newton form ``(JᵀWJ)⁻¹JᵀW`` of implicit differentiation of the weighted
        least squares, with ``J`` the model's Jacobian by central differences: exact when the
        residuals vanish, first order in the residuals otherwise.
    closed_form : ClosedForm
        The exact inversion of the three targets (:func:`closed_form`), bounds ignored.
    ground_drag_determined : bool
        False where the pedestrian does not slide at the fit: every f_p >= V_px / v_y then
        gives the same throw, and ``ground_drag`` is the smallest of them (its sensitivity
        row is zero).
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
    sd: tuple[float, float, float] = (1.0, 1.0, 1.0)
    sensitivity: np.ndarray = field(default_factory=lambda: np.full((3, 3), np.nan))
    closed_form: ClosedForm | None = None
    ground_drag_determined: bool = True

    ROW_COLUMNS = (
        "restitution",
        "impulse_ratio",
        "ground_drag",
        "ground_drag_determined",
        "critical_impulse_ratio",
        "below_critical",
        "ke_loss",
        "ke_loss_percent",
        "residual_ssq",
        "exact",
        "active_bounds",
        "launch_height",
        "contact_distance",
    )

    def row(self) -> dict:
        """One flat table row of the fit (the keys of :attr:`ROW_COLUMNS`, scalars only).

        ``restitution``, ``impulse_ratio`` (μ = f_pc), ``ground_drag`` (f_p),
        ``ground_drag_determined`` and ``critical_impulse_ratio`` (μ_c) as fitted;
        ``below_critical`` (μ <= μ_c);
        ``ke_loss`` (J, Eq 5) and ``ke_loss_percent`` (%) of the impact at the fitted values;
        ``residual_ssq`` and ``exact``; ``active_bounds`` joined by "; " ("" if none); and the
        fixed inputs the fit used, ``launch_height`` h (m) and ``contact_distance`` x_L (m).
        """
        return {
            "restitution": float(self.restitution),
            "impulse_ratio": float(self.impulse_ratio),
            "ground_drag": float(self.ground_drag),
            "ground_drag_determined": bool(self.ground_drag_determined),
            "critical_impulse_ratio": float(self.critical_impulse_ratio),
            "below_critical": bool(self.below_critical),
            "ke_loss": float(np.asarray(self.result.ke_loss)),
            "ke_loss_percent": float(np.asarray(self.result.ke_loss_percent)),
            "residual_ssq": float(self.residual_ssq),
            "exact": bool(self.exact),
            "active_bounds": "; ".join(self.active_bounds),
            "launch_height": float(np.asarray(self.result.launch_height)),
            "contact_distance": float(np.asarray(self.result.contact_distance)),
        }

    def as_dict(self) -> dict:
        """Plain-JSON summary (the keys of ``pedthrow fit --json``)."""
        return {
            "restitution": self.restitution,
            "impulse_ratio": self.impulse_ratio,
            "ground_drag": self.ground_drag,
            "ground_drag_determined": self.ground_drag_determined,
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
            "sd": list(self.sd),
            "sensitivity": {
                p: {
                    # None where the targets do not determine the parameter (a singular fit)
                    f"per_{t}": _finite_or_none(self.sensitivity[i, j])
                    for j, t in enumerate(TARGET_NAMES)
                }
                for i, p in enumerate(PARAMETERS)
            },
            "closed_form": self.closed_form.as_dict() if self.closed_form else None,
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


def _lean_outputs(p, fx) -> np.ndarray:
    """``(V_p0, θ in degrees, s_p)`` from the model's own lean kernels (unchecked), shape
    ``(..., 3)``: what the fit's residuals need, without building the whole sheet."""
    e, mu, f_p = p
    p_b = -fx["f_c"] * fx["m_c"] * fx["g"] * fx["x_l"] / fx["v_c"]
    _, vpx, vpy, _ = _launch(
        fx["v_c"], fx["m_c"], fx["m_p"], np.cos(fx["gamma"]), np.sin(fx["gamma"]), e, mu, p_b
    )
    _, _, rng, _, slide, _ = _flight_and_slide(vpx, vpy, f_p, fx["h"], fx["g"])
    return np.stack(
        [np.hypot(vpx, vpy), np.degrees(np.arctan2(vpy, vpx)), fx["x_l"] + rng + slide], axis=-1
    )


@dataclass(frozen=True)
class ClosedForm:
    """The exact inversion of (launch speed, launch angle, throw distance), bounds ignored.

    ``restitution``, ``impulse_ratio``, ``ground_drag`` are the values that reproduce the
    three targets exactly (NaN where no value does); ``inside`` is True when they lie inside
    the fit's bounds and the contact does not create energy, and the least-squares fit then
    returns them with a zero residual. ``reasons`` says, for each target the model cannot
    reach with physical parameters, why.
    """

    restitution: float
    impulse_ratio: float
    ground_drag: float
    inside: bool
    reasons: tuple[str, ...]

    def as_dict(self) -> dict:
        return {  # None where the targets determine no value (NaN inside)
            "restitution": _finite_or_none(self.restitution),
            "impulse_ratio": _finite_or_none(self.impulse_ratio),
            "ground_drag": _finite_or_none(self.ground_drag),
            "inside": self.inside,
            "reasons": list(self.reasons),
        }


def _closed_form_arrays(v_t, th_t, s_t, fx):
    """Vectorised :func:`closed_form`: arrays ``e, μ, f_p`` (unclipped, NaN where none) and,
    per case, the list of reasons a target is out of the model's reach."""
    v_t, th_t, s_t = (np.atleast_1d(np.asarray(x, dtype=float)) for x in (v_t, th_t, s_t))
    n = v_t.shape[0]
    b = {k: np.broadcast_to(np.asarray(v, dtype=float), (n,)) for k, v in fx.items()}
    gamma = b["gamma"]
    g_deg = np.degrees(gamma)
    diff = gamma - np.radians(th_t)
    too_low = diff >= np.pi / 2
    with np.errstate(invalid="ignore"):
        mu = np.where(too_low, np.nan, np.tan(np.where(too_low, 0.0, diff)))
    mu = np.where(np.abs(mu) <= 1e-12, 0.0, mu)  # θ = γ to rounding (degrees in, radians here)
    mu_use = np.where(np.isfinite(mu), np.maximum(mu, 0.0), 0.0)
    c = np.cos(gamma) * np.sqrt(1.0 + mu_use**2) / (b["m_c"] + b["m_p"])
    p_b = -b["f_c"] * b["m_c"] * b["g"] * b["x_l"] / b["v_c"]
    e = (v_t / c - p_b) / (b["m_c"] * b["v_c"]) - 1.0
    # a target made at e = 0 or 1 comes back a rounding error outside: it is on the bound
    e = np.where(np.abs(e) <= 1e-12, 0.0, np.where(np.abs(e - 1.0) <= 1e-12, 1.0, e))
    e_use = np.clip(e, 0.0, 1.0)
    mu_max = max_energy_impulse_ratio(gamma, e_use)
    r = _run((e_use, mu_use, np.ones(n)), b)
    vpx = np.asarray(r.impact.pedestrian_vx, dtype=float)
    v_y = np.asarray(r.landing_vertical_speed, dtype=float)
    base = np.asarray(r.throw_distance - r.slide_distance, dtype=float)  # x_L + R: no slide
    need = s_t - base
    # The slide (V_px - f v_y)^2 / (2 f g) = S has one root below V_px / v_y:
    # f = V_px^2 / [(V_px v_y + g S) + sqrt((V_px v_y + g S)^2 - (V_px v_y)^2)].
    q = vpx * v_y + b["g"] * need
    with np.errstate(invalid="ignore", divide="ignore"):
        f_p = vpx**2 / (q + np.sqrt(np.maximum(q**2 - (vpx * v_y) ** 2, 0.0)))
    # A throw that ends where the pedestrian lands (no slide, to rounding): every f_p at or
    # above V_px / v_y fits; the smallest is returned and the reason says f_p is not determined.
    no_slide = np.abs(need) <= 1e-9 * np.maximum(1.0, s_t)
    with np.errstate(invalid="ignore", divide="ignore"):
        f_stop = np.where(v_y > 0, vpx / v_y, np.inf)
    f_p = np.where(no_slide, f_stop, f_p)
    f_p = np.where(((need < 0) & ~no_slide) | (vpx <= 0), np.nan, f_p)
    reasons = [[] for _ in range(n)]
    for i in range(n):
        if too_low[i]:
            reasons[i].append(
                f"launch angle {th_t[i]:.4g} deg at or below γ − 90° = {g_deg[i] - 90:.4g} deg "
                "(θ = γ − atan μ)"
            )
        elif mu[i] < 0:
            reasons[i].append(
                f"launch angle {th_t[i]:.4g} deg above γ = {g_deg[i]:.4g} deg: θ = γ − atan μ ≤ γ "
                "for μ ≥ 0"
            )
        if e[i] > 1.0 or e[i] < 0.0:
            at, lim = (1.0, 2.0) if e[i] > 1 else (0.0, 1.0)
            reach = c[i] * (lim * b["m_c"][i] * b["v_c"][i] + p_b[i])
            reasons[i].append(
                f"launch speed {v_t[i]:.4g} m/s {'above' if e[i] > 1 else 'below'} the model's "
                f"{reach:.4g} m/s at e = {at:g} (μ = {mu_use[i]:.4g}): it needs e = {e[i]:.4g}"
            )
        if np.isfinite(mu[i]) and mu[i] >= 0 and mu[i] > mu_max[i] + 1e-12:
            reasons[i].append(
                f"μ = {mu[i]:.4g} (from the launch angle) above {mu_max[i]:.4g}, the most that "
                "does not create energy at this e"
            )
        if no_slide[i]:
            reasons[i].append(
                f"f_p not determined: the throw distance {s_t[i]:.4g} m ends where the "
                f"pedestrian lands (no slide), which every f_p ≥ V_px/v_y = {f_stop[i]:.4g} gives"
            )
        elif need[i] < 0:
            reasons[i].append(
                f"throw distance {s_t[i]:.4g} m below x_L + airborne range = {base[i]:.4g} m, "
                "the shortest throw (no slide)"
            )
        elif f_p[i] < LOWER[2]:
            reasons[i].append(
                f"throw distance {s_t[i]:.4g} m needs f_p = {f_p[i]:.3g}, below the bound "
                f"{LOWER[2]:g}"
            )
    return e, mu, f_p, reasons


def _closed_form(targets, fx) -> ClosedForm:
    e, mu, f_p, reasons = _closed_form_arrays(*targets, fx)
    return ClosedForm(
        restitution=float(e[0]),
        impulse_ratio=float(mu[0]),
        ground_drag=float(f_p[0]),
        inside=not reasons[0],
        reasons=tuple(reasons[0]),
    )


def closed_form(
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
) -> ClosedForm:
    """Invert the model exactly: the ``(e, μ, f_p)`` that reproduce three targets.

    The system is triangular: the launch angle is ``θ = γ − atan μ`` whatever ``e``, so
    ``μ = tan(γ − θ)``; the launch speed ``V = cos γ √(1 + μ²) [m_c (1 + e) v_c + P_B] /
    (m_c + m_p)`` is linear in ``1 + e``; with both fixed, the slide
    ``(V_px − f_p v_y)² / (2 f_p g)`` falls monotonically from infinity to zero as ``f_p``
    rises to ``V_px / v_y``, so ``f_p`` is the smaller root of a quadratic. Units and fixed
    inputs as in :func:`fit_throw`.

    Returns
    -------
    ClosedForm
        Unclipped values; ``inside`` and ``reasons`` say whether the fit's bounds allow them.
        For the later steps a value out of bounds is clipped first (μ to ≥ 0, e to [0, 1]).
    """
    targets = _check_targets(launch_speed, launch_angle_deg, throw_distance)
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
    return _closed_form(targets, fx)


def _analytic_start(cf: ClosedForm) -> np.ndarray:
    """The closed-form parameters, clipped to the bounds: the fit's first start."""
    e = float(np.clip(cf.restitution, 0.0, 1.0))
    mu = float(max(cf.impulse_ratio, 0.0)) if np.isfinite(cf.impulse_ratio) else 1.0
    f_p = cf.ground_drag if np.isfinite(cf.ground_drag) else 1.0
    return np.array([e, mu, max(f_p, LOWER[2])])


def _check_targets(launch_speed, launch_angle_deg, throw_distance):
    return (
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


def _check_sd(sd):
    if sd is None:
        return (1.0, 1.0, 1.0)
    sd = tuple(sd)
    if len(sd) != 3:
        raise ValueError("sd must give three standard deviations (m/s, deg, m) or None")
    out = []
    for name, unit, v in zip(
        ("sd_launch_speed", "sd_launch_angle", "sd_throw_distance"), TARGET_UNITS, sd, strict=True
    ):
        if v is None or (isinstance(v, float) and np.isnan(v)):
            out.append(1.0)
        else:
            out.append(float(check(name, v, 0, lower_closed=False, unit=unit)))
    return tuple(out)


def _outputs(r) -> np.ndarray:
    return np.array(
        [float(r.launch_speed), float(np.degrees(r.launch_angle)), float(r.throw_distance)]
    )


def _finite_or_none(value) -> float | None:
    """``float(value)``, or None for a value that does not exist (NaN from a singular fit)."""
    return float(value) if np.isfinite(value) else None


# The sensitivities come from central differences of relative step 1e-6 (_sensitivity), whose
# round-off is about eps / 1e-6 ~ 2e-10 of the outputs: an entry smaller than _SENS_FLOOR times
# the largest of its column (the same target, the parameters all dimensionless) is below what
# the differences resolve, and is shown as the zero it is, not as its round-off.
_SENS_FLOOR = 1e-9


def _drop_round_off(out: np.ndarray) -> np.ndarray:
    scale = np.max(np.abs(np.where(np.isfinite(out), out, 0.0)), axis=-2, keepdims=True)
    return np.where(np.abs(out) < _SENS_FLOOR * scale, 0.0, out) + 0.0


def _solve_sensitivity(jac, weights, free) -> np.ndarray:
    """``d params / d targets`` (3×3) from the model's Jacobian ``jac`` (targets × params).

    The ground drag ``f_p`` moves only the throw distance: the launch speed and angle do not
    depend on it, so their central differences in ``f_p`` are exactly zero. Then, with ``f_p``
    free, the weighted least squares puts the whole distance on ``f_p`` and fits the free
    ``e``, ``μ`` to the launch speed and angle alone: ``d(e, μ)/ds`` is zero by construction.
    It is computed that way, block by block, so that it comes out as an exact zero, not as the
    round-off (``±4e-18``, its sign set by the BLAS kernel) of the full normal equations
    ``(JᵀWJ)⁻¹JᵀW``, which is used when the block structure does not hold (same value
    otherwise).
    """
    out = np.zeros((3, 3))
    if not free.any():
        return out
    fp = 2
    if free[fp] and jac[0, fp] == 0.0 and jac[1, fp] == 0.0 and jac[2, fp] != 0.0:
        rest = free.copy()
        rest[fp] = False
        try:
            if rest.any():
                jr = jac[:2][:, rest]
                w2 = np.diag(weights[:2] ** 2)
                out[rest, :2] = np.linalg.solve(jr.T @ w2 @ jr, jr.T @ w2)
            unit_s = np.array([0.0, 0.0, 1.0])
            out[fp, :] = (unit_s - jac[2, rest] @ out[rest, :]) / jac[2, fp]
        except np.linalg.LinAlgError:
            out[free, :] = np.nan
        return _drop_round_off(out)
    jf = jac[:, free]
    w2 = np.diag(weights**2)
    try:
        out[free, :] = np.linalg.solve(jf.T @ w2 @ jf, jf.T @ w2)
    except np.linalg.LinAlgError:
        out[free, :] = np.nan
    return _drop_round_off(out)


def _sensitivity(x, fx, weights, free) -> np.ndarray:
    """``d params / d targets`` (3×3) of the weighted fit at ``x`` (see FitResult)."""
    jac = np.empty((3, 3))
    for k in range(3):
        h = 1e-6 * max(1.0, abs(x[k]))
        up, dn = x.copy(), x.copy()
        up[k] += h
        dn[k] -= h
        jac[:, k] = (_lean_outputs(up, fx) - _lean_outputs(dn, fx)) / (2 * h)
    return _solve_sensitivity(jac, np.asarray(weights, dtype=float), np.asarray(free))


def _slides(x, fx) -> bool:
    """True if the pedestrian slides at parameters ``x`` (the residual is not flat in f_p).

    At ``f_p = V_px / v_y``, the closed form's answer where there is no slide, the slide speed
    ``V_px - f_p v_y`` is zero but for round-off: a slide speed below 1e-9 of ``V_px`` is none.
    """
    e, mu, f_p = x
    p_b = -fx["f_c"] * fx["m_c"] * fx["g"] * fx["x_l"] / fx["v_c"]
    _, vpx, vpy, _ = _launch(
        fx["v_c"], fx["m_c"], fx["m_p"], np.cos(fx["gamma"]), np.sin(fx["gamma"]), e, mu, p_b
    )
    return bool(vpx - f_p * np.sqrt(vpy**2 + 2.0 * fx["g"] * fx["h"]) > 1e-9 * abs(vpx))


def _settle_drag(x, fx) -> tuple[np.ndarray, bool]:
    """``(x, determined)``: where the pedestrian does not slide at the fit's ``x`` the
    residual is flat in f_p for every f_p >= V_px / v_y (the throw ends where the pedestrian
    lands), so the optimiser's f_p is any point of that ray, set by the last bits of its
    arithmetic; it is replaced by the smallest, V_px / v_y (the closed form's convention),
    and ``determined`` is False."""
    if _slides(x, fx):
        return x, True
    e, mu, _ = x
    p_b = -fx["f_c"] * fx["m_c"] * fx["g"] * fx["x_l"] / fx["v_c"]
    _, vpx, vpy, _ = _launch(
        fx["v_c"], fx["m_c"], fx["m_p"], np.cos(fx["gamma"]), np.sin(fx["gamma"]), e, mu, p_b
    )
    f_stop = float(vpx / np.sqrt(vpy**2 + 2.0 * fx["g"] * fx["h"]))
    x = np.array(x, dtype=float)
    if np.isfinite(f_stop) and f_stop >= LOWER[2]:
        x[2] = f_stop
    return x, False


def _minimise(goal, fx, weights, cf: ClosedForm, start=None, grid_if_needed=False):
    """The multi-start bounded least squares of :func:`fit_throw`: ``(best, starts tried)``.

    With ``grid_if_needed`` (:func:`fit_table`) the grid of starts is tried only when the
    first start (the clipped closed form) ends where the residual is flat in f_p (no slide)
    or without converging.
    """

    def residuals(p):
        return (_lean_outputs(p, fx) - goal) * weights

    starts = [_analytic_start(cf)]
    grid = [np.array([e, mu, fp]) for e in (0.2, 0.8) for mu in (0.1, 1.0) for fp in (0.1, 0.6)]
    if start is not None:
        grid.append(
            np.clip(np.asarray(start, dtype=float), LOWER, np.where(np.isinf(UPPER), 1e6, UPPER))
        )
    best = None
    tried = 0
    if cf.inside and start is None:
        x0 = np.array([cf.restitution, cf.impulse_ratio, cf.ground_drag])
        r0 = residuals(x0)
        if float(r0 @ r0) < EXACT_SSQ / 4:  # exact inside the bounds: the global optimum
            return SimpleNamespace(x=x0, cost=0.5 * float(r0 @ r0)), 1
    for x0 in starts + grid:
        tried += 1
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
        if grid_if_needed and tried == 1 and sol.status > 0 and _slides(sol.x, fx):
            break
    return best, tried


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
    sd=None,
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
        The fixed inputs, as in :func:`pedthrow.model.throw.throw` (SI units, γ in radians).
    start : sequence of 3 floats, optional
        A starting point ``(e, μ, f_p)``. Without it the fit starts from the closed-form
        match (:func:`closed_form`, clipped to the bounds); if that is exact it is the
        answer, otherwise a grid of points is tried too and the best kept: the residual is
        flat where the slide is clipped to zero, so a single start there could stall. With
        it, that start is added to the others.
    sd : sequence of 3 floats, optional
        Standard deviations of the targets (m/s, deg, m), each > 0; each residual is divided
        by its own (None in a slot: 1). Default: unweighted, the paper's mixed units.
        ``sd=(1, 180/π, 1)`` is the angle residual in radians.

    Returns
    -------
    FitResult

    Notes
    -----
    The slide is clipped at zero (the ground impact cannot reverse the pedestrian), so
    the unphysical second root of the unclipped slide formula, at ``f_p > V_px / v_y``,
    does not exist in this model and cannot be returned.
    """
    targets = _check_targets(launch_speed, launch_angle_deg, throw_distance)
    sds = _check_sd(sd)
    weights = 1.0 / np.array(sds)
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
    cf = _closed_form(targets, fx)

    best, tried = _minimise(goal, fx, weights, cf, start)
    x, determined = _settle_drag(_snap_to_bounds(best.x), fx)
    e, mu, f_p = (float(v) for v in x)
    lower_on, upper_on = _on_bounds(x)
    active = _bound_texts(lower_on, upper_on)
    mu_max = float(max_energy_impulse_ratio(fx["gamma"], e))
    if mu > mu_max + 1e-9:
        raise ParameterError(
            "impulse_ratio",
            mu,
            f"[0, {mu_max:.4g}]",
            "the best fit needs a contact that creates energy: these targets are outside the model",
        )
    res = throw(*_args(x, fx))  # the checked model, run once at the optimum
    resid = _outputs(res) - goal
    ssq = float((resid * weights) @ (resid * weights))
    on_bound = lower_on | upper_on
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
        starts=tried,
        sd=sds,
        sensitivity=_sensitivity(
            x.copy(), fx, weights, ~(on_bound | [False, False, not determined])
        ),
        closed_form=cf,
        ground_drag_determined=determined,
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
    what an unreachable target would need (``physical`` is then False). ``lower`` must lie
    in (-1, 1) (``1 + e > 0`` keeps the normal impulse positive), ``throw_distance`` (m) be
    > 0; the other inputs as in :func:`fit_throw`, with ``impulse_ratio`` >= 0 and
    ``ground_drag`` > 0.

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


def round_trip(speeds, *, restitution, impulse_ratio, ground_drag, **fixed):
    """Self-check of the fit: run the model forward from known ``e, μ, f_p``, then fit back.

    ``speeds`` in m/s; ``fixed`` as the keyword arguments of :func:`fit_throw`
    (without ``vehicle_speed``). Returns a DataFrame with the model's launch speed, angle
    and throw distance, the fitted parameters and their errors. This checks the method,
    not the paper.

    Where the pedestrian does not slide, f_p is not determined (``ground_drag_determined``
    False): every f_p from ``V_px / v_y`` up gives the same throw, and the fit reports that
    smallest one (:class:`FitResult`). Its error then counts only by how far it lies above
    the f_p the model was run with (which it cannot, where the round trip works): below it
    is the same throw.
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
            fixed.get("contact_decel"),  # the fit below is given it too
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
                "ground_drag_determined": fit.ground_drag_determined,
                "max_abs_error": max(
                    abs(fit.restitution - restitution),
                    abs(fit.impulse_ratio - impulse_ratio),
                    abs(fit.ground_drag - ground_drag)
                    if fit.ground_drag_determined
                    else max(fit.ground_drag - ground_drag, 0.0),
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
    ``contact_time`` (s, >= 0) the contact distance grows with speed, ``x_L = v_c t_0``; otherwise
    ``contact_distance`` is used at every speed. Returns a DataFrame with ``speed_kmh``,
    ``target_distance``, ``restitution`` (NaN where unreachable), ``physical``,
    ``contact_distance``, ``ke_loss_percent``, ``throw_distance``, ``launch_angle_deg``.
    """
    import pandas as pd

    if contact_time is not None:
        check("contact_time", contact_time, 0, unit="s")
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


def _batch_fit(targets, fx, sds) -> dict:
    """Vectorised :func:`fit_throw` over m cases (the engine of :func:`fit_table`).

    ``targets``, ``sds``: (m, 3) arrays; ``fx``: dict of (m,) arrays. Cases whose closed form
    is inside the bounds and exact are done at once; the others are fitted together as one
    block-diagonal least-squares problem (``jac_sparsity``, so each Jacobian costs three model
    runs whatever m), from the clipped closed form and the same grid of starts as
    :func:`fit_throw`, each case keeping its best. Returns arrays ``x`` (m, 3), ``cost``,
    ``closed_form`` (m, 3), ``reasons`` (list of lists), ``exact_start`` (bool) and ``starts``.
    """

    weights = 1.0 / sds
    with np.errstate(all="ignore"):
        e, mu, f_p, reasons = _closed_form_arrays(targets[:, 0], targets[:, 1], targets[:, 2], fx)
    inside = np.array([not r for r in reasons])
    x0 = np.column_stack(
        [
            np.clip(e, 0.0, 1.0),
            np.where(np.isfinite(mu), np.maximum(mu, 0.0), 1.0),
            np.where(np.isfinite(f_p), np.maximum(f_p, LOWER[2]), 1.0),
        ]
    )

    def wres(x, sub, tg, w):
        with np.errstate(all="ignore"):
            return (_lean_outputs(tuple(x.T), sub) - tg) * w

    r0 = wres(x0, fx, targets, weights)
    cost = 0.5 * (r0**2).sum(axis=1)
    exact = inside & (2 * cost < EXACT_SSQ / 4)
    best, best_cost = x0.copy(), np.where(exact, cost, np.inf)
    starts = np.where(exact, 1, 0)
    return {
        "x": best,
        "cost": best_cost,
        "closed_form": np.column_stack([e, mu, f_p]),
        "reasons": reasons,
        "exact_start": exact,
        "starts": starts,
    }


def _batch_sensitivity(x, fx, weights, free) -> np.ndarray:
    """:func:`_sensitivity` for m cases at once: (m, 3, 3)."""
    m = len(x)
    jac = np.empty((m, 3, 3))
    for k in range(3):
        h = 1e-6 * np.maximum(1.0, np.abs(x[:, k]))
        up, dn = x.copy(), x.copy()
        up[:, k] += h
        dn[:, k] -= h
        with np.errstate(all="ignore"):
            jac[:, :, k] = (_lean_outputs(tuple(up.T), fx) - _lean_outputs(tuple(dn.T), fx)) / (
                2 * h[:, None]
            )
    out = np.zeros((m, 3, 3))
    # one case at a time, block by block (_solve_sensitivity), so that a derivative zero by
    # construction is an exact zero whatever the BLAS kernel (a stacked solve of the full
    # normal equations gives its round-off, with a kernel-dependent sign)
    for i in range(m):
        out[i] = _solve_sensitivity(jac[i], np.asarray(weights[i], dtype=float), free[i])
    return out


def _ratio(mu, mu_c) -> float:
    """μ/μ_c; inf for μ > 0 against μ_c = 0 (e.g. a vertical front), NaN for 0/0."""
    if mu_c:
        return mu / mu_c
    return np.inf if mu > 0 else np.nan


def _outputs_arrays(r) -> np.ndarray:
    return np.column_stack(
        [
            np.asarray(r.launch_speed, dtype=float),
            np.degrees(np.asarray(r.launch_angle, dtype=float)),
            np.asarray(r.throw_distance, dtype=float),
        ]
    )


SENSITIVITY_COLUMNS = tuple(
    f"d_{p}_d_{t}" for p in PARAMETERS for t in ("launch_speed", "launch_angle", "throw_distance")
)
TABLE_COLUMNS = (
    "run_id",
    "source_tool",
    "vehicle",
    "pedestrian",
    "speed_kmh",
    "status",
    "restitution",
    "impulse_ratio",
    "ground_drag",
    "critical_impulse_ratio",
    "mu_over_mu_c",
    "ke_loss",
    "ke_loss_percent",
    "projection",
    "model_launch_speed_m_per_s",
    "model_launch_angle_deg",
    "model_throw_distance_m",
    "residual_launch_speed_m_per_s",
    "residual_launch_angle_deg",
    "residual_throw_distance_m",
    "residual_ssq",
    "exact",
    "active_bounds",
    "closed_form_restitution",
    "closed_form_impulse_ratio",
    "closed_form_ground_drag",
    *SENSITIVITY_COLUMNS,
    "momentum_residual_N_s",
    "momentum_residual_relative",
    "assumed",
    "flags",
)
"""Columns of :func:`fit_table` (units: ke_loss J, ke_loss_percent %, sensitivities per m/s,
per deg and per m of the target, momentum residual N·s)."""


def _empty_table(table, num: dict) -> dict:
    """:data:`TABLE_COLUMNS` for every run of a resolved table: the run's identity, speed,
    projection, assumptions and "missing: ..." status; the fit's columns empty."""
    from pedthrow.analysis.runs import projection_type

    n = len(table)
    text_columns = ("run_id", "source_tool", "vehicle", "pedestrian", "status", "projection")
    text_columns += ("active_bounds", "assumed", "flags")
    out = {
        k: np.full(n, "", dtype=object) if k in text_columns else np.full(n, np.nan)
        for k in TABLE_COLUMNS
    }
    for k in ("run_id", "source_tool", "vehicle", "pedestrian", "assumed"):
        out[k] = table[k].to_numpy().astype(object)
    out["speed_kmh"] = num["speed_kmh"]
    out["projection"] = projection_type(
        num["launch_height"], num["bonnet_edge_height"], num["impact_angle"]
    )
    out["exact"] = np.zeros(n, dtype=bool)
    missing = table["missing"].to_numpy().astype(object)
    out["status"] = np.where(missing != "", "missing: " + missing.astype(str), "").astype(object)
    return out


def _check_contact(num: dict, flags: list) -> None:
    """Flag each run whose contact distance and contact time disagree (x_L vs v_c t_0)."""
    x_given, t_given = num["contact_distance_m"], num["contact_time_s"]
    with np.errstate(invalid="ignore"):
        xt = num["vehicle_speed"] * t_given
        differs = np.abs(xt - x_given) > 0.05 * np.maximum(x_given, 1e-9)
    for i in np.flatnonzero(differs & ~np.isnan(x_given) & ~np.isnan(t_given)):
        flags[i].append(
            f"contact_distance_m {x_given[i]:g} m used; v_c t_0 = {xt[i]:.3g} m "
            "differs by more than 5 %"
        )


def _check_momentum(num: dict, lacks, out: dict, flags: list, tolerance: float) -> None:
    """Each run's own x-momentum residual ``m_c (v_c − v_c') + P_B − m_p V_px`` where it gives
    its vehicle speed at separation (into ``out``), flagged above ``tolerance`` × m_p V_px."""
    v_sep = num["vehicle_speed_at_separation_m_per_s"]
    has_p = ~np.isnan(v_sep) & ~lacks
    if not has_p.any():
        return
    t_given = num["contact_time_s"]
    with np.errstate(invalid="ignore", divide="ignore"):
        t_0 = np.where(np.isnan(t_given), num["contact_distance"] / num["vehicle_speed"], t_given)
        p_b = -num["contact_decel"] * num["vehicle_mass"] * GRAVITY * t_0
        p_px = (
            num["pedestrian_mass"]
            * num["launch_speed_m_per_s"]
            * np.cos(np.radians(num["launch_angle_deg"]))
        )
        res_p = num["vehicle_mass"] * (num["vehicle_speed"] - v_sep) + p_b - p_px
        rel = res_p / p_px
    out["momentum_residual_N_s"] = np.where(has_p, res_p, np.nan)
    out["momentum_residual_relative"] = np.where(has_p, rel, np.nan)
    for i in np.flatnonzero(has_p & (np.abs(res_p) > tolerance * np.abs(p_px))):
        flags[i].append(
            f"x-momentum of the run not conserved: m_c(v_c - v_c') + P_B - m_p V_px = "
            f"{res_p[i]:.4g} N s ({100 * res_p[i] / p_px[i]:.3g} % of m_p V_px)"
        )


def _fixed_arrays(num: dict, idx) -> dict:
    """The inputs a fit holds fixed, as arrays over the rows ``idx`` (SI)."""
    return dict(
        v_c=num["vehicle_speed"][idx],
        m_c=num["vehicle_mass"][idx],
        m_p=num["pedestrian_mass"][idx],
        gamma=num["impact_angle"][idx],
        h=num["launch_height"][idx],
        a_2=num["vehicle_decel"][idx],
        x_l=num["contact_distance"][idx],
        s_1=np.zeros(len(idx)),
        g=np.full(len(idx), GRAVITY),
        f_c=num["contact_decel"][idx],
    )


def _refused(fx: dict) -> dict[int, str]:
    """The cases whose fixed inputs the checked model refuses (e.g. braking that stops the
    vehicle during contact), each with the first line of the refusal."""
    m = len(fx["v_c"])
    probe = np.column_stack([np.full(m, 0.5), np.zeros(m), np.ones(m)])
    try:
        throw(*_args(tuple(probe.T), fx))
    except ValueError:
        pass
    else:
        return {}
    refused = {}
    for j in range(m):
        one = {k: v[j] for k, v in fx.items()}
        try:
            throw(*_args((0.5, 0.0, 1.0), one))
        except ValueError as exc:
            refused[j] = str(exc).splitlines()[0]
    return refused


def _fit_cases(tg, fxg, sdg):
    """The best (e, μ, f_p) of each case (:func:`_batch_fit`, then :func:`_minimise` for
    each case whose closed form is not an exact start), values within 1e-12 of a bound set
    on it; returns ``x`` (m, 3) and the batch fit's dict."""
    fit = _batch_fit(tg, fxg, sdg)
    x = fit["x"].copy()
    for j in np.flatnonzero(~fit["exact_start"]):  # the least squares, one case at a time
        one = {k: float(v[j]) for k, v in fxg.items()}
        cf = ClosedForm(*fit["closed_form"][j], not fit["reasons"][j], tuple(fit["reasons"][j]))
        best, _ = _minimise(tg[j], one, 1.0 / sdg[j], cf, grid_if_needed=True)
        x[j] = best.x
    x = _snap_to_bounds(x)
    fit["drag_determined"] = np.ones(len(x), dtype=bool)
    for j in range(len(x)):
        x[j], fit["drag_determined"][j] = _settle_drag(
            x[j], {k: float(v[j]) for k, v in fxg.items()}
        )
    return x, fit


def _snap_to_bounds(x):
    """``x`` (one case or an (m, 3) array) with each value within 1e-12 of a bound set on it:
    least_squares stays strictly inside the box, so a value that close is on the bound."""
    x = np.where(np.abs(x - LOWER) < 1e-12, LOWER, x)
    return np.where(np.abs(x - UPPER) < 1e-12, UPPER, x)


def _on_bounds(x):
    """Which parameters (of one case, or of each case of an (m, 3) array) are on their lower
    and on their upper bound (within 1e-9); the one test of :func:`fit_throw` and
    :func:`fit_table`."""
    lower_on = np.isclose(x, LOWER, rtol=0, atol=1e-9)
    upper_on = np.isfinite(UPPER) & np.isclose(
        x, np.where(np.isfinite(UPPER), UPPER, 0), rtol=0, atol=1e-9
    )
    return lower_on, upper_on


def _run_optima(x, fxg, creates):
    """The checked model at every optimum; returns the result and each refused case's reason.

    A case whose fit would create energy (``creates``) is run at μ = 0 only to keep the
    others' arrays; one the checks refuse is found case by case and run at the probe
    (0.5, 0, 1) that passed them.
    """
    x_run = x.copy()
    x_run[creates, 1] = 0.0
    failed: dict[int, str] = {}
    try:
        res = throw(*_args(tuple(x_run.T), fxg))
    except ValueError:
        for j in range(len(x_run)):
            try:
                throw(*_args(tuple(x_run[j]), {k: v[j] for k, v in fxg.items()}))
            except ValueError as exc:
                failed[j] = str(exc).splitlines()[0]
                x_run[j] = (0.5, 0.0, 1.0)  # the probe passed the checks at this
        res = throw(*_args(tuple(x_run.T), fxg))
    return res, failed


def _bound_texts(lower_on_j, upper_on_j) -> list[str]:
    """E.g. ["restitution=1 (upper)"] for the parameters of one case on a bound: the
    :attr:`FitResult.active_bounds` of :func:`fit_throw` and the ``active_bounds`` of
    :func:`fit_table` (joined by "; ", as :meth:`FitResult.row` joins them)."""
    return [
        f"{p}={lo:g} (lower)" if lon else f"{p}={hi:g} (upper)"
        for p, lo, hi, lon, hon in zip(
            PARAMETERS, LOWER, UPPER, lower_on_j, upper_on_j, strict=True
        )
        if lon or hon
    ]


def _fit_flags(x, mu_c, reasons, done, on, lower_on, upper_on):
    """Each done case's flags (bounds, μ > μ_c, μ_c = 0, unreachable targets) and its active
    bounds text; dicts by case index."""
    flags: dict[int, list[str]] = {int(j): [] for j in np.flatnonzero(done)}
    active: dict[int, str] = {}
    d = np.flatnonzero(done)
    for j in d[on[d].any(axis=1)]:
        texts = _bound_texts(lower_on[j], upper_on[j])
        flags[int(j)] += [f"on a bound: {a}" for a in texts]
        active[int(j)] = "; ".join(texts)
    above = x[:, 1] > mu_c + 1e-12
    zero_c = mu_c == 0
    for j in d:
        if above[j]:
            flags[int(j)].append(f"μ > μ_c ({x[j, 1]:.4g} > {mu_c[j]:.4g})")
        if above[j] and zero_c[j]:
            flags[int(j)].append("μ_c = 0 (a vertical front): μ/μ_c not defined")
        if reasons[j]:
            flags[int(j)] += [f"unreachable: {t}" for t in reasons[j]]
    return flags, active


def _fit_values(x, res, model, resid, ssq, sens, mu_c, closed) -> dict:
    """The numeric columns of :data:`TABLE_COLUMNS` that a fit fills, as arrays over cases."""
    m = len(x)
    zero_c = mu_c == 0
    with np.errstate(invalid="ignore", divide="ignore"):
        ratio = np.where(zero_c, np.nan, x[:, 1] / np.where(zero_c, 1.0, mu_c))
    values = {
        "restitution": x[:, 0],
        "impulse_ratio": x[:, 1],
        "ground_drag": x[:, 2],
        "critical_impulse_ratio": mu_c,
        "mu_over_mu_c": ratio,
        "ke_loss": np.asarray(res.ke_loss, dtype=float) * np.ones(m),
        "ke_loss_percent": np.asarray(res.ke_loss_percent, dtype=float) * np.ones(m),
        "model_launch_speed_m_per_s": model[:, 0],
        "model_launch_angle_deg": model[:, 1],
        "model_throw_distance_m": model[:, 2],
        "residual_launch_speed_m_per_s": resid[:, 0],
        "residual_launch_angle_deg": resid[:, 1],
        "residual_throw_distance_m": resid[:, 2],
        "residual_ssq": ssq,
        "closed_form_restitution": closed[:, 0],
        "closed_form_impulse_ratio": closed[:, 1],
        "closed_form_ground_drag": closed[:, 2],
    }
    values.update(zip(SENSITIVITY_COLUMNS, sens.reshape(m, -1).T, strict=True))
    return values


def _fit_rows(num: dict, idx, out: dict, flags: list) -> None:
    """Fit the complete rows ``idx`` and write their columns, status and flags into ``out``."""
    fx = _fixed_arrays(num, idx)
    target_cols = ["launch_speed_m_per_s", "launch_angle_deg", "throw_distance_m"]
    sd_cols = ["launch_speed_sd_m_per_s", "launch_angle_sd_deg", "throw_distance_sd_m"]
    targets = np.column_stack([num[c][idx] for c in target_cols])
    sds = np.nan_to_num(np.column_stack([num[c][idx] for c in sd_cols]), nan=1.0)
    # Rows whose fixed inputs the model refuses are reported; the rest are fitted.
    refused = _refused(fx)
    for j, why in refused.items():
        out["status"][idx[j]] = f"unfittable: {why}"
    good = np.array([j for j in range(len(idx)) if j not in refused], dtype=int)
    rows = idx[good]
    fxg = {k: v[good] for k, v in fx.items()}
    tg, sdg = targets[good], sds[good]
    x, fit = _fit_cases(tg, fxg, sdg)
    lower_on, upper_on = _on_bounds(x)
    mu_max = max_energy_impulse_ratio(fxg["gamma"], x[:, 0])
    creates = x[:, 1] > mu_max + 1e-9
    res, failed_why = _run_optima(x, fxg, creates)
    failed = np.zeros(len(good), dtype=bool)
    for j, why in failed_why.items():
        failed[j] = True
        out["status"][rows[j]] = f"unfittable: {why}"
    model = _outputs_arrays(res)
    resid = model - tg
    ssq = ((resid / sdg) ** 2).sum(axis=1)
    undetermined = np.zeros_like(lower_on)
    undetermined[:, 2] = ~fit["drag_determined"]
    sens = _batch_sensitivity(x, fxg, 1.0 / sdg, ~(lower_on | upper_on | undetermined))
    mu_c = np.asarray(res.critical_impulse_ratio, dtype=float) * np.ones(len(good))
    reasons = fit["reasons"]
    for j in np.flatnonzero(creates & ~failed):
        out["status"][rows[j]] = (
            f"unfittable: impulse_ratio={x[j, 1]:.4g} is outside the allowed range "
            f"[0, {mu_max[j]:.4g}] (the best fit needs a contact that creates energy: "
            "these targets are outside the model)"
        )
        flags[rows[j]] += [f"unreachable: {t}" for t in reasons[j]]
    done = ~creates & ~failed
    d, r = np.flatnonzero(done), rows[done]
    case_flags, active = _fit_flags(x, mu_c, reasons, done, lower_on | upper_on, lower_on, upper_on)
    for j, texts in active.items():
        out["active_bounds"][rows[j]] = texts
    for j, fl in case_flags.items():
        flags[rows[j]] += fl
        if not fit["drag_determined"][j] and not any("f_p not determined" in t for t in fl):
            flags[rows[j]].append(
                f"f_p not determined: the best fit ends without a slide, which every "
                f"f_p ≥ V_px/v_y gives; the smallest, {x[j, 2]:.4g}, is shown"
            )
    values = _fit_values(x, res, model, resid, ssq, sens, mu_c, fit["closed_form"])
    for k, v in values.items():
        out[k][r] = v[d]
    out["status"][r] = "fitted"
    out["exact"][r] = ssq[d] < EXACT_SSQ
    for j in d:
        missed = _missed_targets(resid[j], sdg[j])
        if missed:
            out["status"][rows[j]] = (
                f"not reached: the best fit misses {missed}, each by more than its sd"
            )
        if not USUAL_GROUND_DRAG[0] <= x[j, 2] <= USUAL_GROUND_DRAG[1]:
            flags[rows[j]].append(
                f"f_p = {x[j, 2]:.3g} outside its usual band {USUAL_GROUND_DRAG[0]:g} to "
                f"{USUAL_GROUND_DRAG[1]:g} (the pedestrian-ground drag, Brach's fits average 0.42)"
            )


def _missed_targets(resid, sd) -> str:
    """The targets one fit misses by more than their standard deviation, e.g.
    "launch speed by -4.644 m/s (sd 1 m/s)" ("" if none)."""
    names = ("launch speed", "launch angle", "throw distance")
    return ", ".join(
        f"{name} by {r:+.4g} {unit} (sd {s:g} {unit})"
        for name, unit, r, s in zip(names, TARGET_UNITS, resid, sd, strict=True)
        if abs(r) > s
    )


def fit_table(runs, *, defaults=None, momentum_tolerance: float = 0.05):
    """Fit every run of a run table independently; report what cannot be fitted and why.

    Parameters
    ----------
    runs : pandas.DataFrame
        A run table as read by :func:`pedthrow.analysis.runs.read_runs`.
    defaults : dict, optional
        ``vehicle_decel_g`` and ``contact_distance_m`` where neither the row nor its preset
        gives them (:func:`pedthrow.analysis.runs.resolve`); each value used is named in
        ``assumed``.
    momentum_tolerance : float
        A run whose own x-momentum residual exceeds this fraction of the pedestrian's
        x-momentum ``m_p V_px`` is flagged.

    Returns
    -------
    pandas.DataFrame
        One row per run with the columns :data:`TABLE_COLUMNS`. Rows whose closed form is
        exact inside the bounds are done all at once; each other row is fitted as by
        :func:`fit_throw`, except that the grid of extra starts is tried only when the first
        start ends without a slide (where the residual is flat in f_p) or unconverged.
        ``status`` is "fitted", "not reached: ..." (fitted, but the best fit misses a target
        by more than its standard deviation, 1 m/s, 1 deg or 1 m where the row gives none:
        which targets and by how much; its values are the best fit's), "missing: ..." (a
        value that neither the row nor its preset gives) or "unfittable: ..." (the model
        cannot be fitted to the run, and why). ``flags`` (``;``-separated): a parameter on a
        bound, ``μ > μ_c``, each target the model cannot reach with physical parameters and
        why (from :func:`closed_form`), an ``f_p`` outside its usual band
        :data:`USUAL_GROUND_DRAG` (0.3 to 1.0), and where
        ``vehicle_speed_at_separation_m_per_s`` is given and the residual is large, the run's
        x-momentum residual. ``momentum_residual_N_s`` is the run's own
        ``m_c (v_c − v_c') + P_B − m_p V_px``, with ``v_c'`` its vehicle speed at separation,
        ``V_px`` its launch speed × cos(launch angle) and ``P_B = −f_c m_c g t_0`` the braking
        impulse over the run's own contact time ``contact_time_s`` (where the row gives none,
        the model's ``t_0 = x_L / v_c``); zero for a run that conserves x-momentum under that
        braking impulse; ``momentum_residual_relative`` is
        it divided by ``m_p V_px``. No value is infinite: ``mu_over_mu_c`` is NaN where
        μ_c = 0 (a vertical front; ``flags`` says so), and any other value that is not finite
        is NaN (missing). The bookkeeping is on whole columns; only the rows whose closed form
        is not an exact fit are minimised one at a time.
    """
    import pandas as pd

    from pedthrow.analysis.runs import resolve

    table = resolve(runs, defaults)
    col = {k: table[k].to_numpy() for k in table.columns}
    num = {k: col[k].astype(float) for k in table.columns if col[k].dtype != object}
    out = _empty_table(table, num)
    lacks = table["missing"].to_numpy().astype(object) != ""
    flags: list[list[str]] = [[] for _ in range(len(table))]
    _check_contact(num, flags)
    _check_momentum(num, lacks, out, flags, momentum_tolerance)
    idx = np.flatnonzero(~lacks)
    if len(idx):
        _fit_rows(num, idx, out, flags)
    out["flags"] = np.array(["; ".join(f) for f in flags], dtype=object)
    df = pd.DataFrame(out, columns=list(TABLE_COLUMNS))
    # no infinity in any output: a value that is not finite is missing (NaN, an empty cell)
    numeric = [k for k in TABLE_COLUMNS if out[k].dtype.kind == "f"]
    df[numeric] = df[numeric].where(np.isfinite(df[numeric].to_numpy()), np.nan)
    df.attrs.update(runs.attrs)
    return df
