"""``pedthrow speed``: impact speed from a measured throw distance (Monte Carlo)."""

from __future__ import annotations

import json
import math

from .common import add_case_options, add_vehicle_convention_option, distribution, resolve_case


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
        type=int,
        default=100_000,
        metavar="N",
        help="Monte Carlo samples (default 100000)",
    )
    p.add_argument("--seed", type=int, default=0, metavar="S", help="random seed (default 0)")
    add_case_options(p, skip=("speed_kmh",), uncertain=True)
    add_vehicle_convention_option(p)  # used with --vehicle-travel
    p.set_defaults(func=run)


def run(args) -> int:
    from ..reconstruct import RANGES, reconstruct, sensitivity

    not_needed = ("speed_kmh",) + (("impulse_ratio",) if args.launch_angle is not None else ())
    kw = resolve_case(args, not_needed=not_needed)
    if args.launch_angle is not None:
        kw["launch_angle"] = args.launch_angle.scaled(math.pi / 180)
        kw.setdefault("impulse_ratio", 0.0)  # replaced per sample by tan(γ - θ)
    result = reconstruct(
        args.throw_distance,
        **kw,
        vehicle_travel=args.vehicle_travel,
        vehicle_travel_tolerance=args.vehicle_travel_tolerance,
        vehicle_convention=args.vehicle_convention,
        samples=args.samples,
        seed=args.seed,
    )
    if args.json:
        print(json.dumps(result.as_dict(), indent=2))
        return 0
    p = result.percentiles
    print("Impact speed from throw distance (enhanced Han-Brach model, Monte Carlo)")
    for name, d in result.inputs.items():
        if name in ("impact_angle", "launch_angle"):
            d, unit = d.scaled(180 / math.pi), "deg"
        else:
            unit = RANGES[name][4]
        print(f"  {name:<18} {d.describe(unit)}")
    print(
        f"  samples {result.samples}, seed {result.seed}; without a physical solution: "
        f"{result.samples_without_solution}"
    )
    for reason, count in result.reasons.items():
        print(f"    {count:>8}  {reason}")
    print(
        f"  speed, km/h: 5th {p.get(5, float('nan')):.1f}   median {p.get(50, float('nan')):.1f}"
        f"   95th {p.get(95, float('nan')):.1f}"
    )
    f = result.formulas
    print(
        f"  Type I, same throw distance: Toor-Araszewski {f['toor_araszewski_kmh']:.1f} km/h; "
        f"Searle {f['searle_min_kmh']:.1f} to {f['searle_max_kmh']:.1f} km/h "
        f"(friction {f['searle_friction'][0]:.2f} to {f['searle_friction'][1]:.2f})"
    )
    if result.draws and result.valid.sum() > 2:
        print(
            "  sensitivity (speed with each input at its 5th / 95th percentile, others at median):"
        )
        for r in sensitivity(result).itertuples():
            print(
                f"    {r.input:<18} {r.speed_kmh_at_low:7.1f} {r.speed_kmh_at_high:7.1f}  "
                f"swing {r.swing_kmh:5.1f} km/h"
            )
    return 0
