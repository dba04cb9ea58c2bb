"""Notebook 05's geometry ranges left at their defaults (chosen for the paper's OneBox and
child6) against the presets a run computes (:mod:`pedthrow.notebook.geometry`): a conflict
only when the range is the default, the preset is not the paper's and the preset's own value
lies outside the range; its warning is one bold sentence that the `make run` summary quotes
whole. No notebook is run."""

from __future__ import annotations

import nbformat
import pytest

from pedthrow import data
from pedthrow.notebook import build, params
from pedthrow.notebook.geometry import GEOMETRY_RANGES, RangeConflict, default_range_conflicts

STEM = "05_speed_from_throw"


def _conflicts(vehicle="OneBox", pedestrian="child6", **values):
    case = params.notebook_case(STEM, vehicle=vehicle, pedestrian=pedestrian, **values)
    presets = {"vehicle": data.vehicle(vehicle), "pedestrian": data.pedestrian(pedestrian)}
    return default_range_conflicts(case, presets)


def _summary_lines(markdown: str) -> list[str]:
    """What the run summary quotes of one Markdown output (build._headlines)."""
    nb = nbformat.v4.new_notebook()
    cell = nbformat.v4.new_code_cell("")
    cell.outputs = [
        nbformat.v4.new_output("display_data", data={"text/markdown": markdown}, metadata={})
    ]
    nb.cells = [cell]
    return build._headlines(nb)


def test_the_reviewer_s_suv_male50_run_gets_both_warnings():
    found = _conflicts("suv", "male50", throw_distance_m="30")
    assert [c.parameter for c in found] == ["grille_angle_deg", "launch_height_m"]
    grille, height = found
    assert (grille.range_text, grille.low, grille.high) == ("0:10", 0.0, 10.0)
    assert (grille.preset, grille.paper_preset, grille.value) == ("SUV", "OneBox", 76.6)
    assert (height.range_text, height.preset, height.paper_preset) == (
        "0.6:0.7",
        "male50",
        "child6",
    )
    assert height.value == data.pedestrian("male50").get("cg_height_m")


def test_the_warning_names_the_parameter_range_value_and_how_to_give_a_range():
    grille, height = _conflicts("SUV", "male50")
    text = grille.warning()
    assert text.startswith("**Warning: grille_angle_deg is at its default 0:10")
    assert "OneBox" in text and "SUV preset's impact angle 76.6°" in text
    assert "`-p grille_angle_deg LOW:HIGH`" in text
    assert "0.959 m" in height.warning() and "`-p launch_height_m LOW:HIGH`" in height.warning()


def test_each_warning_is_quoted_whole_by_the_run_summary():
    found = _conflicts("SUV", "male50")
    lines = _summary_lines("\n\n".join(c.warning() for c in found))
    assert lines == [c.warning().replace("**", "").replace("`", "") for c in found]
    assert not any(line.endswith("…") for line in lines)  # within the summary's width


@pytest.mark.parametrize(
    ("vehicle", "pedestrian"),
    [("OneBox", "child6"), ("onebox", "CHILD6")],  # the paper's presets, in any case
)
def test_the_paper_s_presets_get_no_warning(vehicle, pedestrian):
    assert _conflicts(vehicle, pedestrian) == []


def test_a_range_given_for_the_run_is_the_reader_s_and_gets_no_warning():
    assert _conflicts("SUV", "male50", grille_angle_deg="70:80", launch_height_m="0.9:1.0") == []
    # given, even if it leaves the preset's value out: the reader's own choice
    assert _conflicts("SUV", "child6", grille_angle_deg="20:30") == []


def test_only_the_preset_that_is_not_the_paper_s_is_checked():
    assert [c.parameter for c in _conflicts("SUV", "child6")] == ["grille_angle_deg"]
    assert [c.parameter for c in _conflicts("OneBox", "male50-text")] == ["launch_height_m"]


def test_a_preset_value_inside_the_default_range_or_not_printed_is_no_conflict():
    case = params.notebook_case(STEM, vehicle="SUV", pedestrian="male50")
    inside = data.Preset("front5", "", {"impact_angle_deg": 5.0}, "")
    unprinted = data.Preset("nothing", "", {"cg_height_m": None}, "")
    presets = {"vehicle": inside, "pedestrian": unprinted}
    assert default_range_conflicts(case, presets) == []


def test_every_geometry_range_is_a_parameter_of_notebook_05_with_its_preset():
    defaults = params.defaults(STEM)
    for parameter, geometry in GEOMETRY_RANGES.items():
        assert parameter in defaults and geometry.preset in defaults
        kind = {"vehicle": data.vehicles, "pedestrian": data.pedestrians}[geometry.preset]
        assert all(geometry.column in p.values for p in kind().values())


def test_the_suv_male50_conflicts_in_full_with_their_texts():
    """Every field of both conflicts, and the warning and figure note a reader sees."""
    assert _conflicts("SUV", "male50") == [
        RangeConflict(
            parameter="grille_angle_deg",
            range_text="0:10",
            low=0.0,
            high=10.0,
            preset_parameter="vehicle",
            preset="SUV",
            paper_preset="OneBox",
            column="impact_angle_deg",
            what="impact angle",
            value=76.6,
            unit="°",
        ),
        RangeConflict(
            parameter="launch_height_m",
            range_text="0.6:0.7",
            low=0.6,
            high=0.7,
            preset_parameter="pedestrian",
            preset="male50",
            paper_preset="child6",
            column="cg_height_m",
            what="cg height",
            value=0.959,
            unit=" m",
        ),
    ]
    grille, height = _conflicts("SUV", "male50")
    assert height.warning() == (
        "**Warning: launch_height_m is at its default 0.6:0.7, chosen for the paper's child6, "
        "and the male50 preset's cg height 0.959 m lies outside it: give a range for this "
        "case, `-p launch_height_m LOW:HIGH` around 0.959**."
    )
    assert grille.short() == "default grille_angle_deg 0:10 leaves out the SUV's 76.6°"
    assert height.short() == "default launch_height_m 0.6:0.7 leaves out the male50's 0.959 m"


@pytest.mark.parametrize(
    "vehicle",
    [
        data.Preset("front5", "", {"impact_angle_deg": 5.0}, ""),  # inside 0:10
        data.Preset("nothing", "", {"impact_angle_deg": None}, ""),  # prints no angle
    ],
)
def test_a_vehicle_without_conflict_still_leaves_the_pedestrian_s_warning(vehicle):
    """Each range is judged on its own: the vehicle's range being fine does not hide the
    pedestrian's conflict that follows it."""
    case = params.notebook_case(STEM, vehicle="SUV", pedestrian="male50")
    presets = {"vehicle": vehicle, "pedestrian": data.pedestrian("male50")}
    assert [c.parameter for c in default_range_conflicts(case, presets)] == ["launch_height_m"]


@pytest.mark.parametrize(("angle", "height"), [(0.0, 0.6), (10.0, 0.7)])
def test_a_preset_value_at_either_end_of_the_default_range_is_inside_it(angle, height):
    case = params.notebook_case(STEM, vehicle="SUV", pedestrian="male50")
    presets = {
        "vehicle": data.Preset("edge", "", {"impact_angle_deg": angle}, ""),
        "pedestrian": data.Preset("edge", "", {"cg_height_m": height}, ""),
    }
    assert default_range_conflicts(case, presets) == []
