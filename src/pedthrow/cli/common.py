"""What every ``pedthrow`` command shares: the parser, the case options and their presets,
and the one-line error that bad input gets (exit status 2, no traceback).

A case is resolved from defaults, a sheet, presets and options (:func:`resolve`; every missing
option in one line). Inputs the model accepts but floating-point arithmetic cannot carry
(e.g. ``--launch-height 1e308``) are refused by :func:`run_case`, :func:`run_fit` and
:func:`check_speed_inputs`, naming the option (:func:`overflow_error`); JSON goes out through
:func:`dump_json`, which never writes NaN or Infinity.
"""

from __future__ import annotations

import argparse
import json
import math
import re
import sys
from collections.abc import Sequence
from dataclasses import dataclass

import numpy as np

from pedthrow.data import pedestrian, sheet, vehicle
from pedthrow.model._validate import ParameterError, check
from pedthrow.model.throw import throw
from pedthrow.paper.sheet import EXTRA_ROWS, OUTPUT_ROWS, inputs_from_sheet, outputs

KMH = 3.6  # km/h per m/s

# Model parameter -> CLI option, for error messages.
OPTION_OF = {
    "speed_kmh": "--speed-kmh",
    "bonnet_angle": "--bonnet-angle",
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

# Options whose unit is not obvious from the name: the name with its unit, the old name kept
# as an alias (both work; help lists the one with the unit first).
UNIT_NAMES = {
    "--bonnet-angle": "--bonnet-angle-deg",
    "--vehicle-decel": "--vehicle-decel-g",
    "--gravity": "--gravity-mps2",
    "--launch-angle": "--launch-angle-deg",
    "--launch-speed": "--launch-speed-mps",
    "--bonnet-angle-from-horizontal": "--bonnet-angle-from-horizontal-deg",
    "--road-grade": "--road-grade-deg",
    "--contact-decel": "--contact-decel-g",
}


def option_names(opt: str) -> tuple[str, ...]:
    """``opt`` with its unit-named spelling first, where it has one (:data:`UNIT_NAMES`)."""
    return (UNIT_NAMES[opt], opt) if opt in UNIT_NAMES else (opt,)


# Options that default to 0 when neither a sheet, a preset nor the command line gives them.
DEFAULTS = {"contact_distance": 0.0, "uniform_distance": 0.0}


class UsageError(Exception):
    """A bad command line; printed as one line, exit status 2."""


NEGATIVE_VALUE = re.compile(r"^-(\d|\.\d|inf\b)")  # -5, -5:5, -.5, -inf: a value, not an option


def join_negative_values(argv: Sequence[str]) -> list[str]:
    """``--road-grade -5:5`` as ``--road-grade=-5:5``: argparse takes a token that starts with
    ``-`` and is not a plain negative number (``-5:5``) for an option; a token that starts
    with a minus and a digit, after a long option without a value, is that option's value."""
    out: list[str] = []
    for tok in argv:
        prev = out[-1] if out else ""
        if NEGATIVE_VALUE.match(tok) and prev.startswith("--") and "=" not in prev:
            out[-1] = f"{prev}={tok}"
        else:
            out.append(tok)
    return out


class Parser(argparse.ArgumentParser):
    def error(self, message: str):  # one line, status 2, no usage block
        raise UsageError(f"{self.prog}: error: {message}")

    def parse_known_args(self, args=None, namespace=None):
        if args is not None:
            args = join_negative_values(list(args))
        return super().parse_known_args(args, namespace)


def distribution(text: str):
    """argparse type of an uncertain option: V, LOW:HIGH, tri:LOW:MODE:HIGH or normal:MEAN:SD."""
    from pedthrow.analysis.reconstruct import parse_distribution

    try:
        return parse_distribution(text)
    except ValueError as exc:
        raise argparse.ArgumentTypeError(str(exc)) from None


def add_case_options(
    p: argparse.ArgumentParser, *, skip: Sequence[str] = (), uncertain: bool = False
) -> None:
    g = p.add_argument_group("case (presets from data/; explicit options override them)")
    g.add_argument(
        "--vehicle",
        metavar="NAME",
        help="vehicle preset from data/vehicles.csv (case-insensitive; see pedthrow presets)",
    )
    g.add_argument(
        "--pedestrian",
        metavar="NAME",
        help="pedestrian preset from data/pedestrians.csv (case-insensitive)",
    )
    g.add_argument(
        "--sheet", choices=sorted(SHEETS), help="all inputs of the paper's Appendix A or B"
    )
    kind, metavar = (distribution, "X|LOW:HIGH|...") if uncertain else (float, "X")
    notes = {
        **{dest: f" (default {value:g})" for dest, value in DEFAULTS.items()},
        "vehicle_decel": " (needed only with x_L > 0 or for the vehicle's path to rest)",
    }
    for dest, opt, _, _, unit, desc in CASE_OPTIONS:
        if dest not in skip:
            g.add_argument(
                *option_names(opt),
                dest=dest,
                type=kind,
                metavar=metavar,
                help=f"{desc} [{unit}]{notes.get(dest, '')}",
            )
    g.add_argument(
        *option_names("--gravity"),
        dest="gravity",
        type=float,
        default=None,
        metavar="G",
        help="gravitational acceleration [m/s²] (default 9.81)",
    )
    p.add_argument("--json", action="store_true", help="print one JSON object (SI units)")


def add_vehicle_convention_option(p: argparse.ArgumentParser) -> None:
    """``--vehicle-convention``: how the vehicle's speed after contact is computed."""
    from pedthrow.model.throw import VEHICLE_CONVENTIONS

    p.add_argument(
        "--vehicle-convention",
        choices=VEHICLE_CONVENTIONS,
        default="momentum",
        help="vehicle speed after contact: 'momentum' (default, momentum-consistent) or "
        "'sheet' (V_cx without braking + P_B/(m_c + m_p), inferred from Appendix A's numbers; "
        "not momentum-consistent)",
    )


# A stand-in a_2 for a case with x_L = 0 and no --vehicle-decel: with no contact distance there
# is no braking during contact (P_B = 0, contact_decel 0), so a_2 changes only the vehicle's
# rows (pedthrow.paper.sheet.VEHICLE_DECEL_ROWS), which are then never shown. tests/cli/test_cli.py
# checks
# that the pedestrian's rows do not depend on it.
STAND_IN_DECEL = 1.0


@dataclass
class Resolved:
    """A case from the command line: ``kw`` for :func:`throw`, where each value came from.

    ``sources`` maps each option's destination to ``"user"``, ``"sheet A"``,
    ``"preset SUV (Appendix A)"`` or ``"default"``: the entries of
    :func:`pedthrow.cli.scene.case_sources` (the one record of provenance) for the options
    the command offers that have a value. ``vehicle_decel`` is absent from ``kw`` when it
    was not given and the result asked for does not need it (see :func:`model_kwargs`).
    """

    kw: dict
    sources: dict[str, str]

    @property
    def has_vehicle_decel(self) -> bool:
        return "vehicle_decel" in self.kw

    def model_kwargs(self) -> dict:
        """``kw`` with the stand-in a_2 (and no braking during contact) when a_2 is absent."""
        if self.has_vehicle_decel:
            return dict(self.kw)
        return {**self.kw, "vehicle_decel": STAND_IN_DECEL, "contact_decel": 0.0}

    def notes(self) -> list[str]:
        """What the output should say about values the user did not give."""
        out = [
            f"{OPTION_OF[d]} not given: {self.kw[KWARG_OF[d]]:g} m assumed (the default)"
            for d, src in self.sources.items()
            if src == "default"
        ]
        if not self.has_vehicle_decel:
            out.append(
                "--vehicle-decel not given: the vehicle's travel to rest (s2, sveh, tc, d) is "
                "not computed (x_L = 0, so there is no braking during contact)"
            )
        return out


def _may_be_positive(value) -> bool:
    """True if a value (a number or an uncertain Distribution) can exceed zero."""
    if hasattr(value, "kind"):  # a Distribution of pedthrow speed
        return value.kind == "normal" or value.params[-1] > 0
    return value > 0


def resolve(args, *, not_needed: Sequence[str] = (), need_vehicle_decel: str = "") -> Resolved:
    """Merge sheet, presets, defaults and explicit options into :func:`throw` keywords.

    Later sources win: defaults (x_L = s_1 = 0), a ``--sheet``, the presets, then explicit
    options. Only the options the command offers are taken (``pedthrow speed`` has no
    ``--speed-kmh``: the sheet's speed is what it solves for). ``not_needed`` may stay unset
    (e.g. the parameters a fit finds). ``--vehicle-decel`` is required only where it changes
    the result: braking during contact (``f_c = a_2``) when ``x_L > 0``, or when the caller
    says so: ``need_vehicle_decel`` is why (e.g. ``"a measured vehicle travel needs a_2"``),
    given as the reason when ``--vehicle-decel`` is missing. Every missing option
    is reported in one line.
    """
    from pedthrow.cli.scene import case_sources

    offered = [d for d, *_ in CASE_OPTIONS if hasattr(args, d)]
    values: dict = {dest: None for dest, *_ in CASE_OPTIONS}
    for dest, value in DEFAULTS.items():
        if dest in offered:
            values[dest] = value
    values["gravity"] = 9.81
    if args.sheet:
        kw = inputs_from_sheet(sheet(SHEETS[args.sheet]))
        from_sheet = {dest: kw[KWARG_OF[dest]] for dest in KWARG_OF}
        from_sheet["speed_kmh"] = kw["vehicle_speed"] * KMH
        from_sheet["bonnet_angle"] = math.degrees(kw["impact_angle"])
        for dest in offered:
            values[dest] = from_sheet[dest]
        values["gravity"] = kw["gravity"]
    presets = {
        "vehicle": vehicle(args.vehicle) if args.vehicle else None,
        "pedestrian": pedestrian(args.pedestrian) if args.pedestrian else None,
    }
    for dest, _, source, column, _, _ in CASE_OPTIONS:
        if dest not in offered:
            continue
        preset = presets.get(source)
        if preset is not None and preset.get(column) is not None:
            values[dest] = preset.get(column)
        if getattr(args, dest) is not None:
            values[dest] = getattr(args, dest)
    if args.gravity is not None:
        values["gravity"] = args.gravity
    x_l = values["contact_distance"]
    decel_needed = bool(need_vehicle_decel) or (x_l is not None and _may_be_positive(x_l))
    missing = [
        dest
        for dest in offered
        if values[dest] is None
        and dest not in not_needed
        and (dest != "vehicle_decel" or decel_needed)
    ]
    if missing:
        raise UsageError(_missing_message(missing, presets, need_vehicle_decel))
    kw = {KWARG_OF[d]: values[d] for d in KWARG_OF if values[d] is not None}
    if values["speed_kmh"] is not None:
        check("--speed-kmh", values["speed_kmh"], 0, lower_closed=False, unit="km/h")
        kw["vehicle_speed"] = values["speed_kmh"] / KMH
    angle = values["bonnet_angle"]
    if hasattr(angle, "scaled"):  # an uncertain angle (pedthrow speed), checked by reconstruct
        kw["impact_angle"] = angle.scaled(math.pi / 180)
    elif angle is not None:
        check("--bonnet-angle", angle, 0, 90, upper_closed=False, unit="deg")
        kw["impact_angle"] = math.radians(angle)
    kw["gravity"] = values["gravity"]
    # where each value came from: the one record (a "default" only where there is one)
    sources = {
        d: src
        for d, src in case_sources(args).items()
        if d in offered and values[d] is not None and (src != "default" or d in DEFAULTS)
    }
    return Resolved(kw, sources)


def _missing_message(missing, presets, need_vehicle_decel) -> str:
    """One line naming every missing option, and why a given preset did not supply it."""
    shown = []
    for dest in missing:
        opt = OPTION_OF[dest]
        if dest == "vehicle_decel":
            opt += (
                f" ({need_vehicle_decel})"
                if need_vehicle_decel
                else " (braking during contact, f_c = a_2, since --contact-distance > 0)"
            )
        shown.append(opt)
    hints = []
    columns = {dest: (source, column) for dest, _, source, column, _, _ in CASE_OPTIONS}
    for kind, preset in presets.items():
        lacking = [OPTION_OF[d] for d in missing if columns[d][0] == kind]
        if preset is None or not lacking:
            continue
        if not preset.has_values:
            hints.append(f"{kind} preset {preset.name!r} is named in the paper without values")
        else:
            hints.append(f"{kind} preset {preset.name!r} has no {', '.join(lacking)}")
    from_presets = any(columns[d][0] for d in missing)
    if from_presets and not all(presets.values()):
        hints.append("a --vehicle/--pedestrian preset can supply some")
    text = f"pedthrow: error: missing {', '.join(shown)}"
    if hints:
        text += "; " + "; ".join(hints)
    if from_presets:
        text += " (pedthrow presets lists what each preset provides)"
    return text


def resolve_case(args, *, not_needed: Sequence[str] = ()) -> dict:
    """:func:`resolve`'s keyword arguments, with the stand-in a_2 where a_2 is not needed."""
    return resolve(args, not_needed=not_needed).model_kwargs()


# CLI destination -> keyword of pedthrow.model.throw.throw (speed and angle are converted).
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
    ("impulse_ratio", "fpc", "-", "impulse ratio μ = P_t / P_n (tangential to normal impulse)", 3),
    ("vehicle_mass", "mc", "kg", "mass of vehicle", 1),
    ("pedestrian_mass", "mp", "kg", "mass of pedestrian", 2),
    ("contact_distance", "xL", "m", "contact distance (s0)", 2),
)


def input_values(kw: dict) -> dict:
    """The inputs of a case as the JSON shows them (SI, plus km/h and degrees).

    ``kw`` is :attr:`Resolved.kw` (no stand-in): an a_2 that was not given is ``None``.
    """
    shown = {"vehicle_decel": None, **kw}
    shown["speed_kmh"] = kw["vehicle_speed"] * KMH
    shown["impact_angle_deg"] = math.degrees(kw["impact_angle"])
    return shown


def print_sheet(kw: dict, result, *, sources=None, omit: Sequence[str] = ()) -> None:
    """The Appendix-style sheet; rows in ``omit`` are left out and the output says so."""
    from pedthrow.data import round_printed

    sources = sources or {}
    shown = input_values(kw)
    print(
        "Analysis of Pedestrian Throw Distance from Initial Conditions (enhanced Han-Brach model)"
    )
    print("INPUT INFORMATION (KNOWNS):")
    for key, sym, unit, desc, dec in INPUT_ROWS:
        if shown[key] is None:
            print(f"  {sym:<9}{'—':>10}  {unit:<5} {desc} (not given)")
            continue
        flag = " (default)" if sources.get(key) == "default" else ""
        print(f"  {sym:<9}{round_printed(shown[key], dec):>10}  {unit:<5} {desc}{flag}")
    print("OUTPUT INFORMATION (UNKNOWNS):")
    for row, text in outputs(result):
        if row.key not in omit:
            print(f"  {row.symbol:<9}{text:>10}  {row.unit:<5} {row.description}")


def not_finite(values: dict) -> list[str]:
    """Keys of ``values`` whose value is a number that is not finite (NaN or ±inf)."""
    return [
        k
        for k, v in values.items()
        if isinstance(v, float | int) and not isinstance(v, bool) and not math.isfinite(v)
    ]


def dump_json(obj) -> str:
    """``obj`` as JSON; a NaN or infinity (not valid JSON) is an error, never printed."""
    try:
        return json.dumps(obj, indent=2, allow_nan=False)
    except ValueError:
        raise UsageError(
            "pedthrow: error: a result is not a finite number for these inputs"
        ) from None


# Inputs of throw(): (keyword, option, option unit, factor from SI to the option's unit).
_BLAMED = (
    ("vehicle_speed", "--speed-kmh", "km/h", KMH),
    ("vehicle_mass", "--vehicle-mass", "kg", 1.0),
    ("pedestrian_mass", "--pedestrian-mass", "kg", 1.0),
    ("impact_angle", "--bonnet-angle", "deg", 180 / math.pi),
    ("restitution", "--restitution", "", 1.0),
    ("impulse_ratio", "--impulse-ratio", "", 1.0),
    ("ground_drag", "--ground-drag", "", 1.0),
    ("launch_height", "--launch-height", "m", 1.0),
    ("vehicle_decel", "--vehicle-decel", "g", 1.0),
    ("contact_distance", "--contact-distance", "m", 1.0),
    ("uniform_distance", "--uniform-distance", "m", 1.0),
    ("gravity", "--gravity", "m/s²", 1.0),
)


def computes(model, kw: dict, *, refusal: bool = True) -> bool:
    """True unless ``model(**kw)``'s arithmetic overflows or it returns a non-finite number.

    Overflow, 0/0 and ∞-∞ count as not computing (underflow to 0 is fine). A refusal by the
    model (:class:`ParameterError`) returns ``refusal``: True where a refusal is a statement
    about the case that the command reports itself, False where only a case that computes
    will do (a trial value in :func:`overflow_error`).
    """
    try:
        with np.errstate(over="raise", invalid="raise", divide="raise", under="ignore"):
            values = model(**kw)
    except (FloatingPointError, OverflowError, ZeroDivisionError):
        return False
    except ParameterError:
        return refusal
    return all(np.all(np.isfinite(np.asarray(v, dtype=float))) for v in values)


def overflow_error(model, kw: dict, what: str, exclude: Sequence[str] = ()) -> UsageError:
    """The one-line error for inputs the arithmetic cannot carry, blaming the right option.

    Each given input in turn is replaced by its Appendix A value: the input whose
    replacement alone makes ``model`` compute (the most extreme, if several do) is blamed,
    and the value up to (or down to) which the case computes with the other inputs as
    given is found by bisection (geometric: the values span hundreds of decades).
    """
    reference = inputs_from_sheet(sheet("appendix_a"))
    fixes = []
    for key, opt, unit, factor in _BLAMED:
        value = kw.get(key)
        ref = reference[key]
        if key in exclude or value is None or np.ndim(value) or value == ref:
            continue
        if computes(model, {**kw, key: ref}, refusal=False):
            spread = abs(math.log(value) - math.log(ref)) if value > 0 and ref > 0 else math.inf
            fixes.append((spread, key, opt, unit, factor, float(value), ref))
    if not fixes:
        return UsageError(
            f"pedthrow: error: these inputs are beyond what floating-point arithmetic can "
            f"carry ({what}); no single option is to blame"
        )
    _, key, opt, unit, factor, bad, good = max(fixes, key=lambda f: f[0])
    u = f" {unit}" if unit else ""
    text = f"pedthrow: error: {opt}={bad * factor:g}{u} is too {'large' if bad > good else 'small'}"
    text += f" to compute ({what})"
    if good > 0 and bad > 0:
        lo, hi = math.log(good), math.log(bad)  # lo computes, hi does not
        for _ in range(80):
            mid = 0.5 * (lo + hi)
            if computes(model, {**kw, key: math.exp(mid)}, refusal=False):
                lo = mid
            else:
                hi = mid
        limit = math.exp(lo) * factor
        text += (
            f"; with the other inputs as given it computes "
            f"{'up to' if bad > good else 'down to'} about {limit:.3g}{u}"
        )
    return UsageError(text)


def case_model(omit: Sequence[str] = (), **fixed):
    """The sheet rows of :func:`throw` (less ``omit``), for :func:`computes`; ``fixed`` are
    further keywords of :func:`throw` that are not numbers (``vehicle_convention``)."""

    def model(**kw):
        r = throw(**kw, **fixed)
        return [getattr(r, row.key) for row in OUTPUT_ROWS + EXTRA_ROWS if row.key not in omit]

    return model


def run_case(kw: dict, omit: Sequence[str] = (), **fixed):
    """:func:`throw` for one case, refusing (one line) inputs whose results are not finite.

    A model refusal (:class:`ParameterError`) passes through as it is; overflow in the
    arithmetic (checked, so a NaN never reaches a range check and blames the wrong input)
    becomes :func:`overflow_error`.
    """
    model = case_model(omit, **fixed)
    try:
        with np.errstate(over="raise", invalid="raise", divide="raise", under="ignore"):
            values = model(**kw)
    except FloatingPointError:
        raise overflow_error(model, kw, "the arithmetic overflows") from None
    if not all(np.all(np.isfinite(v)) for v in values):
        raise overflow_error(model, kw, "a result is not a finite number")
    with np.errstate(under="ignore"):  # as above: underflow to 0 is fine whatever the caller set
        return throw(**kw, **fixed)


def fit_probe(**kw):
    """The forward model over the corners of a fit's search box (e in {0, 1}, μ = 0, f_p in
    {1e-3, 1}), for :func:`computes`: inputs that overflow here make the fit's residuals
    non-finite."""
    r = throw(
        **kw,
        restitution=np.array([0.0, 1.0, 0.0, 1.0]),
        impulse_ratio=0.0,
        ground_drag=np.array([1e-3, 1e-3, 1.0, 1.0]),
    )
    return [r.launch_speed, r.launch_angle, r.throw_distance, r.critical_impulse_ratio]


def run_fit(launch_speed, launch_angle_deg, throw_distance, kw: dict, *, sd=None):
    """:func:`pedthrow.analysis.fit.fit_throw`, refusing (one line) inputs it cannot compute.

    Inputs that overflow the forward model are blamed up front (:func:`overflow_error`); a
    fit whose outputs are still not finite is refused rather than printed.
    """
    from pedthrow.analysis.fit import fit_throw

    for name, value in (
        ("--launch-speed", launch_speed),
        ("--launch-angle", launch_angle_deg),
        ("--throw-distance", throw_distance),
    ):
        if not math.isfinite(value):
            raise UsageError(f"pedthrow: error: {name}={value:g} is not a finite number")
    if not computes(fit_probe, kw):
        raise overflow_error(fit_probe, kw, "the fit's residuals would not be finite")
    try:
        with np.errstate(all="ignore"):
            fit = fit_throw(launch_speed, launch_angle_deg, throw_distance, sd=sd, **kw)
    except ParameterError as exc:
        if exc.parameter == "impulse_ratio":  # found by the fit (μ above μ_max), not given
            raise UsageError(
                f"pedthrow: error: the targets are outside the model: the best fit needs "
                f"μ = {exc.value:.4g}, outside {exc.allowed}, a contact that creates energy"
            ) from None
        raise
    except (ValueError, FloatingPointError) as exc:  # scipy: residuals not finite, no bracket
        raise UsageError(_far_target(launch_speed, throw_distance, kw, one_line(exc))) from None
    out = fit.as_dict()
    if not_finite(out) or not all(math.isfinite(r) for r in out["residuals"]):
        raise UsageError(_far_target(launch_speed, throw_distance, kw, "residuals overflow"))
    return fit


def _far_target(launch_speed, throw_distance, kw, detail) -> str:
    """The one-line refusal of a fit that failed, naming the most likely cause.

    :func:`fit_probe` gives the launch speed and throw distance at corners of the search
    box, a rough measure of the model's scale (μ > 0 reaches further). When a target is a
    thousand times outside it, the input whose Appendix A value alone brings the target
    within that factor is blamed (e.g. a tiny ``--gravity``); if none does, the target is.
    """

    def gap(trial) -> float:  # how far (as a factor) the targets lie outside the probe's scale
        try:
            with np.errstate(all="ignore"):
                probe = fit_probe(**trial)
        except ParameterError:
            return math.inf
        far = 1.0
        for target, got in ((launch_speed, probe[0]), (throw_distance, probe[2])):
            lo, hi = float(np.min(got)), float(np.max(got))
            if not (target > 0 and lo > 0 and math.isfinite(hi)):
                return math.inf
            far = max(far, target / hi, lo / target)
        return far

    text = "pedthrow: error: the fit cannot be computed for these inputs"
    if gap(kw) > 1e3:
        reference = inputs_from_sheet(sheet("appendix_a"))
        fixes = [
            (gap({**kw, key: reference[key]}), opt, unit, factor, kw[key])
            for key, opt, unit, factor in _BLAMED
            if key in kw and not np.ndim(kw[key]) and kw[key] != reference[key]
        ]
        best = min(fixes, default=None)
        if best is not None and best[0] <= 1e3:
            _, opt, unit, factor, value = best
            u = f" {unit}" if unit else ""
            text = (
                f"pedthrow: error: {opt}={value * factor:g}{u} puts the model's results orders "
                "of magnitude away from the targets, so the fit cannot be computed"
            )
        else:
            text = (
                "pedthrow: error: --launch-speed or --throw-distance is orders of magnitude "
                "beyond what the model gives for these inputs, so the fit cannot be computed"
            )
            for name, unit, target, idx in (
                ("--launch-speed", "m/s", launch_speed, 0),
                ("--throw-distance", "m", throw_distance, 2),
            ):
                with np.errstate(all="ignore"):
                    try:
                        got = fit_probe(**kw)[idx]
                    except ParameterError:
                        break
                lo, hi = float(np.min(got)), float(np.max(got))
                if target > 0 and lo > 0 and max(target / hi, lo / target) > 1e3:
                    text = (
                        f"pedthrow: error: {name}={target:g} {unit} is orders of magnitude beyond "
                        f"what the model gives for these inputs (about {lo:.1g} to {hi:.1g} "
                        f"{unit}), so the fit cannot be computed"
                    )
                    break
    return f"{text} ({detail})"


def nonnegative_int(text: str) -> int:
    """argparse type of a count or seed: an integer >= 0."""
    try:
        value = int(text)
    except ValueError:
        raise argparse.ArgumentTypeError(f"invalid integer value: {text!r}") from None
    if value < 0:
        raise argparse.ArgumentTypeError(f"{value} is negative; give an integer >= 0")
    return value


def check_speed_inputs(kw: dict, speeds, omit: Sequence[str] = ()) -> None:
    """Refuse (one line, the option blamed) ``pedthrow speed`` inputs that overflow the model.

    The forward model is run at each end of the speed search (``speeds``, m/s) with every
    uncertain input at the low ends of its distribution, then at the high ends (a normal at
    its mean). A refusal by the model itself is left to the reconstruction, which counts it.
    """
    model = case_model(omit)
    fixed = {k: v for k, v in kw.items() if k not in ("launch_angle", "impulse_ratio_fraction")}
    for end in (0, -1):
        trial = {
            k: (v.params[0] if v.kind == "normal" else v.params[end]) if hasattr(v, "kind") else v
            for k, v in fixed.items()
        }
        for v_c in sorted(speeds, reverse=True):  # fastest first: no stop during contact
            trial["vehicle_speed"] = v_c
            if not computes(model, trial):
                raise overflow_error(
                    model, trial, "the model overflows", exclude=("vehicle_speed",)
                )


def one_line(exc: Exception) -> str:
    if isinstance(exc, ParameterError):
        name = OPTION_OF.get(exc.parameter, exc.parameter)
        from pedthrow.analysis.runs import readable  # 100000001, not 1e+08

        text = f"{name}={readable(exc.value)} is outside the allowed range {exc.allowed}"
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


# glibc's mallopt parameters (malloc.h)
_M_TRIM_THRESHOLD, _M_MMAP_THRESHOLD = -1, -3


def keep_freed_memory(mmap_threshold: int = 16 << 20, trim_threshold: int = 128 << 20) -> bool:
    """Ask the C library's allocator to keep memory it has been given back for reuse, rather
    than return it to the operating system after every array (for a command that runs a long
    numpy computation in a process of its own: ``pedthrow speed``).

    A Monte Carlo in chunks allocates and frees arrays of a few hundred kilobytes thousands of
    times; with glibc's default thresholds (128 kB, adjusted as blocks are freed) many of them
    are mapped and unmapped afresh, and the page faults cost about a third of the command's
    time. Arrays up to ``mmap_threshold`` bytes then come from the heap, which keeps up to
    ``trim_threshold`` bytes free. No number changes. Only on Linux with glibc (``mallopt``);
    elsewhere nothing is done. Returns whether both settings were accepted.
    """
    if not sys.platform.startswith("linux"):
        return False
    try:
        import ctypes

        mallopt = ctypes.CDLL(None).mallopt  # the C library this process runs on
    except (OSError, AttributeError):  # pragma: no cover - not glibc
        return False
    mallopt.argtypes, mallopt.restype = (ctypes.c_int, ctypes.c_int), ctypes.c_int
    ok = mallopt(_M_MMAP_THRESHOLD, int(mmap_threshold)) == 1
    return mallopt(_M_TRIM_THRESHOLD, int(trim_threshold)) == 1 and ok
