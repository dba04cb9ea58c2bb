"""Notebooks re-run with other parameters (``python -m pedthrow.notebook.build run``), as a reader
would.

* Every "Try it" prompt of every notebook is run with exactly the parameters it names
  (parsed from the notebook text by :func:`pedthrow.notebook.params.try_it_prompts`, so a new prompt
  is tested automatically) and must run to the end.
* Each section notebook (01-05) runs with at least three other parameter sets, one of them
  without data: it computes the case its parameters name and says how, or stops with one
  sentence; it never shows another case under this case's label.

The runs are papermill executions (a few seconds each), started two at a time by one
fixture (in threads of this process; one as a ``make run`` process); the tests then read their
executed notebooks. Marked ``notebook_runs``.
"""

from __future__ import annotations

import io
import json
import os
import re
import shlex
import subprocess
import sys
import traceback
from concurrent.futures import ThreadPoolExecutor
from pathlib import Path

import nbformat
import pandas as pd
import pytest

from pedthrow.notebook import build, params
from pedthrow.paths import FIGURES, NOTEBOOKS, ROOT

pytestmark = pytest.mark.notebook_runs

STEMS = sorted(p.stem for p in NOTEBOOKS.glob("[0-9][0-9]_*.py"))
FEW = {"samples": 20000}  # 05: fewer Monte Carlo samples where the prompt does not set them

# (notebook, parameters, expected: "ok" or "stops", words the run must show)
# With the Try it prompts below, at least three parameter sets per section notebook.
OTHER_RUNS = [
    ("01_single_suv_case", {"vehicle": "compact"}, "stops", ["vehicle 'compact' has no mass_kg"]),
    (  # presets in any case (issue 17.7): the SUV's runs, labelled the SUV (test_02_...)
        "02_average_vehicle",
        {"vehicle": "suv", "pedestrians": ["MALE50"], "speeds_kmh": [40.0]},
        "ok",
        ["**1 of 1 runs fitted.**", "Not the paper"],
    ),
    ("03_compact_car", {"speeds_kmh": [30.0]}, "ok", ["**0 of 2 runs fitted.**", "Not the paper"]),
    ("03_compact_car", {"pedestrians": ["male95"]}, "ok", ["**0 of 4 runs fitted.**"]),
    ("04_onebox_toor", {"pedestrian": "male95"}, "stops", ["pedestrian 'male95' has no"]),
    (
        "04_onebox_toor",
        {"speeds_kmh": [30.0, 40.0]},
        "ok",
        ["Figure 8 endpoints (20 and 50 km/h", "no data", "Not the paper"],
    ),
    ("05_speed_from_throw", {"pedestrian": "male95"}, "stops", ["pedestrian 'male95' has no"]),
    (  # a target throw that is not among throws_m, and one that misses it: shown, not asserted
        "08_real_world",
        {
            "pedestrian": "child6",
            "recalibrate": False,
            "samples": 2000,
            "done_when_m": [2.5, 12.0],
        },
        "ok",
        ["**Not asserted**", "within 15 % of Wood's mean at 1 of 2 throws"],
    ),
    (  # presets set γ and h as the drop-downs do; Table 1's μ at a 0° front: said, not drawn
        "06_explorer",
        {"vehicle": "onebox", "pedestrian": "child6", "speed_kmh": 20.0},
        "ok",
        [
            "From the presets, as the drop-downs set them: γ = 0° (OneBox), h = 0.666 m (child6).",
            "The model cannot represent this case:** μ (impulse_ratio) = 1.67 is outside the "
            "allowed range [0, 0]",
            "μ = 1.67 against μ_c = 0.000 and μ_max = 0.000",
        ],
    ),
    (  # a wrap: Toor–Araszewski and Searle's impact speed do not apply, and are not drawn
        "05_speed_from_throw",
        {"vehicle": "suv", "pedestrian": "male50", "grille_angle_deg": "70:80", "samples": 20000},
        "ok",
        ["impact speed: not given (forward projection only)", "not applicable: wrap projection"],
    ),
]
# What a prompt must show, beyond "Not the paper's case".
PROMPT_SHOWS = {
    ("01_single_suv_case", "speed_kmh"): ["This run is the forward model", "at 30 km/h"],
    ("01_single_suv_case", "pedestrian"): ["This run is the forward model", "male50-text"],
    ("02_average_vehicle", "assumed_contact_distance_m"): ["wait for data"],
    ("03_compact_car", "vehicle"): ["**1 of 2 runs fitted.**"],
    ("06_explorer", "road_grade_deg"): ["below μ_c: still sliding at separation"],
}
TRY_IT = [
    (stem, prompt, "ok", ["Not the paper", *PROMPT_SHOWS.get((stem, next(iter(prompt))), [])])
    for stem in STEMS
    for prompt in params.try_it_prompts(stem)
]
# The section notebooks rerun with another vehicle, or the paper's in lowercase, whose labels
# the test_NN_... tests below read (issue 17.7); 02's and 03's are runs above.
LABEL_RUNS = {
    "01-paper-lowercase": ("01_single_suv_case", {"vehicle": "suv"}),
    # 01 runs Table 1's e, μ, f_p forward: at the OneBox's vertical grille Table 1's μ would
    # create energy, so the run takes Eq 5's limit instead and says so
    "01-other": (
        "01_single_suv_case",
        {"vehicle": "onebox", "pedestrian": "Child6", "speed_kmh": 30.0},
    ),
    "04-other": ("04_onebox_toor", {"vehicle": "suv", "pedestrian": "Male50"}),
    "05-other": (
        "05_speed_from_throw",
        {"vehicle": "suv", "pedestrian": "MALE50", "samples": 20000},
    ),
}
RUNS = OTHER_RUNS + TRY_IT + [(s, v, "ok", []) for s, v in LABEL_RUNS.values()]


def _index(stem, values) -> int:
    return next(i for i, r in enumerate(RUNS) if r[0] == stem and r[1] == values)


LABELLED = {key: _index(*run) for key, run in LABEL_RUNS.items()}
LABELLED["02-other"] = _index(
    "02_average_vehicle", {"vehicle": "suv", "pedestrians": ["MALE50"], "speeds_kmh": [40.0]}
)
LABELLED["03-other"] = _index("03_compact_car", {"vehicle": "SUV", "speeds_kmh": [40.0]})


def _args(values: dict) -> list[str]:
    out = []
    for name, value in values.items():
        if isinstance(value, list):
            out += ["-y", f"{name}: {json.dumps(value)}"]
        elif isinstance(value, str):
            out += ["-r", name, value]
        else:
            out += ["-p", name, repr(value)]
    return out


# One run goes the way `make run` goes (NB and PARAMS through the environment, an HTML page and a
# summary); the others skip the page, which only this one needs.
PAGE_RUN = next(i for i, r in enumerate(RUNS) if r[2] == "ok")


def _run(job):
    """One run: the page run as ``make run`` starts it (a process, NB and PARAMS through the
    environment); the others in this process (:func:`pedthrow.notebook.build.run` is safe in
    threads), which saves each run the start of a Python process and its imports."""
    i, (stem, values, _, _) = job
    out = BASE / f"run{i:02d}"
    if i == PAGE_RUN:
        command = [sys.executable, "-m", "pedthrow.notebook.build", "run", "--from-env"]
        env = dict(os.environ, PEDTHROW_NB=stem[:2], PEDTHROW_PARAMS=shlex.join(_args(values)))
        proc = subprocess.run(
            [*command, "--out", str(out)],
            cwd=ROOT,
            capture_output=True,
            text=True,
            timeout=600,
            env=env,
        )
        return proc, out / f"{stem}.ipynb"
    stdout, stderr = io.StringIO(), io.StringIO()
    try:
        code = build.run(
            stem[:2], "pedthrow", 600, _args(values), out, page=False, out=stdout, err=stderr
        )
    except Exception:  # shown as the command line would show it: a traceback on stderr
        stderr.write(traceback.format_exc())
        code = 1
    proc = subprocess.CompletedProcess([stem, values], code, stdout.getvalue(), stderr.getvalue())
    return proc, out / f"{stem}.ipynb"


BASE = None


@pytest.fixture(scope="module")
def runs(tmp_path_factory):
    global BASE
    BASE = tmp_path_factory.mktemp("runs")
    with ThreadPoolExecutor(max_workers=2) as pool:
        return list(pool.map(_run, enumerate(RUNS)))


def _shown(ipynb) -> str:
    nb = nbformat.read(ipynb, as_version=4)
    parts = []
    for cell in nb.cells:
        for o in cell.get("outputs", []):
            data = o.get("data", {})
            parts += [data.get(k, "") for k in ("text/markdown", "text/plain", "text/html")]
            parts.append(o.get("text", ""))
    return "\n".join(str(p) for p in parts)


def _label(run):
    stem, values, _, _ = run
    return f"{stem[:2]}-" + ",".join(f"{k}={v}" for k, v in values.items())


def test_every_notebook_with_a_try_it_section_has_prompts_that_name_parameters():
    named = {stem for stem, *_ in TRY_IT}
    assert {"00_impact_mechanics", "01_single_suv_case", "04_onebox_toor"} <= named


@pytest.mark.parametrize("i", range(len(RUNS)), ids=[_label(r) for r in RUNS])
def test_run(runs, i):
    stem, values, expected, words = RUNS[i]
    proc, ipynb = runs[i]
    if expected == "stops":
        assert proc.returncode == 1, proc.stderr[-2000:]
        lines = proc.stderr.strip().splitlines()
        assert len(lines) == 1 and "Traceback" not in proc.stderr, proc.stderr[-2000:]
        for w in words:
            assert w in lines[0], (w, lines[0])
        return
    assert proc.returncode == 0, proc.stderr[-3000:]
    shown = _shown(ipynb)
    for w in words:
        assert w in shown, (w, stem, values)
    if stem == "01_single_suv_case" and i != LABELLED["01-paper-lowercase"]:
        # the trajectory figure is the case computed, not Appendix A's under this label
        fig = pd.read_csv(ipynb.parent / "figures" / "fig1_suv_trajectory.csv")
        assert fig[fig.body == "pedestrian"].x_m.max() != pytest.approx(12.39, abs=0.01)


def test_a_run_prints_what_it_did_and_writes_its_page(runs):
    """make run's summary: the parameters that differ from the paper's case, the results the
    notebook states, the figures, the notebook and an HTML page, all in the run's folder."""
    stem, values, _, _ = RUNS[PAGE_RUN]
    proc, ipynb = runs[PAGE_RUN]
    assert proc.returncode == 0, proc.stderr[-3000:]
    out = proc.stdout
    first = next(iter(values))
    assert f"{stem}: " in out and f"{first} = " in out and "(the paper's " in out
    assert "results:" in out and "notebook: " in out
    page = ipynb.with_suffix(".html")
    assert f"page: {page}" in out and page.is_file()
    assert "data:image/png;base64," in page.read_text(encoding="utf-8") or "figures: none" in out
    for line in out.splitlines():
        if line.startswith("  ") and line.strip().endswith(".png"):
            assert ipynb.parent in Path(line.strip()).parents
    assert not (ipynb.parent / "kernel.log").read_text().strip()  # a quiet kernel


def test_every_section_notebook_runs_with_at_least_three_other_parameter_sets():
    paper = {LABELLED["01-paper-lowercase"]}  # the paper's case, spelt in lowercase
    for stem in STEMS[1:6]:
        assert sum(r[0] == stem for i, r in enumerate(RUNS) if i not in paper) >= 3, stem


# --- the labels of the reruns with another vehicle (issue 17.7) ------------------------------


class Run:
    """A labelled run (:data:`LABELLED`) of the shared fixture, and what it shows."""

    def __init__(self, runs, key):
        proc, ipynb = runs[LABELLED[key]]
        assert proc.returncode == 0, proc.stderr[-3000:]
        self.out, self.stem = ipynb.parent, ipynb.stem

    @property
    def shown(self) -> str:
        """Every text output of the executed notebook."""
        return _shown(self.out / f"{self.stem}.ipynb")

    def figure_text(self, name: str) -> str:
        """The text drawn in figure ``name`` (its PDF), whitespace collapsed."""
        from pypdf import PdfReader

        text = PdfReader(self.out / "figures" / f"{name}.pdf").pages[0].extract_text()
        return re.sub(r"\s+", " ", text)

    def checks(self) -> pd.DataFrame:
        return pd.read_csv(
            self.out / "figures" / "checks" / f"{self.stem}.csv", dtype=str, keep_default_na=False
        )


def test_01_a_lowercase_preset_is_the_paper_case_with_its_published_fit_and_checks(runs):
    run = Run(runs, "01-paper-lowercase")
    shown = run.shown
    assert "The paper's case: the checks at the end are asserted." in shown
    assert "Not the paper" not in shown and "No MADYMO values" not in shown
    assert (
        "Fitted: **e = 1.000**, **f_pc = μ = 1.6732**" in shown
    )  # Table 1's fit, not a forward run
    assert "SUV, male50, 40 km/h (fit to MADYMO)" in run.figure_text("fig1_suv_trajectory")
    # the same checks as the paper's own run (committed by make all), outcome for outcome
    got = run.checks()
    paper = pd.read_csv(
        FIGURES / "checks" / "01_single_suv_case.csv", dtype=str, keep_default_na=False
    )
    cols = ["quantity", "printed", "status"]
    pd.testing.assert_frame_equal(got[cols], paper[cols])
    assert (got.quantity == "Table 1: f_pc").any() and len(got) > 20


def test_01_another_vehicle_pedestrian_and_speed_are_named_in_its_titles_and_texts(runs):
    run = Run(runs, "01-other")
    shown = run.shown
    assert "**No MADYMO values for OneBox / child6 / 30 km/h**" in shown
    assert "for OneBox, child6 at 30 km/h with Table 1's fitted" in shown
    assert "vehicle = OneBox (the paper's SUV)" in shown
    assert "pedestrian = child6 (the paper's male50), speed_kmh = 30 (the paper's 40)" in shown
    # Table 1's μ would create energy at the OneBox's 0° grille: Eq 5's limit, said so
    assert (
        "μ = 0.00 instead of Table 1's 1.67, which at this vehicle's impact angle of 0° exceeds "
        "Eq 5's limit 0.00 for e = 1.00, a contact that would create energy" in shown
    )
    for name in ("fig1_suv_trajectory", "ext_suv_energy_account"):
        title = run.figure_text(name)
        what = "OneBox, child6, 30 km/h (forward model, Table 1's e and f_p, μ at Eq 5's limit)"
        assert what in title, title
        assert "male50" not in title and "40 km/h" not in title and "SUV" not in title, title
    assert (run.checks().status == "no data").all()


def test_02_another_vehicle_is_named_in_its_titles_texts_and_checks(runs):
    run = Run(runs, "02-other")
    shown = run.shown
    what = "the SUV preset, not the paper's average vehicle"
    assert f"Runs of the paper's MADYMO file for {what} (`SUV`: m_c = 1700.0 kg" in shown
    assert "The paper's own runs for the average vehicle" not in shown
    for name, fig in (
        ("fig4_impact_energy_loss", "Figure 4"),
        ("fig5_impact_coefficients", "Figure 5"),
        ("fig6_percent_energy_loss", "Figure 6"),
    ):
        title = run.figure_text(name)
        assert f"{fig}: " in title and f", {what} data:" in title, title
        assert "male50" in title  # the fitted pedestrian, in the legend
    assert "vehicle = SUV (the paper's average)" in shown


def test_03_the_suv_rerun_of_issue_17_is_labelled_the_suv_not_the_compact_car(runs):
    run = Run(runs, "03-other")
    shown = run.shown
    what = "the SUV preset, not the paper's compact car"
    assert "**1 of 2 runs fitted.**" in shown
    assert f"Runs of the paper's MADYMO file for {what} (`SUV`:" in shown
    assert "for the compact car (vehicle preset" not in shown
    title = run.figure_text("fig7_compact_percent_energy_loss")
    assert f"Figure 7: percentage kinetic-energy loss, {what} data:" in title, title
    why = " ".join(run.checks().why)
    assert "the compact car in data" not in why and "compact car" in why  # "not the paper's ..."


def test_04_another_vehicle_and_pedestrian_are_named_in_figure_8_and_its_checks(runs):
    run = Run(runs, "04-other")
    title = run.figure_text("fig8_onebox_toor")
    assert (
        "Figure 8: SUV, male50 collision matched to the Toor–Araszewski throw distance "
        "(the paper's: OneBox, child6)"
    ) in title, title
    assert "printed in the paper, 0° (for OneBox, child6)" in title
    checks = run.checks()
    endpoint = checks[checks.quantity.str.startswith(("e at ", "KE loss at "))]
    assert len(endpoint) == 10
    assert endpoint.quantity.str.endswith("(SUV, male50; the paper's: OneBox, child6)").all()
    shown = run.shown
    assert "the cg height of male50 is 0.959 m" in shown
    assert "cg height of the child" not in shown


def test_05_another_vehicle_and_pedestrian_are_named_in_its_titles_and_texts(runs):
    run = Run(runs, "05-other")
    assert "SUV, male50: throw distance" in run.figure_text("ext_speed_from_throw")
    shown = run.shown
    assert "launch the pedestrian (male50) downwards" in shown
    assert "vehicle = SUV (the paper's OneBox)" in shown
    inside = run.checks().quantity.str.startswith("Appendix B speed (50 km/h) inside")
    assert (
        run.checks()
        .quantity[inside]
        .str.endswith("(SUV, male50; the paper's: OneBox, child6)")
        .all()
    )
    assert inside.sum() == 1
