"""What a command prints when it answers: the whole text of ``toor``, ``presets`` and ``fit``
line by line, the keys of their JSON, and exit status 0 (an int, not None)."""

import json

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


FIT_TABLE_1 = [
    "Least-squares fit (unweighted) of the enhanced Han-Brach model to a multibody result",
    "  e    = 1.000   (bounds [0, 1])",
    "  f_pc = 1.673   (impulse ratio μ; critical 2.022, at or below critical)",
    "  f_p  = 0.491",
    "                    target     model  residual        sd",
    "  launch speed        9.40      9.27    -0.129         1  m/s",
    "  launch angle       17.50     17.47    -0.035         1  deg",
    "  throw distance     12.40     12.40    -0.000         1  m",
    "  residual sum of squares 0.0177; not an exact match; active bounds: restitution=1 (upper)",
    "  closed-form inversion (exact, bounds ignored): e = 1.029, μ = 1.671, f_p = 0.4899; "
    "outside the model: launch speed 9.4 m/s above the model's 9.262 m/s at e = 1 "
    "(μ = 1.671): it needs e = 1.029",
    "  sensitivity d(parameter)/d(target):  per m/s    per deg      per m",
    "    restitution                               +0         +0         +0",
    "    impulse_ratio                       +0.01673   -0.06179         +0",
    "    ground_drag                        +0.009547   -0.03526   -0.06592",
]


def test_fit_text_of_table_1_line_by_line(capsys):
    """Table 1's SUV / male50 at 40 km/h: e on its upper bound, so not an exact match, and
    the closed form says which target lies outside the model."""
    assert answer(capsys, *TABLE_1).splitlines() == FIT_TABLE_1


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


def test_case_json_ends_with_its_notes_and_the_vehicle_convention(capsys):
    out = json.loads(
        answer(capsys, "case", "--vehicle", "SUV", "--pedestrian", "male50", "--speed-kmh", "40",
               "--restitution", "0.9", "--impulse-ratio", "0.5", "--ground-drag", "0.5",
               "--json")
    )  # fmt: skip
    assert list(out)[-2:] == ["notes", "vehicle_convention"]
    assert (out["notes"], out["vehicle_convention"]) == ([], "momentum")
