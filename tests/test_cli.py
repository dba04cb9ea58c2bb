"""The pedthrow command line: sheets, JSON, presets and exit status 2 on bad input."""

import json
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
    assert b["input_sources"]["vehicle_mass"] == "preset SUV (Appendix A, Table 1)"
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


BAD = [
    (["--vehicle-mass", "0"], "--vehicle-mass=0 is outside the allowed range (0, inf) kg"),
    (["--pedestrian-mass", "-5"], "--pedestrian-mass=-5 is outside the allowed range (0, inf) kg"),
    (["--restitution", "1.2"], "--restitution=1.2 is outside the allowed range [0, 1]"),
    (["--restitution", "-0.1"], "--restitution=-0.1 is outside"),
    (["--impulse-ratio", "-1"], "--impulse-ratio=-1 is outside the allowed range [0, inf)"),
    (["--ground-drag", "0"], "--ground-drag=0 is outside the allowed range (0, inf)"),
    (["--bonnet-angle", "90"], "--bonnet-angle=90 is outside the allowed range [0, 90) deg"),
    (["--bonnet-angle", "-1"], "--bonnet-angle=-1 is outside"),
    (["--launch-height", "-0.2"], "--launch-height=-0.2 is outside the allowed range [0, inf) m"),
    (["--contact-distance", "-1"], "--contact-distance=-1 is outside the allowed range [0, inf) m"),
    (["--uniform-distance", "-1"], "--uniform-distance=-1 is outside"),
    (["--speed-kmh", "0"], "--speed-kmh=0 is outside the allowed range (0, inf) km/h"),
    (["--speed-kmh", "nan"], "--speed-kmh=nan is outside the allowed range (0, inf) km/h (must be"),
    (["--vehicle-decel", "inf"], "--vehicle-decel=inf is outside"),
    (["--gravity", "0"], "--gravity=0 is outside"),
    (["--impulse-ratio", "5"], "--impulse-ratio=5 is outside the allowed range [0, 0.93"),
    (["--vehicle-mass", "heavy"], "argument --vehicle-mass: invalid float value: 'heavy'"),
    (["--vehicle", "bus"], "unknown vehicle 'bus'"),
]


@pytest.mark.parametrize(("extra", "message"), BAD)
def test_bad_option_exits_2_with_one_line(capsys, extra, message):
    code, out, err = run(capsys, "case", *APPENDIX_B, *extra)
    assert code == 2
    assert out == ""
    assert err.count("\n") == 1 and message in err, err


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
    assert code == 2 and "--vehicle-mass is required" in err and "'compact'" in err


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
