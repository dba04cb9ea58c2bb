"""``pedthrow fit``: fit e, f_pc and f_p to a multibody launch speed, angle and throw distance."""

from __future__ import annotations

import json

from .common import add_case_options, resolve_case
from .scene import (
    NOT_COVERED_HELP,
    add_scene_options,
    apply_scene,
    case_checks,
    prepare_scene,
)

FITTED = ("restitution", "impulse_ratio", "ground_drag")


def register(sub) -> None:
    p = sub.add_parser(
        "fit",
        help="fit e, f_pc and f_p to a multibody launch speed, angle and throw distance",
        description="Fit e, f_pc and f_p to a multibody launch speed, angle and throw distance. "
        + NOT_COVERED_HELP,
    )
    p.add_argument(
        "--launch-speed",
        type=float,
        required=True,
        metavar="V",
        help="multibody launch speed [m/s]",
    )
    p.add_argument(
        "--launch-angle",
        type=float,
        required=True,
        metavar="DEG",
        help="multibody launch angle [deg]",
    )
    p.add_argument(
        "--throw-distance",
        type=float,
        required=True,
        metavar="M",
        help="multibody throw distance [m]",
    )
    add_case_options(p, skip=FITTED)
    add_scene_options(p, grade=False)
    p.set_defaults(func=run)


def run(args) -> int:
    from ..data import round_printed
    from ..fit import fit_throw

    prepare_scene(args)
    kw = {k: v for k, v in resolve_case(args, not_needed=FITTED).items() if k not in FITTED}
    kw = apply_scene(args, kw)
    fit = fit_throw(args.launch_speed, args.launch_angle, args.throw_distance, **kw)
    fitted = {k: getattr(fit, k) for k in FITTED}
    checks = case_checks(
        args,
        {**kw, **fitted},
        critical_impulse_ratio=fit.critical_impulse_ratio,
        target_launch_angle_deg=args.launch_angle,
    )
    if args.json:
        print(json.dumps({**fit.as_dict(), **checks}, indent=2))
        return 0
    print("Least-squares fit of the enhanced Han-Brach model to a multibody result")
    print(f"  e    = {round_printed(fit.restitution, 3)}   (bounds [0, 1])")
    print(
        f"  f_pc = {round_printed(fit.impulse_ratio, 3)}   (impulse ratio μ; critical "
        f"{round_printed(fit.critical_impulse_ratio, 3)}, "
        f"{'at or below' if fit.below_critical else 'ABOVE'} critical)"
    )
    print(f"  f_p  = {round_printed(fit.ground_drag, 3)}")
    print("                    target     model  residual")
    for name, unit, t, m, r in zip(
        ("launch speed", "launch angle", "throw distance"),
        ("m/s", "deg", "m"),
        fit.targets,
        (fit.launch_speed, fit.launch_angle_deg, fit.throw_distance),
        fit.residuals,
        strict=True,
    ):
        print(f"  {name:<15}{t:9.2f} {m:9.2f} {r:+9.3f}  {unit}")
    print(
        f"  residual sum of squares {fit.residual_ssq:.3g}; "
        f"{'exact match' if fit.exact else 'not an exact match'}"
        + (f"; active bounds: {', '.join(fit.active_bounds)}" if fit.active_bounds else "")
    )
    return 0
