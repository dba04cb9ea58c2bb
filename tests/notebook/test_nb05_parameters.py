"""Notebook 05 rerun with parameters that are not the paper's (the reviewer's run B: a 7 m
throw, a narrow f_p, sliding reversal allowed; with the male50 preset, whose cg height 0.959 m
the default launch_height_m 0.6:0.7, chosen for the paper's child6, leaves out): its texts,
tables, checks and the `make run` summary are this case's. One rerun (papermill, small
samples), read by every test; the texts of the notebook source are read without running it."""

from __future__ import annotations

import html
import io
import re

import nbformat
import pandas as pd
import pytest

from pedthrow.analysis.plausibility import classify_projection, sliding_rule_applies
from pedthrow.notebook import build
from pedthrow.paths import NOTEBOOKS

pytestmark = pytest.mark.notebook_runs

STEM = "05_speed_from_throw"
PARAMS = {
    "throw_distance_m": "7.0",
    "ground_drag": "0.55:0.65",
    "allow_sliding_reversal": "True",
    "samples": "20000",
    "pedestrian": "male50",
}


@pytest.fixture(scope="module")
def run(tmp_path_factory):
    out_dir = tmp_path_factory.mktemp("nb05")
    args = [a for k, v in PARAMS.items() for a in ("-p", k, v)]
    out, err = io.StringIO(), io.StringIO()
    code = build.run("05", "pedthrow", 600, args, out_dir, page=False, out=out, err=err)
    assert code == 0, err.getvalue()
    nb = nbformat.read(out_dir / f"{STEM}.ipynb", as_version=4)
    shown = []
    for cell in nb.cells:
        for o in cell.get("outputs", []):
            d = o.get("data", {})
            shown += [d.get("text/markdown", ""), d.get("text/plain", "")]
            shown.append(html.unescape(d.get("text/html", "")))  # tables in full
            shown.append(o.get("text", ""))
    checks = pd.read_csv(out_dir / "figures" / "checks" / f"{STEM}.csv", keep_default_na=False)
    sens = pd.read_csv(out_dir / "figures" / "ext_speed_sensitivity.csv")
    return {
        "summary": out.getvalue(),
        "shown": "\n".join(shown),
        "checks": checks,
        "sensitivity": sens,
    }


def _markdown_source() -> str:
    text = (NOTEBOOKS / f"{STEM}.py").read_text(encoding="utf-8")
    cells = re.split(r"^# %%", text, flags=re.M)
    return "\n".join(c for c in cells if c.startswith(" [markdown]"))


def test_no_static_text_states_this_case_s_projection_or_rejected_share():
    """What depends on the case is computed; the static text states none of it (P10)."""
    md = _markdown_source()
    assert "about a third" not in md
    assert "applies here because this is a forward projection" not in md
    assert "like this one" not in md and "for this forward projection" not in md


def test_the_summary_describes_this_case_not_the_demo(run):
    """The run summary quotes this case's projection and warnings, not the SUV demo's (P10)."""
    summary = run["summary"]
    assert "Projection: forward" in summary
    assert "Projection: wrap" not in summary and "e 0.2–0.6" not in summary
    assert "wrap projection: e and μ are effective" not in summary
    assert "sliding reversal allowed" in summary  # this case's own warning


def test_the_rejected_share_and_the_toor_text_are_this_case_s(run):
    shown = run["shown"]
    assert "none" in shown and "this run keeps them" in shown
    share = re.search(r"\d+ of the (\d+) samples accepted without the rule \(([\d.]+) %\)", shown)
    assert share is not None and int(share.group(1)) == 20000
    assert "it applies here, this case being a forward projection" in shown


def test_the_runs_are_labelled_by_the_rule_each_used_and_the_text_follows(run):
    """This run keeps μ > μ_c: its row says so, the comparison row rejects them, and the text
    does not say the admissible run has no downward launch (P12)."""
    shown = run["shown"]
    row = r"<td>{}</td>\s*<td>{}</td>"
    assert re.search(row.format("this run: μ > μ_c kept", "True"), shown)
    assert re.search(row.format("comparison: μ > μ_c rejected", "False"), shown)
    assert "admissible (μ ≤ μ_c), default" not in shown
    assert "the admissible run has none below" not in shown
    down = re.search(r"Of the run that keeps them, ([\d.]+) % of the samples launch", shown)
    assert down is not None and float(down.group(1)) > 0  # a 7 m throw: some launch downwards


def test_the_paper_s_interval_is_not_compared_with_another_case(run):
    """The 50 km/h of Appendix B belongs to the paper's case only: "no data" here (P11); the
    rejection check names the run that applies the rule."""
    checks = run["checks"].set_index("quantity")
    # the pedestrian is not the paper's: the label says which case it is (params.tag)
    inside = checks.loc[
        "Appendix B speed (50 km/h) inside the 5th–95th percentile interval "
        "(OneBox, male50; the paper's: OneBox, child6)"
    ]
    assert (inside.status, inside.why) == ("no data", "not the paper's case")
    reversal = checks[checks.index.str.startswith("samples above the critical impulse ratio")]
    assert len(reversal) == 1 and "comparison run" in reversal.index[0]
    assert reversal.status.iloc[0] == "reproduced"


def test_the_model_text_states_the_default_sliding_rule_as_the_code_applies_it():
    """pedthrow's default rejects μ > μ_c for a forward (or unknown) projection and keeps them
    for a wrap; the notebook's own default (allow_sliding_reversal = False) rejects them
    whatever the projection (P3)."""
    forward = classify_projection(0.65, 1.021, 0.0)
    wrap = classify_projection(0.959, 0.965, 1.34)
    assert (forward.kind, wrap.kind) == ("forward", "wrap")
    assert sliding_rule_applies(forward) and sliding_rule_applies(None)
    assert not sliding_rule_applies(wrap)
    assert sliding_rule_applies(wrap, choice=True)  # allow_sliding_reversal = False
    md = " ".join(_markdown_source().replace("#", " ").split())
    assert "default includes every sample" not in md
    assert (
        "For a forward projection (the paper's case is one) or an unknown one, where μ is a "
        "friction, pedthrow's default rejects every sample whose impulse ratio μ exceeds the "
        "critical ratio μ_c"
    ) in md
    assert "for a wrap, where μ is an effective value, pedthrow's default keeps them" in md
    assert (
        "`False` (the notebook's default) rejects them whatever the projection, a wrap "
        "included, `True` keeps them"
    ) in md


def test_a_default_range_the_pedestrian_contradicts_is_warned_first_in_the_summary(run):
    """male50's cg height lies outside the default launch_height_m: the run says so in bold,
    before its results, and the summary quotes it whole; the vehicle is the paper's, so its
    grille_angle_deg is not warned (P2)."""
    summary = run["summary"]
    results = summary.split("results:\n", 1)[1].splitlines()
    assert results[0].strip() == (
        "Warning: launch_height_m is at its default 0.6:0.7, chosen for the paper's child6, "
        "and the male50 preset's cg height 0.959 m lies outside it: give a range for this "
        "case, -p launch_height_m LOW:HIGH around 0.959."
    )
    assert "Impact speed: median" in results[1]
    assert "grille_angle_deg is at its default" not in summary
    shown = run["shown"]
    assert shown.index("**Warning: launch_height_m") < shown.index("**Impact speed")


def test_the_sensitivity_table_and_its_csv_give_angles_in_degrees(run):
    """grille_angle_deg 0:10 is 0 to 10°: the table and the figure's CSV show it so, the unit
    in the row's label, never the model's radians (0.036 to 0.169) unlabelled (P5)."""
    sens = run["sensitivity"].set_index("input")
    assert "impact_angle" not in sens.index
    angle = sens.loc["impact_angle, °"]
    assert 0.3 < angle.low_value < angle.high_value < 10  # degrees: radians would be < 0.175
    assert "launch_height, m" in sens.index
    shown = run["shown"]
    assert "impact_angle, °" in shown
    assert re.search(r"<th>impact_angle, °</th>\s*<td>\d\.\d+</td>", shown)  # row label
