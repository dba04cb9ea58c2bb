"""The sensitivity table as shown (notebook 05's table and figures/ext_speed_sensitivity.csv):
:func:`sensitivity_in_units` gives the angles in degrees, not the model's radians, and labels
each input with the unit of its values."""

import numpy as np
import pytest

from pedthrow import data
from pedthrow.analysis.reconstruct import (
    input_label,
    parse_distribution,
    reconstruct,
    sensitivity,
    sensitivity_in_units,
)


@pytest.fixture(scope="module")
def table():
    """Notebook 05's default ranges (OneBox, child6, 18.76 m), with few samples."""
    veh, ped = data.vehicle("OneBox"), data.pedestrian("child6")
    result = reconstruct(
        18.76,
        vehicle_mass=veh.get("mass_kg"),
        pedestrian_mass=ped.get("mass_kg"),
        impact_angle=parse_distribution("0:10").scaled(np.pi / 180),
        restitution=parse_distribution("0:0.3"),
        impulse_ratio=parse_distribution("0:0.1"),
        ground_drag=parse_distribution("0.40:0.75"),
        launch_height=parse_distribution("0.6:0.7"),
        vehicle_decel=veh.get("decel_g"),
        contact_distance=veh.get("contact_distance_m"),
        bonnet_edge_height=veh.get("ble_height_m"),
        allow_sliding_reversal=False,
        samples=3000,
        seed=1,
        progress=False,
    )
    return sensitivity(result)


def test_angles_are_in_degrees_and_labelled_so(table):
    shown = sensitivity_in_units(table).set_index("input")
    raw = table.set_index("input")
    angle = shown.loc["impact_angle, °"]
    assert angle.low_value == pytest.approx(np.degrees(raw.loc["impact_angle"].low_value))
    assert angle.high_value == pytest.approx(np.degrees(raw.loc["impact_angle"].high_value))
    assert 0 <= angle.low_value < angle.high_value <= 10  # inside grille_angle_deg 0:10
    assert "impact_angle" not in shown.index  # no row left in radians without a unit


def test_other_inputs_keep_their_values_with_their_unit_in_the_label(table):
    shown = sensitivity_in_units(table)
    assert list(shown.input) == [input_label(n) for n in table.input]
    assert "launch_height, m" in set(shown.input) and "restitution" in set(shown.input)
    keep = ~table.input.isin(["impact_angle"])
    cols = ["low_value", "high_value", "speed_kmh_at_low", "speed_kmh_at_high", "swing_kmh"]
    assert shown.loc[keep, cols].equals(table.loc[keep, cols])
    assert list(table.input).count("impact_angle") == 1  # the table given is not changed


@pytest.mark.parametrize(
    ("name", "label"),
    [
        ("impact_angle", "impact_angle, °"),
        ("launch_angle", "launch_angle, °"),
        ("road_grade", "road_grade, °"),
        ("throw_distance", "throw_distance, m"),
        ("vehicle_decel", "vehicle_decel, g"),
        ("ground_drag", "ground_drag"),
        ("my_input", "my_input"),  # a name the model does not know: shown as given
    ],
)
def test_input_labels(name, label):
    assert input_label(name) == label
