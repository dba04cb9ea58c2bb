"""Which option or target the one-line refusal of a failed ``pedthrow fit`` names, and the
lines of a fit's text that only some fits print (above critical, several active bounds, a
standard deviation at the end of its range)."""

import pytest

import pedthrow.analysis.fit as analysis_fit
from pedthrow.cli import main

SHEET_A = ["fit", "--sheet", "A"]
SUV = ["fit", "--vehicle", "SUV", "--pedestrian", "male50", "--speed-kmh", "40"]
TARGETS = {"--launch-speed": "9.4", "--launch-angle": "17.5", "--throw-distance": "12.4"}
SCIPY = "`f(a)` and `f(b)` must have different signs"  # scipy's reason for a failed bracket


def _argv(case, **targets):
    given = {**TARGETS, **{f"--{k.replace('_', '-')}": v for k, v in targets.items()}}
    return [*case, *(x for pair in given.items() for x in pair)]


@pytest.fixture
def failing_fit(monkeypatch):
    """The fit itself fails as scipy does when it finds no bracket (a ValueError)."""

    def fail(*args, **kwargs):
        raise ValueError(SCIPY)

    monkeypatch.setattr(analysis_fit, "fit_throw", fail)


def _refusal(capsys, argv):
    code = main(argv)
    out, err = capsys.readouterr()
    assert (code, out) == (2, "")
    return err


BEYOND = "orders of magnitude beyond what the model gives for these inputs"
AWAY = "puts the model's results orders of magnitude away from the targets"
FAILS = "so the fit cannot be computed"


@pytest.mark.parametrize(
    ("case", "targets", "line"),
    [
        (
            SHEET_A,
            {},
            f"the fit cannot be computed for these inputs ({SCIPY})",
        ),
        (
            SHEET_A,
            {"launch_angle": "89"},  # the angle is not measured against the model's scale
            f"the fit cannot be computed for these inputs ({SCIPY})",
        ),
        (
            SUV,
            {"launch_speed": "1e5"},
            f"--launch-speed=100000 m/s is {BEYOND} (about 2 to 5 m/s), {FAILS} ({SCIPY})",
        ),
        (
            SUV,
            {"launch_speed": "1e-4"},
            f"--launch-speed=0.0001 m/s is {BEYOND} (about 2 to 5 m/s), {FAILS} ({SCIPY})",
        ),
        (
            SUV,
            {"throw_distance": "1e6"},
            f"--throw-distance=1e+06 m is {BEYOND} (about 1 to 6e+01 m), {FAILS} ({SCIPY})",
        ),
        (
            SUV,
            {"throw_distance": "1e-4"},
            f"--throw-distance=0.0001 m is {BEYOND} (about 1 to 6e+01 m), {FAILS} ({SCIPY})",
        ),
        (
            [*SHEET_A, "--gravity", "1e-5"],
            {},
            f"--gravity=1e-05 m/s² {AWAY}, {FAILS} ({SCIPY})",
        ),
        (
            [*SHEET_A, "--speed-kmh", "1e5"],
            {},
            f"--speed-kmh=100000 km/h {AWAY}, {FAILS} ({SCIPY})",
        ),
        (
            [*SHEET_A, "--speed-kmh", "1e100"],
            {"throw_distance": "60"},
            f"--speed-kmh=1e+100 km/h {AWAY}, {FAILS} ({SCIPY})",
        ),
    ],
)
def test_a_failed_fit_names_the_target_or_option_that_is_orders_of_magnitude_off(
    capsys, failing_fit, case, targets, line
):
    """A target a thousand times outside the model's scale is named with that scale; an input
    whose Appendix A value alone brings the targets back is named instead; else neither."""
    assert _refusal(capsys, _argv(case, **targets)) == f"pedthrow: error: {line}\n"


def _text(capsys, argv):
    assert main(argv) == 0
    return capsys.readouterr().out.splitlines()


HEAD = "Least-squares fit (unweighted) of the enhanced Han-Brach model to a multibody result"
COLUMNS = "                    target     model  residual        sd"
SENSITIVITY = "  sensitivity d(parameter)/d(target):  per m/s    per deg      per m"


def test_a_fit_above_the_critical_impulse_ratio_says_so_in_capitals(capsys):
    """Also: f_p not determined by the closed form, and both reasons it is outside the model."""
    lines = _text(capsys, _argv(SHEET_A, launch_speed="30", throw_distance="5"))
    assert lines[:11] == [
        HEAD,
        "  e    = 1.000   (bounds [0, 1])",
        "  f_pc = 2.454   (impulse ratio μ; critical 2.022, ABOVE critical)",
        "  f_p  = 2.626",
        COLUMNS,
        "  launch speed       30.00     12.61   -17.394         1  m/s",
        "  launch angle       17.50      8.77    -8.733         1  deg",
        "  throw distance      5.00      9.58    +4.576         1  m",
        "  residual sum of squares 400; not an exact match; active bounds: restitution=1 (upper)",
        "  closed-form inversion (exact, bounds ignored): e = 5.32, μ = 1.671, f_p not determined; "
        "outside the model: launch speed 30 m/s above the model's 9.262 m/s at e = 1 "
        "(μ = 1.671): it needs e = 5.32; throw distance 5 m below x_L + airborne range = 8.26 m, "
        "the shortest throw (no slide)",
        SENSITIVITY,
    ]
    assert [line.split()[0] for line in lines[11:]] == [
        "restitution",
        "impulse_ratio",
        "ground_drag",
    ]


def test_a_fit_on_two_bounds_lists_both_separated_by_a_comma(capsys):
    lines = _text(capsys, _argv(SUV, launch_angle="80"))
    assert lines[:11] == [
        HEAD,
        "  e    = 1.000   (bounds [0, 1])",
        "  f_pc = 0.000   (impulse ratio μ; critical 2.022, at or below critical)",
        "  f_p  = 0.006",
        COLUMNS,
        "  launch speed        9.40      4.76    -4.644         1  m/s",
        "  launch angle       80.00     76.60    -3.400         1  deg",
        "  throw distance     12.40     12.40    +0.000         1  m",
        "  residual sum of squares 33.1; not an exact match; active bounds: restitution=1 "
        "(upper), impulse_ratio=0 (lower)",
        "  closed-form inversion (exact, bounds ignored): e = 2.884, μ = -0.05941, "
        "f_p = 0.005756; outside the model: launch angle 80 deg above γ = 76.6 deg: "
        "θ = γ − atan μ ≤ γ for μ ≥ 0; launch speed 9.4 m/s above the model's 4.756 m/s at "
        "e = 1 (μ = 0): it needs e = 2.884",
        SENSITIVITY,
    ]


def test_standard_deviations_at_both_ends_of_their_range_are_taken_one_option_over_sigma():
    """1e-6 and 1e6 are allowed (closed range); an --sd-* option replaces that entry of
    --sigma."""
    from argparse import Namespace

    from pedthrow.cli.fit import _sd

    given = {"sd_launch_speed": 1e-6, "sd_launch_angle": None, "sd_throw_distance": 1e6}
    assert _sd(Namespace(sigma=None, **given)) == (1e-6, None, 1e6)
    assert _sd(Namespace(sigma=[1.0, 57.29578, 1.0], **given)) == (1e-6, 57.29578, 1e6)
    nothing = dict.fromkeys(given)
    assert _sd(Namespace(sigma=None, **nothing)) is None
