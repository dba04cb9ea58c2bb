"""``pedthrow speed`` as a whole command: what it imports (its start-up time) and the numbers
it printed before it was made fast, pinned to the bit on one processor and to 2 units in the
last place across processors (numpy picks its arctan/sin/cos loops by the CPU's SIMD: AVX-512
and AVX2 machines differ in the last bit of a launch angle; the speeds did not differ)."""

import json
import subprocess
import sys

import numpy as np
import pytest

from pedthrow.cli import main
from pedthrow.cli.common import keep_freed_memory

ONEBOX = [
    "speed", "--vehicle", "OneBox", "--pedestrian", "child6", "--throw-distance", "18.76",
    "--restitution", "0:0.3", "--impulse-ratio", "0:0.1", "--ground-drag", "0.45:0.75",
    "--bonnet-angle", "0:10", "--launch-height", "0.6:0.7",
]  # fmt: skip
# what the command does not need: pandas (the sensitivity table is printed from plain rows),
# matplotlib, tqdm (only a run of over 2 s shows a bar) and jinja2 (the case report's)
NOT_IMPORTED = ("pandas", "matplotlib", "tqdm", "jinja2")
PROBE = (
    "import sys\n"
    "from pedthrow.cli import main\n"
    "main(sys.argv[1:])\n"
    "print(' '.join(m for m in sys.modules if m.split('.')[0] in {'pandas', 'matplotlib', "
    "'tqdm', 'jinja2'}), file=sys.stderr)\n"
)


def test_speed_imports_neither_pandas_nor_matplotlib():
    p = subprocess.run(
        [sys.executable, "-c", PROBE, *ONEBOX, "--samples", "20000"],
        capture_output=True,
        text=True,
        check=True,
    )
    assert "sensitivity" in p.stdout
    imported = p.stderr.strip().splitlines()[-1].split() if p.stderr.strip() else []
    assert [m for m in imported if m.startswith(NOT_IMPORTED)] == []


def test_a_normal_input_still_draws_through_scipy_special(capsys):
    """The lazy import of ndtr/ndtri: a truncated normal input works from the command."""
    assert main([*ONEBOX, "--samples", "2000", "--launch-height", "normal:0.65:0.02"]) == 0
    assert "normal, mean 0.65, sd 0.02 m" in capsys.readouterr().out


def _json(capsys, argv):
    assert main(argv) == 0
    return json.loads(capsys.readouterr().out)


# The numbers of pedthrow at 1177688 (before the fast root finder, chunks and sensitivity),
# exactly: the same seed must give the same bits.
PINNED = {
    "onebox-bounds": (
        [*ONEBOX, "--samples", "200000", "--bounds", "--json", "--seed", "5"],
        {
            "speed_kmh_p05": 37.97358136554448,
            "speed_kmh_p50": 45.04048169218159,
            "speed_kmh_p95": 53.456468912871735,
            "speed_kmh_p05_se": 0.018833913665481816,
            "speed_kmh_p50_se": 0.01752782742889991,
            "speed_kmh_p95_se": 0.02227730442694309,
            "samples_without_solution": 65862,
            "launch_angle_deg_accepted": {
                "min": 0.0024023736980490176,
                "p05": 0.6879651157025717,
                "p50": 3.7973363020942195,
                "p95": 8.015816812219327,
                "max": 9.980386981932718,
            },
            "speed_kmh_min": 34.0894543,  # 9 significant digits (Bounds.as_dict)
            "speed_kmh_max": 59.6700885,  # 9 significant digits (Bounds.as_dict)
        },
    ),
    "fraction": (
        ["speed", "--vehicle", "OneBox", "--pedestrian", "male50", "--throw-distance", "20",
         "--impulse-ratio-fraction", "0.2:0.9", "--samples", "50000", "--json"],
        {
            "speed_kmh_p05": 44.23127936320565,
            "speed_kmh_p50": 52.56330670936295,
            "speed_kmh_p95": 59.78901094300559,
            "speed_kmh_p05_se": 0.045932648691646705,
            "samples_without_solution": 0,
        },
    ),
    "rest-gap-sheet": (
        ["speed", "--throw-distance", "19:21", "--vehicle-mass", "1400:1800",
         "--pedestrian-mass", "60:90", "--bonnet-angle", "70:80", "--launch-height", "0.9:1.0",
         "--restitution", "0.1:0.4", "--impulse-ratio", "0.2:0.5", "--ground-drag", "0.5:0.8",
         "--vehicle-decel", "0.6:0.9", "--contact-distance", "0.5:1.2", "--samples", "100000",
         "--rest-gap", "100", "--rest-gap-tolerance", "30", "--bonnet-edge-height", "0.9",
         "--json", "--vehicle-convention", "sheet", "--bounds"],
        {
            "speed_kmh_p05": 127.88838164957244,
            "speed_kmh_p50": 148.5278308680574,
            "speed_kmh_p95": 173.69690978085112,
            "speed_kmh_p50_se": 0.09841996149906151,
            "samples_without_solution": 64669,
            "launch_angle_deg_accepted": {
                "min": 44.68425831357338,
                "p05": 48.93709278679329,
                "p50": 55.08043948782331,
                "p95": 61.4586870182854,
                "max": 65.22577287109307,
            },
            "speed_kmh_min": 117.327532,  # 9 significant digits (Bounds.as_dict)
            "speed_kmh_max": 187.962392,  # 9 significant digits (Bounds.as_dict)
        },
    ),
    "three-samples": (
        [*ONEBOX, "--samples", "3", "--json"],
        {
            "speed_kmh_p05": 39.241173045246775,
            "speed_kmh_p50": 44.28404602520135,
            "speed_kmh_p95": 49.32691900515592,
            "speed_kmh_p05_se": 5.603192199949525,
            "samples_without_solution": 1,
        },
    ),
}  # fmt: skip


@pytest.mark.parametrize("name", list(PINNED))
def test_speed_prints_the_numbers_it_printed_before_to_the_bit(capsys, name):
    argv, want = PINNED[name]
    got = {k: v for k, v in _json(capsys, argv).items() if k in want}
    assert set(got) == set(want)
    for key, value in want.items():
        _same_to_the_last_place(got[key], value, key)


MAX_ULP = 2  # numpy's SIMD transcendental loops differ by up to an ulp between processors


def _same_to_the_last_place(got, want, where):
    """Counts and flags exactly; floats to MAX_ULP units in the last place."""
    if isinstance(want, dict):
        assert list(got) == list(want), where
        for k in want:
            _same_to_the_last_place(got[k], want[k], f"{where}.{k}")
    elif isinstance(want, float):
        assert isinstance(got, float), where
        np.testing.assert_array_max_ulp(got, want, maxulp=MAX_ULP)
    else:
        assert type(got) is type(want) and got == want, where


def test_sensitivity_lines_are_unchanged(capsys):
    assert main([*ONEBOX, "--samples", "123457", "--seed", "99"]) == 0
    out = capsys.readouterr().out
    assert out.split("sensitivity (speed with each input", 1)[1].splitlines()[1:] == [
        "    restitution           50.8    40.1  swing  10.7 km/h",
        "    ground_drag           40.1    49.2  swing   9.1 km/h",
        "    impulse_ratio         44.3    46.1  swing   1.8 km/h",
        "    launch_height         45.0    45.0  swing   0.1 km/h",
        "    impact_angle       inadmissible    44.2  swing inadmissible km/h",
    ]
    assert "  speed, km/h: 5th 38.0 ± 0.02   median 45.0 ± 0.02   95th 53.3 ± 0.03  " in out


def test_keep_freed_memory_is_accepted_on_linux():
    if not sys.platform.startswith("linux"):
        pytest.skip("mallopt is glibc's")
    assert keep_freed_memory() is True


def test_a_wrap_with_an_uncertain_vehicle_deceleration_names_the_launch_angles_it_would_reject(
    capsys,
):
    """A wrap projection with a normal a_2: the no-sliding-reversal rule is not applied, and the
    warning says which launch angles it would need (θ_min(e) at each end of the e range)."""
    argv = [
        "speed", "--vehicle", "SUV", "--pedestrian", "male50", "--throw-distance", "12.4",
        "--restitution", "0.9:1", "--launch-angle", "5:10", "--ground-drag", "0.45:0.6",
        "--vehicle-decel", "normal:0.7:0.05", "--samples", "2000", "--json",
    ]  # fmt: skip
    assert main(argv) == 0
    out = json.loads(capsys.readouterr().out)
    assert out["projection"] == "wrap"
    (rule,) = [w for w in out["warnings"] if "μ <= μ_c (no sliding reversal" in w]
    assert "θ >= θ_min(e) = γ - atan μ_c(e): 12.1° at e = 0.9, 13.3° at e = 1" in rule
