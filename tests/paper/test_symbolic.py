"""The primer's derivations (pedthrow.paper.symbolic): textbook forms, limits, closed forms, the Eq
1
refit and the hand calculation of Appendix B."""

import math

import numpy as np
import pytest
import sympy as sp

from pedthrow import data
from pedthrow.analysis.fit import fit_throw
from pedthrow.model._validate import ParameterError
from pedthrow.model.impact import impact
from pedthrow.model.throw import throw
from pedthrow.paper import symbolic
from pedthrow.paper.sheet import inputs_from_sheet
from pedthrow.paper.symbolic import S

SHEET_A = inputs_from_sheet(data.sheet("appendix_a"))
SHEET_B = inputs_from_sheet(data.sheet("appendix_b"))
FIXED_A = {
    k: SHEET_A[k]
    for k in (
        "vehicle_speed",
        "vehicle_mass",
        "pedestrian_mass",
        "impact_angle",
        "launch_height",
        "vehicle_decel",
        "contact_distance",
    )
}
TABLE1 = (9.4, 17.5, 12.4)  # Table 1, MADYMO row (data/published/table1.csv)


def test_textbook_forms_equal_the_solution():
    assert symbolic.check_textbook_forms() == dict.fromkeys(
        ("normal impulse", "Eq 1", "Eq 2", "Eq 3", "Eq 4"), True
    )


def test_each_textbook_form_says_in_words_what_it_gives():
    forms = symbolic.textbook_forms()
    assert {name: (str(lhs), words) for name, (lhs, _, words) in forms.items()} == {
        "normal impulse": (
            "P_n",
            "the reduced mass times (1 + e) times the closing speed v_c cos γ, less the share "
            "of the braking impulse along the normal",
        ),
        "Eq 1": ("V_pn", "the pedestrian's normal velocity is P_n / m_p"),
        "Eq 2": ("V_pt", "its tangential velocity is μ times that (P_t = μ P_n)"),
        "Eq 3": (
            "V_cn",
            "the vehicle keeps its closing speed less P_n / m_c (and the braking share)",
        ),
        "Eq 4": ("V_ct", "the vehicle's tangential velocity loses μ P_n / m_c"),
    }


def test_a_wrong_textbook_form_is_caught(monkeypatch):
    forms = symbolic.textbook_forms()
    lhs, rhs, words = forms["Eq 3"]
    forms["Eq 3"] = (lhs, rhs.subs(S.P_B, 2 * S.P_B), words)  # braking share doubled
    monkeypatch.setattr(symbolic, "textbook_forms", lambda: forms)
    assert symbolic.check_textbook_forms()["Eq 3"] is False


def test_launch_direction_is_gamma_minus_atan_mu():
    d = symbolic.launch_direction()
    assert sp.simplify(d["tan theta (derived)"] - d["tan(gamma - atan mu)"]) == 0
    assert d["V_p^2 - (1 + mu^2) V_pn^2"] == 0


def test_eq5_peaks_at_the_critical_ratio_and_vanishes_at_mu_max():
    k = symbolic.ke_loss_vs_mu()
    assert sp.simplify(k["peak"] - k["critical ratio, no braking"]) == 0
    point = {S.gamma: 1.2, S.e: 0.4}
    assert any(abs(float((z - k["mu_max"]).subs(point))) < 1e-12 for z in k["zeros"])


def test_limiting_cases():
    lim = symbolic.limiting_cases()
    v, mc, mp, e = 13.0, 2000.0, 30.0, 0.3
    vertical = float(lim["V_p, gamma = 0"].subs({S.v_c: v, S.m_c: mc, S.m_p: mp, S.e: e}))
    assert vertical == pytest.approx(float(impact(v, mc, mp, 0.0, e, 0.0).launch_speed), 1e-14)
    assert lim["mu_c, gamma = 0"] == 0
    assert lim["V_pn - V_cn, e = 0, mu = mu_c"] == 0
    assert lim["V_pt - V_ct, e = 0, mu = mu_c"] == 0
    assert sp.simplify(lim["KE_loss, e = 0, mu = mu_c"] - S.m_bar * S.v_c**2 / 2) == 0
    assert lim["P_n, gamma -> 90"] == 0
    assert lim["mu_c, gamma -> 90"] == sp.oo
    assert sp.simplify(lim["mu_c P_n, gamma -> 90"] - S.m_bar * S.v_c) == 0
    # the heavy vehicle keeps the braking term: P_B / (m_c + m_p) -> -f_c g t_0
    heavy = lim["V_pn, m_c -> oo"]
    assert sp.simplify(heavy - ((1 + S.e) * S.v_c - S.f_c * S.g * S.t_0) * sp.cos(S.gamma)) == 0


def test_closed_form_throw_and_searle():
    c = symbolic.throw_closed_form()
    assert c["difference"] == 0
    assert c["stated at Searle's speed, minus s_p"] == 0
    assert c["slope of the denominator at tan(theta) = f_p"] == 0
    s_p = sp.Symbol("s_p", positive=True)
    least = sp.sqrt(2 * S.f_p * S.g * s_p / (1 + S.f_p**2))  # Searle's v_min
    assert sp.simplify(c["least speed, x_L = h = 0"] - least) == 0


@pytest.mark.parametrize("inputs", [SHEET_A, SHEET_B], ids=["Appendix A", "Appendix B"])
def test_closed_form_equals_the_package_when_unclipped(inputs):
    run = throw(**inputs)
    closed = sp.lambdify(
        (symbolic.V_P, symbolic.THETA, S.f_p, S.h, S.g, symbolic.X_L),
        symbolic.throw_closed_form()["stated"],
    )
    value = closed(
        float(run.launch_speed),
        float(run.launch_angle),
        inputs["ground_drag"],
        inputs["launch_height"],
        9.81,
        inputs["contact_distance"],
    )
    assert value == pytest.approx(float(run.throw_distance), rel=1e-12)


def test_refit_with_the_derived_eq1_is_the_package_fit():
    mine = symbolic.fit_under_eq1_form("derived", *TABLE1, **FIXED_A)
    theirs = fit_throw(*TABLE1, **FIXED_A)
    assert mine["restitution"] == theirs.restitution == 1.0
    assert mine["impulse_ratio"] == pytest.approx(theirs.impulse_ratio, rel=1e-8)
    assert mine["ground_drag"] == pytest.approx(theirs.ground_drag, rel=1e-8)
    assert mine["launch_speed"] == pytest.approx(theirs.launch_speed, rel=1e-10)


def test_the_refit_runs_the_solver_as_fit_throw_does(monkeypatch):
    """Same bounds, method, scaling, tolerances and evaluation limit as fit_throw, from the
    start at the launch angle's μ and then the 8 grid starts (the solver stood in for: only
    how it is called is read here)."""
    from types import SimpleNamespace

    import scipy.optimize

    from pedthrow.analysis.fit import LOWER, UPPER

    calls = []

    def recording(fun, x0, **kw):
        calls.append((np.asarray(x0, float), kw))
        return SimpleNamespace(x=np.asarray(x0, float), cost=float(len(calls)))

    monkeypatch.setattr(scipy.optimize, "least_squares", recording)
    symbolic.fit_under_eq1_form("derived", *TABLE1, **FIXED_A)
    mu0 = np.tan(FIXED_A["impact_angle"] - np.radians(TABLE1[1]))
    grid = [[e, mu, fp] for e in (0.2, 0.8) for mu in (0.1, 1.0) for fp in (0.1, 0.6)]
    assert np.array([x0 for x0, _ in calls]) == pytest.approx(np.array([[0.5, mu0, 0.5], *grid]))
    for _, kw in calls:
        bounds = kw.pop("bounds")
        assert np.array_equal(bounds[0], LOWER) and np.array_equal(bounds[1], UPPER)
        assert kw == dict(
            method="trf", x_scale=[0.1, 0.1, 0.1], xtol=1e-15, ftol=1e-15, gtol=1e-15, max_nfev=2000
        )


def test_appendix_a_launch_speed_decides_eq1():
    """Appendix A row V_p0 = 9.27 m/s: the derived form refits to 9.271, the printed to 9.285
    (issue 10: the sheet discriminates by one printed digit)."""
    derived = symbolic.fit_under_eq1_form("derived", *TABLE1, **FIXED_A)
    printed = symbolic.fit_under_eq1_form("printed", *TABLE1, **FIXED_A)
    assert f"{derived['launch_speed']:.3f}" == "9.271"
    assert f"{printed['launch_speed']:.3f}" == "9.285"
    assert data.round_printed(derived["launch_speed"], 2) == "9.27"
    assert data.round_printed(printed["launch_speed"], 2) == "9.28"


def test_refit_rejects_an_unknown_form():
    with pytest.raises(ParameterError, match="form='typed'"):
        symbolic.fit_under_eq1_form("typed", *TABLE1, **FIXED_A)


HAND_STEPS = [
    ("speed in m/s", "m/s"),
    ("contact time", "s"),
    ("braking impulse during contact (Eq 7)", "N s"),
    ("reduced mass (Eq 6)", "kg"),
    ("normal impulse", "N s"),
    ("pedestrian's normal velocity (Eq 1)", "m/s"),
    ("launch speed", "m/s"),
    ("launch angle", "deg"),
    ("horizontal launch velocity", "m/s"),
    ("vertical launch velocity", "m/s"),
    ("vehicle speed after contact", "m/s"),
    ("vertical speed at landing", "m/s"),
    ("flight time", "s"),
    ("range", "m"),
    ("time to the ground", "s"),
    ("speed after the ground impact", "m/s"),
    ("slide", "m"),
    ("slide time", "s"),
    ("throw distance", "m"),
    ("pedestrian's time to rest", "s"),
    ("vehicle's braking distance", "m"),
    ("vehicle's travel", "m"),
    ("vehicle's time to rest", "s"),
    ("rest gap", "m"),
    ("throw distance in closed form (unclipped)", "m"),
    ("energy lost in the contact (Eq 5)", "J"),
]


def test_hand_calculation_of_appendix_b():
    table = symbolic.hand_calculation(SHEET_B, 50.0)
    assert list(table.columns) == [
        "step",
        "formula",
        "numbers",
        "value",
        "unit",
        "package",
        "difference",
        "error_bound",
    ]
    assert list(zip(table.step, table.unit, strict=True)) == HAND_STEPS
    assert table.formula.tolist()[:4] == [
        r"v_{c} = \frac{V_{kmh}}{3.6}",
        r"t_{0} = \frac{x_{L}}{v_{c}}",
        r"P_{B} = - t_{0} f_{c} g m_{c}",
        r"\bar{m} = \frac{m_{c} m_{p}}{m_{c} + m_{p}}",
    ]
    assert table.value[0] == 13.89 and table.package[0] == SHEET_B["vehicle_speed"]
    assert table.difference[0] == pytest.approx(13.89 - 50 / 3.6, abs=1e-15)
    assert table.numbers[0] == r"\frac{50}{3.6}"
    hand = table.set_index("step")
    assert hand.loc["reduced mass (Eq 6)", "package"] == pytest.approx(2350 * 23 / 2373, rel=1e-12)
    assert (hand["difference"].abs() <= 1.05 * hand["error_bound"]).all()
    printed = {r["key"]: r["printed"] for r in data.sheet("appendix_b")}
    for step, key in (
        ("throw distance", "throw_distance"),
        ("range", "range"),
        ("launch speed", "launch_speed"),
    ):
        assert data.round_printed(hand.loc[step, "value"], 2) == printed[key], step


def test_hand_calculation_catches_a_wrong_step(monkeypatch):
    """A slide without the factor 2 is further from the package than the rounding explains."""
    steps = symbolic._hand_steps()
    i = next(i for i, s in enumerate(steps) if s[0] == "slide")
    words, sym, formula, unit, key = steps[i]
    steps[i] = (words, sym, formula * 2, unit, key)
    monkeypatch.setattr(symbolic, "_hand_steps", lambda: steps)
    hand = symbolic.hand_calculation(SHEET_B, 50.0).set_index("step")
    assert hand.loc["slide", "difference"] > 100 * hand.loc["slide", "error_bound"]


def test_hand_calculation_without_gravity_uses_the_package_s_9_81(monkeypatch):
    """``gravity`` is optional, as in throw: without it the braking impulse is worked with
    g = 9.81 m/s², the value throw uses (the first three steps only, to be quick)."""
    steps = symbolic._hand_steps()[:3]
    monkeypatch.setattr(symbolic, "_hand_steps", lambda: steps)
    inputs = {k: v for k, v in SHEET_A.items() if k != "gravity"}
    hand = symbolic.hand_calculation(inputs, 40.0).set_index("step")
    braking = hand.loc["braking impulse during contact (Eq 7)"]
    assert braking["numbers"] == r"- 0.09991 \times 0.8 \times 9.81 \times 1700"
    assert braking["value"] == -1333.0 and braking["unit"] == "N s"
    assert braking["package"] == pytest.approx(-1.11 / (40 / 3.6) * 0.8 * 9.81 * 1700, rel=1e-12)


def test_the_balance_equations_are_named_body_and_direction():
    assert list(symbolic.balance_equations()) == [
        "pedestrian, normal",
        "pedestrian, tangential (P_t = μ P_n)",
        "vehicle, normal",
        "vehicle, tangential",
        "restitution (normal)",
    ]
    assert symbolic.balance_equations()["pedestrian, normal"] == sp.Eq(S.m_p * S.V_pn, S.P_n)


def test_hand_calculation_angles_in_degrees():
    hand = symbolic.hand_calculation(SHEET_A, 40.0).set_index("step")
    theta = float(throw(**SHEET_A).launch_angle_deg)
    assert hand.loc["launch angle", "package"] == pytest.approx(theta, rel=1e-12)
    assert hand.loc["launch angle", "value"] == pytest.approx(theta, abs=0.005)
    assert "76.6°" in hand.loc["launch angle", "numbers"]
    assert math.isclose(np.degrees(SHEET_A["impact_angle"]), 76.6)


def test_the_package_equals_every_derived_expression_on_random_cases():
    """What notebook 00 tabulates: each derived quantity against the package, the largest
    relative difference over seeded random cases, rounding only."""
    differences = symbolic.compare_with_code(n=20, seed=1)
    assert list(differences) == [
        "V_pn",
        "V_pt",
        "V_cn",
        "V_ct",
        "P_n",
        "V_px",
        "V_py",
        "V_cx",
        "KE_loss (Eq 5)",
        "critical ratio",
        "critical ratio (function)",
        "flight time",
        "range R",
        "landing speed",
        "speed after landing",
        "slide s",
    ]
    assert all(0.0 <= v < 1e-9 for v in differences.values()), differences


def test_the_papers_printed_forms_differ_from_the_derivation_in_eq1_only():
    """Notebook 00's verdict: as printed, Eq 2 to Eq 5 are the derivation; Eq 1 is not (its
    braking term sits inside the bracket m̄/m_p multiplies). Checked at random physical
    values, braking included."""
    forms = symbolic.paper_forms()
    assert list(forms) == ["Eq 1: V_pn", "Eq 2: V_pt", "Eq 3: V_cn", "Eq 4: V_ct", "Eq 5: KE_loss"]
    rng = np.random.default_rng(2)
    for _ in range(3):
        point = {
            S.v_c: rng.uniform(3, 25),
            S.m_c: rng.uniform(800, 3000),
            S.m_p: rng.uniform(15, 120),
            S.gamma: rng.uniform(0.1, 1.3),
            S.e: rng.uniform(0, 1),
            S.mu: rng.uniform(0.1, 1),
            S.P_B: -rng.uniform(100, 2000),
        }
        gap = {
            name: abs(float((derived - printed).subs(point))) / abs(float(derived.subs(point)))
            for name, (derived, printed, _) in forms.items()
        }
        assert gap["Eq 1: V_pn"] > 1e-3, gap
        assert all(gap[name] < 1e-12 for name in list(forms)[1:]), gap
    assert "inside the bracket" in forms["Eq 1: V_pn"][2]


@pytest.mark.parametrize(
    ("name", "bad", "message"),
    [
        ("vehicle_speed", 0.0, "vehicle_speed=0.0 is outside the allowed range (0, inf) m/s"),
        ("vehicle_mass", 0.0, "vehicle_mass=0.0 is outside the allowed range (0, inf) kg"),
        ("pedestrian_mass", -1.0, "pedestrian_mass=-1.0 is outside the allowed range (0, inf) kg"),
        ("impact_angle", 2.0, "impact_angle=2.0 is outside the allowed range [0, 1.5708) rad"),
        ("launch_height", -1.0, "launch_height=-1.0 is outside the allowed range [0, inf) m"),
        ("gravity", 0.0, "gravity=0.0 is outside the allowed range (0, inf) m/s²"),
        ("contact_distance", -1.0, "contact_distance=-1.0 is outside the allowed range [0, inf) m"),
        ("vehicle_decel", 0.0, "vehicle_decel=0.0 is outside the allowed range (0, inf) g"),
        ("contact_decel", -1.0, "contact_decel=-1.0 is outside the allowed range [0, inf)"),
    ],
)
def test_refit_refuses_each_input_outside_its_range_by_name_and_unit(name, bad, message):
    with pytest.raises(ParameterError) as err:
        symbolic.fit_under_eq1_form("derived", *TABLE1, **{**FIXED_A, name: bad})
    assert str(err.value) == message
