"""How the case report writes its numbers and inputs (pedthrow.present.casereport): fixed
decimals, significant digits, a true minus sign, no signed zero, distributions in the units
shown, each input's label, symbol and unit, and the search-limit status of a bound."""

import math
from types import SimpleNamespace

import numpy as np
import pytest

from pedthrow.analysis.reconstruct import KMH, SPEED_BOUNDS, fixed, normal, triangular, uniform
from pedthrow.present import casereport

MINUS = "\u2212"


@pytest.mark.parametrize(
    ("x", "decimals", "text"),
    [
        (1234.5678, 2, "1234.57"),
        (5, 1, "5.0"),
        (-0.04, 1, "0.0"),
        (-12.25, 1, f"{MINUS}12.2"),
        (-3.0, 0, f"{MINUS}3"),
        (0.5, 0, "0"),
        (float("inf"), 1, "n/a"),
        (None, 1, "—"),
    ],
)
def test_num_writes_fixed_decimals_with_a_true_minus_and_no_signed_zero(x, decimals, text):
    assert casereport.num(x, decimals) == text


def test_num_defaults_to_one_decimal():
    assert casereport.num(2.26) == "2.3"


@pytest.mark.parametrize(
    ("x", "digits", "text"),
    [
        (12345.678, 4, "1.235e+04"),
        (0.000123456, 4, "0.0001235"),
        (2.0, 4, "2"),
        (-0.5, 4, f"{MINUS}0.5"),
        (-1e-30 * 0, 4, "0"),
        (3.14159, 2, "3.1"),
        (float("nan"), 4, "n/a"),
        (None, 4, "—"),
    ],
)
def test_sig_writes_significant_digits(x, digits, text):
    assert casereport.sig(x, digits) == text


def test_sig_defaults_to_four_digits():
    assert casereport.sig(1.23456) == "1.235"


@pytest.mark.parametrize(
    ("name", "d", "text"),
    [
        ("throw_distance", fixed(17.0), "17"),
        ("impulse_ratio", uniform(0.0, 2.0), "uniform 0 to 2"),
        ("ground_drag", triangular(0.4, 0.5, 0.75), "triangular 0.4 to 0.75, mode 0.5"),
        ("throw_distance", normal(17.0, 0.5), "normal, mean 17, sd 0.5 (cut at ±3 sd)"),
        ("impact_angle", uniform(0.0, math.radians(10.0)), "uniform 0 to 10"),
        ("launch_angle", fixed(math.radians(17.5)), "17.5"),
    ],
)
def test_a_distribution_is_described_in_the_units_shown(name, d, text):
    assert casereport._describe(name, d) == text


@pytest.mark.parametrize(
    ("name", "unit"),
    [
        ("impact_angle", "°"),
        ("launch_angle", "°"),
        ("road_grade", "°"),
        ("gravity", "m/s²"),
        ("bonnet_edge_height", "m"),
        ("throw_distance", "m"),
        ("vehicle_mass", "kg"),
        ("restitution", ""),
        ("not_an_input", ""),
    ],
)
def test_each_input_has_its_unit(name, unit):
    assert casereport._unit(name) == unit


def test_inputs_are_shown_in_degrees_or_to_four_digits():
    assert casereport._shown("impact_angle", math.radians(76.6)) == "76.60"
    assert casereport._shown("road_grade", -math.radians(5.0)) == f"{MINUS}5.00"
    assert casereport._shown("vehicle_mass", 1700.25) == "1700"
    assert casereport._shown("ground_drag", 0.123456) == "0.1235"


def test_labels_and_symbols_name_e_and_mu_effective_only_in_a_wrap():
    wrap = casereport.labels(SimpleNamespace(kind="wrap"))
    forward = casereport.labels(SimpleNamespace(kind="forward"))
    assert wrap["restitution"] == ("restitution (effective)", "e")
    assert wrap["impulse_ratio"] == ("impulse ratio (effective)", "μ")
    assert forward["restitution"] == ("restitution", "e")
    assert forward["impulse_ratio"] == ("impulse ratio", "μ")
    assert casereport.labels(None) == forward
    assert forward["impact_angle"] == ("launch surface angle from the vertical", "γ")
    assert forward["launch_height"] == ("pedestrian cg (launch) height", "h")
    assert casereport._name(forward, "vehicle_decel") == "vehicle deceleration after contact a_2"
    assert casereport._name(forward, "some_new_input") == "some new input"


def test_a_bound_near_either_end_of_the_search_says_the_true_value_may_lie_beyond():
    low = SPEED_BOUNDS[0] * KMH
    assert casereport._search_limit(low) == (
        f"at the search limit ({low:.1f} km/h): the true value may be lower"
    )
    assert casereport._search_limit(1000.0) == (
        "at the search limit (1000.0 km/h): the true value may be higher"
    )
    assert casereport._search_limit(40.0) == "inside the search range"


def test_items_are_listed_once_in_their_first_order():
    assert casereport.once(["b", "a", "b", 1, "1", "c"]) == ["b", "a", "1", "c"]


@pytest.mark.parametrize(
    ("key", "value", "text"),
    [
        ("x_kmh", None, "—"),
        ("x", "wrap", "wrap"),
        ("band_kmh", [24.04, 52.0], "24.0 to 52.0"),
        ("band_m", (1.2345, 2.0), "1.234 to 2.000"),
        ("mean_kmh", 39.04, "39.0"),
        ("mean", 0.123456, "0.1235"),
        ("mean", np.float64(2.5), "2.5"),
        ("d", {"a_kmh": 10.0, "b": "x"}, "a_kmh: 10.0; b: x"),
        ("n", [1, 2, 3], "[1, 2, 3]"),
    ],
)
def test_a_further_relation_is_shown_as_given(key, value, text):
    assert casereport._generic_value(key, value) == text


def test_the_median_sample_is_the_accepted_one_nearest_the_median_the_first_on_a_tie():
    r = SimpleNamespace(
        valid=np.array([False, True, True, True, True]),
        speed_kmh=np.array([40.0, 38.0, 42.0, 41.0, 39.0]),
        percentiles={50: 40.0},
    )
    assert casereport.median_sample(r) == 3  # 41 and 39 equally near: the lower index
    r.speed_kmh = np.array([40.0, 39.0, 41.0, 45.0, 35.0])
    assert casereport.median_sample(r) == 1
    r.valid = np.array([True, False, True, True, True])
    assert casereport.median_sample(r) == 0


WOOD_WRAP = (
    "wrap projection; fitted to models validated on 185 real wrap accidents (Wood, Simms & "
    "Walsh 2005, Table 1); not split by vehicle class; "
)
WOOD_FORWARD = (
    "forward projection; fitted to models validated on 21 real forward-projection accidents "
    "(Wood, Simms & Walsh 2005, Table 1); not split by vehicle class; "
)


def test_the_wood_rows_say_whether_each_relation_applies_or_that_the_projection_is_unknown():
    """12.4 m: wrap v = 4.0 (S − 1.6)^0.47 m/s (band 2.3 (S − 1.9)^0.51 to 5.3 (S − 1.2)^0.46),
    forward v = 3.7 √S − 1.5 (band 2.5 √S − 1.2 to 4.6 √S − 1.0), in km/h."""
    wrap = ["Wood et al. (2005), wrap (real accidents)", "impact speed"]
    forward = ["Wood et al. (2005), forward projection (real accidents)", "impact speed"]
    bands = ["44.1 (0.1–99.9 %: 27.5 to 58.0)", "41.5 (0.1–99.9 %: 27.4 to 54.7)"]
    assert casereport._wood_rows(12.4, None) == [
        [*wrap, bands[0], WOOD_WRAP + "projection unknown"],
        [*forward, bands[1], WOOD_FORWARD + "projection unknown"],
    ]
    assert casereport._wood_rows(12.4, SimpleNamespace(kind="wrap")) == [
        [*wrap, bands[0], WOOD_WRAP + "applies to this case"],
        [*forward, bands[1], WOOD_FORWARD + "does not apply to this case"],
    ]
    assert casereport._wood_rows(1.0, SimpleNamespace(kind="forward")) == [
        [*wrap, "not reached at this throw distance", WOOD_WRAP + "does not apply to this case"],
        [*forward, "7.9 (0.1–99.9 %: 4.7 to 13.0)", WOOD_FORWARD + "applies to this case"],
    ]
