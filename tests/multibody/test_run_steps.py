"""One open-model run's bookkeeping (pedthrow.multibody.run) on stand-in states, no simulation:
the scaled front, the trajectory points kept while stepping, the head strike's speed relative
to the vehicle, and the measures read from the records."""

from __future__ import annotations

import math
from types import SimpleNamespace

import numpy as np
import pytest

pytest.importorskip("mujoco")

from pedthrow.multibody import run as run_module
from pedthrow.multibody.fronts import front, wrap_around_distance


def test_the_stiffness_scale_multiplies_every_parts_stiffness_and_damping():
    built = front("SUV")
    assert run_module._scaled_front("SUV", 1.0) == built
    scaled = run_module._scaled_front("SUV", 2.0)
    assert [(p.name, p.k, p.c) for p in scaled.parts] == [
        (p.name, 2.0 * p.k, 2.0 * p.c) for p in built.parts
    ]
    assert (scaled.mass, scaled.ble_height) == (built.mass, built.ble_height)


def _state(n_max=600):
    """A compiled model's stand-in: bodies 0 the pedestrian's root, 1 the vehicle, 2 the head."""
    b = SimpleNamespace(
        ped_root=0,
        veh_root=1,
        veh_qpos=0,
        head_body=2,
        head_geom=0,
        soft_geom=-1,
        m_veh=1500.0,
        m_ped=70.0,
        geom_kind=np.array([1, 2]),  # geom 0 the head (pedestrian), geom 1 the bonnet (vehicle)
        foot=np.array([False, False]),
        part_of_geom={1: "bonnet"},
    )
    d = SimpleNamespace(
        subtree_com=np.array([[1.0, 0.1, 0.9], [0.0, 0.0, 0.5]]),
        subtree_linvel=np.array([[7.0, 0.0, 1.0], [10.0, 0.0, 0.0], [8.0, 0.0, -3.0]]),
        qpos=np.array([0.2]),
        xpos=np.array([[1.0, 0.0, 0.9], [0.4, 0.0, 0.5], [1.2, 0.0, 1.5]]),
        xipos=np.array([[0.0, 0.0, 0.0], [0.0, 0.0, 0.0], [1.25, 0.0, 1.45]]),
    )
    return run_module._Run(n_max, 0.001, 3, front("low-sedan")), b, d


def test_trajectory_points_are_kept_every_2_ms_up_to_and_at_0_5_s():
    run, b, d = _state()
    for n in (496, 497, 500, 502, 506):  # 497: neither a frame (every 3) nor a 2 ms step
        assert run.record(n, None, d, b, 0.001) == 10.0  # the vehicle's speed
    assert run.frames["points_t"] == [0.496, 0.5]
    assert run.frames["points"][0] == (0.4, (1.25, 1.45), (1.2, 1.5), (1.0, 0.9))
    assert run.frames["t"] == []  # no step a multiple of 3 here


def test_after_0_5_s_trajectory_points_are_kept_at_the_frame_steps_only(monkeypatch):
    """Past 0.5 s the trajectories thin out to the frames' steps (every 3rd here): 501, 504 and
    507 are kept, 502 (a 2 ms step, but past 0.5 s) is not."""
    monkeypatch.setattr(run_module, "_geom_ends", lambda m, d, ids, parts: [])  # no model here
    run, b, d = _state()
    b.geom_ids, b.part_geoms = [], {}
    for n in (501, 502, 504, 507):
        run.record(n, None, d, b, 0.001)
    assert run.frames["t"] == pytest.approx([0.501, 0.504, 0.507])
    assert run.frames["points_t"] == pytest.approx([0.501, 0.504, 0.507])
    assert len(run.frames["points"]) == 3


def test_the_head_strike_speed_is_relative_to_the_vehicle():
    run, b, d = _state()
    contact = SimpleNamespace(
        geom1=0, geom2=1, frame=np.eye(3).ravel(), dist=-0.001, pos=np.array([1.6, 0.0, 0.95])
    )
    d.ncon, d.contact = 1, [contact]
    mujoco = SimpleNamespace(mj_contactForce=lambda m, d, i, f6: f6.__setitem__(0, 100.0))
    run.contacts(7, None, d, mujoco, b, 0.001, 10.0)
    wad = wrap_around_distance(front("low-sedan"), 1.6 - 0.4, 0.95)
    assert run.head == (7, wad, math.hypot(8.0 - 10.0, -3.0), "bonnet")
    assert run.veh_contact[7] and run.max_pen == 0.001


def _records(n=100):
    k = np.arange(n, dtype=float)
    rec = {key: np.zeros(n) for key in run_module._Run.RECORDS}
    rec |= {"cgx": 0.01 * k, "cgy": 0.001 * k, "cgz": 1.0 - 0.001 * k, "vx": 3.0 + 0.01 * k}
    rec |= {"vz": np.full(n, 4.0), "vc": np.full(n, 10.0), "xc": 0.01 * k, "fv": k}
    veh_contact = np.zeros(n, dtype=bool)
    veh_contact[10:21] = True  # in contact over steps 10-20
    ground_body = np.zeros(n, dtype=bool)
    ground_body[50:] = True  # on the ground from step 50
    return rec, veh_contact, ground_body


@pytest.mark.parametrize(("step", "kept"), [(30, True), (49, True), (50, False), (60, False)])
def test_a_head_strike_counts_only_before_the_body_lands(step, kept):
    rec, veh_contact, ground_body = _records()
    s = {"primary_gap_s": 0.005, "carry_speed_fraction": 0.1}
    flags = []
    head = (step, 1.5, 6.0, "bonnet")
    out = run_module._analyse(
        rec, veh_contact, ground_body, 99, 0.001, s, 10.0, 1500.0, flags, head
    )
    if kept:
        assert (out["head_wad"], out["head_impact_speed"], out["head_impact_part"]) == (
            1.5,
            6.0,
            "bonnet",
        )
        assert out["head_impact_time"] == pytest.approx(0.001 * (step - 10))
    else:
        assert math.isnan(out["head_wad"]) and math.isnan(out["head_impact_time"])
        assert math.isnan(out["head_impact_speed"]) and out["head_impact_part"] == ""
    # separated at step 21 (the state after the last contact step), launched from there
    assert out["separation_time"] == pytest.approx(0.021)
    assert out["alt_launch_speed"] == pytest.approx(math.hypot(3.21, 4.0))
    assert out["throw_lateral"] == pytest.approx(0.001 * (99 - 10))
    assert flags == []


def _stepping(ped_speed):
    run, b, d = _state()
    run = run_module._Run(50, 0.001, None, front("low-sedan"))  # no frames kept
    run.veh_contact[0] = True  # the vehicle has touched the pedestrian
    b.veh_dof = 0
    d.subtree_linvel = np.array([[ped_speed, 0.0, 0.0], [0.0, 0.0, 0.0], [0.0, 0.0, 0.0]])
    d.qvel, d.qfrc_applied, d.ncon = np.zeros(1), np.zeros(1), 0
    d.warning = [SimpleNamespace(number=0)]
    steps = []
    mujoco = SimpleNamespace(
        mjtWarning=SimpleNamespace(mjWARN_BADQACC=0),
        mj_step1=lambda m, d: steps.append(1),
        mj_subtreeVel=lambda m, d: None,
        mj_step2=lambda m, d: steps.append(2),
    )
    s = {"rest_hold_s": 0.003, "rest_speed_m_per_s": 0.1}
    return run_module._step_until_rest(None, d, mujoco, b, run, s, 0.001, 50, -100.0), steps


def test_stepping_stops_once_the_pedestrian_has_rested_for_the_hold_time():
    # at rest from the first step: the third step completes the 3 ms hold
    assert _stepping(0.05) == ((2, True), [1, 2] * 3)
    # never at rest: every step, and the last one is returned
    (last, at_rest), steps = _stepping(0.5)
    assert (last, at_rest, len(steps)) == (49, False, 100)


ALTERNATIVE_SEPARATION = (
    "alt_launch_speed",
    "alt_launch_angle_deg",
    "alt_separation_time",
    "alt_vehicle_speed_at_separation",
    "alt_launch_height",
    "alt_launch_position",
)


def test_a_run_that_never_lands_has_float_nan_for_every_alternative_separation_value():
    """No part but the feet reaches the ground: flagged ``no_landing``, and each value of the
    alternative separation (the last contact before landing) is the float NaN, like the
    other measures a run does not have."""
    rec, veh_contact, ground_body = _records()
    ground_body[:] = False
    s = {"primary_gap_s": 0.005, "carry_speed_fraction": 0.1}
    flags = []
    out = run_module._analyse(rec, veh_contact, ground_body, 99, 0.001, s, 10.0, 1500.0, flags)
    assert flags == ["no_landing"]
    for name in ALTERNATIVE_SEPARATION:
        assert type(out[name]) is float and math.isnan(out[name]), name
    assert out["separation_time"] == pytest.approx(0.021)  # the primary one is still there


def _run_with_a_windscreen_contact(monkeypatch, model):
    """``simulate`` of the low sedan and the 50th male on its compiled model, the stand and
    the stepping replaced (no simulation) by stand-in records in which, at step 15, the
    lower trunk is 50 mm into the windscreen and 2 mm into the bonnet."""

    def stepped(m, d, mujoco, b, run, s, dt, n_max, f_brake):
        rec, veh_contact, ground_body = _records(n_max)
        for key in run.RECORDS:
            run.rec[key][:] = rec[key]
        run.veh_contact[:], run.ground_body[:] = veh_contact, ground_body
        part = {name: g for g, name in b.part_of_geom.items()}
        body = b.geom_ids[b.seg_names.index("lower_trunk")]
        contacts = [
            SimpleNamespace(geom1=part[name], geom2=body, frame=np.eye(3).ravel(), dist=-depth)
            for name, depth in (("windscreen", 0.05), ("bonnet", 0.002))
        ]
        d_stand_in = SimpleNamespace(ncon=len(contacts), contact=contacts)
        no_force = SimpleNamespace(mj_contactForce=lambda m, d, i, f6: f6.fill(0.0))
        run.contacts(15, m, d_stand_in, no_force, b, dt, 10.0)
        return n_max - 1, True

    monkeypatch.setattr(run_module, "_stand_and_release", lambda *args: True)
    monkeypatch.setattr(run_module, "_step_until_rest", stepped)
    return run_module.simulate(
        "low-sedan", "male50", 40.0, timestep=1e-3, max_time=0.1, model=model
    )


@pytest.mark.parametrize(
    ("model", "windscreen", "deepest", "flags"),
    [("3d", 0.05, 0.002, ()), ("planar", 0.0, 0.05, ("penetration",))],
)
def test_only_the_3d_windscreen_gives_by_design_without_a_penetration_flag(
    monkeypatch, model, windscreen, deepest, flags
):
    """3-D model: the compliant windscreen's contact depth is ``windscreen_penetration``, and
    ``max_penetration`` is the other parts' (the bonnet's 2 mm): no ``penetration`` flag.
    The planar model's windscreen is a part like the others: its 50 mm are the deepest, deeper
    than ``penetration_flag_m`` (30 mm), and flagged."""
    res = _run_with_a_windscreen_contact(monkeypatch, model)
    assert (res.windscreen_penetration, res.max_penetration, res.flags) == (
        windscreen,
        deepest,
        flags,
    )
