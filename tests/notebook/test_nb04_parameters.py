"""Notebook 04 (OneBox–Toor) with other parameters says what it computed, and only that.

The package functions behind its texts and tables (:mod:`pedthrow.paper.onebox`) are tested
directly; one rerun of the notebook, with another pedestrian, other speeds, a 5° grille and
μ > 0, checks what it shows.
"""

from __future__ import annotations

import io
import re

import nbformat
import numpy as np
import pandas as pd
import pytest

from pedthrow import data
from pedthrow.analysis.fit import restitution_series
from pedthrow.model.formulas import TOOR_B, toor_araszewski_distance
from pedthrow.model.impact import impact, reduced_mass
from pedthrow.notebook import build, params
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


# --- one rerun: another pedestrian, other speeds, a 5° grille, μ > 0 ---------------------------

RERUN = [
    "-r",
    "pedestrian",
    "male50",
    "-y",
    "speeds_kmh: [20, 50, 60]",
    "-y",
    "grille_angles_deg: [0, 5, 10]",
    "-p",
    "impulse_ratio",
    "0.05",
]


@pytest.fixture(scope="module")
def rerun(tmp_path_factory):
    out = tmp_path_factory.mktemp("nb04")
    err = io.StringIO()
    code = build.run("04", "pedthrow", 600, RERUN, out, page=False, out=io.StringIO(), err=err)
    assert code == 0, err.getvalue()[-3000:]
    nb = nbformat.read(out / "04_onebox_toor.ipynb", as_version=4)
    shown = "\n".join(
        str(o.get("data", {}).get(k, "")) + str(o.get("text", ""))
        for c in nb.cells
        for o in c.get("outputs", [])
        for k in ("text/markdown", "text/plain")
    )
    return out, shown


def test_the_rerun_states_its_own_speeds_angles_and_mu(rerun):
    _, shown = rerun
    assert "over 20–60 km/h" in shown and "over 20–50 km/h" not in shown
    assert "Not computed (μ = 0.05): e = 1 at 0°" in shown  # and only that pair
    assert "closed form (μ = 0 only) does not apply" in shown
    assert "(asserted" not in shown and "to 1e-12" not in shown
    assert "e = 0, 5°" in shown  # the 5° series, computed at 5°


def test_the_rerun_compares_nothing_with_the_childs_printed_values(rerun):
    out, shown = rerun
    assert "printed 0.92" not in shown and "printed 0.069" not in shown
    assert "The readings are not tested" in shown
    checks = pd.read_csv(
        out / "figures" / "checks" / "04_onebox_toor.csv", dtype=str, keep_default_na=False
    )
    compared = checks[checks.quantity.str.contains(r"^(?:e|KE loss) at |solved|t_0")]
    assert len(compared) == 13 and (compared.status == "no data").all(), compared
    assert (compared.printed == "-").all()
    assert (compared.why.str.contains("its printed values are for OneBox, child6, μ = 0")).all()


def test_the_rerun_draws_the_legends_below_the_axes(rerun):
    """The legends of Figure 8's KE and restitution panels sit below the x-axis labels, where
    they cover neither the curves nor the printed diamonds at 20 km/h."""
    from pypdf import PdfReader

    out, _ = rerun
    found: dict[str, list[float]] = {}

    def visit(text, cm, tm, *_):
        if text.strip():
            found.setdefault(text.strip(), []).append(tm[5] * cm[3] + cm[5])

    PdfReader(out / "figures" / "fig8_onebox_toor.pdf").pages[0].extract_text(visitor_text=visit)
    axis_label = min(found["vehicle speed, km/h"])
    printed = [y for t, ys in found.items() if re.match(r"printed in the paper", t) for y in ys]
    assert len(printed) == 4 and max(printed) < axis_label
