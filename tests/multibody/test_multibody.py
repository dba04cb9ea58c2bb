"""The open multibody model (pedthrow.multibody): builds, stands, accounts for momentum,
reproduces its committed runs. Short runs only (a few seconds each).

Everything here is about the OPEN model; none of it is a check against the paper.
"""

from __future__ import annotations

import json
import subprocess
import sys
from typing import ClassVar

import numpy as np
import pandas as pd
import pytest

mujoco = pytest.importorskip("mujoco")

from pedthrow.data import pedestrian as paper_pedestrian  # noqa: E402
from pedthrow.model._validate import ParameterError  # noqa: E402
from pedthrow.multibody import analysis, grid  # noqa: E402
from pedthrow.multibody.anthropometry import pedestrian, pedestrian_names  # noqa: E402
from pedthrow.multibody.fronts import _plate, front, front_names, settings  # noqa: E402
from pedthrow.multibody.mjcf import PED_ROOT, build_mjcf  # noqa: E402
from pedthrow.multibody.run import _ids, _place_vehicle, as_json, simulate  # noqa: E402
from pedthrow.paths import DATA, FIGURES  # noqa: E402
from tests.cases import stand_in_run  # noqa: E402

GENERATED = DATA / "generated"
SHORT = ("low-sedan", "female5", 20.0)  # a cheap full case with a head strike (3-D model)


def _model(f, p):
    return mujoco.MjModel.from_xml_string(build_mjcf(front(f), pedestrian(p)))


@pytest.fixture(scope="module")
def short_runs():
    """The short case's first second at the default timestep and at half of it."""
    dt = settings()["timestep_s"]
    return simulate(*SHORT, max_time=1.0), simulate(*SHORT, timestep=dt / 2, max_time=1.0)


@pytest.fixture(scope="module")
def short_cli():
    """The short case's CLI run (--json), shared by the tests of its output."""
    return _cli("--vehicle", SHORT[0], "--pedestrian", SHORT[1], "--speed-kmh", "20", "--json")


@pytest.fixture(scope="module")
def committed():
    return pd.read_csv(GENERATED / "open_multibody.csv", comment="#")


@pytest.mark.parametrize("f", front_names())
@pytest.mark.parametrize("p", pedestrian_names())
def test_every_preset_builds(f, p):
    m = _model(f, p)
    assert m.nbody == 1 + 14 + 1 + len(front(f).parts)  # world, ragdoll, vehicle, parts
    segments = sum(s.mass for s in pedestrian(p).segments)
    assert m.body_subtreemass[m.body(PED_ROOT).id] == pytest.approx(segments)
    # de Leva's fractions sum to 1 within the table's rounding (0.9999 for the female table)
    assert segments == pytest.approx(pedestrian(p).mass, rel=2e-4)
    assert m.body_subtreemass[m.body("vehicle").id] == pytest.approx(front(f).mass)


@pytest.mark.parametrize("p", pedestrian_names())
def test_standing_cg_within_1cm_of_the_presets(p):
    # data/pedestrians.csv: male50 0.959 m (Appendix A), child6 0.666 m (Appendix B); the
    # Hybrid III sizes (female5, male95) have no cited cg height: they must keep their own
    if p in ("male50", "child6"):
        target = paper_pedestrian(p).get("cg_height_m")
    else:
        assert np.isnan(pedestrian(p).target_cg_height)
        target = pedestrian(p).cg[2]
    m = _model("SUV", p)
    d = mujoco.MjData(m)
    mujoco.mj_forward(m, d)
    assert abs(d.subtree_com[m.body(PED_ROOT).id][2] - target) < 0.01
    for _ in range(round(settings()["settle_s"] / m.opt.timestep)):  # the fixed settle
        mujoco.mj_step(m, d)
    mujoco.mj_forward(m, d)
    assert abs(d.subtree_com[m.body(PED_ROOT).id][2] - target) < 0.01


@pytest.mark.parametrize("f", front_names())
def test_no_initial_overlap(f):
    """Placed by measured distance: the nearest part is the set gap away, nothing touches."""
    m = _model(f, "male50")
    d = mujoco.MjData(m)
    _, _, kind, _ = _ids(m, mujoco)
    gap = settings()["initial_gap_m"]
    d.qpos[m.jnt_qposadr[m.joint("vehicle_x").id]] += _place_vehicle(m, d, mujoco, kind, gap)
    mujoco.mj_forward(m, d)
    assert _place_vehicle(m, d, mujoco, kind, gap) == pytest.approx(0.0, abs=1e-6)
    fromto = np.zeros(6)
    nearest = min(
        mujoco.mj_geomDistance(m, d, int(a), int(b), 1.0, fromto)
        for a in np.flatnonzero(kind == 2)
        for b in np.flatnonzero(kind == 1)
    )
    assert nearest == pytest.approx(gap, abs=1e-6)
    pairs = {(kind[c.geom1], kind[c.geom2]) for c in d.contact[: d.ncon]}
    assert not ({(1, 2), (2, 1)} & pairs)  # no pedestrian-vehicle contact at release
    ground_pen = [-c.dist for c in d.contact[: d.ncon] if 0 in (kind[c.geom1], kind[c.geom2])]
    assert max(ground_pen, default=0.0) < 1e-3


@pytest.mark.parametrize(
    ("start", "end", "normal"),
    [
        ((0.0, 0.0), (0.0, 1.0), (1.0, 0.0)),  # a face drawn upwards faces forward
        ((0.0, 1.0), (0.0, 0.0), (1.0, 0.0)),  # ... and drawn downwards
        ((0.0, 1.0), (-1.0, 1.0), (0.0, 1.0)),  # a level plate drawn rearwards faces up
        ((-1.0, 1.0), (0.0, 1.0), (0.0, 1.0)),  # ... and drawn forwards
        # a face leaning forward as it rises faces forward and down (forward wins over up)
        ((0.0, 0.0), (1.0, 1.0), (0.5**0.5, -(0.5**0.5))),
        ((1.0, 1.0), (0.0, 0.0), (0.5**0.5, -(0.5**0.5))),  # ... drawn downwards
    ],
)
def test_a_front_part_faces_forward_or_up_whichever_way_it_is_drawn(start, end, normal):
    part = _plate("p", start, end, 1.0, 2.0, 0.05)
    assert part.normal == pytest.approx(normal, abs=1e-15)
    assert (part.start, part.end, part.k, part.c, part.crush) == (start, end, 1.0, 2.0, 0.05)


def test_timestep_convergence(short_runs):
    """Halving dt moves the launch and the cg's travel in the first second by little (issue
    12's feasibility study: dt 1e-4..1e-3 changed them by < 0.05 m/s, 0.7 deg, 0.3 m)."""
    a, b = short_runs
    assert abs(a.launch_speed - b.launch_speed) < 0.1
    assert abs(a.launch_angle_deg - b.launch_angle_deg) < 1.0
    assert abs(a.throw_distance - b.throw_distance) < 0.3


def test_momentum_bookkeeping(short_runs):
    a, b = short_runs
    for r in short_runs:
        # the vehicle side equals the impulse of the vehicle-pedestrian contact forces (the
        # vehicle only translates, so its momentum is exact in the integrator; 1e-6 allows
        # the cancellation in m_c v_c0 - p_c, ~1e4 N s each, and the solver's tolerance)
        transmitted = r.vehicle_momentum_loss + r.braking_impulse
        assert transmitted == pytest.approx(r.vehicle_contact_impulse, rel=1e-6)
        assert r.braking_impulse < 0
        assert abs(r.momentum_residual) < 0.01 * r.vehicle_contact_impulse
    # the residual is the integrator's first-order error: about half at half the step
    assert abs(b.momentum_residual) < 0.7 * abs(a.momentum_residual)


def test_run_and_details_tables_carry_each_run(short_runs):
    a, _ = short_runs
    tab, det = grid.run_table([a]), grid.details_table([a])
    assert list(tab.columns) == list(grid.RUN_COLUMNS)
    assert list(det.columns) == list(grid.DETAIL_COLUMNS)
    # the open model brakes through the contact too: one deceleration in both columns
    decel = front(SHORT[0]).decel_g
    assert a.vehicle_decel_g == decel
    assert (tab.contact_decel_g[0], tab.vehicle_decel_g[0]) == (decel, decel)
    assert (det.run_id[0], det.front[0]) == (grid.run_id(a), SHORT[0])
    d = a.as_dict()
    for k in grid.DETAIL_COLUMNS[5:-1]:  # after run_id, front, pedestrian, speed, model
        assert det[k][0] == d[k] or (pd.isna(det[k][0]) and pd.isna(d[k])), k
    # an empty grid still writes the tables' headers
    assert list(grid.run_table([]).columns) == list(grid.RUN_COLUMNS)
    assert list(grid.details_table([]).columns) == list(grid.DETAIL_COLUMNS)


def test_a_fresh_run_table_fills_every_row_and_names_planar_runs_apart():
    """run_table and details_table of new runs (not the committed CSV): contact distance,
    notes and source filled from the run; the planar and 3-D runs of one case have different
    ids in both tables."""
    side_on, planar = stand_in_run(), stand_in_run(model="planar")
    tab, det = grid.run_table([side_on, planar]), grid.details_table([side_on, planar])
    ids = ["open-low-sedan-female5-20kmh", "open-planar-low-sedan-female5-20kmh"]
    assert list(tab.run_id) == list(det.run_id) == ids
    assert list(tab.contact_distance_m) == [side_on.contact_distance] * 2
    assert list(tab.notes) == [
        "open-model front low-sedan; 3-D, struck side-on on the left; not MADYMO, not validated",
        "open-model front low-sedan; planar, struck from behind (the comparison model); "
        "not MADYMO, not validated",
    ]
    assert tab.source_reference[0] == "data/multibody/*.csv of this repository (issues 12, 20)"
    assert tab.vehicle[0] == front("low-sedan").preset
    assert tab["flags"][0] == det["flags"][0] == "no_rest;secondary_contact"
    assert (tab.throw_distance_m[0], det.head_wad[0]) == (side_on.throw_distance, side_on.head_wad)
    right = grid.run_table([stand_in_run(struck_side="right")])
    assert right.run_id[0] == "open-low-sedan-female5-20kmh-right"
    assert "struck side-on on the right" in right.notes[0]


def test_frames_table_places_geoms_in_both_frames_and_refuses_frames_of_unequal_length():
    """A hand-built run's frames: each geom row has its world x and its x in the vehicle
    frame; times, geom ends and vehicle positions of different lengths are refused, not cut."""
    frames = {
        "segment_names": ["head"],
        "part_names": ["bonnet"],
        "t": [0.0, 0.1],
        "segments": [[(1.0, 1.5, 1.0, 1.6, 0.1), (2.0, 0.8, 2.5, 0.9, 0.02)]] * 2,
        "vehicle_x": [0.5, 1.5],
        "points_t": [],
        "points": [],
    }
    tab = grid.frames_table(stand_in_run(frames=frames))
    assert list(tab.geom) == ["head", "front_bonnet"] * 2
    assert list(tab.x0_vehicle) == [0.5, 1.5, -0.5, 0.5]
    with pytest.raises(ValueError):
        grid.frames_table(stand_in_run(frames={**frames, "vehicle_x": [0.5]}))


def test_frames_table_rows_run_in_time_the_geoms_before_the_points_at_one_time():
    """Geom rows and trajectory-point rows of a hand-built run merge in time order; at a time
    that has both, the geoms come first; points and their times of different lengths are
    refused, not cut."""
    frames = {
        "segment_names": ["head"],
        "part_names": [],
        "t": [0.0, 0.1],
        "segments": [[(1.0, 1.5, 1.0, 1.6, 0.1)]] * 2,
        "vehicle_x": [0.5, 1.5],
        "points_t": [0.0, 0.05, 0.1],
        "points": [(0.5, (1.0, 1.5), (1.0, 1.3), (1.0, 0.9))] * 3,
    }
    tab = grid.frames_table(stand_in_run(frames=frames))
    assert list(zip(tab.t, tab.geom, strict=True)) == [
        (0.0, "head"),
        *((0.0, name) for name in ("head_cg", "T1", "pelvis")),
        *((0.05, name) for name in ("head_cg", "T1", "pelvis")),
        (0.1, "head"),
        *((0.1, name) for name in ("head_cg", "T1", "pelvis")),
    ]
    assert list(tab.z0[tab.geom == "T1"]) == [1.3] * 3
    assert list(tab.x0_vehicle[tab.geom == "pelvis"]) == [0.5] * 3
    with pytest.raises(ValueError):
        grid.frames_table(stand_in_run(frames={**frames, "points_t": [0.0, 0.05]}))


def test_sensitivity_rows_name_their_variation(short_runs, monkeypatch, committed):
    """Each variation's row carries its stiffness scale and ground friction (the default
    where the variation leaves it), with the columns of the committed sensitivity table.
    The runs are the short ones, reused (no simulation here)."""
    monkeypatch.setattr(grid, "run_grid", lambda case_list, **kw: list(short_runs))
    t = grid.sensitivity_table(SHORT, ({"stiffness_scale": 2.0}, {"ground_friction": 0.4}))
    mu = settings()["ground_friction"]
    rid = grid.run_id(short_runs[0])
    assert list(t.run_id) == [f"{rid}-k2-ground{mu:g}", f"{rid}-k1-ground0.4"]
    assert list(t.stiffness_scale) == [2.0, 1.0]
    assert list(t.ground_friction) == [mu, 0.4]
    committed_columns = pd.read_csv(
        GENERATED / "open_multibody_sensitivity.csv", comment="#", nrows=0
    ).columns
    assert list(t.columns) == list(committed_columns)
    for k in ("alt_launch_position", "launch_position", "head_wad"):
        assert list(t[k]) == [getattr(r, k) for r in short_runs], k


def test_sensitivity_runs_each_variation_as_one_case_of_its_model_and_side(short_runs, monkeypatch):
    seen = []

    def fake_grid(case_list, **kw):
        seen.append((list(case_list), kw))
        return list(short_runs)

    monkeypatch.setattr(grid, "run_grid", fake_grid)
    variations = ({"stiffness_scale": 2.0}, {"ground_friction": 0.4})
    grid.sensitivity_table(SHORT, variations, side="right", workers=1)
    assert seen == [
        (
            [
                (*SHORT, {"stiffness_scale": 2.0, "model": "3d", "side": "right"}),
                (*SHORT, {"ground_friction": 0.4, "model": "3d", "side": "right"}),
            ],
            {"workers": 1},
        )
    ]


def test_committed_rows_reproduced_exactly(committed, short_cli):
    """Determinism with the pinned mujoco: the committed CSV row (the default 3-D model),
    to its printed digits, from the CLI's run of the same case."""
    assert short_cli.returncode == 0, short_cli.stderr
    d = json.loads(short_cli.stdout)
    row = committed[committed.run_id == f"open-{SHORT[0]}-{SHORT[1]}-{SHORT[2]:g}kmh"]
    assert len(row) == 1
    for key, col in (
        ("launch_speed", "launch_speed_m_per_s"),
        ("launch_angle_deg", "launch_angle_deg"),
        ("throw_distance", "throw_distance_m"),
        ("vehicle_speed_at_separation", "vehicle_speed_at_separation_m_per_s"),
        ("contact_distance", "contact_distance_m"),
        ("contact_time", "contact_time_s"),
        ("timestep", "timestep_s"),
    ):
        assert f"{d[key]:.6g}" == f"{row[col].iloc[0]:.6g}", col
    assert d["settings_digest"] == row.settings_digest.iloc[0]
    assert "3-D, struck side-on on the left" in row.notes.iloc[0]


def test_suv_male50_40_sanity_band_not_validation(committed):
    """SANITY CHECK, NOT A VALIDATION: the open model near the one MADYMO case (Table 1:
    9.4 m/s, 17.5 deg, 12.4 m), within +-30 % speed and throw and +-15 deg angle."""
    r = committed[committed.run_id == "open-SUV-male50-40kmh"].iloc[0]
    assert abs(r.launch_speed_m_per_s / 9.4 - 1) <= 0.30
    assert abs(r.launch_angle_deg - 17.5) <= 15
    assert abs(r.throw_distance_m / 12.4 - 1) <= 0.30


def test_run_table_schema_and_provenance(committed):
    assert list(committed.columns) == list(grid.RUN_COLUMNS)
    assert committed.run_id.is_unique
    assert (committed.source_tool == grid.SOURCE_TOOL).all()
    assert committed.source_version.str.startswith("mujoco 4.0.0").all()
    for col in ("launch_speed_m_per_s", "launch_angle_deg", "throw_distance_m", "speed_kmh"):
        assert committed[col].notna().all()
    text = (GENERATED / "open_multibody.csv").read_text()
    assert text.startswith("# Open multibody model runs")


def test_fits_of_the_open_model(committed):
    some = committed.run_id.str.contains("-male50-") & committed.vehicle.isin(["SUV", "OneBox"])
    details = pd.read_csv(GENERATED / "open_multibody_details.csv", comment="#")
    fits = analysis.fit_runs(committed[some], details).set_index(committed.index[some])
    suv = fits[(fits.front == "SUV") & (fits.pedestrian == "male50")]
    assert (suv.status == "fitted").all()
    # every fit matches its three targets exactly unless it ends on a bound of e
    fitted = fits[fits.status == "fitted"]
    assert ((fitted.residual_ssq < 1e-10) | (fitted.active_bounds != "")).all()
    # the 3-D SUV launches the 50th male so fast that from 30 km/h up the fit needs e = 1
    # (its bound) and misses the targets: the open body leaves nearly at the vehicle's speed
    assert (suv[suv.speed_kmh <= 20].residual_ssq < 1e-10).all()
    high = suv[suv.speed_kmh >= 30]
    assert (high.active_bounds == "restitution=1 (upper)").all() and (high.residual_ssq > 0.1).all()
    # the OneBox's gamma = 0 cannot launch upwards: an adult launched upwards is named
    onebox = fits[(fits.front == "OneBox") & (fits.pedestrian == "male50")]
    up = committed.loc[onebox.index, "launch_angle_deg"] > 0
    assert onebox[up].status.str.startswith("not representable").all()


def test_grid_in_processes_and_on_dask_agree():
    distributed = pytest.importorskip("distributed")
    cases = [(*SHORT, {"max_time": 0.2}), ("SUV", "child6", 25.0, {"max_time": 0.2})]
    local = grid.run_grid(cases, workers=1)
    procs = grid.run_grid(cases, workers=2)
    with (
        distributed.LocalCluster(
            n_workers=1, threads_per_worker=1, processes=False, dashboard_address=None
        ) as cluster,
        distributed.Client(cluster) as client,
    ):
        remote = grid.run_grid(cases, scheduler=client)
        by_address = grid.run_grid(cases[::-1], scheduler=cluster.scheduler_address)[::-1]
    for a, b, c, e in zip(local, procs, remote, by_address, strict=True):
        assert as_json(e) == as_json(a)  # every output, NaN as null
        assert (a.vehicle, a.speed_kmh) == (b.vehicle, b.speed_kmh) == (c.vehicle, c.speed_kmh)
        assert a.launch_speed == b.launch_speed == c.launch_speed
        assert a.momentum_residual == b.momentum_residual == c.momentum_residual


def test_bad_input_is_named():
    with pytest.raises(ParameterError, match="speed_kmh"):
        simulate("SUV", "male50", 200.0)
    with pytest.raises(KeyError, match="unknown open-model front"):
        front("bus")


def _cli(*args):
    return subprocess.run(
        [sys.executable, "-m", "pedthrow", "simulate", *args], capture_output=True, text=True
    )


def test_cli_json_keys(short_cli):
    out = short_cli
    assert out.returncode == 0, out.stderr
    d = json.loads(out.stdout)
    for key in (
        "launch_speed",
        "launch_angle_deg",
        "throw_distance",
        "vehicle_speed_at_separation",
        "momentum_residual",
        "vehicle_momentum_loss",
        "braking_impulse",
        "pedestrian_momentum",
        "ground_impulse",
        "launch_height",
        "launch_position",
        "head_impact_time",
        "head_wad",
        "head_impact_speed",
    ):
        assert np.isfinite(d[key]), key
    assert isinstance(d["flags"], list)
    assert d["head_impact_part"] in [p.name for p in front(SHORT[0]).parts]


@pytest.mark.parametrize(
    "args, needle",
    [
        (("--vehicle", "bus", "--pedestrian", "male50", "--speed-kmh", "40"), "--vehicle"),
        (("--vehicle", "SUV", "--pedestrian", "male50", "--speed-kmh", "400"), "[5, 80]"),
        (("--vehicle", "SUV", "--pedestrian", "male50"), "--speed-kmh is required"),
        (("--grid", "x.csv", "--speeds-kmh", "20,abc"), "--speeds-kmh"),
        (
            ("--vehicle", "SUV", "--pedestrian", "male50", "--speed-kmh", "40", "--timestep", "1"),
            "--timestep",
        ),
    ],
)
def test_cli_bad_input_one_line_exit_2(args, needle):
    out = _cli(*args)
    assert out.returncode == 2
    assert out.stderr.count("\n") == 1 and needle in out.stderr
    assert "Traceback" not in out.stderr


def test_nothing_of_the_open_model_in_the_checks_against_the_paper():
    """The open model's results stay out of figures/checks and the reproduction status."""
    from pedthrow.notebook.build import status_markdown
    from pedthrow.paths import ROOT

    checks_dir = FIGURES / "checks"
    assert not [p for p in checks_dir.glob("*") if "open" in p.name or p.name.startswith("07")]
    assert "07_open" not in status_markdown(checks_dir)
    assert "multibody" not in (ROOT / "src/pedthrow/paper/checks.py").read_text(encoding="utf-8")
    assert (FIGURES / "ext_open_claims.csv").exists()


def _refuse_constant(name):
    raise ValueError(f"non-finite JSON constant {name}")


def test_cli_json_is_strict_json_everywhere(short_cli):
    """Every value of the run's JSON, nested ones included, is finite or null: no NaN or
    Infinity, which strict JSON readers (and spreadsheets importing it) reject."""
    out = short_cli
    assert out.returncode == 0, out.stderr
    assert "NaN" not in out.stdout and "Infinity" not in out.stdout
    json.loads(out.stdout, parse_constant=_refuse_constant)


def test_as_json_writes_nested_nan_as_null():
    from pedthrow.multibody.run import as_json

    class _Fake:
        def as_dict(self):
            return {"a": float("nan"), "b": [1.0, float("nan")], "c": {"d": float("inf")}}

    d = json.loads(as_json(_Fake()), parse_constant=_refuse_constant)
    assert d == {"a": None, "b": [1.0, None], "c": {"d": None}}


@pytest.mark.parametrize("missing", ["--vehicle", "--pedestrian", "--speed-kmh"])
def test_simulate_without_a_required_option_names_it(capsys, missing):
    from pedthrow.cli import main

    given = {"--vehicle": "SUV", "--pedestrian": "male50", "--speed-kmh": "40"}
    del given[missing]
    assert main(["simulate", *[w for kv in given.items() for w in kv]]) == 2
    err = capsys.readouterr().err
    assert err == f"pedthrow: error: {missing} is required (or --grid CSV)\n"


def test_cases_are_every_combination_in_nested_order():
    assert grid.cases(["SUV", "OneBox"], ["male50"], [20, 30.5]) == [
        ("SUV", "male50", 20.0),
        ("SUV", "male50", 30.5),
        ("OneBox", "male50", 20.0),
        ("OneBox", "male50", 30.5),
    ]


class _FakePool:
    """Stands in for ProcessPoolExecutor: records its size and maps in this process."""

    made: ClassVar[list] = []

    def __init__(self, max_workers):
        self.made.append(max_workers)

    def __enter__(self):
        return self

    def __exit__(self, *exc):
        return False

    def map(self, fn, *iterables):
        return map(fn, *iterables)


@pytest.mark.parametrize(
    ("workers", "n_cases", "pool"),
    [(None, 3, 3), (None, 5, 4), (2, 3, 2), (1, 3, None), (None, 1, None)],
)
def test_run_grid_uses_one_process_per_core_or_the_workers_given(
    monkeypatch, workers, n_cases, pool
):
    """Local runs: ``workers`` processes (default one per core, never more than cases); one
    worker or one case runs in this process. Each case gets the grid's timestep; results in
    the order of the cases."""
    _FakePool.made = []
    monkeypatch.setattr(grid, "ProcessPoolExecutor", _FakePool)
    monkeypatch.setattr(grid.os, "cpu_count", lambda: 4)
    monkeypatch.setattr(grid, "_one", lambda case, timestep=None: (case, timestep))
    case_list = [("SUV", "male50", float(v)) for v in range(20, 20 + n_cases)]
    out = grid.run_grid(iter(case_list), workers=workers, timestep=1e-4)
    assert out == [(c, 1e-4) for c in case_list]
    assert _FakePool.made == ([] if pool is None else [pool])


def test_a_grid_case_runs_with_its_own_keywords_over_the_grids_timestep(monkeypatch):
    from pedthrow.multibody import run as run_module

    seen = []
    monkeypatch.setattr(grid, "simulate", lambda *a, **kw: seen.append((a, kw)) or len(seen))
    assert grid._one(("SUV", "male50", 20.0), 2e-4) == 1
    assert grid._one(("SUV", "male50", 20.0, {"timestep": 1e-4, "side": "right"}), 2e-4) == 2
    assert seen == [
        (("SUV", "male50", 20.0), {"timestep": 2e-4}),
        (("SUV", "male50", 20.0), {"timestep": 1e-4, "side": "right"}),
    ]
    assert grid.simulate is not run_module.simulate  # the stand-in, not a simulation


def test_the_planar_model_stands_on_three_root_joints():
    """model="planar": the lower trunk slides in x and z and turns about y (no free joint),
    every other body on one hinge about y; standing, its cg is the pedestrian's."""
    from pedthrow.data import read_csv
    from pedthrow.multibody.anthropometry import MB_DATA

    p = pedestrian("male50")
    m = mujoco.MjModel.from_xml_string(build_mjcf(front("SUV"), p, model="planar"))
    root = m.body(PED_ROOT).id
    joints = {m.joint(j).name: j for j in range(m.njnt) if m.jnt_bodyid[j] == root}
    slide, hinge = mujoco.mjtJoint.mjJNT_SLIDE, mujoco.mjtJoint.mjJNT_HINGE
    for name, kind, axis in (
        ("root_x", slide, (1, 0, 0)),
        ("root_z", slide, (0, 0, 1)),
        ("root_rot", hinge, (0, 1, 0)),
    ):
        j = joints.pop(name)
        assert m.jnt_type[j] == kind and tuple(m.jnt_axis[j]) == axis, name
    assert not joints
    assert not any(m.jnt_type[j] == mujoco.mjtJoint.mjJNT_FREE for j in range(m.njnt))
    limbs = {m.body(seg.name).id for seg in p.segments[1:]}
    others = [j for j in range(m.njnt) if m.jnt_bodyid[j] in limbs]
    assert sorted(m.jnt_bodyid[others]) == sorted(limbs)  # one hinge per body but the root
    for j in others:
        assert m.jnt_type[j] == hinge and tuple(m.jnt_axis[j]) == (0, 1, 0), m.joint(j).name
        seg = next(x for x in p.segments if m.body(x.name).id == m.jnt_bodyid[j])
        assert m.joint(j).name == f"{seg.joint}_{seg.name}"
        row = {r["joint"]: r for r in read_csv(MB_DATA / "joints.csv")}[seg.joint]
        want = np.radians([float(row["lower_deg"]), float(row["upper_deg"])])
        np.testing.assert_allclose(m.jnt_range[j], want, rtol=1e-8, err_msg=seg.name)
        assert m.jnt_stiffness[j] == pytest.approx(
            float(row["stiffness_nm_per_rad_per_kgm"]) * p.mass * p.stature, rel=1e-8
        )
    d = mujoco.MjData(m)
    mujoco.mj_forward(m, d)
    np.testing.assert_allclose(d.subtree_com[root], p.cg, atol=1e-9)


@pytest.mark.parametrize("model", ["3d", "planar"])
def test_pedestrian_geoms_collide_by_their_bits_and_trunk_capsules_span_their_segment(model):
    """Each pedestrian geom carries the pedestrian's contact bits (mjcf.BITS); the head is a
    sphere of its radius; a trunk part's capsule spans its whole segment, a limb's is pulled
    in by its radius at each end (so that a standing limb does not touch the ground)."""
    from pedthrow.multibody.mjcf import BITS

    p = pedestrian("female5")
    m = mujoco.MjModel.from_xml_string(build_mjcf(front("SUV"), p, model=model))
    for seg in p.segments:
        g = m.geom(seg.name).id
        assert (m.geom_contype[g], m.geom_conaffinity[g]) == BITS["pedestrian"], seg.name
        assert m.geom_size[g][0] == pytest.approx(seg.radius, rel=1e-8), seg.name
        length = float(np.linalg.norm(np.subtract(seg.top, seg.bottom)))
        if seg.name == "head":
            assert m.geom_type[g] == mujoco.mjtGeom.mjGEOM_SPHERE
        elif seg.name.startswith(("foot", "lower_trunk", "middle_trunk", "upper_trunk")):
            assert 2 * m.geom_size[g][1] == pytest.approx(length, rel=1e-8), seg.name
        else:
            assert 2 * m.geom_size[g][1] == pytest.approx(length - 2 * seg.radius, rel=1e-8)


@pytest.mark.parametrize("p", pedestrian_names())
def test_limbs_stand_apart_by_their_fractions_of_stature_and_feet_on_the_ground(p):
    """Hips at +-LEG_OFFSET_FRACTION and shoulders at +-ARM_OFFSET_FRACTION of the stature
    (left +y); a foot's capsule has half the ankle's height as its radius and rests on the
    ground (heel and toe at that height)."""
    from pedthrow.multibody import anthropometry as anth

    ped = pedestrian(p)
    segs = {s.name: s for s in ped.segments}
    for side, sy in (("left", 1), ("right", -1)):
        for name in ("thigh", "shank"):
            assert segs[f"{name}_{side}"].top[1] == pytest.approx(
                sy * anth.LEG_OFFSET_FRACTION * ped.stature
            )
        for name in ("upper_arm", "forearm"):
            assert segs[f"{name}_{side}"].top[1] == pytest.approx(
                sy * anth.ARM_OFFSET_FRACTION * ped.stature
            )
        foot, shank = segs[f"foot_{side}"], segs[f"shank_{side}"]
        ankle = shank.bottom[2]
        assert foot.radius == pytest.approx(ankle / 2)
        assert foot.top[2] == foot.bottom[2] == pytest.approx(foot.radius)
    assert [s.joint for s in ped.segments[:4]] == [None, "lumbar", "thoracic", "neck"]
    assert [s.parent for s in ped.segments[:4]] == [
        None,
        "lower_trunk",
        "middle_trunk",
        "upper_trunk",
    ]


def test_mujocos_warnings_during_a_run_are_neither_printed_nor_logged(monkeypatch, tmp_path, capfd):
    """A run that diverges after the first contact (here NaN forces, put in before a step)
    makes MuJoCo warn of bad accelerations: the run is flagged unstable, and the warning does
    not reach the terminal, nor a MUJOCO_LOG.TXT in the working folder."""
    from pedthrow.multibody import run as run_module

    real = run_module._step_until_rest

    class Diverging:  # the mujoco module, but the step after the first contact diverges
        def __init__(self, run):
            self.run, self.done = run, False

        def __getattr__(self, name):
            return getattr(mujoco, name)

        def mj_step2(self, m, d):
            if not self.done and self.run.veh_contact.any():
                d.qfrc_applied[:] = float("nan")
                self.done = True
            mujoco.mj_step2(m, d)

    def step_until_rest(m, d, mj, b, run, *rest):
        return real(m, d, Diverging(run), b, run, *rest)

    monkeypatch.setattr(run_module, "_step_until_rest", step_until_rest)
    monkeypatch.chdir(tmp_path)
    capfd.readouterr()
    r = simulate(*SHORT, timestep=2e-3, max_time=0.05)
    assert "unstable" in r.flags
    assert capfd.readouterr() == ("", "")
    assert list(tmp_path.iterdir()) == []


def test_a_diverging_run_is_rerun_at_half_the_step_twice_at_most(monkeypatch):
    """simulate: a run MuJoCo finds diverging is re-run at half the step, then a quarter, and
    kept (flagged) if it still diverges; a step given by the caller is never shortened."""
    from pedthrow.multibody import run as run_module

    real, steps = run_module._run_once, []

    def diverging(mujoco, fr, ped, s, dt, *rest):
        steps.append(dt)
        return {**real(mujoco, fr, ped, s, dt, *rest), "unstable": True}

    monkeypatch.setattr(run_module, "_run_once", diverging)
    r = run_module.simulate("SUV", "child6", 20.0, max_time=0.05)
    dt = settings()["timestep_s"]
    assert steps == [dt, float(f"{dt / 2:.3g}"), float(f"{dt / 4:.3g}")]
    assert r.timestep == steps[-1]
    steps.clear()
    run_module.simulate("SUV", "child6", 20.0, max_time=0.05, timestep=dt)
    assert steps == [dt]


def test_public_functions_keep_their_documented_defaults():
    """The defaults a caller gets (the docstrings' and docs/open-multibody.md's): the 3-D model
    struck on the left, the primary separation's launch state, the calibration case and
    scales, one process per core, the provenance header."""
    import inspect

    from pedthrow.multibody import calibration, convergence, mjcf
    from pedthrow.multibody import run as run_module

    def defaults(fn):
        return {
            k: p.default
            for k, p in inspect.signature(fn).parameters.items()
            if p.default is not inspect.Parameter.empty
        }

    assert defaults(simulate) == {
        "timestep": None,
        "max_time": None,
        "frames_every": None,
        "stiffness_scale": 1.0,
        "ground_friction": None,
        "model": "3d",
        "side": "left",
    }
    assert defaults(mjcf.build_mjcf) == {
        "timestep": None,
        "overrides": None,
        "model": "3d",
        "side": "left",
    }
    assert defaults(analysis.fit_runs) == {
        "details": None,
        "separation": "primary",
        "launch_state": "separation",
    }
    assert defaults(calibration.stiffness_scan) == {
        "case": ("low-sedan", "male50", 40.0),
        "scales": (0.25, 0.5, 1.0, 2.0, 4.0),
        "workers": None,
    }
    assert defaults(convergence.timestep_convergence) == {"workers": None}
    assert defaults(grid.run_grid) == {"workers": None, "scheduler": None, "timestep": None}
    assert defaults(grid.sensitivity_table) == {
        "case": ("SUV", "male50", 40.0),
        "variations": grid.SENSITIVITY,
        "model": "3d",
        "side": "left",
    }
    assert defaults(grid.write_csv) == {"header": grid.PROVENANCE}
    assert defaults(run_module.step_for_speed) == {"s": None}
    assert defaults(run_module.settings_digest) == {"timestep": None, "extra": None}


def test_the_default_sensitivity_runs_are_the_committed_ones(monkeypatch, committed):
    """sensitivity_table() with its defaults runs the SUV / 50th male / 40 km/h case, 3-D,
    struck on the left, once per variation of SENSITIVITY, and names the rows as the
    committed open_multibody_sensitivity.csv does (stand-in runs, no simulation)."""
    seen = []

    def fake_grid(case_list, **kw):
        seen.append((list(case_list), kw))
        return [stand_in_run(vehicle="SUV", pedestrian="male50", speed_kmh=40.0) for _ in case_list]

    monkeypatch.setattr(grid, "run_grid", fake_grid)
    t = grid.sensitivity_table()
    assert seen == [
        (
            [
                ("SUV", "male50", 40.0, {**v, "model": "3d", "side": "left"})
                for v in grid.SENSITIVITY
            ],
            {},
        )
    ]
    sens = pd.read_csv(GENERATED / "open_multibody_sensitivity.csv", comment="#")
    assert list(t.run_id) == list(sens.run_id)
    assert list(t.columns) == list(sens.columns)
    assert list(t.stiffness_scale) == list(sens.stiffness_scale) == [0.5, 1, 2, 4, 1, 1]
    assert list(t.ground_friction) == list(sens.ground_friction)


def test_the_default_stiffness_scan_is_the_calibration_case(monkeypatch):
    from pedthrow.multibody import calibration

    seen = []

    def fake_grid(case_list, **kw):
        seen.append((list(case_list), kw))
        return [stand_in_run() for _ in case_list]

    monkeypatch.setattr(calibration, "run_grid", fake_grid)
    scan = calibration.stiffness_scan()
    assert seen == [
        (
            [
                ("low-sedan", "male50", 40.0, {"stiffness_scale": k, "max_time": 0.5})
                for k in calibration.SCALES
            ],
            {"workers": None},
        )
    ]
    committed = pd.read_csv(FIGURES / "ext_open_calibration.csv")
    assert list(scan.case) == list(committed.case)
    assert list(scan.stiffness_scale) == list(committed.stiffness_scale)
    assert list(scan.columns) == list(committed.columns[: len(scan.columns)])


@pytest.mark.parametrize(
    ("call", "error", "message"),
    [
        (
            lambda: front("bus"),
            KeyError,
            "unknown open-model front 'bus'; choose one of SUV, average, OneBox, low-sedan "
            "(data/multibody/fronts.csv)",
        ),
        (
            lambda: simulate("SUV", "giant", 40.0),
            KeyError,
            "unknown open-model pedestrian 'giant'; choose one of male50, child6, female5, "
            "male95 (data/multibody/pedestrians.csv)",
        ),
        (
            lambda: build_mjcf(front("SUV"), pedestrian("male50"), model="2d"),
            ValueError,
            "model '2d' is not one of 3d, planar",
        ),
        (
            lambda: build_mjcf(front("SUV"), pedestrian("male50"), side="front"),
            ValueError,
            "side 'front' is not one of left, right",
        ),
        (
            lambda: simulate("SUV", "male50", 40.0, model="2d"),
            ValueError,
            "model='2d' is not one of 3d, planar",
        ),
        (
            lambda: simulate("SUV", "male50", 40.0, side="up"),
            ValueError,
            "side='up' is not one of left, right",
        ),
        (
            lambda: simulate("SUV", "male50", 4.9),
            ParameterError,
            "speed_kmh=4.9 is outside the allowed range [5, 80] km/h",
        ),
        (
            lambda: simulate("SUV", "male50", 80.1),
            ParameterError,
            "speed_kmh=80.1 is outside the allowed range [5, 80] km/h",
        ),
        (
            lambda: simulate("SUV", "male50", 40.0, stiffness_scale=20),
            ParameterError,
            "stiffness_scale=20.0 is outside the allowed range [0.1, 10]",
        ),
        (
            lambda: simulate("SUV", "male50", 40.0, ground_friction=0.05),
            ParameterError,
            "ground_friction=0.05 is outside the allowed range [0.1, 1.5]",
        ),
        (
            lambda: simulate("SUV", "male50", 40.0, timestep=1e-2),
            ParameterError,
            "timestep=0.01 is outside the allowed range [5e-05, 0.002] s",
        ),
        (
            lambda: simulate("SUV", "male50", 40.0, max_time=60),
            ParameterError,
            "max_time=60.0 is outside the allowed range [0.05, 30] s",
        ),
        (
            lambda: simulate("SUV", "male50", 40.0, frames_every=-1),
            ParameterError,
            "frames_every=-1.0 is outside the allowed range (0, inf) s",
        ),
    ],
)
def test_each_bad_input_is_named_in_full(call, error, message):
    with pytest.raises(error) as info:
        call()
    text = info.value.args[0] if error is KeyError else str(info.value)
    assert text == message


def test_the_vehicle_starts_three_metres_behind_centred_on_the_pedestrian():
    """The MJCF's vehicle root starts at x = -3 m (VEHICLE_START_X), at y = 0 (the
    pedestrian's plane) and z = 0; each front plate is 1.6 m wide (vehicle_half_width_m 0.8
    of settings.csv), 4 cm thick, on a 1 kg body of its own; the root carries the rest of the
    front's mass."""
    import xml.etree.ElementTree as ET

    from pedthrow.multibody.mjcf import VEHICLE_ROOT

    fr = front("SUV")
    xml = ET.fromstring(build_mjcf(fr, pedestrian("male50")))
    body = xml.find(f".//body[@name='{VEHICLE_ROOT}']")
    assert body.get("pos") == "-3 0 0"
    geoms = list(body.iter("geom"))
    assert [g.get("name") for g in geoms] == [f"front_{p.name}" for p in fr.parts]
    assert [g.get("size").split()[1:] for g in geoms] == [["0.8", "0.02"]] * len(fr.parts)
    inertials = [b.find("inertial") for b in body.iter("body")]
    assert [i.get("mass") for i in inertials] == [f"{fr.mass - len(fr.parts):g}"] + ["1"] * len(
        fr.parts
    )
    assert {i.get("pos") for i in inertials[1:]} == {"0 0 0"}
