"""The derivation of Brach's Eqs 1-7 (and of the throw model's phases) with sympy.

This is the symbolic twin of :mod:`pedthrow.impact` and :mod:`pedthrow.throw`, used by
the primer notebook ``00_impact_mechanics``: the balance equations are written from first
principles, solved, compared with the paper's OCR'd printed forms, and checked
numerically against the package on random physical samples, so that the text and the
code cannot drift apart.

Sign conventions are those of :mod:`pedthrow.impact`: ``n = (cos γ, sin γ)`` from the
vehicle into the pedestrian, ``t = (sin γ, -cos γ)`` forward and down the surface.
"""

from __future__ import annotations

from functools import cache

import numpy as np
import sympy as sp

__all__ = [
    "S",
    "balance_equations",
    "compare_with_code",
    "critical_ratio",
    "ke_loss_derived",
    "paper_forms",
    "solve_impact",
    "throw_phases",
]


class S:
    """The symbols, named as in the paper."""

    v_c, m_c, m_p, g, f_c, t_0 = sp.symbols("v_c m_c m_p g f_c t_0", positive=True)
    gamma = sp.Symbol("gamma", nonnegative=True)
    e, mu = sp.symbols("e mu", nonnegative=True)
    P_B = sp.Symbol("P_B", nonpositive=True)
    P_n = sp.Symbol("P_n")
    V_pn, V_pt, V_cn, V_ct = sp.symbols("V_pn V_pt V_cn V_ct")
    m_bar = m_c * m_p / (m_c + m_p)  # Eq 6
    # throw phases
    h, f_p, t = sp.symbols("h f_p t", positive=True)
    V_px, V_py = sp.symbols("V_px V_py", real=True)


def balance_equations() -> dict[str, sp.Eq]:
    """Impulse-momentum of each body along n and t, Newton's restitution, and Eq 7."""
    c, s = sp.cos(S.gamma), sp.sin(S.gamma)
    return {
        "pedestrian, normal": sp.Eq(S.m_p * S.V_pn, S.P_n),
        "pedestrian, tangential (P_t = μ P_n)": sp.Eq(S.m_p * S.V_pt, S.mu * S.P_n),
        "vehicle, normal": sp.Eq(S.m_c * (S.V_cn - S.v_c * c), S.P_B * c - S.P_n),
        "vehicle, tangential": sp.Eq(S.m_c * (S.V_ct - S.v_c * s), S.P_B * s - S.mu * S.P_n),
        "restitution (normal)": sp.Eq(S.V_pn - S.V_cn, S.e * S.v_c * c),
    }


@cache
def solve_impact() -> dict[sp.Symbol, sp.Expr]:
    """Solve the five balance equations for the four velocities and ``P_n``."""
    eqs = list(balance_equations().values())
    sol = sp.solve(eqs, [S.V_pn, S.V_pt, S.V_cn, S.V_ct, S.P_n], dict=True)[0]
    return {k: sp.simplify(v) for k, v in sol.items()}


def paper_forms() -> dict[str, tuple[sp.Expr, sp.Expr, str]]:
    """Each equation as the derivation gives it and as the OCR'd paper prints it.

    Returns ``{name: (derived, printed, note)}``.
    """
    sol = solve_impact()
    c, s = sp.cos(S.gamma), sp.sin(S.gamma)
    mb, v, e, mu, pb, mc, mp = S.m_bar, S.v_c, S.e, S.mu, S.P_B, S.m_c, S.m_p
    printed = {
        "Eq 1: V_pn": (
            mb / mp * ((1 + e) * v + pb / (mp + mc)) * c,
            "printed with P_B/(m_p + m_c) inside the bracket that m̄/m_p multiplies",
        ),
        "Eq 2: V_pt": (mu * (mb / mp * (1 + e) * v + pb / (mp + mc)) * c, ""),
        "Eq 3: V_cn": ((v * (1 - mb / mc * (1 + e)) + pb / (mp + mc)) * c, ""),
        "Eq 4: V_ct": (
            v * s
            + pb * (s - mu * c) / mc
            + mu * pb * c / (mp + mc)
            - mu * mb / mc * (1 + e) * v * c,
            "",
        ),
    }
    derived = {
        "Eq 1: V_pn": sol[S.V_pn],
        "Eq 2: V_pt": sol[S.V_pt],
        "Eq 3: V_cn": sol[S.V_cn],
        "Eq 4: V_ct": sol[S.V_ct],
    }
    out = {k: (derived[k], printed[k][0], printed[k][1]) for k in printed}
    r = sp.tan(S.gamma)
    eq5 = sp.Rational(1, 2) * mb * (v * c) ** 2 * (1 + e) * ((1 - e) + 2 * mu * r - (1 + e) * mu**2)
    out["Eq 5: KE_loss"] = (ke_loss_derived(), eq5, "")
    return out


@cache
def ke_loss_derived() -> sp.Expr:
    """Kinetic energy before minus after the contact, without braking (``P_B = 0``)."""
    sol = {k: v.subs(S.P_B, 0) for k, v in solve_impact().items()}
    before = sp.Rational(1, 2) * S.m_c * S.v_c**2
    after = sp.Rational(1, 2) * (
        S.m_c * (sol[S.V_cn] ** 2 + sol[S.V_ct] ** 2)
        + S.m_p * (sol[S.V_pn] ** 2 + sol[S.V_pt] ** 2)
    )
    return sp.simplify(before - after)


@cache
def critical_ratio() -> sp.Expr:
    """``μ`` for which the relative tangential velocity is zero at separation."""
    sol = solve_impact()
    mu_c = sp.solve(sp.Eq(sol[S.V_ct] - sol[S.V_pt], 0), S.mu)[0]
    return sp.simplify(mu_c)


@cache
def throw_phases() -> dict[str, sp.Expr]:
    """Flight time, range, landing speed, speed after ground impact and slide, symbolically."""
    y = S.h + S.V_py * S.t - S.g * S.t**2 / 2
    roots = sp.solve(sp.Eq(y, 0), S.t)
    t_f = next(r for r in roots if sp.simplify(r.subs({S.V_py: 0, S.h: 1, S.g: 1})) > 0)
    v_y = sp.sqrt(S.V_py**2 + 2 * S.g * S.h)  # from energy: ½ V_py² + g h = ½ v_y²
    v_g = (
        S.V_px - S.f_p * v_y
    )  # ground impulse: horizontal loss f_p times vertical (before clipping)
    s_ = sp.Symbol("s", positive=True)
    m = sp.Symbol("m", positive=True)
    slide = sp.solve(sp.Eq(S.f_p * m * S.g * s_, m * v_g**2 / 2), s_)[0]  # work of friction
    return {
        "flight time t_f": sp.simplify(t_f),
        "range R": sp.simplify(S.V_px * t_f),
        "vertical landing speed v_y": v_y,
        "ground speed after landing v_g": v_g,
        "slide distance s": slide,
    }


def compare_with_code(n: int = 200, seed: int = 0, impact_fn=None, throw_fn=None) -> dict:
    """Largest relative differences between the derived expressions and the package.

    ``n`` random physical samples (seeded). ``impact_fn`` and ``throw_fn`` default to
    :func:`pedthrow.impact.impact` and :func:`pedthrow.throw.throw`.
    """
    from .impact import critical_impulse_ratio as code_mu_c
    from .impact import impact as default_impact
    from .throw import throw as default_throw

    impact_fn = impact_fn or default_impact
    throw_fn = throw_fn or default_throw
    rng = np.random.default_rng(seed)
    x = dict(
        v_c=rng.uniform(3, 25, n),
        m_c=rng.uniform(800, 3000, n),
        m_p=rng.uniform(15, 120, n),
        gamma=rng.uniform(0, np.radians(80), n),
        e=rng.uniform(0, 1, n),
    )
    mu_c_num = sp.lambdify((S.v_c, S.m_c, S.gamma, S.e, S.P_B), critical_ratio(), "numpy")
    p_b = -rng.uniform(0, 0.2, n) * x["m_c"] * x["v_c"]
    x["P_B"] = p_b
    x["mu"] = rng.uniform(0, 1, n) * mu_c_num(x["v_c"], x["m_c"], x["gamma"], x["e"], p_b)
    args = (S.v_c, S.m_c, S.m_p, S.gamma, S.e, S.mu, S.P_B)
    vals = tuple(x[str(a)] for a in ("v_c", "m_c", "m_p", "gamma", "e", "mu", "P_B"))
    code = impact_fn(*vals[:6], vals[6])
    sol = solve_impact()

    def rel(a, b):
        scale = np.maximum(np.abs(b), 1e-6 * np.max(np.abs(b)) + 1e-12)
        return float(np.max(np.abs(np.asarray(a) - np.asarray(b)) / scale))

    def num(expr):
        return sp.lambdify(args, expr, "numpy")(*vals) * np.ones(n)

    c, s = np.cos(x["gamma"]), np.sin(x["gamma"])
    out = {
        "V_pn": rel(code.pedestrian_vn, num(sol[S.V_pn])),
        "V_pt": rel(code.pedestrian_vt, num(sol[S.V_pt])),
        "V_cn": rel(code.vehicle_vn, num(sol[S.V_cn])),
        "V_ct": rel(code.vehicle_vt, num(sol[S.V_ct])),
        "P_n": rel(code.normal_impulse, num(sol[S.P_n])),
        "V_px": rel(code.pedestrian_vx, num(sol[S.V_pn]) * c + num(sol[S.V_pt]) * s),
        "V_py": rel(code.pedestrian_vy, num(sol[S.V_pn]) * s - num(sol[S.V_pt]) * c),
        "V_cx": rel(code.vehicle_vx, num(sol[S.V_cn]) * c + num(sol[S.V_ct]) * s),
        "KE_loss (Eq 5)": rel(code.ke_loss, num(ke_loss_derived())),
        "critical ratio": rel(
            code.critical_impulse_ratio, mu_c_num(x["v_c"], x["m_c"], x["gamma"], x["e"], p_b)
        ),
        "critical ratio (function)": rel(
            code_mu_c(x["v_c"], x["m_c"], x["gamma"], x["e"], p_b),
            mu_c_num(x["v_c"], x["m_c"], x["gamma"], x["e"], p_b),
        ),
    }
    # Throw phases: flight, ground impact, slide, for the same launches.
    f_p, h = rng.uniform(0.3, 1.0, n), rng.uniform(0.2, 1.5, n)
    t_res = throw_fn(x["v_c"], x["m_c"], x["m_p"], x["gamma"], x["e"], x["mu"], f_p, h, 0.7)
    ph = throw_phases()
    targs = (S.V_px, S.V_py, S.h, S.g, S.f_p)
    tvals = (t_res.impact.pedestrian_vx, t_res.impact.pedestrian_vy, h, 9.81, f_p)

    def tnum(expr):
        return sp.lambdify(targs, expr, "numpy")(*tvals) * np.ones(n)

    v_g = np.maximum(tnum(ph["ground speed after landing v_g"]), 0.0)  # never below zero
    out.update(
        {
            "flight time": rel(t_res.flight_time, tnum(ph["flight time t_f"])),
            "range R": rel(t_res.range, tnum(ph["range R"])),
            "landing speed": rel(
                t_res.landing_vertical_speed, tnum(ph["vertical landing speed v_y"])
            ),
            "speed after landing": rel(t_res.ground_speed_after_landing, v_g),
            "slide s": rel(
                t_res.slide_distance, np.where(v_g > 0, tnum(ph["slide distance s"]), 0.0)
            ),
        }
    )
    return out
