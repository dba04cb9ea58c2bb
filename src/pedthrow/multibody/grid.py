"""Grids of open-model runs: in local processes (one per core) or on a Dask distributed cluster.

Every case is independent and deterministic (single-threaded MuJoCo, a fixed settle, no
randomness), so the results do not depend on where or in which order the cases run; they are
returned in the order of the cases given. :func:`run_table` writes them in the shared
run-table schema (common to every multibody source, see ``RUN_COLUMNS``), with provenance;
the open model's extra quantities (the alternative separation, the momentum bookkeeping, the
peak force) go to a details table keyed by ``run_id``.
"""

from __future__ import annotations

import itertools
import os
from collections.abc import Iterable, Sequence
from concurrent.futures import ProcessPoolExecutor

import pandas as pd

from pedthrow.analysis.runs import SCHEMA
from pedthrow.multibody.run import RunResult, simulate

__all__ = [
    "DETAIL_COLUMNS",
    "RUN_COLUMNS",
    "SOURCE_TOOL",
    "cases",
    "details_table",
    "run_grid",
    "run_table",
]

SOURCE_TOOL = "pedthrow open multibody (MuJoCo)"
SEPARATION_TEXT = (
    "primary: end of the primary vehicle-pedestrian contact phase (contact gaps shorter than "
    "primary_gap_s merged); cg velocity of the state after the last contact step"
)
# The shared run-table schema (common to issues 11 and 12), in its column order.
# The shared run-table schema's columns, in its order (pedthrow.analysis.runs is the one source).
RUN_COLUMNS = tuple(column.name for column in SCHEMA)
DETAIL_COLUMNS = (
    "run_id",
    "front",
    "pedestrian",
    "speed_kmh",
    "model",
    "struck_side",
    "timestep",
    "launch_speed",
    "launch_angle_deg",
    "throw_distance",
    "throw_lateral",
    "alt_launch_speed",
    "alt_launch_angle_deg",
    "alt_separation_time",
    "alt_vehicle_speed_at_separation",
    "separation_time",
    "launch_height",
    "launch_position",
    "alt_launch_height",
    "alt_launch_position",
    "head_impact_time",
    "head_wad",
    "head_impact_speed",
    "head_impact_part",
    "contact_time",
    "peak_contact_force",
    "max_penetration",
    "windscreen_penetration",
    "vehicle_momentum_loss",
    "braking_impulse",
    "pedestrian_momentum",
    "ground_impulse",
    "vehicle_contact_impulse",
    "momentum_residual",
    "flags",
)


def cases(
    fronts: Sequence[str], pedestrians: Sequence[str], speeds_kmh: Sequence[float]
) -> list[tuple[str, str, float]]:
    """Every (front, pedestrian, speed) combination, in that nested order."""
    return [(f, p, float(s)) for f, p, s in itertools.product(fronts, pedestrians, speeds_kmh)]


def _one(case: tuple, timestep: float | None = None) -> RunResult:
    """One case; a ``timestep`` among the case's own keywords wins over ``timestep``."""
    front, ped, speed, *extra = case
    return simulate(front, ped, speed, **{"timestep": timestep, **(extra[0] if extra else {})})


def run_grid(
    case_list: Iterable[tuple[str, str, float]],
    *,
    workers: int | None = None,
    scheduler: str | object | None = None,
    timestep: float | None = None,
) -> list[RunResult]:
    """Run every case; results in the order of ``case_list``.

    Parameters
    ----------
    case_list : iterable of (front, pedestrian, speed_kmh) or (front, pedestrian, speed_kmh,
        keywords of :func:`pedthrow.multibody.run.simulate`)
    workers : int, optional
        Local processes (default: one per core, ``os.cpu_count()``); 1 runs in this process.
    scheduler : str or distributed.Client, optional
        A Dask distributed scheduler address (``tcp://host:8786``) or a ``Client``: the cases
        are mapped over its workers instead of local processes.
    timestep : float, optional
        Integration step, s (default ``settings.csv``).
    """
    case_list = list(case_list)
    if scheduler is not None:
        from distributed import Client

        client = scheduler if isinstance(scheduler, Client) else Client(scheduler)
        try:
            futures = client.map(_one, case_list, timestep=timestep, pure=False)
            return client.gather(futures)
        finally:
            if client is not scheduler:
                client.close()
    n = workers or os.cpu_count() or 1
    if n == 1 or len(case_list) <= 1:  # no pool for one case or none
        return [_one(c, timestep) for c in case_list]
    with ProcessPoolExecutor(max_workers=min(n, len(case_list))) as pool:
        return list(pool.map(_one, case_list, itertools.repeat(timestep)))


def run_id(r: RunResult) -> str:
    """``open-FRONT-PEDESTRIAN-SPEEDkmh`` for the 3-D model struck on the left (the default),
    with ``-right`` for the right side; ``open-planar-...`` for the planar comparison."""
    if r.model == "planar":
        return f"open-planar-{r.vehicle}-{r.pedestrian}-{r.speed_kmh:g}kmh"
    side = "" if r.struck_side == "left" else f"-{r.struck_side}"
    return f"open-{r.vehicle}-{r.pedestrian}-{r.speed_kmh:g}kmh{side}"


def model_text(r: RunResult) -> str:
    """The model of a run in words (the run table's ``notes``)."""
    if r.model == "planar":
        return "planar, struck from behind (the comparison model)"
    return f"3-D, struck side-on on the {r.struck_side}"


def run_table(results: Sequence[RunResult]) -> pd.DataFrame:
    """The runs in the shared run-table schema (``RUN_COLUMNS``), one row per run."""
    from pedthrow import __version__
    from pedthrow.multibody.fronts import front

    rows = []
    for r in results:
        fr = front(r.vehicle)
        rows.append(
            {
                "run_id": run_id(r),
                "source_tool": SOURCE_TOOL,
                "source_version": f"mujoco {r.mujoco_version}; pedthrow {__version__}",
                "source_reference": "data/multibody/*.csv of this repository (issues 12, 20)",
                "vehicle": fr.preset,
                "vehicle_mass_kg": r.vehicle_mass,
                "bonnet_edge_height_m": r.ble_height,
                "bonnet_angle_deg": r.bonnet_angle_deg,
                "bonnet_angle_from": "vertical",
                "pedestrian": r.pedestrian,
                "pedestrian_mass_kg": r.pedestrian_mass,
                "cg_height_m": r.cg_height,
                "speed_kmh": r.speed_kmh,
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
                "separation_definition": SEPARATION_TEXT,
                "settings_digest": r.settings_digest,
                "flags": ";".join(r.flags),
                "notes": (
                    f"open-model front {r.vehicle}; {model_text(r)}; not MADYMO, not validated"
                ),
            }
        )
    return pd.DataFrame(rows, columns=list(RUN_COLUMNS))


def details_table(results: Sequence[RunResult]) -> pd.DataFrame:
    """The open model's extra quantities per run (SI units), keyed by ``run_id``."""
    rows = []
    for r in results:
        d = r.as_dict()
        rows.append(
            {
                **{k: d[k] for k in DETAIL_COLUMNS if k in d},
                "run_id": run_id(r),
                "front": r.vehicle,
                "flags": ";".join(r.flags),
            }
        )
    return pd.DataFrame(rows, columns=list(DETAIL_COLUMNS))


def frames_table(result: RunResult) -> pd.DataFrame:
    """Body positions of a run kept with ``frames_every``: one row per time and geom, with both
    ends' (x, z) in the world frame (m) and the geom's radius or half-thickness (m); and the
    trajectory points (``head_cg``, ``T1``, ``pelvis``;
    :data:`pedthrow.multibody.run.TRAJECTORY_POINTS`) as rows with both ends equal and
    ``r = 0``, every 2 ms for the first 0.5 s and at every frame after. ``x0_vehicle``,
    ``x1_vehicle``: the same x in the vehicle frame (m ahead of the bonnet leading edge,
    which is at 0; z is the same in both frames).
    """
    from pedthrow.multibody.run import TRAJECTORY_POINTS

    names = list(result.frames["segment_names"]) + [
        f"front_{p}" for p in result.frames["part_names"]
    ]
    rows = []
    geoms = zip(
        result.frames["t"], result.frames["segments"], result.frames["vehicle_x"], strict=True
    )
    for t, segs, xv in geoms:
        for name, (x0, z0, x1, z1, r) in zip(names, segs, strict=True):
            rows.append((t, 0, name, x0, z0, x1, z1, r, x0 - xv, x1 - xv))
    for t, (xv, *pts) in zip(result.frames["points_t"], result.frames["points"], strict=True):
        for name, (x, z) in zip(TRAJECTORY_POINTS, pts, strict=True):
            rows.append((t, 1, name, x, z, x, z, 0.0, x - xv, x - xv))
    rows.sort(key=lambda row: (row[0], row[1]))  # by time, the geoms before the points
    columns = ["t", "kind", "geom", "x0", "z0", "x1", "z1", "r", "x0_vehicle", "x1_vehicle"]
    return pd.DataFrame(rows, columns=columns).drop(columns="kind")


# Sensitivity of one case (SUV / male50 / 40 km/h): front stiffness and ground friction.
SENSITIVITY = (
    {"stiffness_scale": 0.5},
    {"stiffness_scale": 1.0},
    {"stiffness_scale": 2.0},
    {"stiffness_scale": 4.0},
    {"ground_friction": 0.4},
    {"ground_friction": 0.8},
)


def sensitivity_table(
    case=("SUV", "male50", 40.0), variations=SENSITIVITY, model="3d", side="left", **kw
) -> pd.DataFrame:
    """Run ``case`` once per variation (of the ``model``, struck on ``side``); one row per run
    with the variation's settings."""
    from pedthrow.multibody.fronts import settings

    results = run_grid([(*case, {**v, "model": model, "side": side}) for v in variations], **kw)
    k = [float(v.get("stiffness_scale", 1.0)) for v in variations]
    f = [float(v.get("ground_friction", settings()["ground_friction"])) for v in variations]
    ids = [f"{run_id(r)}-k{a:g}-ground{b:g}" for r, a, b in zip(results, k, f, strict=True)]
    det = details_table(results)
    tab = run_table(results)
    tab["run_id"] = det["run_id"] = ids
    det["stiffness_scale"], det["ground_friction"] = k, f
    extra = [
        "stiffness_scale",
        "ground_friction",
        "alt_launch_speed",
        "alt_launch_angle_deg",
        "launch_height",
        "launch_position",
        "alt_launch_height",
        "alt_launch_position",
        "head_impact_time",
        "head_wad",
    ]
    return tab.merge(det[["run_id", *extra, "momentum_residual"]], on="run_id")


PROVENANCE = (
    "# Open multibody model runs (pedthrow.multibody, MuJoCo): the OPEN MODEL's results, not "
    "MADYMO's and not validated; never used in the checks against Brach (2016).",
    "# Model: see each row's notes (3-D struck side-on, the default; or planar, struck from "
    "behind, the comparison); timestep_s: the step used (shorter at high speed in 3-D).",
    "# Written by `make simulate` (pedthrow simulate --grid); inputs data/multibody/*.csv and "
    "data/vehicles.csv, data/pedestrians.csv; columns: the shared run-table schema.",
)


def write_csv(df: pd.DataFrame, path, header: Sequence[str] = PROVENANCE) -> None:
    """Write ``df`` with ``#`` provenance lines, 6 significant digits, LF line ends."""
    with open(path, "w", encoding="utf-8", newline="\n") as fh:
        for line in header:
            fh.write(line + "\n")
        df.to_csv(fh, index=False, float_format="%.6g", lineterminator="\n")
