"""What a command prints when it answers: the whole text of ``toor``, ``presets`` and ``fit``
line by line, the keys of their JSON, and exit status 0 (an int, not None)."""

import json
import math
import re

import pytest

from pedthrow.cli import main
from pedthrow.paths import ROOT

TABLE = ROOT / "examples" / "multibody_runs.csv"
TABLE_1 = [
    "fit",
    "--vehicle", "SUV", "--pedestrian", "male50", "--speed-kmh", "40",
    "--launch-speed", "9.4", "--launch-angle", "17.5", "--throw-distance", "12.4",
]  # fmt: skip


def answer(capsys, *argv):
    """stdout of a command that succeeds (status exactly 0)."""
    code = main(list(argv))
    out, err = capsys.readouterr()
    assert code == 0 and type(code) is int, (code, err)
    return out


def test_toor_text_from_a_throw_distance(capsys):
    assert answer(capsys, "toor", "--throw-distance", "20").splitlines() == [
        "Toor-Araszewski forward projection (Brach 2016 Eq 8): v_c = 2.29 s_p^0.6147",
        "  throw distance s_p       20.00 m",
        "  vehicle speed  v_c       14.44 m/s  (52.0 km/h)",
    ]


def test_toor_from_a_speed_in_kmh_gives_the_distance_of_that_speed_in_m_per_s(capsys):
    out = json.loads(answer(capsys, "toor", "--speed-kmh", "40", "--json"))
    assert out == {
        "throw_distance": pytest.approx((40 / 3.6 / 2.29) ** (1 / 0.6147), rel=1e-12),
        "vehicle_speed": pytest.approx(40 / 3.6, rel=1e-15),
        "speed_kmh": 40.0,
    }
    text = answer(capsys, "toor", "--speed-kmh", "40").splitlines()
    assert text[1:] == [
        "  throw distance s_p       13.06 m",
        "  vehicle speed  v_c       11.11 m/s  (40.0 km/h)",
    ]


PRESETS_TEXT = """\
Presets (names are case-insensitive; explicit options override a preset's values)
Vehicle presets (--vehicle NAME, from data/vehicles.csv):
  SUV          Hamacher et al. (2012) SUV as in Appendix A
               provides --vehicle-mass 1700, --bonnet-angle 76.6, --vehicle-decel 0.8, \
--contact-distance 1.11, --uniform-distance 0
  SUV-text     Hamacher et al. (2012) SUV as in the text
               provides --vehicle-mass 1700, --bonnet-angle 76.6
               not printed in the paper: --vehicle-decel, --contact-distance, --uniform-distance
  OneBox       Hamacher et al. (2012) OneBox; grille launch surface at 0 deg as in Appendix B
               provides --vehicle-mass 2350, --bonnet-angle 0, --vehicle-decel 0.7, \
--contact-distance 0, --uniform-distance 0
  average      Average of the six Hamacher et al. (2012) vehicles
               provides --vehicle-mass 1642, --bonnet-angle 71.3
               not printed in the paper: --vehicle-decel, --contact-distance, --uniform-distance
  compact      Hamacher et al. (2012) compact car
               no values: named in the paper only, so not usable alone
  sedan        Hamacher et al. (2012) sedan
               no values: named in the paper only, so not usable alone
  van          Hamacher et al. (2012) van
               no values: named in the paper only, so not usable alone
  sports-car   Hamacher et al. (2012) sports car
               no values: named in the paper only, so not usable alone
Pedestrian presets (--pedestrian NAME, from data/pedestrians.csv):
  male50       50th-percentile male (MADYMO), cg height as used in Appendix A
               provides --pedestrian-mass 75.7, --launch-height 0.959
  male50-text  50th-percentile male (MADYMO), cg height as stated in the text
               provides --pedestrian-mass 75.7, --launch-height 0.8438
  child6       6-year-old child (MADYMO)
               provides --pedestrian-mass 23, --launch-height 0.666
  male95       95th-percentile male (MADYMO)
               no values: named in the paper only, so not usable alone
  female5      5th-percentile female (MADYMO)
               no values: named in the paper only, so not usable alone
"""


def test_presets_text_lists_every_preset_with_what_it_provides(capsys):
    """The shipped data/vehicles.csv and pedestrians.csv as ``pedthrow presets`` shows them
    (checked against the files: the SUV's 1700 kg, 76.6 deg, 0.8 g, 1.11 m; male50's 75.7 kg
    and 0.959 m; the named-only presets without values)."""
    assert answer(capsys, "presets") == PRESETS_TEXT


def test_presets_json_has_each_preset_s_fields_and_option_values(capsys):
    out = json.loads(answer(capsys, "presets", "--json"))
    assert list(out) == ["vehicles", "pedestrians"]
    keys = ["name", "description", "has_values", "options", "other_values", "source"]
    for row in out["vehicles"] + out["pedestrians"]:
        assert list(row) == keys
    suv = out["vehicles"][0]
    assert (suv["name"], suv["has_values"]) == ("SUV", True)
    assert suv["description"] == "Hamacher et al. (2012) SUV as in Appendix A"
    assert suv["options"] == {
        "--vehicle-mass": 1700.0,
        "--bonnet-angle": 76.6,
        "--vehicle-decel": 0.8,
        "--contact-distance": 1.11,
        "--uniform-distance": 0.0,
    }
    assert out["pedestrians"][0]["options"] == {"--pedestrian-mass": 75.7, "--launch-height": 0.959}
    sedan = next(r for r in out["vehicles"] if r["name"] == "sedan")
    assert (sedan["has_values"], sedan["options"]) == (False, {})


def test_fit_weighted_by_sds_says_weighted_and_prints_each_sd(capsys):
    lines = answer(capsys, *TABLE_1, "--sigma", "2", "3", "4", "--sd-throw-distance", "0.5")
    assert lines.splitlines()[0].startswith("Least-squares fit (weighted) of the enhanced")
    sds = [line.split()[-2] for line in lines.splitlines()[5:8]]
    assert sds == ["2", "3", "0.5"]  # --sd-throw-distance overrides --sigma's third


def test_fit_csv_out_says_how_many_runs_were_fitted_and_where(capsys, tmp_path):
    out = tmp_path / "fitted.csv"
    text = answer(capsys, "fit", "--csv", str(TABLE), "--out", str(out))
    assert text == f"pedthrow fit: 6 of 7 runs fitted; table written to {out}\n"
    assert out.read_text(encoding="utf-8").count("\n") == 8  # header + 7 runs, \n endings


def test_fit_csv_json_names_its_source_comments_and_runs(capsys):
    out = json.loads(answer(capsys, "fit", "--csv", str(TABLE), "--json"))
    assert list(out) == ["source", "comments", "runs"]
    assert out["source"] == str(TABLE) and len(out["runs"]) == 7
    assert sum(r["status"] == "fitted" for r in out["runs"]) == 6


def test_fit_csv_json_shows_no_round_off_nor_signed_zero(capsys, tmp_path):
    """The open model's runs, whose exact fits leave residuals of round-off (-8.9e-16 m/s, an
    ssq of 3e-30): the JSON carries 10 decimals, so those are 0.0, never -0.0."""
    src = ROOT / "data" / "generated" / "open_multibody.csv"
    text = answer(capsys, "fit", "--csv", str(src), "--json")
    assert not re.search(r": -0\.0[,\n]", text)
    runs = json.loads(text)["runs"]
    residuals = [r[k] for r in runs for k in r if k.startswith("residual_") and r[k] is not None]
    assert residuals and all(v == 0.0 or abs(v) >= 5e-11 for v in residuals)
    assert any(v == 0.0 for v in residuals) and any(v != 0.0 for v in residuals)


def test_fit_csv_writes_an_inexact_row_to_six_digits_and_an_exact_one_to_ten(capsys):
    """An inexact fit's optimum is found to about 1e-9 of a value (it moved in the 9th digit
    between two OpenBLAS kernels): its numbers are written to 6 significant digits, its
    residuals to 6 digits of the model value (round-off is 0); exact rows keep 10 digits."""
    import csv
    import io

    src = ROOT / "data" / "generated" / "open_multibody.csv"
    rows = list(csv.DictReader(io.StringIO(answer(capsys, "fit", "--csv", str(src)))))
    inexact = [r for r in rows if r["exact"] == "False" and r["restitution"]]
    exact = [r for r in rows if r["exact"] == "True"]
    assert inexact and exact

    def digits(cell):
        mantissa = cell.lstrip("-").split("e")[0].replace(".", "").lstrip("0")
        return len(mantissa)

    numbers = ("restitution", "impulse_ratio", "ground_drag", "ke_loss", "residual_ssq")
    assert max(digits(r[k]) for r in inexact for k in numbers) == 6
    assert max(digits(r[k]) for r in exact for k in ("ke_loss", "critical_impulse_ratio")) == 10
    throws = [(float(r["residual_throw_distance_m"]), float(r["model_throw_distance_m"]))
              for r in inexact]  # fmt: skip
    assert all(res == 0.0 or abs(res) >= 1e-6 * model for res, model in throws)
    assert any(res == 0.0 for res, _ in throws)
    # a value on its bound (e = 0) stays 0, not an empty cell (no log of zero)
    assert any(r["restitution"] == "0" for r in inexact)
    text = answer(capsys, "fit", "--csv", str(src), "--json")
    run = next(r for r in json.loads(text)["runs"] if r["run_id"] == inexact[0]["run_id"])
    assert run["restitution"] == float(inexact[0]["restitution"])


def test_case_json_ends_with_its_notes_and_the_vehicle_convention(capsys):
    out = json.loads(
        answer(capsys, "case", "--vehicle", "SUV", "--pedestrian", "male50", "--speed-kmh", "40",
               "--restitution", "0.9", "--impulse-ratio", "0.5", "--ground-drag", "0.5",
               "--json")
    )  # fmt: skip
    assert list(out)[-2:] == ["notes", "vehicle_convention"]
    assert (out["notes"], out["vehicle_convention"]) == ([], "momentum")


CASE_SUV_TEXT = [
    "case", "--vehicle", "SUV-text", "--pedestrian", "male50", "--speed-kmh", "40",
    "--restitution", "0.2", "--impulse-ratio", "3", "--ground-drag", "0.5",
]  # fmt: skip

CASE_SUV_TEXT_SHEET = """\
Analysis of Pedestrian Throw Distance from Initial Conditions (enhanced Han-Brach model)
INPUT INFORMATION (KNOWNS):
  a2                —  g     deceleration of vehicle (f_c) (not given)
  fp             0.50  -     drag coefficient of pedestrian over distance s
  g              9.81  m/s²  acceleration of gravity
  h             0.959  m     launch height (pedestrian cg)
  s1             0.00  m     vehicle travel at uniform speed (no braking) (default)
  Vc0           11.11  m/s   initial speed of vehicle
  Vc0            40.0  km/h  initial speed of vehicle
  e             0.200  -     coefficient of restitution
  γ             76.60  deg   launch-surface slope from vertical
  fpc           3.000  -     impulse ratio μ = P_t / P_n (tangential to normal impulse)
  mc           1700.0  kg    mass of vehicle
  mp            75.70  kg    mass of pedestrian
  xL             0.00  m     contact distance (s0) (default)
OUTPUT INFORMATION (UNKNOWNS):
  v'c0          10.70  m/s   velocity of vehicle after impact with pedestrian
  Vp0            9.35  m/s   initial (launch) speed of pedestrian
  θ              5.03  deg   launch angle of pedestrian
  R              4.97  m     range of pedestrian throw, launch to ground impact
  tp1            0.53  s     time from impact to pedestrian initial contact with ground
  s              5.16  m     pedestrian ground contact distance, impact to rest
  sp            10.13  m     throw distance, initial contact to pedestrian rest
  tp             1.98  s     total time of travel of pedestrian, initial contact to rest
  tc1            0.00  s     time of vehicle travel from initial contact to s0 + s1
  s0             0.00  m     distance of travel of vehicle with pedestrian contact
  PB             0.00  N·s   impulse due to brake application during contact
  KE_loss      4378.2  J     kinetic energy lost in the contact (Eq 5)
  KE_loss%      4.172  %     Eq 5 as a percentage of the vehicle's initial KE
  μc            3.498  -     critical impulse ratio (sliding ends at separation)
"""
CASE_SUV_TEXT_WARNINGS = [
    "wrap projection: e and μ are effective values that re-express the launch angle and speed "
    "ratio, not a restitution and a friction",
    "projection inconsistent: cg height h = 0.959 m <= leading edge b = 0.960 m says forward "
    "projection by the height rule (Brach 2016), but the launch surface γ = 76.6° from the "
    "vertical is a bonnet (γ >= 45°), a wrap by pedthrow's surface rule; treated as a wrap (h "
    "is within 0.001 m of b)",
    "μ = 3 > 1: an effective value, not a friction coefficient",
]
CASE_SUV_TEXT_NOTES = [
    "--contact-distance not given: 0 m assumed (the default)",
    "--uniform-distance not given: 0 m assumed (the default)",
    "--vehicle-decel not given: the vehicle's travel to rest (s2, sveh, tc, d) is not computed "
    "(x_L = 0, so there is no braking during contact)",
]


def test_case_text_is_the_sheet_then_its_warnings_then_its_notes(capsys):
    """A preset without a_2 or x_L: a2 shown as not given, the defaults flagged, the vehicle's
    rows to rest left out; each warning on stdout after the sheet and once on stderr."""
    code = main(CASE_SUV_TEXT)
    out, err = capsys.readouterr()
    assert code == 0
    assert out == (
        CASE_SUV_TEXT_SHEET
        + "".join(f"  warning: {w}\n" for w in CASE_SUV_TEXT_WARNINGS)
        + "".join(f"  note: {n}\n" for n in CASE_SUV_TEXT_NOTES)
    )
    assert err == "".join(f"pedthrow: warning: {w}\n" for w in CASE_SUV_TEXT_WARNINGS)


def test_case_json_carries_the_same_warnings_and_notes(capsys):
    out = json.loads(answer(capsys, *CASE_SUV_TEXT, "--json"))
    assert (out["warnings"], out["notes"]) == (CASE_SUV_TEXT_WARNINGS, CASE_SUV_TEXT_NOTES)
    assert out["inputs"]["vehicle_decel"] is None and out["vehicle_speed_after"] is not None


def test_fit_of_targets_the_model_reaches_says_exact_match(capsys):
    """Targets from a forward run at e = 0.3, μ = 2.3, f_p = 0.6 on Appendix A's case."""
    argv = ["fit", "--sheet", "A", "--launch-speed", "7.601246", "--launch-angle", "10.098566"]
    lines = answer(capsys, *argv, "--throw-distance", "7.513721").splitlines()
    assert lines[1:4] == [
        "  e    = 0.300   (bounds [0, 1])",
        "  f_pc = 2.300   (impulse ratio μ; critical 3.173, at or below critical)",
        "  f_p  = 0.600",
    ]
    assert lines[8].startswith("  residual sum of squares ") and lines[8].endswith("; exact match")
    assert (
        lines[9] == "  closed-form inversion (exact, bounds ignored): e = 0.3, μ = 2.3, f_p = 0.6"
    )


def test_json_is_indented_by_two_spaces_and_keeps_non_ascii_text(capsys):
    text = answer(capsys, "presets", "--json")
    assert text.startswith('{\n  "vehicles": [\n    {\n      "name": "SUV",\n')
    text = answer(capsys, "fit", "--csv", str(TABLE), "--json")
    assert text.startswith('{\n  "source": ') and text.endswith("\n}\n")
    assert "\\u" not in text  # μ, γ and the like as they are (ensure_ascii=False)


def test_case_json_gives_the_inputs_in_si_with_kmh_and_degrees(capsys):
    out = json.loads(answer(capsys, *CASE_SUV_TEXT, "--json"))
    assert out["inputs"] == {
        "vehicle_decel": None,
        "vehicle_mass": 1700.0,
        "pedestrian_mass": 75.7,
        "restitution": 0.2,
        "impulse_ratio": 3.0,
        "ground_drag": 0.5,
        "launch_height": 0.959,
        "contact_distance": 0.0,
        "uniform_distance": 0.0,
        "vehicle_speed": pytest.approx(40 / 3.6, rel=1e-15),
        "impact_angle": pytest.approx(math.radians(76.6), rel=1e-15),
        "gravity": 9.81,
        "speed_kmh": pytest.approx(40.0, rel=1e-15),
        "impact_angle_deg": pytest.approx(76.6, rel=1e-15),
    }


def test_fit_text_says_when_the_sensitivity_is_not_defined_and_still_succeeds(capsys, monkeypatch):
    """A fit whose Jacobian cannot be solved (sensitivity NaN): one line saying so in place
    of the table, and status 0 (the fit itself is printed)."""
    import dataclasses

    import numpy as np

    import pedthrow.analysis.fit as fitting

    real = fitting.fit_throw

    def singular(*args, **kw):
        return dataclasses.replace(real(*args, **kw), sensitivity=np.full((3, 3), np.nan))

    monkeypatch.setattr(fitting, "fit_throw", singular)
    lines = answer(capsys, *TABLE_1).splitlines()
    assert lines[0] == (
        "Least-squares fit (unweighted) of the enhanced Han-Brach model to a multibody result"
    )
    assert lines[-1] == (
        "  sensitivity d(parameter)/d(target): not defined (the targets do not determine "
        "every parameter at this fit, e.g. no slide leaves f_p free)"
    )
    assert len(lines) == 11


def test_fit_csv_passes_the_assumed_decel_and_contact_distance_on_as_row_defaults(
    capsys, monkeypatch
):
    """--assume-vehicle-decel (default 0.8 g) and --assume-contact-distance (default 0 m) are
    the defaults of the rows that state neither."""
    import pandas as pd

    import pedthrow.analysis.fit as analysis_fit

    asked = []

    def fit_table(runs, *, defaults):
        asked.append(defaults)
        return pd.DataFrame({"run_id": ["a", "b"], "status": ["fitted", "failed"]})

    monkeypatch.setattr(analysis_fit, "fit_table", fit_table)
    out = json.loads(answer(capsys, "fit", "--csv", str(TABLE), "--json"))
    assert out["runs"] == [
        {"run_id": "a", "status": "fitted"},
        {"run_id": "b", "status": "failed"},
    ]
    argv = ["--assume-vehicle-decel", "0.3", "--assume-contact-distance", "0.25"]
    answer(capsys, "fit", "--csv", str(TABLE), "--json", *argv)
    assert asked == [
        {"vehicle_decel_g": 0.8, "contact_distance_m": 0.0},
        {"vehicle_decel_g": 0.3, "contact_distance_m": 0.25},
    ]


@pytest.mark.parametrize(
    ("option", "key", "value"),
    [("--impulse-ratio", "impulse_ratio", "1e-300"), ("--restitution", "restitution", "1e-320")],
)
def test_a_case_whose_arithmetic_underflows_answers_the_same_whatever_numpy_is_set_to(
    capsys, option, key, value
):
    """Underflow to 0 is no failure: a caller that runs the command in process with numpy's
    underflow set to raise gets the same answer, not an overflow refusal or a traceback."""
    import numpy as np

    argv = ["case", "--sheet", "A", option, value, "--json"]
    expected = answer(capsys, *argv)
    with np.errstate(under="raise"):
        assert answer(capsys, *argv) == expected
    assert json.loads(expected)["inputs"][key] == float(value)
