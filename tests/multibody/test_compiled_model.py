"""The compiled MuJoCo model of a case (pedthrow.multibody.mjcf): the segments' inertia from
their radii of gyration and the ground's friction coefficients."""

from __future__ import annotations

import pytest

mujoco = pytest.importorskip("mujoco")

from pedthrow.multibody.anthropometry import pedestrian  # noqa: E402
from pedthrow.multibody.fronts import front, settings  # noqa: E402
from pedthrow.multibody.mjcf import build_mjcf  # noqa: E402


@pytest.fixture(scope="module")
def model():
    return mujoco.MjModel.from_xml_string(build_mjcf(front("SUV"), pedestrian("male50")))


def test_each_segment_has_its_mass_times_its_radius_of_gyration_squared_on_every_axis(model):
    for seg in pedestrian("male50").segments:
        inertia = seg.mass * seg.gyration**2
        assert list(model.body_inertia[model.body(seg.name).id]) == pytest.approx(
            [inertia] * 3, rel=1e-6
        ), seg.name


def test_the_ground_has_the_settings_sliding_friction_and_mujocos_torsional_and_rolling(model):
    friction = model.geom_friction[model.geom("ground").id]
    assert list(friction) == pytest.approx([settings()["ground_friction"], 0.005, 0.0001])
