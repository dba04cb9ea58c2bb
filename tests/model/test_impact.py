"""pedthrow.model.impact: derived impulse-momentum equations (Brach 2016 Eqs 1-7) and their
invariants."""

import numpy as np
import pytest
from hypothesis import given
from hypothesis import strategies as st

from pedthrow.model.impact import (
    braking_impulse,
    critical_impulse_ratio,
    impact,
    ke_loss,
    max_energy_impulse_ratio,
    reduced_mass,
)

from .. import strategies as S


@given(S.speed, S.vehicle_mass, S.pedestrian_mass, S.angle, S.restitution, S.fraction, S.fraction)
def test_momentum_balances_exactly_with_braking(v, mc, mp, gamma, e, frac_mu, frac_pb):
    mu = frac_mu * float(critical_impulse_ratio(v, mc, gamma, e))
    p_b = -frac_pb * 0.5 * mc * v  # up to half the vehicle's momentum
    r = impact(v, mc, mp, gamma, e, mu, p_b)
    # x: initial momentum plus the external braking impulse; y: no external impulse.
    assert mc * r.vehicle_vx + mp * r.pedestrian_vx == pytest.approx(mc * v + p_b, rel=1e-12)
    assert mc * r.vehicle_vy + mp * r.pedestrian_vy == pytest.approx(0.0, abs=1e-9 * mc * v)


@given(S.speed, S.vehicle_mass, S.pedestrian_mass, S.angle, S.restitution, S.fraction)
def test_ke_loss_nonnegative_up_to_critical_and_equals_drop_without_braking(v, mc, mp, gamma, e, f):
    mu = f * float(critical_impulse_ratio(v, mc, gamma, e))
    r = impact(v, mc, mp, gamma, e, mu)
    assert r.ke_loss >= -1e-9 * r.ke_initial
    # Eq 5 is the drop in kinetic energy when P_B = 0.
    assert float(r.ke_loss) == pytest.approx(float(r.ke_drop), rel=1e-9, abs=1e-9 * r.ke_initial)


@given(S.speed, S.vehicle_mass, S.pedestrian_mass, S.restitution)
def test_vertical_front_without_friction_launches_horizontally(v, mc, mp, e):
    r = impact(v, mc, mp, 0.0, e, 0.0)
    assert float(r.launch_angle) == 0.0
    assert float(r.pedestrian_vx) == pytest.approx(mc * (1 + e) * v / (mc + mp), rel=1e-12)


@given(S.speed, S.vehicle_mass, S.pedestrian_mass, S.angle, S.restitution, S.fraction)
def test_restitution_along_the_normal(v, mc, mp, gamma, e, f):
    p_b = -f * 0.3 * mc * v
    mu = 0.5 * float(critical_impulse_ratio(v, mc, gamma, e, p_b))
    r = impact(v, mc, mp, gamma, e, mu, p_b)
    assert float(r.pedestrian_vn - r.vehicle_vn) == pytest.approx(e * v * np.cos(gamma), abs=1e-9)


@given(S.speed, S.vehicle_mass, S.pedestrian_mass, st.floats(0.05, 1.4), S.restitution, S.fraction)
def test_critical_ratio_ends_sliding_at_separation(v, mc, mp, gamma, e, f):
    p_b = -f * 0.3 * mc * v
    mu_c = critical_impulse_ratio(v, mc, gamma, e, p_b)
    r = impact(v, mc, mp, gamma, e, mu_c, p_b)
    assert float(r.vehicle_vt - r.pedestrian_vt) == pytest.approx(0.0, abs=1e-9 * v)
    assert float(mu_c) == pytest.approx(float(r.critical_impulse_ratio), rel=1e-12)
    if p_b == 0:
        assert float(mu_c) == pytest.approx(np.tan(gamma) / (1 + e), rel=1e-12)


def test_launch_angle_is_surface_angle_minus_friction_angle():
    r = impact(11.0, 1700.0, 75.7, np.radians(76.6), 1.0, 1.67)
    assert float(r.launch_angle_deg) == pytest.approx(76.6 - np.degrees(np.arctan(1.67)), abs=1e-12)


def test_eq1_bracket_braking_term_outside_reduced_mass_factor():
    """Eq 1 as derived: V_pn = [(m̄/m_p)(1+e) v_c + P_B/(m_p+m_c)] cos γ, not the OCR'd form."""
    v, mc, mp, g, e, p_b = 11.11, 1700.0, 75.7, np.radians(76.6), 1.0, -1333.7
    mbar = reduced_mass(mc, mp)
    derived = (mbar / mp * (1 + e) * v + p_b / (mp + mc)) * np.cos(g)
    ocr = mbar / mp * ((1 + e) * v + p_b / (mp + mc)) * np.cos(g)
    r = impact(v, mc, mp, g, e, 1.67, p_b)
    assert float(r.pedestrian_vn) == pytest.approx(derived, rel=1e-13)
    assert abs(float(r.pedestrian_vn) - ocr) > 1e-3


def test_eq3_eq4_as_printed():
    v, mc, mp, g, e, mu, p_b = 11.11, 1700.0, 75.7, np.radians(76.6), 0.8, 1.2, -1000.0
    mbar = reduced_mass(mc, mp)
    c, s = np.cos(g), np.sin(g)
    eq3 = (v * (1 - mbar / mc * (1 + e)) + p_b / (mp + mc)) * c
    eq4 = (
        v * s
        + p_b * (s - mu * c) / mc
        + mu * p_b * c / (mp + mc)
        - mu * mbar / mc * (1 + e) * v * c
    )
    r = impact(v, mc, mp, g, e, mu, p_b)
    assert float(r.vehicle_vn) == pytest.approx(eq3, rel=1e-13)
    assert float(r.vehicle_vt) == pytest.approx(eq4, rel=1e-13)
    assert float(r.pedestrian_vt) == pytest.approx(mu * float(r.pedestrian_vn), rel=1e-13)


def test_ke_loss_eq5_independent_of_braking():
    a = impact(11.0, 1700.0, 75.7, 1.2, 0.5, 0.8, 0.0)
    b = impact(11.0, 1700.0, 75.7, 1.2, 0.5, 0.8, -1300.0)
    assert float(a.ke_loss) == float(b.ke_loss)
    assert float(a.ke_loss) == pytest.approx(float(ke_loss(11.0, 1700.0, 75.7, 1.2, 0.5, 0.8)))
    assert float(b.ke_drop) > float(b.ke_loss)  # braking takes energy from the vehicle too


def test_percentage_loss_is_speed_independent_for_constant_e_mu():
    v = np.array([20.0, 30.0, 35.0, 40.0]) / 3.6
    r = impact(v, 1642.0, 75.7, np.radians(71.3), 0.4, 0.9)
    assert np.ptp(r.ke_loss_percent) < 1e-12 * r.ke_loss_percent.max()


def test_braking_impulse_eq7():
    assert float(braking_impulse(1700.0, 0.8, 0.1, 9.81)) == pytest.approx(-1334.16)


def test_broadcasts_over_a_million_cases():
    v = np.linspace(5.0, 20.0, 1_000_000)
    e = np.linspace(0.0, 1.0, 1_000_000)
    r = impact(v, 1500.0, 70.0, 1.0, e, 0.3)
    assert r.launch_speed.shape == (1_000_000,)
    grid = impact(v[:100, None], 1500.0, 70.0, np.linspace(0, 1.3, 7)[None, :], 0.5, 0.0)
    assert grid.ke_loss.shape == (100, 7)


def test_max_energy_impulse_ratio_is_where_eq5_vanishes():
    g, e = 1.1, 0.3
    mu = max_energy_impulse_ratio(g, e)
    assert float(ke_loss(10.0, 1500.0, 70.0, g, e, mu)) == pytest.approx(0.0, abs=1e-9)


BAD = [
    ("vehicle_speed", 0.0, "(0, inf)"),
    ("vehicle_speed", -1.0, "(0, inf)"),
    ("vehicle_speed", np.nan, "finite"),
    ("vehicle_speed", np.inf, "finite"),
    ("vehicle_mass", 0.0, "(0, inf)"),
    ("vehicle_mass", -5.0, "(0, inf)"),
    ("pedestrian_mass", 0.0, "(0, inf)"),
    ("pedestrian_mass", np.nan, "finite"),
    ("impact_angle", -0.1, "[0, 1.5708)"),
    ("impact_angle", np.pi / 2, "[0, 1.5708)"),
    ("restitution", -0.01, "[0, 1]"),
    ("restitution", 1.01, "[0, 1]"),
    ("impulse_ratio", -0.1, "[0, inf)"),
    ("braking_impulse", 10.0, "(-inf, 0]"),
]


@pytest.mark.parametrize(("name", "value", "allowed"), BAD)
def test_bad_input_names_parameter_value_and_range(name, value, allowed):
    kw = dict(
        vehicle_speed=10.0,
        vehicle_mass=1500.0,
        pedestrian_mass=70.0,
        impact_angle=1.0,
        restitution=0.5,
        impulse_ratio=0.3,
        braking_impulse=0.0,
    )
    kw[name] = value
    with pytest.raises(ValueError, match=name) as info:
        impact(**kw)
    assert allowed in str(info.value)
    assert str(value) in str(info.value) or "nan" in str(info.value) or "inf" in str(info.value)


def test_bad_value_inside_an_array_is_reported():
    with pytest.raises(ValueError, match=r"restitution=1\.5 "):
        impact(10.0, 1500.0, 70.0, 1.0, np.array([0.2, 1.5, 0.3]), 0.3)


def test_energy_creating_impulse_ratio_raises_with_reason():
    with pytest.raises(ValueError, match="impulse_ratio=.*create energy"):
        impact(10.0, 1500.0, 70.0, 1.0, 0.5, 5.0)


def test_braking_that_stops_the_push_raises():
    with pytest.raises(ValueError, match="braking_impulse.*stop the vehicle"):
        impact(10.0, 1500.0, 70.0, 1.0, 0.0, 0.3, -20000.0)


def test_impulse_ratio_above_critical_is_flagged_not_hidden():
    r = impact(10.0, 1500.0, 70.0, 1.0, 0.5, 1.2)
    assert bool(r.sliding_reversed)
    assert not bool(impact(10.0, 1500.0, 70.0, 1.0, 0.5, 0.5).sliding_reversed)


def test_vehicle_speed_from_momentum_matches_the_impact():
    from pedthrow.model.impact import vehicle_speed_from_momentum

    r = impact(11.0, 1700.0, 75.7, 1.3, 0.7, 0.9, -1200.0)
    v = vehicle_speed_from_momentum(11.0, 1700.0, 75.7, r.launch_speed, r.launch_angle, -1200.0)
    assert float(v) == pytest.approx(float(r.vehicle_vx), rel=1e-12)


def test_ke_loss_takes_any_real_number():
    """Inputs are converted to floats: a Decimal or a Fraction restitution or speed gives the
    float's answer, Eq 5 at these inputs."""
    from decimal import Decimal
    from fractions import Fraction

    expected = ke_loss(11.1, 1700.0, 75.7, 0.3, 0.2, 0.1)
    for v, e in ((Decimal("11.1"), Decimal("0.2")), (Fraction(111, 10), Fraction(1, 5))):
        got = ke_loss(v, 1700.0, 75.7, 0.3, e, 0.1)
        assert got.dtype == np.float64 and got == expected


def test_the_critical_impulse_ratio_takes_any_real_number():
    """Its speed, mass, restitution and braking impulse are converted to floats: Decimals or
    Fractions give the float's answer, tan γ (v_c + P_B/m_c) / [(1+e) v_c + P_B/m_c]."""
    from decimal import Decimal
    from fractions import Fraction

    expected = critical_impulse_ratio(11.1, 1700.0, 1.2, 0.2, -1300.0)
    for number in (Decimal, Fraction):
        got = critical_impulse_ratio(
            number("11.1"), number("1700"), 1.2, number("0.2"), number("-1300")
        )
        assert got.dtype == np.float64 and got == expected


def test_the_largest_impulse_ratio_takes_any_real_number():
    """Its impact angle and restitution are converted to floats: Decimals or Fractions give
    the float's answer, [r + √(r² + 1 - e²)] / (1 + e)."""
    from decimal import Decimal
    from fractions import Fraction

    expected = max_energy_impulse_ratio(1.1, 0.3)
    for number in (Decimal, Fraction):
        for gamma, e in ((number("1.1"), 0.3), (1.1, number("0.3"))):
            got = max_energy_impulse_ratio(gamma, e)
            assert got.dtype == np.float64 and got == expected, (gamma, e)


def test_an_energy_creating_impulse_ratio_is_refused_in_one_line_with_the_bad_case_s_bound():
    """Over cases of different γ the bound [0, μ_max] is the first offending case's (γ = 0.2:
    [r + √(r² + 1 - e²)] / (1 + e) = 0.7281, not γ = 1's 2.226), with the reason."""
    with pytest.raises(ValueError) as info:
        impact(10.0, 1500.0, 70.0, np.array([1.0, 0.2]), 0.5, np.array([0.3, 2.0]))
    assert str(info.value) == (
        "impulse_ratio=2.0 is outside the allowed range [0, 0.7281] (a larger impulse ratio "
        "makes Eq 5 negative: the contact would create energy)"
    )


def test_reduced_mass_is_eq6():
    assert float(reduced_mass(1500.0, 70.0)) == pytest.approx(1500.0 * 70.0 / 1570.0, rel=1e-15)
    np.testing.assert_allclose(reduced_mass([1.0, 3.0], 1.0), [0.5, 0.75], rtol=1e-15)


def test_an_impact_result_gives_its_fields_by_name_and_its_angle_in_degrees():
    from dataclasses import fields

    from pedthrow.model.impact import ImpactResult

    r = impact(10.0, 1500.0, 70.0, 1.0, 0.5, 0.3, -50.0)
    d = r.as_dict()
    assert list(d) == [f.name for f in fields(ImpactResult)] and len(d) == 18
    assert all(d[name] is getattr(r, name) for name in d)
    assert float(r.launch_angle_deg) == pytest.approx(np.degrees(float(r.launch_angle)), rel=1e-15)
    assert float(impact(10.0, 1500.0, 70.0, 0.0, 0.5, 0.0).launch_angle_deg) == 0.0


def test_the_defaults_are_no_braking_and_the_paper_s_gravity():
    args = (10.0, 1500.0, 70.0, 1.0, 0.5, 0.3)
    default, given = impact(*args).as_dict(), impact(*args, 0.0).as_dict()
    assert default.keys() == given.keys()
    for name, value in default.items():
        assert np.array_equal(value, given[name]), name
    assert float(braking_impulse(1500.0, 0.8, 0.1)) == float(
        braking_impulse(1500.0, 0.8, 0.1, 9.81)
    )
    assert float(braking_impulse(1500.0, 0.8, 0.1)) == pytest.approx(-0.8 * 1500.0 * 9.81 * 0.1)
    assert float(critical_impulse_ratio(10.0, 1500.0, 1.0, 0.5)) == float(
        critical_impulse_ratio(10.0, 1500.0, 1.0, 0.5, 0.0)
    )
