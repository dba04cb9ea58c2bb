"""pedthrow.paper.onebox: notebook 04's (OneBox–Toor) tables and texts for any parameters say
what was computed, and only that (which case the paper's printed values belong to, the
exponent at the run's speeds, the closed form only where it applies, trends over physical e).
A rerun of the notebook itself is in tests/notebook/test_nb04_parameters.py."""

from __future__ import annotations

import numpy as np
import pandas as pd
import pytest

from pedthrow import data
from pedthrow.analysis.fit import restitution_series
from pedthrow.model.formulas import TOOR_B, toor_araszewski_distance
from pedthrow.model.impact import impact, reduced_mass
from pedthrow.notebook import params
from pedthrow.paper import onebox

PAPER = params.defaults("04_onebox_toor")
CHILD = dict(
    vehicle_mass=data.vehicle("OneBox").get("mass_kg"),
    pedestrian_mass=data.pedestrian("child6").get("mass_kg"),
    launch_height=data.pedestrian("child6").get("cg_height_m"),
    vehicle_decel=data.vehicle("OneBox").get("decel_g"),
    ground_drag=0.6,
)


def _changed(**values):
    return params.notebook_case("04_onebox_toor", **values).changed


# --- which printed values belong to the case (P7) --------------------------------------------


def test_the_printed_values_belong_only_to_the_papers_vehicle_pedestrian_fp_and_mu():
    assert onebox.printed_for(_changed(), PAPER) == ""
    # the speeds, the angles and the t_0 tested choose rows, not the case printed
    assert (
        onebox.printed_for(_changed(speeds_kmh=[20.0, 50.0], grille_angles_deg=[0.0]), PAPER) == ""
    )
    assert onebox.printed_for(_changed(pedestrian="male50"), PAPER) == "OneBox, child6"
    assert onebox.printed_for(_changed(ground_drag=0.45, impulse_ratio=0.1), PAPER) == (
        "f_p = 0.6, μ = 0"
    )


# --- the exponent over the run's speeds, and what was skipped (P7, P9) ------------------------


def test_the_exponent_is_computed_at_the_runs_speeds_and_says_which():
    table, skipped = onebox.exponent_table(
        np.array([30.0, 55.0, 80.0]) / 3.6,
        [0.0, 0.5],
        [0.0],
        contact_distance=0.0,
        impulse_ratio=0.0,
        **CHILD,
    )
    assert list(table.index) == [30.0, 55.0, 80.0] and not skipped
    text = onebox.exponent_text(table, skipped, 0.0)
    assert "over 30–80 km/h" in text and "20–50" not in text


def test_the_exponent_text_follows_the_values_it_states():
    below = pd.DataFrame({"e = 0, 0°": [0.55, 0.52]}, index=[20.0, 50.0])
    above = pd.DataFrame({"e = 0, 0°": [0.62, 0.52]}, index=[20.0, 50.0])
    assert "all below Eq 8's" in onebox.exponent_text(below, [], 0.0)
    text = onebox.exponent_text(above, [], 0.0)
    assert "**not** all below" in text and "(at or above it for e = 0, 0°)" in text
    assert "needs e to fall" not in text and f"{TOOR_B}" in text


def test_mu_above_zero_skips_only_the_pair_that_would_create_energy():
    """μ = 0.1 at a vertical front makes Eq 5 negative at e = 1 only: e < 1 is computed."""
    table, skipped = onebox.exponent_table(
        np.array([20.0, 50.0]) / 3.6,
        [0.0, 0.5, 1.0],
        [0.0, 10.0],
        contact_distance=0.0,
        impulse_ratio=0.1,
        **CHILD,
    )
    assert [(a, e) for a, e, _ in skipped] == [(0.0, 1.0)]
    assert {"e = 0, 0°", "e = 0.5, 0°", "e = 1, 10°"} <= set(table.columns)
    assert "e = 1, 0°" not in table.columns
    text = onebox.exponent_text(table, skipped, 0.1)
    assert "Not computed (μ = 0.1): e = 1 at 0° (" in text and "every other pair was" in text


# --- the loss and its closed form (P8, P9) ----------------------------------------------------


def _series(angle, mu, speeds=(20.0, 50.0)):
    v = np.asarray(speeds) / 3.6
    return restitution_series(
        v,
        toor_araszewski_distance(v),
        impact_angle=np.radians(angle),
        contact_distance=0.0,
        lower=-0.5,
        impulse_ratio=mu,
        **CHILD,
    )


def test_the_closed_form_is_taken_at_each_series_own_angle():
    """A 5° series gets the closed form at 5° (it was taken at 0° for any angle but 10°)."""
    series = {"0 deg": _series(0.0, 0.0), "5 deg": _series(5.0, 0.0)}
    angles = {"0 deg": 0.0, "5 deg": 5.0}
    loss = onebox.loss_table(series, angles, CHILD["vehicle_mass"], CHILD["pedestrian_mass"], 0.0)
    ok = loss.e >= 0
    assert np.allclose(
        loss["KE loss % (model)"][ok], loss["KE loss % (closed form)"][ok], rtol=1e-12
    )
    assert np.allclose(loss["loss / ½ m̄ v_n²"], loss["1 - e²"], rtol=1e-12)
    five = loss[loss.series == "5 deg"]["cap at e = 0, %"].iloc[0]
    assert five == pytest.approx(100 * 23.0 / (2350.0 + 23.0) * np.cos(np.radians(5.0)) ** 2)
    text = onebox.loss_text(loss, angles, 0.0, asserted=True)
    assert "5°: **0.962 %**" in text and "(asserted" in text


def test_with_mu_the_closed_form_does_not_apply_and_is_not_shown_or_claimed():
    """Eq 5 with μ ≠ 0 is the energy the contact takes (the momentum balance's drop): its
    ratio to ½ m̄ v_n² is (1 + e)[(1 − e) + 2μ tan γ − (1 + e)μ²], not 1 − e², so the μ = 0 closed
    form is left out rather than shown beside it."""
    mu = 0.1
    series = {"0 deg": _series(0.0, mu), "10 deg": _series(10.0, mu)}
    angles = {"0 deg": 0.0, "10 deg": 10.0}
    loss = onebox.loss_table(series, angles, CHILD["vehicle_mass"], CHILD["pedestrian_mass"], mu)
    assert not {"KE loss % (closed form)", "cap at e = 0, %", "1 - e²"} & set(loss.columns)
    r = np.tan(np.radians(loss.series.map(angles).to_numpy(float)))
    e = loss.e.to_numpy()
    assert np.allclose(loss["loss / ½ m̄ v_n²"], (1 + e) * ((1 - e) + 2 * mu * r - (1 + e) * mu**2))
    ten = loss[(loss.series == "10 deg") & (loss.e >= 0)].iloc[0]
    res = impact(
        ten.speed_kmh / 3.6,
        CHILD["vehicle_mass"],
        CHILD["pedestrian_mass"],
        np.radians(10.0),
        ten.e,
        mu,
    )
    v_n = ten.speed_kmh / 3.6 * np.cos(np.radians(10.0))
    half = 0.5 * reduced_mass(CHILD["vehicle_mass"], CHILD["pedestrian_mass"]) * v_n**2
    assert float(res.ke_drop) / half == pytest.approx(ten["loss / ½ m̄ v_n²"], rel=1e-10)
    assert abs(ten["loss / ½ m̄ v_n²"] - (1 - ten.e**2)) > 0.01  # not the μ = 0 closed form
    text = onebox.loss_text(loss, angles, mu, asserted=False)
    assert "does not apply" in text and "asserted" not in text and "equals" not in text


# --- the trend claims over physical e only ------------------------------------------------------


def test_a_trend_leaves_out_the_speeds_without_a_physical_e_and_says_so():
    frame = pd.DataFrame(
        {"restitution": [0.1, 0.05, np.nan], "physical": [True, True, False]},
        index=[20.0, 30.0, 40.0],
    )
    holds, gaps = onebox.trend({"10°": frame}, "restitution", -1)
    assert holds is True and gaps == {"10°": [40.0]}
    assert (
        onebox.trend_label("e falls", gaps) == "e falls, physical e only (left out: 10°: 40 km/h)"
    )
    assert onebox.trend({"10°": frame.iloc[:1]}, "restitution", -1)[0] is None
    assert onebox.trend_label("e falls", {}) == "e falls"


# --- the texts in full: what a reader of notebook 04 reads ------------------------------------


def _exponents(values: dict, speeds=(20.0, 50.0)):
    return pd.DataFrame(values, index=list(speeds))


def test_the_exponent_text_in_full_below_at_and_above_eq_8():
    below = _exponents({"e = 0": [0.55, 0.58], "e = 0.2": [0.50, 0.6146]})
    assert onebox.exponent_text(below, [], 0.0, b=0.6147) == (
        "Model exponent at constant e over 20–50 km/h: **0.500 to 0.615**, all below Eq 8's "
        "**0.6147**: at every e computed the model's throw distance grows faster with speed than "
        "Eq 8's, so a match to Eq 8 at every speed needs e to fall as the speed rises."
    )
    # a value equal to b is not below it, and the columns at or above it are named, in order
    assert "**not** all below" in onebox.exponent_text(
        _exponents({"e = 0": [0.55, 0.6147]}), [], 0.0, b=0.6147
    )
    at = _exponents({"e = 0": [0.55, 0.6147], "e = 0.1": [0.5, 0.6], "e = 0.2": [0.7, 0.5]})
    assert onebox.exponent_text(at, [], 0.0, b=0.6147) == (
        "Model exponent at constant e over 20–50 km/h: **0.500 to 0.700**, **not** all below "
        "Eq 8's **0.6147** (at or above it for e = 0, e = 0.2): where it is not below, the "
        "model's throw grows no faster than Eq 8's, and a falling e does not follow from the "
        "exponents alone."
    )


def test_the_exponent_text_at_one_speed_and_with_pairs_not_computed():
    one = _exponents({"e = 0": [0.55]}, speeds=(30.0,))
    skipped = [(0.0, 1.0, "creates energy"), (10.0, 0.9, "creates energy"), (0.0, 0.5, "no e")]
    assert onebox.exponent_text(one, skipped, 0.1, b=0.6147) == (
        "Model exponent at constant e at 30 km/h: **0.550 to 0.550**, all below Eq 8's "
        "**0.6147**: at every e computed the model's throw distance grows faster with speed than "
        "Eq 8's, so a match to Eq 8 at every speed needs e to fall as the speed rises. Not "
        "computed (μ = 0.1): e = 1 at 0°, e = 0.9 at 10° (creates energy); e = 0.5 at 0° (no e); "
        "every other pair was."
    )
    assert onebox.exponent_text(_exponents({}), skipped[:1], 0.1) == (
        "No exponent computed. Not computed (μ = 0.1): e = 1 at 0° (creates energy); every other "
        "pair was."
    )
    assert onebox.exponent_text(_exponents({}), [], 0.0) == "No exponent computed."


def _losses(rows):
    cols = ["series", "e", "cap at e = 0, %", "loss / ½ m̄ v_n²"]
    return pd.DataFrame(rows, columns=cols)


def test_the_loss_text_in_full_for_mu_zero_asserted_or_not():
    angles = {"0°": 0.0, "10°": 10.0}
    loss = _losses([("0°", 0.2, 49.0, 0.96), ("0°", -0.1, 49.0, 0.99), ("10°", 0.3, 47.5, 0.91)])
    assert onebox.loss_text(loss, angles, 0.0, asserted=True) == (
        "The closed form equals the model's Eq 5 percentage to 1e-12 (asserted at the rows "
        "with e ≥ 0); the loss over ½ m̄ v_n² equals 1 − e² (asserted). The cap at e = 0 is "
        "10°: **47.500 %**, 0°: **49.000 %**."
    )
    physical = loss[loss.e >= 0]
    assert onebox.loss_text(physical, angles, 0.0, asserted=True) == (
        "The closed form equals the model's Eq 5 percentage to 1e-12 (asserted); the loss over "
        "½ m̄ v_n² equals 1 − e² (asserted). The cap at e = 0 is 10°: **47.500 %**, "
        "0°: **49.000 %**."
    )
    # e = 0 itself is physical: the closed form holds there, nothing is left out
    at_zero = _losses([("0°", 0.0, 49.0, 1.0)])
    assert onebox.loss_text(at_zero, {"0°": 0.0}, 0.0, asserted=True) == (
        "The closed form equals the model's Eq 5 percentage to 1e-12 (asserted); the loss over "
        "½ m̄ v_n² equals 1 − e² (asserted). The cap at e = 0 is 0°: **49.000 %**."
    )
    assert onebox.loss_text(loss, angles, 0.0, asserted=False) == (
        "The closed form is shown beside the model's Eq 5 percentage (not asserted). The cap at "
        "e = 0 is 10°: **47.500 %**, 0°: **49.000 %**."
    )


def test_the_loss_text_in_full_with_friction():
    loss = _losses([("5°", 0.2, None, 1.0236), ("5°", 0.4, None, 0.9429)])
    assert onebox.loss_text(loss, {"5°": 5.0}, 0.1, asserted=False) == (
        "With μ = 0.1 the closed form (μ = 0 only) does not apply and is not shown: Eq 5's "
        "bracket gains 2μ tan γ − (1 + e)μ², so the loss is no longer (1 − e²) of ½ m̄ v_n². "
        "Here it is **0.9429 to 1.0236** of ½ m̄ v_n² (the model's Eq 5)."
    )


def test_the_exponent_table_names_its_speeds_in_km_h_and_why_a_pair_was_skipped():
    table, skipped = onebox.exponent_table(
        np.array([50.0, 20.0, 33.333]) / 3.6,
        [0.0, 1.0],
        [0.0],
        contact_distance=0.0,
        impulse_ratio=0.1,
        **CHILD,
    )
    assert table.index.name == "speed, km/h" and list(table.index) == [20.0, 33.3, 50.0]
    assert skipped == [
        (0.0, 1.0, "a larger impulse ratio makes Eq 5 negative: the contact would create energy")
    ]


def test_the_loss_table_is_numbered_row_by_row_over_every_series():
    angles = {"0°": 0.0, "10°": 10.0}
    series = {name: _series(a, 0.0) for name, a in angles.items()}
    loss = onebox.loss_table(series, angles, CHILD["vehicle_mass"], CHILD["pedestrian_mass"], 0.0)
    assert list(loss.index) == [0, 1, 2, 3] and list(loss.series) == ["0°", "0°", "10°", "10°"]


def test_a_vehicle_alone_changed_names_the_papers_vehicle_and_pedestrian():
    assert onebox.printed_for(_changed(vehicle="SUV"), PAPER) == "OneBox, child6"


def test_a_flat_series_neither_rises_nor_falls_and_every_gap_is_named():
    flat = pd.DataFrame(
        {"restitution": [0.1, 0.1, 0.05], "physical": [True, True, True]}, index=[20.0, 30.0, 40.0]
    )
    assert onebox.trend({"0°": flat}, "restitution", -1)[0] is False
    assert onebox.trend({"0°": flat}, "restitution", 1)[0] is False
    flat_then_rising = flat.assign(restitution=[0.1, 0.1, 0.2])
    assert onebox.trend({"0°": flat_then_rising}, "restitution", 1)[0] is False
    gaps = {"0°": [20.0, 30.0], "10°": [40.0]}
    assert onebox.trend_label("e falls", gaps) == (
        "e falls, physical e only (left out: 0°: 20, 30 km/h; 10°: 40 km/h)"
    )
