"""What ``pedthrow speed`` prints, line for line: a wrap case on the calibrated priors and a
forward case with ranges and --bounds (tests/cli/speed_text/*.out and *.err, written by the
command and read), the admissibility line for each way the rule is chosen, the scene
tolerances, every input's source in the JSON and the one-line refusals of the inputs that
exclude each other. Small sample counts: the numbers are those of the seeds given."""

import json
from pathlib import Path

import pytest

from pedthrow.cli import main

TEXT = Path(__file__).parent / "speed_text"
WRAP = ["speed", "--vehicle", "average", "--pedestrian", "male50", "--throw-distance", "20"]
ONEBOX = [
    *("speed", "--vehicle", "OneBox", "--pedestrian", "child6", "--throw-distance", "18.76"),
    *("--restitution", "0:0.3", "--impulse-ratio", "0:0.1", "--ground-drag", "0.45:0.75"),
    *("--bonnet-angle", "0:10", "--launch-height", "0.6:0.7"),
]
NO_PRESET = [
    *("speed", "--vehicle-mass", "1500", "--pedestrian-mass", "70", "--bonnet-angle", "70"),
    *("--launch-height", "0.9", "--throw-distance", "15", "--samples", "50"),
]


def _expected(name):
    return (
        (TEXT / f"{name}.out").read_text(encoding="utf-8"),
        (TEXT / f"{name}.err").read_text(encoding="utf-8"),
    )


@pytest.mark.parametrize(
    ("name", "argv"),
    [
        ("wrap", [*WRAP, "--samples", "400"]),
        ("onebox_bounds", [*ONEBOX, "--samples", "300", "--seed", "3", "--bounds"]),
    ],
)
def test_speed_prints_every_line_it_printed_before(capsys, name, argv):
    """The wrap case: inputs with their sources (the calibrated prior's named), μ as k μ_c,
    the rule reported but not applied, Wood's both curves, sensitivity; the OneBox: samples
    rejected by μ <= μ_c with the reason, bounds, Searle as impact speed."""
    assert main(argv) == 0
    out, err = capsys.readouterr()
    want_out, want_err = _expected(name)
    assert out.splitlines() == want_out.splitlines()
    assert err.splitlines() == want_err.splitlines()


def _line(capsys, argv, start):
    assert main(argv) == 0
    return next(ln for ln in capsys.readouterr().out.splitlines() if ln.startswith(start))


RULE = "  admissibility μ <= μ_c: "


@pytest.mark.parametrize(
    ("argv", "line"),
    [
        ([*WRAP, "--require-no-sliding-reversal"], "applied (required)"),
        ([*ONEBOX, "--allow-sliding-reversal"], "not applied (--allow-sliding-reversal)"),
        ([*ONEBOX], "applied (forward projection)"),
        (
            [*NO_PRESET, "--restitution", "0.2", "--ground-drag", "0.6", "--launch-angle", "10"],
            "applied (unknown projection)",
        ),
        (
            ["speed", "--vehicle", "SUV", "--pedestrian", "male50", "--throw-distance", "0.3"],
            "not applied (wrap: μ is an effective value); it would reject 0 of 0 accepted "
            "samples, needing θ >= θ_min(e) = 0.0° at e = 0, 10.0° at e = 0.82; "
            "--require-no-sliding-reversal applies it",
        ),
    ],
    ids=["required", "allowed", "forward", "unknown", "wrap, none accepted"],
)
def test_the_admissibility_line_says_how_the_rule_was_chosen(capsys, argv, line):
    assert _line(capsys, [*argv, "--samples", "50"], RULE) == RULE + line


@pytest.mark.parametrize(
    ("extra", "accepted", "reason"),
    [
        ([], 196, None),
        (["--vehicle-travel", "11.5"], 29, "the vehicle's travel is more than 0.5 m from the "),
        (
            ["--vehicle-travel", "11.5", "--vehicle-travel-tolerance", "3"],
            156,
            "the vehicle's travel is more than 3 m from the measured 11.5 m",
        ),
        (["--rest-gap", "-5"], 10, "the rest gap d is more than 0.5 m from the measured -5 m"),
        (
            ["--rest-gap", "-5", "--rest-gap-tolerance", "4"],
            142,
            "the rest gap d is more than 4 m from the measured -5 m",
        ),
    ],
)
def test_the_vehicle_travel_and_rest_gap_keep_the_samples_within_their_tolerance(
    capsys, extra, accepted, reason
):
    assert main([*ONEBOX, "--samples", "300", "--json", *extra]) == 0
    d = json.loads(capsys.readouterr().out)
    assert d["samples_accepted"] == accepted
    reasons = list(d["reasons_without_solution"])
    assert reasons[0].startswith("μ above the critical impulse ratio μ_c")
    if reason is None:
        assert len(reasons) == 1
    else:
        assert len(reasons) == 2 and reasons[1].startswith(reason)


def test_speed_json_names_the_source_of_every_input(capsys):
    assert main([*ONEBOX, "--samples", "50", "--json"]) == 0
    d = json.loads(capsys.readouterr().out)
    preset = {
        "vehicle": "preset OneBox (text, Appendix B)",
        "pedestrian": "preset child6 (text, Appendix B)",
    }
    assert d["input_sources"] == {
        "vehicle_mass": preset["vehicle"],
        "pedestrian_mass": preset["pedestrian"],
        "bonnet_angle": "user",
        "launch_height": "user",
        "restitution": "user",
        "impulse_ratio": "user",
        "ground_drag": "user",
        "vehicle_decel": preset["vehicle"],
        "contact_distance": preset["vehicle"],
        "uniform_distance": preset["vehicle"],
        "gravity": "default (9.81 m/s²)",
        "bonnet_edge_height": preset["vehicle"],
        "road_grade": "default (0, level)",
        "contact_decel": "default (equal to the vehicle deceleration a_2)",
        "throw_distance": "user",
    }
    assert list(d)[-4:] == ["formulas", "warnings", "not_covered", "input_sources"]


def test_a_fraction_given_sets_mu_and_says_so(capsys):
    argv = [*WRAP, "--impulse-ratio-fraction", "0.5:0.9", "--samples", "50", "--json"]
    assert main(argv) == 0
    d = json.loads(capsys.readouterr().out)
    assert d["inputs"]["impulse_ratio_fraction"] == "uniform 0.5 to 0.9"
    assert d["input_sources"]["impulse_ratio_fraction"] == "user"
    assert d["input_sources"]["impulse_ratio"] == (
        "from the fraction of the critical ratio: μ = k μ_c"
    )
    prior = "prior calibrated-wrap (data/priors/calibrated_priors.csv, Wood et al. 2005)"
    assert d["input_sources"]["restitution"] == d["input_sources"]["ground_drag"] == prior


@pytest.mark.parametrize(
    ("extra", "message"),
    [
        (
            ["--launch-angle", "10", "--impulse-ratio-fraction", "0.5"],
            "give --launch-angle or --impulse-ratio-fraction, not both",
        ),
        (
            ["--launch-angle", "10", "--impulse-ratio", "0.5"],
            "--impulse-ratio is set by --launch-angle or --impulse-ratio-fraction; give one of "
            "them",
        ),
        (
            ["--impulse-ratio-fraction", "0.5", "--impulse-ratio", "0.5"],
            "--impulse-ratio is set by --launch-angle or --impulse-ratio-fraction; give one of "
            "them",
        ),
        (
            [],
            "--priors calibrated needs the projection type, which is unknown (no bonnet "
            "leading-edge height b given (--bonnet-edge-height or a vehicle preset)); give "
            "--priors calibrated-wrap or calibrated-forward, or --restitution --impulse-ratio "
            "--ground-drag",
        ),
        (
            ["--restitution", "0.2"],
            "--priors calibrated needs the projection type, which is unknown (no bonnet "
            "leading-edge height b given (--bonnet-edge-height or a vehicle preset)); give "
            "--priors calibrated-wrap or calibrated-forward, or --impulse-ratio --ground-drag",
        ),
    ],
)
def test_speed_refuses_inputs_that_exclude_each_other_in_one_line(capsys, extra, message):
    assert main([*NO_PRESET, *extra]) == 2
    out, err = capsys.readouterr()
    assert (out, err) == ("", f"pedthrow: error: {message}\n")


def _text_and_json(capsys, argv):
    assert main(argv) == 0
    text = capsys.readouterr().out.splitlines()
    assert main([*argv, "--json"]) == 0
    return text, json.loads(capsys.readouterr().out)


def test_samples_beyond_the_search_limit_are_shown_at_it_and_null_in_json(capsys):
    argv = ["speed", "--sheet", "B", "--throw-distance", "7000:9000", "--samples", "20"]
    text, d = _text_and_json(capsys, argv)
    limit = "≥ 1000 (search limit)"
    assert (
        f"  speed, km/h: 5th 983.7 ± 5.75   median {limit}   95th {limit}  (± Monte Carlo SE)"
        in (text)
    )
    assert "  15 samples need more than the search limit (1000 km/h): ranked above every other" in (
        text
    )
    assert (d["speed_kmh_p50"], d["speed_kmh_p95"], d["speed_kmh_p95_se"]) == (None, None, None)
    assert d["percentiles_at_search_limit"] == [50, 95]
    assert (d["samples_above_search_limit"], d["search_limit_kmh"]) == (15, 1000.0)


def test_one_sample_has_no_standard_error(capsys):
    argv = ["speed", "--sheet", "B", "--throw-distance", "10", "--samples", "1"]
    text, d = _text_and_json(capsys, argv)
    na = "36.2 (SE not available)"
    assert f"  speed, km/h: 5th {na}   median {na}   95th {na}  (± Monte Carlo SE)" in text
    assert all(d[f"speed_kmh_p{q}_se"] is None for q in ("05", "50", "95"))
    assert round(d["speed_kmh_p50"], 1) == 36.2
    assert not any(ln.startswith("  sensitivity") for ln in text)  # needs three accepted


def test_wood_s_wrap_curve_is_not_defined_below_its_range(capsys):
    text, d = _text_and_json(
        capsys, ["speed", "--sheet", "B", "--throw-distance", "0.5", "--samples", "3"]
    )
    assert "    Wood et al. (2005) wrap: not defined at this throw distance" in text
    assert d["formulas"]["wood_2005"]["wrap"]["mean_kmh"] is None


def test_extreme_speeds_are_printed_to_three_significant_digits_on_every_line(capsys):
    """At a throw distance of 1e300 m every speed is beyond 1e7 km/h: Toor-Araszewski, Searle,
    Wood's curves and Searle as impact speed each in three significant digits, not a number of
    150 digits."""
    argv = ["speed", "--sheet", "B", "--throw-distance", "1e300", "--samples", "3"]
    assert main(argv) == 0
    text = capsys.readouterr().out.splitlines()
    assert "  Type I, same throw distance: Toor-Araszewski 2.12e+185 km/h (forward projection)" in (
        text
    )
    assert any(ln.startswith("    Searle 1.06e+151 to 1.24e+151 km/h: ") for ln in text)
    assert any(
        ln.startswith(
            "    Wood et al. (2005) forward_projection: mean 1.33e+151 km/h, 0.1-99.9 percentile "
            "9e+150 to 1.66e+151 km/h (applies; "
        )
        for ln in text
    )
    assert any(ln.startswith("    as impact speed: 1e+151 to 1.17e+151 km/h (") for ln in text)
    assert max(len(w) for ln in text for w in ln.split()) < 40


def test_json_leaves_out_a_stand_in_vehicle_deceleration(capsys):
    """No a_2 given and none needed (x_L = 0): neither its value nor its source is in the JSON;
    the OneBox's a_2 (its preset's) is in both."""
    assert main([*WRAP, "--samples", "20", "--json"]) == 0
    wrap = json.loads(capsys.readouterr().out)
    assert "vehicle_decel" not in wrap["inputs"] and "vehicle_decel" not in wrap["input_sources"]
    assert main([*ONEBOX, "--samples", "20", "--json"]) == 0
    onebox = json.loads(capsys.readouterr().out)
    assert onebox["inputs"]["vehicle_decel"] == "0.7 g"
    assert onebox["input_sources"]["vehicle_decel"] == "preset OneBox (text, Appendix B)"


@pytest.mark.parametrize(
    ("argv", "meaning"),
    [
        (
            [*ONEBOX],
            "in a forward projection V_p can exceed v_c, so Searle's minimum is not a lower "
            "bound on the impact speed",
        ),
        (
            [*WRAP],
            "in a wrap V_p < v_c, so Searle's minimum is a conservative lower bound on the "
            "impact speed",
        ),
        (
            [*NO_PRESET, "--restitution", "0.2", "--ground-drag", "0.6", "--launch-angle", "10"],
            "projection unknown: in a wrap V_p < v_c, so Searle's minimum is a conservative "
            "lower bound on the impact speed; in a forward projection V_p can exceed v_c, so "
            "Searle's minimum is not a lower bound on the impact speed",
        ),
    ],
    ids=["forward", "wrap", "unknown"],
)
def test_json_says_what_searle_s_minimum_means_for_the_projection(capsys, argv, meaning):
    assert main([*argv, "--samples", "20", "--json"]) == 0
    formulas = json.loads(capsys.readouterr().out)["formulas"]
    assert formulas["searle_min_as_impact_speed"] == meaning
    assert list(formulas["wood_2005"]) == ["wrap", "forward_projection"]


def test_command_line_quotes_each_argument_for_a_shell():
    from pedthrow.cli.speed import command_line

    assert command_line(["speed", "--throw-distance", "12:14", "--vehicle", "my car"]) == (
        "pedthrow speed --throw-distance 12:14 --vehicle 'my car'"
    )


@pytest.mark.parametrize(
    ("extra", "flag"),
    [
        (
            ["--bonnet-angle", "13.4"],
            "bonnet angle 13.4° from the vertical with h > b: a near-vertical front on a wrap "
            "is usually an angle measured from the horizontal (use "
            "--bonnet-angle-from-horizontal)",
        ),
        (["--bonnet-angle", "76.6"], None),
        (["--bonnet-angle-from-horizontal", "60"], None),  # γ = 30°, typed from the horizontal
    ],
    ids=["single value under 45", "single value a bonnet", "from the horizontal"],
)
def test_a_single_bonnet_angle_on_a_wrap_is_flagged_when_it_looks_typed_from_the_horizontal(
    capsys, extra, flag
):
    """h 0.959 m > b 0.804 m (average / male50): a wrap; one value, not a range."""
    assert main([*WRAP, "--samples", "20", "--json", *extra]) == 0
    out, err = capsys.readouterr()
    d = json.loads(out)
    assert d["projection"] == "wrap"
    said = [w for w in d["warnings"] if w.startswith("bonnet angle ")]
    assert said == ([] if flag is None else [flag])
    assert ("pedthrow: warning: bonnet angle " in err) == (flag is not None)


def _type_one_lines(capsys, throw_distance):
    assert (
        main(["speed", "--sheet", "B", "--throw-distance", throw_distance, "--samples", "3"]) == 0
    )
    text = capsys.readouterr().out.splitlines()
    return text[next(i for i, ln in enumerate(text) if ln.startswith("  Type I, ")) :]


def test_wood_s_band_without_its_lower_curve_is_given_as_below_its_upper_end(capsys):
    """At 1.8 m Wood's wrap curve has a mean and a 99.9th percentile but no 0.1th."""
    wood = [ln for ln in _type_one_lines(capsys, "1.8") if ln.startswith("    Wood")]
    assert wood[0] == (
        "    Wood et al. (2005) wrap: mean 6.8 km/h, 0.1-99.9 percentile below 15.1 km/h (not "
        "applicable here; wrap projection; fitted to models validated on 185 real wrap accidents "
        "(Wood, Simms & Walsh 2005, Table 1); not split by vehicle class)"
    )
    assert wood[1].startswith(
        "    Wood et al. (2005) forward_projection: mean 12.5 km/h, 0.1-99.9 percentile 7.8 to "
        "18.6 km/h (applies; forward projection; "
    )


def test_searle_s_bounds_that_cannot_be_computed_are_said_so_with_no_impact_speed(capsys):
    """At 1e308 m Searle's bounds overflow: the line says so, and keeps what they would mean."""
    lines = _type_one_lines(capsys, "1e308")
    assert lines[1] == (
        "    Searle: not computable here: bounds on the pedestrian's projection (launch) speed "
        "over all launch angles, not the vehicle's impact speed (friction, 5th to 95th "
        "percentile, 0.60 to 0.60, launch height, 5th to 95th percentile, 0.67 to 0.67 m)"
    )
    assert not any(ln.startswith("    as impact speed") for ln in lines)


def test_printed_speeds_switch_to_three_significant_digits_at_1e7():
    """Below 10 000 000 (in size) fixed decimals; from it three significant digits; a speed
    that overflowed reads "too large to compute"."""
    from pedthrow.cli.speed import _kmh, _num

    assert [_num(x, 1) for x in (9999999.94, 1e7, -9999999.94, -1e7, 2.5e7)] == [
        "9999999.9",
        "1e+07",
        "-9999999.9",
        "-1e+07",
        "2.5e+07",
    ]
    assert _num(0.125, 2) == "0.12"
    assert [_kmh(x) for x in (12.34, 3e9, float("inf"))] == [
        "12.3 km/h",
        "3e+09 km/h",
        "too large to compute",
    ]


def test_bounds_are_left_out_when_no_sample_has_a_solution(capsys):
    """--bounds at 0.5 m on Appendix A (below x_L: no solution): no bounds line nor launch
    angle line in the text, no bounds keys in the JSON; at 12 m both are there."""
    argv = ["speed", "--sheet", "A", "--samples", "30", "--bounds", "--throw-distance"]
    none, d = _text_and_json(capsys, [*argv, "0.5"])
    assert "  speed, km/h: none (no sample has an admissible solution; reasons above)" in none
    assert not any(ln.startswith(("  bounds ", "  launch angle ")) for ln in none)
    assert not any(k.startswith(("speed_kmh_m", "bounds_")) for k in d)
    text, d = _text_and_json(capsys, [*argv, "12"])
    assert "  bounds over the input box: min 39.3 km/h (converged), max 39.3 km/h (converged)" in (
        text
    )
    assert "  launch angle of the accepted samples: 17.5 to 17.5 deg (5th-95th)" in text
    assert (round(d["speed_kmh_min"], 1), round(d["speed_kmh_max"], 1)) == (39.3, 39.3)
