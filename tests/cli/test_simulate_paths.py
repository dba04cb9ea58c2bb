"""``pedthrow simulate`` in-process, with no simulation run: the open model's functions are
stand-ins that record what they are asked. Pinned: what one case prints (every measure with
its unit, n/a where a measure does not exist), what is passed on to the model (model, side,
step, frames), what a grid runs by default and writes, the timestep-convergence table, the
Dask connection and every one-line refusal."""

import logging
from types import SimpleNamespace
from typing import ClassVar

import pandas as pd
import pytest

pytest.importorskip("mujoco")

from pedthrow.cli import main
from pedthrow.cli import simulate as cli_simulate
from pedthrow.cli.common import UsageError

CASE = ["simulate", "--vehicle", "sedan", "--pedestrian", "male50", "--speed-kmh", "40"]

# Every measure _print_case shows, with a value that prints distinctly (two do not exist)
MEASURES = {
    "launch_speed": 9.5,
    "launch_angle_deg": 12.25,
    "throw_distance": 14.125,
    "vehicle_speed_at_separation": 10.5,
    "contact_time": 0.1875,
    "launch_height": 1.0625,
    "launch_position": 0.75,
    "head_impact_time": 0.1234,
    "head_wad": 1.875,
    "head_impact_speed": 11.5,
    "contact_distance": None,
    "alt_launch_speed": 9.0,
    "alt_launch_angle_deg": -3.5,
    "vehicle_momentum_loss": 812.5,
    "braking_impulse": 0.0,
    "pedestrian_momentum": 700.25,
    "ground_impulse": None,
    "momentum_residual": -1.5,
}


def _run(model="3d", side="left", **extra):
    return SimpleNamespace(
        vehicle="low-sedan",
        pedestrian="male50",
        speed_kmh=40.0,
        timestep=2e-4,
        model=model,
        struck_side=side,
        mujoco_version="3.0.0",
        head_impact_part="bonnet",
        flags=("secondary_contact", "late_landing"),
        as_dict=lambda: {"model": model, **MEASURES},
        **extra,
    )


@pytest.fixture
def one_run(monkeypatch):
    """pedthrow.multibody.run.simulate replaced: the calls it gets, and a run it returns."""
    import pedthrow.multibody.run as open_model

    asked = []

    def simulate(*args, **kw):
        asked.append((args, kw))
        return _run(kw["model"], kw["side"])

    monkeypatch.setattr(open_model, "simulate", simulate)
    return asked


def test_one_case_prints_every_measure_with_its_unit(capsys, one_run):
    assert main(CASE) == 0
    out, err = capsys.readouterr()
    assert err == ""
    assert one_run == [
        (
            ("sedan", "male50", 40.0),
            {"timestep": None, "frames_every": None, "model": "3d", "side": "left"},
        )
    ]
    assert out.splitlines() == [
        "Open multibody model (MuJoCo 3.0.0; not MADYMO, not validated), 3-D, struck on the "
        "left: low-sedan / male50 / 40 km/h (step 0.0002 s)",
        "  launch speed (primary separation)                9.500  m/s",
        "  launch angle                                    12.250  deg",
        "  throw distance                                  14.125  m",
        "  vehicle speed at separation                     10.500  m/s",
        "  contact time                                     0.188  s",
        "  cg height at separation (launch height h)        1.062  m",
        "  cg travel to separation (x_L)                    0.750  m",
        "  head impact time (from first contact)            0.123  s",
        "  head wrap-around distance (WAD)                  1.875  m",
        "  head impact speed relative to the vehicle       11.500  m/s",
        "  vehicle travel during contact                      n/a  m",
        "  launch speed (last contact before landing)       9.000  m/s",
        "  launch angle (last contact before landing)      -3.500  deg",
        "  vehicle momentum loss                          812.500  N s",
        "  braking impulse                                  0.000  N s",
        "  pedestrian momentum at separation              700.250  N s",
        "  ground impulse on pedestrian                       n/a  N s",
        "  momentum residual                               -1.500  N s",
        "  head strikes: bonnet",
        "  flags: secondary_contact, late_landing",
    ]


def test_the_model_side_and_step_chosen_are_passed_on_and_named(capsys, one_run):
    argv = [*CASE, "--model", "planar", "--side", "right", "--timestep", "1e-4"]
    assert main(argv) == 0
    assert one_run[0][1] == {
        "timestep": 1e-4,
        "frames_every": None,
        "model": "planar",
        "side": "right",
    }
    first = capsys.readouterr().out.splitlines()[0]
    assert first == (
        "Open multibody model (MuJoCo 3.0.0; not MADYMO, not validated), planar, from behind: "
        "low-sedan / male50 / 40 km/h (step 0.0002 s)"
    )
    assert main([*CASE, "--side", "right"]) == 0
    assert ", 3-D, struck on the right: " in capsys.readouterr().out.splitlines()[0]


def test_one_case_as_json_is_the_run_s_own_json(capsys, one_run):
    import json

    assert main([*CASE, "--json"]) == 0
    d = json.loads(capsys.readouterr().out)
    assert d == {"model": "3d", **MEASURES}


def test_a_run_without_a_head_strike_or_flags_says_so(capsys, monkeypatch):
    import pedthrow.multibody.run as open_model

    bare = _run()
    bare.head_impact_part, bare.flags = None, ()
    monkeypatch.setattr(open_model, "simulate", lambda *a, **k: bare)
    assert main(CASE) == 0
    assert capsys.readouterr().out.splitlines()[-2:] == ["  head strikes: n/a", "  flags: none"]


@pytest.fixture
def grid(monkeypatch):
    """The grid's runs and tables replaced: each run is its case; each table lists them."""
    import pedthrow.multibody.grid as g

    seen = {}

    def run_grid(case_list, **kw):
        seen["cases"], seen["kw"] = list(case_list), kw
        return [SimpleNamespace(case=c) for c in case_list]

    def table(kind):
        def make(results):
            return pd.DataFrame({"table": kind, "case": [str(r.case[:3]) for r in results]})

        return make

    def sensitivity(**kw):
        seen["sensitivity"] = kw
        return pd.DataFrame({"table": ["sensitivity"]})

    monkeypatch.setattr(g, "run_grid", run_grid)
    monkeypatch.setattr(g, "run_table", table("runs"))
    monkeypatch.setattr(g, "details_table", table("details"))
    monkeypatch.setattr(g, "sensitivity_table", sensitivity)
    return seen


def test_the_default_grid_is_four_fronts_four_pedestrians_and_20_to_60_km_h(capsys, grid, tmp_path):
    path = tmp_path / "grid.csv"
    assert main(["simulate", "--grid", str(path)]) == 0
    model = {"model": "3d", "side": "left"}
    assert grid["cases"] == [
        (f, p, v, model)
        for f in ("SUV", "average", "OneBox", "low-sedan")
        for p in ("male50", "child6", "female5", "male95")
        for v in (20.0, 30.0, 40.0, 50.0, 60.0)
    ]
    assert grid["kw"] == {"workers": None, "scheduler": None, "timestep": None}
    assert capsys.readouterr().out == f"80 open-model runs written to {path}\n"
    assert path.read_text(encoding="utf-8").startswith("# Open multibody model runs")
    assert len(pd.read_csv(path, comment="#")) == 80


def test_the_default_grid_speeds_are_the_ones_the_help_states():
    from pedthrow.cli import build_parser

    sub = next(a for a in build_parser()._actions if getattr(a, "choices", None))
    action = next(a for a in sub.choices["simulate"]._actions if "--speeds-kmh" in a.option_strings)
    speeds = ",".join(f"{v:g}" for v in cli_simulate.DEFAULT_GRID["speeds_kmh"])
    assert speeds == "20,30,40,50,60"
    assert action.help == f"grid speeds (default: {speeds})"


def test_a_grid_writes_its_runs_details_and_sensitivity_with_the_options_given(
    capsys, grid, tmp_path
):
    files = {name: tmp_path / f"{name}.csv" for name in ("grid", "details", "sensitivity")}
    argv = [
        *("simulate", "--grid", str(files["grid"]), "--details", str(files["details"])),
        *("--sensitivity", str(files["sensitivity"]), "--fronts", "SUV, low-sedan"),
        *("--pedestrians", "child6", "--speeds-kmh", "25,40.5", "--workers", "3"),
        *("--timestep", "1e-4", "--model", "planar", "--side", "right"),
    ]
    assert main(argv) == 0
    model = {"model": "planar", "side": "right"}
    assert grid["cases"] == [
        ("SUV", "child6", 25.0, model),
        ("SUV", "child6", 40.5, model),
        ("low-sedan", "child6", 25.0, model),
        ("low-sedan", "child6", 40.5, model),
    ]
    assert grid["kw"] == {"workers": 3, "scheduler": None, "timestep": 1e-4}
    assert grid["sensitivity"] == {
        "workers": 3,
        "scheduler": None,
        "timestep": 1e-4,
        "model": "planar",
        "side": "right",
    }
    assert capsys.readouterr().out == f"4 open-model runs written to {files['grid']}\n"
    tables = {k: pd.read_csv(p, comment="#") for k, p in files.items()}
    assert list(tables["grid"].table) == ["runs"] * 4
    assert list(tables["details"].table) == ["details"] * 4
    assert list(tables["details"].case)[-1] == "('low-sedan', 'child6', 40.5)"
    assert list(tables["sensitivity"].table) == ["sensitivity"]


def test_a_grid_on_one_worker_runs_with_workers_1(capsys, grid, tmp_path):
    """--workers 1 is the least allowed (0 is refused): the grid runs and is handed 1."""
    path = tmp_path / "grid.csv"
    argv = ["simulate", "--grid", str(path), "--fronts", "SUV", "--pedestrians", "male50"]
    assert main([*argv, "--speeds-kmh", "40", "--workers", "1"]) == 0
    assert grid["kw"] == {"workers": 1, "scheduler": None, "timestep": None}
    assert capsys.readouterr().err == "" and path.exists()


def test_a_grid_without_details_or_sensitivity_writes_one_file(capsys, grid, tmp_path):
    path = tmp_path / "grid.csv"
    argv = ["simulate", "--grid", str(path), "--fronts", "SUV", "--pedestrians", "male50"]
    assert main([*argv, "--speeds-kmh", "40"]) == 0
    assert "sensitivity" not in grid
    assert sorted(p.name for p in tmp_path.iterdir()) == ["grid.csv"]


@pytest.mark.parametrize(
    ("argv", "message"),
    [
        (["--grid", "G", "--fronts", "SUV,bus"], "--fronts='bus' is not one of SUV, average, "),
        (["--grid", "G", "--pedestrians", "adult"], "--pedestrians='adult' is not one of male50"),
        (["--grid", "G", "--speeds-kmh", "20,x"], "--speeds-kmh='20,x' is not a list of numbers"),
        (
            ["--grid", "G", "--speeds-kmh", "20,90"],
            "--speeds-kmh=90 is outside the allowed range [5, 80] km/h",
        ),
        (["--grid", "G", "--workers", "0"], "--workers=0 must be at least 1"),
        (["--timestep", "1"], "--timestep=1 is outside the allowed range [5e-05, 0.002] s"),
        (["--timestep", "4e-5"], "--timestep=4e-05 is outside the allowed range [5e-05, 0.002] s"),
        (["--pedestrian", "male50", "--speed-kmh", "40"], "--vehicle is required (or --grid CSV)"),
        (["--vehicle", "SUV", "--speed-kmh", "40"], "--pedestrian is required (or --grid CSV)"),
        (["--vehicle", "SUV", "--pedestrian", "male50"], "--speed-kmh is required (or --grid CSV)"),
        (
            ["--vehicle", "bus", "--pedestrian", "male50", "--speed-kmh", "40"],
            "--vehicle='bus' is not one of SUV, average, OneBox, low-sedan",
        ),
        (
            ["--vehicle", "SUV", "--pedestrian", "kid", "--speed-kmh", "40"],
            "--pedestrian='kid' is not one of male50, child6, female5, male95",
        ),
        # one case takes one name, not an empty one nor a grid's list
        (
            ["--vehicle", "", "--pedestrian", "male50", "--speed-kmh", "40"],
            "--vehicle='' is not one of SUV, average, OneBox, low-sedan\n",
        ),
        (
            ["--vehicle", "SUV,OneBox", "--pedestrian", "male50", "--speed-kmh", "40"],
            "--vehicle='SUV,OneBox' is not one of SUV, average, OneBox, low-sedan\n",
        ),
        (
            ["--vehicle", "SUV", "--pedestrian", "", "--speed-kmh", "40"],
            "--pedestrian='' is not one of male50, child6, female5, male95\n",
        ),
        (
            ["--vehicle", "SUV", "--pedestrian", "male50,child6", "--speed-kmh", "40"],
            "--pedestrian='male50,child6' is not one of male50, child6, female5, male95\n",
        ),
        (
            ["--vehicle", "SUV", "--pedestrian", "male50", "--speed-kmh", "80.5"],
            "--speed-kmh=80.5 is outside the allowed range [5, 80] km/h",
        ),
        (
            ["--vehicle", "SUV", "--pedestrian", "male50", "--speed-kmh", "nan"],
            "--speed-kmh=nan is outside the allowed range [5, 80] km/h",
        ),
    ],
)
def test_simulate_refuses_in_one_line_before_running(
    capsys, grid, one_run, tmp_path, argv, message
):
    argv = [str(tmp_path / "g.csv") if a == "G" else a for a in argv]
    assert main(["simulate", *argv]) == 2
    out, err = capsys.readouterr()
    assert out == "" and err.count("\n") == 1
    assert err.startswith(f"pedthrow: error: {message}")
    assert "cases" not in grid and one_run == []


@pytest.mark.parametrize("option", ["--convergence", "--calibration"])
def test_a_missing_output_folder_is_refused_naming_the_option(capsys, tmp_path, option):
    argv = [*CASE, option, str(tmp_path / "missing" / "x.csv")]
    assert main(argv) == 2
    out, err = capsys.readouterr()
    assert out == "" and err.count("\n") == 1
    assert err.startswith(f"pedthrow: error: {option} ") and "does not exist" in err


def test_convergence_runs_the_case_at_each_step_and_writes_the_table(capsys, monkeypatch, tmp_path):
    import pedthrow.multibody.convergence as convergence

    asked = []

    def table(case, steps, **kw):
        asked.append((case, steps, kw))
        return pd.DataFrame({"timestep": steps, "launch_speed_minus_finest": [0.0] * len(steps)})

    monkeypatch.setattr(convergence, "timestep_convergence", table)
    path = tmp_path / "conv.csv"
    assert main([*CASE, "--model", "planar", "--convergence", str(path)]) == 0
    assert asked == [
        (("sedan", "male50", 40.0), (4e-4, 2e-4, 1e-4, 5e-5), {"model": "planar", "side": "left"})
    ]
    assert capsys.readouterr().out == f"timestep convergence (4 steps) written to {path}\n"
    text = path.read_text(encoding="utf-8")
    assert text.startswith(
        "# Timestep convergence of one open-model run (pedthrow.multibody.convergence), the "
        "OPEN MODEL's own numerical check (planar model): not MADYMO, not validated.\n"
    )
    assert list(pd.read_csv(path, comment="#").timestep) == [4e-4, 2e-4, 1e-4, 5e-5]


class _Client:
    """distributed.Client stand-in: records its arguments, or fails with ``error``."""

    error = None
    made: ClassVar[list] = []

    def __init__(self, address, **kw):
        _Client.made.append((address, kw, logging.getLogger("distributed").level))
        if _Client.error is not None:
            raise _Client.error
        self.closed = False

    def close(self):
        self.closed = True


@pytest.fixture
def client(monkeypatch):
    import sys
    import types

    _Client.error, _Client.made = None, []
    # a stand-in module: connect() imports Client from it (distributed itself takes a second)
    monkeypatch.setitem(sys.modules, "distributed", types.SimpleNamespace(Client=_Client))
    quiet = logging.getLogger("distributed")
    level = quiet.level
    quiet.setLevel(logging.WARNING)
    yield _Client
    quiet.setLevel(level)


def test_connect_asks_for_a_client_within_5_s_not_made_the_default(client):
    c = cli_simulate.connect("tcp://10.0.0.1:8786")
    assert isinstance(c, _Client)
    # distributed's own logging is silenced while it tries, and restored after
    assert client.made == [
        ("tcp://10.0.0.1:8786", {"timeout": 5.0, "set_as_default": False}, logging.CRITICAL)
    ]
    assert logging.getLogger("distributed").level == logging.WARNING


@pytest.mark.parametrize(
    ("error", "why"),
    [
        (OSError("Timed out trying to connect\nsecond line"), "Timed out trying to connect"),
        (TimeoutError(), "TimeoutError"),
        (ValueError("bad address"), "bad address"),
    ],
)
def test_connect_refuses_in_one_line_with_the_first_line_of_the_reason(client, error, why):
    client.error = error
    with pytest.raises(UsageError) as refused:
        cli_simulate.connect("tcp://10.0.0.1:8786")
    assert str(refused.value) == (
        f"pedthrow: error: --scheduler tcp://10.0.0.1:8786: no Dask scheduler answered within "
        f"5 s ({why})"
    )
    assert logging.getLogger("distributed").level == logging.WARNING


def test_a_grid_on_a_scheduler_runs_there_and_closes_the_client(capsys, grid, client, tmp_path):
    """--scheduler: the grid and the sensitivity runs go to the one client, closed after."""
    files = {name: tmp_path / f"{name}.csv" for name in ("grid", "sensitivity")}
    argv = [
        *("simulate", "--grid", str(files["grid"]), "--sensitivity", str(files["sensitivity"])),
        *("--fronts", "SUV", "--pedestrians", "male50", "--speeds-kmh", "40"),
        *("--scheduler", "tcp://10.0.0.1:8786"),
    ]
    assert main(argv) == 0
    assert [address for address, _, _ in client.made] == ["tcp://10.0.0.1:8786"]
    used = grid["kw"]["scheduler"]
    assert isinstance(used, _Client) and used.closed
    assert grid["kw"] == {"workers": None, "scheduler": used, "timestep": None}
    assert grid["sensitivity"]["scheduler"] is used
    assert capsys.readouterr().out == f"1 open-model run written to {files['grid']}\n"


def _comments(path):
    return [ln for ln in path.read_text(encoding="utf-8").splitlines() if ln.startswith("#")]


def test_each_file_of_one_case_starts_with_its_two_lines_of_provenance(
    capsys, monkeypatch, one_run, tmp_path
):
    """--frames, --convergence and --calibration: what each CSV says it is (the open model's,
    not MADYMO's nor validated), the case and the units, in full."""
    import pedthrow.multibody.calibration as calibration
    import pedthrow.multibody.convergence as convergence
    import pedthrow.multibody.grid as g
    import pedthrow.multibody.run as open_model

    def stored_run(*args, **kw):
        one_run.append((args, kw))
        return _run(kw["model"], kw["side"], settings_digest="d0")

    monkeypatch.setattr(open_model, "simulate", stored_run)
    monkeypatch.setattr(g, "frames_table", lambda r: pd.DataFrame({"t": [0.05]}))
    monkeypatch.setattr(
        convergence, "timestep_convergence", lambda case, steps, **kw: pd.DataFrame({"t": steps})
    )
    monkeypatch.setattr(calibration, "stiffness_scan", lambda **kw: pd.DataFrame({"k": [1.0]}))
    files = {o: tmp_path / f"{o}.csv" for o in ("frames", "convergence", "calibration")}
    for option, path in files.items():
        assert main([*CASE, f"--{option}", str(path), "--json"]) == 0
    capsys.readouterr()
    assert _comments(files["frames"]) == [
        "# Body positions of one open-model run, not MADYMO's nor Brach (2016)'s (low-sedan / "
        "male50 / 40 km/h; 3d model; MuJoCo 3.0.0; settings d0), every 0.05 s from the "
        "vehicle's release.",
        "# Written by `make simulate`; x0,z0 and x1,z1: the geom's two ends (m, world frame; "
        "the 3-D model's side view, y not kept); r: radius or half-thickness (m). The open "
        "model's, not validated.",
    ]
    assert _comments(files["convergence"]) == [
        "# Timestep convergence of one open-model run (pedthrow.multibody.convergence), the "
        "OPEN MODEL's own numerical check (3d model): not MADYMO, not validated.",
        "# Written by `make simulate`; *_minus_finest: the measure less its value at the "
        "finest step (SI units: m/s, deg, s, m).",
    ]
    assert _comments(files["calibration"]) == [
        "# Calibration attempt of the open model (pedthrow.multibody.calibration): head strike "
        "of low-sedan / male50 / 40 km/h against the factor on every front part's stiffness "
        "and damping; the OPEN MODEL's, not MADYMO's.",
        "# Written by `make simulate`; runs cut at 0.5 s (the head strikes before). Compared "
        "with Forman et al. (2015, SECONDARY) in notebook 07.",
    ]
