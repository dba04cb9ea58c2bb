"""Every label names what was computed (issue 17.7).

* Presets in notebook parameters are resolved once to their canonical names
  (:func:`pedthrow.notebook.params.canonical`): ``"suv"`` finds the same published rows as
  ``"SUV"`` and is the same "paper's case".
* Each section notebook (01-05), rerun with another vehicle (given in lowercase or mixed
  case), names that vehicle, its pedestrian and speeds in its figure titles, its texts and its
  check table, and never the paper's case it did not compute: those reruns are tested in
  ``test_notebook_runs.py`` (``test_NN_...``), where they share one fixture with the other
  notebook runs (two of them are runs that module makes anyway).
"""

from __future__ import annotations

import pytest

from pedthrow.notebook import params
from pedthrow.paths import NOTEBOOKS

STEMS = sorted(p.stem for p in NOTEBOOKS.glob("[0-9][0-9]_*.py"))

# --- resolution and label helpers (no execution) ---------------------------------------------


@pytest.mark.parametrize("stem", STEMS)
def test_a_preset_in_any_case_is_the_paper_case_under_its_canonical_name(stem):
    paper = params.defaults(stem)
    presets = {k: v for k, v in paper.items() if k in params.PRESET_PARAMETERS}
    if not presets:
        pytest.skip(f"{stem} takes no preset")
    for spell in (str.lower, str.upper, str.swapcase):
        given = {
            k: [spell(x) for x in v] if isinstance(v, list) else spell(v)
            for k, v in presets.items()
        }
        case = params.case_of(stem, {**paper, **given})
        assert case.paper, (stem, given, case.changes)
        assert case.resolved(*presets) == (
            tuple(presets.values()) if len(presets) > 1 else next(iter(presets.values()))
        )


def test_canonical_spells_presets_as_the_data_files_do_and_leaves_the_rest():
    assert params.canonical("vehicle", "suv") == "SUV"
    assert params.canonical("selfcheck_vehicle", "oNEBOX") == "OneBox"
    assert params.canonical("pedestrians", ["MALE50", "male95"]) == ["male50", "male95"]
    assert params.canonical("pedestrian", "nobody") == "nobody"  # check() refuses it
    assert params.canonical("subject", "suv") == "suv"  # not a preset parameter


def test_another_vehicle_is_not_the_paper_case_and_is_named_resolved():
    case = params.notebook_case("03_compact_car", vehicle="suv", speeds_kmh=[40.0])
    assert not case.paper
    assert case.changed["vehicle"] == ("SUV", "compact")
    assert "vehicle = SUV (the paper's compact)" in case.note
    assert case.subject("the compact car") == "the SUV preset, not the paper's compact car"
    assert params.notebook_case("03_compact_car", vehicle="Compact").subject("the compact car") == (
        "the compact car"
    )


def test_a_tag_names_the_computed_case_only_when_it_differs():
    other = params.notebook_case("04_onebox_toor", vehicle="suv", pedestrian="child6")
    assert other.tag("e at 20 km/h", "vehicle", "pedestrian") == (
        "e at 20 km/h (SUV, child6; the paper's: OneBox, child6)"
    )
    same = params.notebook_case("04_onebox_toor", vehicle="onebox", ground_drag=0.45)
    assert same.tag("e at 20 km/h", "vehicle", "pedestrian") == "e at 20 km/h"


def test_case_label_lists_presets_and_speeds_in_words():
    assert params.case_label("suv", "male50", 40.0) == "SUV, male50, 40 km/h"
    assert params.case_label("average", ["male50", "MALE95"], [20.0, 30, 35.0]) == (
        "average, male50 and male95, 20, 30 and 35 km/h"
    )
    assert params.case_label(vehicle="OneBox") == "OneBox"


def test_a_trend_claim_on_one_fitted_speed_says_it_needs_two_speeds_not_that_data_is_missing():
    from pedthrow.paper import section

    sec = section.analyse(
        section.HAMACHER,
        vehicle="SUV",
        pedestrians=["male50"],
        speeds_kmh=[40.0],
        vehicle_decel_g=0.8,
        contact_distance_m=0.0,
        what="the SUV",
    )
    assert (sec.results.status == "fitted").sum() == 1
    (trend,) = section.claims(sec, ["percentage KE loss"])
    assert "no MADYMO values" not in trend.why, trend.why


@pytest.mark.parametrize(
    ("values", "expected"),
    [
        ({"vehicle": "onebox", "subject": "the OneBox"}, "the OneBox, not the paper's compact car"),
        (
            {"vehicle": "suv", "subject": "my van"},
            "my van (the SUV preset), not the paper's compact car",
        ),
        ({"vehicle": "suv"}, "the SUV preset, not the paper's compact car"),
        ({"subject": "a small car"}, "a small car (the paper's compact car)"),
        ({}, "the compact car"),
    ],
)
def test_the_subject_names_the_papers_vehicle_not_the_runs_words_as_the_papers(values, expected):
    """Review P6: with its own `subject` and another vehicle, 03 said "for the OneBox preset, not
    the paper's OneBox"; the paper's words are the parameter's default, whatever the run gives."""
    case = params.notebook_case("03_compact_car", **values)
    got = case.subject(case.values.get("subject", "the compact car"))
    assert got == expected
    assert "the paper's the" not in got and "the paper's a " not in got
    assert "the paper's the" not in case.changes
