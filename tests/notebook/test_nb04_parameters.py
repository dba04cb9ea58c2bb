"""Notebook 04 (OneBox–Toor) rerun with another pedestrian, other speeds, a 5° grille and
μ > 0 says what it computed, and only that. The package functions behind its texts and tables
(:mod:`pedthrow.paper.onebox`) are tested in tests/paper/test_onebox.py."""

from __future__ import annotations

import io
import re

import nbformat
import pandas as pd
import pytest

from pedthrow.notebook import build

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
