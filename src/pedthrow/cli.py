"""Command line: ``pedthrow case | fit | speed | toor`` (also ``python -m pedthrow``).

Bad input exits with status 2 and one line on stderr naming the option and its
allowed range; no traceback.
"""

from __future__ import annotations

import argparse
import json
import math
import sys
from collections.abc import Sequence

from . import __version__
from ._validate import ParameterError, check
from .data import PresetError, pedestrian, sheet, vehicle
from .formulas import toor_araszewski_distance, toor_araszewski_speed
from .sheet import inputs_from_sheet, outputs, sheet_values
from .throw import throw

__all__ = ["main"]

KMH = 3.6  # km/h per m/s

# Model parameter -> CLI option, for error messages.
OPTION_OF = {
    "vehicle_speed": "--speed-kmh",
    "vehicle_mass": "--vehicle-mass",
    "pedestrian_mass": "--pedestrian-mass",
    "impact_angle": "--bonnet-angle",
    "restitution": "--restitution",
    "impulse_ratio": "--impulse-ratio",
    "ground_drag": "--ground-drag",
    "launch_height": "--launch-height",
    "vehicle_decel": "--vehicle-decel",
    "contact_distance": "--contact-distance",
    "uniform_distance": "--uniform-distance",
    "gravity": "--gravity",
    "throw_distance": "--throw-distance",
    "launch_speed": "--launch-speed",
    "launch_angle_deg": "--launch-angle",
    "braking_impulse": "--vehicle-decel/--contact-distance",
    "launch_angle": "--launch-angle",
    "samples": "--samples",
    "vehicle_travel": "--vehicle-travel",
    "vehicle_travel_tolerance": "--vehicle-travel-tolerance",
}

# (dest, option, preset source, preset column, unit, description)
CASE_OPTIONS = (
    ("speed_kmh", "--speed-kmh", None, None, "km/h", "vehicle speed at first contact"),
    ("vehicle_mass", "--vehicle-mass", "vehicle", "mass_kg", "kg", "vehicle mass m_c"),
    ("pedestrian_mass", "--pedestrian-mass", "pedestrian", "mass_kg", "kg", "pedestrian mass m_p"),
    (
        "bonnet_angle",
        "--bonnet-angle",
        "vehicle",
        "impact_angle_deg",
        "deg",
        "launch-surface angle γ from the vertical (0 = vertical front)",
    ),
    (
        "launch_height",
        "--launch-height",
        "pedestrian",
        "cg_height_m",
        "m",
        "launch height h (pedestrian cg)",
    ),
    ("restitution", "--restitution", None, None, "-", "coefficient of restitution e"),
    ("impulse_ratio", "--impulse-ratio", None, None, "-", "impulse ratio μ = f_pc"),
    ("ground_drag", "--ground-drag", None, None, "-", "pedestrian-ground drag coefficient f_p"),
    (
        "vehicle_decel",
        "--vehicle-decel",
        "vehicle",
        "decel_g",
        "g",
        "vehicle deceleration a_2 (also f_c during contact)",
    ),
    (
        "contact_distance",
        "--contact-distance",
        "vehicle",
        "contact_distance_m",
        "m",
        "vehicle travel during contact x_L",
    ),
    (
        "uniform_distance",
        "--uniform-distance",
        "vehicle",
        "uniform_distance_m",
        "m",
        "vehicle travel at uniform speed s_1",
    ),
)

SHEETS = {"A": "appendix_a", "B": "appendix_b"}


class UsageError(Exception):
    """A bad command line; printed as one line, exit status 2."""


class _Parser(argparse.ArgumentParser):
    def error(self, message: str):  # one line, status 2, no usage block
        raise UsageError(f"{self.prog}: error: {message}")


def _distribution(text: str):
    """argparse type of an uncertain option: V, LOW:HIGH, tri:LOW:MODE:HIGH or normal:MEAN:SD."""
    from .reconstruct import parse_distribution

    try:
        return parse_distribution(text)
    except ValueError as exc:
        raise argparse.ArgumentTypeError(str(exc)) from None


def _add_case_options(
    p: argparse.ArgumentParser, *, skip: Sequence[str] = (), uncertain: bool = False
) -> None:
    g = p.add_argument_group("case (presets from data/; explicit options override them)")
    g.add_argument("--vehicle", metavar="NAME", help="vehicle preset from data/vehicles.csv")
    g.add_argument(
        "--pedestrian", metavar="NAME", help="pedestrian preset from data/pedestrians.csv"
    )
    g.add_argument(
        "--sheet", choices=sorted(SHEETS), help="all inputs of the paper's Appendix A or B"
    )
    kind, metavar = (_distribution, "X|LOW:HIGH|...") if uncertain else (float, "X")
    for dest, opt, _, _, unit, desc in CASE_OPTIONS:
        if dest not in skip:
            g.add_argument(opt, dest=dest, type=kind, metavar=metavar, help=f"{desc} [{unit}]")
    g.add_argument(
        "--gravity",
        type=float,
        default=None,
        metavar="G",
        help="gravitational acceleration [m/s²] (default 9.81)",
    )
    p.add_argument("--json", action="store_true", help="print one JSON object (SI units)")


def _resolve_case(args, *, not_needed: Sequence[str] = ()) -> dict[str, float]:
    """Merge sheet, presets and explicit options into :func:`throw` keyword arguments.

    Later sources win: a ``--sheet`` first, then the presets, then explicit options.
    Options listed in ``not_needed`` may stay unset (e.g. the parameters a fit finds).
    """
    values: dict[str, float | None] = {dest: None for dest, *_ in CASE_OPTIONS}
    values["gravity"] = 9.81
    if args.sheet:
        kw = inputs_from_sheet(sheet(SHEETS[args.sheet]))
        values.update({dest: kw[KWARG_OF[dest]] for dest in KWARG_OF if KWARG_OF[dest] in kw})
        values["speed_kmh"] = kw["vehicle_speed"] * KMH
        values["bonnet_angle"] = math.degrees(kw["impact_angle"])
        values["gravity"] = kw["gravity"]
    presets = {
        "vehicle": vehicle(args.vehicle) if args.vehicle else None,
        "pedestrian": pedestrian(args.pedestrian) if args.pedestrian else None,
    }
    for dest, _, source, column, _, _ in CASE_OPTIONS:
        preset = presets.get(source)
        if preset is not None and preset.get(column) is not None:
            values[dest] = preset.get(column)
        if getattr(args, dest, None) is not None:
            values[dest] = getattr(args, dest)
    if args.gravity is not None:
        values["gravity"] = args.gravity
    for dest, opt, source, column, _, _ in CASE_OPTIONS:
        if values[dest] is not None or dest in not_needed:
            continue
        preset = presets.get(source)
        if preset is not None:
            raise UsageError(
                f"pedthrow: error: {opt} is required: {source} preset {preset.name!r} has no "
                f"{column} (the paper does not print it)"
            )
        raise UsageError(f"pedthrow: error: {opt} is required (or a preset that provides it)")
    kw = {KWARG_OF[d]: values[d] for d in KWARG_OF if values[d] is not None}
    if values["speed_kmh"] is not None:
        check("--speed-kmh", values["speed_kmh"], 0, lower_closed=False, unit="km/h")
        kw["vehicle_speed"] = values["speed_kmh"] / KMH
    angle = values["bonnet_angle"]
    if hasattr(angle, "scaled"):  # an uncertain angle (pedthrow speed), checked by reconstruct
        kw["impact_angle"] = angle.scaled(math.pi / 180)
    else:
        check("--bonnet-angle", angle, 0, 90, upper_closed=False, unit="deg")
        kw["impact_angle"] = math.radians(angle)
    kw["gravity"] = values["gravity"]
    return kw


# CLI destination -> keyword of pedthrow.throw.throw (speed and angle are converted).
KWARG_OF = {
    "vehicle_mass": "vehicle_mass",
    "pedestrian_mass": "pedestrian_mass",
    "restitution": "restitution",
    "impulse_ratio": "impulse_ratio",
    "ground_drag": "ground_drag",
    "launch_height": "launch_height",
    "vehicle_decel": "vehicle_decel",
    "contact_distance": "contact_distance",
    "uniform_distance": "uniform_distance",
}


INPUT_ROWS = (
    ("vehicle_decel", "a2", "g", "deceleration of vehicle (f_c)", 2),
    ("ground_drag", "fp", "-", "drag coefficient of pedestrian over distance s", 2),
    ("gravity", "g", "m/s²", "acceleration of gravity", 2),
    ("launch_height", "h", "m", "launch height (pedestrian cg)", 3),
    ("uniform_distance", "s1", "m", "vehicle travel at uniform speed (no braking)", 2),
    ("vehicle_speed", "Vc0", "m/s", "initial speed of vehicle", 2),
    ("speed_kmh", "Vc0", "km/h", "initial speed of vehicle", 1),
    ("restitution", "e", "-", "coefficient of restitution", 3),
    ("impact_angle_deg", "γ", "deg", "launch-surface slope from vertical", 2),
    ("impulse_ratio", "fpc", "-", "impulse ratio μ (pedestrian-surface friction)", 3),
    ("vehicle_mass", "mc", "kg", "mass of vehicle", 1),
    ("pedestrian_mass", "mp", "kg", "mass of pedestrian", 2),
    ("contact_distance", "xL", "m", "contact distance (s0)", 2),
)


def _input_values(kw: dict[str, float]) -> dict[str, float]:
    shown = dict(kw)
    shown["speed_kmh"] = kw["vehicle_speed"] * KMH
    shown["impact_angle_deg"] = math.degrees(kw["impact_angle"])
    return shown


def _print_sheet(kw: dict[str, float], result) -> None:
    from .data import round_printed

    shown = _input_values(kw)
    print(
        "Analysis of Pedestrian Throw Distance from Initial Conditions (enhanced Han-Brach model)"
    )
    print("INPUT INFORMATION (KNOWNS):")
    for key, sym, unit, desc, dec in INPUT_ROWS:
        print(f"  {sym:<9}{round_printed(shown[key], dec):>10}  {unit:<5} {desc}")
    print("OUTPUT INFORMATION (UNKNOWNS):")
    for row, text in outputs(result):
        print(f"  {row.symbol:<9}{text:>10}  {row.unit:<5} {row.description}")


def _cmd_case(args) -> int:
    kw = _resolve_case(args)
    result = throw(**kw)
    if args.json:
        out = sheet_values(result)
        out["inputs"] = _input_values(kw)
        print(json.dumps(out, indent=2))
    else:
        _print_sheet(kw, result)
    return 0


def _cmd_toor(args) -> int:
    if args.throw_distance is not None:
        v = float(toor_araszewski_speed(args.throw_distance))
        out = {"throw_distance": args.throw_distance, "vehicle_speed": v, "speed_kmh": v * KMH}
    else:
        v_kmh = float(check("--speed-kmh", args.speed_kmh, 0, lower_closed=False, unit="km/h"))
        s = float(toor_araszewski_distance(v_kmh / KMH))
        out = {"throw_distance": s, "vehicle_speed": v_kmh / KMH, "speed_kmh": v_kmh}
    if args.json:
        print(json.dumps(out, indent=2))
    else:
        print("Toor-Araszewski forward projection (Brach 2016 Eq 8): v_c = 2.29 s_p^0.6147")
        print(f"  throw distance s_p  {out['throw_distance']:10.2f} m")
        print(
            f"  vehicle speed  v_c  {out['vehicle_speed']:10.2f} m/s  ({out['speed_kmh']:.1f} km/h)"
        )
    return 0


def build_parser() -> argparse.ArgumentParser:
    parser = _Parser(prog="pedthrow", description=__doc__.splitlines()[0])
    parser.add_argument("--version", action="version", version=f"pedthrow {__version__}")
    sub = parser.add_subparsers(dest="command", required=True, parser_class=_Parser)

    p = sub.add_parser("case", help="run one case and print the Appendix-style sheet")
    _add_case_options(p)
    p.set_defaults(func=_cmd_case)

    p = sub.add_parser("toor", help="Toor-Araszewski formula (Eq 8)")
    x = p.add_mutually_exclusive_group(required=True)
    x.add_argument("--throw-distance", type=float, metavar="M", help="throw distance s_p [m]")
    x.add_argument("--speed-kmh", type=float, metavar="V", help="vehicle speed [km/h]")
    p.add_argument("--json", action="store_true", help="print one JSON object (SI units)")
    p.set_defaults(func=_cmd_toor)

    p = sub.add_parser(
        "fit", help="fit e, f_pc and f_p to a multibody launch speed, angle and throw distance"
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
    _add_case_options(p, skip=FITTED)
    p.set_defaults(func=_cmd_fit)

    p = sub.add_parser(
        "speed", help="impact speed from a measured throw distance, with an uncertainty range"
    )
    p.add_argument(
        "--throw-distance",
        type=_distribution,
        required=True,
        metavar="M|LOW:HIGH|...",
        help="measured throw distance [m], optionally with its uncertainty",
    )
    p.add_argument(
        "--launch-angle",
        type=_distribution,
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
    _add_case_options(p, skip=("speed_kmh",), uncertain=True)
    p.set_defaults(func=_cmd_speed)
    return parser


def _cmd_speed(args) -> int:
    from .reconstruct import RANGES, reconstruct, sensitivity

    not_needed = ("speed_kmh",) + (("impulse_ratio",) if args.launch_angle is not None else ())
    kw = _resolve_case(args, not_needed=not_needed)
    if args.launch_angle is not None:
        kw["launch_angle"] = args.launch_angle.scaled(math.pi / 180)
        kw.setdefault("impulse_ratio", 0.0)  # replaced per sample by tan(γ - θ)
    result = reconstruct(
        args.throw_distance,
        **kw,
        vehicle_travel=args.vehicle_travel,
        vehicle_travel_tolerance=args.vehicle_travel_tolerance,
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


FITTED = ("restitution", "impulse_ratio", "ground_drag")


def _cmd_fit(args) -> int:
    from .data import round_printed
    from .fit import fit_throw

    kw = {k: v for k, v in _resolve_case(args, not_needed=FITTED).items() if k not in FITTED}
    fit = fit_throw(args.launch_speed, args.launch_angle, args.throw_distance, **kw)
    if args.json:
        print(json.dumps(fit.as_dict(), indent=2))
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


def _one_line(exc: Exception) -> str:
    if isinstance(exc, ParameterError):
        name = OPTION_OF.get(exc.parameter, exc.parameter)
        text = f"{name}={exc.value:g} is outside the allowed range {exc.allowed}"
        degrees = {"impact_angle": "[0, 90) deg", "launch_angle": "(-90, 90) deg"}
        if exc.parameter in degrees:  # the model works in radians, the options in degrees
            text = (
                f"{name}={math.degrees(exc.value):g} deg is outside the allowed range "
                f"{degrees[exc.parameter]}"
            )
        if exc.reason:
            text += f" ({exc.reason})"
        return text
    return str(exc).splitlines()[0] if str(exc) else type(exc).__name__


def main(argv: Sequence[str] | None = None) -> int:
    """Entry point of the ``pedthrow`` console script."""
    parser = build_parser()
    try:
        args = parser.parse_args(argv)
        return args.func(args)
    except UsageError as exc:
        print(str(exc), file=sys.stderr)
        return 2
    except (ParameterError, PresetError) as exc:
        print(f"pedthrow: error: {_one_line(exc)}", file=sys.stderr)
        return 2


if __name__ == "__main__":  # pragma: no cover
    sys.exit(main())
