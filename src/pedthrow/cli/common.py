"""What every ``pedthrow`` command shares: the parser, the case options and their presets,
and the one-line error that bad input gets (exit status 2, no traceback)."""

from __future__ import annotations

import argparse
import math
from collections.abc import Sequence

from .._validate import ParameterError, check
from ..data import pedestrian, sheet, vehicle
from ..sheet import inputs_from_sheet, outputs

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


class Parser(argparse.ArgumentParser):
    def error(self, message: str):  # one line, status 2, no usage block
        raise UsageError(f"{self.prog}: error: {message}")


def distribution(text: str):
    """argparse type of an uncertain option: V, LOW:HIGH, tri:LOW:MODE:HIGH or normal:MEAN:SD."""
    from ..reconstruct import parse_distribution

    try:
        return parse_distribution(text)
    except ValueError as exc:
        raise argparse.ArgumentTypeError(str(exc)) from None


def add_case_options(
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
    kind, metavar = (distribution, "X|LOW:HIGH|...") if uncertain else (float, "X")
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


def add_vehicle_convention_option(p: argparse.ArgumentParser) -> None:
    """``--vehicle-convention``: how the vehicle's speed after contact is computed."""
    from ..throw import VEHICLE_CONVENTIONS

    p.add_argument(
        "--vehicle-convention",
        choices=VEHICLE_CONVENTIONS,
        default="momentum",
        help="vehicle speed after contact: 'momentum' (default, momentum-consistent) or "
        "'sheet' (V_cx without braking + P_B/(m_c + m_p), inferred from Appendix A's numbers; "
        "not momentum-consistent)",
    )


def resolve_case(args, *, not_needed: Sequence[str] = ()) -> dict[str, float]:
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


def input_values(kw: dict[str, float]) -> dict[str, float]:
    shown = dict(kw)
    shown["speed_kmh"] = kw["vehicle_speed"] * KMH
    shown["impact_angle_deg"] = math.degrees(kw["impact_angle"])
    return shown


def print_sheet(kw: dict[str, float], result) -> None:
    from ..data import round_printed

    shown = input_values(kw)
    print(
        "Analysis of Pedestrian Throw Distance from Initial Conditions (enhanced Han-Brach model)"
    )
    print("INPUT INFORMATION (KNOWNS):")
    for key, sym, unit, desc, dec in INPUT_ROWS:
        print(f"  {sym:<9}{round_printed(shown[key], dec):>10}  {unit:<5} {desc}")
    print("OUTPUT INFORMATION (UNKNOWNS):")
    for row, text in outputs(result):
        print(f"  {row.symbol:<9}{text:>10}  {row.unit:<5} {row.description}")


def one_line(exc: Exception) -> str:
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
