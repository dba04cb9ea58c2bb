r"""The enhanced Han-Brach throw model (Brach 2016; Han & Brach 2001).

Phases, each in the order of the paper's Appendix A/B sheets
-------------------------------------------------------------
1. **Contact.** The vehicle covers the contact distance ``x_L`` (sheet row ``s_0``)
   at its initial speed, so contact lasts ``t_0 = x_L / v_c``; braking during that
   time gives ``P_B = -f_c m_c g t_0`` (Eq 7), with ``f_c`` the vehicle deceleration
   ``a_2`` unless given separately. The point-mass impact (:mod:`pedthrow.model.impact`)
   gives the pedestrian's launch velocity ``(V_px, V_py)`` and the vehicle's speed
   after contact ``v'_c = V_cx``.
2. **Flight.** From launch height ``h`` at ``x = x_L``, a ballistic trajectory to the
   ground: ``t_f = [V_py + √(V_py² + 2 g h)] / g``, range ``R = V_px t_f``, vertical
   landing speed ``v_y = √(V_py² + 2 g h)``.
3. **Ground impact.** The ground's frictional impulse removes ``f_p v_y`` of
   horizontal speed, and never more than all of it:
   ``v_g = max(V_px - f_p v_y, 0)``.
4. **Slide.** Uniform deceleration ``f_p g`` to rest: ``s = v_g² / (2 f_p g)``,
   ``t_s = v_g / (f_p g)``.
5. **Totals.** Throw distance ``s_p = x_L + R + s``; time to ground
   ``t_p1 = t_0 + t_f``; total pedestrian time ``t_p = t_p1 + t_s``.
6. **Vehicle to rest.** After contact the vehicle travels ``s_1`` at ``v'_c``, then
   brakes at ``a_2 g``: ``s_2 = v'_c² / (2 a_2 g)``. ``s_veh = x_L + s_1 + s_2``. The
   sheet's time to the end of uniform travel is ``t_c1 = (x_L + s_1) / v'_c`` (it uses
   the post-contact speed over the contact distance too, Appendix A row t_c1 = 0.11 s;
   ``x_L / v_c`` would print 0.10 s), and ``t_c = t_c1 + v'_c / (a_2 g)``.
7. **Rest gap.** ``d = s_veh - s_p`` (negative: the vehicle stops short of the pedestrian).

All distances are measured from the point of first contact along ``x``.
"""

from __future__ import annotations

from dataclasses import dataclass, fields

import numpy as np

from pedthrow.model._validate import ParameterError, check
from pedthrow.model.impact import (
    GRAVITY,
    ImpactResult,
    _at_first,
    _impact,
    _launch,
    _normal_impulse,
    check_energy,
    check_impact_inputs,
    check_representable,
)

__all__ = [
    "VEHICLE_CONVENTIONS",
    "ThrowResult",
    "contact_distance_from_braking_impulse",
    "throw",
    "trajectory",
    "vehicle_path",
    "vehicle_speed_after",
]


@dataclass(frozen=True)
class ThrowResult:
    """Every row of the Appendix A/B sheets, as arrays in SI units.

    Attributes (sheet symbol in brackets)
    -------------------------------------
    impact : ImpactResult
        The contact phase.
    contact_time : t_0, s.   contact_distance : s_0 = x_L, m.
    vehicle_speed_after : v'_c0, m/s.
    launch_speed : V_p0, m/s.   launch_angle : θ, rad.
    flight_time : t_f, s (launch to ground).   range : R, m.
    landing_vertical_speed : v_y, m/s.   ground_speed_after_landing : v_g, m/s.
    slide_distance : s, m.   slide_time : t_s, s.
    throw_distance : s_p, m.   time_to_ground : t_p1 = t_0 + t_f, s.
    pedestrian_time : t_p, s.
    uniform_distance : s_1, m.   vehicle_contact_time : t_c1, s.
    vehicle_braking_distance : s_2, m.   vehicle_travel : s_veh, m.
    braking_impulse : P_B, N·s.   vehicle_time : t_c, s.   rest_gap : d, m.
    launch_height : h, m.   ke_loss : Eq 5, J.   ke_loss_percent : %.
    critical_impulse_ratio : μ_c.
    vehicle_decel : a_2.   ground_drag : f_p.   gravity : g, m/s².
    road_grade : φ, rad (positive uphill in the direction of travel; 0 on the sheets).
    """

    impact: ImpactResult
    contact_time: np.ndarray
    contact_distance: np.ndarray
    vehicle_speed_after: np.ndarray
    launch_speed: np.ndarray
    launch_angle: np.ndarray
    launch_height: np.ndarray
    flight_time: np.ndarray
    range: np.ndarray
    landing_vertical_speed: np.ndarray
    ground_speed_after_landing: np.ndarray
    slide_distance: np.ndarray
    slide_time: np.ndarray
    throw_distance: np.ndarray
    time_to_ground: np.ndarray
    pedestrian_time: np.ndarray
    uniform_distance: np.ndarray
    vehicle_contact_time: np.ndarray
    vehicle_braking_distance: np.ndarray
    vehicle_travel: np.ndarray
    braking_impulse: np.ndarray
    vehicle_time: np.ndarray
    rest_gap: np.ndarray
    ke_loss: np.ndarray
    ke_loss_percent: np.ndarray
    critical_impulse_ratio: np.ndarray
    vehicle_decel: np.ndarray
    ground_drag: np.ndarray
    gravity: np.ndarray
    road_grade: np.ndarray

    @property
    def launch_angle_deg(self) -> np.ndarray:
        """Launch angle θ in degrees."""
        return np.degrees(self.launch_angle)

    def as_dict(self) -> dict[str, np.ndarray]:
        """Array fields (not the nested impact) as a plain dict."""
        return {f.name: getattr(self, f.name) for f in fields(self) if f.name != "impact"}


def _flight_and_slide(vpx, vpy, f_p, h, g, phi=0.0):
    """Phases 2-4: ``(v_y, t_f, R, v_g, s, t_s)`` from the launch velocity (unchecked).

    On a road of grade ``φ`` (radians, positive uphill in the direction of travel) the
    frame is the road's: ``x`` along it, ``y`` normal to it, so gravity has the parts
    ``-g sin φ`` along and ``-g cos φ`` normal to the road. Flight from ``y = h``:
    ``v_y = √(V_py² + 2 g cos φ h)``, ``t_f = (V_py + v_y) / (g cos φ)``,
    ``R = V_px t_f - ½ g sin φ t_f²`` (along the road); the ground impact removes
    ``f_p v_y`` of the along-road speed ``V_px - g sin φ t_f`` (never more than all of it);
    the slide decelerates at ``g (f_p cos φ + sin φ)``. ``φ = 0`` gives the paper's sheets
    exactly (the same floating-point operations).
    """
    c, s_phi = np.cos(phi), np.sin(phi)
    g_n = g * c
    v_y = np.sqrt(vpy**2 + 2.0 * g_n * h)
    t_f = (vpy + v_y) / g_n
    along = vpx - (g * s_phi) * t_f
    v_g = np.maximum(along - f_p * v_y, 0.0)
    f_eff = f_p * c + s_phi  # f_p exactly when φ = 0
    rng = vpx * t_f - (0.5 * g * s_phi) * t_f**2
    return v_y, t_f, rng, v_g, v_g**2 / (2.0 * f_eff * g), v_g / (f_eff * g)


def _throw_distance(
    v_c,
    m_c,
    m_p,
    cos_g,
    sin_g,
    e,
    mu,
    f_p,
    h,
    x_l,
    g,
    f_c,
    phi=0.0,
    *,
    vehicle_convention="momentum",
):
    """Lean kernel for sweeps: ``(s_p, P_n, v'_c0)`` without the full sheet (unchecked).

    Takes ``cos γ`` and ``sin γ`` (computed once per sweep) instead of ``γ``; ``phi`` is
    the road grade, radians; ``v'_c0`` under ``vehicle_convention`` (see
    :func:`vehicle_speed_after`).
    """
    p_b = -f_c * m_c * g * x_l / v_c
    p_n, vpx, vpy, vcx = _launch(v_c, m_c, m_p, cos_g, sin_g, e, mu, p_b)
    if vehicle_convention == "sheet":
        vcx = _sheet_vehicle_speed(v_c, m_c, m_p, cos_g, sin_g, e, mu, p_b)
    _, _, rng, _, s, _ = _flight_and_slide(vpx, vpy, f_p, h, g, phi)
    return x_l + rng + s, p_n, vcx


def _same_everywhere(fn, x, shape) -> np.ndarray:
    """``fn(x)`` as a sweep computes it, over every element of ``shape`` (a transcendental
    function may round differently on a scalar than on an array); a single value when
    every element has the same one."""
    if np.ndim(x):
        return fn(x)
    y = fn(np.full(shape if shape else (1,), x))
    return np.asarray(y.flat[0]) if (y == y.flat[0]).all() else y


def _throw_distance_equation(m_c, m_p, cos_g, sin_g, e, mu, f_p, h, x_l, g, f_c, phi, target,
                             *, fraction=False):  # fmt: skip
    """The throw-distance equation ``s_p(v_c) - target = 0`` of a sweep, for a root finder:
    ``(f, args)`` with ``f(v_c, *args)`` equal, to the bit, to ``_throw_distance(v_c, m_c,
    ..., phi)[0] - target`` (the same floating-point operations on the same values).

    What does not depend on ``v_c`` is computed once here (``m̄``, ``1 + e``, the launch
    direction ``n + μ t``, ``2 g h cos φ``, ``2 f_eff g``, ``cos φ`` and ``sin φ``), an input
    that is the same for every sample stays a scalar, and ``f`` works in place: per
    evaluation it does about 26 array operations where the full kernel does about 45. In
    ``fraction`` mode ``mu`` holds ``k``, and ``μ = k μ_c(v_c)`` is formed per evaluation as
    :func:`pedthrow.analysis.reconstruct._mu_from_fraction` forms it.
    """
    a = [np.asarray(x, dtype=float) for x in (m_c, m_p, cos_g, sin_g, e, mu, f_p, h, x_l)]
    m_c, m_p, c, s, e, mu, f_p, h, x_l = a
    g, f_c, phi, target = (np.asarray(x, dtype=float) for x in (g, f_c, phi, target))
    shape = np.broadcast_shapes(*(np.shape(x) for x in (*a, g, f_c, phi, target)))
    c_phi = _same_everywhere(np.cos, phi, shape)
    s_phi = _same_everywhere(np.sin, phi, shape)
    g_n = g * c_phi
    nb = -f_c * m_c * g * x_l  # P_B v_c
    braking = bool(np.ndim(nb) or nb != 0.0)  # P_B = ±0 adds nothing to (1 + e) v_c > 0
    head = (1.0 + e, m_c * m_p / (m_c + m_p), c, m_c, m_p, nb)
    tail = (
        2.0 * g_n * h,
        g_n,
        g * s_phi,
        f_p,
        0.5 * g * s_phi,
        2.0 * (f_p * c_phi + s_phi) * g,
        x_l,
        target,
    )
    if fraction:
        ndv = -f_c * g * x_l  # ΔV_B v_c
        braking = braking or bool(np.ndim(ndv) or ndv != 0.0)
        mid = (mu * (s / c), s, ndv)
        return (_equation_fraction if braking else _equation_fraction_free), (*head, *mid, *tail)
    mid = (c + mu * s, s - mu * c)
    return (_equation if braking else _equation_free), (*head, *mid, *tail)


def _launch_and_land(v, q, m_p, ax, ay, k1, g_n, gs, f_p, hgs, k2, x_l, target):
    """From ``q = m̄ ((1 + e) v_c + P_B / m_c)`` (in place, consumed): ``s_p - target``
    (:func:`_launch`, then :func:`_flight_and_slide`, operation for operation)."""
    vpx = q * ax
    vpx /= m_p
    vpy = q
    vpy *= ay
    vpy /= m_p
    v_y = vpy * vpy
    v_y += k1
    np.sqrt(v_y, out=v_y)
    t_f = vpy
    t_f += v_y
    t_f /= g_n
    v_g = gs * t_f
    np.subtract(vpx, v_g, out=v_g)
    v_y *= f_p
    v_g -= v_y
    np.maximum(v_g, 0.0, out=v_g)
    vpx *= t_f  # the range R
    t_f *= t_f
    t_f *= hgs
    vpx -= t_f
    v_g *= v_g
    v_g /= k2  # the slide s
    vpx += x_l
    vpx += v_g
    vpx -= target
    return vpx


def _equation(v, ope, mbar, c, m_c, m_p, nb, ax, ay, *rest):
    q = ope * v
    pb = nb / v
    pb /= m_c
    q += pb
    q *= mbar
    q *= c
    return _launch_and_land(v, q, m_p, ax, ay, *rest)


def _equation_free(v, ope, mbar, c, m_c, m_p, nb, ax, ay, *rest):
    q = ope * v
    q *= mbar
    q *= c
    return _launch_and_land(v, q, m_p, ax, ay, *rest)


def _equation_fraction(v, ope, mbar, c, m_c, m_p, nb, ks, s, ndv, *rest):
    """:func:`_equation` with ``μ = k μ_c(v_c)`` formed at ``v``."""
    dv = ndv / v
    mu = v + dv
    mu *= ks
    mu /= ope * v + dv  # μ = k μ_c(v_c)
    return _equation(v, ope, mbar, c, m_c, m_p, nb, *_direction(mu, c, s), *rest)


def _equation_fraction_free(v, ope, mbar, c, m_c, m_p, nb, ks, s, ndv, *rest):
    """:func:`_equation_free` with ``μ = k μ_c(v_c)`` formed at ``v`` (no braking)."""
    mu = ks * v
    mu /= ope * v  # μ = k μ_c(v_c)
    return _equation_free(v, ope, mbar, c, m_c, m_p, nb, *_direction(mu, c, s), *rest)


def _direction(mu, c, s):
    """The launch direction ``n + μ t`` as ``(c + μ s, s - μ c)``, in place on ``mu``."""
    ax, ay = mu * s, mu * c
    ax += c
    np.subtract(s, ay, out=ay)
    return ax, ay


def _throw(
    v_c,
    m_c,
    m_p,
    gamma,
    e,
    mu,
    f_p,
    h,
    a_2,
    x_l,
    s_1,
    g,
    f_c,
    phi=0.0,
    *,
    vehicle_convention="momentum",
) -> ThrowResult:
    """Unchecked kernel of :func:`throw` (broadcasting arrays); ``phi`` road grade, rad."""
    t_0 = x_l / v_c
    p_b = -f_c * m_c * g * t_0
    imp = _impact(v_c, m_c, m_p, gamma, e, mu, p_b)
    vpx = imp.pedestrian_vx
    vcx = _vehicle_speed_after(imp, v_c, m_c, m_p, gamma, e, mu, p_b, vehicle_convention)
    v_y, t_f, rng, v_g, s, t_s = _flight_and_slide(vpx, imp.pedestrian_vy, f_p, h, g, phi)
    s_p = x_l + rng + s
    t_p1 = t_0 + t_f
    t_c1 = (x_l + s_1) / vcx
    a_eff = a_2 * np.cos(phi) + np.sin(phi)  # a_2 exactly when φ = 0
    s_2 = vcx**2 / (2.0 * a_eff * g)
    s_veh = x_l + s_1 + s_2
    t_c = t_c1 + vcx / (a_eff * g)
    shape = np.broadcast_shapes(np.shape(rng), np.shape(s_veh))

    def full(x):  # every field has the case's shape (read-only views, no copies)
        return np.broadcast_to(np.asarray(x, dtype=float), shape)

    return ThrowResult(
        impact=imp,
        contact_time=full(t_0),
        contact_distance=full(x_l),
        vehicle_speed_after=full(vcx),
        launch_speed=full(imp.launch_speed),
        launch_angle=full(imp.launch_angle),
        launch_height=full(h),
        flight_time=full(t_f),
        range=full(rng),
        landing_vertical_speed=full(v_y),
        ground_speed_after_landing=full(v_g),
        slide_distance=full(s),
        slide_time=full(t_s),
        throw_distance=full(s_p),
        time_to_ground=full(t_p1),
        pedestrian_time=full(t_p1 + t_s),
        uniform_distance=full(s_1),
        vehicle_contact_time=full(t_c1),
        vehicle_braking_distance=full(s_2),
        vehicle_travel=full(s_veh),
        braking_impulse=full(p_b),
        vehicle_time=full(t_c),
        rest_gap=full(s_veh - s_p),
        ke_loss=full(imp.ke_loss),
        ke_loss_percent=full(imp.ke_loss_percent),
        critical_impulse_ratio=full(imp.critical_impulse_ratio),
        vehicle_decel=full(a_2),
        ground_drag=full(f_p),
        gravity=full(g),
        road_grade=full(phi),
    )


VEHICLE_CONVENTIONS = ("momentum", "sheet")


def check_vehicle_convention(vehicle_convention) -> str:
    """Return ``vehicle_convention`` if it is one of :data:`VEHICLE_CONVENTIONS`, else raise."""
    if vehicle_convention not in VEHICLE_CONVENTIONS:
        raise ParameterError(
            "vehicle_convention",
            vehicle_convention,
            " or ".join(repr(c) for c in VEHICLE_CONVENTIONS),
        )
    return vehicle_convention


def _sheet_vehicle_speed(v_c, m_c, m_p, c, s, e, mu, p_b):
    """The sheet's ``v'_c0 = V_cx(P_B = 0) + P_B/(m_c + m_p)`` from ``cos γ, sin γ`` (unchecked)."""
    free = _normal_impulse(v_c, m_c, m_p, c, e, 0.0)  # P_n of the braking-free impact
    return v_c - free * (c + mu * s) / m_c + p_b / (m_c + m_p)


def _vehicle_speed_after(imp, v_c, m_c, m_p, gamma, e, mu, p_b, vehicle_convention):
    """``v'_c0`` under a vehicle convention (unchecked; see :func:`throw`)."""
    if vehicle_convention == "momentum":
        return imp.vehicle_vx
    return _sheet_vehicle_speed(v_c, m_c, m_p, np.cos(gamma), np.sin(gamma), e, mu, p_b)


def vehicle_speed_after(
    vehicle_speed,
    vehicle_mass,
    pedestrian_mass,
    impact_angle,
    restitution,
    impulse_ratio,
    braking_impulse=0.0,
    vehicle_convention="momentum",
):
    r"""Vehicle speed after contact ``v'_c0``, m/s, under either vehicle convention.

    ``"momentum"`` (the default, and pedthrow's model): the impact's ``V_cx`` with the
    braking impulse in the impact, which satisfies the x-momentum balance
    ``m_c v'_c0 = m_c v_c + P_B - m_p V_px``.

    ``"sheet"``: ``v'_c0 = V_cx(P_B = 0) + P_B / (m_c + m_p)``, the braking-free impact
    result with the braking impulse then shared over the combined mass. This is an
    **inference** from the numbers of Brach's Appendix A (the paper does not print the
    sheet's formula): it reproduces the printed 9.95 m/s and, with it, ``s_2``, ``s_veh``,
    ``d`` and ``t_c``; without braking (Appendix B) the two conventions coincide. It is not
    momentum-consistent: it exceeds the momentum result by

    .. math:: v'_{sheet} - v'_{momentum} = -\frac{P_B\,m_p}{m_c (m_c + m_p)}
              [1 - \cos\gamma(\cos\gamma + \mu \sin\gamma)],

    positive (the sheet's vehicle too fast) for ``μ < tan γ``, as in Appendix A (+0.019 m/s),
    and zero for a vertical front (``γ = 0``). The pedestrian's launch is the same in both.

    Arguments as in :func:`pedthrow.model.impact.impact` (SI units, ``impact_angle`` in radians,
    ``braking_impulse`` <= 0 in N·s); ``vehicle_convention`` is ``"momentum"`` or ``"sheet"``.
    """
    conv = check_vehicle_convention(vehicle_convention)
    v_c, m_c, m_p, gamma, e, mu = check_impact_inputs(
        vehicle_speed, vehicle_mass, pedestrian_mass, impact_angle, restitution, impulse_ratio
    )
    p_b = check("braking_impulse", braking_impulse, upper=0, unit="N·s")
    imp = _impact(v_c, m_c, m_p, gamma, e, mu, p_b)
    check_representable(imp, gamma, e, mu)
    return _vehicle_speed_after(imp, v_c, m_c, m_p, gamma, e, mu, p_b, conv)


def check_throw_inputs(
    ground_drag,
    launch_height,
    vehicle_decel,
    contact_distance,
    uniform_distance,
    gravity,
    contact_decel,
):
    """Range-check the throw-phase inputs; return them as float arrays."""
    f_p = check("ground_drag", ground_drag, 0, lower_closed=False)
    h = check("launch_height", launch_height, 0, unit="m")
    a_2 = check("vehicle_decel", vehicle_decel, 0, lower_closed=False, unit="g")
    x_l = check("contact_distance", contact_distance, 0, unit="m")
    s_1 = check("uniform_distance", uniform_distance, 0, unit="m")
    g = check("gravity", gravity, 0, lower_closed=False, unit="m/s²")
    f_c = a_2 if contact_decel is None else check("contact_decel", contact_decel, 0, unit="g")
    return f_p, h, a_2, x_l, s_1, g, f_c


def throw(
    vehicle_speed,
    vehicle_mass,
    pedestrian_mass,
    impact_angle,
    restitution,
    impulse_ratio,
    ground_drag,
    launch_height,
    vehicle_decel,
    contact_distance=0.0,
    uniform_distance=0.0,
    gravity=GRAVITY,
    contact_decel=None,
    vehicle_convention="momentum",
    road_grade=0.0,
) -> ThrowResult:
    """Run the enhanced Han-Brach throw model: contact, flight, ground impact, slide, vehicle path.

    All arguments broadcast against each other, so a sweep is one call.

    Parameters
    ----------
    vehicle_speed : array_like
        ``v_c``, vehicle speed at first contact, m/s, > 0.
    vehicle_mass, pedestrian_mass : array_like
        ``m_c``, ``m_p``, kg, > 0.
    impact_angle : array_like
        ``γ``, launch-surface slope from the vertical, radians, in [0, π/2).
    restitution : array_like
        ``e``, in [0, 1].
    impulse_ratio : array_like
        ``μ = f_pc``, >= 0.
    ground_drag : array_like
        ``f_p``, pedestrian-ground drag coefficient, > 0.
    launch_height : array_like
        ``h``, height of the pedestrian's cg at launch, m, >= 0.
    vehicle_decel : array_like
        ``a_2``, vehicle deceleration after contact, in g, > 0.
    contact_distance : array_like, optional
        ``x_L`` (``s_0``), vehicle travel during contact, m, >= 0. Default 0.
    uniform_distance : array_like, optional
        ``s_1``, vehicle travel at uniform speed after contact, m, >= 0. Default 0.
    gravity : array_like, optional
        ``g``, m/s², > 0. Default 9.81.
    contact_decel : array_like, optional
        ``f_c`` of Eq 7, braking during contact, in g, >= 0. Default: ``vehicle_decel``,
        as in the paper's sheets. 0 switches braking during contact off.
    vehicle_convention : {"momentum", "sheet"}, optional
        How the vehicle's speed after contact ``v'_c0`` is computed (and with it ``s_2``,
        ``s_veh``, ``t_c1``, ``t_c`` and ``d``); see :func:`vehicle_speed_after`.
        ``"momentum"`` (default): the impact's momentum-consistent ``V_cx``. ``"sheet"``:
        the convention inferred from Appendix A's numbers. The pedestrian rows do not change.
    road_grade : array_like, optional
        ``φ``, road grade, radians, positive uphill in the direction of travel, in
        [-π/6, π/6]. Default 0 (the sheets' φ row). The frame turns with the road: the
        launch height ``h`` is normal to it and every distance is measured along it.
        Gravity's along-road part ``g sin φ`` acts in the flight and the slide (see
        ``_flight_and_slide``), and the vehicle brakes at ``(a_2 cos φ + sin φ) g``:
        ``a_2`` and ``f_p`` are then friction (drag) coefficients on the road surface. The
        contact phase is not changed (over ``t_0`` of about 0.1 s gravity's along-road
        impulse is neglected, as in the point-mass impact). Both effective decelerations
        must stay positive (on a steep downhill nothing would stop).

    Returns
    -------
    ThrowResult

    Raises
    ------
    ParameterError
        (a ``ValueError``) for any input out of range, NaN or infinite, and for
        combinations the model cannot represent (see :func:`pedthrow.model.impact.impact`;
        also a vehicle brought to a stop during contact).
    """
    v_c, m_c, m_p, gamma, e, mu = check_impact_inputs(
        vehicle_speed, vehicle_mass, pedestrian_mass, impact_angle, restitution, impulse_ratio
    )
    f_p, h, a_2, x_l, s_1, g, f_c = check_throw_inputs(
        ground_drag,
        launch_height,
        vehicle_decel,
        contact_distance,
        uniform_distance,
        gravity,
        contact_decel,
    )
    check_energy(gamma, e, mu)  # first: a huge μ would overflow below and blame x_L
    conv = check_vehicle_convention(vehicle_convention)
    phi = check("road_grade", road_grade, -np.pi / 6, np.pi / 6, unit="rad")
    for name, coeff in (("ground_drag", f_p), ("vehicle_decel", a_2)):
        sliding_on = coeff * np.cos(phi) + np.sin(phi) <= 0
        if np.any(sliding_on):
            raise ParameterError(
                "road_grade",
                _at_first(phi, sliding_on),
                f"(-atan({name}), π/6] rad",
                f"on this downhill grade {name} cannot bring the motion to rest",
            )
    res = _throw(
        v_c, m_c, m_p, gamma, e, mu, f_p, h, a_2, x_l, s_1, g, f_c, phi, vehicle_convention=conv
    )
    stopped = (res.impact.normal_impulse <= 0) | (res.vehicle_speed_after <= 0)
    if np.any(stopped):
        raise ParameterError(
            "contact_distance",
            _at_first(x_l, stopped),
            "[0, the distance the vehicle covers before braking during contact stops it)",
            "with this speed and contact_decel the vehicle would stop during contact",
        )
    check_representable(res.impact, gamma, e, mu)
    return res


def _scalar(result: ThrowResult, name: str, needs: str = "trajectory") -> float:
    value = np.asarray(getattr(result, name))
    if value.size != 1:
        raise ValueError(f"{needs} needs a single case; {name} has shape {value.shape}")
    return float(value.reshape(()))


def _grade(result: ThrowResult, needs: str) -> float:
    """``φ`` of a single case, rad (0 for a result that does not carry one)."""
    value = getattr(result, "road_grade", None)
    return 0.0 if value is None else _scalar(result, "road_grade", needs)


def trajectory(result: ThrowResult, n: int = 200) -> dict[str, np.ndarray]:
    """Pedestrian's path for plotting: time, x and y, from first contact to rest.

    The contact phase is drawn as the pedestrian moving with the vehicle from
    ``x = 0`` to ``x_L`` at launch height (the point-mass model does not resolve
    it); then the ballistic flight; then the slide along the ground. On a road grade
    ``φ`` (``result.road_grade``) ``x`` is along the road and ``y`` normal to it, the
    frame of the model: gravity ``-g sin φ`` along and ``-g cos φ`` normal to the road.

    Returns
    -------
    dict with ``t``, ``x``, ``y`` (arrays of ``3 n`` points) and ``phase``
    (``"contact"``, ``"flight"`` or ``"slide"`` per point).
    """
    t_0, x_l = _scalar(result, "contact_time"), _scalar(result, "contact_distance")
    h, g = _scalar(result, "launch_height"), _scalar(result, "gravity")
    phi = _grade(result, "trajectory")
    g_along, g_normal = g * np.sin(phi), g * np.cos(phi)
    t_f, rng = _scalar(result, "flight_time"), _scalar(result, "range")
    t_s, s = _scalar(result, "slide_time"), _scalar(result, "slide_distance")
    v_x0 = float(np.asarray(result.impact.pedestrian_vx).reshape(()))
    v_y0 = float(np.asarray(result.impact.pedestrian_vy).reshape(()))
    v_g = _scalar(result, "ground_speed_after_landing")
    tau = np.linspace(0.0, 1.0, n)
    t1 = tau * t_0
    x1 = tau * x_l
    y1 = np.full(n, h)
    tf = tau * t_f
    x2 = x_l + v_x0 * tf - 0.5 * g_along * tf**2
    y2 = np.maximum(h + v_y0 * tf - 0.5 * g_normal * tf**2, 0.0)
    x2[-1], y2[-1] = x_l + rng, 0.0  # the landing point, exactly
    ts = tau * t_s
    x3 = x_l + rng + (v_g * ts - 0.5 * (v_g / t_s if t_s > 0 else 0.0) * ts**2)
    x3 = np.minimum(x3, x_l + rng + s)
    y3 = np.zeros(n)
    phase = np.array(["contact"] * n + ["flight"] * n + ["slide"] * n)
    return {
        "t": np.concatenate([t1, t_0 + tf, t_0 + t_f + ts]),
        "x": np.concatenate([x1, x2, x3]),
        "y": np.concatenate([y1, y2, y3]),
        "phase": phase,
    }


def vehicle_path(result: ThrowResult, n: int = 200) -> dict[str, np.ndarray]:
    """Vehicle's front position against time, from first contact to rest.

    Contact at ``v_c`` over ``x_L`` (duration ``t_0``), uniform travel ``s_1`` at
    ``v'_c``, then braking to rest at ``g (a_2 cos φ + sin φ)`` (``a_2 g`` on the level
    road); ``x`` along the road. Returns ``t`` and ``x`` arrays.
    """
    t_0, x_l, s_1, v, a_2, g = (
        _scalar(result, name, "vehicle_path")
        for name in (
            "contact_time",
            "contact_distance",
            "uniform_distance",
            "vehicle_speed_after",
            "vehicle_decel",
            "gravity",
        )
    )
    phi = _grade(result, "vehicle_path")
    a = (a_2 * np.cos(phi) + np.sin(phi)) * g
    tau = np.linspace(0.0, 1.0, n)
    t1, x1 = tau * t_0, tau * x_l
    t_u = s_1 / v
    t2, x2 = t_0 + tau * t_u, x_l + tau * s_1
    t_b = v / a
    tb = tau * t_b
    t3, x3 = t_0 + t_u + tb, x_l + s_1 + v * tb - 0.5 * a * tb**2
    return {"t": np.concatenate([t1, t2, t3]), "x": np.concatenate([x1, x2, x3])}


def contact_distance_from_braking_impulse(
    braking_impulse, vehicle_speed, vehicle_mass, contact_decel, gravity=GRAVITY
):
    """Contact distance implied by a braking impulse: ``x_L = -P_B v_c / (f_c m_c g)``.

    The inverse of ``P_B = -f_c m_c g t_0`` with ``t_0 = x_L / v_c`` (Eq 7), for reading
    a sheet whose printed ``x_L`` is rounded more coarsely than its ``P_B``.

    Parameters
    ----------
    braking_impulse : array_like
        ``P_B``, N·s, <= 0.
    vehicle_speed : array_like
        ``v_c``, m/s, > 0.
    vehicle_mass : array_like
        ``m_c``, kg, > 0.
    contact_decel : array_like
        ``f_c``, in g, > 0 (with no braking during contact ``P_B = 0`` says nothing of ``x_L``).
    gravity : array_like, optional
        ``g``, m/s², > 0. Default 9.81.
    """
    p_b = check("braking_impulse", braking_impulse, upper=0, unit="N·s")
    v_c = check("vehicle_speed", vehicle_speed, 0, lower_closed=False, unit="m/s")
    m_c = check("vehicle_mass", vehicle_mass, 0, lower_closed=False, unit="kg")
    f_c = check("contact_decel", contact_decel, 0, lower_closed=False, unit="g")
    g = check("gravity", gravity, 0, lower_closed=False, unit="m/s²")
    return -p_b * v_c / (f_c * m_c * g)
