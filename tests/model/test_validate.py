"""pedthrow.model._validate: every branch of the one input check, and the error a caller reads.

Each model function checks its inputs with :func:`check`; a caller reads the error's one line
(parameter, first offending value, allowed interval with its unit) and its attributes. These
tests call :func:`check` directly, so a broken branch fails here in milliseconds instead of
somewhere deep in a slow test.
"""

import math

import numpy as np
import pytest

from pedthrow.model._validate import ParameterError, check

INF = math.inf


def refusal(*args, **kwargs) -> ParameterError:
    with pytest.raises(ParameterError) as exc:
        check(*args, **kwargs)
    assert type(exc.value) is ParameterError and isinstance(exc.value, ValueError)
    return exc.value


def test_a_value_inside_comes_back_as_a_float_array_unchanged():
    out = check("x", [1, 2, 3], 0, 5)
    assert isinstance(out, np.ndarray) and out.dtype == np.float64
    np.testing.assert_array_equal(out, [1.0, 2.0, 3.0])
    scalar = check("x", 2, 0, 5)
    assert scalar.shape == () and float(scalar) == 2.0
    np.testing.assert_array_equal(check("x", np.array([[1.0, 4.0]])), [[1.0, 4.0]])


def test_the_defaults_accept_any_finite_number():
    np.testing.assert_array_equal(check("x", [-1e300, 0.0, 1e300]), [-1e300, 0.0, 1e300])
    assert str(refusal("x", INF)) == (
        "x=inf is outside the allowed range (-inf, inf) (must be a finite number)"
    )


@pytest.mark.parametrize(
    ("value", "first"),
    [(math.nan, "nan"), (INF, "inf"), (-INF, "-inf"), ([1.0, math.nan, INF], "nan")],
)
def test_nan_and_infinity_are_refused_naming_the_first_one(value, first):
    exc = refusal("vehicle_mass", value, 0, lower_closed=False, unit="kg")
    assert str(exc) == (
        f"vehicle_mass={first} is outside the allowed range (0, inf) kg (must be a finite number)"
    )
    assert exc.parameter == "vehicle_mass" and exc.allowed == "(0, inf) kg"
    assert exc.reason == "must be a finite number"
    assert repr(exc.value) == repr(float(first))


def test_nan_is_refused_even_inside_an_unbounded_interval():
    exc = refusal("restitution", [0.5, math.nan], 0, 1)
    assert str(exc) == (
        "restitution=nan is outside the allowed range [0, 1] (must be a finite number)"
    )


@pytest.mark.parametrize(
    ("kw", "allowed"),
    [
        (dict(lower=0, upper=1), "[0, 1]"),
        (dict(lower=0, upper=1, lower_closed=False), "(0, 1]"),
        (dict(lower=0, upper=1, upper_closed=False), "[0, 1)"),
        (dict(lower=0, upper=1, lower_closed=False, upper_closed=False), "(0, 1)"),
        (dict(lower=0), "[0, inf)"),
        (dict(upper=0), "(-inf, 0]"),
        (dict(upper=0, upper_closed=False), "(-inf, 0)"),
        (dict(lower=-0.5236, upper=0.5236, unit="rad"), "[-0.5236, 0.5236] rad"),
        (dict(lower=1e-7, upper=2.5e6, unit="m/s²"), "[1e-07, 2.5e+06] m/s²"),
    ],
)
def test_the_allowed_interval_is_written_with_its_ends_and_unit(kw, allowed):
    exc = refusal("p", 1e9 if kw.get("upper", INF) < 1e9 else -1e9, **kw)
    assert exc.allowed == allowed
    assert str(exc).endswith(f"is outside the allowed range {allowed}")
    assert exc.reason == ""


@pytest.mark.parametrize(
    ("kw", "inside", "outside"),
    [
        (dict(lower=0), [0.0, 5.0], [-1e-300]),
        (dict(lower=0, lower_closed=False), [5e-324, 1.0], [0.0, -1.0]),
        (dict(upper=1), [1.0, -5.0], [1.0000001]),
        (dict(upper=1, upper_closed=False), [0.9999999, -5.0], [1.0, 2.0]),
        (dict(lower=0, upper=np.pi / 2, upper_closed=False), [0.0, 1.5], [np.pi / 2, -0.1]),
    ],
)
def test_closed_ends_are_allowed_and_open_ends_refused(kw, inside, outside):
    np.testing.assert_array_equal(check("p", inside, **kw), inside)
    for value in outside:
        exc = refusal("p", value, **kw)
        assert exc.value == value and exc.parameter == "p"


def test_the_first_offending_value_is_named_in_flat_order():
    exc = refusal("impulse_ratio", [[0.5, -2.0], [-3.0, 1.0]], 0)
    assert exc.value == -2.0 and isinstance(exc.value, float)
    assert str(exc) == "impulse_ratio=-2.0 is outside the allowed range [0, inf)"
    exc = refusal("restitution", np.array([0.2, 0.4, 1.5, 7.0]), 0, 1)
    assert exc.value == 1.5
    assert str(exc) == "restitution=1.5 is outside the allowed range [0, 1]"


def test_a_scalar_refusal_names_its_value_and_unit():
    exc = refusal("gravity", 0.0, 0, lower_closed=False, unit="m/s²")
    assert str(exc) == "gravity=0.0 is outside the allowed range (0, inf) m/s²"
    assert (exc.parameter, exc.value, exc.allowed, exc.reason) == (
        "gravity",
        0.0,
        "(0, inf) m/s²",
        "",
    )


def test_parameter_error_joins_its_reason_in_brackets():
    exc = ParameterError("form", "sheet", "'derived' or 'printed'")
    assert str(exc) == "form='sheet' is outside the allowed range 'derived' or 'printed'"
    assert exc.args == (str(exc),)
    exc = ParameterError("launch_speed", 1.5, "finite", "no value")
    assert str(exc) == "launch_speed=1.5 is outside the allowed range finite (no value)"
    assert (exc.parameter, exc.value, exc.allowed, exc.reason) == (
        "launch_speed",
        1.5,
        "finite",
        "no value",
    )
