"""``pedthrow fit``: fit e, f_pc and f_p to a multibody launch speed, angle and throw distance,
or to every run of a table (``--csv``)."""

from __future__ import annotations

import json
import math
import sys

import numpy as np

from pedthrow.cli.common import UsageError, add_case_options, dump_json, resolve_case, run_fit
from pedthrow.cli.scene import (
    NOT_COVERED_HELP,
    add_scene_options,
    apply_scene,
    case_checks,
    prepare_scene,
)
from pedthrow.data import round_significant_each
from pedthrow.files import SYMLINKS, check_outputs, write_all

FITTED = ("restitution", "impulse_ratio", "ground_drag")
JSON_DECIMALS = 10  # decimal places of the numbers of `fit --csv --json`
INEXACT_DIGITS = 6
"""Significant digits of every number of a row whose fit is not exact (``exact`` False), in
``fit --csv``'s CSV and JSON. Its optimum is a least-squares compromise in a flat valley, found
only to about 1e-9 of a value (two OpenBLAS kernels moved it in the 9th and 10th digits); an
exact row keeps the table's 10 digits."""


def _to_accuracy(table):
    """``table`` with each number of an inexact row rounded to :data:`INEXACT_DIGITS`
    significant digits, and each residual (``residual_X``) to those of the model's value it
    is the residual of (``model_X``): a residual of 1e-11 m on a 7 m throw is round-off, 0.
    Exact rows, text and missing values are as they were; no ``-0.0``."""
    out = table.copy()
    if "exact" not in out.columns:
        return out
    inexact = ~out["exact"].to_numpy(dtype=bool)  # fit_table's exact: bool, never missing
    if not inexact.any():
        return out
    for name in out.columns:
        v = out[name].to_numpy()
        if v.dtype.kind != "f":
            continue
        model = "model_" + name.removeprefix("residual_")
        scale = out[model] if name.startswith("residual_") and model in out.columns else None
        out[name] = np.where(inexact, round_significant_each(v, INEXACT_DIGITS, scale), v)
    return out


TARGET_OPTIONS = ("--launch-speed", "--launch-angle", "--throw-distance")


def register(sub) -> None:
    p = sub.add_parser(
        "fit",
        help="fit e, f_pc and f_p to a multibody launch speed, angle and throw distance, "
        "or to every run of a table (--csv)",
        description="Fit e, f_pc and f_p to a multibody launch speed, angle and throw distance, "
        "or to every run of a table (--csv). " + NOT_COVERED_HELP,
    )
    p.add_argument(
        "--launch-speed-mps",
        "--launch-speed",
        dest="launch_speed",
        type=float,
        metavar="V",
        help="multibody launch speed [m/s]",
    )
    p.add_argument(
        "--launch-angle-deg",
        "--launch-angle",
        dest="launch_angle",
        type=float,
        metavar="DEG",
        help="multibody launch angle [deg]",
    )
    p.add_argument("--throw-distance", type=float, metavar="M", help="multibody throw distance [m]")
    w = p.add_argument_group(
        "weights (each residual divided by its standard deviation; default 1 m/s, 1 deg, 1 m)"
    )
    w.add_argument(
        "--sigma",
        type=float,
        nargs=3,
        metavar=("SD_V", "SD_DEG", "SD_M"),
        help="standard deviations of launch speed [m/s], launch angle [deg], throw distance "
        "[m]; 1 57.29578 1 is the angle residual in radians",
    )
    w.add_argument("--sd-launch-speed", type=float, metavar="SD", help="[m/s]")
    w.add_argument("--sd-launch-angle", type=float, metavar="SD", help="[deg]")
    w.add_argument("--sd-throw-distance", type=float, metavar="SD", help="[m]")
    t = p.add_argument_group("a table of runs (schema: data/README.md)")
    t.add_argument(
        "--csv", metavar="FILE", help="fit every row of this run table; the case options are unused"
    )
    t.add_argument(
        "--out",
        metavar="FILE",
        help="write the fitted table here (default stdout): a new file, or an existing "
        "regular file replaced whole (written beside it, then renamed); a folder, device, "
        f"FIFO or the --csv table itself is refused; a symbolic link is {SYMLINKS}",
    )
    t.add_argument(
        "--assume-vehicle-decel",
        type=float,
        default=0.8,
        metavar="G",
        help="a_2 [g] for rows whose vehicle neither states nor presets it (default 0.8, the "
        "SUV sheet's; it sets f_c only where x_L > 0)",
    )
    t.add_argument(
        "--assume-contact-distance",
        type=float,
        default=0.0,
        metavar="M",
        help="x_L [m] for rows without contact_distance_m, contact_time_s or a preset "
        "(default 0: no braking impulse during contact)",
    )
    add_case_options(p, skip=FITTED)
    add_scene_options(p, grade=False)
    p.set_defaults(func=run)


def _sd(args):
    from pedthrow.analysis.runs import SD_HIGH, SD_LOW, readable

    sd = list(args.sigma) if args.sigma else [None, None, None]
    for i, name in enumerate(("sd_launch_speed", "sd_launch_angle", "sd_throw_distance")):
        v = getattr(args, name)
        if v is not None:
            sd[i] = v
    for opt, v in zip(
        ("--sd-launch-speed", "--sd-launch-angle", "--sd-throw-distance"), sd, strict=True
    ):
        if v is not None and not (math.isfinite(v) and SD_LOW <= v <= SD_HIGH):
            raise UsageError(
                f"pedthrow: error: {opt}={readable(v)} is outside the allowed range "
                f"[{readable(SD_LOW)}, {readable(SD_HIGH)}] (a standard deviation; only the "
                "ratios of the three matter)"
            )
    return None if all(v is None for v in sd) else tuple(sd)


def _write(write, out: str | None) -> None:
    """``write(stream)`` to stdout, or to ``out`` atomically (:mod:`pedthrow.files`)."""
    if not out:
        write(sys.stdout)
        return

    def to_file(tmp):
        with open(tmp, "w", encoding="utf-8", newline="") as fh:
            write(fh)

    write_all({out: to_file})


def run_table(args) -> int:
    from pedthrow.analysis.fit import fit_table
    from pedthrow.analysis.runs import RunTableError, read_runs, write_table_csv

    if args.assume_vehicle_decel < 0 or args.assume_contact_distance < 0:
        raise UsageError("pedthrow: error: --assume-* values must be >= 0")
    check_outputs({"--out": args.out}, inputs=[args.csv])  # before any work
    try:
        runs = read_runs(args.csv)
        with np.errstate(all="ignore"):  # a row the model cannot carry is reported in status
            table = fit_table(
                runs,
                defaults={
                    "vehicle_decel_g": args.assume_vehicle_decel,
                    "contact_distance_m": args.assume_contact_distance,
                },
            )
    except RunTableError as exc:
        raise UsageError(f"pedthrow: error: {exc}") from None
    table = _to_accuracy(table)
    if args.json:
        # rounded to the 10 decimals the JSON carries, then + 0.0: a residual of round-off
        # (-3e-12) would otherwise be written as -0.0, its sign set by the processor
        shown = table.apply(lambda c: c.round(JSON_DECIMALS) + 0.0 if c.dtype.kind == "f" else c)
        records = json.loads(shown.to_json(orient="records", double_precision=JSON_DECIMALS))
        text = json.dumps(
            {"source": args.csv, "comments": runs.attrs.get("comments", []), "runs": records},
            indent=2,
            ensure_ascii=False,
            allow_nan=False,
        )
        _write(lambda fh: fh.write(text + "\n"), args.out)
    else:
        _write(lambda fh: write_table_csv(table, fh), args.out)
    n_fit = int((table.status == "fitted").sum())
    if args.out:
        print(f"pedthrow fit: {n_fit} of {len(table)} runs fitted; table written to {args.out}")
    return 0


def run(args) -> int:
    from pedthrow.analysis.fit import PARAMETERS, TARGET_NAMES
    from pedthrow.data import round_printed

    if args.csv:
        given = [o for o in TARGET_OPTIONS if getattr(args, o[2:].replace("-", "_")) is not None]
        if given:
            raise UsageError(f"pedthrow: error: {given[0]} and --csv exclude each other")
        return run_table(args)
    for opt in TARGET_OPTIONS:
        if getattr(args, opt[2:].replace("-", "_")) is None:
            raise UsageError(f"pedthrow: error: {opt} is required (or --csv FILE)")
    if args.out:
        raise UsageError("pedthrow: error: --out needs --csv")
    sd = _sd(args)
    prepare_scene(args)
    kw = {k: v for k, v in resolve_case(args, not_needed=FITTED).items() if k not in FITTED}
    kw = apply_scene(args, kw)
    fit = run_fit(args.launch_speed, args.launch_angle, args.throw_distance, kw, sd=sd)
    fitted = {k: getattr(fit, k) for k in FITTED}
    checks = case_checks(
        args,
        {**kw, **fitted},
        critical_impulse_ratio=fit.critical_impulse_ratio,
        target_launch_angle_deg=args.launch_angle,
    )
    if args.json:
        print(dump_json({**fit.as_dict(), **checks}))
        return 0
    weighted = "unweighted" if sd is None else "weighted"
    print(f"Least-squares fit ({weighted}) of the enhanced Han-Brach model to a multibody result")
    print(f"  e    = {round_printed(fit.restitution, 3)}   (bounds [0, 1])")
    print(
        f"  f_pc = {round_printed(fit.impulse_ratio, 3)}   (impulse ratio μ; critical "
        f"{round_printed(fit.critical_impulse_ratio, 3)}, "
        f"{'at or below' if fit.below_critical else 'ABOVE'} critical)"
    )
    print(f"  f_p  = {round_printed(fit.ground_drag, 3)}")
    print("                    target     model  residual        sd")
    for name, unit, t, m, r, s in zip(
        ("launch speed", "launch angle", "throw distance"),
        ("m/s", "deg", "m"),
        fit.targets,
        (fit.launch_speed, fit.launch_angle_deg, fit.throw_distance),
        fit.residuals,
        fit.sd,
        strict=True,
    ):
        # rounded before its sign is printed: a residual below 0.0005 is a zero, not "-0.000"
        # (the sign of a round-off residual depends on the processor)
        print(f"  {name:<15}{t:9.2f} {m:9.2f} {round(r, 3) + 0.0:+9.3f} {s:9.4g}  {unit}")
    print(
        f"  residual sum of squares {fit.residual_ssq:.3g}; "
        f"{'exact match' if fit.exact else 'not an exact match'}"
        + (f"; active bounds: {', '.join(fit.active_bounds)}" if fit.active_bounds else "")
    )
    cf = fit.closed_form
    print(
        "  closed-form inversion (exact, bounds ignored): "
        + ", ".join(
            f"{name} = {value:.4g}" if np.isfinite(value) else f"{name} not determined"
            for name, value in (
                ("e", cf.restitution),
                ("μ", cf.impulse_ratio),
                ("f_p", cf.ground_drag),
            )
        )
        + ("" if cf.inside else "; outside the model: " + "; ".join(cf.reasons))
    )
    if not np.isfinite(fit.sensitivity).all():
        print(
            "  sensitivity d(parameter)/d(target): not defined (the targets do not determine "
            "every parameter at this fit, e.g. no slide leaves f_p free)"
        )
        return 0
    print("  sensitivity d(parameter)/d(target):  per m/s    per deg      per m")
    for i, p in enumerate(PARAMETERS):
        cells = " ".join(f"{fit.sensitivity[i, j]:+10.4g}" for j in range(len(TARGET_NAMES)))
        print(f"    {p:<34}{cells}")
    return 0
