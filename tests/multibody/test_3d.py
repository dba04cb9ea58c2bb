"""The 3-D open pedestrian struck side-on (issue 20.1): its joints and their cited ranges of
motion, its orientation, the step shortened at high speed, the timestep convergence.

Everything here is about the OPEN model; none of it is a check against the paper. Tiny cases
only (a fraction of a second of simulated time).
"""

from __future__ import annotations

import math

import numpy as np
import pandas as pd
import pytest

mujoco = pytest.importorskip("mujoco")

from pedthrow.data import read_csv  # noqa: E402
from pedthrow.multibody.anthropometry import MB_DATA, pedestrian, pedestrian_names  # noqa: E402
from pedthrow.multibody.convergence import MEASURES, timestep_convergence  # noqa: E402
from pedthrow.multibody.fronts import front, settings  # noqa: E402
from pedthrow.multibody.mjcf import PED_ROOT, build_mjcf  # noqa: E402
from pedthrow.multibody.run import simulate, step_for_speed  # noqa: E402
from pedthrow.paths import DATA  # noqa: E402

ROWS = read_csv(MB_DATA / "joints_3d.csv")


def _model(side="left", ped="male50", fr="low-sedan"):
    return mujoco.MjModel.from_xml_string(
        build_mjcf(front(fr), pedestrian(ped), model="3d", side=side)
    )


def test_every_bound_of_motion_names_its_source():
    sources = {"CFR-4.71a-N2", "CFR-4.71-PI", "CFR-4.71-PII", "Merck", "LLMS-knee", "Floyd-A1"}
    header = (MB_DATA / "joints_3d.csv").read_text(encoding="utf-8")
    notes = [ln for ln in header.splitlines() if ln.startswith("#   ")]
    for key in sources:  # each source key is spelt out in the file's header
        assert any(key in ln for ln in notes), key
    for r in ROWS:
        for col in ("source_lower", "source_upper"):
            text = r[col]
            assert text.split(" ")[0] in sources or text.startswith("assumed: "), (r, col)
        assert float(r["lower_deg"]) <= 0 <= float(r["upper_deg"])
    # the point: lateral bending at knee and spine is far smaller than hip flexion
    rng = {(r["joint"], r["dof"]): (float(r["lower_deg"]), float(r["upper_deg"])) for r in ROWS}
    assert rng["knee", "lateral_bending"] == (-16, 16)  # LLMS ligament-failure angle
    assert rng["lumbar", "lateral_bending"] == rng["thoracic", "lateral_bending"] == (-15, 15)
    assert rng["hip", "flexion"] == (-15, 125)  # CFR Plate II flexion, Merck hyperextension
    assert rng["neck", "rotation"] == (-80, 80)  # CFR 4.71a Note 2


def test_compiled_hinges_carry_the_cited_ranges_mirrored_on_the_right():
    m = _model()
    hinges = {m.joint(i).name: i for i in range(m.njnt) if m.jnt_type[i] == 3}
    per_side = {"shoulder", "elbow", "hip", "knee", "ankle"}
    expected = sum(2 if r["joint"] in per_side else 1 for r in ROWS)
    assert len(hinges) == expected  # one hinge per degree of freedom of joints_3d.csv
    assert m.jnt_type[0] == mujoco.mjtJoint.mjJNT_FREE  # the free root (6 degrees of freedom)
    for r in ROWS:
        axis = np.array([float(r[f"axis_{c}"]) for c in "xyz"])
        bodies = (
            [f"{b}_{s}" for s in ("left", "right") for b in _BODY[r["joint"]]]
            if r["joint"] in per_side
            else list(_BODY[r["joint"]])
        )
        for body in bodies:
            j = hinges[f"{r['joint']}_{r['dof']}_{body}"]
            lo, hi = m.jnt_range[j]
            assert (lo, hi) == pytest.approx(
                (math.radians(float(r["lower_deg"])), math.radians(float(r["upper_deg"])))
            )
            want = axis * (np.array([-1, 1, -1]) if body.endswith("_right") else 1)
            np.testing.assert_allclose(m.jnt_axis[j], want)


_BODY = {
    "lumbar": ("middle_trunk",),
    "thoracic": ("upper_trunk",),
    "neck": ("head",),
    "shoulder": ("upper_arm",),
    "elbow": ("forearm",),
    "hip": ("thigh",),
    "knee": ("shank",),
    "ankle": ("foot",),
}


@pytest.mark.parametrize("side, sign", [("left", -1), ("right", 1)])
def test_the_struck_side_faces_the_vehicle(side, sign):
    """The vehicle comes from -x: struck on the left, the left limbs are nearer it (-x)."""
    m = _model(side)
    d = mujoco.MjData(m)
    mujoco.mj_forward(m, d)
    for b in ("thigh_left", "upper_arm_left", "foot_left"):
        assert np.sign(d.xpos[m.body(b).id][0]) == sign
        mirror = m.body(b.replace("left", "right")).id
        assert d.xpos[m.body(b).id][0] == pytest.approx(-d.xpos[mirror][0])
    # positive hip flexion swings the knee forward (the body faces +y or -y), on both sides
    q = m.jnt_qposadr[m.joint("hip_flexion_thigh_left").id]
    knee = m.body("shank_left").id
    before = d.xpos[knee].copy()
    d.qpos[q] = 0.5
    mujoco.mj_forward(m, d)
    facing = {"left": 1, "right": -1}[side]  # the body's anterior is world +y struck on the left
    assert (d.xpos[knee] - before)[1] * facing > 0.1


@pytest.mark.parametrize("p", pedestrian_names())
def test_3d_pedestrian_stands_through_the_settle(p):
    m = _model(ped=p)
    d = mujoco.MjData(m)
    mujoco.mj_forward(m, d)
    z0 = d.subtree_com[m.body(PED_ROOT).id][2]
    for _ in range(round(settings()["settle_s"] / m.opt.timestep)):
        mujoco.mj_step(m, d)
    assert abs(d.subtree_com[m.body(PED_ROOT).id][2] - z0) < 0.01
    assert z0 == pytest.approx(pedestrian(p).cg[2], abs=1e-9)


def test_left_and_right_strikes_mirror_each_other():
    """The body and the front are mirror-symmetric: struck on the right, the run is the
    left one mirrored (lateral travel reversed), to the solver's round-off."""
    kw = dict(max_time=0.12)
    a = simulate("low-sedan", "child6", 30.0, side="left", **kw)
    b = simulate("low-sedan", "child6", 30.0, side="right", **kw)
    assert (a.model, a.struck_side, b.struck_side) == ("3d", "left", "right")
    assert b.launch_speed == pytest.approx(a.launch_speed, abs=1e-3)
    assert b.throw_distance == pytest.approx(a.throw_distance, abs=1e-3)
    assert b.throw_lateral == pytest.approx(-a.throw_lateral, abs=1e-3)
    assert a.settings_digest != b.settings_digest  # the side names the run's settings


def test_the_step_is_shortened_so_no_front_passes_a_limb():
    s = settings()
    child = pedestrian("child6")
    r_min = min(x.radius for x in child.segments if not x.name.startswith("foot"))
    assert step_for_speed(30 / 3.6, pedestrian("male50")) == s["timestep_s"]  # slow: as set
    for kmh in (50, 60, 80):
        dt = step_for_speed(kmh / 3.6, child)
        assert dt < s["timestep_s"]
        assert kmh / 3.6 * dt <= s["max_travel_per_step_fraction"] * r_min
        assert dt > 0.97 * s["max_travel_per_step_fraction"] * r_min / (kmh / 3.6)
        assert f"{dt:.3g}" == repr(dt)  # prints exactly (3 significant digits)


def test_convergence_table_differences_from_the_finest_step():
    tab = timestep_convergence(("OneBox", "child6", 20.0), [2e-4, 4e-4], max_time=0.08)
    assert list(tab.timestep_s) == [4e-4, 2e-4]  # coarsest first, finest last
    for _, col, _ in MEASURES:
        assert tab[f"{col}_minus_finest"].iloc[-1] == 0 or np.isnan(tab[col].iloc[-1])
        np.testing.assert_allclose(
            tab[f"{col}_minus_finest"], tab[col] - tab[col].iloc[-1], equal_nan=True
        )
    with pytest.raises(ValueError, match="timesteps"):
        timestep_convergence(("OneBox", "child6", 20.0), [2e-4])


def test_committed_convergence_table_converges_at_the_default_step():
    """The committed table (make simulate): at the default step the headline measures are
    within these of the finest step's (the numbers docs/open-multibody.md and notebook 07
    quote)."""
    tab = pd.read_csv(DATA / "generated/open_multibody_convergence.csv", comment="#")
    assert list(tab.timestep_s) == [4e-4, 2e-4, 1e-4, 5e-5]
    at = tab[tab.timestep_s == settings()["timestep_s"]].iloc[0]
    assert abs(at.launch_speed_m_per_s_minus_finest) < 0.05
    assert abs(at.launch_angle_deg_minus_finest) < 0.5
    assert abs(at.head_impact_time_s_minus_finest) < 0.002
    assert abs(at.head_wad_m_minus_finest) < 0.005
    assert abs(at.throw_distance_m_minus_finest) < 0.3


def test_convergence_table_has_the_committed_columns_and_names_case_and_flags(monkeypatch):
    """The fresh table (stand-in runs, no simulation) has the committed table's columns in its
    order, the case in words ("sedan" named by its front, "low-sedan"), each run's flags joined
    by ";", and runs each step once as the case's own keyword, with the caller's workers."""
    from types import SimpleNamespace

    from pedthrow.multibody import convergence

    seen = []

    def fake_grid(case_list, **kw):
        seen.append((list(case_list), kw))
        return [
            SimpleNamespace(
                **{attr: 10 * i + j for j, (attr, _, _) in enumerate(MEASURES)},
                flags=("no_rest", "secondary_contact") if i else (),
            )
            for i, _ in enumerate(case_list)
        ]

    monkeypatch.setattr(convergence, "run_grid", fake_grid)
    tab = timestep_convergence(("sedan", "male50", 40), [1e-4, 4e-4], workers=3, side="right")
    assert seen == [
        (
            [
                ("low-sedan", "male50", 40.0, {"timestep": 4e-4, "side": "right"}),
                ("low-sedan", "male50", 40.0, {"timestep": 1e-4, "side": "right"}),
            ],
            {"workers": 3},
        )
    ]
    committed = pd.read_csv(DATA / "generated/open_multibody_convergence.csv", comment="#")
    assert list(tab.columns) == list(committed.columns)
    assert list(tab.case) == ["low-sedan/male50/40 km/h"] * 2
    assert list(tab["flags"]) == ["", "no_rest;secondary_contact"]
    for j, (_, col, _) in enumerate(MEASURES):
        assert list(tab[col]) == [j, 10 + j]
        assert list(tab[f"{col}_minus_finest"]) == [-10, 0]
    # the committed table names its case the same way
    assert committed.case.str.fullmatch(r"[\w-]+/\w+/\d+ km/h").all()
    for steps in ([2e-4, 2e-4], [2e-4]):  # two different steps at least
        with pytest.raises(ValueError, match="give at least two different steps"):
            timestep_convergence(("OneBox", "child6", 20.0), steps)


def test_convergence_differences_are_from_the_finest_of_the_clis_four_steps(monkeypatch):
    """With the CLI's four steps (the committed table's), every ``<column>_minus_finest`` is
    the row's value less that of the finest step, the last row (stand-in runs, no
    simulation)."""
    from types import SimpleNamespace

    from pedthrow.cli.simulate import CONVERGENCE_STEPS_S
    from pedthrow.multibody import convergence

    def fake_grid(case_list, **kw):
        return [
            SimpleNamespace(
                **{attr: 10.0 * i + j for j, (attr, _, _) in enumerate(MEASURES)}, flags=()
            )
            for i, _ in enumerate(case_list)
        ]

    monkeypatch.setattr(convergence, "run_grid", fake_grid)
    tab = timestep_convergence(("OneBox", "child6", 20.0), CONVERGENCE_STEPS_S)
    assert list(tab.timestep_s) == [4e-4, 2e-4, 1e-4, 5e-5]
    for j, (_, col, _) in enumerate(MEASURES):
        assert list(tab[col]) == [j, 10.0 + j, 20.0 + j, 30.0 + j]
        assert list(tab[f"{col}_minus_finest"]) == [-30.0, -20.0, -10.0, 0.0]
