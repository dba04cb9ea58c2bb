"""The lean throw-distance equation a reconstruction solves is the full kernel's, to the bit.

:func:`pedthrow.model.throw._throw_distance_equation` precomputes what does not depend on the
speed and works in place; every speed a reconstruction reports is a root of it, so it must
give exactly ``_throw_distance(v, ...)[0] - target`` (the same floating-point operations).
"""

import numpy as np
import pytest

from pedthrow.model.throw import _throw_distance, _throw_distance_equation

N = 3000


def _case(rng, *, varying, x_l, phi, f_c):
    def draw(lo, hi):
        return rng.uniform(lo, hi, N) if varying else float(rng.uniform(lo, hi))

    gamma = draw(0.0, 1.45)
    return dict(
        m_c=draw(800.0, 2500.0),
        m_p=draw(20.0, 110.0),
        cos_g=np.cos(gamma),
        sin_g=np.sin(gamma),
        e=draw(0.0, 1.0),
        mu=draw(0.0, 0.9),
        f_p=draw(0.4, 1.1),
        h=draw(0.5, 1.1),
        x_l=x_l,
        g=9.81,
        f_c=f_c,
        phi=phi,
    )


def _mu_from_fraction(v, k, c, s, e, x_l, g, f_c):
    dv_b = -f_c * g * x_l / v  # as pedthrow.analysis.reconstruct._mu_from_fraction
    return k * (s / c) * (v + dv_b) / ((1.0 + e) * v + dv_b)


CASES = {
    "all-varying-braking": dict(varying=True, x_l=np.linspace(0.0, 1.5, N), phi=0.0, f_c=0.7),
    "all-varying-no-braking": dict(varying=True, x_l=0.0, phi=0.0, f_c=0.7),
    "fixed-inputs-uphill": dict(varying=False, x_l=0.4, phi=0.05, f_c=0.6),
    "grade-varying": dict(varying=True, x_l=0.3, phi=np.linspace(-0.1, 0.2, N), f_c=0.8),
    "no-contact-decel": dict(varying=True, x_l=0.8, phi=0.0, f_c=0.0),
    # every input one value and P_B = 0: the equation without the braking term
    "fixed-inputs-no-contact": dict(varying=False, x_l=0.0, phi=0.0, f_c=0.7),
    "fixed-inputs-no-contact-decel-downhill": dict(varying=False, x_l=0.5, phi=-0.05, f_c=0.0),
}


@pytest.mark.parametrize("name", list(CASES))
@pytest.mark.parametrize("fraction", [False, True], ids=["mu", "fraction"])
def test_equation_is_the_kernel_minus_the_target_to_the_bit(name, fraction):
    rng = np.random.default_rng(sorted(CASES).index(name) * 2 + fraction)
    kw = _case(rng, **CASES[name])
    target = rng.uniform(1.0, 60.0, N)
    v = rng.uniform(0.5, 278.0, N)
    f, args = _throw_distance_equation(*kw.values(), target, fraction=fraction)
    got = f(v.copy(), *args)
    ref_kw = dict(kw)
    if fraction:  # the mu slot holds k, the fraction of μ_c(v)
        ref_kw["mu"] = _mu_from_fraction(
            v, kw["mu"], kw["cos_g"], kw["sin_g"], kw["e"], kw["x_l"], kw["g"], kw["f_c"]
        )
    want = _throw_distance(v, *ref_kw.values())[0] - target
    assert np.broadcast_to(want, got.shape).tobytes() == got.tobytes()


def test_equation_leaves_its_speeds_and_arguments_untouched():
    rng = np.random.default_rng(3)
    kw = _case(rng, varying=True, x_l=0.5, phi=0.0, f_c=0.7)
    f, args = _throw_distance_equation(*kw.values(), 20.0)
    before = [np.array(a, copy=True) for a in args]
    v = rng.uniform(5, 30, N)
    v0 = v.copy()
    f(v, *args)
    assert v.tobytes() == v0.tobytes()
    assert all(a.tobytes() == b.tobytes() for a, b in zip(args, before, strict=True))
