"""The centre of the tornado chart (notebook 05): :func:`speed_at_medians`, the speed with every
input at its median, which the bars of :func:`sensitivity` swing about, not the Monte Carlo
median of the speed."""

import numpy as np
import pytest

from pedthrow import data
from pedthrow.analysis.reconstruct import (
    parse_distribution,
    reconstruct,
    sensitivity,
    speed_at_medians,
)


@pytest.fixture(scope="module")
def wide_wrap():
    """The reviewer's run A of notebook 05 (SUV, male50, wide ranges), with fewer samples."""
    suv, male = data.vehicle("SUV"), data.pedestrian("male50")
    return reconstruct(
        parse_distribution("normal:12.4:0.3"),
        vehicle_mass=suv.get("mass_kg"),
        pedestrian_mass=male.get("mass_kg"),
        impact_angle=parse_distribution("72:80").scaled(np.pi / 180),
        restitution=parse_distribution("0:1"),
        impulse_ratio=parse_distribution("0:2"),
        ground_drag=parse_distribution("0.40:0.75"),
        launch_height=parse_distribution("0.9:1.0"),
        vehicle_decel=suv.get("decel_g"),
        contact_distance=suv.get("contact_distance_m"),
        allow_sliding_reversal=False,
        bonnet_edge_height=suv.get("ble_height_m"),
        samples=5000,
        seed=1,
        progress=False,
    )


def test_the_centre_is_every_bar_at_its_median(wide_wrap):
    """A bar with its input at the 50th percentile at both ends has zero length at the centre."""
    centre = speed_at_medians(wide_wrap)
    at_median = sensitivity(wide_wrap, 50.0, 50.0)
    assert np.allclose(at_median.speed_kmh_at_low, centre, rtol=1e-9)
    assert np.allclose(at_median.speed_kmh_at_high, centre, rtol=1e-9)


def test_the_throw_distance_bar_straddles_the_centre_not_the_monte_carlo_median(wide_wrap):
    """The speed grows with the throw distance, so its 5th- and 95th-percentile ends lie either
    side of the speed they are a sensitivity of; the Monte Carlo median, a few km/h higher in
    this wide case, has both ends below it (the chart that was centred on it)."""
    centre, mc_median = speed_at_medians(wide_wrap), wide_wrap.percentiles[50]
    row = sensitivity(wide_wrap).set_index("input").loc["throw_distance"]
    assert row.speed_kmh_at_low < centre < row.speed_kmh_at_high
    assert mc_median - centre > 1.0
    assert row.speed_kmh_at_high < mc_median


def test_the_centre_follows_the_run_s_admissibility_rule():
    """With μ at its median above μ_c, the centre is inadmissible (NaN) when the rule applies
    and a speed when the rule is lifted, as the bars are."""
    one = data.vehicle("OneBox")
    common = dict(
        vehicle_mass=one.get("mass_kg"),
        pedestrian_mass=23.0,
        impact_angle=parse_distribution("0:2").scaled(np.pi / 180),
        restitution=parse_distribution("0:0.3"),
        impulse_ratio=parse_distribution("0.05:0.1"),
        ground_drag=0.6,
        launch_height=0.666,
        vehicle_decel=one.get("decel_g"),
        bonnet_edge_height=one.get("ble_height_m"),
        samples=2000,
        seed=0,
        progress=False,
    )
    kept = reconstruct(18.76, allow_sliding_reversal=True, **common)
    assert np.isfinite(speed_at_medians(kept))
    rejected = reconstruct(18.76, allow_sliding_reversal=False, **common)
    assert not rejected.valid.any()  # every μ here is above μ_c = tan γ / (1 + e) <= 0.035
    assert np.isnan(speed_at_medians(rejected))


def test_a_launch_angle_equal_to_the_impact_angle_is_admissible_at_the_centre_and_the_bars():
    """θ = γ gives μ = tan 0 = 0, a wrap the run accepts: the centre is the speed there (every
    other input fixed, it is the Monte Carlo median) and the throw distance's bar is two speeds
    about it, not inadmissible."""
    one = data.vehicle("OneBox")
    result = reconstruct(
        parse_distribution("17:19"),
        vehicle_mass=one.get("mass_kg"),
        pedestrian_mass=23.0,
        impact_angle=np.radians(10.0),
        launch_angle=np.radians(10.0),
        restitution=0.2,
        impulse_ratio=0.1,
        ground_drag=0.6,
        launch_height=0.666,
        vehicle_decel=one.get("decel_g"),
        bonnet_edge_height=one.get("ble_height_m"),
        samples=2001,
        seed=0,
        progress=False,
    )
    assert result.valid.all()
    centre = speed_at_medians(result)
    assert centre == pytest.approx(result.percentiles[50], rel=1e-9)
    row = sensitivity(result).set_index("input").loc["throw_distance"]
    assert row.speed_kmh_at_low < centre < row.speed_kmh_at_high
