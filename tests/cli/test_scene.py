"""case and fit report the projection, the plausibility flags and every input's source."""

import json

import pytest

from pedthrow.cli import main


def _json(capsys, *argv):
    code = main([*argv, "--json"])
    captured = capsys.readouterr()
    return code, json.loads(captured.out), captured.err


def test_case_reports_projection_and_sources(capsys):
    code, out, err = _json(capsys, "case", "--sheet", "B")
    assert code == 0 and out["projection"] == "forward"
    assert out["input_sources"]["restitution"] == "sheet B"
    assert out["input_sources"]["road_grade"] == "default (0, level)"
    code, out, err = _json(capsys, "case", "--sheet", "A")
    assert out["projection"] == "wrap"
    assert any("μ = 1.67 > 1" in w for w in out["warnings"])
    assert "pedthrow: warning: wrap projection" in err


def test_case_road_grade_and_contact_decel(capsys):
    _, level, _ = _json(capsys, "case", "--sheet", "B")
    _, up, _ = _json(capsys, "case", "--sheet", "B", "--road-grade", "3")
    assert up["throw_distance"] < level["throw_distance"]
    assert up["input_sources"]["road_grade"] == "user"
    _, a, _ = _json(capsys, "case", "--sheet", "A")
    _, b, _ = _json(capsys, "case", "--sheet", "A", "--contact-decel", "0")
    assert b["braking_impulse"] == 0.0 != a["braking_impulse"]
    assert b["vehicle_braking_distance"] != a["vehicle_braking_distance"]


def test_unknown_projection_without_b(capsys):
    _, out, _ = _json(
        capsys,
        "case",
        *("--speed-kmh", "40", "--vehicle-mass", "1500", "--pedestrian-mass", "70"),
        *("--bonnet-angle", "70", "--launch-height", "0.9", "--restitution", "0.3"),
        *("--impulse-ratio", "0.5", "--ground-drag", "0.6", "--vehicle-decel", "0.7"),
        *("--contact-distance", "0", "--uniform-distance", "0"),
    )
    assert out["projection"] == "unknown"
    assert any("give --bonnet-edge-height" in w for w in out["warnings"])


def test_bonnet_angle_typed_from_the_horizontal_is_flagged(capsys):
    base = ["case", "--sheet", "A", "--bonnet-edge-height", "0.8", "--impulse-ratio", "0.1"]
    _, out, _ = _json(capsys, *base, "--bonnet-angle", "13.4")
    assert any("from the horizontal" in w for w in out["warnings"])
    _, fixed, _ = _json(capsys, *base, "--bonnet-angle-from-horizontal", "13.4")
    assert not any("from the horizontal" in w for w in fixed["warnings"])
    assert fixed["inputs"]["impact_angle_deg"] == pytest.approx(76.6)


_WRAP = (
    "wrap projection: e and μ are effective values that re-express the launch angle and speed "
    "ratio, not a restitution and a friction"
)
_PRESET = "{} comes from preset SUV (text, Appendix A): the value of one published case, not "


@pytest.mark.parametrize(
    "argv, warnings",
    [
        (
            ["case", "--sheet", "A", "--impulse-ratio", "0.1"],
            [_WRAP, "e on a bound: 1 (perfectly elastic)"],
        ),
        (
            [
                *("fit", "--vehicle", "SUV", "--pedestrian", "male50", "--speed-kmh", "40"),
                *("--launch-speed", "9.4", "--launch-angle", "20", "--throw-distance", "12.4"),
            ],
            [
                _WRAP,
                _PRESET.format("contact_distance") + "measured for this one",
                _PRESET.format("vehicle_decel") + "measured for this one",
            ],
        ),
    ],
    ids=["case", "fit"],
)
def test_a_steep_bonnet_typed_from_the_horizontal_is_not_flagged_as_typed_from_it(
    capsys, argv, warnings
):
    """--bonnet-angle-from-horizontal 60 on a wrap is 30° from the vertical, under 45°, yet it
    was typed from the horizontal: neither case nor fit says it may have been."""
    extra = ["--bonnet-edge-height", "0.8", "--bonnet-angle-from-horizontal", "60"]
    code, out, err = _json(capsys, *argv, *extra)
    assert code == 0 and out["projection"] == "wrap"
    assert out["input_sources"]["bonnet_angle"] == "user (--bonnet-angle-from-horizontal)"
    assert out["warnings"] == warnings
    assert err == "".join(f"pedthrow: warning: {w}\n" for w in warnings)


def test_fit_flags_an_unreachable_launch_angle(capsys):
    code, out, _ = _json(
        capsys,
        "fit",
        *("--vehicle", "SUV", "--pedestrian", "male50", "--speed-kmh", "40"),
        *("--launch-speed", "9.4", "--launch-angle", "80", "--throw-distance", "12.4"),
    )
    assert code == 0 and out["projection"] == "wrap"
    text = "\n".join(out["warnings"])
    assert "above the surface angle" in text and "outside 0.3 to 1.0" in text
    assert "from preset SUV (text, Appendix A)" in text


@pytest.mark.parametrize(
    ("given", "shown"),
    [
        ("normal:13.4:1", "normal, mean 76.6, sd 1 deg (truncated at ±3 sd)"),
        ("10:20", "uniform 70 to 80 deg"),
        ("tri:10:15:20", "triangular 70 to 80 deg, mode 75"),
    ],
)
def test_an_uncertain_bonnet_angle_from_the_horizontal_is_shown_from_the_vertical(
    capsys, given, shown
):
    argv = ["speed", "--sheet", "A", "--throw-distance", "12", "--samples", "20"]
    assert main([*argv, "--bonnet-angle-from-horizontal", given]) == 0
    line = next(ln for ln in capsys.readouterr().out.splitlines() if "impact_angle " in ln)
    assert line.split(None, 1)[1].startswith(shown)
    assert line.endswith("user (--bonnet-angle-from-horizontal)")


def test_the_projection_of_uncertain_inputs_is_that_of_their_medians():
    """projection_of given reconstruct Distributions: h and γ at their medians, where speed
    classifies them (a skewed triangular h: its median, not the middle of its range)."""
    import argparse

    from pedthrow.analysis.reconstruct import Distribution
    from pedthrow.cli.scene import projection_of

    kw = {
        # median 1 - sqrt(0.5 * 0.1 * 0.09) = 0.93292, not the middle 0.95 nor the mode 0.91
        "launch_height": Distribution("triangular", (0.9, 0.91, 1.0)),
        "impact_angle": Distribution("uniform", (0.2, 0.4)),  # 11° to 23°: a front, no bonnet
    }
    p = projection_of(argparse.Namespace(bonnet_edge_height=0.8), kw)
    assert p.kind == "wrap" and p.launch_height == pytest.approx(1 - 0.0045**0.5, rel=1e-12)
    assert p.bonnet_edge_height == 0.8


ONEBOX_CHILD = [
    *("case", "--vehicle", "OneBox", "--pedestrian", "child6", "--speed-kmh", "30"),
    *("--restitution", "0.3", "--impulse-ratio", "0.1", "--ground-drag", "0.6"),
]
NOT_GIVEN = {
    "gravity": "default (9.81 m/s²)",
    "road_grade": "default (0, level)",
    "contact_decel": "default (equal to the vehicle deceleration a_2)",
}

# Each input's source for the OneBox / child6 case with the user's e, mu and f_p
ONEBOX_CHILD_SOURCES = {
    "speed_kmh": "user",
    "vehicle_mass": "preset OneBox (text, Appendix B)",
    "pedestrian_mass": "preset child6 (text, Appendix B)",
    "bonnet_angle": "preset OneBox (text, Appendix B)",
    "launch_height": "preset child6 (text, Appendix B)",
    "restitution": "user",
    "impulse_ratio": "user",
    "ground_drag": "user",
    "vehicle_decel": "preset OneBox (text, Appendix B)",
    "contact_distance": "preset OneBox (text, Appendix B)",
    "uniform_distance": "preset OneBox (text, Appendix B)",
    "gravity": NOT_GIVEN["gravity"],
    "bonnet_edge_height": "preset OneBox (text, Appendix B)",
    "road_grade": NOT_GIVEN["road_grade"],
    "contact_decel": NOT_GIVEN["contact_decel"],
}


@pytest.mark.parametrize(
    ("argv", "sources"),
    [
        (
            ["case", "--sheet", "A"],
            {
                **{
                    k: "sheet A"
                    for k in (
                        *("speed_kmh", "vehicle_mass", "pedestrian_mass", "bonnet_angle"),
                        *("launch_height", "restitution", "impulse_ratio", "ground_drag"),
                        *("vehicle_decel", "contact_distance", "uniform_distance", "gravity"),
                        "bonnet_edge_height",
                    )
                },
                "road_grade": NOT_GIVEN["road_grade"],
                "contact_decel": NOT_GIVEN["contact_decel"],
            },
        ),
        (
            ONEBOX_CHILD,
            ONEBOX_CHILD_SOURCES,
        ),
        (
            [*ONEBOX_CHILD, "--gravity", "9.8", "--contact-decel", "0.5", "--road-grade", "2"],
            {
                **ONEBOX_CHILD_SOURCES,
                "gravity": "user",
                "road_grade": "user",
                "contact_decel": "user",
            },
        ),
        (
            [
                *("case", "--vehicle", "average", "--pedestrian", "male50", "--speed-kmh", "40"),
                *("--restitution", "0.3", "--impulse-ratio", "0.3", "--ground-drag", "0.6"),
                *("--bonnet-angle-from-horizontal", "20", "--bonnet-edge-height", "0.9"),
            ],
            {
                "speed_kmh": "user",
                "vehicle_mass": "preset average (text)",
                "pedestrian_mass": "preset male50 (text, Appendix A)",
                "bonnet_angle": "user (--bonnet-angle-from-horizontal)",
                "launch_height": "preset male50 (text, Appendix A)",
                "restitution": "user",
                "impulse_ratio": "user",
                "ground_drag": "user",
                "vehicle_decel": "default",
                "contact_distance": "default",
                "uniform_distance": "default",
                "gravity": NOT_GIVEN["gravity"],
                "bonnet_edge_height": "user",
                "road_grade": NOT_GIVEN["road_grade"],
                "contact_decel": NOT_GIVEN["contact_decel"],
            },
        ),
    ],
    ids=["sheet A", "OneBox child6", "OneBox child6 scene given", "from the horizontal"],
)
def test_case_json_names_the_source_of_every_input(capsys, argv, sources):
    code, out, err = _json(capsys, *argv)
    assert code == 0, err
    assert out["input_sources"] == sources
    assert list(out["input_sources"]) == list(sources)  # the options' order, then the scene's


def test_the_bonnet_edge_height_of_the_sheet_sets_the_projection(capsys):
    """--sheet B alone: b = 1.021 m of Appendix B's sheet against h = 0.666 m, a forward
    projection, the source "sheet B"."""
    _, out, _ = _json(capsys, "case", "--sheet", "B")
    assert out["projection"] == "forward"
    assert out["projection_detail"]["launch_height_m"] == 0.666
    assert out["projection_detail"]["bonnet_edge_height_m"] == 1.021
    assert out["input_sources"]["bonnet_edge_height"] == "sheet B"


@pytest.mark.parametrize(
    ("extra", "message"),
    [
        (["--road-grade", "31"], "--road-grade=31 is outside the allowed range [-30, 30] deg"),
        (
            ["--road-grade", "-30.5"],
            "--road-grade=-30.5 is outside the allowed range [-30, 30] deg",
        ),
        (
            ["--contact-decel", "-0.1"],
            "--contact-decel=-0.1 is outside the allowed range [0, inf) g",
        ),
        (
            ["--bonnet-edge-height", "0"],
            "--bonnet-edge-height=0 is outside the allowed range (0, inf) m",
        ),
        (
            ["--bonnet-angle-from-horizontal", "0"],
            "--bonnet-angle-from-horizontal=0 is outside the allowed range (0, 90] deg",
        ),
        (
            ["--bonnet-angle-from-horizontal", "90.5"],
            "--bonnet-angle-from-horizontal=90.5 is outside the allowed range (0, 90] deg",
        ),
        (
            ["--bonnet-angle", "10", "--bonnet-angle-from-horizontal", "20"],
            "give --bonnet-angle (from the vertical) or --bonnet-angle-from-horizontal, not both",
        ),
    ],
)
def test_a_scene_option_out_of_range_is_refused_in_one_line(capsys, extra, message):
    assert main(["case", "--sheet", "A", *extra]) == 2
    out, err = capsys.readouterr()
    assert (out, err) == ("", f"pedthrow: error: {message}\n")


@pytest.mark.parametrize(
    ("extra", "message"),
    [
        (["--road-grade", "0:31"], "--road-grade=31 is outside the allowed range [-30, 30] deg"),
        (
            ["--contact-decel", "-1:0.5"],
            "--contact-decel=-1 is outside the allowed range [0, inf) g",
        ),
        (
            ["--bonnet-angle-from-horizontal", "normal:0:1"],
            "--bonnet-angle-from-horizontal=0 is outside the allowed range (0, 90] deg",
        ),
    ],
)
def test_each_end_of_a_scene_range_is_checked(capsys, extra, message):
    argv = ["speed", "--sheet", "A", "--throw-distance", "12", "--samples", "20", *extra]
    assert main(argv) == 2
    out, err = capsys.readouterr()
    assert (out, err) == ("", f"pedthrow: error: {message}\n")


def test_speed_takes_the_bonnet_edge_height_as_one_value_only(capsys):
    argv = ["speed", "--sheet", "A", "--throw-distance", "12", "--samples", "20"]
    assert main([*argv, "--bonnet-edge-height", "0.8:0.9"]) == 2
    assert capsys.readouterr().err.splitlines()[-1] == (
        "pedthrow speed: error: argument --bonnet-edge-height: invalid float value: '0.8:0.9'"
    )


def test_fit_has_no_road_grade_and_case_takes_one_value(capsys):
    """fit's launch is fitted on a level road: no --road-grade; case's scene options are
    single values (float), speed's ranges."""
    fit = ["fit", "--sheet", "A", "--launch-speed", "9", "--launch-angle", "20"]
    assert main([*fit, "--throw-distance", "12", "--road-grade", "2"]) == 2
    assert "unrecognized arguments: --road-grade 2" in capsys.readouterr().err
    assert main(["case", "--sheet", "A", "--contact-decel", "0:0.5"]) == 2
    assert (
        capsys.readouterr()
        .err.splitlines()[-1]
        .startswith(
            "pedthrow case: error: argument --contact-decel-g/--contact-decel: invalid float value"
        )
    )


def test_apply_scene_adds_the_grade_in_radians_and_the_contact_deceleration_in_g():
    import argparse
    import math

    from pedthrow.analysis.reconstruct import Distribution
    from pedthrow.cli.scene import apply_scene

    ns = argparse.Namespace
    assert apply_scene(ns(road_grade=None, contact_decel=None), {"a": 1}) == {"a": 1}
    assert apply_scene(ns(), {}) == {}  # fit: neither option offered
    kw = apply_scene(ns(road_grade=3.0, contact_decel=0.25), {"a": 1})
    assert kw == {"a": 1, "road_grade": pytest.approx(math.radians(3.0)), "contact_decel": 0.25}
    grade = apply_scene(ns(road_grade=Distribution("uniform", (1.0, 3.0))), {})["road_grade"]
    assert (grade.kind, grade.params) == (
        "uniform",
        pytest.approx((math.radians(1.0), math.radians(3.0))),
    )


def test_a_normal_road_grade_or_contact_decel_is_checked_at_its_mean_not_its_sd():
    """normal:MEAN:SD: the mean must lie in the range; the sd (here 40 deg, 2 g) is not a
    grade or a deceleration and is passed on as it is."""
    import argparse
    import math

    from pedthrow.analysis.reconstruct import Distribution
    from pedthrow.cli.scene import apply_scene

    args = argparse.Namespace(
        road_grade=Distribution("normal", (2.0, 40.0)),
        contact_decel=Distribution("normal", (0.5, 2.0)),
    )
    kw = apply_scene(args, {})
    assert (kw["road_grade"].kind, kw["road_grade"].params) == (
        "normal",
        pytest.approx((math.radians(2.0), math.radians(40.0))),
    )
    assert kw["contact_decel"] is args.contact_decel


def test_the_projection_of_a_normal_input_is_that_of_its_mean():
    """h at its mean against b; γ at its mean for the surface rule (a bonnet at 70°, a front
    at 20°)."""
    import argparse
    import math

    from pedthrow.analysis.reconstruct import Distribution
    from pedthrow.cli.scene import projection_of

    def at(b, gamma_deg):
        kw = {
            "launch_height": Distribution("normal", (0.95, 0.02)),
            "impact_angle": Distribution("normal", (math.radians(gamma_deg), math.radians(2))),
        }
        return projection_of(argparse.Namespace(bonnet_edge_height=b), kw)

    p = at(0.8, 20.0)
    assert (p.kind, p.launch_height, p.bonnet_edge_height) == ("wrap", 0.95, 0.8)
    front = at(1.0, 20.0)
    assert (front.kind, front.inconsistent) == ("forward", False)
    bonnet = at(1.0, 70.0)
    assert (bonnet.kind, bonnet.inconsistent) == ("wrap", True)


def test_a_published_case_s_contact_distance_and_deceleration_are_flagged_by_preset(capsys):
    code, out, err = _json(
        capsys,
        *("case", "--vehicle", "SUV", "--pedestrian", "male50", "--speed-kmh", "40"),
        *("--restitution", "0.3", "--impulse-ratio", "0.5", "--ground-drag", "0.7"),
    )
    assert code == 0
    flags = [w for w in out["warnings"] if " comes from " in w]
    assert flags == [
        f"{dest} comes from preset SUV (text, Appendix A): the value of one published case, "
        "not measured for this one"
        for dest in ("contact_distance", "vehicle_decel")
    ]
    assert all(f"pedthrow: warning: {w}\n" in err for w in flags)
    _, given, _ = _json(
        capsys,
        *("case", "--vehicle", "SUV", "--pedestrian", "male50", "--speed-kmh", "40"),
        *("--restitution", "0.3", "--impulse-ratio", "0.5", "--ground-drag", "0.7"),
        *("--contact-distance", "1", "--vehicle-decel", "0.7"),
    )
    assert not any(" comes from " in w for w in given["warnings"])


NO_B = [
    *("case", "--speed-kmh", "40", "--vehicle-mass", "1500", "--pedestrian-mass", "70"),
    *("--bonnet-angle", "70", "--launch-height", "0.9", "--restitution", "0.3"),
    *("--impulse-ratio", "0.5", "--ground-drag", "0.6", "--vehicle-decel", "0.7"),
    *("--contact-distance", "0", "--uniform-distance", "0"),
]


@pytest.mark.parametrize(
    ("argv", "b", "source"),
    [
        (NO_B, None, "missing"),
        ([*NO_B, "--vehicle", "compact"], None, "missing"),  # a preset that prints no b
        (["case", "--sheet", "B", "--vehicle", "compact"], 1.021, "sheet B"),  # then the sheet's
    ],
    ids=["nothing", "preset without b", "preset without b, sheet B"],
)
def test_the_bonnet_edge_height_falls_back_from_the_preset_to_the_sheet_else_is_missing(
    capsys, argv, b, source
):
    code, out, _ = _json(capsys, *argv)
    assert code == 0
    assert out["input_sources"]["bonnet_edge_height"] == source
    assert out["projection_detail"]["bonnet_edge_height_m"] == b
    assert out["projection"] == ("unknown" if b is None else "forward")


FP_BAND = "outside 0.3 to 1.0 (the usual pedestrian-ground drag; Brach's fits average 0.42)"


@pytest.mark.parametrize(
    ("extra", "flags"),
    [
        ([], []),
        (
            ["--restitution", "0", "--ground-drag", "0.2"],
            ["e on a bound: 0 (perfectly plastic)", f"f_p 0.2 {FP_BAND}"],
        ),
        (
            ["--restitution", "1", "--ground-drag", "1.1"],
            ["e on a bound: 1 (perfectly elastic)", f"f_p 1.1 {FP_BAND}"],
        ),
    ],
)
def test_case_flags_e_on_a_bound_and_f_p_outside_the_usual_band_on_stderr_and_in_json(
    capsys, extra, flags
):
    """--sheet B (a forward projection, e = 0.069, f_p = 0.6): no flag until e or f_p is
    given outside; each flag in the JSON and as one stderr line, in that order."""
    code, out, err = _json(capsys, "case", "--sheet", "B", *extra)
    assert code == 0
    assert out["warnings"] == flags
    assert err == "".join(f"pedthrow: warning: {w}\n" for w in flags)


def test_preset_labels_name_the_parts_of_the_paper_their_values_are_printed_in():
    """ "text before Table 1" is a place in the text; male50-text contradicts Appendix A."""
    from pedthrow.cli.scene import _preset_label
    from pedthrow.data import pedestrians, vehicles

    labels = {
        p.name: _preset_label(kind, p)
        for kind, table in (("vehicle", vehicles()), ("pedestrian", pedestrians()))
        for p in table.values()
        if p.has_values
    }
    assert labels == {
        "SUV": "preset SUV (text, Appendix A)",
        "SUV-text": "preset SUV-text (text)",
        "OneBox": "preset OneBox (text, Appendix B)",
        "average": "preset average (text)",
        "male50": "preset male50 (text, Appendix A)",
        "male50-text": "preset male50-text (text)",
        "child6": "preset child6 (text, Appendix B)",
    }


@pytest.mark.parametrize(
    ("source", "label"),
    [
        ("Brach 2016, Table 1", "preset P (Table 1)"),
        ("Appendix B and Table 1", "preset P (Appendix B, Table 1)"),
        ("text before Table 1; Table 1", "preset P (text, Table 1)"),
        ("Appendix B; contradicts Appendix A's 0.959 m", "preset P (Appendix B)"),
        ("a measured vehicle", "preset P (text)"),
    ],
)
def test_a_preset_label_lists_the_parts_of_its_source_note_in_the_paper_s_order(source, label):
    """Text, Appendix A, Appendix B, Table 1; a part its note contradicts is left out, and a
    note that names none of them is the text."""
    from types import SimpleNamespace

    from pedthrow.cli.scene import _preset_label

    assert _preset_label("vehicle", SimpleNamespace(name="P", source=source)) == label
