"""The case report: one self-contained HTML file and one A4 PDF for an impact-speed reconstruction.

:func:`write_case_report` takes what ``pedthrow speed`` computed (the Monte Carlo result, the
bounds, the inputs and where each came from) and writes ``NAME.html`` and ``NAME.pdf``, both
rendered from one Jinja2 template (``templates/case_report.html.j2`` with
``templates/case_report.css``). The HTML embeds its figures as base64 PNG (no external
assets, no scripts); the PDF is the same document typeset on A4 pages by xhtml2pdf
(reportlab underneath), with the DejaVu fonts that ship with matplotlib embedded, a footer
with the page number, and fixed metadata, dates and document IDs (reportlab's
``rl_config.invariant``), so a rerun is byte-identical.

Contents, in order (:func:`report_context` builds them; docs/case-report.md describes them):
the case and how to reproduce it; the inputs with the source of each; the projection type
and the rule that decided it, attributed to whoever made it; the Monte Carlo result (median
and percentiles with their Monte Carlo standard errors, the accepted share and what the
interval means after filtering, the samples rejected by reason, the accepted samples'
inputs beside the stated ones); the deterministic bounds with the inputs at each and their
search-limit status; the Type I relations with their intervals and applicability (and,
separately, any further relation the result carries); the sensitivity; the figures (each
saying which samples it is drawn from: the trajectory is the accepted sample nearest the
median); every warning once; what the model does not cover; the software version, the seed
and the digest of the resolved inputs.

This module draws and formats what the analysis layer returned; it computes no new physics
(the trajectory is :func:`pedthrow.model.throw.throw` run at one accepted sample).
"""

from __future__ import annotations

import base64
import hashlib
import io
import json
import math
from pathlib import Path

import numpy as np

from pedthrow import __version__
from pedthrow.analysis.plausibility import BONNET_SURFACE, NOT_COVERED, RULE_SOURCE, RULES
from pedthrow.analysis.reconstruct import (
    INTERVAL_MEANING,
    KMH,
    RANGES,
    SPEED_BOUNDS,
    SPEED_LIMIT,
    XATOL,
    sensitivity,
    speed_at_medians,
)
from pedthrow.files import write_all

__all__ = ["TEMPLATES", "render_html", "report_context", "write_case_report"]

TEMPLATES = Path(__file__).with_name("templates")
TEMPLATE = "case_report.html.j2"
_PNG_META = {"Software": None}
_ANGLES = ("impact_angle", "launch_angle", "road_grade")  # radians inside, degrees shown
_SOURCE_KEY = {"impact_angle": "bonnet_angle"}
_LABEL = {
    "throw_distance": ("throw distance", "s_p"),
    "vehicle_mass": ("vehicle mass", "m_c"),
    "pedestrian_mass": ("pedestrian mass", "m_p"),
    "impact_angle": ("launch surface angle from the vertical", "γ"),
    "restitution": ("restitution", "e"),
    "impulse_ratio": ("impulse ratio", "μ"),
    "ground_drag": ("ground drag", "f_p"),
    "launch_height": ("pedestrian cg (launch) height", "h"),
    "vehicle_decel": ("vehicle deceleration after contact", "a_2"),
    "contact_distance": ("vehicle travel during contact", "x_L"),
    "uniform_distance": ("vehicle travel before braking", "s_1"),
    "launch_angle": ("launch angle (measured)", "θ"),
    "contact_decel": ("vehicle deceleration during contact", "a_1"),
    "road_grade": ("road grade", "φ"),
    "impulse_ratio_fraction": ("μ as a fraction of μ_c", "k"),
    "bonnet_edge_height": ("bonnet leading-edge height", "b"),
    "gravity": ("gravity", "g"),
}


def labels(projection) -> dict:
    """Each input's ``(label, symbol)``; in a wrap e and μ are labelled effective values (a
    wrap's e and μ re-express the launch angle and speed ratio: not a restitution and a
    friction)."""
    out = dict(_LABEL)
    if getattr(projection, "kind", None) == "wrap":
        for k in ("restitution", "impulse_ratio"):
            out[k] = (out[k][0] + " (effective)", out[k][1])
    return out


def _name(lab: dict, name: str) -> str:
    """``"label symbol"`` of an input (its own name, spaced, when it has no label)."""
    label, symbol = lab.get(name, (name.replace("_", " "), ""))
    return f"{label} {symbol}".strip()


# The formula keys the Type I table reads; any other key the result carries is shown
# generically in its own section ("Further relations carried by the result").
_KNOWN_FORMULA_KEYS = frozenset(
    {
        "toor_araszewski_kmh",
        "toor_araszewski_applies",
        "searle_min_kmh",
        "searle_max_kmh",
        "searle_is",
        "searle_friction",
        "searle_launch_height_m",
        "searle_distance_m",
        "throw_distance",
        "searle_impact_kmh",
        "searle_impact_note",
    }
)
MINUS = "\u2212"
# What Searle's projection-speed minimum says about the impact speed, by projection type.
SEARLE_MEANING = {
    "wrap": "In a wrap the pedestrian's projection speed is below the vehicle's impact speed, "
    "so Searle's minimum is a conservative lower bound on the impact speed; in a forward "
    "projection it is not.",
    "forward": "In a forward projection the pedestrian can leave faster than the vehicle, so "
    "Searle's projection-speed minimum is not a lower bound on the impact speed.",
    "unknown": "The projection type is unknown (no bonnet leading-edge height b): in a wrap "
    "Searle's minimum would be a conservative lower bound on the impact speed, in a forward "
    "projection it would not, so it is not one here.",
}


# --- formatting: fixed decimals, no signed zero, n/a for what does not exist -------------------


def num(x, decimals: int = 1) -> str:
    """``x`` with ``decimals`` fixed decimals; a true minus sign; never ``-0``; ``n/a`` when
    not finite, ``—`` when missing."""
    if x is None:
        return "—"
    x = float(x)
    if not math.isfinite(x):
        return "n/a"
    text = f"{round(x, decimals) + 0.0:.{decimals}f}"
    if text.lstrip("-").strip("0.") == "":
        text = text.lstrip("-")  # -0.0 rounds to 0
    return text.replace("-", MINUS)


def sig(x, digits: int = 4) -> str:
    """``x`` to ``digits`` significant digits (``g`` format), minus sign, no signed zero."""
    if x is None:
        return "—"
    x = float(x)
    if not math.isfinite(x):
        return "n/a"
    x = float(f"{x:.{digits}g}") + 0.0
    return f"{x:.{digits}g}".replace("-", MINUS)


def _unit(name: str) -> str:
    if name in _ANGLES:
        return "°"
    if name == "gravity":
        return "m/s²"
    if name == "bonnet_edge_height":
        return "m"
    return RANGES.get(name, (0, 0, 0, 0, ""))[4]


def _shown(name: str, value) -> str:
    """An input's SI value as shown: angles in degrees (2 decimals), others to 4 digits."""
    value = float(value)
    if name in _ANGLES:
        return num(math.degrees(value), 2)
    return sig(round(value, 12))  # an optimiser's 4.7e-17 is 0


def _describe(name: str, d) -> str:
    """A Distribution in the units shown (degrees for angles), without the unit."""
    if name in _ANGLES:
        d = d.scaled(180 / math.pi)
    p = [sig(x, 4) for x in d.params]
    if d.kind == "fixed":
        return p[0]
    if d.kind == "uniform":
        return f"uniform {p[0]} to {p[1]}"
    if d.kind == "triangular":
        return f"triangular {p[0]} to {p[2]}, mode {p[1]}"
    return f"normal, mean {p[0]}, sd {p[1]} (cut at ±3 sd)"


def _table(tid: str, columns, rows, notes=(), numeric=(), widths=None) -> dict:
    """A table for the template: ``id``, ``columns``, ``rows`` (lists of str), ``notes``;
    ``numeric`` names the columns set right-aligned; ``widths`` the columns' shares, %."""
    return {
        "widths": list(widths) if widths else [None] * len(columns),
        "id": tid,
        "columns": list(columns),
        "rows": [[str(c) for c in row] for row in rows],
        "notes": list(notes),
        "numeric": [k in numeric for k in range(len(columns))],
    }


def once(items) -> list[str]:
    """The items in order, each exactly once."""
    seen: dict[str, None] = {}
    for x in items:
        seen.setdefault(str(x), None)
    return list(seen)


# --- the digest of what was computed ---------------------------------------------------------


def _jsonable(x):
    if isinstance(x, dict):
        return {str(k): _jsonable(v) for k, v in x.items()}
    if isinstance(x, list | tuple):
        return [_jsonable(v) for v in x]
    if hasattr(x, "kind") and hasattr(x, "params"):
        return {"kind": x.kind, "params": [float(p) for p in x.params]}
    if isinstance(x, np.ndarray | np.generic):
        return _jsonable(x.tolist())
    if isinstance(x, float):
        return float.hex(x)  # every bit, no decimal rounding
    return x


def inputs_digest(result) -> str:
    """SHA-256 of the resolved inputs (each distribution, every fixed value, the options,
    the sample count and the seed), after presets: two runs with this digest computed from
    the same numbers."""
    payload = {
        "inputs": result.inputs,
        "fixed_inputs": result.fixed_inputs,
        "options": result.options,
        "samples": result.samples,
        "seed": result.seed,
    }
    text = json.dumps(_jsonable(payload), sort_keys=True, separators=(",", ":"))
    return hashlib.sha256(text.encode("utf-8")).hexdigest()


# --- the content -----------------------------------------------------------------------------


def median_sample(result) -> int:
    """Index of the accepted sample whose speed is nearest the median (the lowest index on
    a tie): the sample the trajectory figure is drawn from."""
    ok = np.flatnonzero(result.valid)
    return int(ok[np.argmin(np.abs(result.speed_kmh[ok] - result.percentiles[50]))])


def _sample_inputs(result, i: int) -> dict:
    """Every input of sample ``i`` (SI), fixed and drawn."""
    values = {**result.fixed_inputs, **result.draws}
    order = [k for k in result.inputs if k in values]
    order += [k for k in values if k not in order]  # derived (μ from θ), then gravity
    return {k: float(values[k][i]) if np.ndim(values[k]) else float(values[k]) for k in order}


def _inputs_table(analysis) -> dict:
    r, sources = analysis["result"], analysis["sources"]
    lab = labels(r.projection)
    omit = analysis.get("omit") or ()
    rows = []
    for name, d in r.inputs.items():
        label, symbol = lab.get(name, (name.replace("_", " "), ""))
        if name == "vehicle_decel" and omit:
            rows.append(
                [
                    label,
                    symbol,
                    "not given",
                    _unit(name),
                    "not needed: x_L = 0 and no vehicle travel or rest gap",
                ]
            )
            continue
        src = sources.get(_SOURCE_KEY.get(name, name), "")
        rows.append([label, symbol, _describe(name, d), _unit(name), src])
    derived = [k for k in ("impulse_ratio",) if k not in r.inputs and k in sources]
    for name in derived:
        label, symbol = lab[name]
        rows.append([label, symbol, "per sample", "", sources[name]])
    b = r.options.get("bonnet_edge_height")
    if "bonnet_edge_height" in sources:
        label, symbol = _LABEL["bonnet_edge_height"]
        rows.append(
            [
                label,
                symbol,
                sig(b) if b is not None else "not given",
                "m",
                sources["bonnet_edge_height"],
            ]
        )
    if "gravity" in r.fixed_inputs:
        label, symbol = _LABEL["gravity"]
        rows.append(
            [label, symbol, sig(r.fixed_inputs["gravity"]), "m/s²", sources.get("gravity", "")]
        )
    if "contact_decel" in sources and "contact_decel" not in r.inputs:
        label, symbol = _LABEL["contact_decel"]
        rows.append([label, symbol, "= a_2", "g", sources["contact_decel"]])
    scene = []
    opt = r.options
    if opt.get("vehicle_travel") is not None:
        scene.append(
            [
                "measured vehicle travel to rest",
                "",
                sig(opt["vehicle_travel"]),
                "m",
                f"user; samples kept within ± {sig(opt['vehicle_travel_tolerance'])} m",
            ]
        )
    if opt.get("rest_gap") is not None:
        scene.append(
            [
                "measured rest gap (vehicle minus pedestrian rest)",
                "d",
                sig(opt["rest_gap"]),
                "m",
                f"user; samples kept within ± {sig(opt['rest_gap_tolerance'])} m",
            ]
        )
    notes = [
        "Angles are shown in degrees (the model works in radians); ranges are the "
        "reconstructionist's statement of how closely the model's parameters match this "
        "accident (Brach 2016)."
    ]
    if scene:
        notes.append("The scene measurements below the inputs filter the samples.")
    return _table(
        "t-inputs",
        ["input", "symbol", "value or distribution", "unit", "source"],
        rows + scene,
        notes,
        widths=(27, 8, 22, 7, 36),
    )


def _projection(result) -> dict:
    """The projection type and each rule, attributed, with whether it decided the case."""
    p = result.projection
    h, b = p.launch_height, p.bonnet_edge_height
    height_rule = p.kind != "unknown"
    surface_decided = p.kind == "wrap" and b is not None and h <= b
    rules = [
        {
            "rule": "cg height h at or below the bonnet leading edge b: the pedestrian can be "
            "launched horizontally (forward projection); above it, a wrap",
            "by": RULE_SOURCE,
            "applied": "decided the case"
            if height_rule and not surface_decided
            else ("overridden by the next rule" if surface_decided else "not applicable: no b"),
        },
        {
            "rule": f"a launch surface at {math.degrees(BONNET_SURFACE):.0f}° or more from the "
            "vertical (a bonnet) makes the case a wrap, whatever h and b",
            "by": "the pedthrow project (not in Brach 2016)",
            "applied": "decided the case" if surface_decided else "did not apply",
        },
        {
            "rule": RULES[2][0],
            "by": RULES[2][1],
            "applied": ("applied" if result.options.get("sliding_rule") else "not applied")
            + (" (chosen)" if result.options.get("sliding_rule_chosen") else " (by projection)"),
        },
    ]
    return {
        "kind": p.kind,
        "uncertain": bool(p.uncertain),
        "reason": p.reason,
        "table": _table(
            "t-projection-rules",
            ["rule", "made by", "in this case"],
            [[x["rule"], x["by"], x["applied"]] for x in rules],
            widths=(48, 30, 22),
        ),
    }


def _monte_carlo(result) -> dict:
    pct, se = result.percentiles, result.percentile_se
    lab = labels(result.projection)
    rows = [
        [label, num(pct[q], 1), num(se.get(q), 2)]
        for q, label in ((5, "5th percentile"), (50, "median"), (95, "95th percentile"))
    ]
    n, ok = result.samples, int(result.valid.sum())
    share = 100.0 * ok / n
    filtered = ok < n
    meaning = [f"Meaning: {INTERVAL_MEANING}."]
    if filtered:
        meaning.append(
            f"After filtering: {n - ok} of {n} samples ({num(100 - share, 1)} %) were rejected "
            "(reasons below). The percentiles are conditional on admissibility and on the "
            "scene constraints: the accepted inputs are no longer independent nor distributed "
            "as stated (compare the accepted samples' inputs with the stated ones below)."
        )
    else:
        meaning.append("Every sample has an admissible solution: nothing was filtered.")
    rejected = _table(
        "t-rejected",
        ["reason", "samples", "share of all, %"],
        [[reason, str(k), num(100.0 * k / n, 1)] for reason, k in result.reasons.items()],
        numeric=(1, 2),
        widths=(64, 16, 20),
    )
    accepted_rows = []
    ok_mask = result.valid
    for name, v in result.draws.items():
        if not np.ndim(v):
            continue
        stated = result.inputs.get(name)
        vals = np.asarray(v)[ok_mask]
        q = np.percentile(vals, [5, 50, 95]) if vals.size else [math.nan] * 3
        k = 180 / math.pi if name in _ANGLES else 1.0
        accepted_rows.append(
            [
                _name(lab, name),
                _unit(name),
                _describe(name, stated) if stated is not None else "derived",
                *(sig(x * k) for x in q),
            ]
        )
    theta = result.launch_angle_percentiles_deg()
    return {
        "table": _table(
            "t-percentiles",
            ["quantity", "impact speed, km/h", "Monte Carlo SE, km/h"],
            rows,
            [
                "Standard errors by the order-statistic method (half the spread between the order "
                "statistics one binomial sd of the rank either side of the percentile)."
            ],
            numeric=(1, 2),
            widths=(40, 30, 30),
        ),
        "samples": n,
        "accepted": ok,
        "accepted_share": num(share, 1),
        "meaning": meaning,
        "rejected": rejected if result.reasons else None,
        "accepted_inputs": _table(
            "t-accepted-inputs",
            ["input", "unit", "stated", "accepted 5th pct", "accepted median", "accepted 95th pct"],
            accepted_rows,
            numeric=(3, 4, 5),
            widths=(28, 7, 26, 13, 13, 13),
        )
        if accepted_rows
        else None,
        "launch_angle": (
            f"Launch angle of the accepted samples: {num(theta[0], 1)}° to {num(theta[100], 1)}° "
            f"(5th to 95th percentile {num(theta[5], 1)}° to {num(theta[95], 1)}°)."
        ),
    }


def _search_limit(value_kmh: float) -> str:
    lo, hi = SPEED_BOUNDS[0] * KMH, SPEED_LIMIT * KMH  # the bracket grows up to SPEED_LIMIT
    tol = 10 * XATOL * KMH
    if value_kmh >= hi - tol:
        return f"at the search limit ({num(hi, 1)} km/h): the true value may be higher"
    if value_kmh <= lo + tol:
        return f"at the search limit ({num(lo, 1)} km/h): the true value may be lower"
    return "inside the search range"


NOT_UNIQUE = "not unique (ridge)"


def bounds_input_rows(b, lab: dict | None = None) -> list[list[str]]:
    """The uncertain inputs at the least and greatest speed of :func:`speed_bounds`, as
    shown: ``[name, unit, at the minimum, at the maximum]`` (angles in degrees). An input
    the bound does not determine (``b.not_unique``: optima of equal speed at different
    values) is shown as :data:`NOT_UNIQUE`, not as whichever point of the ridge the
    optimiser stopped at."""
    lab = lab or {}

    def cell(k, at, i):
        return NOT_UNIQUE if k in b.not_unique[i] else _shown(k, at[k])

    return [[_name(lab, k), _unit(k), cell(k, b.at_min, 0), cell(k, b.at_max, 1)] for k in b.at_min]


def _bounds(analysis) -> dict | None:
    b = analysis["bounds"]
    if b is None:
        return None
    d = b.as_dict()
    lab = labels(analysis["result"].projection)
    rows = [["impact speed", "km/h", num(b.speed_kmh_min, 1), num(b.speed_kmh_max, 1)]]
    rows += bounds_input_rows(b, lab)
    conv = tuple(b.converged)
    status = [
        [
            "optimiser",
            "converged" if conv[0] else "did not converge",
            "converged" if conv[1] else "did not converge",
        ],
        ["optimiser's message", b.message[0], b.message[1]],
        [
            "search range of the speed",
            _search_limit(b.speed_kmh_min),
            _search_limit(b.speed_kmh_max),
        ],
    ]
    for key, value in d.items():  # a limit status the analysis reports itself, shown as given
        if "limit" in key and isinstance(value, list | tuple) and len(value) == 2:
            status.append([key.replace("_", " "), str(value[0]), str(value[1])])
    ridge = sorted({_name(lab, k) for k in (*b.not_unique[0], *b.not_unique[1])})
    return {
        "ridge_note": (
            f"“{NOT_UNIQUE}”: the bound does not fix {' and '.join(ridge)}: optimiser runs "
            "from different starts reached the same speed with them at different values "
            "(for example where the throw depends only on γ − atan μ), so no single value "
            "is the input at that bound."
            if ridge
            else ""
        ),
        "meaning": d["bounds_meaning"][:1].upper() + d["bounds_meaning"][1:],
        "table": _table(
            "t-bounds",
            ["quantity", "unit", "at the minimum", "at the maximum"],
            rows,
            numeric=(2, 3),
            widths=(40, 12, 24, 24),
        ),
        "status": _table(
            "t-bounds-status", ["status", "minimum", "maximum"], status, widths=(30, 35, 35)
        ),
    }


def _which_ends(result, name: str, ends) -> str:
    """What the two values a formula was evaluated at are: the ends of the input's range,
    the 5th and 95th percentiles of its stated distribution (what
    :func:`pedthrow.analysis.reconstruct.reconstruct` uses), its 5th and 95th percentile over
    the samples, or (none of these) just the values used."""
    d = result.inputs.get(name)
    if d is None or not d.uncertain:
        return "fixed"
    lo, hi = (float(x) for x in ends)
    if np.allclose((lo, hi), d.box(name), rtol=1e-12, atol=0):
        return "the ends of its range"
    if np.allclose((lo, hi), (d.quantile(0.05, name), d.quantile(0.95, name)), rtol=1e-12, atol=0):
        return "the 5th and 95th percentiles of its stated distribution, not the ends of its range"
    draws = np.asarray(result.draws.get(name, ()))
    if draws.size and np.allclose((lo, hi), np.percentile(draws, [5, 95]), rtol=1e-12, atol=0):
        return "its 5th and 95th percentile over the samples, not the ends of its range"
    return "the values the analysis used"


def _wood_rows(throw_distance, projection) -> list[list[str]]:
    """Wood, Simms & Walsh (2005) Table 1 at the median throw distance: the mean speed and
    its 0.1-99.9 percentile band, each relation with where it applies to this case."""
    from pedthrow.model.formulas import wood_relations

    kind = getattr(projection, "kind", "unknown")
    rows = []
    for model, rel in wood_relations(float(throw_distance), kind).items():
        name = "wrap" if model == "wrap" else "forward projection"
        band = (
            f"{num(rel['mean_kmh'], 1)} (0.1–99.9 %: {num(rel['p0_1_kmh'], 1)} to "
            f"{num(rel['p99_9_kmh'], 1)})"
            if None not in (rel["mean_kmh"], rel["p0_1_kmh"], rel["p99_9_kmh"])
            else "not reached at this throw distance"
        )
        fits = {True: "applies to this case", False: "does not apply to this case"}.get(
            rel["applies"], "projection unknown"
        )
        rows.append(
            [
                f"Wood et al. (2005), {name} (real accidents)",
                "impact speed",
                band,
                f"{rel['applicability']}; {fits}",
            ]
        )
    return rows


def _type_one(result) -> dict:
    f = result.formulas
    toor = f.get("toor_araszewski_kmh")
    rows = [
        [
            "Toor–Araszewski (Brach 2016 Eq 8)",
            "impact speed",
            num(toor, 1) if toor is not None else "—",
            f["toor_araszewski_applies"],
        ]
    ]
    rows += _wood_rows(f["throw_distance"], result.projection)
    lo, hi = f["searle_min_kmh"], f["searle_max_kmh"]
    searle = (
        f"{num(lo, 1)} to {num(hi, 1)}"
        if math.isfinite(lo) and math.isfinite(hi)
        else "not computable (the slide would start before the launch: f_p h > s)"
    )
    rows.append(["Searle, minimum to maximum", "projection (launch) speed", searle, f["searle_is"]])
    imp = f.get("searle_impact_kmh")
    rows.append(
        [
            "Searle, as impact speed",
            "impact speed",
            f"{num(imp[0], 1)} to {num(imp[1], 1)}" if imp is not None else "—",
            f["searle_impact_note"],
        ]
    )
    fr, hl = f["searle_friction"], f["searle_launch_height_m"]
    f_ends = _which_ends(result, "ground_drag", fr)
    h_ends = _which_ends(result, "launch_height", hl)
    note = (
        f"Searle with f_p {num(fr[0], 3)} to {num(fr[1], 3)} ({f_ends}) and launch height "
        f"{num(hl[0], 3)} to {num(hl[1], 3)} m ({h_ends}) over "
        f"{num(f['searle_distance_m'], 2)} m from the launch point; the formulas are for a "
        "level road."
    )
    return _table(
        "t-type1",
        ["relation", "speed of", "km/h", "applies to"],
        rows,
        [note],
        numeric=(2,),
        widths=(22, 17, 14, 47),
    )


def _generic_value(key: str, value) -> str:
    if value is None:
        return "—"
    if isinstance(value, str):
        return value
    if (
        isinstance(value, list | tuple)
        and len(value) == 2
        and all(isinstance(x, int | float) for x in value)
    ):
        dec = 1 if key.endswith("_kmh") else 3
        return f"{num(value[0], dec)} to {num(value[1], dec)}"
    if isinstance(value, int | float | np.number):
        return num(value, 1) if key.endswith("_kmh") else sig(value)
    if isinstance(value, dict):
        return "; ".join(f"{k}: {_generic_value(str(k), v)}" for k, v in value.items())
    return str(value)


def _further_relations(result) -> list[dict]:
    """Every relation the result carries beyond Toor–Araszewski and Searle (e.g. Wood et
    al. 2005), shown as given: one table per formula-key prefix, keys in the result's order."""
    groups: dict[str, list] = {}
    for key, value in result.formulas.items():
        if key in _KNOWN_FORMULA_KEYS:
            continue
        prefix = key.split("_", 1)[0]
        unit = "km/h" if key.endswith("_kmh") else ("m" if key.endswith("_m") else "")
        groups.setdefault(prefix, []).append(
            [
                key.replace("_", " ").removesuffix(" kmh").removesuffix(" m"),
                unit,
                _generic_value(key, value),
            ]
        )
    extra = getattr(result, "relations", None)
    if isinstance(extra, dict):
        for name, rel in extra.items():
            items = rel.items() if isinstance(rel, dict) else [("value", rel)]
            groups.setdefault(str(name), []).extend(
                [
                    [
                        str(k).replace("_", " "),
                        "km/h" if str(k).endswith("_kmh") else "",
                        _generic_value(str(k), v),
                    ]
                    for k, v in items
                ]
            )
    return [
        _table(f"t-relation-{name}", ["quantity", "unit", "value"], rows, widths=(45, 12, 43))
        for name, rows in groups.items()
    ]


def _sensitivity(analysis) -> dict | None:
    sens = analysis.get("sensitivity")
    if sens is None or not len(sens):
        return None
    rows = []
    lab = labels(analysis["result"].projection)
    for s in sens.itertuples():
        k = 180 / math.pi if s.input in _ANGLES else 1.0
        rows.append(
            [
                _name(lab, s.input),
                _unit(s.input),
                sig(s.low_value * k),
                sig(s.high_value * k),
                num(s.speed_kmh_at_low, 1),
                num(s.speed_kmh_at_high, 1),
                num(s.swing_kmh, 1),
            ]
        )
    return _table(
        "t-sensitivity",
        [
            "input",
            "unit",
            "5th pct value",
            "95th pct value",
            "speed at 5th, km/h",
            "speed at 95th, km/h",
            "swing, km/h",
        ],
        rows,
        [
            "Each input at the 5th and 95th percentile of the accepted samples, the others at "
            "their medians, largest swing first; n/a where that end is inadmissible."
        ],
        numeric=(2, 3, 4, 5, 6),
        widths=(26, 7, 12, 12, 15, 15, 13),
    )


def _priors(analysis) -> str | None:
    """The named prior set the inputs were drawn from, with its source, if the analysis
    says (``analysis["priors"]`` or the result's ``options["priors"]``): a text, or a
    mapping shown as ``key: value`` pairs."""
    priors = analysis.get("priors", analysis["result"].options.get("priors"))
    if priors is None:
        return None
    if isinstance(priors, dict):
        return "; ".join(f"{k}: {v}" for k, v in priors.items())
    return str(priors)


def report_context(
    analysis: dict, *, title: str, command: str, case_sha256: str | None = None
) -> dict:
    """Everything the template shows, as strings and tables (no figures).

    Parameters
    ----------
    analysis : dict
        From :func:`pedthrow.cli.speed.analyse`, with ``sensitivity`` (a DataFrame of
        :func:`pedthrow.analysis.reconstruct.sensitivity`, or None).
    title, command : str
        The report's title and the command that reproduces it.
    case_sha256 : str, optional
        SHA-256 of the case file's bytes, shown beside the inputs' digest.
    """
    r = analysis["result"]
    i = median_sample(r)
    inputs_i = _sample_inputs(r, i)
    median_rows = [
        [
            _name(labels(r.projection), k),
            _unit(k),
            _shown(k, v),
        ]
        for k, v in inputs_i.items()
    ]
    return {
        "title": title,
        "version": __version__,
        "command": command,
        "digest": inputs_digest(r),
        "case_sha256": case_sha256,
        "priors": _priors(analysis),
        "samples": r.samples,
        "seed": r.seed,
        "inputs": _inputs_table(analysis),
        "projection": _projection(r),
        "mc": _monte_carlo(r),
        "bounds": _bounds(analysis),
        "type1": _type_one(r),
        "wrap_searle": SEARLE_MEANING.get(r.projection.kind, SEARLE_MEANING["unknown"]),
        "further": _further_relations(r),
        "sensitivity": _sensitivity(analysis),
        "median_sample": {
            "index": i,
            "speed": num(r.speed_kmh[i], 1),
            "table": _table(
                "t-median-sample",
                ["input", "unit", "value"],
                median_rows,
                numeric=(2,),
                widths=(60, 15, 25),
            ),
        },
        "warnings": once(r.warnings),
        "not_covered": NOT_COVERED,
    }


# --- figures ---------------------------------------------------------------------------------


def _median_case(analysis: dict, i: int):
    """Sample ``i`` run through the full model at its solved speed."""
    from pedthrow.model.throw import throw

    r = analysis["result"]
    a = _sample_inputs(r, i)
    res = throw(
        r.speed_kmh[i] / KMH,
        a["vehicle_mass"],
        a["pedestrian_mass"],
        a["impact_angle"],
        a["restitution"],
        a["impulse_ratio"],
        a["ground_drag"],
        a["launch_height"],
        a["vehicle_decel"],
        contact_distance=a["contact_distance"],
        uniform_distance=a["uniform_distance"],
        gravity=a["gravity"],
        contact_decel=a.get("contact_decel"),
        road_grade=a.get("road_grade", 0.0),
    )
    return res


def _png(fig) -> str:
    buf = io.BytesIO()
    fig.savefig(buf, format="png", dpi=150, bbox_inches="tight", metadata=_PNG_META)
    return base64.b64encode(buf.getvalue()).decode("ascii")


def figures(analysis: dict) -> list[dict]:
    """The figures as ``{id, caption, drawn_from, sample, png}`` (``png`` base64): the speed
    distribution, the sensitivity tornado, the trajectory of the median sample."""
    import matplotlib as mpl
    from matplotlib.figure import Figure

    from pedthrow.present.plotting import STYLE, plot_case

    r, b = analysis["result"], analysis["bounds"]
    out = []
    p = r.percentiles
    with mpl.rc_context({**STYLE, "font.family": "DejaVu Sans"}):
        fig = Figure(figsize=(6.7, 3.4))
        ax = fig.add_subplot()
        speeds = np.round(r.speed_kmh[r.valid], 6)  # drawn to a fixed precision
        ax.hist(speeds, bins=80, color="C0", alpha=0.6, label="accepted samples")
        ax.axvspan(p[5], p[95], color="C0", alpha=0.12, label="5th–95th percentile")
        ax.axvline(p[50], color="C0", lw=2, label=f"median {num(p[50], 1)} km/h")
        if b is not None:
            for v in (b.speed_kmh_min, b.speed_kmh_max):
                ax.axvline(v, color="k", lw=1.2)
            ax.plot(
                [],
                [],
                color="k",
                label=f"bounds {num(b.speed_kmh_min, 1)}–{num(b.speed_kmh_max, 1)} km/h",
            )
        f = r.formulas
        if f["toor_araszewski_kmh"] is not None:
            ax.axvline(f["toor_araszewski_kmh"], color="C2", ls="--", label="Toor–Araszewski")
        if f["searle_impact_kmh"] is not None:
            for v in f["searle_impact_kmh"]:
                ax.axvline(v, color="C3", ls=":")
            ax.plot([], [], color="C3", ls=":", label="Searle as impact speed")
        ax.set(xlabel="impact speed, km/h", ylabel="samples")
        ax.legend(loc="upper right", fontsize=7)
        out.append(
            {
                "id": "fig-speed",
                "caption": "Impact speed of the accepted samples, with the 5th–95th "
                "percentile band, the median, the bounds and the Type I formulas that apply "
                "as impact speeds. The band is input-propagated, not a confidence interval.",
                "drawn_from": f"all {int(r.valid.sum())} accepted samples",
                "sample": "accepted",
                "png": _png(fig),
            }
        )
        sens = analysis.get("sensitivity")
        if sens is not None and len(sens):
            fig = Figure(figsize=(6.7, 0.9 + 0.4 * len(sens)))
            ax = fig.add_subplot()
            # the bars swing about the speed with every input at its median, not the samples'
            # median (the model is not linear: the two differ)
            mid = speed_at_medians(r)
            centre = f"the speed with every input at its median, {num(mid, 1)} km/h"
            if not np.isfinite(mid):
                mid = p[50]
                centre = f"the samples' median, {num(mid, 1)} km/h (the medians are inadmissible)"
            for k, s in enumerate(sens.itertuples()):
                for v, colour in ((s.speed_kmh_at_low, "C1"), (s.speed_kmh_at_high, "C0")):
                    if np.isfinite(v):
                        ax.barh(k, v - mid, left=mid, color=colour, alpha=0.8)
            ax.set_yticks(range(len(sens)), [_LABEL.get(k, (k, ""))[1] or k for k in sens.input])
            ax.invert_yaxis()
            ax.axvline(mid, color="k", lw=0.8)
            ax.set(
                xlabel="impact speed, km/h (orange: input at its 5th pct, blue: at its 95th)",
                ylabel="input",
            )
            out.append(
                {
                    "id": "fig-sensitivity",
                    "caption": "Sensitivity: the speed with each input at its 5th and 95th "
                    "percentile, the others at their medians (the sensitivity table); the bars "
                    f"start from {centre} (the line).",
                    "drawn_from": "the sensitivity table (one input at a time about the median)",
                    "sample": "sensitivity",
                    "png": _png(fig),
                }
            )
        i = median_sample(r)
        res = _median_case(analysis, i)
        fig = Figure(figsize=(8.0, 3.3))
        ax1, ax2 = fig.subplots(1, 2)
        plot_case(ax1, ax2, res)
        ax1.legend(loc="best", fontsize=7)  # clear of the flight arc
        stand_in = (
            " The vehicle's rest position uses a stand-in a_2 (not given)."
            if analysis.get("omit")
            else ""
        )
        out.append(
            {
                "id": "fig-trajectory",
                "caption": f"Trajectory of sample {i}, the accepted sample nearest the median "
                f"({num(r.speed_kmh[i], 1)} km/h; median {num(p[50], 1)} km/h; its inputs in "
                "the table below): the pedestrian's cg path with the vehicle's rest position, "
                "and both against time." + stand_in,
                "drawn_from": f"sample {i}, the accepted sample nearest the median",
                "sample": str(i),
                "speed": num(r.speed_kmh[i], 1),
                "png": _png(fig),
            }
        )
    return out


# --- rendering and writing -------------------------------------------------------------------


def _environment():
    import jinja2

    return jinja2.Environment(
        loader=jinja2.FileSystemLoader(TEMPLATES),
        autoescape=True,
        undefined=jinja2.StrictUndefined,
        trim_blocks=True,
        lstrip_blocks=True,
        keep_trailing_newline=True,
    )


def _fonts_dir() -> Path:
    import matplotlib

    return Path(matplotlib.get_data_path(), "fonts", "ttf").resolve()


def render_html(context: dict, figs: list[dict], *, medium: str) -> str:
    """The template rendered for ``medium`` ``"html"`` (a browser) or ``"pdf"`` (xhtml2pdf:
    A4 page rules, footer frame and embedded fonts); the body is the same for both."""
    env = _environment()
    css = (TEMPLATES / "case_report.css").read_text(encoding="utf-8")
    fonts = _fonts_dir().as_posix() if medium == "pdf" else ""
    return env.get_template(TEMPLATE).render(
        **context, figures=figs, css=css, medium=medium, fonts=fonts
    )


def pdf_bytes(document: str) -> bytes:
    """The PDF of a document rendered for ``medium="pdf"``: A4, fixed metadata and IDs."""
    from reportlab import rl_config
    from xhtml2pdf import pisa
    from xhtml2pdf.config.resources import ResourceAccessPolicy

    policy = ResourceAccessPolicy(allow_remote=False, base_dir=_fonts_dir())
    saved = rl_config.invariant
    rl_config.invariant = 1  # fixed creation date and document ID: byte-identical reruns
    try:
        buf = io.BytesIO()
        status = pisa.CreatePDF(
            document, dest=buf, encoding="utf-8", resource_policy=policy, raise_exception=True
        )
    finally:
        rl_config.invariant = saved
    if status.err:
        raise RuntimeError(f"xhtml2pdf reported {status.err} error(s) typesetting the report")
    return buf.getvalue()


def _write_outputs(files: dict[Path, bytes]) -> None:
    """The one place the report touches the disk: the folder, then every file, bytes as
    given (everything is rendered before this is called)."""
    for path in files:
        path.parent.mkdir(parents=True, exist_ok=True)
    write_all(files)  # atomic, all or nothing (pedthrow.files)


def write_case_report(
    analysis: dict,
    out_dir,
    *,
    name: str,
    title: str,
    command: str,
    case_sha256: str | None = None,
):
    """Write ``NAME.html`` and ``NAME.pdf`` into ``out_dir``; return both paths.

    Parameters
    ----------
    analysis : dict
        From :func:`pedthrow.cli.speed.analyse`: ``result`` (Reconstruction), ``bounds``
        (Bounds or None), ``sources`` (input -> where it came from), ``omit``.
    out_dir : path
        Created if missing.
    name, title : str
        File stem and report title.
    command : str
        The one command that reproduces the report.
    case_sha256 : str, optional
        SHA-256 of the case file, shown in the report.
    """
    out = Path(out_dir)
    analysis = dict(analysis)
    r = analysis["result"]
    if "sensitivity" not in analysis:
        analysis["sensitivity"] = sensitivity(r) if r.draws and r.valid.sum() > 2 else None
    context = report_context(analysis, title=title, command=command, case_sha256=case_sha256)
    figs = figures(analysis)
    html_text = render_html(context, figs, medium="html")
    pdf = pdf_bytes(render_html(context, figs, medium="pdf"))
    html_path, pdf_path = out / f"{name}.html", out / f"{name}.pdf"
    _write_outputs({html_path: html_text.encode("utf-8"), pdf_path: pdf})
    return html_path, pdf_path
