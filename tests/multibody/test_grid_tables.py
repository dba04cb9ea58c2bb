"""The open model's grid and its tables (pedthrow.multibody.grid) on hand-built runs: every
column of a fresh run table, the details table's column order, the frames table's columns and
refusals, the Dask scheduler's options and the CSV's encoding. No simulation here."""

from __future__ import annotations

import sys
import types

import pandas as pd
import pytest

pytest.importorskip("mujoco")

from pedthrow import __version__
from pedthrow.multibody import grid
from pedthrow.multibody.fronts import front
from pedthrow.multibody.run import RunResult
from pedthrow.paths import DATA
from tests.cases import stand_in_run


def _run(**given) -> RunResult:
    """A RunResult with a distinct number in every numeric field and one flag."""
    return stand_in_run(**{"flags": ("no_rest",), **given})


def test_a_fresh_run_table_row_carries_each_field_of_its_run():
    r = _run()
    row = grid.run_table([r]).iloc[0].to_dict()
    assert list(row) == list(grid.RUN_COLUMNS)
    # the spread columns of the shared schema stay empty: one run per case here
    for k in ("launch_speed_sd_m_per_s", "launch_angle_sd_deg", "throw_distance_sd_m"):
        assert pd.isna(row.pop(k)), k
    assert row == {
        "run_id": "open-low-sedan-female5-20kmh",
        "source_tool": "pedthrow open multibody (MuJoCo)",
        "source_version": f"mujoco 9.9.9; pedthrow {__version__}",
        "source_reference": "data/multibody/*.csv of this repository (issues 12, 20)",
        "vehicle": front("low-sedan").preset,
        "vehicle_mass_kg": r.vehicle_mass,
        "bonnet_edge_height_m": r.ble_height,
        "bonnet_angle_deg": r.bonnet_angle_deg,
        "bonnet_angle_from": "vertical",
        "pedestrian": "female5",
        "pedestrian_mass_kg": r.pedestrian_mass,
        "cg_height_m": r.cg_height,
        "speed_kmh": 20.0,
        "contact_decel_g": r.vehicle_decel_g,
        "vehicle_decel_g": r.vehicle_decel_g,
        "contact_distance_m": r.contact_distance,
        "contact_time_s": r.contact_time,
        "launch_speed_m_per_s": r.launch_speed,
        "launch_angle_deg": r.launch_angle_deg,
        "throw_distance_m": r.throw_distance,
        "vehicle_speed_at_separation_m_per_s": r.vehicle_speed_at_separation,
        "vehicle_rest_position_m": r.vehicle_rest_position,
        "timestep_s": r.timestep,
        "separation_definition": "primary: end of the primary vehicle-pedestrian contact phase "
        "(contact gaps shorter than primary_gap_s merged); cg velocity of the state after the "
        "last contact step",
        "settings_digest": "digest0",
        "flags": "no_rest",
        "notes": "open-model front low-sedan; 3-D, struck side-on on the left; "
        "not MADYMO, not validated",
    }


def test_a_fresh_details_table_has_its_columns_in_order_and_the_runs_values():
    runs = [_run(), _run(model="planar", struck_side="right")]
    det = grid.details_table(runs)
    assert list(det.columns) == list(grid.DETAIL_COLUMNS)
    assert list(det.run_id) == [
        "open-low-sedan-female5-20kmh",
        "open-planar-low-sedan-female5-20kmh",
    ]
    assert list(det.front) == ["low-sedan"] * 2
    assert list(det.struck_side) == ["left", "right"]
    assert list(det.momentum_residual) == [runs[0].momentum_residual] * 2


FRAMES = {
    "segment_names": ["head"],
    "part_names": ["bonnet"],
    "t": [0.0],
    "segments": [[(1.0, 1.5, 1.25, 1.6, 0.1), (2.0, 0.8, 2.5, 0.9, 0.02)]],
    "vehicle_x": [0.5],
    "points_t": [0.0],
    "points": [(0.5, (1.0, 1.5), (1.0, 1.3), (1.0, 0.9))],
}


def test_frames_table_columns_and_both_ends_in_both_frames():
    tab = grid.frames_table(_run(frames=FRAMES))
    assert list(tab.columns) == [
        "t",
        "geom",
        "x0",
        "z0",
        "x1",
        "z1",
        "r",
        "x0_vehicle",
        "x1_vehicle",
    ]
    assert list(tab.geom) == ["head", "front_bonnet", "head_cg", "T1", "pelvis"]
    assert list(tab.x1) == [1.25, 2.5, 1.0, 1.0, 1.0]
    assert list(tab.z1) == [1.6, 0.9, 1.5, 1.3, 0.9]
    assert list(tab.x1_vehicle) == [0.75, 2.0, 0.5, 0.5, 0.5]
    assert list(tab.r) == [0.1, 0.02, 0.0, 0.0, 0.0]


@pytest.mark.parametrize(
    "change",
    [
        {"segment_names": ["head", "neck"]},  # more names than geoms in a frame
        {"part_names": []},  # fewer names than geoms
        {"points": [(0.5, (1.0, 1.5), (1.0, 1.3))]},  # two trajectory points, not three
        {"points": [(0.5, (1.0, 1.5), (1.0, 1.3), (1.0, 0.9), (1.0, 0.5))]},  # four
    ],
)
def test_frames_table_refuses_a_frame_whose_entries_do_not_match_their_names(change):
    with pytest.raises(ValueError, match="zip"):
        grid.frames_table(_run(frames={**FRAMES, **change}))


class _FakeClient:
    """Stands in for distributed.Client: records what it is given, maps in this process."""

    log: list = []  # noqa: RUF012

    def __init__(self, address=None):
        self.log.append(("client", address))

    def map(self, fn, cases, **kw):
        self.log.append(("map", fn, list(cases), kw))
        return [(c, kw.get("timestep")) for c in cases]

    def gather(self, futures):
        return list(futures)

    def close(self):
        self.log.append(("close",))


def test_run_grid_maps_each_case_on_the_dask_scheduler_with_the_grids_timestep(monkeypatch):
    monkeypatch.setitem(sys.modules, "distributed", types.SimpleNamespace(Client=_FakeClient))
    _FakeClient.log = []
    case_list = [("SUV", "male50", 20.0), ("SUV", "male50", 30.0)]
    out = grid.run_grid(iter(case_list), scheduler="tcp://host:8786", timestep=1e-4, workers=3)
    assert out == [(c, 1e-4) for c in case_list]
    assert _FakeClient.log == [
        ("client", "tcp://host:8786"),
        ("map", grid._one, case_list, {"timestep": 1e-4, "pure": False}),
        ("close",),
    ]
    # a Client given is used as it is and left open
    given = _FakeClient("tcp://given:8786")
    _FakeClient.log = []
    assert grid.run_grid(case_list[:1], scheduler=given) == [(case_list[0], None)]
    assert _FakeClient.log == [("map", grid._one, case_list[:1], {"timestep": None, "pure": False})]


def test_run_grid_runs_in_this_process_when_the_core_count_is_unknown(monkeypatch):
    def no_pool(max_workers):
        raise AssertionError(f"a pool of {max_workers} started")

    monkeypatch.setattr(grid, "ProcessPoolExecutor", no_pool)
    monkeypatch.setattr(grid.os, "cpu_count", lambda: None)
    monkeypatch.setattr(grid, "_one", lambda case, timestep=None: (case, timestep))
    case_list = [("SUV", "male50", 20.0), ("SUV", "male50", 30.0)]
    assert grid.run_grid(case_list) == [(c, None) for c in case_list]


def test_write_csv_writes_utf8_with_lf_line_ends(monkeypatch, tmp_path):
    opened = []
    real_open = open

    def recording_open(path, mode="r", **kw):
        opened.append((path, mode, kw))
        return real_open(path, mode, **kw)

    monkeypatch.setattr(grid, "open", recording_open, raising=False)
    path = tmp_path / "runs.csv"
    grid.write_csv(pd.DataFrame({"note": ["Brach’s 1/3"], "v": [1 / 3]}), path, ("# größe",))
    assert opened == [(path, "w", {"encoding": "utf-8", "newline": "\n"})]
    assert path.read_bytes() == "# größe\nnote,v\nBrach’s 1/3,0.333333\n".encode()


@pytest.mark.parametrize(
    ("table", "name"),
    [(grid.run_table, "open_multibody.csv"), (grid.details_table, "open_multibody_details.csv")],
)
def test_fresh_tables_are_written_with_the_committed_files_provenance_and_header(
    table, name, tmp_path
):
    grid.write_csv(table([_run()]), tmp_path / name)
    written = (tmp_path / name).read_text(encoding="utf-8").splitlines()
    committed = (DATA / "generated" / name).read_text(encoding="utf-8").splitlines()
    assert written[:4] == committed[:4]  # three provenance lines and the column names


def test_an_empty_grid_returns_no_results_without_starting_a_pool(monkeypatch):
    def no_pool(max_workers):
        raise AssertionError(f"a pool of {max_workers} started")

    monkeypatch.setattr(grid, "ProcessPoolExecutor", no_pool)
    monkeypatch.setattr(grid.os, "cpu_count", lambda: 4)
    assert grid.run_grid([]) == []
    assert grid.run_grid(iter([]), workers=2) == []
