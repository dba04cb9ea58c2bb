"""The one line a refused command prints on stderr, in full, and its exit status: a missing
command or option, a value out of range, an operating-system failure naming its files."""

import errno
import warnings

import pytest

from pedthrow import __version__
from pedthrow.cli import main

TABLE_1 = [
    "fit",
    "--vehicle", "SUV", "--pedestrian", "male50", "--speed-kmh", "40",
    "--launch-speed", "9.4", "--launch-angle", "17.5", "--throw-distance", "12.4",
]  # fmt: skip


def refused(capsys, *argv, code=2):
    """stderr of a refused command: nothing on stdout, the status ``code``."""
    got = main(list(argv))
    out, err = capsys.readouterr()
    assert (got, out) == (code, ""), (got, out, err)
    return err


def test_no_command_is_refused_naming_the_missing_command(capsys):
    err = refused(capsys)
    assert err == "pedthrow: error: the following arguments are required: command\n"


def test_version_prints_the_package_version(capsys):
    with pytest.raises(SystemExit) as stop:
        main(["--version"])
    assert stop.value.code == 0
    assert capsys.readouterr().out == f"pedthrow {__version__}\n"


def test_toor_needs_a_throw_distance_or_a_speed(capsys):
    err = refused(capsys, "toor")
    required = "one of the arguments --throw-distance --speed-kmh is required"
    assert err == f"pedthrow toor: error: {required}\n"


def test_toor_refuses_a_speed_of_zero_naming_its_range_in_kmh(capsys):
    err = refused(capsys, "toor", "--speed-kmh", "0")
    assert err == (
        "pedthrow: error: --speed-kmh=0 is outside the allowed range (0, 2.51369e+190] km/h\n"
    )


@pytest.mark.parametrize(
    ("option", "value"),
    [("--sd-launch-speed", "0"), ("--sd-launch-angle", "0"), ("--sd-throw-distance", "2e6")],
)
def test_fit_refuses_a_standard_deviation_out_of_range_naming_it(capsys, option, value):
    err = refused(capsys, *TABLE_1, option, value)
    shown = "0" if value == "0" else "2e+06"
    assert err == (
        f"pedthrow: error: {option}={shown} is outside the allowed range [1e-06, 1e+06] "
        "(a standard deviation; only the ratios of the three matter)\n"
    )


def _failing(monkeypatch, exc):
    import pedthrow.cli.presets as presets

    def fails(args):
        raise exc

    monkeypatch.setattr(presets, "run", fails)  # register() binds run when main builds


@pytest.mark.parametrize(
    ("exc", "line"),
    [
        (
            OSError(errno.EXDEV, "Invalid cross-device link", "/a/t.tmp", None, "/b/out.csv"),
            "/a/t.tmp -> /b/out.csv: Invalid cross-device link",
        ),
        (
            OSError(errno.ENOSPC, "No space left on device", "/x/out.csv"),
            "/x/out.csv: No space left on device",
        ),
        (OSError("the disk went away"), "the disk went away"),
        (OSError(), "OSError"),
    ],
    ids=["two files", "one file", "no file", "nothing"],
)
def test_an_os_failure_is_one_line_naming_its_files(capsys, monkeypatch, exc, line):
    _failing(monkeypatch, exc)
    assert refused(capsys, "presets") == f"pedthrow: error: {line}\n"


def test_an_unknown_preset_is_one_line_with_status_2(capsys):
    err = refused(capsys, "case", "--vehicle", "nosuch", "--speed-kmh", "40")
    assert err == (
        "pedthrow: error: unknown vehicle 'nosuch'; presets with values: SUV, SUV-text, "
        "OneBox, average (compact, sedan, van, sports-car: named in the paper, no values "
        "printed)\n"
    )


def test_a_value_the_model_refuses_is_one_line_with_status_2(capsys):
    err = refused(capsys, "case", "--sheet", "A", "--restitution", "2")
    assert err == "pedthrow: error: --restitution=2 is outside the allowed range [0, 1]\n"


FIT_A = ["fit", "--sheet", "A", "--launch-speed", "9.4", "--launch-angle", "17.5"]
SPEED_A = ["speed", "--sheet", "A", "--throw-distance", "12", "--samples", "100"]
BEYOND = "these inputs are beyond what floating-point arithmetic can carry"


@pytest.mark.parametrize(
    ("args", "line"),
    [
        (
            ["case", "--sheet", "B", "--launch-height", "1e308"],
            "--launch-height=1e+308 m is too large to compute (the arithmetic overflows); with "
            "the other inputs as given it computes up to about 9.16e+306 m",
        ),
        (
            ["case", "--sheet", "A", "--ground-drag", "1e-310"],
            "--ground-drag=1e-310 is too small to compute (the arithmetic overflows); with the "
            "other inputs as given it computes down to about 2.21e-308",
        ),
        (
            ["case", "--sheet", "A", "--speed-kmh", "1e200"],
            "--speed-kmh=1e+200 km/h is too large to compute (the arithmetic overflows); with "
            "the other inputs as given it computes up to about 8.42e+152 km/h",
        ),
        (
            ["case", "--sheet", "A", "--vehicle-mass", "1e308", "--pedestrian-mass", "1e308"],
            f"{BEYOND} (the arithmetic overflows); no single option is to blame",
        ),
        (
            [*FIT_A, "--throw-distance", "12.4", "--launch-height", "1e308"],
            "--launch-height=1e+308 m is too large to compute (the fit's residuals would not be "
            "finite); with the other inputs as given it computes up to about 9.16e+306 m",
        ),
        (
            [*FIT_A, "--throw-distance", "12.4", "--gravity", "1e-300"],
            "--gravity=1e-300 m/s² is too small to compute (the fit's residuals would not be "
            "finite); with the other inputs as given it computes down to about 7.15e-154 m/s²",
        ),
        (
            [*SPEED_A, "--vehicle-mass", "1e308"],
            "--vehicle-mass=1e+308 kg is too large to compute (the model overflows); with the "
            "other inputs as given it computes up to about 4.66e+303 kg",
        ),
        (
            [*SPEED_A, "--gravity", "1e-200", "--launch-height", "1e200"],
            "--gravity=1e-200 m/s² is too small to compute (the model overflows); with the "
            "other inputs as given it computes down to about 1.11e-108 m/s²",
        ),
        (
            [*SPEED_A, "--vehicle-mass", "1e308", "--pedestrian-mass", "1e308"],
            f"{BEYOND} (the model overflows); no single option is to blame",
        ),
    ],
)
def test_inputs_the_arithmetic_cannot_carry_are_refused_blaming_one_option(capsys, args, line):
    """The option blamed, its value in its own unit, and how far the case computes."""
    assert refused(capsys, *args) == f"pedthrow: error: {line}\n"


def test_a_fit_whose_speed_puts_the_model_far_from_the_targets_blames_the_speed_in_kmh(capsys):
    """The one line only: no numpy overflow warning from the failed fit before it."""
    with warnings.catch_warnings(record=True) as caught:
        warnings.simplefilter("always")
        err = refused(capsys, *FIT_A, "--throw-distance", "12.4", "--speed-kmh", "1e100")
    assert [str(w.message) for w in caught] == []
    start = (
        "pedthrow: error: --speed-kmh=1e+100 km/h puts the model's results orders of magnitude "
        "away from the targets, so the fit cannot be computed ("
    )
    assert err.startswith(start) and err.endswith(")\n")  # then scipy's reason, in brackets


PRESETS_HINT = "(pedthrow presets lists what each preset provides)"
CASE_PARAMETERS = ["--restitution", "0.2", "--impulse-ratio", "0.05", "--ground-drag", "0.5"]


@pytest.mark.parametrize(
    ("args", "line"),
    [
        (
            ["--speed-kmh", "40"],
            "missing --vehicle-mass, --pedestrian-mass, --bonnet-angle, --launch-height, "
            "--restitution, --impulse-ratio, --ground-drag; a --vehicle/--pedestrian preset can "
            f"supply some {PRESETS_HINT}",
        ),
        (
            ["--vehicle", "compact", "--speed-kmh", "40"],
            "missing --vehicle-mass, --pedestrian-mass, --bonnet-angle, --launch-height, "
            "--restitution, --impulse-ratio, --ground-drag; vehicle preset 'compact' is named in "
            f"the paper without values; a --vehicle/--pedestrian preset can supply some "
            f"{PRESETS_HINT}",
        ),
        (
            ["--vehicle", "SUV-text", "--pedestrian", "male50", "--speed-kmh", "40"],
            "missing --restitution, --impulse-ratio, --ground-drag",
        ),
        (
            ["--vehicle", "OneBox", "--pedestrian", "male95", "--speed-kmh", "40",
             *CASE_PARAMETERS],
            "missing --pedestrian-mass, --launch-height; pedestrian preset 'male95' is named in "
            f"the paper without values {PRESETS_HINT}",
        ),
        (
            ["--vehicle", "SUV-text", "--pedestrian", "male50", "--speed-kmh", "40",
             "--contact-distance", "1", *CASE_PARAMETERS],
            "missing --vehicle-decel (braking during contact, f_c = a_2, since --contact-distance "
            f"> 0); vehicle preset 'SUV-text' has no --vehicle-decel {PRESETS_HINT}",
        ),
    ],
)  # fmt: skip
def test_case_names_every_missing_option_and_why_a_preset_did_not_give_it(capsys, args, line):
    assert refused(capsys, "case", *args) == f"pedthrow: error: {line}\n"


TARGETS = ["--launch-speed", "9.4", "--launch-angle", "17.5", "--throw-distance", "12.4"]


@pytest.mark.parametrize(
    ("args", "line"),
    [
        (["--csv", "T", "--launch-speed", "9"], "--launch-speed and --csv exclude each other"),
        (["--csv", "T", "--throw-distance", "9"], "--throw-distance and --csv exclude each other"),
        (["--sheet", "A", "--launch-speed", "9"], "--launch-angle is required (or --csv FILE)"),
        (["--sheet", "A", "--launch-angle", "9"], "--launch-speed is required (or --csv FILE)"),
        (["--sheet", "A", *TARGETS[:4]], "--throw-distance is required (or --csv FILE)"),
        (["--sheet", "A", *TARGETS, "--out", "x.csv"], "--out needs --csv"),
        (["--csv", "T", "--assume-vehicle-decel", "-1"], "--assume-* values must be >= 0"),
        (["--csv", "T", "--assume-contact-distance", "-1"], "--assume-* values must be >= 0"),
        (
            ["--sheet", "A", "--launch-speed", "nan", *TARGETS[2:]],
            "--launch-speed=nan is not a finite number",
        ),
        (
            ["--sheet", "A", *TARGETS[:2], "--launch-angle", "inf", *TARGETS[4:]],
            "--launch-angle=inf is not a finite number",
        ),
    ],
)
def test_fit_refuses_a_bad_combination_of_options_in_one_line(capsys, args, line):
    from pedthrow.paths import ROOT

    table = str(ROOT / "examples" / "multibody_runs.csv")
    args = [table if a == "T" else a for a in args]
    assert refused(capsys, "fit", *args) == f"pedthrow: error: {line}\n"


def test_a_count_or_seed_that_is_not_an_integer_at_least_0_is_refused(capsys):
    speed = ["speed", "--sheet", "A", "--throw-distance", "12"]
    err = refused(capsys, *speed, "--seed=-1")
    assert err == "pedthrow speed: error: argument --seed: -1 is negative; give an integer >= 0\n"
    err = refused(capsys, *speed, "--samples", "x")
    assert err == "pedthrow speed: error: argument --samples: invalid integer value: 'x'\n"


def test_running_out_of_memory_suggests_a_smaller_run(capsys, monkeypatch):
    _failing(monkeypatch, MemoryError())
    err = refused(capsys, "presets")
    assert err == "pedthrow: error: out of memory (fewer --samples, a smaller grid or table?)\n"


@pytest.mark.parametrize(
    ("value", "reason"),
    [
        ("0.3:0.1", "'0.3:0.1': uniform range 0.3:0.1 needs low <= high"),
        ("abc", "'abc': could not convert string to float: 'abc'"),
    ],
)
def test_a_malformed_range_is_refused_with_the_parser_s_reason(capsys, value, reason):
    err = refused(capsys, "speed", "--sheet", "A", "--throw-distance", "12", "--restitution", value)
    assert err == (
        f"pedthrow speed: error: argument --restitution: {reason}; use V, LOW:HIGH, "
        "tri:LOW:MODE:HIGH or normal:MEAN:SD\n"
    )


@pytest.mark.parametrize("option", ["--throw-distance", "--speed-kmh"])
def test_toor_refuses_a_value_that_is_not_a_number(capsys, option):
    err = refused(capsys, "toor", option, "abc")
    assert err == f"pedthrow toor: error: argument {option}: invalid float value: 'abc'\n"


NO_DECEL = (
    "pedthrow: error: missing --vehicle-decel (braking during contact, f_c = a_2, since "
    "--contact-distance > 0); vehicle preset 'SUV-text' has no --vehicle-decel (pedthrow "
    "presets lists what each preset provides)"
)


@pytest.mark.parametrize(
    "contact_distance, needed",
    [
        ("0.5", True),
        ("0:1.1", True),  # uniform from 0: may be positive
        ("tri:0:0:1", True),  # mode 0, upper end positive
        ("normal:0.5:0.1", True),
        ("0", False),
        ("0:0", False),
    ],
)
def test_vehicle_decel_is_missing_when_the_contact_distance_may_be_positive(
    contact_distance, needed
):
    """--vehicle-decel is asked for only where x_L can exceed 0: a fixed value > 0, or a
    distribution whose upper end is > 0 (a normal always); otherwise the case resolves
    without a_2."""
    from pedthrow.cli import build_parser
    from pedthrow.cli.common import UsageError, resolve

    argv = ["speed", "--vehicle", "SUV-text", "--pedestrian", "male50", "--throw-distance", "12"]
    args = build_parser().parse_args([*argv, "--contact-distance", contact_distance])
    fitted = ("restitution", "impulse_ratio", "ground_drag")
    if needed:
        with pytest.raises(UsageError) as refusal:
            resolve(args, not_needed=fitted)
        assert str(refusal.value) == NO_DECEL
    else:
        assert not resolve(args, not_needed=fitted).has_vehicle_decel


@pytest.mark.parametrize(
    "mass, refusal",
    [
        ("normal:1700:1e308", None),  # checked at its mean, 1700 kg
        (
            "1700:1e308",
            "pedthrow: error: --vehicle-mass=1e+308 kg is too large to compute (the model "
            "overflows); with the other inputs as given it computes up to about 2.94e+305 kg",
        ),
    ],
)
def test_speed_inputs_are_checked_for_overflow_at_each_end_and_a_normal_at_its_mean(mass, refusal):
    from pedthrow.analysis.reconstruct import parse_distribution
    from pedthrow.cli.common import UsageError, check_speed_inputs
    from pedthrow.data import sheet
    from pedthrow.paper.sheet import inputs_from_sheet

    kw = inputs_from_sheet(sheet("appendix_a"))
    del kw["vehicle_speed"]  # what pedthrow speed solves for
    kw["vehicle_mass"] = parse_distribution(mass)
    if refusal is None:
        check_speed_inputs(kw, (0.5, 35.0))
    else:
        with pytest.raises(UsageError) as exc:
            check_speed_inputs(kw, (0.5, 35.0))
        assert str(exc.value) == refusal


def test_fit_whose_best_fit_creates_energy_is_refused_naming_mu_and_its_range_once(capsys):
    """Behind a 30° front a 25 m/s launch at -10° needs μ near tan 40°, above the
    μ_max = tan 30° = 0.5774 that creates no energy at e = 1 (tests/analysis/test_fit_throw.py):
    the fitted value, not an option given, is what lies outside."""
    err = refused(
        capsys,
        *("fit", "--vehicle", "SUV", "--pedestrian", "male50", "--speed-kmh", "40"),
        *("--bonnet-angle", "30", "--launch-speed", "25", "--launch-angle", "-10"),
        *("--throw-distance", "8"),
    )
    assert err == (
        "pedthrow: error: the targets are outside the model: the best fit needs μ = 0.8559, "
        "outside [0, 0.5774], a contact that creates energy\n"
    )


def test_of_several_options_that_each_alone_fix_an_overflow_the_most_extreme_is_blamed():
    """The spread is measured in decades from the Appendix A value, also for an input whose
    Appendix A value is below 1 (h = 0.959 m here, against g = 9.81 m/s²)."""
    from pedthrow.cli.common import overflow_error
    from pedthrow.data import sheet
    from pedthrow.paper.sheet import inputs_from_sheet

    def model(**kw):  # overflows while both h and g are huge; either one alone is fine
        if kw["launch_height"] > 1e10 and kw["gravity"] > 1e10:
            raise FloatingPointError("overflow")
        return [1.0]

    kw = {**inputs_from_sheet(sheet("appendix_a")), "launch_height": 1e100, "gravity": 1e120}
    assert str(overflow_error(model, kw, "the model overflows")) == (
        "pedthrow: error: --gravity=1e+120 m/s² is too large to compute (the model overflows); "
        "with the other inputs as given it computes up to about 1e+10 m/s²"
    )
    kw = {**kw, "launch_height": 1e130}
    assert str(overflow_error(model, kw, "the model overflows")) == (
        "pedthrow: error: --launch-height=1e+130 m is too large to compute (the model "
        "overflows); with the other inputs as given it computes up to about 1e+10 m"
    )


def test_a_case_whose_result_is_not_finite_without_an_overflow_is_refused_saying_so(monkeypatch):
    """A model that returns ∞ without any floating-point error (no overflow to trap) is still
    refused by run_case, blaming the input that alone makes it compute, with the reason."""
    import math

    import pedthrow.cli.common as common
    from pedthrow.data import sheet
    from pedthrow.paper.sheet import inputs_from_sheet

    def case_model(omit=(), **fixed):
        def model(**kw):  # a non-finite result while h is huge, computed without an error
            return [math.inf if kw["launch_height"] > 1e10 else 1.0]

        return model

    monkeypatch.setattr(common, "case_model", case_model)
    kw = {**inputs_from_sheet(sheet("appendix_a")), "launch_height": 1e100}
    with pytest.raises(common.UsageError) as info:
        common.run_case(kw)
    assert str(info.value) == (
        "pedthrow: error: --launch-height=1e+100 m is too large to compute (a result is not a "
        "finite number); with the other inputs as given it computes up to about 1e+10 m"
    )
