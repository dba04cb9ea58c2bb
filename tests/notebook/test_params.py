"""Notebook parameters are checked before a run: names, types, values (pedthrow.notebook.params),
and ``python -m pedthrow.notebook.build run`` refuses bad ones with exit 2 and one line."""

import pytest

from pedthrow.notebook import params
from pedthrow.notebook.build import main, resolve_notebook
from pedthrow.paths import NOTEBOOKS

STEMS = sorted(p.stem for p in NOTEBOOKS.glob("[0-9][0-9]_*.py"))


@pytest.mark.parametrize("stem", STEMS)
def test_defaults_pass_their_own_checks_and_are_the_paper_case(stem):
    values = params.defaults(stem)
    params.check(stem, values)
    assert params.case_of(stem, values).paper


@pytest.mark.parametrize("nb", ["1", "01", "01_single_suv_case", "notebooks/01_single_suv_case.py"])
def test_every_way_of_naming_a_notebook_works(nb):
    assert resolve_notebook(nb).stem == "01_single_suv_case"


@pytest.mark.parametrize(
    ("nb", "args", "words"),
    [
        ("01", ["-p", "speedkmh", "30"], ["'speedkmh'", "takes: vehicle, pedestrian, speed_kmh"]),
        ("01", ["-p", "speed_kmh", "-5"], ["speed_kmh=-5", "(0, 300] km/h"]),
        ("01", ["-p", "speed_kmh", "fast"], ["speed_kmh='fast'", "expects a number"]),
        ("01", ["-p", "pedestrian", "nobody"], ["unknown pedestrian 'nobody'", "male50"]),
        ("04", ["-p", "ground_drag", "0"], ["ground_drag=0", "(0, inf)"]),
        ("04", ["-p", "speeds_kmh", "30"], ["speeds_kmh=30", "a list", "-y"]),
        ("04", ["-y", "speeds_kmh: [20, -1]"], ["speeds_kmh=-1"]),
        ("05", ["-p", "restitution", "0:2"], ["restitution=2", "[0, 1]"]),
        ("05", ["-p", "samples", "0"], ["samples=0"]),
        ("99", [], ["no notebook '99'", "00_impact_mechanics", "06_explorer"]),
        ("01", ["-p", "speed_kmh"], ["-p needs a NAME and a VALUE"]),
        ("01", ["--speed", "30"], ["unexpected '--speed'"]),
    ],
)
def test_build_run_refuses_with_exit_2_and_one_line(capsys, nb, args, words):
    code = main(["run", nb, "--", *args])
    err = capsys.readouterr().err
    assert code == 2
    assert err.count("\n") == 1 and "Traceback" not in err, err
    for w in words:
        assert w in err, (w, err)


def test_papermill_args_are_typed_as_papermill_types_them():
    got = params.parse_papermill_args(
        ["-p", "speed_kmh", "30", "-p", "x", "False", "-r", "s", "18.76", "-y", "l: [20, 40]"]
    )
    assert got == {"speed_kmh": 30, "x": False, "s": "18.76", "l": [20, 40]}
    assert isinstance(got["speed_kmh"], int)


def test_a_changed_parameter_is_not_the_paper_case_and_says_so():
    case = params.notebook_case("01_single_suv_case", speed_kmh=30)
    assert not case.paper and case.changed == {"speed_kmh": (30, 40.0)}
    assert "Not the paper's case" in case.note and "speed_kmh = 30" in case.note
    assert params.notebook_case("01_single_suv_case", speed_kmh=40).paper


def test_a_notebook_s_case_is_read_from_its_globals_without_outputs_or_other_names():
    """``case_of(stem, globals())``: the notebook's physics parameters as the namespace holds
    them (presets resolved), not where its figures go, nor any other name it defines."""
    namespace = {
        "vehicle": "suv",
        "speeds_kmh": [40.0],
        "figures_dir": "/tmp/elsewhere",
        "assert_against_paper": False,
        "fitted": object(),
    }
    case = params.case_of("03_compact_car", namespace)
    assert not case.paper
    assert case.changed == {
        "vehicle": ("SUV", "compact"),
        "speeds_kmh": ([40.0], [20.0, 30.0, 35.0, 40.0]),
    }
    assert case.values == {"vehicle": "SUV", "speeds_kmh": [40.0]}


def test_a_bad_value_inside_the_notebook_stops_with_one_sentence():
    with pytest.raises(params.NotebookParameterError, match=r"^speed_kmh=-1.0 is outside"):
        params.notebook_case("01_single_suv_case", speed_kmh=-1.0)


def test_a_preset_without_the_values_a_notebook_needs_is_named():
    from pedthrow import data

    with pytest.raises(params.MissingPresetValue, match="'compact' has no mass_kg.*SUV"):
        params.require(data.vehicle("compact"), ("mass_kg",), "vehicle", "01")
    params.require(data.vehicle("SUV"), ("mass_kg",), "vehicle")  # has it: no error


def test_a_missing_preset_value_lists_the_presets_that_have_it_comma_separated():
    from pedthrow import data

    with pytest.raises(params.MissingPresetValue) as exc:
        params.require(data.vehicle("compact"), ("mass_kg", "decel_g"), "vehicle", "04")
    assert str(exc.value) == (
        "vehicle 'compact' has no mass_kg, decel_g in data/vehicles.csv (the paper does not "
        "print it; see data/README.md to add it), which notebook 04 needs; presets with these "
        "values: SUV, OneBox"
    )
    with pytest.raises(
        params.MissingPresetValue, match=r"this needs; .*: male50, male50-text, child6$"
    ):
        params.require(data.pedestrian("male95"), ("mass_kg", "cg_height_m"), "pedestrian")


def test_try_it_prompts_are_parsed_from_the_notebook_text(tmp_path):
    src = tmp_path / "09_x.py"
    src.write_text(
        '# %% tags=["parameters"]\nspeed_kmh: float = 40.0  # speed\nname: str = "a"  # n\n'
        "lst: list = [1.0]  # l\n\n# %% [markdown]\n# ## Try it\n#\n"
        '# * Set `speed_kmh = 30.0` and `name` to `"b"`.\n'
        "# * Change `lst` to `[2.0, 3.0]`: then\n#   `speed_kmh` to 10 as well.\n"
        "# * Move the slider (no parameter).\n"
        "# * `make run NB=09 PARAMS='-p speed_kmh 5'`\n",
        encoding="utf-8",
    )
    assert params.try_it_prompts(src) == [
        {"speed_kmh": 30.0, "name": "b"},
        {"lst": [2.0, 3.0], "speed_kmh": 10},
        {"speed_kmh": 5},
    ]


def test_an_indented_line_outside_a_bullet_is_not_read_as_one(tmp_path):
    """An indented line after a plain paragraph of "Try it" continues that paragraph (as in
    Markdown): it names no prompt, and the bullets after it are still read."""
    src = tmp_path / "09_x.py"
    src.write_text(
        '# %% tags=["parameters"]\nspeed_kmh: float = 40.0  # speed\nname: str = "a"  # n\n\n'
        "# %% [markdown]\n# ## Try it\n#\n"
        '# Some ideas, e.g.\n#   `name` to `"b"` in a sentence.\n'
        "# * Set `speed_kmh = 30.0`.\n",
        encoding="utf-8",
    )
    assert params.try_it_prompts(src) == [{"speed_kmh": 30.0}]


# --- the paper's case and the notebook's own settings (review P13, P4) ------------------------


@pytest.mark.parametrize(
    ("stem", "values", "expected"),
    [
        ("05_speed_from_throw", {"samples": 50000}, "samples = 50000 (default 200000)"),
        ("06_explorer", {"reference": "none"}, "reference = none (default appendix_b)"),
        ("08_real_world", {"recalibrate": False}, "recalibrate = False (default True)"),
        (
            "02_average_vehicle",
            {"selfcheck_restitution": 0.9},
            "selfcheck_restitution = 0.9 (default 0.4)",
        ),
        (
            "03_compact_car",
            {"subject": "the OneBox"},
            'subject = "the OneBox" (default "the compact car")',
        ),
    ],
)
def test_a_notebook_setting_is_labelled_with_its_default_not_as_the_papers(stem, values, expected):
    """The paper has no sample count, reference curve or recalibration: a changed setting is
    "(default ...)"; the case computed is still the paper's (not asserted: not the default run)."""
    case = params.notebook_case(stem, **values)
    assert case.changes == expected
    assert "the paper's" not in case.changes
    assert case.same_case and not case.paper
    assert case.note.startswith("**Not the paper's case with the notebook's default settings**: ")


def test_a_parameter_of_the_papers_case_is_labelled_with_the_papers_value_beside_a_setting():
    case = params.notebook_case("05_speed_from_throw", vehicle="suv", samples=50000)
    assert case.changes == "vehicle = SUV (the paper's OneBox), samples = 50000 (default 200000)"
    assert not case.same_case and case.note.startswith("**Not the paper's case**: ")


def test_a_run_table_of_ones_own_says_the_selection_parameters_select_none_of_its_rows():
    """With a results_csv other than the paper's file, vehicle, pedestrians and speeds_kmh select
    no runs (the table is fitted whole): the header says so, not that they took effect."""
    case = params.notebook_case(
        "03_compact_car", results_csv="examples/multibody_runs.csv", speeds_kmh=[20, 30]
    )
    assert case.unused == dict.fromkeys(params.SELECTS_FROM["results_csv"], "results_csv")
    assert case.changes == (
        "results_csv = examples/multibody_runs.csv (the paper's data/madymo_hamacher2012.csv; "
        "taken whole: vehicle, pedestrians and speeds_kmh select rows of the paper's file only), "
        "speeds_kmh = [20, 30] (the paper's [20, 30, 35, 40]; selects no rows of results_csv)"
    )
    assert not case.same_case
    # the paper's file, however it is spelt, is selected from
    same = params.notebook_case(
        "02_average_vehicle", results_csv="./data/madymo_hamacher2012.csv", speeds_kmh=[20]
    )
    assert same.unused == {} and "selects no rows" not in same.changes
    assert params.notebook_case("02_average_vehicle", speeds_kmh=[20]).unused == {}
