"""Notebooks 02 and 03 rerun with another case are not judged against the paper (review P4, P5).

A rerun with another vehicle (here 02 with the SUV, the reviewer's case) gets "no data: not the
paper's case" for every check against the paper's printed results; the method's self-check
stays. 02 and 03 run one pipeline (their code cells are the same), so the one rerun stands for
both; each passes its ``claims`` to every evaluation of the paper's claims.
"""

from __future__ import annotations

import ast
import io

import pandas as pd
import pytest

from pedthrow.notebook import build
from pedthrow.paths import NOTEBOOKS

pytestmark = pytest.mark.notebook_runs

SECTIONS = ("02_average_vehicle", "03_compact_car")


def _code(stem: str) -> list[str]:
    """The code cells after the parameters cell of notebook ``stem``'s jupytext source."""
    text = (NOTEBOOKS / f"{stem}.py").read_text(encoding="utf-8")
    after = text.split('# %% tags=["parameters"]', 1)[1].split("\n# %%", 1)[1]
    cells = after.split("\n# %%")
    return [c.split("\n", 1)[1].strip() for c in cells if not c.startswith(" [markdown]")]


def test_02_and_03_run_the_same_code_and_pass_their_claims_to_every_evaluation():
    assert _code(SECTIONS[0]) == _code(SECTIONS[1])
    calls = [
        node
        for node in ast.walk(ast.parse("\n".join(_code(SECTIONS[0]))))
        if isinstance(node, ast.Call)
        and isinstance(node.func, ast.Attribute)
        and node.func.attr in ("claims", "user_claims")
    ]
    assert {c.func.attr for c in calls} == {"claims", "user_claims"}
    for call in calls:
        assert [a.id for a in call.args if isinstance(a, ast.Name)] == ["sec", "claims"]


def test_02_with_the_suv_is_not_judged_against_the_average_vehicle(tmp_path):
    args = ["-p", "vehicle", "suv", "-y", "pedestrians: [male50]", "-y", "speeds_kmh: [30, 40, 50]"]
    out, err = io.StringIO(), io.StringIO()
    code = build.run("02", "pedthrow", 600, args, tmp_path, page=False, out=out, err=err)
    assert code == 0, err.getvalue()[-3000:]
    checks = pd.read_csv(
        tmp_path / "figures" / "checks" / "02_average_vehicle.csv", dtype=str, keep_default_na=False
    )
    paper = checks[~checks.quantity.str.startswith("self-check")]
    assert (
        len(paper) == 6
        and (paper.status == "no data").all()
        and (paper.expected == "no data").all()
    )
    assert paper.why.str.startswith("not the paper's case (computed for the SUV preset").all()
    assert not paper.reproduced.any()  # no mean f_p of 0.49 beside the paper's 0.42
    trip = checks[checks.quantity.str.startswith("self-check")]
    assert trip.status.tolist() == ["reproduced"]
    assert "has 1 fitted run" not in " ".join(checks.why)
    assert "vehicle = SUV (the paper's average)" in out.getvalue()
