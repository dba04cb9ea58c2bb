"""``pedthrow simulate``: the open multibody model (MuJoCo), one case or a grid.

``--model 3d`` (the default) is the pedestrian struck side-on, as real crossings are and as
the published cadaver tests were; ``--model planar`` is the earlier sagittal model struck
from behind, kept as a labelled comparison. The results are the open model's, not MADYMO's,
and are not validated (docs/open-multibody.md).
"""

from __future__ import annotations

import json
import math

from pedthrow.cli.common import UsageError
from pedthrow.files import SYMLINKS, check_outputs, write_all

OUTPUT_HELP = (
    "an existing regular file is replaced whole (written beside it, then renamed), a folder, "
    f"device or FIFO refused; a symbolic link is {SYMLINKS}"
)

DEFAULT_GRID = {
    "fronts": ("SUV", "average", "OneBox", "low-sedan"),
    "pedestrians": ("male50", "child6", "female5", "male95"),
    "speeds_kmh": (20.0, 30.0, 40.0, 50.0, 60.0),
}
CONVERGENCE_STEPS_S = (4e-4, 2e-4, 1e-4, 5e-5)  # --convergence: the steps of the table


def register(sub) -> None:
    p = sub.add_parser(
        "simulate", help="open multibody model (MuJoCo): one case, or a grid into a CSV"
    )
    p.add_argument(
        "--vehicle",
        metavar="NAME",
        help="front of data/multibody/fronts.csv (or its preset's name: sedan = low-sedan)",
    )
    p.add_argument(
        "--pedestrian", metavar="NAME", help="pedestrian of data/multibody/pedestrians.csv"
    )
    p.add_argument("--speed-kmh", type=float, metavar="V", help="vehicle speed [km/h], 5-80")
    p.add_argument(
        "--model",
        choices=("3d", "planar"),
        default="3d",
        help="3d: struck side-on (default); planar: struck from behind (the comparison)",
    )
    p.add_argument(
        "--side",
        choices=("left", "right"),
        default="left",
        help="3-D model: the pedestrian's side facing the vehicle (default left)",
    )
    p.add_argument(
        "--timestep",
        type=float,
        metavar="S",
        help="integration step [s] (default: 2e-4, shorter at high speed for the 3-D model)",
    )
    p.add_argument("--json", action="store_true", help="print one JSON object (SI units)")
    p.add_argument(
        "--frames",
        metavar="CSV",
        help="single case: also write body positions every 0.05 s (" + OUTPUT_HELP + ")",
    )
    p.add_argument(
        "--convergence",
        metavar="CSV",
        help="single case: run it at steps "
        + ", ".join(f"{t:g}" for t in CONVERGENCE_STEPS_S)
        + " s and write the timestep-convergence table ("
        + OUTPUT_HELP
        + ")",
    )
    p.add_argument(
        "--calibration",
        metavar="CSV",
        help="scan the sedan-like front's stiffness and damping (x0.25 to x4) for sedan / 50th "
        "male / 40 km/h and write the head strikes (the calibration attempt on Forman et al. "
        "2015; " + OUTPUT_HELP + ")",
    )
    g = p.add_argument_group("grid")
    g.add_argument(
        "--grid",
        metavar="CSV",
        help="run the grid (fronts x pedestrians x speeds) and write the run table to CSV; "
        "with --details and --sensitivity, every file is written at the end or none is ("
        + OUTPUT_HELP
        + ")",
    )
    g.add_argument("--fronts", metavar="A,B", help="grid fronts (default: all four)")
    g.add_argument("--pedestrians", metavar="A,B", help="grid pedestrians (default: all four)")
    g.add_argument(
        "--speeds-kmh",
        metavar="V,W",
        help="grid speeds (default: "
        + ",".join(f"{v:g}" for v in DEFAULT_GRID["speeds_kmh"])
        + ")",
    )
    g.add_argument("--details", metavar="CSV", help="also write the per-run bookkeeping CSV")
    g.add_argument(
        "--sensitivity",
        metavar="CSV",
        help="also run SUV/male50/40 km/h with other front stiffness and ground friction",
    )
    g.add_argument("--workers", type=int, metavar="N", help="local processes (default: cores)")
    g.add_argument(
        "--scheduler",
        metavar="ADDRESS",
        help="run on a Dask distributed scheduler instead (tcp://host:8786; refused if it does "
        "not answer within 5 s)",
    )
    p.set_defaults(func=run)


SCHEDULER_TIMEOUT = 5.0  # s: how long --scheduler may take to answer before the refusal


def connect(address: str):
    """A Dask ``Client`` on ``address``, or a one-line refusal within SCHEDULER_TIMEOUT s."""
    try:
        from distributed import Client
    except ImportError:  # pragma: no cover - the multibody extra is in the lock
        raise UsageError(
            "pedthrow: error: --scheduler needs the multibody extra (dask distributed)"
        ) from None
    import logging

    quiet = logging.getLogger("distributed")
    level = quiet.level
    quiet.setLevel(logging.CRITICAL)  # the refusal below is the one line
    try:
        return Client(address, timeout=SCHEDULER_TIMEOUT, set_as_default=False)
    except (OSError, TimeoutError, ValueError, TypeError) as exc:
        why = str(exc).splitlines()[0] if str(exc) else type(exc).__name__
        raise UsageError(
            f"pedthrow: error: --scheduler {address}: no Dask scheduler answered within "
            f"{SCHEDULER_TIMEOUT:g} s ({why})"
        ) from None
    finally:
        quiet.setLevel(level)


def _names(text, default, known, option):
    names = tuple(t.strip() for t in text.split(",")) if text else default
    for n in names:
        if n not in known:
            raise UsageError(f"pedthrow: error: {option}={n!r} is not one of {', '.join(known)}")
    return names


def _speeds(text):
    try:
        speeds = tuple(float(t) for t in text.split(",")) if text else DEFAULT_GRID["speeds_kmh"]
    except ValueError:
        raise UsageError(
            f"pedthrow: error: --speeds-kmh={text!r} is not a list of numbers"
        ) from None
    for v in speeds:
        _check_speed(v, "--speeds-kmh")
    return speeds


def _check_speed(v, option):
    if not (math.isfinite(v) and 5 <= v <= 80):
        raise UsageError(
            f"pedthrow: error: {option}={v:g} is outside the allowed range [5, 80] km/h"
        )


def _check_timestep(dt):
    if dt is not None and not (math.isfinite(dt) and 5e-5 <= dt <= 2e-3):
        raise UsageError(
            f"pedthrow: error: --timestep={dt:g} is outside the allowed range [5e-05, 0.002] s"
        )


def run(args) -> int:
    _check_timestep(args.timestep)
    outputs = {o: getattr(args, o[2:]) for o in ("--grid", "--details", "--sensitivity")}
    outputs["--frames"] = args.frames
    outputs["--convergence"] = args.convergence
    outputs["--calibration"] = args.calibration
    model = {"model": args.model, "side": args.side}
    check_outputs(outputs)  # before any simulation runs
    if args.grid:
        return _run_grid(args, model)
    if args.calibration:
        return _run_calibration(args, model)
    return _run_case(args, model)


def _run_grid(args, model) -> int:
    """``--grid``: the grid on processes or a Dask scheduler; every file written at the end."""
    from pedthrow.multibody.anthropometry import pedestrian_names
    from pedthrow.multibody.fronts import front_names
    from pedthrow.multibody.grid import cases, details_table, run_grid, run_table, write_csv

    fronts = _names(args.fronts, DEFAULT_GRID["fronts"], front_names(), "--fronts")
    peds = _names(
        args.pedestrians, DEFAULT_GRID["pedestrians"], pedestrian_names(), "--pedestrians"
    )
    if args.workers is not None and args.workers < 1:
        raise UsageError(f"pedthrow: error: --workers={args.workers} must be at least 1")
    speeds = _speeds(args.speeds_kmh)
    client = connect(args.scheduler) if args.scheduler else None
    try:
        results = run_grid(
            [(*c, model) for c in cases(fronts, peds, speeds)],
            workers=args.workers,
            scheduler=client,
            timestep=args.timestep,
        )
        # every file is written at the end, all or none (pedthrow.files.write_all)
        tables = {args.grid: run_table(results)}
        if args.details:
            tables[args.details] = details_table(results)
        if args.sensitivity:
            from pedthrow.multibody.grid import sensitivity_table

            tables[args.sensitivity] = sensitivity_table(
                workers=args.workers, scheduler=client, timestep=args.timestep, **model
            )
    finally:
        if client is not None:
            client.close()
    write_all({path: (lambda tmp, df=df: write_csv(df, tmp)) for path, df in tables.items()})
    n = len(results)
    print(f"{n} open-model run{'' if n == 1 else 's'} written to {args.grid}")
    return 0


def _run_calibration(args, model) -> int:
    """``--calibration``: the front-stiffness scan (the calibration attempt)."""
    from pedthrow.multibody.calibration import stiffness_scan
    from pedthrow.multibody.grid import write_csv

    table = stiffness_scan(workers=args.workers, **model)
    header = (
        "# Calibration attempt of the open model (pedthrow.multibody.calibration): head strike "
        "of low-sedan / male50 / 40 km/h against the factor on every front part's stiffness "
        "and damping; the OPEN MODEL's, not MADYMO's.",
        "# Written by `make simulate`; runs cut at 0.5 s (the head strikes before). Compared "
        "with Forman et al. (2015, SECONDARY) in notebook 07.",
    )
    write_all({args.calibration: lambda tmp: write_csv(table, tmp, header)})
    print(f"stiffness scan ({len(table)} runs) written to {args.calibration}")
    return 0


def _run_case(args, model) -> int:
    """One case: its convergence table (``--convergence``), or the run (``--frames``,
    ``--json`` or text)."""
    from pedthrow.multibody.anthropometry import pedestrian_names
    from pedthrow.multibody.fronts import front_names, resolve_front_name

    for opt, value in (
        ("--vehicle", args.vehicle),
        ("--pedestrian", args.pedestrian),
        ("--speed-kmh", args.speed_kmh),
    ):
        if value is None:
            raise UsageError(f"pedthrow: error: {opt} is required (or --grid CSV)")
    for opt, name, known in (  # one name each, not a list: "" and "SUV,OneBox" are refused
        ("--vehicle", resolve_front_name(args.vehicle), front_names()),
        ("--pedestrian", args.pedestrian, pedestrian_names()),
    ):
        if name not in known:
            raise UsageError(f"pedthrow: error: {opt}={name!r} is not one of {', '.join(known)}")
    _check_speed(args.speed_kmh, "--speed-kmh")
    from pedthrow.multibody.run import as_json, simulate

    if args.convergence:
        from pedthrow.multibody.convergence import timestep_convergence
        from pedthrow.multibody.grid import write_csv

        table = timestep_convergence(
            (args.vehicle, args.pedestrian, args.speed_kmh), CONVERGENCE_STEPS_S, **model
        )
        header = (
            "# Timestep convergence of one open-model run (pedthrow.multibody.convergence), the "
            f"OPEN MODEL's own numerical check ({args.model} model): not MADYMO, not validated.",
            "# Written by `make simulate`; *_minus_finest: the measure less its value at the "
            "finest step (SI units: m/s, deg, s, m).",
        )
        write_all({args.convergence: lambda tmp: write_csv(table, tmp, header)})
        print(f"timestep convergence ({len(table)} steps) written to {args.convergence}")
        return 0
    r = simulate(
        args.vehicle,
        args.pedestrian,
        args.speed_kmh,
        timestep=args.timestep,
        frames_every=0.05 if args.frames else None,
        **model,
    )
    if args.frames:
        _write_frames(r, args.frames)
    if args.json:
        print(as_json(r))
        return 0
    _print_case(r, json.loads(as_json(r)))
    return 0


def _write_frames(r, path) -> None:
    from pedthrow.multibody.grid import frames_table, write_csv

    header = (
        "# Body positions of one open-model run, not MADYMO's nor Brach (2016)'s "
        f"({r.vehicle} / {r.pedestrian} / {r.speed_kmh:g} km/h; {r.model} model; "
        f"MuJoCo {r.mujoco_version}; "
        f"settings {r.settings_digest}), "
        "every 0.05 s from the vehicle's release.",
        "# Written by `make simulate`; x0,z0 and x1,z1: the geom's two ends (m, world "
        "frame; the 3-D model's side view, y not kept); r: radius or half-thickness (m). "
        "The open model's, not validated.",
    )
    table = frames_table(r)
    write_all({path: lambda tmp: write_csv(table, tmp, header)})


def _print_case(r, d: dict) -> None:
    """The run as text: what ran, the measures with their units, the head strike, the flags."""
    print(
        f"Open multibody model (MuJoCo {r.mujoco_version}; not MADYMO, not validated), "
        + (f"3-D, struck on the {r.struck_side}" if r.model == "3d" else "planar, from behind")
        + f": {r.vehicle} / {r.pedestrian} / {r.speed_kmh:g} km/h (step {r.timestep:g} s)"
    )
    rows = (
        ("launch speed (primary separation)", "launch_speed", "m/s"),
        ("launch angle", "launch_angle_deg", "deg"),
        ("throw distance", "throw_distance", "m"),
        ("vehicle speed at separation", "vehicle_speed_at_separation", "m/s"),
        ("contact time", "contact_time", "s"),
        ("cg height at separation (launch height h)", "launch_height", "m"),
        ("cg travel to separation (x_L)", "launch_position", "m"),
        ("head impact time (from first contact)", "head_impact_time", "s"),
        ("head wrap-around distance (WAD)", "head_wad", "m"),
        ("head impact speed relative to the vehicle", "head_impact_speed", "m/s"),
        ("vehicle travel during contact", "contact_distance", "m"),
        ("launch speed (last contact before landing)", "alt_launch_speed", "m/s"),
        ("launch angle (last contact before landing)", "alt_launch_angle_deg", "deg"),
        ("vehicle momentum loss", "vehicle_momentum_loss", "N s"),
        ("braking impulse", "braking_impulse", "N s"),
        ("pedestrian momentum at separation", "pedestrian_momentum", "N s"),
        ("ground impulse on pedestrian", "ground_impulse", "N s"),
        ("momentum residual", "momentum_residual", "N s"),
    )
    for label, key, unit in rows:
        v = d[key]
        print(f"  {label:<44}{'n/a' if v is None else f'{v:10.3f}':>10}  {unit}")
    print(f"  head strikes: {r.head_impact_part or 'n/a'}")
    print(f"  flags: {', '.join(r.flags) or 'none'}")
