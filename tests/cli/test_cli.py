"""The pedthrow command line: sheets, JSON, presets and exit status 2 on bad input."""

import json
import re
import subprocess
import sys
from pathlib import Path

import pytest

from pedthrow.cli import main
from pedthrow.data import sheet

JSON_KEYS = {
    "vehicle_speed_after",
    "launch_speed",
    "launch_angle_deg",
    "range",
    "time_to_ground",
    "slide_distance",
    "throw_distance",
    "pedestrian_time",
    "vehicle_contact_time",
    "contact_distance",
    "vehicle_braking_distance",
    "vehicle_travel",
    "braking_impulse",
    "vehicle_time",
    "rest_gap",
    "ke_loss",
    "ke_loss_percent",
    "critical_impulse_ratio",
}
APPENDIX_A = [
    "--vehicle",
    "SUV",
    "--pedestrian",
    "male50",
    "--speed-kmh",
    "40",
    "--restitution",
    "1.00",
    "--impulse-ratio",
    "1.67",
    "--ground-drag",
    "0.49",
]
APPENDIX_B = [
    "--vehicle",
    "OneBox",
    "--pedestrian",
    "child6",
    "--speed-kmh",
    "50",
    "--restitution",
    "0.069",
    "--impulse-ratio",
    "0",
    "--ground-drag",
    "0.60",
]


def run(capsys, *args):
    code = main(list(args))
    out, err = capsys.readouterr()
    return code, out, err


def test_case_json_has_every_key_in_si(capsys):
    code, out, _ = run(capsys, "case", *APPENDIX_B, "--json")
    assert code == 0
    data = json.loads(out)
    assert JSON_KEYS <= set(data)
    assert data["throw_distance"] == pytest.approx(18.764, abs=5e-4)
    assert data["inputs"]["vehicle_speed"] == pytest.approx(50 / 3.6)


@pytest.mark.parametrize(("args", "name"), [(APPENDIX_A, "appendix_a"), (APPENDIX_B, "appendix_b")])
def test_presets_print_the_appendix_sheet(capsys, args, name):
    """Presets + printed e, μ, f_p give each sheet row (or its documented difference)."""
    code, out, _ = run(capsys, "case", *args)
    assert code == 0
    lines = {
        line.split()[0]: line.split()[1] for line in out.splitlines()[2:] if line.startswith("  ")
    }
    by_symbol = {
        "v'c0": "vehicle_speed_after",
        "Vp0": "launch_speed",
        "θ": "launch_angle_deg",
        "R": "range",
        "tp1": "time_to_ground",
        "s": "slide_distance",
        "sp": "throw_distance",
        "tp": "pedestrian_time",
        "tc1": "vehicle_contact_time",
        "s0": "contact_distance",
        "s2": "vehicle_braking_distance",
        "sveh": "vehicle_travel",
        "PB": "braking_impulse",
        "tc": "vehicle_time",
        "d": "rest_gap",
    }
    expected = {r["key"]: r["reproduced"] for r in sheet(name) if r["section"] == "output"}
    shown = out.split("OUTPUT INFORMATION")[1]
    rows = {ln.split()[0]: ln.split()[1] for ln in shown.splitlines()[1:]}
    for symbol, key in by_symbol.items():
        assert rows[symbol] == expected[key], symbol
    assert lines  # the input block is printed too


def test_sheet_option_equals_presets(capsys):
    _, a, _ = run(capsys, "case", "--sheet", "A", "--json")
    _, b, _ = run(capsys, "case", *APPENDIX_A, "--json")
    a, b = json.loads(a), json.loads(b)
    # Same numbers; the sources say where they came from ("sheet A" against the presets).
    assert a["input_sources"]["vehicle_mass"] == "sheet A"
    assert b["input_sources"]["vehicle_mass"] == "preset SUV (text, Appendix A)"
    for d in (a, b):
        d.pop("input_sources"), d.pop("warnings")
    assert a == b


def test_explicit_option_overrides_preset(capsys):
    _, out, _ = run(capsys, "case", *APPENDIX_B, "--vehicle-mass", "1000", "--json")
    assert json.loads(out)["inputs"]["vehicle_mass"] == 1000.0


def test_toor(capsys):
    code, out, _ = run(capsys, "toor", "--throw-distance", "18.76", "--json")
    assert code == 0 and json.loads(out)["speed_kmh"] == pytest.approx(50.0, abs=0.05)
    code, out, _ = run(capsys, "toor", "--speed-kmh", "50", "--json")
    assert json.loads(out)["throw_distance"] == pytest.approx(18.772, abs=1e-3)


RANGE = "is outside the allowed range"
FINITE = "(must be a finite number)"
BAD = [
    (["--vehicle-mass", "0"], f"--vehicle-mass=0 {RANGE} (0, inf) kg"),
    (["--pedestrian-mass", "-5"], f"--pedestrian-mass=-5 {RANGE} (0, inf) kg"),
    (["--restitution", "1.2"], f"--restitution=1.2 {RANGE} [0, 1]"),
    (["--restitution", "-0.1"], f"--restitution=-0.1 {RANGE} [0, 1]"),
    (["--impulse-ratio", "-1"], f"--impulse-ratio=-1 {RANGE} [0, inf)"),
    (["--ground-drag", "0"], f"--ground-drag=0 {RANGE} (0, inf)"),
    (["--bonnet-angle", "90"], f"--bonnet-angle=90 {RANGE} [0, 90) deg"),
    (["--bonnet-angle", "-1"], f"--bonnet-angle=-1 {RANGE} [0, 90) deg"),
    (["--launch-height", "-0.2"], f"--launch-height=-0.2 {RANGE} [0, inf) m"),
    (["--contact-distance", "-1"], f"--contact-distance=-1 {RANGE} [0, inf) m"),
    (["--uniform-distance", "-1"], f"--uniform-distance=-1 {RANGE} [0, inf) m"),
    (["--speed-kmh", "0"], f"--speed-kmh=0 {RANGE} (0, inf) km/h"),
    (["--speed-kmh", "nan"], f"--speed-kmh=nan {RANGE} (0, inf) km/h {FINITE}"),
    (["--vehicle-decel", "inf"], f"--vehicle-decel=inf {RANGE} (0, inf) g {FINITE}"),
    (["--gravity", "0"], f"--gravity=0 {RANGE} (0, inf) m/s²"),
    (
        ["--impulse-ratio", "5"],
        f"--impulse-ratio=5 {RANGE} [0, 0.9332] (a larger impulse ratio makes Eq 5 negative: "
        "the contact would create energy)",
    ),
    (["--vehicle-mass", "heavy"], "argument --vehicle-mass: invalid float value: 'heavy'"),
    (
        ["--vehicle", "bus"],
        "unknown vehicle 'bus'; presets with values: SUV, SUV-text, OneBox, average (compact, "
        "sedan, van, sports-car: named in the paper, no values printed)",
    ),
]


@pytest.mark.parametrize(("extra", "message"), BAD)
def test_bad_option_exits_2_with_one_line(capsys, extra, message):
    """The whole line: the option, the value as given, the range in the option's unit."""
    code, out, err = run(capsys, "case", *APPENDIX_B, *extra)
    assert code == 2
    assert out == ""
    prog = "pedthrow case" if message.startswith("argument") else "pedthrow"
    assert err == f"{prog}: error: {message}\n"


def test_missing_preset_value_says_what_is_missing(capsys):
    code, _, err = run(
        capsys,
        "case",
        "--vehicle",
        "compact",
        "--pedestrian",
        "male50",
        "--speed-kmh",
        "40",
        "--restitution",
        "0.5",
        "--impulse-ratio",
        "0.5",
        "--ground-drag",
        "0.5",
    )
    assert code == 2 and err.count("\n") == 1
    assert "missing --vehicle-mass, --bonnet-angle;" in err
    assert "'compact' is named in the paper without values" in err


def test_every_missing_option_in_one_line(capsys):
    """`--vehicle sedan` alone names all eight missing options at once (issue 8 item 10)."""
    code, out, err = run(capsys, "case", "--vehicle", "sedan")
    assert code == 2 and out == "" and err.count("\n") == 1
    for opt in (
        "--speed-kmh",
        "--vehicle-mass",
        "--pedestrian-mass",
        "--bonnet-angle",
        "--launch-height",
        "--restitution",
        "--impulse-ratio",
        "--ground-drag",
    ):
        assert opt in err
    # x_L and s_1 default to 0, and a_2 is not needed with x_L = 0
    for opt in ("--contact-distance", "--uniform-distance", "--vehicle-decel"):
        assert opt not in err


def test_unknown_preset_offers_only_presets_with_values(capsys):
    code, _, err = run(capsys, "case", *APPENDIX_B, "--vehicle", "bus")
    assert code == 2
    usable = err.split("presets with values: ")[1].split(" (")[0]
    assert usable.split(", ") == ["SUV", "SUV-text", "OneBox", "average"]
    assert "sedan" in err.split(" (")[1] and "no values printed" in err


@pytest.mark.parametrize(("vehicle", "pedestrian"), [("suv", "MALE50"), ("Suv", "Male50")])
def test_preset_names_are_case_insensitive(capsys, vehicle, pedestrian):
    args = list(APPENDIX_A)
    args[1], args[3] = vehicle, pedestrian
    _, a, _ = run(capsys, "case", *args, "--json")
    _, b, _ = run(capsys, "case", *APPENDIX_A, "--json")
    assert json.loads(a) == json.loads(b)


def test_presets_command_lists_values_and_marks_empty_presets(capsys):
    code, out, _ = run(capsys, "presets", "--json")
    assert code == 0
    data = json.loads(out)
    by_name = {p["name"]: p for p in data["vehicles"]}
    assert by_name["SUV"]["options"]["--vehicle-mass"] == 1700.0
    assert by_name["SUV"]["options"]["--contact-distance"] == 1.11
    assert by_name["sedan"]["has_values"] is False and by_name["sedan"]["options"] == {}
    assert by_name["average"]["other_values"] == {"ble_height_m": 0.804, "bonnet_angle_deg": 71.3}
    peds = {p["name"]: p for p in data["pedestrians"]}
    assert peds["child6"]["options"] == {"--pedestrian-mass": 23.0, "--launch-height": 0.666}
    assert not peds["male95"]["has_values"]
    code, out, _ = run(capsys, "presets")
    assert code == 0
    assert "provides --vehicle-mass 1700, --bonnet-angle 76.6" in out
    sedan = out.split("  sedan")[1].splitlines()[1]
    assert "no values" in sedan


PEDESTRIAN_ONLY = [
    "--vehicle",
    "average",
    "--pedestrian",
    "male50",
    "--speed-kmh",
    "40",
    "--restitution",
    "0.5",
    "--impulse-ratio",
    "0.3",
    "--ground-drag",
    "0.5",
]


def test_vehicle_rows_left_out_without_vehicle_decel(capsys):
    """No a_2 and x_L = 0: the vehicle's rows are null in JSON, absent in text, and said so."""
    from pedthrow.paper.sheet import VEHICLE_DECEL_ROWS

    code, out, _ = run(capsys, "case", *PEDESTRIAN_ONLY, "--json")
    assert code == 0
    data = json.loads(out)
    assert all(data[k] is None for k in VEHICLE_DECEL_ROWS)
    assert data["inputs"]["vehicle_decel"] is None
    assert data["inputs"]["contact_distance"] == 0.0 and data["inputs"]["uniform_distance"] == 0.0
    assert any("--vehicle-decel not given" in n for n in data["notes"])
    assert any("--contact-distance not given: 0 m assumed" in n for n in data["notes"])
    code, out, _ = run(capsys, "case", *PEDESTRIAN_ONLY)
    rows = [ln.split()[0] for ln in out.split("OUTPUT INFORMATION")[1].splitlines()[1:]]
    assert "sp" in rows and not {"s2", "sveh", "tc", "d"} & set(rows)
    assert "note: --vehicle-decel not given" in out


@pytest.mark.parametrize("a2", ["0.3", "1.0", "2.5"])
def test_pedestrian_rows_do_not_depend_on_a2_when_x_l_is_zero(capsys, a2):
    """The stand-in a_2 is harmless: with x_L = 0 only VEHICLE_DECEL_ROWS change with a_2."""
    from pedthrow.paper.sheet import VEHICLE_DECEL_ROWS

    _, without, _ = run(capsys, "case", *PEDESTRIAN_ONLY, "--json")
    _, given, _ = run(capsys, "case", *PEDESTRIAN_ONLY, "--vehicle-decel", a2, "--json")
    without, given = json.loads(without), json.loads(given)
    assert all(given[k] is not None for k in VEHICLE_DECEL_ROWS)
    for key, value in without.items():
        if key not in (*VEHICLE_DECEL_ROWS, "inputs", "notes", "input_sources"):
            assert value == given[key], key


def test_vehicle_decel_required_when_contact_distance_is_positive(capsys):
    code, _, err = run(capsys, "case", *PEDESTRIAN_ONLY, "--contact-distance", "0.5")
    assert code == 2 and err.count("\n") == 1
    assert "missing --vehicle-decel (braking during contact" in err


def test_case_warns_above_critical_impulse_ratio(capsys):
    # Appendix A's case at μ = 2.05 > μ_c (2.022 at μ = 1.67; μ_c does not depend on μ)
    code, out, err = run(capsys, "case", "--sheet", "A", "--impulse-ratio", "2.05", "--json")
    assert code == 0
    data = json.loads(out)
    above = [w for w in data["warnings"] if "above the critical impulse ratio μ_c = 2.02" in w]
    assert len(above) == 1 and above[0].startswith("μ = 2.05")
    assert f"pedthrow: warning: {above[0]}\n" in err  # the same line on stderr
    assert all(line.startswith("pedthrow: warning: ") for line in err.splitlines())
    code, out, err = run(capsys, "case", "--sheet", "A", "--json")
    assert not any("critical" in w for w in json.loads(out)["warnings"])
    assert "critical" not in err


FIT_A = ["fit", "--sheet", "A", "--launch-speed", "9.4", "--launch-angle", "17.5"]
SPEED_A = ["speed", "--sheet", "A", "--throw-distance", "12"]


def _strict_json(text):
    def refuse(name):
        raise ValueError(f"not JSON: {name}")

    return json.loads(text, parse_constant=refuse)


@pytest.mark.parametrize(
    ("args", "message"),
    [
        (
            ["case", *APPENDIX_B, "--impulse-ratio", "1e308"],
            "--impulse-ratio=1e+308 is outside the allowed range [0, 0.9332]",
        ),
        (
            ["case", "--sheet", "B", "--launch-height", "1e308"],
            "--launch-height=1e+308 m is too large to compute",
        ),
        (
            ["case", "--sheet", "A", "--ground-drag", "1e-310"],
            "--ground-drag=1e-310 is too small to compute",
        ),
        (
            [*FIT_A, "--throw-distance", "12.4", "--launch-height", "1e308"],
            "--launch-height=1e+308 m is too large to compute",
        ),
        (
            [*FIT_A, "--throw-distance", "1e308"],
            "--throw-distance=1e+308 m is orders of magnitude beyond",
        ),
        (
            [*FIT_A, "--throw-distance", "12.4", "--gravity", "1e-300"],
            "--gravity=1e-300 m/s² is too small to compute",
        ),
        (
            ["toor", "--speed-kmh", "1e308"],
            "--speed-kmh=1e+308 is outside the allowed range (0, 2.5",
        ),
        (
            [*SPEED_A, "--vehicle-mass", "1e308", "--samples", "100"],
            "--vehicle-mass=1e+308 kg is too large to compute",
        ),
        (["speed", "--sheet", "A", "--throw-distance", "12", "--seed", "-1"], "--seed: -1 is neg"),
    ],
)
def test_extreme_values_are_refused_naming_the_option(capsys, args, message):
    """Issue 8 item 12: the option that causes the overflow is named, in one line."""
    code, out, err = run(capsys, *args)
    assert code == 2 and out == "" and err.count("\n") == 1
    assert message in err, err


def test_sheet_works_with_every_command_that_offers_it(capsys):
    code, out, _ = run(
        capsys, "speed", "--sheet", "B", "--throw-distance", "18.76", "--samples", "200", "--json"
    )
    assert code == 0
    assert _strict_json(out)["speed_kmh_p50"] == pytest.approx(50.0, abs=0.05)
    code, out, _ = run(
        capsys,
        "fit",
        "--sheet",
        "A",
        "--launch-speed",
        "9.26",
        "--launch-angle",
        "17.51",
        "--throw-distance",
        "12.39",
        "--json",
    )
    assert code == 0
    assert _strict_json(out)["impulse_ratio"] == pytest.approx(1.67, abs=0.01)


def test_speed_without_any_solution_says_so(capsys):
    args = ["speed", "--sheet", "A", "--throw-distance", "0.5", "--samples", "300"]  # < x_L
    code, out, _ = run(capsys, *args, "--json")
    assert code == 0
    data = _strict_json(out)
    assert data["speed_kmh_p05"] is None and data["speed_kmh_p50"] is None
    assert data["samples_without_solution"] == 300
    assert sum(data["reasons_without_solution"].values()) == 300
    code, out, _ = run(capsys, *args)
    assert code == 0 and not re.search(r"\b(nan|inf|infinity)\b", out, re.IGNORECASE)
    assert "none (no sample has an admissible solution" in out


def test_toor_bad_input(capsys):
    code, _, err = run(capsys, "toor", "--throw-distance", "-3")
    assert code == 2 and "--throw-distance=-3 is outside" in err
    code, _, err = run(capsys, "toor")
    assert code == 2 and err.count("\n") == 1


def test_console_script_exit_status_and_no_traceback():
    exe = Path(sys.executable).with_name("pedthrow")
    for cmd in ([str(exe)], [sys.executable, "-m", "pedthrow"]):
        p = subprocess.run(
            [*cmd, "case", *APPENDIX_B, "--restitution", "7"],
            capture_output=True,
            text=True,
            check=False,
        )
        assert p.returncode == 2
        assert "Traceback" not in p.stderr and p.stderr.count("\n") == 1
        assert "--restitution=7" in p.stderr
    ok = subprocess.run(
        [str(exe), "case", "--sheet", "B"], capture_output=True, text=True, check=True
    )
    assert "18.76" in ok.stdout


def test_case_vehicle_convention_sheet_gives_appendix_a_vehicle_rows(capsys):
    code, out, _ = run(capsys, "case", "--sheet", "A", "--vehicle-convention", "sheet", "--json")
    assert code == 0
    data = json.loads(out)
    assert data["vehicle_convention"] == "sheet"
    assert round(data["vehicle_speed_after"], 2) == 9.95
    assert round(data["vehicle_braking_distance"], 2) == 6.31
    code, out, _ = run(capsys, "case", "--sheet", "A", "--json")
    assert round(json.loads(out)["vehicle_speed_after"], 2) == 9.93


def test_case_bad_vehicle_convention_exits_2(capsys):
    code, out, err = run(capsys, "case", "--sheet", "A", "--vehicle-convention", "x")
    assert code == 2 and out == ""
    assert err.count("\n") == 1 and "--vehicle-convention" in err


def test_fit_needs_no_vehicle_decel_without_contact_distance(capsys):
    """x_L = 0 (the default): a_2 changes nothing a fit reports, so it is not asked for."""
    args = ["fit", "--vehicle", "average", "--pedestrian", "male50", "--speed-kmh", "40"]
    args += ["--launch-speed", "9.0", "--launch-angle", "20", "--throw-distance", "12", "--json"]
    code, without, err = run(capsys, *args)
    assert code == 0, err
    _, given, _ = run(capsys, *args, "--vehicle-decel", "0.3")
    without, given = _strict_json(without), _strict_json(given)
    # the inputs' provenance differs (a_2 given or not); every fitted number is the same
    assert given.pop("input_sources")["vehicle_decel"] == "user"
    without.pop("input_sources")
    assert without == given
    code, _, err = run(capsys, *args, "--contact-distance", "0.5")
    assert code == 2 and "missing --vehicle-decel" in err


@pytest.mark.parametrize("option", ["--grid", "--details", "--sensitivity", "--frames"])
def test_simulate_refuses_an_output_folder_that_does_not_exist_before_running(
    capsys, tmp_path, option
):
    """One line, exit 2, and no simulation run first (a grid takes minutes)."""
    args = ["simulate", "--vehicle", "SUV", "--pedestrian", "male50", "--speed-kmh", "40"]
    code, out, err = run(capsys, *args, option, str(tmp_path / "missing" / "x.csv"))
    assert code == 2 and out == "" and err.count("\n") == 1
    assert f"{option} " in err and "does not exist" in err


def test_speed_with_a_launch_angle_needs_no_impulse_ratio(capsys):
    code = main(
        [
            "speed",
            "--vehicle",
            "SUV",
            "--pedestrian",
            "male50",
            "--throw-distance",
            "12.4",
            "--launch-angle",
            "17.465",
            "--restitution",
            "1",
            "--ground-drag",
            "0.491",
            "--samples",
            "3",
            "--json",
        ]
    )
    out = json.loads(capsys.readouterr().out)
    assert code == 0 and out["speed_kmh_p50"] == pytest.approx(40.0, abs=0.1)


def test_speed_shows_the_angles_in_degrees_labelled_deg(capsys):
    code, out, _ = run(capsys, *SPEED_A, "--samples", "50")
    assert code == 0
    rows = {ln.split()[0]: ln.split()[1:3] for ln in out.splitlines() if ln.startswith("  ")}
    assert rows["impact_angle"] == ["76.6", "deg"]  # sheet A's γ, not 1.34 rad
    assert rows["road_grade"] == ["0", "deg"]


SHEET_CONVENTION_NOTE = (
    "  (vehicle rows v'c0, s2, sveh, tc1, tc, d under the sheet's convention, "
    "inferred from Appendix A; not momentum-consistent)"
)


def test_case_text_heads_its_two_blocks_and_says_when_the_sheet_convention_is_used(capsys):
    code, out, _ = run(capsys, "case", "--sheet", "A", "--vehicle-convention", "sheet")
    lines = out.splitlines()
    assert code == 0
    assert lines[1] == "INPUT INFORMATION (KNOWNS):"
    assert lines.count("OUTPUT INFORMATION (UNKNOWNS):") == 1
    assert lines[-1] == SHEET_CONVENTION_NOTE
    code, out, _ = run(capsys, "case", "--sheet", "A")
    assert code == 0 and SHEET_CONVENTION_NOTE not in out.splitlines()


def test_speed_with_a_launch_angle_and_no_priors_needs_no_impulse_ratio(capsys):
    """--priors none: μ still follows from the launch angle, and the sources say so."""
    code, out, err = run(
        capsys,
        *("speed", "--vehicle", "SUV", "--pedestrian", "male50", "--throw-distance", "12.4"),
        *("--launch-angle", "17.465", "--restitution", "1", "--ground-drag", "0.491"),
        *("--priors", "none", "--samples", "3", "--json"),
    )
    assert code == 0, err
    sources = json.loads(out)["input_sources"]
    assert sources["launch_angle"] == "user"
    assert sources["impulse_ratio"] == "from the launch angle: μ = tan(γ - θ)"


SPEED_WRAP = [
    *("speed", "--vehicle", "average", "--pedestrian", "male50", "--throw-distance", "12"),
    *("--samples", "20", "--json"),
]  # h 0.959 m > b 0.804 m: a wrap


@pytest.mark.parametrize(
    ("angle", "flag"),
    [
        ("tri:30:40:60", None),  # reaches 60°: a bonnet, whatever its mode
        ("tri:20:30:40", "bonnet angle 40° from the vertical with h > b"),  # its upper end
        ("normal:76.6:2", None),  # a normal's mean, not its sd (2°, flagged before)
        ("normal:30:2", "bonnet angle 30° from the vertical with h > b"),
    ],
)
def test_speed_flags_a_bonnet_angle_from_the_horizontal_by_its_upper_end(capsys, angle, flag):
    code, out, err = run(capsys, *SPEED_WRAP, "--bonnet-angle", angle)
    assert code == 0, err
    data = json.loads(out)
    assert data["projection"] == "wrap"
    said = [w for w in data["warnings"] if w.startswith("bonnet angle ")]
    if flag is None:
        assert said == []
    else:
        assert len(said) == 1 and said[0].startswith(flag), said
        assert f"pedthrow: warning: {said[0]}\n" in err


def test_speed_text_gives_searle_s_bounds_as_impact_speeds(capsys):
    code, out, _ = run(
        capsys, "speed", "--sheet", "B", "--throw-distance", "18.76", "--samples", "20"
    )
    assert code == 0
    lines = [ln for ln in out.splitlines() if ln.startswith("    as impact speed: ")]
    assert len(lines) == 1
    assert lines[0].startswith(
        "    as impact speed: 42.9 to 50.0 km/h (impact speed equivalent of Searle's "
        "projection-speed bounds"
    )


def test_toor_refuses_a_throw_distance_that_overflows_at_the_edge_of_its_range(capsys):
    """At --speed-kmh = its largest allowed value Eq 8's distance rounds up to infinity: one
    line naming it, not "inf" printed nor a traceback."""
    from pedthrow.cli.toor import MAX_SPEED_KMH

    code, out, err = run(capsys, "toor", "--speed-kmh", repr(MAX_SPEED_KMH))
    assert (code, out) == (2, "")
    assert err == "pedthrow: error: throw_distance is not a finite number\n"


def _stored_open_model_run():
    """The committed grid's row of sedan / male50 / 40 km/h as a run of simulate(), with two
    measures the row does not keep (printed n/a): no simulation runs."""
    import csv
    from types import SimpleNamespace

    from pedthrow.paths import DATA

    with open(DATA / "generated" / "open_multibody_details.csv", encoding="utf-8") as f:
        rows = csv.DictReader(line for line in f if not line.startswith("#"))
        row = next(r for r in rows if r["run_id"] == "open-low-sedan-male50-40kmh")

    def number(text):
        try:
            return float(text)
        except ValueError:
            return text

    d = {k: number(v) for k, v in row.items()}
    d.update(vehicle_speed_at_separation=None, contact_distance=None)
    run = SimpleNamespace(
        vehicle="low-sedan",
        pedestrian="male50",
        speed_kmh=40.0,
        timestep=2e-4,
        model="3d",
        struck_side="left",
        mujoco_version="(stored)",
        head_impact_part=row["head_impact_part"],
        flags=tuple(f for f in row["flags"].split(";") if f),
        as_dict=lambda: dict(d),
    )
    return run, d


def test_simulate_text_labels_every_measure_with_its_unit(capsys, monkeypatch):
    import pedthrow.multibody.run as open_model

    stored, d = _stored_open_model_run()
    monkeypatch.setattr(open_model, "simulate", lambda *args, **kw: stored)
    code, out, err = run(
        capsys, "simulate", "--vehicle", "sedan", "--pedestrian", "male50", "--speed-kmh", "40"
    )
    assert code == 0, err
    lines = out.splitlines()
    for label, key, unit in (
        ("launch speed (primary separation)", "launch_speed", "m/s"),
        ("contact time", "contact_time", "s"),
        ("launch speed (last contact before landing)", "alt_launch_speed", "m/s"),
        ("launch angle (last contact before landing)", "alt_launch_angle_deg", "deg"),
        ("momentum residual", "momentum_residual", "N s"),
    ):
        assert f"  {label:<44}{d[key]:10.3f}  {unit}" in lines, label
    assert f"  {'vehicle speed at separation':<44}{'n/a':>10}  m/s" in lines
    assert lines[-2:] == [
        f"  head strikes: {stored.head_impact_part}",
        "  flags: secondary_contact",
    ]


def test_calibrate_takes_1000_samples_and_names_each_file_written(capsys, monkeypatch, tmp_path):
    """The smallest --samples allowed is 1000 (999 is refused); each prior's fitted numbers
    and each file written are printed. (The fit itself is tests/analysis/test_calibrate.py's;
    here it is a stand-in, so the test takes milliseconds.)"""
    from types import SimpleNamespace

    import pedthrow.analysis.calibrate as cal

    asked = []

    def fitted(name, *, samples, seed):
        asked.append((name, samples, seed))
        x = {"calibrated-wrap": (0.81, 0.71), "calibrated-forward": (0.04,)}[name]
        parts = {"fit": {"mean": (0.012, 0.0)}, "holdout": {"mean": (0.034, 0.0)}}
        return SimpleNamespace(calibration=cal.CALIBRATIONS[name], x=x, summary=parts.get)

    def written(results, path, fit_path):
        return [path, fit_path]

    monkeypatch.setattr(cal, "calibrate", fitted)
    monkeypatch.setattr(cal, "write_priors", written)
    code, out, err = run(capsys, "calibrate", "--samples", "999", "--output-dir", str(tmp_path))
    assert (code, out, asked) == (2, "", [])
    assert "--samples=999 is below 1000" in err and err.count("\n") == 1
    code, out, err = run(capsys, "calibrate", "--samples", "1000", "--output-dir", str(tmp_path))
    assert code == 0, err
    assert asked == [("calibrated-wrap", 1000, 0), ("calibrated-forward", 1000, 0)]
    assert out.splitlines() == [
        "calibrated-wrap: e_max = 0.81, k_min = 0.71; median vs Wood mean: fit max 1.2 %, "
        "holdout max 3.4 %",
        "calibrated-forward: e_max = 0.04; median vs Wood mean: fit max 1.2 %, holdout max 3.4 %",
        f"wrote {tmp_path / cal.PRIORS_FILE.name}",
        f"wrote {tmp_path / cal.FIT_FILE.name}",
    ]


def test_simulate_frames_samples_the_run_every_0_05_s_and_writes_its_body_positions(
    capsys, monkeypatch, tmp_path
):
    """--frames asks simulate() for frames every 0.05 s and writes them beside the run's
    output: one geom and one trajectory point stand in for a run's (no simulation runs)."""
    import pandas as pd

    import pedthrow.multibody.run as open_model

    stored, d = _stored_open_model_run()
    stored.settings_digest = "digest0"
    stored.frames = {
        "segment_names": ["head"],
        "part_names": [],
        "t": [0.05],
        "segments": [[(1.0, 1.5, 1.25, 1.75, 0.1)]],
        "vehicle_x": [0.5],
        "points_t": [0.05],
        "points": [(0.5, (2.0, 1.5), (2.5, 1.25), (3.0, 1.0))],
    }
    asked = []

    def recorded(*args, **kw):
        asked.append((args, kw))
        return stored

    monkeypatch.setattr(open_model, "simulate", recorded)
    path = tmp_path / "frames.csv"
    code, out, err = run(
        capsys,
        *("simulate", "--vehicle", "sedan", "--pedestrian", "male50", "--speed-kmh", "40"),
        *("--frames", str(path), "--json"),
    )
    assert code == 0, err
    assert json.loads(out)["launch_speed"] == d["launch_speed"]
    assert [kw["frames_every"] for _, kw in asked] == [0.05]
    text = path.read_text(encoding="utf-8")
    assert text.startswith(
        "# Body positions of one open-model run, not MADYMO's nor Brach (2016)'s (low-sedan / "
        "male50 / 40 km/h; 3d model; MuJoCo (stored); settings digest0), every 0.05 s"
    )
    frames = pd.read_csv(path, comment="#")
    assert list(frames.geom) == ["head", "head_cg", "T1", "pelvis"]
    assert list(frames.x0) == [1.0, 2.0, 2.5, 3.0]
    assert list(frames.x1_vehicle) == [0.75, 1.5, 2.0, 2.5]  # x less the vehicle's 0.5 m
    assert list(frames.r) == [0.1, 0.0, 0.0, 0.0]


def test_simulate_calibration_writes_the_stiffness_scan_of_the_model_and_side(
    capsys, monkeypatch, tmp_path
):
    """--calibration runs the scan's five scales of low-sedan / male50 / 40 km/h with the
    chosen model, side and workers, and writes each head strike (run_grid stubbed)."""
    import pandas as pd

    from pedthrow.multibody import calibration
    from tests.multibody.test_open_analysis import scan_runs

    seen = []

    def fake_grid(case_list, **kw):
        seen.append((list(case_list), kw))
        return scan_runs(case_list)

    monkeypatch.setattr(calibration, "run_grid", fake_grid)
    path = tmp_path / "scan.csv"
    code, out, err = run(
        capsys,
        *("simulate", "--calibration", str(path), "--model", "planar", "--side", "right"),
        *("--workers", "2"),
    )
    assert (code, err) == (0, "")
    assert out == f"stiffness scan (5 runs) written to {path}\n"
    settings = {"max_time": 0.5, "model": "planar", "side": "right"}
    assert seen == [
        (
            [
                ("low-sedan", "male50", 40.0, {"stiffness_scale": k, **settings})
                for k in calibration.SCALES
            ],
            {"workers": 2},
        )
    ]
    text = path.read_text(encoding="utf-8")
    assert text.startswith("# Calibration attempt of the open model")
    scan = pd.read_csv(path, comment="#")
    assert list(scan.stiffness_scale) == list(calibration.SCALES)
    assert list(scan.head_impact_time_s) == [0.125 * k for k in calibration.SCALES]
    assert (scan.case == "low-sedan/male50/40 km/h").all()
