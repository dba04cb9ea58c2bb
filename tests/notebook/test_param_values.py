"""pedthrow.notebook.params: papermill's literals and the contact-time scan's check."""

import pytest

from pedthrow.notebook import params


def test_papermill_true_is_the_boolean_true():
    assert params.parse_papermill_args(["-p", "x", "True", "-p", "y", "true"]) == {
        "x": True,
        "y": "true",  # papermill's literal is the capitalised one
    }


@pytest.mark.parametrize("scan", [[0.1, 0.1, 0.01], [0.2, 0.1, 0.01]])
def test_a_contact_time_scan_that_does_not_advance_is_refused(scan):
    with pytest.raises(ValueError, match="stop must be greater than start"):
        params.VALUE_CHECKS["scan_contact_times_s"]("scan_contact_times_s", scan)
    params.VALUE_CHECKS["scan_contact_times_s"]("scan_contact_times_s", [0.1, 0.2, 0.01])


def test_papermill_long_forms_and_several_options_in_a_row():
    args = ["--parameters", "a", "1.5", "--parameters_raw", "b", "True"]
    args += ["--parameters_yaml", "c: [1]", "-p", "d", "None", "-p", "e", "text"]
    got = params.parse_papermill_args(args)
    assert got == {"a": 1.5, "b": "True", "c": [1], "d": None, "e": "text"}


def _refusal(stem, values):
    with pytest.raises(ValueError) as exc:
        params.check(stem, values)
    return str(exc.value)


@pytest.mark.parametrize(
    ("stem", "values", "message"),
    [
        (
            "01_single_suv_case",
            {"speedkmh": 1, "x": 2},
            "01_single_suv_case has no parameter 'speedkmh', 'x'; it takes: vehicle, "
            "pedestrian, speed_kmh, figures_dir",
        ),
        (
            "01_single_suv_case",
            {"speed_kmh": True},
            "speed_kmh=True has the wrong type: 01_single_suv_case expects a number (default 40.0)",
        ),
        (
            "05_speed_from_throw",
            {"samples": 1.5},
            "samples=1.5 has the wrong type: 05_speed_from_throw expects a whole number "
            "(default 200000)",
        ),
        (
            "05_speed_from_throw",
            {"samples": True},
            "samples=True has the wrong type: 05_speed_from_throw expects a whole number "
            "(default 200000)",
        ),
        (
            "06_explorer",
            {"braking_during_contact": 1},
            "braking_during_contact=1 has the wrong type: 06_explorer expects True or False "
            "(default True)",
        ),
        (
            "06_explorer",
            {"reference": 3},
            "reference=3 has the wrong type: 06_explorer expects text (default 'appendix_b')",
        ),
        (
            "04_onebox_toor",
            {"speeds_kmh": [20.0, "fast"]},
            "speeds_kmh=[20.0, 'fast'] has the wrong type: 04_onebox_toor expects a list (use "
            "-y 'NAME: [1, 2]') (default [20.0, 25.0, 30.0, 35.0, 40.0, 45.0, 50.0])",
        ),
        (
            "02_average_vehicle",
            {"pedestrians": ["male50", 3]},
            "pedestrians=['male50', 3] has the wrong type: 02_average_vehicle expects a list "
            "(use -y 'NAME: [1, 2]') (default ['male50', 'male95'])",
        ),
        (
            "05_speed_from_throw",
            {"restitution": "-0.5:0.5"},
            "restitution=-0.5 is outside the allowed range [0, 1]",
        ),
        (
            "05_speed_from_throw",
            {"restitution": "0.5:1.5"},
            "restitution=1.5 is outside the allowed range [0, 1]",
        ),
        (
            "01_single_suv_case",
            {"vehicle": "nocar"},
            "vehicle: unknown vehicle 'nocar'; presets with values: SUV, SUV-text, OneBox, "
            "average (compact, sedan, van, sports-car: named in the paper, no values printed)",
        ),
        (
            "02_average_vehicle",
            {"pedestrians": []},
            "pedestrians=[] is empty; give at least one of: male50, male50-text, child6, male95, "
            "female5",
        ),
        (
            "04_onebox_toor",
            {"scan_contact_times_s": [-0.1, 0.2, 0.01]},
            "scan_contact_times_s=-0.1 is outside the allowed range [0, inf) s",
        ),
    ],
)
def test_each_refusal_names_the_parameter_value_and_what_is_allowed(stem, values, message):
    assert _refusal(stem, values) == message


@pytest.mark.parametrize(
    ("stem", "values"),
    [
        ("01_single_suv_case", {"speed_kmh": 30.5, "vehicle": "suv"}),
        ("01_single_suv_case", {"speed_kmh": 30}),  # an int is a number
        ("04_onebox_toor", {"speeds_kmh": [20, 30.5], "scan_contact_times_s": [0.0, 0.1, 0.01]}),
        ("02_average_vehicle", {"pedestrians": ["MALE50", "child6"]}),
        ("05_speed_from_throw", {"restitution": 0.5, "samples": 10, "seed": 0}),
        ("05_speed_from_throw", {"restitution": "0:1", "ground_drag": "0.4:0.75"}),
        ("06_explorer", {"braking_during_contact": False, "reference": "none"}),
    ],
)
def test_values_of_the_right_type_and_range_pass(stem, values):
    params.check(stem, values)


def test_presets_are_resolved_to_their_one_spelling_and_others_left_alone():
    assert params.canonical("vehicle", "suv") == "SUV"
    assert params.canonical("selfcheck_vehicle", "onebox") == "OneBox"
    assert params.canonical("pedestrians", ["MALE50", "nobody", 3]) == ["male50", "nobody", 3]
    assert params.canonical("speed_kmh", "suv") == "suv"


def test_case_label_says_what_was_computed():
    assert params.case_label("suv", "male50", 40) == "SUV, male50, 40 km/h"
    assert params.case_label(None, ["male50", "female5"], [20, 30.5, 40]) == (
        "male50 and female5, 20, 30.5 and 40 km/h"
    )
    assert params.case_label([], "child6", []) == "child6"
    assert params.case_label(speed_kmh=25.0) == "25 km/h"
    assert params.case_label() == ""


def test_a_changed_case_names_each_change_and_the_papers_value():
    case = params.notebook_case(
        "01_single_suv_case", vehicle="onebox", pedestrian="male50", speed_kmh=30
    )
    assert case.changed == {"vehicle": ("OneBox", "SUV"), "speed_kmh": (30, 40.0)}
    assert case.changes == "vehicle = OneBox (the paper's SUV), speed_kmh = 30 (the paper's 40)"
    assert case.note == (
        "**Not the paper's case**: vehicle = OneBox (the paper's SUV), speed_kmh = 30 (the "
        "paper's 40). The checks against the paper are shown, not asserted."
    )
    assert case.subject("the SUV") == "the OneBox preset, not the paper's SUV"
    assert case.subject("the male50", "pedestrian") == "the male50"
    assert case.tag("e at 30 km/h", "vehicle", "pedestrian") == (
        "e at 30 km/h (OneBox, male50; the paper's: SUV, male50)"
    )
    assert case.tag("e", "pedestrian") == "e"
    assert case.resolved("vehicle") == "OneBox"
    assert case.resolved("vehicle", "speed_kmh") == ("OneBox", 30)
    assert case.values == {"vehicle": "OneBox", "pedestrian": "male50", "speed_kmh": 30}
    paper = params.notebook_case("01_single_suv_case", vehicle="suv")
    assert paper.paper and paper.note == "" and paper.subject("the SUV") == "the SUV"


def test_a_list_changed_only_in_its_values_is_not_the_papers_case():
    case = params.notebook_case("04_onebox_toor", grille_angles_deg=[0.0, 20.0])
    assert case.changed == {"grille_angles_deg": ([0.0, 20.0], [0.0, 10.0])}
    assert case.changes == "grille_angles_deg = [0, 20] (the paper's [0, 10])"
    assert params.notebook_case("04_onebox_toor", grille_angles_deg=[0, 10]).paper
    assert not params.notebook_case("04_onebox_toor", assert_against_paper=1 == 0).paper


def test_a_parameters_cell_is_read_with_types_defaults_and_help(tmp_path):
    src = tmp_path / "09_x.py"
    src.write_text(
        '# %%\nx = 1\n\n# %% tags=["parameters"]\nspeed_kmh: float = 40.0  # speed [km/h]\n'
        "flag = True\n# a comment line\nnames: list = ['a']  # the names # of things\n"
        "\n# %% [markdown]\n# text\n",
        encoding="utf-8",
    )
    got = params.parameters(src)
    assert list(got) == ["speed_kmh", "flag", "names"]
    assert [(p.type, p.default, p.help) for p in got.values()] == [
        ("float", 40.0, "speed [km/h]"),
        ("bool", True, ""),
        ("list", ["a"], "the names # of things"),
    ]
    assert params.defaults(src) == {"speed_kmh": 40.0, "flag": True, "names": ["a"]}
    none = tmp_path / "09_y.py"
    none.write_text("# %%\nx = 1\n", encoding="utf-8")
    assert params.parameters(none) == {} and params.try_it_prompts(none) == []


@pytest.mark.parametrize(
    ("name", "value", "message"),
    [
        ("speed_kmh", 0.0, "speed_kmh=0.0 is outside the allowed range (0, 300] km/h"),
        ("speeds_kmh", [300.5], "speeds_kmh=300.5 is outside the allowed range (0, 300] km/h"),
        ("speeds_kmh", [], "speeds_kmh=[] is empty; give at least one value"),
        (
            "grille_angles_deg",
            [90.0],
            "grille_angles_deg=90.0 is outside the allowed range [0, 90) deg",
        ),
        (
            "bonnet_angle_deg",
            -1.0,
            "bonnet_angle_deg=-1.0 is outside the allowed range [0, 90) deg",
        ),
        ("road_grade_deg", 30.5, "road_grade_deg=30.5 is outside the allowed range [-30, 30] deg"),
        (
            "assumed_vehicle_decel_g",
            0.0,
            "assumed_vehicle_decel_g=0.0 is outside the allowed range (0, inf) g",
        ),
        (
            "assumed_contact_distance_m",
            -0.1,
            "assumed_contact_distance_m=-0.1 is outside the allowed range [0, inf) m",
        ),
        (
            "selfcheck_restitution",
            1.1,
            "selfcheck_restitution=1.1 is outside the allowed range [0, 1]",
        ),
        (
            "selfcheck_impulse_ratio",
            -0.1,
            "selfcheck_impulse_ratio=-0.1 is outside the allowed range [0, inf)",
        ),
        (
            "selfcheck_ground_drag",
            0.0,
            "selfcheck_ground_drag=0.0 is outside the allowed range (0, inf)",
        ),
        (
            "reconstruction_contact_time_s",
            -1.0,
            "reconstruction_contact_time_s=-1.0 is outside the allowed range [0, inf) s",
        ),
        ("tolerance", 1.0, "tolerance=1.0 is outside the allowed range (0, 1)"),
        (
            "scan_contact_times_s",
            [0.1, 0.2],
            "scan_contact_times_s=[0.1, 0.2] needs three numbers: start, stop, step",
        ),
        (
            "scan_contact_times_s",
            [0.0, 100.0, 0.0001],
            "scan_contact_times_s=[0.0, 100.0, 0.0001]: more than 100000 steps; use a larger step",
        ),
        (
            "scan_contact_times_s",
            [0.0, 0.1, 0.0],
            "scan_contact_times_s=0.0 is outside the allowed range (0, inf) s",
        ),
        (
            "pedestrians",
            ["male50", "x"],
            "pedestrians: unknown pedestrian 'x'; presets with values: male50, male50-text, "
            "child6 (male95, female5: named in the paper, no values printed)",
        ),
    ],
)
def test_each_value_check_refuses_with_its_range_and_unit(name, value, message):
    with pytest.raises(ValueError) as exc:
        params.VALUE_CHECKS[name](name, value)
    assert str(exc.value) == message


@pytest.mark.parametrize(
    ("name", "value", "message"),
    [
        ("restitution", "normal:1.5:0.1", "restitution=1.5 is outside the allowed range [0, 1]"),
        ("restitution", "tri:0:0.5:1.2", "restitution=1.2 is outside the allowed range [0, 1]"),
        ("restitution", "tri:-0.1:0.5:0.9", "restitution=-0.1 is outside the allowed range [0, 1]"),
        (
            "restitution",
            "abc",
            "restitution='abc': 'abc': could not convert string to float: 'abc'; use V, LOW:HIGH, "
            "tri:LOW:MODE:HIGH or normal:MEAN:SD",
        ),
        ("launch_height_m", "-1", "launch_height_m=-1.0 is outside the allowed range [0, inf) m"),
        (
            "grille_angle_deg",
            "0:90",
            "grille_angle_deg=90.0 is outside the allowed range [0, 90) deg",
        ),
        ("throw_distance_m", "0", "throw_distance_m=0.0 is outside the allowed range (0, inf) m"),
    ],
)
def test_a_distribution_parameter_is_checked_at_its_ends(name, value, message):
    """05's inputs are distributions: a normal's mean, else both ends, must lie in range."""
    assert _refusal("05_speed_from_throw", {name: value}) == message
    params.check("05_speed_from_throw", {"restitution": "normal:0.5:3"})  # the sd is not a bound


@pytest.mark.parametrize(
    ("args", "message"),
    [
        (["-y", "a: [1"], "-y 'a: [1' is not valid YAML (while parsing a flow sequence)"),
        (["-y", "[1, 2]"], "-y '[1, 2]' must be a YAML mapping, e.g. 'speed_kmh: 30'"),
        (["-y"], "-y needs a value"),
        (["-r", "x"], "-r needs a NAME and a VALUE"),
        (["x"], "unexpected 'x': give parameters as -p NAME VALUE or -y 'NAME: [1, 2]'"),
    ],
)
def test_papermill_args_refused_in_one_line(args, message):
    with pytest.raises(ValueError) as exc:
        params.parse_papermill_args(args)
    assert str(exc.value) == message


def test_papermill_numbers_and_a_parameters_file(tmp_path):
    f = tmp_path / "p.yaml"
    f.write_text("speeds_kmh: [20, 30]\nvehicle: SUV\n", encoding="utf-8")
    got = params.parse_papermill_args(["-p", "x", "30.0", "-p", "y", "1e3", "-f", str(f)])
    assert got == {"x": 30.0, "y": 1000.0, "speeds_kmh": [20, 30], "vehicle": "SUV"}
    assert isinstance(got["x"], float)


def test_a_notebook_source_is_read_as_utf8_whatever_the_locale(monkeypatch):
    """The sources hold μ, γ and °: they are read as UTF-8, never in the locale's encoding."""
    from pathlib import Path

    encodings = []
    read_text = Path.read_text

    def spy(self, *args, **kw):
        encodings.append(kw.get("encoding", args[0] if args else None))
        return read_text(self, *args, **kw)

    monkeypatch.setattr(Path, "read_text", spy)
    assert params.try_it_prompts("01_single_suv_case")
    assert params.parameters("01_single_suv_case")
    assert encodings and set(encodings) == {"utf-8"}


def test_the_long_yaml_and_file_options_are_read_as_the_short_ones(tmp_path):
    f = tmp_path / "p.yaml"
    f.write_text("vehicle: SUV\n", encoding="utf-8")
    got = params.parse_papermill_args(
        ["--parameters_yaml", "speeds_kmh: [20, 30]", "--parameters_file", str(f)]
    )
    assert got == {"speeds_kmh": [20, 30], "vehicle": "SUV"}
    with pytest.raises(ValueError) as exc:
        params.parse_papermill_args(["--parameters_file"])
    assert str(exc.value) == "--parameters_file needs a value"


def test_a_parameters_file_is_read_as_utf8_whatever_the_locale(tmp_path):
    """Under an ASCII locale (LC_CTYPE=C) a -f file with a μ in it is still read as UTF-8."""
    import locale

    f = tmp_path / "p.yaml"
    f.write_text("vehicle: SUV  # μ from the preset\n", encoding="utf-8")
    saved = locale.setlocale(locale.LC_CTYPE)
    try:
        locale.setlocale(locale.LC_CTYPE, "C")
        got = params.parse_papermill_args(["-f", str(f)])
    finally:
        locale.setlocale(locale.LC_CTYPE, saved)
    assert got == {"vehicle": "SUV"}


def test_a_notebook_is_named_by_its_stem_its_path_or_a_py_file_in_the_working_folder(
    tmp_path, monkeypatch
):
    """A bare stem is a notebook of notebooks/; a name ending .py, or with a folder, is a
    file path (relative to the working folder), with or without its .py."""
    (tmp_path / "09_x.py").write_text('# %% tags=["parameters"]\nseed = 3\n', encoding="utf-8")
    monkeypatch.chdir(tmp_path)
    assert params.defaults("09_x.py") == {"seed": 3}
    assert params.defaults(tmp_path / "09_x") == {"seed": 3}
    assert params.defaults("01_single_suv_case") == params.defaults(
        params.NOTEBOOKS / "01_single_suv_case.py"
    )


def test_check_names_an_unknown_preset_after_its_parameter():
    with pytest.raises(ValueError) as exc:
        params.check("02_average_vehicle", {"pedestrians": ["male50", "nobody"]})
    assert str(exc.value) == (
        "pedestrians: unknown pedestrian 'nobody'; presets with values: male50, male50-text, "
        "child6 (male95, female5: named in the paper, no values printed)"
    )


def test_a_list_of_mixed_ints_and_floats_takes_numbers_only(tmp_path):
    src = tmp_path / "09_x.py"
    src.write_text(
        '# %% tags=["parameters"]\nspeeds_kmh: list = [20, 30.5]  # speeds\n', encoding="utf-8"
    )
    params.check(src, {"speeds_kmh": [25, 31.5]})
    with pytest.raises(ValueError, match=r"^speeds_kmh=\['fast'\] has the wrong type: 09_x"):
        params.check(src, {"speeds_kmh": ["fast"]})


def test_a_preset_check_built_for_its_kind_refuses_in_one_sentence():
    """The check of a preset parameter, built for its kind (what VALUE_CHECKS holds): an empty
    list lists that kind's presets, an unknown name is named after the parameter, known
    names in any spelling pass."""
    vehicle, pedestrian = params._preset("vehicle"), params._preset("pedestrian")
    vehicle("vehicle", ["suv", "OneBox"])
    pedestrian("pedestrians", "Male50")
    with pytest.raises(ValueError) as empty:
        vehicle("vehicles", [])
    assert str(empty.value) == (
        "vehicles=[] is empty; give at least one of: "
        "SUV, SUV-text, OneBox, average, compact, sedan, van, sports-car"
    )
    with pytest.raises(ValueError) as unknown:
        vehicle("selfcheck_vehicle", "bus")
    assert str(unknown.value) == (
        "selfcheck_vehicle: unknown vehicle 'bus'; presets with values: SUV, SUV-text, OneBox, "
        "average (compact, sedan, van, sports-car: named in the paper, no values printed)"
    )
    with pytest.raises(ValueError, match=r"^pedestrian: unknown pedestrian 'nobody'; "):
        pedestrian("pedestrian", "nobody")
