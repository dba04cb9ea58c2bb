"""What the restitution solver, the series, the round trip and a fit's row return: every
field and column, pinned to the precision a reader sees (not to the last bit)."""

import math

import numpy as np
import pytest

from pedthrow.analysis.fit import (
    FitResult,
    fit_throw,
    restitution_series,
    round_trip,
    solve_restitution,
)
from pedthrow.model.throw import throw
from tests.cases import ROUND_TRIP_COLUMNS

FIXED = dict(
    vehicle_mass=1500.0,
    pedestrian_mass=75.0,
    impact_angle=0.2,
    launch_height=0.9,
    vehicle_decel=0.8,
)
CASE = dict(FIXED, impulse_ratio=0.1, ground_drag=0.6)


def test_a_reachable_target_gives_e_and_the_run_that_throws_it():
    s = solve_restitution(15.0, vehicle_speed=12.0, **CASE)
    assert s.restitution == pytest.approx(0.098551, abs=1e-6)
    assert (s.target, s.physical, s.reachable) == (15.0, True, True)
    assert s.lowest_distance == pytest.approx(12.52196, abs=1e-5)
    assert s.highest_distance == pytest.approx(48.46783, abs=1e-5)
    assert float(s.result.throw_distance) == pytest.approx(15.0, abs=1e-9)


def test_an_unreachable_target_is_nan_with_the_reachable_span():
    s = solve_restitution(100.0, vehicle_speed=12.0, **CASE)
    assert math.isnan(s.restitution) and not s.physical and not s.reachable
    assert s.lowest_distance == pytest.approx(12.52196, abs=1e-5)
    assert s.highest_distance == pytest.approx(48.46783, abs=1e-5)
    assert s.result is None


def test_below_zero_the_solution_is_an_extrapolation_not_physical():
    s = solve_restitution(6.0, vehicle_speed=12.0, lower=-0.5, **CASE)
    assert s.restitution == pytest.approx(-0.324955, abs=1e-6)
    assert not s.physical and s.reachable and s.result is not None
    assert s.lowest_distance == pytest.approx(3.53549, abs=1e-5)


@pytest.mark.parametrize(
    ("change", "message"),
    [
        ({"impulse_ratio": -0.1}, "impulse_ratio=-0.1 is outside the allowed range [0, inf)"),
        ({"ground_drag": 0.0}, "ground_drag=0.0 is outside the allowed range (0, inf)"),
    ],
)
def test_solver_refuses_a_bad_input_naming_it(change, message):
    with pytest.raises(ValueError) as exc:
        solve_restitution(15.0, vehicle_speed=12.0, **{**CASE, **change})
    assert str(exc.value) == message


def test_restitution_series_columns_and_values():
    df = restitution_series([10.0, 12.0], [10.0, 100.0], **CASE)
    assert list(df.columns) == [
        "speed_kmh",
        "target_distance",
        "restitution",
        "physical",
        "contact_distance",
        "ke_loss_percent",
        "throw_distance",
        "launch_angle_deg",
    ]
    assert df.speed_kmh.tolist() == pytest.approx([36.0, 43.2])
    assert df.target_distance.tolist() == [10.0, 100.0]
    assert df.restitution[0] == pytest.approx(0.066259, abs=1e-6) and np.isnan(df.restitution[1])
    assert df.physical.tolist() == [True, False] and df.contact_distance.tolist() == [0.0, 0.0]
    assert df.ke_loss_percent[0] == pytest.approx(4.6996, abs=1e-4)
    assert df.throw_distance[0] == pytest.approx(10.0, abs=1e-9)
    assert df.launch_angle_deg[0] == pytest.approx(5.7486, abs=1e-4)
    assert df.iloc[1, 5:].isna().all()
    timed = restitution_series([10.0], [10.0], contact_time=0.05, **CASE)
    assert timed.contact_distance.tolist() == pytest.approx([0.5])


def test_round_trip_recovers_the_parameters_in_its_columns():
    rt = round_trip([10.0], restitution=0.3, impulse_ratio=0.2, ground_drag=0.6, **FIXED)
    assert list(rt.columns) == ROUND_TRIP_COLUMNS
    row = rt.iloc[0]
    assert row.speed_kmh == pytest.approx(36.0)
    assert row.launch_speed == pytest.approx(12.37446, abs=1e-5)
    assert row.launch_angle_deg == pytest.approx(0.14922, abs=1e-5)
    assert row.throw_distance == pytest.approx(13.58835, abs=1e-5)
    assert (row.restitution_fitted, row.impulse_ratio_fitted, row.ground_drag_fitted) == (
        pytest.approx(0.3, abs=1e-9),
        pytest.approx(0.2, abs=1e-9),
        pytest.approx(0.6, abs=1e-9),
    )
    assert row.max_abs_error < 1e-9 and row.residual_ssq < 1e-12


def test_a_fits_row_has_every_column_and_says_exact():
    r = throw(12.0, 1500.0, 75.0, 0.2, 0.3, 0.2, 0.6, 0.9, 0.8)
    fit = fit_throw(
        float(r.launch_speed),
        float(r.launch_angle_deg),
        float(r.throw_distance),
        vehicle_speed=12.0,
        **FIXED,
    )
    row = fit.row()
    assert list(row) == list(FitResult.ROW_COLUMNS)
    assert row["exact"] is True and row["active_bounds"] == ""
    assert row["ground_drag_determined"] is True and row["below_critical"] is False
    assert row["restitution"] == pytest.approx(0.3, abs=1e-9)
    assert row["impulse_ratio"] == pytest.approx(0.2, abs=1e-9)
    assert row["ground_drag"] == pytest.approx(0.6, abs=1e-9)
    assert row["critical_impulse_ratio"] == pytest.approx(0.155931, abs=1e-6)
    assert row["ke_loss"] == pytest.approx(4682.06, abs=0.01)
    assert row["ke_loss_percent"] == pytest.approx(4.3352, abs=1e-4)
    assert row["residual_ssq"] < 1e-12
    assert (row["launch_height"], row["contact_distance"]) == (0.9, 0.0)


def test_a_fit_table_names_what_each_unfittable_row_lacks(tmp_path):
    from pedthrow.analysis import runs
    from pedthrow.analysis.fit import TABLE_COLUMNS, fit_table

    path = tmp_path / "t.csv"
    path.write_text(
        "run_id,source_tool,vehicle,pedestrian,speed_kmh,launch_speed_m_per_s,launch_angle_deg,"
        "throw_distance_m\nr2,MADYMO,SUV,male50,30,,45,10\nr3,MADYMO,compact,male50,30,8,45,10\n",
        encoding="utf-8",
    )
    t = fit_table(runs.read_runs(path, allow_missing=True))
    assert list(t.columns) == list(TABLE_COLUMNS)
    assert t.status.tolist() == [
        "missing: MADYMO launch_speed_m_per_s",
        "missing: vehicle 'compact' vehicle_mass_kg, vehicle 'compact' bonnet_angle_deg",
    ]
    assert t.projection.tolist() == ["wrap", "unknown"]
    assert t.assumed.tolist() == ["", "vehicle_decel_g=0.8; contact_distance_m=0"]
    assert t.exact.tolist() == [False, False] and t["flags"].tolist() == ["", ""]
    assert t.speed_kmh.tolist() == [30.0, 30.0]
    assert t[["restitution", "impulse_ratio", "ground_drag"]].isna().all().all()


def test_a_fits_json_summary_with_its_closed_form_and_sensitivity():
    from pedthrow.analysis.fit import closed_form

    r = throw(12.0, 1500.0, 75.0, 0.2, 0.3, 0.2, 0.6, 0.9, 0.8)
    targets = (float(r.launch_speed), float(r.launch_angle_deg), float(r.throw_distance))
    d = fit_throw(*targets, vehicle_speed=12.0, **FIXED).as_dict()
    assert sorted(d) == [
        "active_bounds",
        "below_critical",
        "closed_form",
        "critical_impulse_ratio",
        "exact",
        "ground_drag",
        "ground_drag_determined",
        "impulse_ratio",
        "launch_angle_deg",
        "launch_speed",
        "residual_ssq",
        "residuals",
        "restitution",
        "sd",
        "sensitivity",
        "targets",
        "throw_distance",
    ]
    assert d["targets"] == {
        "launch_speed": pytest.approx(14.84935, abs=1e-5),
        "launch_angle_deg": pytest.approx(0.149223, abs=1e-6),
        "throw_distance": pytest.approx(19.32963, abs=1e-5),
    }
    assert (d["exact"], d["active_bounds"], d["sd"]) == (True, [], [1.0, 1.0, 1.0])
    assert d["residuals"] == pytest.approx([0.0, 0.0, 0.0], abs=1e-9)
    cf = {"restitution": 0.3, "impulse_ratio": 0.2, "ground_drag": 0.6}
    assert d["closed_form"] == {
        **{k: pytest.approx(v, abs=1e-12) for k, v in cf.items()},
        "inside": True,
        "reasons": [],
    }
    assert closed_form(*targets, vehicle_speed=12.0, **FIXED).as_dict() == d["closed_form"]
    sens = {
        "restitution": (0.087546, 0.004538, 0.0),
        "impulse_ratio": (0.0, -0.018151, 0.0),
        "ground_drag": (0.083471, 0.012903, -0.032983),
    }
    for p, (per_v, per_th, per_s) in sens.items():
        assert d["sensitivity"][p] == {
            "per_launch_speed": pytest.approx(per_v, abs=1e-6),
            "per_launch_angle_deg": pytest.approx(per_th, abs=1e-6),
            "per_throw_distance": pytest.approx(per_s, abs=1e-6),
        }, p


def test_a_fit_table_says_which_targets_a_fit_misses_and_why(tmp_path):
    """The status and flags a reader sees for fits that cannot reach their targets: the
    bounds hit, what is unreachable and what it would need, f_p outside its usual band."""
    from pedthrow.analysis import runs
    from pedthrow.analysis.fit import fit_table

    path = tmp_path / "t.csv"
    path.write_text(
        "run_id,source_tool,vehicle,pedestrian,speed_kmh,launch_speed_m_per_s,launch_angle_deg,"
        "throw_distance_m\nr1,MADYMO,SUV,male50,40,10.9,49.5,17.4\n"
        "r4,MADYMO,OneBox,child6,30,7.0,2.0,12.0\n",
        encoding="utf-8",
    )
    t = fit_table(runs.read_runs(path))
    drag = "outside its usual band 0.3 to 1 (the pedestrian-ground drag, Brach's fits average 0.42)"
    assert t.status.tolist() == [
        "not reached: the best fit misses launch speed by -5.544 m/s (sd 1 m/s), each by more "
        "than its sd",
        "not reached: the best fit misses launch speed by +1.253 m/s (sd 1 m/s), launch angle by "
        "-2 deg (sd 1 deg), each by more than its sd",
    ]
    assert t["flags"].tolist() == [
        "on a bound: restitution=1 (upper); unreachable: launch speed 10.9 m/s above the model's "
        f"5.343 m/s at e = 1 (μ = 0.5117): it needs e = 3.007; f_p = 0.0422 {drag}",
        "on a bound: restitution=0 (lower); on a bound: impulse_ratio=0 (lower); unreachable: "
        "launch angle 2 deg above γ = 0 deg: θ = γ − atan μ ≤ γ for μ ≥ 0; unreachable: launch "
        "speed 7 m/s below the model's 8.253 m/s at e = 0 (μ = 0): it needs e = -0.1518; "
        f"f_p = 0.294 {drag}",
    ]
    assert t.active_bounds.tolist() == [
        "restitution=1 (upper)",
        "restitution=0 (lower); impulse_ratio=0 (lower)",
    ]
    assert t.projection.tolist() == ["wrap", "forward"] and not t.exact.any()
    assert t.restitution.tolist() == [1.0, 0.0] and t.impulse_ratio[1] == 0.0
    assert t.ground_drag.tolist() == pytest.approx([0.04222, 0.29407], abs=1e-5)


def test_a_fit_table_row_at_a_vertical_front_gives_its_model_targets_and_says_mu_c_is_zero(
    tmp_path,
):
    """OneBox (γ = 0, μ_c = 0) with targets the model throws at e = 0.2, μ = 0.1, f_p = 0.6:
    the model's launch speed, angle and throw in their own columns, μ/μ_c not defined, and
    the flags that say why."""
    from pedthrow.analysis import runs
    from pedthrow.analysis.fit import fit_table

    path = tmp_path / "t.csv"
    path.write_text(
        "run_id,source_tool,vehicle,pedestrian,speed_kmh,launch_speed_m_per_s,launch_angle_deg,"
        "throw_distance_m\nr5,MADYMO,OneBox,child6,30,9.952468,-5.710593,7.760751\n",
        encoding="utf-8",
    )
    [row] = fit_table(runs.read_runs(path)).to_dict("records")
    assert (row["status"], row["exact"], row["projection"]) == ("fitted", True, "forward")
    assert row["impulse_ratio"] == pytest.approx(0.1, abs=1e-6)
    assert row["critical_impulse_ratio"] == 0.0 and math.isnan(row["mu_over_mu_c"])
    model = [row[f"model_{c}"] for c in ("launch_speed_m_per_s", "launch_angle_deg")]
    assert model == pytest.approx([9.952468, -5.710593], abs=1e-6)
    assert row["model_throw_distance_m"] == pytest.approx(7.760751, abs=1e-6)
    assert row["flags"] == "μ > μ_c (0.1 > 0); μ_c = 0 (a vertical front): μ/μ_c not defined"


def test_below_zero_the_runs_vehicle_follows_the_momentum_convention():
    """The vehicle fields of the extrapolated run (below e = 0) are the momentum convention's,
    as for every fit: m_c v_c + P_b = m_c v_c' + m_p V_px (braking during a 0.5 m contact),
    then braking at a_2 to rest."""
    s = solve_restitution(6.0, vehicle_speed=12.0, lower=-0.5, contact_distance=0.5, **CASE)
    r = s.result
    assert s.restitution == pytest.approx(-0.329356, abs=1e-6) and not s.physical
    v_px = float(r.launch_speed) * math.cos(float(r.launch_angle))
    m_c, m_p = FIXED["vehicle_mass"], FIXED["pedestrian_mass"]
    assert float(r.braking_impulse) == pytest.approx(-0.8 * 9.81 * m_c * 0.5 / 12.0, rel=1e-12)
    after = 12.0 + (float(r.braking_impulse) - m_p * v_px) / m_c
    assert float(r.vehicle_speed_after) == pytest.approx(after, rel=1e-12)
    assert float(r.vehicle_speed_after) == pytest.approx(11.31270, abs=1e-5)
    assert float(r.vehicle_travel) == pytest.approx(8.65349, abs=1e-5)
    assert float(r.rest_gap) == pytest.approx(2.65349, abs=1e-5)
