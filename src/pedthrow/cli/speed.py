"""``pedthrow speed``: impact speed from a measured throw distance (Monte Carlo)."""

from __future__ import annotations

import math
import warnings

import numpy as np

from ..sheet import VEHICLE_DECEL_ROWS
from .common import (
    add_case_options,
    add_vehicle_convention_option,
    check_speed_inputs,
    distribution,
    dump_json,
    nonnegative_int,
    resolve,
)


def register(sub) -> None:
    p = sub.add_parser(
        "speed", help="impact speed from a measured throw distance, with an uncertainty range"
    )
    p.add_argument(
        "--throw-distance",
        type=distribution,
        required=True,
        metavar="M|LOW:HIGH|...",
        help="measured throw distance [m], optionally with its uncertainty",
    )
    p.add_argument(
        "--launch-angle",
        type=distribution,
        metavar="DEG|LOW:HIGH|...",
        help="measured launch angle [deg]: sets μ = tan(γ - θ)",
    )
    p.add_argument(
        "--vehicle-travel",
        type=float,
        metavar="M",
        help="measured vehicle travel from first contact to rest [m]",
    )
    p.add_argument(
        "--vehicle-travel-tolerance",
        type=float,
        default=0.5,
        metavar="M",
        help="accepted difference from --vehicle-travel [m] (default 0.5)",
    )
    p.add_argument(
        "--samples",
        type=nonnegative_int,
        default=100_000,
        metavar="N",
        help="Monte Carlo samples (default 100000)",
    )
    p.add_argument(
        "--seed", type=nonnegative_int, default=0, metavar="S", help="random seed (default 0)"
    )
    add_case_options(p, skip=("speed_kmh",), uncertain=True)
    add_vehicle_convention_option(p)  # used with --vehicle-travel
    p.set_defaults(func=run)


def run(args) -> int:
    from ..reconstruct import RANGES, SPEED_BOUNDS, reconstruct, sensitivity

    not_needed = ("speed_kmh",) + (("impulse_ratio",) if args.launch_angle is not None else ())
    case = resolve(args, not_needed=not_needed, need_vehicle_decel=args.vehicle_travel is not None)
    kw = case.model_kwargs()
    if args.launch_angle is not None:
        kw["launch_angle"] = args.launch_angle.scaled(math.pi / 180)
        kw.setdefault("impulse_ratio", 0.0)  # replaced per sample by tan(γ - θ)
    omit = () if case.has_vehicle_decel else VEHICLE_DECEL_ROWS
    check_speed_inputs(kw, SPEED_BOUNDS, omit)
    with np.errstate(all="ignore"):  # overflow refused above; a formula's is shown as such
        result = reconstruct(
            args.throw_distance,
            **kw,
            vehicle_travel=args.vehicle_travel,
            vehicle_travel_tolerance=args.vehicle_travel_tolerance,
            vehicle_convention=args.vehicle_convention,
            samples=args.samples,
            seed=args.seed,
        )
    # A stand-in a_2 (not given, not needed) is not an input to show.
    inputs = {k: d for k, d in result.inputs.items() if k != "vehicle_decel" or not omit}
    solved = bool(result.valid.any())
    if args.json:
        out = result.as_dict()
        out["inputs"] = {k: v for k, v in out["inputs"].items() if k in inputs}
        if not solved:  # no sample has a solution: the percentiles do not exist
            out.update({k: None for k in out if k.startswith("speed_kmh_p")})
        out["formulas"] = {
            k: (v if not isinstance(v, float) or math.isfinite(v) else None)
            for k, v in out["formulas"].items()
        }
        print(dump_json(out))
        return 0
    p = result.percentiles
    print("Impact speed from throw distance (enhanced Han-Brach model, Monte Carlo)")
    for name, d in inputs.items():
        if name in ("impact_angle", "launch_angle"):
            d, unit = d.scaled(180 / math.pi), "deg"
        else:
            unit = RANGES[name][4]
        print(f"  {name:<18} {d.describe(unit)}")
    if omit:
        print("  vehicle_decel      not given (not needed: x_L = 0 and no --vehicle-travel)")
    print(
        f"  samples {result.samples}, seed {result.seed}; without a physical solution: "
        f"{result.samples_without_solution}"
    )
    for reason, count in result.reasons.items():
        print(f"    {count:>8}  {reason}")
    if solved:
        print(f"  speed, km/h: 5th {p[5]:.1f}   median {p[50]:.1f}   95th {p[95]:.1f}")
    else:
        print("  speed, km/h: none (no sample has a physical solution; reasons above)")
    f = result.formulas
    searle = (f["searle_min_kmh"], f["searle_max_kmh"])
    friction = f["searle_friction"]
    print(
        f"  Type I, same throw distance: Toor-Araszewski {_kmh(f['toor_araszewski_kmh'])}; "
        + (
            f"Searle {_num(searle[0], 1)} to {_kmh(searle[1])} "
            if all(math.isfinite(x) for x in searle)
            else "Searle too large to compute "
        )
        + f"(friction {_num(friction[0], 2)} to {_num(friction[1], 2)})"
    )
    if result.draws and result.valid.sum() > 2:
        print(
            "  sensitivity (speed with each input at its 5th / 95th percentile, others at median):"
        )
        with warnings.catch_warnings():  # a constant input has no rank correlation (NaN, unused)
            warnings.simplefilter("ignore", RuntimeWarning)
            table = sensitivity(result)
        for r in table.itertuples():
            if math.isfinite(r.swing_kmh):
                print(
                    f"    {r.input:<18} {r.speed_kmh_at_low:7.1f} {r.speed_kmh_at_high:7.1f}  "
                    f"swing {r.swing_kmh:5.1f} km/h"
                )
            else:
                print(f"    {r.input:<18} no solution at its 5th or 95th percentile")
    return 0


def _num(value: float, decimals: int) -> str:
    """Fixed decimals for ordinary magnitudes, three significant digits for extreme ones."""
    return f"{value:.{decimals}f}" if abs(value) < 1e7 else f"{value:.3g}"


def _kmh(value: float) -> str:
    return f"{_num(value, 1)} km/h" if math.isfinite(value) else "too large to compute"
