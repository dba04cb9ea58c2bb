"""What resolve makes of a run table's rows: γ from a bonnet angle or the vehicle preset,
the braking defaults it names in ``assumed``, and the refusal of a γ outside [0, 90) deg."""

import numpy as np
import pytest

from pedthrow.analysis import runs

HEADER = (
    "run_id,source_tool,vehicle,pedestrian,bonnet_angle_deg,bonnet_angle_from,speed_kmh,"
    "launch_speed_m_per_s,launch_angle_deg,throw_distance_m"
)


def _resolve(tmp_path, rows, defaults=None):
    path = tmp_path / "runs.csv"
    path.write_text(HEADER + "\n" + "\n".join(rows) + "\n", encoding="utf-8")
    return runs.resolve(runs.read_runs(path), defaults)


def test_gamma_is_the_bonnet_angle_from_the_vertical_down_to_zero_else_the_presets(tmp_path):
    r = _resolve(
        tmp_path,
        [
            "g0,X,SUV,male50,0,vertical,30,5,20,6",
            "g05,X,SUV,male50,89.5,horizontal,30,5,20,6",
            "g60,X,SUV,male50,60,vertical,30,5,20,6",
            "pre,X,SUV,male50,,,30,5,20,6",
        ],
    )
    assert np.degrees(r.impact_angle.to_numpy()) == pytest.approx([0.0, 0.5, 60.0, 76.6])
    assert list(r.missing) == ["", "", "", ""]


@pytest.mark.parametrize(
    ("angle", "side", "gamma"), [("0", "horizontal", "90"), ("90", "vertical", "90")]
)
def test_a_gamma_of_90_deg_is_refused_naming_the_angle_and_its_side(tmp_path, angle, side, gamma):
    with pytest.raises(runs.RunTableError) as exc:
        _resolve(tmp_path, [f"flat,X,SUV,male50,{angle},{side},30,5,20,6"])
    assert str(exc.value) == (
        f"runs.csv: row 1 (run_id 'flat'), column bonnet_angle_deg: {angle} deg from the "
        f"{side} gives γ = {gamma} deg from the vertical, outside the model's [0, 90) deg"
    )


def test_braking_comes_from_the_row_then_the_preset_then_the_named_defaults(tmp_path):
    rows = [
        "suv,X,SUV,male50,,,36,5,20,6",
        "avg,X,average,male50,,,36,5,20,6",
    ]
    r = _resolve(tmp_path, rows)
    assert r.vehicle_decel.tolist() == [0.8, 0.8]
    assert r.contact_decel.tolist() == [0.8, 0.8]
    assert r.contact_distance.tolist() == [1.11, 0.0]
    assert list(r.assumed) == ["", "vehicle_decel_g=0.8; contact_distance_m=0"]
    other = _resolve(tmp_path, rows, {"vehicle_decel_g": 0.55, "contact_distance_m": 0.25})
    assert other.vehicle_decel.tolist() == [0.8, 0.55]
    assert other.contact_distance.tolist() == [1.11, 0.25]
    assert list(other.assumed) == ["", "vehicle_decel_g=0.55; contact_distance_m=0.25"]


def test_a_missing_cg_height_is_only_the_missing_value_of_the_row(tmp_path):
    path = tmp_path / "runs.csv"
    path.write_text(
        "run_id,source_tool,vehicle,pedestrian,pedestrian_mass_kg,cg_height_m,speed_kmh,"
        "launch_speed_m_per_s,launch_angle_deg,throw_distance_m\n"
        "h0,MADYMO,SUV,,75,,40,9.4,17.5,\n",
        encoding="utf-8",
    )
    r = runs.resolve(runs.read_runs(path, allow_missing=True))
    assert list(r.missing) == ["MADYMO throw_distance_m, cg_height_m"]


def test_a_missing_cg_height_in_the_projection_is_unknown():
    got = runs.projection_type([0.6, None, 1.0], 0.8)
    assert got.tolist() == ["forward", "unknown", "wrap"]
