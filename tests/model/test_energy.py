"""pedthrow.model.energy: the energy account from first contact to rest closes, term by term."""

import numpy as np
import pytest
from hypothesis import assume, given
from hypothesis import strategies as st

from pedthrow.data import sheet
from pedthrow.model.energy import (
    GRADE_TERMS,
    energy_account,
    ke_loss_percent_frictionless,
    normal_energy,
)
from pedthrow.model.impact import critical_impulse_ratio, ke_loss
from pedthrow.model.throw import throw
from pedthrow.paper.sheet import inputs_from_sheet

from .. import strategies as S


@given(
    S.speed,
    S.vehicle_mass,
    S.pedestrian_mass,
    S.angle,
    S.restitution,
    S.fraction,
    S.ground_drag,
    S.height,
    S.decel,
    S.distance,
    S.distance,
    st.sampled_from(["momentum", "sheet"]),
)
def test_account_closes(v, mc, mp, gamma, e, f, fp, h, a2, x_l, s_1, convention):
    """Initial KE + released PE (+ the sheet's excess) = every sink, to 1e-9 relative."""
    mu = f * float(critical_impulse_ratio(v, mc, gamma, e))
    try:
        r = throw(v, mc, mp, gamma, e, mu, fp, h, a2, x_l, s_1, vehicle_convention=convention)
    except ValueError:  # braking that stops the vehicle during contact: not a case
        assume(False)
    acc = energy_account(r, mc, mp)
    sources = sum(acc.sources.values())
    assert acc.complete
    assert abs(acc.residual) < 1e-9 * sources
    # each sink from the model's own quantities, not a remainder
    assert acc.sinks["slide"] == pytest.approx(0.5 * mp * float(r.ground_speed_after_landing) ** 2)
    assert acc.sinks["vehicle_braking"] == pytest.approx(
        0.5 * mc * float(r.vehicle_speed_after) ** 2
    )
    assert acc.sources["pedestrian_pe"] == pytest.approx(mp * 9.81 * h)
    assert min(acc.sinks["ground_impact"], acc.sinks["slide"]) >= -1e-9
    # the contact's two terms: the brake's work between its readings at V_cx and at v_c,
    # and the contact's own dissipation (never negative here) inside its range
    assert acc.sinks["contact_dissipation"] >= -1e-9 * sources
    for key in ("braking_work_contact", "contact_dissipation"):
        lo, hi = acc.ranges[key]
        assert lo - 1e-9 * sources <= acc.sinks[key] <= hi + 1e-9 * sources
    p_b = float(r.braking_impulse)
    lo, hi = acc.ranges["braking_work_contact"]
    assert (lo, hi) == pytest.approx(
        sorted((-p_b * float(r.impact.vehicle_vx), -p_b * v)), rel=1e-12, abs=1e-9
    )
    if convention == "momentum":
        assert acc.sources["sheet_excess"] == 0.0
    else:  # faster than momentum allows while μ < tan γ (here μ <= μ_c <= tan γ)
        assert acc.sources["sheet_excess"] >= -1e-9 * sources
    assert all({**acc.sources, **acc.sinks}[k] == 0.0 for k in GRADE_TERMS)  # level road


grade = st.floats(-np.radians(10.0), np.radians(10.0))


@given(
    S.speed,
    S.vehicle_mass,
    S.pedestrian_mass,
    S.angle,
    S.restitution,
    S.fraction,
    S.ground_drag,
    S.height,
    S.decel,
    S.distance,
    S.distance,
    grade,
    st.sampled_from(["momentum", "sheet"]),
)
def test_account_closes_on_a_grade(v, mc, mp, gamma, e, f, fp, h, a2, x_l, s_1, phi, convention):
    """On a grade the account still closes to 1e-9 relative, and each body's balance holds
    on its own, derived here from the kinematics rather than from the account's formulas:
    the pedestrian from launch to rest and the vehicle from the end of contact to rest."""
    mu = f * float(critical_impulse_ratio(v, mc, gamma, e))
    try:
        r = throw(
            v,
            mc,
            mp,
            gamma,
            e,
            mu,
            fp,
            h,
            a2,
            x_l,
            s_1,
            vehicle_convention=convention,
            road_grade=phi,
        )
    except ValueError:  # stops during contact, or a downhill slide that never ends
        assume(False)
    acc = energy_account(r, mc, mp)
    assert acc.complete and acc.road_grade == pytest.approx(phi)
    scale = sum(abs(x) for x in (*acc.sources.values(), *acc.sinks.values()))
    assert abs(acc.residual) < 1e-9 * scale
    g = 9.81
    # elevation of a point at (along x, normal y) on the grade: z = x sin φ + y cos φ
    z_launch = float(r.contact_distance) * np.sin(phi) + h * np.cos(phi)
    z_rest = float(r.throw_distance) * np.sin(phi)
    launch_ke = 0.5 * mp * float(r.launch_speed) ** 2
    pedestrian_spent = acc.sinks["ground_impact"] + acc.sinks["slide"]
    assert launch_ke + mp * g * (z_launch - z_rest) == pytest.approx(
        pedestrian_spent, rel=1e-9, abs=1e-9 * scale
    )
    # the vehicle: from v'_c0 at the end of s_1 to rest, friction a_2 m_c g cos φ s_2
    z_brake = (float(r.contact_distance) + s_1) * np.sin(phi)
    z_stop = float(r.vehicle_travel) * np.sin(phi)
    vehicle_ke = 0.5 * mc * float(r.vehicle_speed_after) ** 2
    assert vehicle_ke - mc * g * (z_stop - z_brake) == pytest.approx(
        acc.sinks["vehicle_braking"], rel=1e-9, abs=1e-9 * scale
    )
    # uphill, both bodies climb; downhill, they descend
    assert np.sign(acc.sinks["pedestrian_climb"]) == np.sign(phi) or phi == 0.0


def test_level_road_has_no_grade_terms_and_a_grade_has_all():
    kw = inputs_from_sheet(sheet("appendix_a"))
    level = energy_account(throw(**kw), kw["vehicle_mass"], kw["pedestrian_mass"])
    assert (
        all({**level.sources, **level.sinks}[k] == 0.0 for k in GRADE_TERMS)
        and level.road_grade == 0.0
    )
    uphill = energy_account(
        throw(**kw, road_grade=np.radians(5.0)), kw["vehicle_mass"], kw["pedestrian_mass"]
    )
    terms = {**uphill.sources, **uphill.sinks}
    assert all(terms[k] > 0.0 for k in ("grade_contact", "pedestrian_climb", "vehicle_climb"))
    # the contact's share: both bodies move x_L = 1.11 m up 5° with no gravity in the model
    assert terms["grade_contact"] == pytest.approx(
        (kw["vehicle_mass"] + kw["pedestrian_mass"]) * 9.81 * 1.11 * np.sin(np.radians(5.0))
    )
    # the slide is shorter uphill, so less is spent on it than on the level
    assert uphill.sinks["slide"] < level.sinks["slide"]


def test_graded_account_without_a2_is_incomplete():
    """On a grade, ½ m_c v'c0² splits between braking and climbing only through s_2."""

    class NoDecel:
        def __init__(self, result):
            self._r = result

        def __getattr__(self, name):
            if name in ("vehicle_decel", "vehicle_braking_distance", "vehicle_travel"):
                return None
            return getattr(self._r, name)

    kw = inputs_from_sheet(sheet("appendix_a"))
    r = throw(**kw, road_grade=np.radians(3.0))
    acc = energy_account(NoDecel(r), kw["vehicle_mass"], kw["pedestrian_mass"])
    assert acc.sinks["vehicle_braking"] is None and acc.sinks["vehicle_climb"] is None
    assert not acc.complete and acc.residual is None
    level = energy_account(NoDecel(throw(**kw)), kw["vehicle_mass"], kw["pedestrian_mass"])
    assert level.complete  # on the level, ½ m_c v'c0² is all braking


def test_account_without_braking_has_no_braking_terms():
    """Appendix B (x_L = 0): no brake's work, and the contact's dissipation is Eq 5 itself,
    its range collapsed to a point."""
    kw = inputs_from_sheet(sheet("appendix_b"))
    acc = energy_account(throw(**kw), kw["vehicle_mass"], kw["pedestrian_mass"])
    assert acc.sinks["braking_work_contact"] == 0.0
    assert acc.sinks["contact_dissipation"] == pytest.approx(acc.impact_loss_eq5, rel=1e-12)
    lo, hi = acc.ranges["contact_dissipation"]
    assert lo == hi == acc.sinks["contact_dissipation"]
    assert acc.contact == pytest.approx(acc.impact_loss_eq5)


def test_appendix_a_split():
    """Appendix A: momentum slows the vehicle from 11.11 to 9.93 m/s during contact, so the
    brake's work F t_0 (F = f_c m_c g) lies between -P_B V_cx and -P_B v_c; booked at the
    mean speed (forces constant over t_0). The contact's own dissipation, ΔKE less that
    work, has Eq 5 inside its range: no negative "change of impact loss" is left, the
    -1,066 J that booking the brake at v_c throughout leaves against Eq 5."""
    kw = inputs_from_sheet(sheet("appendix_a"))
    r = throw(**kw)
    acc = energy_account(r, kw["vehicle_mass"], kw["pedestrian_mass"])
    p_b, v_c, v_cx = float(r.braking_impulse), kw["vehicle_speed"], float(r.impact.vehicle_vx)
    assert (round(v_c, 2), round(v_cx, 2)) == (11.11, 9.93)
    assert acc.sinks["braking_work_contact"] == pytest.approx(-p_b * 0.5 * (v_c + v_cx))
    assert acc.ranges["braking_work_contact"] == pytest.approx((-p_b * v_cx, -p_b * v_c))
    drop = float(r.impact.ke_drop)
    assert acc.contact == pytest.approx(drop)
    lo, hi = acc.ranges["contact_dissipation"]
    assert (lo, hi) == pytest.approx((drop + p_b * v_c, drop + p_b * v_cx))
    assert lo < acc.impact_loss_eq5 < hi
    assert acc.impact_loss_eq5 == pytest.approx(float(r.impact.ke_loss))
    assert round(drop - acc.impact_loss_eq5 + p_b * v_c) == -1066  # the artefact, not booked
    assert "impact_loss_change" not in acc.sinks and "impact_loss" not in acc.sinks
    assert acc.vehicle_convention == "momentum"
    table = acc.table()
    assert table.loc[table.term == "vehicle_ke", "percent_of_vehicle_ke"].item() == pytest.approx(
        100.0
    )
    row = table.set_index("term").loc["contact_dissipation"]
    assert (row.low_J, row.high_J) == pytest.approx((lo, hi))


def test_unknown_vehicle_braking_is_none_not_a_number():
    """Without a_2 and v'_c0 (helper i8b makes a_2 optional) the account says so."""

    class Partial:
        def __init__(self, result):
            self._r = result

        def __getattr__(self, name):
            if name in ("vehicle_decel", "vehicle_braking_distance", "vehicle_speed_after"):
                return None
            return getattr(self._r, name)

    kw = inputs_from_sheet(sheet("appendix_b"))
    acc = energy_account(Partial(throw(**kw)), kw["vehicle_mass"], kw["pedestrian_mass"])
    assert acc.sinks["vehicle_braking"] is None
    assert not acc.complete and acc.residual is None
    assert np.isnan(acc.table().set_index("term").loc["vehicle_braking", "energy_J"])


class _Hiding:
    """``obj`` with the attributes ``names`` unknown (None), as a partial result reads."""

    def __init__(self, obj, *names, **replaced):
        self._obj, self._names, self._replaced = obj, names, replaced

    def __getattr__(self, name):
        if name in self._names:
            return None
        if name in self._replaced:
            return self._replaced[name]
        return getattr(self._obj, name)


def test_account_without_a_braking_impulse_leaves_both_contact_terms_unknown():
    """Without P_B neither the brake's work nor the contact's own dissipation (ΔKE less that
    work) has a value: both are None, no range, and the account says it is incomplete."""
    kw = inputs_from_sheet(sheet("appendix_a"))
    r = throw(**kw)
    partial = _Hiding(r, impact=_Hiding(r.impact, "braking_impulse"))
    acc = energy_account(partial, kw["vehicle_mass"], kw["pedestrian_mass"])
    assert acc.sinks["braking_work_contact"] is None
    assert acc.sinks["contact_dissipation"] is None
    assert acc.ranges == {} and acc.contact is None
    assert not acc.complete and acc.residual is None
    whole = energy_account(r, kw["vehicle_mass"], kw["pedestrian_mass"])
    assert acc.sinks["slide"] == whole.sinks["slide"]  # the other phases are still booked


def test_account_without_the_contacts_drop_books_the_brake_but_not_the_dissipation():
    kw = inputs_from_sheet(sheet("appendix_a"))
    r = throw(**kw)
    partial = _Hiding(r, impact=_Hiding(r.impact, "ke_drop"))
    acc = energy_account(partial, kw["vehicle_mass"], kw["pedestrian_mass"])
    whole = energy_account(r, kw["vehicle_mass"], kw["pedestrian_mass"])
    assert acc.sinks["braking_work_contact"] == whole.sinks["braking_work_contact"] > 0.0
    assert acc.sinks["contact_dissipation"] is None
    assert acc.ranges == {} and acc.contact is None and acc.residual is None


def test_level_account_without_a2_books_half_m_c_v_after_squared_as_the_vehicles_braking():
    """On the level, without a_2 (and so s_2), the vehicle's braking is ½ m_c v'c0², the
    same energy a_2 m_c g s_2 gives, and the account still closes."""
    kw = inputs_from_sheet(sheet("appendix_a"))
    r = throw(**kw)
    m_c, m_p = kw["vehicle_mass"], kw["pedestrian_mass"]
    acc = energy_account(_Hiding(r, "vehicle_decel", "vehicle_braking_distance"), m_c, m_p)
    v_after = float(r.vehicle_speed_after)
    assert round(v_after, 2) == 9.93
    assert acc.sinks["vehicle_braking"] == pytest.approx(0.5 * m_c * v_after**2, rel=1e-12)
    with_a2 = energy_account(r, m_c, m_p).sinks["vehicle_braking"]
    assert acc.sinks["vehicle_braking"] == pytest.approx(with_a2, rel=1e-9)
    assert acc.complete and abs(acc.residual) < 1e-9 * acc.vehicle_ke


def test_sheet_convention_is_named_sheet_and_books_its_excess():
    """Appendix A under the sheet's convention: the vehicle leaves at 9.95 m/s, not
    momentum's 9.93; the account names the convention "sheet" and books the KE it adds."""
    kw = inputs_from_sheet(sheet("appendix_a"))
    m_c, m_p = kw["vehicle_mass"], kw["pedestrian_mass"]
    r = throw(**kw, vehicle_convention="sheet")
    acc = energy_account(r, m_c, m_p)
    v_after, v_cx = float(r.vehicle_speed_after), float(r.impact.vehicle_vx)
    assert (round(v_after, 2), round(v_cx, 2)) == (9.95, 9.93)
    assert acc.vehicle_convention == "sheet"
    assert acc.sources["sheet_excess"] == pytest.approx(0.5 * m_c * (v_after**2 - v_cx**2))
    assert energy_account(throw(**kw), m_c, m_p).vehicle_convention == "momentum"


@given(S.vehicle_mass, S.pedestrian_mass, S.angle, S.restitution, S.speed)
def test_frictionless_closed_form(mc, mp, gamma, e, v):
    """Eq 5 at μ = 0 over ½ m_c v_c² is (m̄/m_c) cos²γ (1 - e²); over ½ m̄ v_n² it is 1 - e²."""
    eq5 = ke_loss(v, mc, mp, gamma, e, 0.0)
    assert 100.0 * eq5 / (0.5 * mc * v**2) == pytest.approx(
        ke_loss_percent_frictionless(mc, mp, gamma, e), rel=1e-12, abs=1e-15
    )
    assert eq5 == pytest.approx((1.0 - e**2) * normal_energy(v, mc, mp, gamma), rel=1e-12, abs=1e-9)


def test_frictionless_cap_onebox_child_10_degrees():
    """The 'levels off' of the OneBox section: the cap at e = 0 is 0.94 % at 10°."""
    assert (
        round(float(ke_loss_percent_frictionless(2350.0, 23.0, np.radians(10.0), 0.0)), 2) == 0.94
    )


def test_plot_energy_split_draws_the_account_and_names_missing_terms():
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    from pedthrow.present.plotting import plot_energy_split

    kw = inputs_from_sheet(sheet("appendix_a"))
    r = throw(**kw)
    fig, ax = plt.subplots()
    table = plot_energy_split(ax, r, kw["vehicle_mass"], kw["pedestrian_mass"])
    assert set(table.term) >= {"contact_dissipation", "braking_work_contact", "vehicle_braking"}
    assert abs(table.attrs["relative_residual"]) < 1e-12
    labels = [t.get_text() for t in ax.get_yticklabels()]
    assert "sink: contact: braking work" in labels
    plt.close(fig)

    class NoVehicle:
        def __getattr__(self, name):
            if name in ("vehicle_decel", "vehicle_braking_distance", "vehicle_speed_after"):
                return None
            return getattr(r, name)

    fig, ax = plt.subplots()
    table = plot_energy_split(ax, NoVehicle(), kw["vehicle_mass"], kw["pedestrian_mass"])
    assert table.attrs["relative_residual"] is None
    assert "incomplete" in ax.get_xlabel()
    assert any(t.get_text().strip().startswith("not known") for t in ax.texts)
    plt.close(fig)


def test_normal_energy_and_the_frictionless_loss_take_any_real_number():
    """Inputs are converted to floats: a Decimal or a Fraction (as read from a table) gives
    the float's answer, a float array."""
    from decimal import Decimal
    from fractions import Fraction

    expected = normal_energy(11.1, 1700.0, 75.7, 0.3)
    assert expected == pytest.approx(0.5 * (1700.0 * 75.7 / 1775.7) * (11.1 * np.cos(0.3)) ** 2)
    for v in (Decimal("11.1"), Fraction(111, 10)):
        got = normal_energy(v, 1700.0, 75.7, 0.3)
        assert got.dtype == np.float64 and got == expected
    pct = ke_loss_percent_frictionless(1700.0, 75.7, Decimal("0.3"), Fraction(1, 5))
    assert pct.dtype == np.float64 and pct == ke_loss_percent_frictionless(1700.0, 75.7, 0.3, 0.2)


def test_the_account_table_lists_sources_then_sinks_with_labels_and_both_percentages():
    """One row a term, in the order of SOURCES then SINKS: side, term, its description
    (LABELS), J, % of ½ m_c v_c² and of ½ m̄ v_c², and a range only for the contact's two
    terms (NaN elsewhere)."""
    from pedthrow.model.energy import LABELS, SINKS, SOURCES

    kw = inputs_from_sheet(sheet("appendix_a"))
    acc = energy_account(throw(**kw), kw["vehicle_mass"], kw["pedestrian_mass"])
    table = acc.table()
    assert list(table.columns) == [
        "side",
        "term",
        "description",
        "energy_J",
        "percent_of_vehicle_ke",
        "percent_of_reduced_ke",
        "low_J",
        "high_J",
    ]
    assert list(table.term) == [k for k, _ in SOURCES] + [k for k, _ in SINKS]
    assert list(table.side) == ["source"] * len(SOURCES) + ["sink"] * len(SINKS)
    assert list(table.description) == [LABELS[k] for k in table.term]
    book = {**acc.sources, **acc.sinks}
    assert list(table.energy_J) == [book[k] for k in table.term]
    np.testing.assert_allclose(table.percent_of_vehicle_ke, 100 * table.energy_J / acc.vehicle_ke)
    np.testing.assert_allclose(table.percent_of_reduced_ke, 100 * table.energy_J / acc.reduced_ke)
    m_bar = (
        kw["vehicle_mass"] * kw["pedestrian_mass"] / (kw["vehicle_mass"] + kw["pedestrian_mass"])
    )
    assert acc.reduced_ke == pytest.approx(0.5 * m_bar * kw["vehicle_speed"] ** 2, rel=1e-12)
    ranged = table.set_index("term")[["low_J", "high_J"]]
    for key in ("braking_work_contact", "contact_dissipation"):
        assert tuple(ranged.loc[key]) == pytest.approx(acc.ranges[key])
    assert ranged.drop(["braking_work_contact", "contact_dissipation"]).isna().all().all()


def test_a_nan_field_is_unknown_like_a_missing_one():
    """A result that holds NaN for a_2, s_2 and v'_c0 (a partial case) books the vehicle's
    braking as unknown (None), as when the fields are absent, not as a NaN number."""
    kw = inputs_from_sheet(sheet("appendix_b"))
    names = ("vehicle_decel", "vehicle_braking_distance", "vehicle_speed_after")
    partial = _Hiding(throw(**kw), **dict.fromkeys(names, np.nan))
    acc = energy_account(partial, kw["vehicle_mass"], kw["pedestrian_mass"])
    assert acc.sinks["vehicle_braking"] is None
    assert not acc.complete and acc.residual is None


def test_without_a_contact_the_reduced_ke_is_at_the_impact_speed():
    """Appendix B has no contact phase (t_0 = x_L = 0): v_c is read from ½ m_c v_c²."""
    kw = inputs_from_sheet(sheet("appendix_b"))
    r = throw(**kw)
    assert float(r.contact_time) == 0.0
    m_c, m_p = kw["vehicle_mass"], kw["pedestrian_mass"]
    acc = energy_account(r, m_c, m_p)
    m_bar = m_c * m_p / (m_c + m_p)
    assert acc.reduced_ke == pytest.approx(0.5 * m_bar * kw["vehicle_speed"] ** 2, rel=1e-12)


def test_the_normal_energy_is_computed_in_double_precision_whatever_the_angle_s_type():
    single = np.float32(0.3)
    assert normal_energy(10.0, 1500.0, 70.0, single) == normal_energy(
        10.0, 1500.0, 70.0, float(single)
    )
