"""Notebook 05 rerun with parameters that are not the paper's (the reviewer's run B: a 7 m
throw, a narrow f_p, sliding reversal allowed): its texts, tables, checks and the `make run`
summary are this case's. One rerun (papermill, small samples), read by every test; the
texts of the notebook source are read without running it."""

from __future__ import annotations

import html
import io
import re

import nbformat
import pandas as pd
import pytest

from pedthrow.notebook import build
from pedthrow.paths import NOTEBOOKS

pytestmark = pytest.mark.notebook_runs

STEM = "05_speed_from_throw"
PARAMS = {
    "throw_distance_m": "7.0",
    "ground_drag": "0.55:0.65",
    "allow_sliding_reversal": "True",
    "samples": "20000",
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
    return {"summary": out.getvalue(), "shown": "\n".join(shown), "checks": checks}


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
    inside = checks.loc["Appendix B speed (50 km/h) inside the 5th–95th percentile interval"]
    assert (inside.status, inside.why) == ("no data", "not the paper's case")
    reversal = checks[checks.index.str.startswith("samples above the critical impulse ratio")]
    assert len(reversal) == 1 and "comparison run" in reversal.index[0]
    assert reversal.status.iloc[0] == "reproduced"
