"""Scene options shared by ``case``, ``fit`` and ``speed``, the projection check and the
provenance of every input ("user", "preset SUV (Appendix A)", "sheet B", "default").

The options here are additions to :func:`pedthrow.cli.common.add_case_options`: the
bonnet leading-edge height ``b`` (projection type), the bonnet angle measured from the
horizontal, the road grade, and braking during contact separate from braking after it.
"""

from __future__ import annotations

import math
import re

from pedthrow.cli.common import CASE_OPTIONS, UsageError, distribution, option_names
from pedthrow.data import pedestrian, vehicle
from pedthrow.model._validate import check

__all__ = [
    "add_scene_options",
    "apply_scene",
    "case_checks",
    "case_sources",
    "case_warnings",
    "input_sources",
    "median",
    "prepare_scene",
    "projection_of",
]

# Scene option -> (dest, unit, help).
SCENE_HELP = {
    "--bonnet-edge-height": (
        "bonnet_edge_height",
        "m",
        "bonnet leading-edge height b; with the cg height it sets the projection type "
        "(forward projection when h <= b, wrap otherwise); default from the vehicle preset",
    ),
    "--bonnet-angle-from-horizontal": (
        "bonnet_angle_from_horizontal",
        "deg",
        "bonnet angle measured from the horizontal, as vehicle data sheets give it "
        "(γ = 90° minus it); instead of --bonnet-angle",
    ),
    "--road-grade": (
        "road_grade",
        "deg",
        "road grade φ, positive uphill in the direction of travel (default 0)",
    ),
    "--contact-decel": (
        "contact_decel",
        "g",
        "vehicle deceleration f_c during contact (default: equal to --vehicle-decel)",
    ),
}
NOT_COVERED_HELP = (
    "The model covers wrap and forward projection only; it does not cover fender vault, "
    "roof vault, somersault or carry."
)


def add_scene_options(p, *, uncertain: bool = False, grade: bool = True) -> None:
    """Add the scene options (``grade=False`` leaves out --road-grade, for ``fit``)."""
    g = p.add_argument_group("scene and vehicle front")
    kind, metavar = (distribution, "X|LOW:HIGH|...") if uncertain else (float, "X")
    for opt, (dest, unit, text) in SCENE_HELP.items():
        if opt == "--road-grade" and not grade:
            continue
        typ = float if opt == "--bonnet-edge-height" else kind
        g.add_argument(
            *option_names(opt), dest=dest, type=typ, metavar=metavar, help=f"{text} [{unit}]"
        )


def _reflect(d, about: float):
    """``about - X`` for a float or a reconstruct Distribution."""
    if not hasattr(d, "kind"):
        return about - float(d)
    from pedthrow.analysis.reconstruct import Distribution

    p = d.params
    if d.kind == "normal":
        return Distribution("normal", (about - p[0], p[1]))
    return Distribution(d.kind, tuple(about - x for x in reversed(p)))


def _ends(d) -> tuple[float, ...]:
    if not hasattr(d, "kind"):
        return (float(d),)
    return (d.params[0],) if d.kind == "normal" else (d.params[0], d.params[-1])


def prepare_scene(args) -> None:
    """Before :func:`resolve_case`: turn --bonnet-angle-from-horizontal into --bonnet-angle."""
    horizontal = getattr(args, "bonnet_angle_from_horizontal", None)
    if horizontal is None:
        return
    if args.bonnet_angle is not None:
        raise UsageError(
            "pedthrow: error: give --bonnet-angle (from the vertical) or "
            "--bonnet-angle-from-horizontal, not both"
        )
    for x in _ends(horizontal):
        check("--bonnet-angle-from-horizontal", x, 0, 90, lower_closed=False, unit="deg")
    args.bonnet_angle = _reflect(horizontal, 90.0)


def apply_scene(args, kw: dict) -> dict:
    """After :func:`resolve_case`: add road grade and contact deceleration (SI) to ``kw``."""
    grade = getattr(args, "road_grade", None)
    if grade is not None:
        for x in _ends(grade):
            check("--road-grade", x, -30, 30, unit="deg")
        kw["road_grade"] = (
            grade.scaled(math.pi / 180) if hasattr(grade, "scaled") else math.radians(grade)
        )
    f_c = getattr(args, "contact_decel", None)
    if f_c is not None:
        for x in _ends(f_c):
            check("--contact-decel", x, 0, unit="g")
        kw["contact_decel"] = f_c
    return kw


def bonnet_edge_height(args) -> tuple[float | None, str]:
    """``b`` and its source: the option, the vehicle preset, or missing."""
    if getattr(args, "bonnet_edge_height", None) is not None:
        check("--bonnet-edge-height", args.bonnet_edge_height, 0, lower_closed=False, unit="m")
        return float(args.bonnet_edge_height), "user"
    if getattr(args, "vehicle", None):
        v = vehicle(args.vehicle)
        if v.get("ble_height_m") is not None:
            return float(v.get("ble_height_m")), _preset_label("vehicle", v)
    if getattr(args, "sheet", None):
        from pedthrow.data import sheet

        rows = {
            r["key"]: r["printed"]
            for r in sheet({"A": "appendix_a", "B": "appendix_b"}[args.sheet])
        }
        if rows.get("ble_height"):
            return float(rows["ble_height"]), f"sheet {args.sheet}"
    return None, "missing"


def median(x, name: str) -> float:
    """A value, or an uncertain input's median (``Distribution.quantile``): where
    :func:`pedthrow.analysis.reconstruct.reconstruct` classifies the projection it reports."""
    return x.quantile(0.5, name) if hasattr(x, "quantile") else float(x)


def projection_of(args, kw):
    """The projection check of a case: :func:`pedthrow.analysis.plausibility.classify_projection`
    (of uncertain inputs: at their medians, as ``speed`` classifies them)."""
    from pedthrow.analysis.plausibility import classify_projection

    b, _ = bonnet_edge_height(args)
    h = median(kw["launch_height"], "launch_height")
    return classify_projection(h, b, median(kw["impact_angle"], "impact_angle"))


def _preset_label(kind: str, preset) -> str:
    """``preset NAME (where)``: the parts of the paper its source note says the values are
    printed in. "text before Table 1" is a place in the text, and a part the note says the
    values contradict ("contradicts Appendix A's 0.959 m") is not one of them."""
    note = re.sub(r"contradicts[^;]*", "", preset.source.replace("text before Table 1", "text"))
    where = [w for w in ("text", "Appendix A", "Appendix B", "Table 1") if w in note]
    return f"preset {preset.name} ({', '.join(where or ['text'])})"


def case_sources(args) -> dict[str, str]:
    """Where each case option's value came from: "user", "preset X (...)", "sheet A" or
    "default", for the destinations of :data:`pedthrow.cli.common.CASE_OPTIONS`.

    The one record of provenance: :func:`input_sources` (the JSON key ``input_sources``)
    adds the scene's inputs to it, and :func:`pedthrow.cli.common.resolve` keeps its
    entries for the options a command offers (``Resolved.sources``). The order is the one
    ``resolve`` merges in: the user's option over a preset over the sheet over a default.
    Nothing is checked here (the values are checked where they are used).
    """
    presets = {
        "vehicle": vehicle(args.vehicle) if getattr(args, "vehicle", None) else None,
        "pedestrian": pedestrian(args.pedestrian) if getattr(args, "pedestrian", None) else None,
    }
    out: dict[str, str] = {}
    for dest, _, source, column, _, _ in CASE_OPTIONS:
        if dest == "bonnet_angle" and getattr(args, "bonnet_angle_from_horizontal", None):
            out[dest] = "user (--bonnet-angle-from-horizontal)"
            continue
        if getattr(args, dest, None) is not None:
            out[dest] = "user"
            continue
        preset = presets.get(source)
        if preset is not None and preset.get(column) is not None:
            out[dest] = _preset_label(source, preset)
        elif getattr(args, "sheet", None):
            out[dest] = f"sheet {args.sheet}"
        elif hasattr(args, dest):
            out[dest] = "default"
    return out


def input_sources(args) -> dict[str, str]:
    """Where each case input came from: "user", "preset X (...)", "sheet A", "default".

    Keys are the CLI destinations of :data:`pedthrow.cli.common.CASE_OPTIONS`
    (:func:`case_sources`) plus ``gravity``, ``bonnet_edge_height``, ``road_grade`` and
    ``contact_decel``.
    """
    out = case_sources(args)
    out["gravity"] = (
        "user"
        if getattr(args, "gravity", None) is not None
        else (f"sheet {args.sheet}" if getattr(args, "sheet", None) else "default (9.81 m/s²)")
    )
    out["bonnet_edge_height"] = bonnet_edge_height(args)[1]
    for dest, default in (("road_grade", "default (0, level)"), ("contact_decel", None)):
        if getattr(args, dest, None) is not None:
            out[dest] = "user"
        elif default is not None:
            out[dest] = default
        else:
            out[dest] = "default (equal to the vehicle deceleration a_2)"
    return out


def case_warnings(args, kw: dict, projection, *, critical_impulse_ratio=None, extra=()):
    """Plausibility flags of a single case (``case`` and ``fit``)."""
    from pedthrow.analysis.plausibility import plausibility_warnings

    angle = getattr(args, "bonnet_angle", None)
    if getattr(args, "bonnet_angle_from_horizontal", None) is not None:
        angle = None  # typed from the horizontal: the usual mistake is not possible
    out = plausibility_warnings(
        projection=projection,
        restitution=kw.get("restitution"),
        impulse_ratio=kw.get("impulse_ratio"),
        critical_impulse_ratio=critical_impulse_ratio,
        ground_drag=kw.get("ground_drag"),
        bonnet_angle_deg_given=angle if not hasattr(angle, "kind") else None,
        **dict(extra),
    )
    sources = input_sources(args)
    for dest in ("contact_distance", "vehicle_decel"):
        src = sources.get(dest, "")
        if src.startswith("preset") and "Appendix" in src:
            out.append(
                f"{dest} comes from {src}: the value of one published case, not measured for "
                "this one"
            )
    return out


def case_checks(args, kw: dict, *, critical_impulse_ratio=None, target_launch_angle_deg=None):
    """Projection and plausibility flags of ``case`` / ``fit``: printed to stderr (one line
    each) and returned as the JSON keys ``projection``, ``projection_detail``, ``warnings``
    and ``input_sources``."""
    import sys

    projection = projection_of(args, kw)
    extra = {}
    if target_launch_angle_deg is not None:
        extra = {
            "target_launch_angle": math.radians(target_launch_angle_deg),
            "impact_angle": kw["impact_angle"],
        }
    warnings = case_warnings(
        args, kw, projection, critical_impulse_ratio=critical_impulse_ratio, extra=extra
    )
    for w in warnings:
        print(f"pedthrow: warning: {w}", file=sys.stderr)
    return {
        "projection": projection.kind,
        "projection_detail": projection.as_dict(),
        "warnings": warnings,
        "input_sources": input_sources(args),
    }
