"""``pedthrow speed``: impact speed from a measured throw distance (Monte Carlo, bounds)."""

from __future__ import annotations

import math
import shlex
import sys
import warnings

import numpy as np

from pedthrow.cli.common import (
    UsageError,
    add_case_options,
    add_vehicle_convention_option,
    check_speed_inputs,
    distribution,
    dump_json,
    keep_freed_memory,
    nonnegative_int,
    resolve,
)
from pedthrow.cli.scene import (
    NOT_COVERED_HELP,
    add_scene_options,
    apply_scene,
    input_sources,
    median,
    prepare_scene,
)
from pedthrow.paper.sheet import VEHICLE_DECEL_ROWS

DESCRIPTION = (
    "Impact speed from a measured throw distance: the enhanced Han-Brach model solved over a "
    "seeded Monte Carlo of the uncertain inputs. For a forward projection (or an unknown one) "
    "samples with μ above the critical impulse ratio μ_c are rejected and counted "
    "(--allow-sliding-reversal keeps them); for a wrap, where μ is an effective value, they "
    "are kept and the share μ <= μ_c would reject is reported (--require-no-sliding-reversal "
    "applies it). The 5th-95th percentiles are the input ranges propagated through the model "
    "(inputs drawn independently, model assumed exact), conditional on admissibility and the "
    "scene constraints, not a confidence interval; --bounds adds the deterministic minimum and "
    "maximum over the input box. Speeds are searched up to 1000 km/h; a sample or bound beyond "
    "that is reported at the search limit. e, μ and f_p not given default to the calibrated "
    "priors fitted to real accidents (--priors; docs/reconstruction-priors.md). " + NOT_COVERED_HELP
)


PRIOR_CHOICES = ("calibrated", "calibrated-wrap", "calibrated-forward", "none")
PRIOR_PARAMETERS = ("restitution", "impulse_ratio", "ground_drag")


def register(sub) -> None:
    p = sub.add_parser(
        "speed",
        help="impact speed from a measured throw distance, with input-propagated percentiles",
        description=DESCRIPTION,
    )
    p.add_argument(
        "--throw-distance",
        type=distribution,
        required=True,
        metavar="M|LOW:HIGH|...",
        help="measured throw distance [m], optionally with its uncertainty",
    )
    p.add_argument(
        "--launch-angle-deg",
        "--launch-angle",
        dest="launch_angle",
        type=distribution,
        metavar="DEG|LOW:HIGH|...",
        help="measured launch angle [deg]: sets μ = tan(γ - θ)",
    )
    p.add_argument(
        "--impulse-ratio-fraction",
        type=distribution,
        metavar="K|LOW:HIGH|...",
        help="μ as a fraction k of the critical ratio μ_c of each sample (0 to 1; for fronts "
        "near vertical): instead of --impulse-ratio",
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
        "--rest-gap",
        type=float,
        metavar="M",
        help="measured rest gap d = vehicle rest minus pedestrian rest along the road [m] "
        "(negative when the vehicle stops short of the pedestrian)",
    )
    p.add_argument(
        "--rest-gap-tolerance",
        type=float,
        default=0.5,
        metavar="M",
        help="accepted difference from --rest-gap [m] (default 0.5)",
    )
    p.add_argument(
        "--bounds",
        action="store_true",
        help="also the deterministic minimum and maximum impact speed over the input box",
    )
    rule = p.add_mutually_exclusive_group()
    rule.add_argument(
        "--allow-sliding-reversal",
        action="store_true",
        help="keep samples with μ above the critical impulse ratio μ_c (outside the paper's "
        "regime; the default for a wrap)",
    )
    rule.add_argument(
        "--require-no-sliding-reversal",
        action="store_true",
        help="reject samples with μ above μ_c whatever the projection (the default for a "
        "forward or unknown projection; for a wrap, where μ is an effective value, the rule "
        "is reported but not applied unless this is given)",
    )
    p.add_argument(
        "--priors",
        choices=PRIOR_CHOICES,
        default="calibrated",
        help="distributions of e, μ and f_p not given as options: 'calibrated' (default: "
        "calibrated-wrap or calibrated-forward by the projection type), 'calibrated-wrap', "
        "'calibrated-forward' (data/priors/calibrated_priors.csv, fitted to Wood, Simms & Walsh "
        "2005; docs/reconstruction-priors.md), or 'none' (every one must be given); an option "
        "given overrides its prior",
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
    add_scene_options(p, uncertain=True)
    add_vehicle_convention_option(p)  # used with --vehicle-travel and --rest-gap
    p.set_defaults(func=run)


# The range flags a calibrated prior's own range would raise, and the input each is about: a
# prior's range is the evidence's (e from 0, f_p from Wood et al.'s measured spread), so it is
# said once instead of being flagged against the usual band as if a user had typed it.
_RANGE_FLAGS = (("restitution", "e range reaches a bound"), ("ground_drag", "f_p "))


def _prior_ranges_not_flagged(result, sources) -> None:
    from_prior = {k for k, s in sources.items() if str(s).startswith("prior ")}
    dropped = [
        name
        for name, start in _RANGE_FLAGS
        if name in from_prior and any(w.startswith(start) for w in result.warnings)
    ]
    if not dropped:
        return
    result.warnings[:] = [
        w
        for w in result.warnings
        if not any(w.startswith(start) for name, start in _RANGE_FLAGS if name in dropped)
    ]
    names = " and ".join({"restitution": "e", "ground_drag": "f_p"}[n] for n in dropped)
    result.warnings.append(
        f"{names} drawn from the calibrated prior (data/priors/calibrated_priors.csv, Wood et "
        "al. 2005): its range is the evidence's, so it is not flagged against the usual band"
    )


def analyse(args) -> dict:
    """Run the reconstruction of ``args``: result, bounds (if asked), inputs and their sources."""
    from pedthrow.analysis.reconstruct import SPEED_BOUNDS, SPEED_LIMIT, reconstruct, speed_bounds
    from pedthrow.cli.scene import bonnet_edge_height

    prepare_scene(args)
    derived_mu = args.launch_angle is not None or args.impulse_ratio_fraction is not None
    if args.launch_angle is not None and args.impulse_ratio_fraction is not None:
        raise UsageError(
            "pedthrow: error: give --launch-angle or --impulse-ratio-fraction, not both"
        )
    if derived_mu and args.impulse_ratio is not None:
        raise UsageError(
            "pedthrow: error: --impulse-ratio is set by --launch-angle or --impulse-ratio-fraction;"
            " give one of them"
        )
    not_needed = ("speed_kmh",) + (("impulse_ratio",) if derived_mu else ())
    priors = getattr(args, "priors", "none")
    if priors != "none":
        not_needed += PRIOR_PARAMETERS
    measured = [
        what
        for what, value in (("vehicle travel", args.vehicle_travel), ("rest gap", args.rest_gap))
        if value is not None
    ]
    needs = (
        f"a measured {' and '.join(measured)} need{'s' if len(measured) == 1 else ''} a_2"
        if measured
        else ""
    )
    case = resolve(args, not_needed=not_needed, need_vehicle_decel=needs)
    kw = case.model_kwargs()
    # a stand-in a_2 (not given, and nothing asked for needs it) is not shown
    omit = () if case.has_vehicle_decel else VEHICLE_DECEL_ROWS
    apply_scene(args, kw)
    sources = input_sources(args)
    if args.launch_angle is not None:
        kw["launch_angle"] = args.launch_angle.scaled(math.pi / 180)
        kw.setdefault("impulse_ratio", 0.0)  # replaced per sample by tan(γ - θ)
        sources["launch_angle"] = "user"
        sources["impulse_ratio"] = "from the launch angle: μ = tan(γ - θ)"
    if args.impulse_ratio_fraction is not None:
        kw["impulse_ratio_fraction"] = args.impulse_ratio_fraction
        kw.setdefault("impulse_ratio", 0.0)  # replaced per sample by k μ_c
        sources["impulse_ratio_fraction"] = "user"
        sources["impulse_ratio"] = "from the fraction of the critical ratio: μ = k μ_c"
    sources["throw_distance"] = "user"
    b, _ = bonnet_edge_height(args)
    if priors != "none":
        _apply_priors(priors, kw, case.kw, sources, b, derived_mu)
    check_speed_inputs(kw, (SPEED_BOUNDS[0], SPEED_LIMIT), omit)
    allow = None  # by projection
    if args.allow_sliding_reversal:
        allow = True
    elif args.require_no_sliding_reversal:
        allow = False
    with np.errstate(all="ignore"):  # overflow refused above; a formula's is shown as such
        result = reconstruct(
            args.throw_distance,
            **kw,
            vehicle_travel=args.vehicle_travel,
            vehicle_travel_tolerance=args.vehicle_travel_tolerance,
            rest_gap=args.rest_gap,
            rest_gap_tolerance=args.rest_gap_tolerance,
            allow_sliding_reversal=allow,
            bonnet_edge_height=b,
            vehicle_convention=args.vehicle_convention,
            samples=args.samples,
            seed=args.seed,
        )
    angle = getattr(args, "bonnet_angle", None)
    if (
        getattr(args, "bonnet_angle_from_horizontal", None) is None
        and angle is not None
        and result.projection.kind == "wrap"
    ):
        from pedthrow.analysis.plausibility import bonnet_angle_warning

        if not hasattr(angle, "kind"):
            hi = float(angle)
        else:  # a range's upper end; a normal's mean (its params are the mean and the sd)
            hi = angle.params[0] if angle.kind == "normal" else angle.params[-1]
        flag = bonnet_angle_warning(result.projection, hi)
        if flag:
            result.warnings.append(flag)
    _prior_ranges_not_flagged(result, sources)
    for dest in ("contact_distance", "vehicle_decel"):
        src = sources.get(dest, "")
        if src.startswith("preset") and "Appendix" in src:
            result.warnings.append(
                f"{dest} comes from {src}: the value of one published case, not measured for "
                "this one"
            )
    bounds = None
    if args.bounds and result.valid.any():
        with np.errstate(all="ignore"):  # an optimiser's step into overflow is not an answer
            bounds = speed_bounds(result)
    if omit:
        sources.pop("vehicle_decel", None)
    return {"result": result, "bounds": bounds, "kw": kw, "sources": sources, "omit": omit}


def _apply_priors(priors, kw, given, sources, b, derived_mu) -> None:
    """Fill e, μ (as k = μ / μ_c) and f_p that no option, sheet or preset gave from the
    calibrated prior (:mod:`pedthrow.analysis.calibrate`), chosen by the projection type."""
    missing = [k for k in PRIOR_PARAMETERS if k not in given]
    if derived_mu and "impulse_ratio" in missing:
        missing.remove("impulse_ratio")  # μ follows from the launch angle or the fraction
    if not missing:
        return
    from pedthrow.analysis.calibrate import PRIORS_FILE, read_priors
    from pedthrow.analysis.plausibility import classify_projection

    name = priors
    if priors == "calibrated":
        proj = classify_projection(
            median(kw["launch_height"], "launch_height"),
            b,
            median(kw["impact_angle"], "impact_angle"),
        )
        if proj.kind not in ("wrap", "forward"):
            raise UsageError(
                f"pedthrow: error: --priors calibrated needs the projection type, which is "
                f"{proj.kind} ({proj.reason}); give --priors calibrated-wrap or "
                "calibrated-forward, or --" + " --".join(k.replace("_", "-") for k in missing)
            )
        name = f"calibrated-{proj.kind}"
    prior = read_priors()[name]
    label = f"prior {name} (data/priors/{PRIORS_FILE.name}, Wood et al. 2005)"
    for key in missing:
        if key == "impulse_ratio" and "impulse_ratio_fraction" in prior.dists:
            kw["impulse_ratio_fraction"] = prior.dists["impulse_ratio_fraction"]
            kw["impulse_ratio"] = 0.0  # replaced per sample by k μ_c
            sources["impulse_ratio_fraction"] = label
            sources["impulse_ratio"] = "from the prior's fraction of the critical ratio: μ = k μ_c"
        else:
            kw[key] = prior.dists[key]
            sources[key] = label


def as_json(out: dict) -> dict:
    """The JSON object of ``pedthrow speed``: valid JSON, ``null`` where a value does not exist
    (the percentiles when no sample has a solution, a formula that overflows)."""
    result = out["result"]
    d = result.as_dict()
    if out["omit"]:
        d["inputs"] = {k: v for k, v in d["inputs"].items() if k != "vehicle_decel"}
    if not result.valid.any():
        d.update({k: None for k in d if k.startswith("speed_kmh_p")})
    # a standard error needs two accepted samples: null, not NaN, where it does not exist
    d.update({k: _finite_or_none(v) for k, v in d.items() if k.startswith("speed_kmh_p")})
    d["formulas"] = {k: _finite_or_none(v) for k, v in d["formulas"].items()}
    d["formulas"].update(type_one_extra(result))
    if out["bounds"] is not None:
        d.update(out["bounds"].as_dict())
    d["input_sources"] = out["sources"]
    return d


def type_one_extra(result) -> dict:
    """Wood, Simms & Walsh (2005) at the median throw distance, both projections with their
    0.1-99.9 bands and applicability, and what Searle's minimum means for the impact speed
    here (for ``speed`` and the case report)."""
    from pedthrow.model.formulas import SEARLE_AS_IMPACT, wood_relations

    kind = result.projection.kind if result.projection is not None else "unknown"
    s = result.formulas["throw_distance"]
    return {
        "wood_2005": wood_relations(s, kind),
        "searle_min_as_impact_speed": SEARLE_AS_IMPACT.get(
            kind, "projection unknown: " + "; ".join(SEARLE_AS_IMPACT.values())
        ),
    }


def _finite_or_none(value):
    if isinstance(value, float):
        return value if math.isfinite(value) else None
    if isinstance(value, list):
        return [_finite_or_none(v) for v in value]
    return value


def command_line(argv) -> str:
    return "pedthrow " + " ".join(shlex.quote(a) for a in argv)


def _print_type_one(result) -> None:
    """The Type I formulas' lines for the same throw distance: Toor-Araszewski, Searle, Wood."""
    f = result.formulas
    toor = (
        f"{_kmh(f['toor_araszewski_kmh'])} ({f['toor_araszewski_applies']})"
        if f["toor_araszewski_kmh"] is not None
        else f["toor_araszewski_applies"]
    )
    print(f"  Type I, same throw distance: Toor-Araszewski {toor}")
    searle = (f["searle_min_kmh"], f["searle_max_kmh"])
    print(
        (
            f"    Searle {_num(searle[0], 1)} to {_kmh(searle[1])}: "
            if all(math.isfinite(x) for x in searle)
            else "    Searle: not computable here: "
        )
        + f"{f['searle_is']} (friction, 5th to 95th percentile, {f['searle_friction'][0]:.2f} to "
        f"{f['searle_friction'][1]:.2f}, launch height, 5th to 95th percentile, "
        f"{f['searle_launch_height_m'][0]:.2f} to "
        f"{f['searle_launch_height_m'][1]:.2f} m)"
    )
    extra = type_one_extra(result)
    print(f"    {extra['searle_min_as_impact_speed']}")
    for model, w in extra["wood_2005"].items():
        label = {True: "applies", False: "not applicable here", None: "projection unknown"}
        if w["mean_kmh"] is None:
            print(f"    Wood et al. (2005) {model}: not defined at this throw distance")
            continue
        band = (
            f"{_num(w['p0_1_kmh'], 1)} to {_num(w['p99_9_kmh'], 1)}"
            if w["p0_1_kmh"] is not None
            else f"below {_num(w['p99_9_kmh'], 1)}"
        )
        print(
            f"    Wood et al. (2005) {model}: mean {_num(w['mean_kmh'], 1)} km/h, 0.1-99.9 "
            "percentile "
            f"{band} km/h ({label[w['applies']]}; {w['applicability']})"
        )
    if f["searle_impact_kmh"] is not None:
        lo, hi = f["searle_impact_kmh"]
        print(
            f"    as impact speed: {_num(lo, 1)} to {_num(hi, 1)} km/h ({f['searle_impact_note']})"
        )


def run(args) -> int:
    from pedthrow.analysis.reconstruct import (
        INTERVAL_MEANING,
        KMH,
        RANGES,
        SPEED_LIMIT,
        sensitivity_rows,
    )

    keep_freed_memory()  # this process is the command's: arrays freed are reused (faster)
    out = analyse(args)
    result, bounds, sources = out["result"], out["bounds"], out["sources"]
    for w in result.warnings:
        print(f"pedthrow: warning: {w}", file=sys.stderr)
    if args.json:
        print(dump_json(as_json(out)))
        return 0
    p, se = result.percentiles, result.percentile_se
    print("Impact speed from throw distance (enhanced Han-Brach model, Monte Carlo)")
    for name, d in result.inputs.items():
        if name == "vehicle_decel" and out["omit"]:
            print("  vehicle_decel      not given (not needed: x_L = 0, no travel or rest gap)")
            continue
        if name in ("impact_angle", "launch_angle", "road_grade"):
            d, unit = d.scaled(180 / math.pi), "deg"
        else:
            unit = RANGES[name][4]
        src = sources.get({"impact_angle": "bonnet_angle"}.get(name, name), "")
        print(f"  {name:<18} {d.describe(unit):<40} {src}")
    print(f"  projection: {result.projection.kind} ({result.projection.reason})")
    print(
        f"  samples {result.samples}, seed {result.seed}; without an admissible solution: "
        f"{result.samples_without_solution}"
    )
    for reason, count in result.reasons.items():
        print(f"    {count:>8}  {reason}")

    def at(q):
        if p[q] == math.inf:
            return f"≥ {SPEED_LIMIT * KMH:.0f} (search limit)"
        if not math.isfinite(se[q]):  # one accepted sample, or an order statistic at the limit
            return f"{_num(p[q], 1)} (SE not available)"
        return f"{_num(p[q], 1)} ± {_num(se[q], 2)}"

    solved = result.accepted > 0
    if solved:
        print(f"  speed, km/h: 5th {at(5)}   median {at(50)}   95th {at(95)}  (± Monte Carlo SE)")
        print("  meaning: " + INTERVAL_MEANING)
        print("  " + result.acceptance())
    else:
        print("  speed, km/h: none (no sample has an admissible solution; reasons above)")
    if result.samples_above_limit:
        print(
            f"  {result.samples_above_limit} samples need more than the search limit "
            f"({SPEED_LIMIT * KMH:.0f} km/h): ranked above every other"
        )
    print("  admissibility μ <= μ_c: " + _rule_line(result))
    if bounds is not None:
        print(
            f"  bounds over the input box: min {bounds.describe('min')}, "
            f"max {bounds.describe('max')}"
        )
    if result.valid.any():
        th = result.launch_angle_percentiles_deg()
        print(f"  launch angle of the accepted samples: {th[5]:.1f} to {th[95]:.1f} deg (5th-95th)")
    _print_type_one(result)
    if result.draws and result.valid.sum() > 2:
        print(
            "  sensitivity (speed with each input at its 5th / 95th percentile, others at median):"
        )

        def kmh(x, width=7):
            return f"{x:{width}.1f}" if math.isfinite(x) else "inadmissible".rjust(width)

        with warnings.catch_warnings():  # a constant input has no rank correlation (NaN, unused)
            warnings.simplefilter("ignore", RuntimeWarning)
            table = sensitivity_rows(result, rank_correlation=False)  # what is printed
        for r in table:
            print(
                f"    {r['input']:<18} {kmh(r['speed_kmh_at_low'])} {kmh(r['speed_kmh_at_high'])}  "
                f"swing {kmh(r['swing_kmh'], 5)} km/h"
            )
    return 0


def _rule_line(result) -> str:
    """Whether μ <= μ_c was applied, why, and (where not) what it would have rejected."""
    rule = result.sliding_rule
    kind = result.projection.kind if result.projection is not None else "unknown"
    if not rule:
        how = "required" if result.options.get("sliding_rule_chosen") else f"{kind} projection"
        return f"applied ({how})"
    if result.options.get("sliding_rule_chosen"):
        return "not applied (--allow-sliding-reversal)"
    k, m = rule["would_reject"], rule["accepted"]
    share = f" ({100 * k / m:.1f} %)" if m else ""
    th = ", ".join(f"{t:.1f}° at e = {e}" for e, t in rule["theta_min_deg"].items())
    return (
        f"not applied ({kind}: μ is an effective value); it would reject {k} of {m} accepted "
        f"samples{share}, needing θ >= θ_min(e) = {th}; --require-no-sliding-reversal applies it"
    )


def _num(value: float, decimals: int) -> str:
    """Fixed decimals for ordinary magnitudes, three significant digits for extreme ones."""
    return f"{value:.{decimals}f}" if abs(value) < 1e7 else f"{value:.3g}"


def _kmh(value: float) -> str:
    return f"{_num(value, 1)} km/h" if math.isfinite(value) else "too large to compute"
