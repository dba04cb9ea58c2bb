"""Impact speed from a measured throw distance: admissible samples, percentiles named for
what they are, and deterministic bounds.

The Type II model (:mod:`pedthrow.model.throw`) is solved for the vehicle speed ``v_c`` that
gives the measured throw distance ``s_p``. Any input may be uncertain: a fixed value,
a uniform range, a triangular or a normal distribution (truncated at mean ± 3 sd and at
the input's physical range). A seeded Monte Carlo draws the inputs, solves every sample at
once (``scipy.optimize.elementwise.find_root``, Chandrupatla's bracketing method, over
arrays, on the lean equation :func:`pedthrow.model.throw._throw_distance_equation`), and
returns the speed distribution with its percentiles.

The run is done in the four steps its functions are named for: **draw** the inputs
(:func:`_draw_chunk`, one seeded generator per block of :data:`BLOCK` samples, all spawned
from one ``numpy.random.SeedSequence(seed)``), **solve** (:func:`_solve`), **filter**
(admissibility in :func:`_solve`, the scene in :func:`_filter_scene`) and **summarise**
(:class:`_Tally`, :func:`_summarise`). Memory is bounded whatever ``samples`` is: inputs
are drawn and solved one chunk at a time, the per-sample arrays of the result hold the
first :data:`RETAIN` samples, and the percentiles over more samples come from the accepted
speeds kept as float32 (4 bytes a sample; see :data:`PERCENTILE_METHOD`). The same seed
gives the same numbers whatever the chunk size.

The root bracket starts at 1.8 to 126 km/h and grows (doubling) until it holds the root or
reaches the search limit :data:`SPEED_LIMIT` (1000 km/h, above any road vehicle's top
speed). A sample whose speed lies beyond it is **not** dropped: it is counted as
"≥ 1000 km/h: search limit" and takes part in the percentiles as such; a percentile that
falls on such samples is reported as at the search limit, never as a number.

Samples without an admissible solution are counted by reason, never dropped silently.
Admissibility ``μ <= μ_c`` (tangential sliding would otherwise reverse during contact; the
paper's fits lie in that regime) is a rule for a friction: by default it is applied to a
forward projection (and to an unknown one) and not to a wrap, where ``μ`` is an effective
value (:func:`pedthrow.analysis.plausibility.sliding_rule_applies`). For a wrap the result
says what the rule would reject and the launch angle it implies, ``θ >= θ_min(e) = γ -
atan μ_c(e)``. ``allow_sliding_reversal=False`` applies the rule, ``True`` lifts it. A
measured launch angle fixes ``μ = tan(γ - θ)`` per sample (the launch angle of this model
is ``γ - atan μ`` whatever the speed); a measured vehicle rest position, or the rest gap
``d`` between vehicle and pedestrian, keeps only the samples within a tolerance of it.

What the percentiles mean (:data:`INTERVAL_MEANING`): the stated input ranges pushed
through a model assumed exact, conditional on admissibility and on the scene constraints.
The inputs are drawn independently as stated; once samples are rejected the accepted
inputs are neither independent nor distributed as stated (the result gives the share
accepted). They are not a confidence interval for the true speed. :func:`speed_bounds`
gives the deterministic minimum and maximum over the box of the uncertain inputs, found by
constrained optimisation.

As Brach (2016) puts it, reconstruction uncertainty "is a matter of how closely the
model's parameters match the specific accident being reconstructed": the ranges given
here are the reconstructionist's statement of that match.

The model covers wrap and forward projection only; not fender vault, roof vault,
somersault or carry (:data:`pedthrow.analysis.plausibility.NOT_COVERED`).
"""

from __future__ import annotations

import math
import sys
import time
from dataclasses import dataclass, field

import numpy as np
from scipy.special import ndtr, ndtri

from pedthrow.analysis.plausibility import (
    NOT_COVERED,
    classify_projection,
    plausibility_warnings,
    sliding_rule_applies,
)
from pedthrow.data import round_printed
from pedthrow.model._validate import check
from pedthrow.model.formulas import (
    SEARLE_IS,
    forward_impact_speed,
    searle_speed_limits,
    toor_araszewski_speed,
)
from pedthrow.model.impact import GRAVITY, _ke_bracket, _launch
from pedthrow.model.throw import (
    _throw_distance,
    _throw_distance_equation,
    check_vehicle_convention,
)

__all__ = [
    "ANGLE_INPUTS",
    "INTERVAL_MEANING",
    "SPEED_LIMIT",
    "Bounds",
    "Distribution",
    "Reconstruction",
    "fixed",
    "input_label",
    "normal",
    "parse_distribution",
    "percentile_standard_error",
    "reconstruct",
    "sensitivity",
    "sensitivity_in_units",
    "sensitivity_rows",
    "speed_at_medians",
    "speed_bounds",
    "triangular",
    "uniform",
]

KMH = 3.6
SPEED_BOUNDS = (0.5, 35.0)  # m/s: the first bracket, 1.8 to 126 km/h (it grows to SPEED_LIMIT)
SPEED_LIMIT = 1000.0 / KMH  # m/s: the search limit, 1000 km/h, above any road vehicle's top speed
XATOL = 1e-5  # m/s: the root finder's absolute speed tolerance (tests derive theirs from it)
XRTOL = 1e-9  # the root finder's relative speed tolerance
NORMAL_SD_BOX = 3.0  # a normal input is truncated at mean ± 3 sd (and at its physical range)
BLOCK = 2**14  # samples per seeded generator: a chunk is a whole number of blocks
RETAIN = 1_000_000  # per-sample arrays of the result: the first RETAIN samples
INTERVAL_MEANING = (
    "input-propagated 5th to 95th percentiles of the impact speed over the samples with an "
    "admissible solution: conditional on the stated input ranges, on admissibility and on the "
    "scene constraints, the model assumed exact; the inputs are drawn independently as "
    "stated, but once samples are rejected the accepted inputs are neither independent nor "
    "distributed as stated; not a confidence interval for the true speed"
)
PERCENTILE_METHOD = (
    "linear interpolation between order statistics (numpy's default) over every accepted "
    f"sample; up to {RETAIN:,} samples from the speeds as solved (float64), above that from "
    "the accepted speeds kept as float32 (relative rounding 6e-8, below the root finder's "
    "tolerance); samples beyond the search limit rank above every other"
)
REASON_BRACKET = (
    f"no speed from {SPEED_BOUNDS[0] * KMH:g} km/h up gives the throw distance (the lowest "
    "speed searched already throws further)"
)
REASON_STOPPED = "the vehicle would stop during contact"
REASON_ENERGY = "the impulse ratio makes the contact create energy (Eq 5 < 0)"
REASON_REVERSAL = (
    "μ above the critical impulse ratio μ_c (tangential sliding reverses; "
    "--allow-sliding-reversal keeps these)"
)
REASON_STEEP = "the launch angle is above the surface angle (μ would be < 0)"

# Physical range of each uncertain input (lower, upper, lower_closed, upper_closed, unit).
RANGES = {
    "throw_distance": (0.0, np.inf, False, False, "m"),
    "vehicle_mass": (0.0, np.inf, False, False, "kg"),
    "pedestrian_mass": (0.0, np.inf, False, False, "kg"),
    "impact_angle": (0.0, np.pi / 2, True, False, "rad"),
    "restitution": (0.0, 1.0, True, True, ""),
    "impulse_ratio": (0.0, np.inf, True, False, ""),
    "ground_drag": (0.0, np.inf, False, False, ""),
    "launch_height": (0.0, np.inf, True, False, "m"),
    "vehicle_decel": (0.0, np.inf, False, False, "g"),
    "contact_distance": (0.0, np.inf, True, False, "m"),
    "uniform_distance": (0.0, np.inf, True, False, "m"),
    "launch_angle": (-np.pi / 2, np.pi / 2, False, False, "rad"),
    "contact_decel": (0.0, np.inf, True, False, "g"),
    "road_grade": (-np.pi / 6, np.pi / 6, True, True, "rad"),
    "impulse_ratio_fraction": (0.0, 1.0, True, True, ""),
}
ORDER = tuple(RANGES)  # new inputs go at the end: an existing seed keeps its numbers
# The sampled inputs of the lean model kernel, in its argument order (gravity and f_c follow).
_MODEL_KEYS = (
    "vehicle_mass",
    "pedestrian_mass",
    "impact_angle",
    "restitution",
    "impulse_ratio",
    "ground_drag",
    "launch_height",
    "contact_distance",
)  # the order in which inputs are drawn: fixed, so a seed means one result


@dataclass(frozen=True)
class Distribution:
    """An uncertain input: ``fixed``, ``uniform``, ``triangular`` or ``normal``.

    ``params`` are (value,), (low, high), (low, mode, high) or (mean, sd) in the input's
    own units. A normal distribution is truncated to the input's physical range.
    """

    kind: str
    params: tuple[float, ...]

    def __post_init__(self):
        n = {"fixed": 1, "uniform": 2, "triangular": 3, "normal": 2}.get(self.kind)
        if n is None:
            raise ValueError(f"unknown distribution {self.kind!r}")
        if len(self.params) != n or not all(np.isfinite(self.params)):
            raise ValueError(f"{self.kind} needs {n} finite numbers, got {self.params}")
        p = self.params
        if self.kind == "uniform" and not p[0] <= p[1]:
            raise ValueError(f"uniform range {p[0]:g}:{p[1]:g} needs low <= high")
        if self.kind == "triangular" and not p[0] <= p[1] <= p[2]:
            raise ValueError(f"triangular {p} needs low <= mode <= high")
        if self.kind == "normal" and not p[1] > 0:
            raise ValueError(f"normal standard deviation must be > 0, got {p[1]:g}")

    @property
    def uncertain(self) -> bool:
        return self.kind != "fixed" and not (
            self.kind in ("uniform", "triangular") and self.params[0] == self.params[-1]
        )

    def scaled(self, k: float) -> Distribution:
        """The same distribution in other units (every parameter times ``k > 0``)."""
        return Distribution(self.kind, tuple(k * x for x in self.params))

    def describe(self, unit: str = "") -> str:
        u = f" {unit}" if unit else ""
        p = [f"{x:g}" for x in self.params]
        if self.kind == "fixed":
            return f"{p[0]}{u}"
        if self.kind == "uniform":
            return f"uniform {p[0]} to {p[1]}{u}"
        if self.kind == "triangular":
            return f"triangular {p[0]} to {p[2]}{u}, mode {p[1]}"
        return f"normal, mean {p[0]}, sd {p[1]}{u} (truncated at ±3 sd)"

    def box(self, name: str) -> tuple[float, float]:
        """The support, in the input's own units: a normal's is mean ± 3 sd cut to the
        physical range (open physical bounds moved just inside)."""
        p = self.params
        if self.kind != "normal":
            return float(p[0]), float(p[-1])
        lo, hi = RANGES[name][:2]
        a = max(p[0] - NORMAL_SD_BOX * p[1], np.nextafter(lo, np.inf))
        b = min(p[0] + NORMAL_SD_BOX * p[1], np.nextafter(hi, -np.inf))
        return float(a), float(b)

    def check(self, name: str) -> None:
        """Raise ParameterError if the distribution's support leaves the physical range."""
        lo, hi, lo_c, hi_c, unit = RANGES[name]
        if self.kind == "normal":
            check(name, self.params[0], lo, hi, lower_closed=lo_c, upper_closed=hi_c, unit=unit)
        else:
            for x in (self.params[0], self.params[-1]):
                check(name, x, lo, hi, lower_closed=lo_c, upper_closed=hi_c, unit=unit)

    def quantile(self, q: float, name: str) -> float:
        """The ``q``-th quantile (0 to 1) of the distribution as sampled (a normal's truncated
        at its box), in the input's own units: exact, not from the draws."""
        p = self.params
        if not self.uncertain:
            return float(p[0])
        if self.kind == "uniform":
            return float(p[0] + q * (p[1] - p[0]))
        if self.kind == "triangular":
            a, c, b = p
            cut = (c - a) / (b - a)
            if q <= cut:
                return float(a + np.sqrt(q * (b - a) * (c - a)))
            return float(b - np.sqrt((1.0 - q) * (b - a) * (b - c)))
        lo, hi = self.box(name)
        a, b = ndtr((lo - p[0]) / p[1]), ndtr((hi - p[0]) / p[1])
        return float(np.clip(p[0] + p[1] * ndtri(a + q * (b - a)), lo, hi))

    def sample(self, rng: np.random.Generator, n: int, name: str) -> np.ndarray:
        """``n`` draws (one array); a fixed value is returned as a 0-d array."""
        p = self.params
        if not self.uncertain:
            return np.asarray(float(p[0]))
        if self.kind == "uniform":
            return rng.uniform(p[0], p[1], n)
        if self.kind == "triangular":
            return rng.triangular(p[0], p[1], p[2], n)
        lo, hi = self.box(name)
        a, b = ndtr((lo - p[0]) / p[1]), ndtr((hi - p[0]) / p[1])
        x = p[0] + p[1] * ndtri(rng.uniform(a, b, n))
        # A bound (e.g. f_p > 0, or mean + 3 sd) passed only through rounding is kept.
        return np.clip(x, lo, hi)


def fixed(value: float) -> Distribution:
    return Distribution("fixed", (float(value),))


def uniform(low: float, high: float) -> Distribution:
    return Distribution("uniform", (float(low), float(high)))


def triangular(low: float, mode: float, high: float) -> Distribution:
    return Distribution("triangular", (float(low), float(mode), float(high)))


def normal(mean: float, sd: float) -> Distribution:
    return Distribution("normal", (float(mean), float(sd)))


def parse_distribution(text: str) -> Distribution:
    """``"0.3"`` fixed; ``"0:0.3"`` or ``"uniform:0:0.3"``; ``"tri:0.1:0.2:0.3"``
    (low, mode, high); ``"normal:0.6:0.05"`` (mean, sd)."""
    parts = [t.strip() for t in str(text).split(":")]
    kind = {
        "uniform": "uniform",
        "u": "uniform",
        "tri": "triangular",
        "triangular": "triangular",
        "normal": "normal",
        "n": "normal",
    }.get(parts[0].lower())
    try:
        if kind is None:
            numbers = tuple(float(x) for x in parts)
            if len(numbers) == 1:
                return fixed(numbers[0])
            if len(numbers) == 2:
                return uniform(*numbers)
            raise ValueError
        return Distribution(kind, tuple(float(x) for x in parts[1:]))
    except ValueError as exc:
        detail = str(exc) if str(exc) else "not a number"
        raise ValueError(
            f"{text!r}: {detail}; use V, LOW:HIGH, tri:LOW:MODE:HIGH or normal:MEAN:SD"
        ) from None


def _as_distribution(value, name: str) -> Distribution:
    """A Distribution as given; a plain number, checked (named) against its range, as fixed."""
    if isinstance(value, Distribution):
        return value
    lo, hi, lo_c, hi_c, unit = RANGES[name]
    return fixed(check(name, value, lo, hi, lower_closed=lo_c, upper_closed=hi_c, unit=unit))


def _se_ranks(n: int, q: float) -> tuple[int, int]:
    """The two order statistics (0-based ranks among ``n``) whose spread is twice the
    standard error of the ``q``-th percentile (:func:`percentile_standard_error`)."""
    prob = q / 100.0
    half = np.sqrt(n * prob * (1.0 - prob))
    lo = int(np.clip(np.floor(n * prob - half), 0, n - 1))
    hi = int(np.clip(np.ceil(n * prob + half), 0, n - 1))
    return lo, hi


def _pct_ranks(n: int, q: float) -> tuple[int, int, float]:
    """The order statistics (0-based) and weight of numpy's linear ``q``-th percentile."""
    pos = q / 100.0 * (n - 1)
    lo = int(np.floor(pos))
    return lo, min(lo + 1, n - 1), pos - lo


def percentile_standard_error(sorted_values: np.ndarray, q: float) -> float:
    """Monte Carlo standard error of the ``q``-th percentile, by the order-statistic method.

    The rank of the sample ``q``-th percentile among ``n`` draws is binomial with mean
    ``n p`` and sd ``√(n p (1 - p))`` (``p = q / 100``); the order statistics one such sd
    either side bound a distribution-free 68 % interval for the percentile, and half its
    width is the standard error (no bootstrap, no seed: deterministic).

    Parameters
    ----------
    sorted_values : ndarray
        The samples, sorted ascending (``inf`` for samples beyond the search limit).
    q : float
        Percentile, 0 to 100.

    Returns
    -------
    float
        Standard error, in the samples' units; NaN for fewer than 2 samples or where an
        order statistic lies beyond the search limit.
    """
    n = sorted_values.size
    if n < 2:
        return float("nan")
    lo, hi = _se_ranks(n, q)
    a, b = float(sorted_values[lo]), float(sorted_values[hi])
    if not (math.isfinite(a) and math.isfinite(b)):  # beyond the search limit (inf - inf)
        return float("nan")
    return 0.5 * (b - a)


@dataclass(frozen=True)
class Reconstruction:
    """Result of :func:`reconstruct`.

    Attributes
    ----------
    speed_kmh : ndarray
        The solved impact speed of each retained sample (the first ``min(samples,
        RETAIN)``), km/h; NaN where there is no admissible solution, ``inf`` where the
        speed is beyond the search limit (:data:`SPEED_LIMIT`).
    percentiles : dict
        ``{5: ..., 50: ..., 95: ...}`` (km/h) over every accepted sample (meaning:
        :data:`INTERVAL_MEANING`; method: :data:`PERCENTILE_METHOD`); ``inf`` for a
        percentile at the search limit ("≥ 1000 km/h").
    percentile_se : dict
        Monte Carlo standard error of each percentile, km/h
        (:func:`percentile_standard_error`).
    samples, seed : int
    samples_without_solution : int
    reasons : dict
        Samples without an admissible solution, by reason (each sample counted once).
    inputs : dict
        Each input's distribution, as given.
    draws : dict
        The drawn value of each uncertain input, per retained sample (SI units).
    formulas : dict
        Type I formulas for the same throw distance, with their applicability.
    fixed_inputs : dict
        The inputs that are not sampled (SI units).
    launch_angle : ndarray
        The model's launch angle of each retained sample at its solved speed, radians
        (NaN without a solution).
    projection : Projection
        Forward projection or wrap (:func:`pedthrow.analysis.plausibility.classify_projection`).
    warnings : list of str
        Plausibility flags.
    options : dict
        The scene constraints and switches the run used (for :func:`speed_bounds`);
        ``sliding_rule``: whether ``μ <= μ_c`` was applied.
    samples_above_limit : int
        Accepted samples whose speed is beyond the search limit (in the percentiles, ranked
        above every other; not in ``samples_without_solution``).
    sliding_rule : dict
        When ``μ <= μ_c`` is not applied: ``would_reject`` (accepted samples it would
        reject) and ``theta_min_deg`` (``θ_min(e) = γ - atan μ_c(e)`` at the ends of
        ``e``'s range, at the median accepted speed). Empty when it is applied.
    extremes : dict
        ``{"low": [...], "high": [...]}``: the accepted samples with the lowest and highest
        speeds over the whole run (km/h and their uncertain inputs), the starts of
        :func:`speed_bounds`.
    """

    speed_kmh: np.ndarray = field(repr=False)
    percentiles: dict
    samples: int
    seed: int
    samples_without_solution: int
    reasons: dict
    inputs: dict
    draws: dict = field(repr=False)
    formulas: dict
    fixed_inputs: dict = field(repr=False)
    percentile_se: dict = field(default_factory=dict)
    launch_angle: np.ndarray = field(default=None, repr=False)
    projection: object = None
    warnings: list = field(default_factory=list)
    options: dict = field(default_factory=dict)
    samples_above_limit: int = 0
    sliding_rule: dict = field(default_factory=dict)
    extremes: dict = field(default_factory=dict, repr=False)
    # what is computed from the arrays once (the launch-angle percentiles); not an input
    _cache: dict = field(default_factory=dict, init=False, repr=False, compare=False)

    @property
    def valid(self) -> np.ndarray:
        """Retained samples with a finite admissible speed."""
        return np.isfinite(self.speed_kmh)

    @property
    def accepted(self) -> int:
        """Samples with an admissible solution, those beyond the search limit included."""
        return self.samples - self.samples_without_solution

    @property
    def retained(self) -> int:
        """Samples whose per-sample arrays the result holds (the first ones)."""
        return int(self.speed_kmh.size)

    def launch_angle_percentiles_deg(self, qs=(0, 5, 50, 95, 100)) -> dict:
        """Percentiles of the accepted retained samples' launch angles, degrees."""
        qs = tuple(qs)
        cached = self._cache.get(("theta", qs))
        if cached is not None:
            return dict(cached)
        ok = ~np.isnan(self.speed_kmh)
        if not ok.any():
            return {q: float("nan") for q in qs}
        a = np.degrees(self.launch_angle[ok])
        # one call for every q: numpy's linear interpolation per q, as one call per q gives
        values = np.percentile(a, qs) if qs else ()
        out = {q: float(v) for q, v in zip(qs, values, strict=True)}
        self._cache[("theta", qs)] = out
        return dict(out)

    def acceptance(self) -> str:
        """The share of samples accepted, and what conditioning on it means, in words."""
        share = 100.0 * self.accepted / self.samples
        text = f"{self.accepted} of {self.samples} samples accepted ({share:.1f} %)"
        if self.accepted == self.samples:
            return text + ": no sample rejected, the inputs are distributed as stated"
        return (
            text + ": the percentiles are conditional on admissibility and the scene "
            "constraints; the accepted inputs are neither independent nor distributed as stated"
        )

    def as_dict(self) -> dict:
        """Plain-JSON summary (the keys of ``pedthrow speed --json``)."""
        out = {f"speed_kmh_p{int(q):02d}": v for q, v in self.percentiles.items()}
        out.update({f"speed_kmh_p{int(q):02d}_se": v for q, v in self.percentile_se.items()})
        theta = self.launch_angle_percentiles_deg()
        return {
            **out,
            "interval_meaning": INTERVAL_MEANING,
            "interval_conditioning": self.acceptance(),
            "samples_accepted": self.accepted,
            "percentile_method": PERCENTILE_METHOD,
            "percentile_se_method": (
                "order statistics: half the spread between the order statistics one binomial "
                "sd of the rank either side of the percentile"
            ),
            "percentiles_at_search_limit": [
                int(q) for q, v in self.percentiles.items() if v == np.inf
            ],
            "search_limit_kmh": SPEED_LIMIT * KMH,
            "samples_above_search_limit": self.samples_above_limit,
            "samples": self.samples,
            "samples_without_solution": self.samples_without_solution,
            "reasons_without_solution": self.reasons,
            "sliding_rule_applied": bool(self.options.get("sliding_rule", True)),
            "sliding_rule_not_applied": self.sliding_rule or None,
            "seed": self.seed,
            "inputs": {k: d.describe(RANGES[k][4]) for k, d in self.inputs.items()},
            "projection": self.projection.kind if self.projection is not None else "unknown",
            "projection_detail": self.projection.as_dict() if self.projection else None,
            "launch_angle_deg_accepted": (
                {
                    "min": theta[0],
                    "p05": theta[5],
                    "p50": theta[50],
                    "p95": theta[95],
                    "max": theta[100],
                }
                if (~np.isnan(self.speed_kmh)).any()
                else None  # no accepted sample: no launch angle exists
            ),
            "formulas": self.formulas,
            "warnings": list(self.warnings),
            "not_covered": NOT_COVERED,
        }


def _kernel_args(args: dict, g, f_c) -> tuple:
    """Arguments of the lean kernel after ``v_c``, with ``cos γ, sin γ`` computed once."""
    a = [np.asarray(args[k], dtype=float) for k in _MODEL_KEYS]
    gamma = a.pop(2)
    return (
        a[0],
        a[1],
        np.cos(gamma),
        np.sin(gamma),
        *a[2:],
        np.asarray(g, float),
        np.asarray(f_c, float),
        np.asarray(args.get("road_grade", 0.0), float),
    )


def _mu_from_fraction(v, k, cos_g, sin_g, e, x_l, g, f_c):
    """``μ = k μ_c(v)``, with ``μ_c = tan γ (v + ΔV_B) / ((1 + e) v + ΔV_B)`` and
    ``ΔV_B = P_B / m_c = -f_c g x_L / v`` (the critical ratio depends on the speed through the
    braking impulse)."""
    dv_b = -f_c * g * x_l / v
    return k * (sin_g / cos_g) * (v + dv_b) / ((1.0 + e) * v + dv_b)


def _find_root(f, init, *, args=(), xatol: float, xrtol: float):
    """``scipy.optimize.elementwise.find_root`` (Chandrupatla's bracketing method over
    arrays) with the absolute and relative tolerances on the root; imported on first use."""
    from scipy.optimize.elementwise import find_root as elementwise_find_root

    return elementwise_find_root(f, init, args=args, tolerances={"xatol": xatol, "xrtol": xrtol})


def _find_speeds(f, p, shape):
    """Solve ``f(v, *p) = 0`` for every sample, the root bracket growing as needed.

    The first bracket is ``[0.5, 35]`` m/s (:data:`SPEED_BOUNDS`); a sample whose root lies
    above it (``f < 0`` at both ends) is solved again over ``[35, 70]``, ``[70, 140]``,
    ``[140, 278]`` m/s: the top doubles up to :data:`SPEED_LIMIT`. The roots are
    Chandrupatla's (``scipy.optimize.elementwise.find_root``), over the samples as one flat
    array (the lean equation works in place on arrays). Returns the speeds (NaN: no root) and
    ``beyond``, the samples whose throw distance needs more than the search limit.
    """
    tol = {"xatol": XATOL, "xrtol": XRTOL}
    given, shape = shape, (int(np.prod(shape)),)
    v = np.full(shape, np.nan)
    args = tuple(np.broadcast_to(x, given).reshape(shape) for x in p)
    res = _find_root(
        f,
        (np.full(shape, SPEED_BOUNDS[0]), np.full(shape, SPEED_BOUNDS[1])),
        args=args,
        **tol,
    )
    v[...] = np.where(res.success, res.x, np.nan)
    f_lo, f_hi = res.f_bracket  # on a bracket that holds no root: its ends as given
    pending = (res.status == -1) & (f_lo < 0) & (f_hi < 0)
    top = SPEED_BOUNDS[1]
    while pending.any() and top < SPEED_LIMIT:
        new = min(2.0 * top, SPEED_LIMIT)
        k = int(pending.sum())
        sub = tuple(x[pending] for x in args)
        r = _find_root(f, (np.full(k, top), np.full(k, new)), args=sub, **tol)
        v[pending] = np.where(r.success, r.x, np.nan)
        again = (r.status == -1) & (r.f_bracket[0] < 0) & (r.f_bracket[1] < 0)
        idx = np.flatnonzero(pending)
        pending = np.zeros(shape, dtype=bool)
        pending.flat[idx[again]] = True
        top = new
    return v.reshape(given), pending.reshape(given)


def _solve(args: dict, target, sliding_rule: bool):
    """Solve ``s_p(v) = target`` for every sample and judge its admissibility.

    Returns the speeds (m/s; NaN: none admissible, ``inf``: beyond the search limit), the
    reason masks (exclusive: each failing sample under its first reason), the launch angle
    of each sample at its speed (radians; at the search limit for those beyond it), and the
    mask of accepted samples with ``μ > μ_c`` (rejected when ``sliding_rule``).
    """
    a = _kernel_args(args, args["gravity"], args["contact_decel"])
    fraction = bool(args["fraction_mode"])  # every caller says which
    shape = np.broadcast_shapes(*(x.shape for x in a), np.shape(target))
    # s_p(v) - target: _throw_distance(v, *a)[0] - target, μ from k in fraction mode
    f, p = _throw_distance_equation(*a, target, fraction=fraction)
    v, beyond = _find_speeds(f, p, shape)
    v[beyond] = SPEED_LIMIT  # judged at the limit; reported as beyond it
    solved = np.isfinite(v)
    vv = np.where(solved, v, 1.0)
    m_c, m_p, cos_g, sin_g, e, mu, _, _, x_l, g, f_c, _ = a
    if fraction:  # the kernel's μ slot holds the fraction k of μ_c
        mu = _mu_from_fraction(vv, mu, cos_g, sin_g, e, x_l, g, f_c)
    p_b = -f_c * m_c * g * x_l / vv
    p_n, vpx, vpy, v_cx = _launch(vv, m_c, m_p, cos_g, sin_g, e, mu, p_b)
    theta = np.where(solved, np.arctan2(vpy, vpx), np.nan)
    stopped = solved & ((p_n <= 0) | (v_cx <= 0))
    energy = solved & ~stopped & np.broadcast_to(_ke_bracket(e, mu, sin_g / cos_g) < -1e-12, shape)
    reasons = {
        REASON_BRACKET: ~solved,
        REASON_STOPPED: stopped,
        REASON_ENERGY: energy,
    }
    bad = ~solved | stopped | energy
    dv_b = p_b / m_c
    mu_c = (sin_g / cos_g) * (vv + dv_b) / ((1.0 + e) * vv + dv_b)
    reversal = ~bad & np.broadcast_to(mu > mu_c * (1.0 + 1e-12), shape)
    if sliding_rule:
        reasons[REASON_REVERSAL] = reversal
        bad = bad | reversal
    v = np.where(bad, np.nan, np.where(beyond, np.inf, v))
    return v, reasons, np.where(bad, np.nan, theta), reversal & ~bad


def _check_inputs(given, samples, gravity, vehicle_convention, scene) -> tuple[dict, int, float]:
    """Every input as a checked Distribution, the sample count and gravity (one-line errors
    naming the parameter)."""
    dists = {k: _as_distribution(v, k) for k, v in given.items()}
    for name, d in dists.items():
        d.check(name)
    n = int(check("samples", samples, 1, 1e8))
    g = float(check("gravity", gravity, 0, lower_closed=False, unit="m/s²"))
    check_vehicle_convention(vehicle_convention)
    for name, (value, tol) in scene.items():
        if value is not None:
            low = 0.0 if name == "vehicle_travel" else -np.inf
            check(name, value, low, lower_closed=False, unit="m")
            check(f"{name}_tolerance", tol, 0, lower_closed=False, unit="m")
    for coeff in ("ground_drag", "vehicle_decel"):
        lo_c = dists[coeff].box(coeff)[0]
        lo_phi = dists["road_grade"].box("road_grade")[0]
        if lo_c * np.cos(lo_phi) + np.sin(lo_phi) <= 0:
            from pedthrow.model._validate import ParameterError

            raise ParameterError(
                "road_grade",
                lo_phi,
                f"(-atan({coeff}), π/6] rad",
                f"on this downhill grade {coeff} cannot bring the motion to rest",
            )
    return dists, n, g


def _draw_chunk(dists, seeds, sizes, launch_angle: bool, fraction: bool) -> dict:
    """Draw the inputs of consecutive blocks, each from its own generator (``seeds``, spawned
    from one SeedSequence), in the fixed order :data:`ORDER`; a fixed input stays a 0-d
    array. ``impulse_ratio`` is derived from a launch angle (``tan(γ - θ)``, and ``steep``
    marks ``θ > γ``) or, in fraction mode, holds the fraction ``k``."""
    blocks = []
    for ss, size in zip(seeds, sizes, strict=True):
        rng = np.random.default_rng(ss)
        blocks.append({k: dists[k].sample(rng, size, k) for k in ORDER if k in dists})
    draws = {
        k: (np.concatenate([b[k] for b in blocks]) if np.ndim(v) else v)
        for k, v in blocks[0].items()
    }
    n = int(sum(sizes))
    if launch_angle:
        surface_minus_launch = draws["impact_angle"] - draws["launch_angle"]
        draws["impulse_ratio"] = np.tan(np.clip(surface_minus_launch, 0.0, None))
        draws["steep"] = np.broadcast_to(surface_minus_launch < 0, (n,))
    else:
        draws["steep"] = np.zeros(n, dtype=bool)
    if fraction:
        draws["impulse_ratio"] = draws["impulse_ratio_fraction"]  # the kernel's μ slot: k
    return draws


def _solve_chunk(draws: dict, g: float, plan: dict) -> dict:
    """Solve and filter one chunk: speeds (m/s), launch angles, reason masks (in the order
    they are reported), the ``μ > μ_c`` mask of accepted samples, and μ in fraction mode."""
    n = draws["steep"].shape[0]
    part = {k: v for k, v in draws.items() if k != "steep"}
    part["gravity"] = g
    part["contact_decel"] = part.get("contact_decel", part["vehicle_decel"])
    part["fraction_mode"] = plan["fraction"]
    v, reasons, th, reverse = _solve(part, part["throw_distance"], plan["sliding_rule"])
    # A launch angle above the surface angle has no admissible μ: its own reason first.
    st = draws["steep"]
    speed = np.where(st, np.nan, np.broadcast_to(v, (n,)))
    theta = np.where(st, np.nan, np.broadcast_to(th, (n,)))
    masks = {REASON_STEEP: st.copy()}
    for key, mask in reasons.items():
        masks[key] = np.broadcast_to(mask, (n,)) & ~st
    mu = None
    if plan["fraction"]:  # the μ each sample used, at its speed (NaN without a solution)
        vv = np.where(np.isfinite(speed), speed, np.where(speed == np.inf, SPEED_LIMIT, 1.0))
        mu = _mu_from_fraction(
            vv,
            draws["impulse_ratio_fraction"],
            np.cos(draws["impact_angle"]),
            np.sin(draws["impact_angle"]),
            draws["restitution"],
            draws["contact_distance"],
            g,
            part["contact_decel"],
        )
        mu = np.where(np.isnan(speed), np.nan, np.broadcast_to(mu, (n,)))
    masks.update(_filter_scene(speed, theta, part, g, plan))
    reverse = np.broadcast_to(reverse, (n,)) & ~np.isnan(speed)
    return {"speed": speed, "theta": theta, "masks": masks, "reverse": reverse, "mu": mu}


def _filter_scene(speed, theta, draws, g, plan) -> dict:
    """Reject (in place: NaN speed and angle) the samples off a measured vehicle travel or
    rest gap; their masks by reason. A sample beyond the search limit is judged at it."""
    out = {}
    if plan["vehicle_travel"] is None and plan["rest_gap"] is None:
        return out
    v = np.where(speed == np.inf, SPEED_LIMIT, speed)
    s_veh = _vehicle_travel(v, draws, g, plan["vehicle_convention"])
    for key, label, model in (
        ("vehicle_travel", "vehicle's travel", s_veh),
        ("rest_gap", "rest gap d", s_veh - draws["throw_distance"]),
    ):
        value, tol = plan[key], plan[f"{key}_tolerance"]
        if value is None:
            continue
        off = ~np.isnan(speed) & (np.abs(model - value) > tol)
        out[f"the {label} is more than {tol:g} m from the measured {value:g} m"] = off
        speed[off] = np.nan
        theta[off] = np.nan
    return out


class _Tally:
    """What the chunks add up to: counts by reason, the retained per-sample arrays, the
    accepted speeds for the percentiles (float32 above :data:`RETAIN` samples) and the
    extreme samples for :func:`speed_bounds`."""

    EXTREMES = 8  # lowest and highest accepted samples kept (speed_bounds starts from them)

    def __init__(self, n: int, uncertain: list[str], plan: dict):
        self.n, self.keep = n, min(n, RETAIN)
        self.names = list(uncertain)  # the uncertain inputs (speed_bounds' unknowns)
        self.speed = np.full(self.keep, np.nan)
        self.theta = np.full(self.keep, np.nan)
        self.draws = {k: np.empty(self.keep) for k in uncertain}
        self.fraction = plan["fraction"]
        angle_varies = {"impact_angle", "launch_angle"} & set(uncertain)
        if self.fraction or (plan["launch_angle"] and angle_varies):
            self.draws["impulse_ratio"] = np.empty(self.keep)  # μ as each sample used it
        self.store = np.empty(n, np.float32) if n > RETAIN else None
        self.stored = 0
        self.counts: dict[str, int] = {}
        self.beyond = self.reverse = 0
        self.low: list = []
        self.high: list = []

    def add(self, i0: int, draws: dict, out: dict) -> None:
        speed = out["speed"]
        m = speed.size
        for key, mask in out["masks"].items():
            self.counts[key] = self.counts.get(key, 0) + int(mask.sum())
        self.beyond += int((speed == np.inf).sum())
        self.reverse += int(out["reverse"].sum())
        if i0 < self.keep:
            j = min(self.keep - i0, m)
            self.speed[i0 : i0 + j] = speed[:j] * KMH
            self.theta[i0 : i0 + j] = out["theta"][:j]
            for k in self.draws:
                src = out["mu"] if (k == "impulse_ratio" and self.fraction) else draws[k]
                self.draws[k][i0 : i0 + j] = np.broadcast_to(src, (m,))[:j]
        if self.store is not None:
            ok = speed[~np.isnan(speed)] * KMH
            self.store[self.stored : self.stored + ok.size] = ok
            self.stored += ok.size
        self._extremes(i0, draws, out)

    def _extremes(self, i0, draws, out) -> None:
        speed = out["speed"]
        idx = np.flatnonzero(np.isfinite(speed))
        if idx.size == 0:
            return
        k = self.EXTREMES
        sp = speed[idx]
        if idx.size > 2 * k:  # the k lowest and k highest, then sorted (ties by index)
            part = np.argpartition(sp, (k - 1, sp.size - k))
            idx = idx[np.concatenate([part[:k], part[-k:]])]
        order = idx[np.argsort(speed[idx], kind="stable")]
        cols = {name: np.broadcast_to(draws[name], speed.shape) for name in self.names}
        for side, picks in (("low", order[:k]), ("high", order[::-1][:k])):
            rows = [
                (
                    float(speed[i] * KMH),
                    i0 + int(i),
                    {name: float(col[i]) for name, col in cols.items()},
                )
                for i in picks
            ]
            merged = getattr(self, side) + rows
            sign = 1.0 if side == "low" else -1.0
            merged.sort(key=lambda r, s=sign: (s * r[0], r[1]))
            setattr(self, side, merged[:k])

    def percentiles(self, qs) -> tuple[dict, dict]:
        """Percentiles and their standard errors over every accepted sample (km/h)."""
        if self.store is None:
            ordered = np.sort(self.speed[~np.isnan(self.speed)])
            m = ordered.size
            pct = {q: float("nan") if m == 0 else np.inf for q in qs}  # inf: at the limit
            finite = [q for q in qs if m and np.isfinite(ordered[_pct_ranks(m, q)[1]])]
            if finite:  # one call: numpy's linear interpolation per q, as one call per q gives
                pct.update(zip(finite, map(float, np.percentile(ordered, finite)), strict=True))
            return pct, {q: percentile_standard_error(ordered, q) for q in qs}
        values = self.store[: self.stored]  # partitioned in place: the store is not used again
        m = values.size
        if m == 0:
            return {q: float("nan") for q in qs}, {q: float("nan") for q in qs}
        ranks = sorted({r for q in qs for r in (*_pct_ranks(m, q)[:2], *_se_ranks(m, q))})
        values.partition(ranks)
        at = {r: float(values[r]) for r in ranks}
        pct, se = {}, {}
        for q in qs:
            lo, hi, w = _pct_ranks(m, q)
            pct[q] = at[lo] + w * (at[hi] - at[lo]) if np.isfinite(at[hi]) else np.inf
            s_lo, s_hi = _se_ranks(m, q)
            e = 0.5 * (at[s_hi] - at[s_lo])
            se[q] = float(e) if m > 1 and np.isfinite(e) else float("nan")
        return pct, se


def reconstruct(
    throw_distance,
    *,
    vehicle_mass,
    pedestrian_mass,
    impact_angle,
    restitution,
    impulse_ratio,
    ground_drag,
    launch_height,
    vehicle_decel,
    contact_distance=0.0,
    uniform_distance=0.0,
    gravity=GRAVITY,
    contact_decel=None,
    road_grade=0.0,
    launch_angle=None,
    impulse_ratio_fraction=None,
    vehicle_travel=None,
    vehicle_travel_tolerance=0.5,
    vehicle_convention="momentum",
    rest_gap=None,
    rest_gap_tolerance=0.5,
    allow_sliding_reversal=None,
    bonnet_edge_height=None,
    samples=100_000,
    seed=0,
    percentiles=(5, 50, 95),
    progress=None,
    chunk=2**17,
) -> Reconstruction:
    """Monte Carlo reconstruction of the impact speed from a measured throw distance.

    Parameters
    ----------
    throw_distance : float or Distribution
        Measured ``s_p``, first contact to the pedestrian's rest, m (may carry its own
        measurement uncertainty).
    vehicle_mass, pedestrian_mass, impact_angle, restitution, impulse_ratio, ground_drag,
    launch_height, vehicle_decel, contact_distance, uniform_distance : float or Distribution
        As in :func:`pedthrow.model.throw.throw` (SI units, ``impact_angle`` in radians).
    gravity : float
        m/s², > 0.
    contact_decel : float or Distribution, optional
        ``f_c`` during contact, in g; default: each sample's ``vehicle_decel`` (the sheets').
    road_grade : float or Distribution
        ``φ``, radians, positive uphill in the direction of travel (default 0, level).
    launch_angle : float or Distribution, optional
        Measured launch angle, radians, in (-π/2, π/2): sets ``μ = tan(γ - θ)`` per sample,
        replacing ``impulse_ratio``.
    impulse_ratio_fraction : float or Distribution, optional
        ``k`` in [0, 1]: sets ``μ = k μ_c`` per sample at its own speed (for fronts near
        vertical, where μ_c = tan γ / (1 + e) is small), replacing ``impulse_ratio``.
    vehicle_travel, rest_gap : float, optional
        Measured vehicle travel from first contact to rest (m, > 0) and rest gap ``d = s_veh
        - s_p`` (m, negative when the vehicle stops short): samples whose model value is
        further than ``vehicle_travel_tolerance`` / ``rest_gap_tolerance`` (m, > 0) from it
        are counted without solution.
    vehicle_convention : {"momentum", "sheet"}
        Its speed after contact, for its travel (:func:`pedthrow.model.throw.vehicle_speed_after`).
    allow_sliding_reversal : bool, optional
        ``False``: reject samples with ``μ > μ_c``; ``True``: keep them; ``None`` (default):
        by projection (:func:`pedthrow.analysis.plausibility.sliding_rule_applies`: rejected
        for a forward or unknown projection, kept for a wrap, with the share the rule would
        reject and ``θ_min(e)`` reported).
    bonnet_edge_height : float, optional
        ``b``, m, for the projection type; ``None``: projection unknown.
    samples : int
        Number of Monte Carlo samples, in [1, 1e8].
    seed : int
        Seed of the ``numpy.random.SeedSequence`` that spawns one generator per block of
        :data:`BLOCK` samples: the same seed gives the same numbers, whatever ``chunk``.
    percentiles : sequence of float
        Percentiles of the speed to report.
    progress : bool, optional
        A progress bar on stderr; default: only if the run would take over about 2 s.
    chunk : int
        Samples solved at a time (memory; the default was the fastest of 2¹⁵ to 2²⁰ here),
        rounded up to whole blocks; no effect on results.

    Returns
    -------
    Reconstruction
    """
    given = {
        "throw_distance": throw_distance,
        "vehicle_mass": vehicle_mass,
        "pedestrian_mass": pedestrian_mass,
        "impact_angle": impact_angle,
        "restitution": restitution,
        "impulse_ratio": impulse_ratio,
        "ground_drag": ground_drag,
        "launch_height": launch_height,
        "vehicle_decel": vehicle_decel,
        "contact_distance": contact_distance,
        "uniform_distance": uniform_distance,
        "road_grade": road_grade,
        "launch_angle": launch_angle,
        "impulse_ratio_fraction": impulse_ratio_fraction,
        "contact_decel": contact_decel,
    }
    scene = {
        "vehicle_travel": (vehicle_travel, vehicle_travel_tolerance),
        "rest_gap": (rest_gap, rest_gap_tolerance),
    }
    dists, n, g = _check_inputs(_given_inputs(given), samples, gravity, vehicle_convention, scene)
    h, gam = (dists[k].quantile(0.5, k) for k in ("launch_height", "impact_angle"))
    projection = classify_projection(h, bonnet_edge_height, gam)  # at the inputs' medians
    options = {
        **{k: given[k] is not None for k in ("launch_angle", "impulse_ratio_fraction")},
        "contact_decel": contact_decel is not None,
        **{key: value for key, (value, _) in scene.items()},
        **{f"{key}_tolerance": tol for key, (_, tol) in scene.items()},
        "vehicle_convention": vehicle_convention,
        "bonnet_edge_height": bonnet_edge_height,
        **_sliding_options(projection, allow_sliding_reversal),
    }
    plan = {**options, "fraction": options["impulse_ratio_fraction"]}
    tally = _run_chunks(dists, n, seed, g, plan, chunk, progress)
    return _summarise(tally, dists, n, int(seed), g, projection, options, percentiles)


def _given_inputs(given: dict) -> dict:
    """The inputs to draw: the optional ones only when given; ``impulse_ratio`` left out
    where a launch angle or a fraction of μ_c sets it per sample."""
    if given["launch_angle"] is not None and given["impulse_ratio_fraction"] is not None:
        raise ValueError("give launch_angle or impulse_ratio_fraction, not both")
    out = {k: v for k, v in given.items() if v is not None}
    if given["launch_angle"] is not None or given["impulse_ratio_fraction"] is not None:
        out.pop("impulse_ratio", None)  # set per sample by the launch angle or the fraction of μ_c
    return out


def _sliding_options(projection, allow_sliding_reversal) -> dict:
    """Whether μ <= μ_c applies (:func:`sliding_rule_applies`), and whether it was chosen."""
    choice = None if allow_sliding_reversal is None else not allow_sliding_reversal
    rule = sliding_rule_applies(projection, choice)
    return {
        "sliding_rule": rule,
        "sliding_rule_chosen": choice is not None,
        "allow_sliding_reversal": not rule,
    }


def _run_chunks(dists, n, seed, g, plan, chunk, progress) -> _Tally:
    """Draw, solve and filter every chunk in turn (a progress bar when the run is long)."""
    sizes = [min(BLOCK, n - i) for i in range(0, n, BLOCK)]
    seeds = np.random.SeedSequence(seed).spawn(len(sizes))
    per = max(1, -(-int(chunk) // BLOCK))  # blocks per chunk
    uncertain = [k for k in ORDER if k in dists and dists[k].uncertain]
    tally = _Tally(n, uncertain, plan)
    start, bar, i0 = time.perf_counter(), None, 0
    for b0 in range(0, len(sizes), per):
        part = sizes[b0 : b0 + per]
        draws = _draw_chunk(
            dists, seeds[b0 : b0 + per], part, plan["launch_angle"], plan["fraction"]
        )
        tally.add(i0, draws, _solve_chunk(draws, g, plan))
        i0 += sum(part)
        elapsed = time.perf_counter() - start
        # the decision waits for a quarter of a second of work (small chunks time noisily)
        if bar is None and i0 < n and (progress or elapsed > 0.25):
            expected = elapsed * n / i0
            if progress or (progress is None and expected > 2.0):
                from tqdm import tqdm

                bar = tqdm(total=n, initial=i0, unit="sample", file=sys.stderr, leave=False)
        elif bar is not None:
            bar.update(sum(part))
    if bar is not None:
        bar.close()
    tally.fixed = {k: float(d.params[0]) for k, d in dists.items() if not d.uncertain}
    if plan["launch_angle"] and "impulse_ratio" not in tally.draws:  # μ = tan(γ - θ), fixed
        surface_minus_launch = tally.fixed["impact_angle"] - tally.fixed["launch_angle"]
        tally.fixed["impulse_ratio"] = float(np.tan(max(surface_minus_launch, 0.0)))
    return tally


def _summarise(tally: _Tally, dists, n, seed, g, projection, options, qs) -> Reconstruction:
    """The result of a run: percentiles over every accepted sample, counts by reason, the
    Type I formulas and the warnings."""
    pct, pct_se = tally.percentiles(qs)
    reasons = {k: c for k, c in tally.counts.items() if c}
    rejected = sum(reasons.values())
    rule = {}
    if not options["sliding_rule"]:
        rule = {"would_reject": tally.reverse, "accepted": n - rejected}
    draws = dict(tally.draws)
    result = Reconstruction(
        speed_kmh=tally.speed,
        percentiles=pct,
        samples=n,
        seed=seed,
        samples_without_solution=rejected,
        reasons=reasons,
        inputs=dists,
        draws=draws,
        formulas=_formulas(dists, g, projection),
        fixed_inputs={"gravity": g, **tally.fixed},
        percentile_se=pct_se,
        launch_angle=tally.theta,
        projection=projection,
        options=options,
        samples_above_limit=tally.beyond,
        sliding_rule=rule,
        extremes={
            "low": [(v, x) for v, _, x in tally.low],
            "high": [(v, x) for v, _, x in tally.high],
        },
    )
    if rule:
        rule["theta_min_deg"] = _theta_min(result)
    result.warnings.extend(_warnings(result, dists, n))
    return result


def _theta_min(result: Reconstruction) -> dict:
    """``θ_min(e) = γ - atan μ_c(e)`` (degrees) at the ends of ``e``'s range: the least
    launch angle ``μ <= μ_c`` allows, at the median accepted speed (through the braking
    impulse) and the median γ, x_L and f_c."""
    d = result.inputs
    gam = d["impact_angle"].quantile(0.5, "impact_angle")
    x_l = d["contact_distance"].quantile(0.5, "contact_distance")
    decel = d.get("contact_decel", d["vehicle_decel"])
    f_c = decel.quantile(0.5, "contact_decel" if "contact_decel" in d else "vehicle_decel")
    v = result.percentiles.get(50, np.nan) / KMH
    if not np.isfinite(v):
        v = SPEED_LIMIT
    dv_b = -f_c * result.fixed_inputs["gravity"] * x_l / v
    out = {}
    for e in dict.fromkeys(d["restitution"].box("restitution")):
        mu_c = np.tan(gam) * (v + dv_b) / ((1.0 + e) * v + dv_b)
        out[f"{e:g}"] = float(np.degrees(gam - np.arctan(mu_c)))
    return out


def _span(dists, name):
    if name not in dists:
        return None
    lo, hi = dists[name].box(name)
    return (lo, hi)


def _formulas(dists, g, projection) -> dict:
    """Type I formulas at the median throw distance, with their applicability (quantiles
    of the input distributions, exact, not of the draws)."""

    def pct(k, q):
        return dists[k].quantile(q / 100.0, k)

    s_med = pct("throw_distance", 50)
    from_launch = s_med - pct("contact_distance", 50)  # Searle's distance starts at the launch
    f_lo, f_hi = pct("ground_drag", 5), pct("ground_drag", 95)
    h_lo, h_hi = pct("launch_height", 5), pct("launch_height", 95)
    try:
        v_min, _ = searle_speed_limits(from_launch, f_lo, g, h_hi)
        _, v_max = searle_speed_limits(from_launch, f_hi, g, h_lo)
        v_min, v_max = float(v_min), float(v_max)
    except ValueError:
        v_min = v_max = float("nan")
    forward = projection.kind == "forward"
    if projection.kind == "wrap":
        toor, toor_label = None, "not applicable: wrap projection (Eq 8 is for forward projection)"
    else:
        toor = float(toor_araszewski_speed(s_med)) * KMH
        toor_label = (
            "forward projection"
            if forward
            else "forward projection only; projection unknown (no leading-edge height b)"
        )
    out = {
        "toor_araszewski_kmh": toor,
        "toor_araszewski_applies": toor_label,
        "searle_min_kmh": v_min * KMH,
        "searle_max_kmh": v_max * KMH,
        "searle_is": SEARLE_IS,
        "searle_friction": [f_lo, f_hi],
        "searle_launch_height_m": [h_lo, h_hi],
        "searle_distance_m": from_launch,
        "throw_distance": s_med,
        "searle_impact_kmh": None,
        "searle_impact_note": "forward projection only",
    }
    if forward and np.isfinite(v_min):
        e_lo, e_hi = pct("restitution", 5), pct("restitution", 95)
        m_c, m_p = pct("vehicle_mass", 50), pct("pedestrian_mass", 50)
        out["searle_impact_kmh"] = [
            float(forward_impact_speed(v_min, m_c, m_p, e_hi)) * KMH,
            float(forward_impact_speed(v_max, m_c, m_p, e_lo)) * KMH,
        ]
        out["searle_impact_note"] = (
            "impact speed equivalent of Searle's projection-speed bounds, "
            "v_c = v_p (m_c + m_p) / ((1 + e) m_c) with e from its 95th (min) and 5th (max) "
            "percentile: a vertical front (γ = 0), no braking during contact"
        )
    return out


def _warnings(result: Reconstruction, dists, n) -> list[str]:
    """The flags of a run, one sentence each, only where they apply."""
    given_angle = result.options.get("launch_angle")
    out = plausibility_warnings(
        projection=result.projection,
        restitution=_span(dists, "restitution"),
        ground_drag=_span(dists, "ground_drag"),
        impulse_ratio=_span(dists, "impulse_ratio"),
        launch_angle_advice=None if given_angle else "--launch-angle",
    )
    out += _sliding_warnings(result, n)
    accepted = ~np.isnan(result.speed_kmh)
    wrap = result.projection is not None and result.projection.kind == "wrap"
    if wrap and not given_angle and accepted.any():
        th = result.launch_angle_percentiles_deg()
        out.append(
            f"wrap: the accepted samples imply launch angles {th[0]:.1f}° to {th[100]:.1f}° "
            f"(5th to 95th percentile {th[5]:.1f}° to {th[95]:.1f}°); compare with a measured "
            "or multibody launch angle"
        )
    grade = _span(dists, "road_grade")
    if grade is not None and (grade[0] != 0.0 or grade[1] != 0.0):
        lo, hi = (f"{np.degrees(x):g}°" for x in grade)
        out.append(
            f"road grade {lo if lo == hi else f'{lo} to {hi}'}: the model "
            "includes it, but the Type I formulas (Toor-Araszewski, Searle) are for a level "
            "road and are shown without it"
        )
    if result.samples_above_limit:
        k = result.samples_above_limit
        out.append(
            f"{k} of {n} samples ({100 * k / n:.2f} %) need more than the search limit "
            f"{SPEED_LIMIT * KMH:g} km/h: kept in the percentiles as ≥ {SPEED_LIMIT * KMH:g} km/h, "
            "not dropped"
        )
    if result.accepted == 0:
        out.append("no sample has an admissible solution")
    elif result.samples_without_solution:
        out.append(result.acceptance())
    return out


def _sliding_warnings(result: Reconstruction, n) -> list[str]:
    """What the rule μ <= μ_c did to the run, or would have done where it is not applied."""
    out = []
    rev = result.reasons.get(REASON_REVERSAL, 0)
    if rev:
        out.append(
            f"{rev} of {n} samples ({100 * rev / n:.1f} %) rejected: μ above the critical "
            "impulse ratio μ_c (the paper's regime is μ <= μ_c; --allow-sliding-reversal keeps "
            "them)"
        )
    rule = result.sliding_rule
    if not rule:
        return out
    if result.options.get("sliding_rule_chosen"):
        out.append("sliding reversal allowed: samples with μ > μ_c are kept")
    elif rule["accepted"]:
        k, m = rule["would_reject"], rule["accepted"]
        th = ", ".join(f"{t:.1f}° at e = {e}" for e, t in rule["theta_min_deg"].items())
        out.append(
            "wrap: μ <= μ_c (no sliding reversal, a rule for a friction) is not applied, μ "
            f"being effective here; it would reject {k} of {m} accepted samples "
            f"({100 * k / m:.1f} %), as it needs launch angles θ >= θ_min(e) = γ - atan μ_c(e): "
            f"{th}; --require-no-sliding-reversal applies it"
        )
    return out


def _ranks(x: np.ndarray) -> np.ndarray:
    """Ranks from 0, ties given their average rank (``scipy.stats.rankdata(x) - 1``)."""
    order = np.argsort(x)  # any sort: tied values share their average rank whatever their order
    xs = x[order]
    first = np.r_[True, xs[1:] != xs[:-1]]
    starts = np.flatnonzero(first)
    ends = np.r_[starts[1:], xs.size]
    ranks = np.empty(x.size)
    ranks[order] = ((starts + ends - 1) / 2.0)[np.cumsum(first) - 1]
    return ranks


def _spearman(x: np.ndarray, y_ranks: np.ndarray) -> float:
    """Spearman's rank correlation: Pearson's between the ranks (NaN for a constant input).
    Computed here rather than by ``scipy.stats.spearmanr``, whose import alone costs half a
    second of CPU, more than the whole correlation."""
    rx = _ranks(x)
    rx, ry = rx - rx.mean(), y_ranks - y_ranks.mean()
    den = np.sqrt((rx @ rx) * (ry @ ry))
    return float(rx @ ry / den) if den > 0 else float("nan")


def _vehicle_travel(speed, draws, g, vehicle_convention="momentum"):
    """Model vehicle travel ``s_veh`` of every sample at its speed (NaN speeds give junk)."""
    f_c = draws.get("contact_decel", draws["vehicle_decel"])
    v = np.where(np.isfinite(speed), speed, 1.0)
    _, _, v_cx = _throw_distance(
        v, *_kernel_args(draws, g, f_c), vehicle_convention=vehicle_convention
    )
    phi = np.asarray(draws.get("road_grade", 0.0), float)
    a_eff = draws["vehicle_decel"] * np.cos(phi) + np.sin(phi)
    return draws["contact_distance"] + draws["uniform_distance"] + v_cx**2 / (2.0 * a_eff * g)


SENSITIVITY_COLUMNS = (
    "input",
    "low_value",
    "high_value",
    "speed_kmh_at_low",
    "speed_kmh_at_high",
    "swing_kmh",
    "spearman",
)


def sensitivity(result: Reconstruction, low: float = 5.0, high: float = 95.0):
    """How much each uncertain input moves the speed.

    For each uncertain input, one at a time: the speed with that input at its ``low`` and
    ``high`` percentile and every other input at its median (a tornado chart's bars, which
    swing about :func:`speed_at_medians`, the speed with every input at its median); and
    Spearman's rank correlation between the input's draws and the solved speeds. The
    percentiles and medians are those of the accepted samples (the admissible region), and
    the same admissibility applies: a bar whose end is inadmissible is NaN. Above
    :data:`RETAIN` samples they come from the retained (first) samples.

    Returns
    -------
    pandas.DataFrame sorted by swing (largest first; NaN last, ties in input order):
    ``input``, ``low_value``, ``high_value``, ``speed_kmh_at_low``, ``speed_kmh_at_high``,
    ``swing_kmh``, ``spearman``.
    """
    import pandas as pd

    rows = sensitivity_rows(result, low, high)
    return pd.DataFrame(rows, columns=list(SENSITIVITY_COLUMNS))


def sensitivity_rows(
    result: Reconstruction, low: float = 5.0, high: float = 95.0, *, rank_correlation=True
) -> list[dict]:
    """The rows of :func:`sensitivity` as dicts, in its order, without pandas (for the
    command line). ``rank_correlation=False`` leaves ``spearman`` out (None), which the
    command line does not print."""
    return _by_swing(_sensitivity_table(result, low, high, rank_correlation))


ANGLE_INPUTS = ("impact_angle", "launch_angle", "road_grade")  # radians inside, degrees shown


def input_label(name: str) -> str:
    """An input's name with the unit its values are shown in: ``"impact_angle, °"`` (angles
    in degrees, see :func:`sensitivity_in_units`), ``"launch_height, m"``, ``"restitution"``
    (no unit)."""
    unit = "°" if name in ANGLE_INPUTS else RANGES.get(name, (0, 0, 0, 0, ""))[4]
    return f"{name}, {unit}" if unit else name


def sensitivity_in_units(table):
    """:func:`sensitivity`'s table as shown to a reader: ``low_value`` and ``high_value`` of
    the angles (:data:`ANGLE_INPUTS`, radians in the model) in degrees, and each ``input``
    labelled with the unit of its values (:func:`input_label`); the speeds are km/h as
    before. A new table; ``table`` is not changed."""
    out = table.copy()
    angle = out["input"].isin(ANGLE_INPUTS)
    for column in ("low_value", "high_value"):
        out[column] = out[column].where(~angle, np.degrees(out[column]))
    out["input"] = [input_label(n) for n in out["input"]]
    return out


def _by_swing(rows: list[dict]) -> list[dict]:
    """``rows`` by ``swing_kmh``, largest first, NaN last, ties in their order, on every
    processor: ``DataFrame.sort_values("swing_kmh", ascending=False, kind="stable")``.
    (pandas' default, quicksort, leaves ties in whatever order numpy's quicksort gives,
    which differs between processors: AVX-512 machines sort with another algorithm.)"""
    swing = np.array([r["swing_kmh"] for r in rows], dtype=float)
    return [rows[i] for i in np.argsort(-swing, kind="stable")]  # numpy sorts NaN last


def _median_inputs(result: Reconstruction) -> tuple[dict, dict]:
    """Each input's accepted draws, sorted (every draw if none was accepted), and the inputs
    at the centre of :func:`sensitivity`: the fixed ones at their values, the uncertain ones at
    the medians of those draws."""
    accepted = result.valid
    if not accepted.any():
        accepted = np.ones_like(accepted)
    # each input's accepted draws, sorted once: its median and percentiles are the same
    # order statistics as from the draws unsorted
    ordered = {k: np.sort(v[accepted]) for k, v in result.draws.items()}
    medians = {k: float(np.median(v)) for k, v in ordered.items()}
    return ordered, {**result.fixed_inputs, **medians}


def _speeds_at(result: Reconstruction, base: dict, name=None, values=(np.nan,)) -> np.ndarray:
    """The speeds (m/s; NaN: inadmissible) with every input at ``base`` except ``name`` at
    each of ``values`` (none: one speed, at ``base``), under the run's admissibility rule."""
    values = np.asarray(values, dtype=float)
    case = {k: np.full(values.shape, base[k], dtype=float) for k in base if k != "gravity"}
    if name is not None:
        case[name] = values
    steep = np.zeros(values.shape, dtype=bool)
    if "launch_angle" in case:
        diff = case["impact_angle"] - case["launch_angle"]
        case["impulse_ratio"], steep = np.tan(np.clip(diff, 0, None)), diff < 0
    case["gravity"] = base["gravity"]
    case.setdefault("contact_decel", case["vehicle_decel"])
    case["fraction_mode"] = bool(result.options.get("impulse_ratio_fraction"))
    if case["fraction_mode"]:
        case["impulse_ratio"] = case["impulse_ratio_fraction"]
    rule = bool(result.options.get("sliding_rule", False))
    v, _, _, _ = _solve(case, case["throw_distance"], rule)
    return np.where(steep, np.nan, v)


def speed_at_medians(result: Reconstruction) -> float:
    """The impact speed, km/h, with every uncertain input at the median of its accepted draws
    and the fixed inputs at their values: the speed that :func:`sensitivity`'s bars swing
    about (each bar moves one input from it), under the run's admissibility rule (NaN if
    inadmissible). It is not the Monte Carlo median of the speed: the model is not linear, so
    the two differ, the more so the wider the ranges."""
    _, base = _median_inputs(result)
    return float(_speeds_at(result, base)[0] * KMH)


def _sensitivity_table(result: Reconstruction, low, high, rank_correlation) -> list[dict]:
    derived = "launch_angle" in result.draws or result.options.get("impulse_ratio_fraction")
    names = [k for k in result.draws if k != "impulse_ratio" or not derived]
    ordered, base = _median_inputs(result)
    rows = []
    ok = result.valid.copy()
    ok[200_000:] = False  # rank correlations from the first 200 000 samples: ample, and fast
    speed_ranks = _ranks(result.speed_kmh[ok]) if rank_correlation else None
    for name in names:
        lo, hi = np.percentile(ordered[name], [low, high])
        v = _speeds_at(result, base, name, [lo, hi])
        rho = None
        if rank_correlation:
            rho = _spearman(result.draws[name][ok], speed_ranks) if ok.sum() > 2 else np.nan
            rho = float(rho)
        rows.append(
            {
                "input": name,
                "low_value": lo,
                "high_value": hi,
                "speed_kmh_at_low": v[0] * KMH,
                "speed_kmh_at_high": v[1] * KMH,
                "swing_kmh": abs(v[1] - v[0]) * KMH,
                "spearman": rho,
            }
        )
    return rows


@dataclass(frozen=True)
class Bounds:
    """Result of :func:`speed_bounds`: the least and greatest admissible impact speed.

    Attributes
    ----------
    speed_kmh_min, speed_kmh_max : float
        km/h. A bound at the search limit (:data:`SPEED_LIMIT`) is a lower bound on the
        true one ("≥ 1000 km/h: search limit"; ``at_limit``).
    at_min, at_max : dict
        The uncertain inputs at each (SI units; ``impulse_ratio`` included when it follows
        from a launch angle); empty for a bound at the search limit found from the samples.
    box : dict
        The box searched, ``{input: (low, high)}`` (SI units).
    converged : (bool, bool)
        Whether the optimiser reported success at the minimum and at the maximum; never
        True for a bound at the search limit.
    message : (str, str)
        The optimiser's messages (or why a bound is at the search limit).
    at_limit : (bool, bool)
        Whether each bound is the search limit rather than an optimum.
    not_unique : (tuple, tuple)
        The inputs that the minimum (maximum) does not determine: optimiser runs from
        different starts reached the same speed (to 1e-9 of it) with these inputs at
        different values, so the optimum lies on a ridge of equal speed (for example
        ``γ − atan μ`` fixed, where the throw depends on that difference only). Their values
        in ``at_min``/``at_max`` are one point of the ridge and are not to be shown as *the*
        inputs at the bound.
    """

    speed_kmh_min: float
    speed_kmh_max: float
    at_min: dict
    at_max: dict
    box: dict
    converged: tuple
    message: tuple
    at_limit: tuple = (False, False)
    not_unique: tuple = ((), ())

    def describe(self, which: str) -> str:
        """``"min"`` or ``"max"`` as printed: the number, or "≥ 1000.0 km/h: search limit"."""
        i = 0 if which == "min" else 1
        v = (self.speed_kmh_min, self.speed_kmh_max)[i]
        if self.at_limit[i]:
            return f"≥ {v:.1f} km/h: search limit"
        state = "converged" if self.converged[i] else "not converged: " + self.message[i]
        return f"{v:.1f} km/h ({state})"

    def as_dict(self) -> dict:
        """The bounds as the JSON of ``pedthrow speed --bounds`` shows them, to the accuracy of
        the search, not to its round-off (which moves with the processor and the BLAS kernel):
        each speed to :data:`BOUND_DIGITS` significant digits, each input at a bound to
        :data:`BOX_ACCURACY` of its box's width (so an input on an end of its box is that end).
        An input the bound does not determine (``not_unique``) is ``None``: its value is one
        point of a ridge of equal speed, picked by the last bits of the optimiser's arithmetic,
        not the input at the bound. The attributes keep the optimiser's own values."""
        at_min, at_max = (
            {k: None if k in ridge else _to_box_accuracy(v, self.box.get(k)) for k, v in at.items()}
            for at, ridge in ((self.at_min, self.not_unique[0]), (self.at_max, self.not_unique[1]))
        )
        return {
            "speed_kmh_min": _significant(self.speed_kmh_min, BOUND_DIGITS),
            "speed_kmh_max": _significant(self.speed_kmh_max, BOUND_DIGITS),
            "at_min": at_min,
            "at_max": at_max,
            "bounds_box": {k: list(v) for k, v in self.box.items()},
            "bounds_converged": list(self.converged),
            "bounds_at_search_limit": list(self.at_limit),
            "not_unique_at_min": list(self.not_unique[0]),
            "not_unique_at_max": list(self.not_unique[1]),
            "search_limit_kmh": SPEED_LIMIT * KMH,
            "bounds_meaning": (
                "deterministic minimum and maximum impact speed over the box of the uncertain "
                "inputs (uniform and triangular: their range; normal: mean ± 3 sd cut to the "
                "physical range), subject to the same admissibility and scene constraints as "
                "the samples; found by constrained optimisation (scipy SLSQP)"
            ),
        }


BOUND_DIGITS = 9
"""Significant digits of a bound's speed (:func:`speed_bounds`). The optimiser's answers from
different starts count as the same optimum when they agree to 1e-9 of the speed, and each is
polished to 1e-12 m/s; digits beyond the ninth are round-off, which moves with the processor
and the BLAS kernel (43 units in the last place between two OpenBLAS kernels for one case)."""
BOX_ACCURACY = 1e-9
"""The inputs at a bound are kept to the power of ten at or below 1e-9 of their box's width:
the optimiser finds them to about 1e-8 of it, and an input on an end of its box comes out as
that end, not as ``60.00000000000001`` kg."""


def _significant(value: float, digits: int) -> float:
    """``value`` rounded to ``digits`` significant digits, as it is printed
    (:func:`pedthrow.data.round_printed`; 0, NaN and inf kept; no ``-0.0``)."""
    value = float(value)
    if value == 0.0 or not math.isfinite(value):
        return value + 0.0
    return float(round_printed(value, digits - 1 - math.floor(math.log10(abs(value)))))


def _to_box_accuracy(value: float, box) -> float:
    """``value`` rounded to :data:`BOX_ACCURACY` of the width of ``box`` ``(low, high)``, as it
    is printed (to :data:`BOUND_DIGITS` significant digits without a box or for a box of no
    width)."""
    width = float(box[1]) - float(box[0]) if box is not None else 0.0
    if not (width > 0.0 and math.isfinite(width)):
        return _significant(value, BOUND_DIGITS)
    return float(round_printed(value, -math.floor(math.log10(BOX_ACCURACY * width))))


class _BoundProblem:
    """The optimisation of :func:`speed_bounds`: the unknowns ``z = (v_c / 10, inputs
    scaled to [0, 1] over their box)``, the throw-distance equality and the admissibility
    and scene inequalities of the run."""

    V_SCALE = 10.0  # m/s: the speed's unknown is v_c / 10, of order one like the others

    def __init__(self, result: Reconstruction):
        self.opt = result.options
        self.names = [k for k, d in result.inputs.items() if d.uncertain]
        self.box = {k: result.inputs[k].box(k) for k in self.names}
        self.lo = np.array([self.box[k][0] for k in self.names])
        self.width = np.array([self.box[k][1] - self.box[k][0] for k in self.names])
        self.fixed = dict(result.fixed_inputs)
        self.top = SPEED_BOUNDS[1]  # m/s: the speed searched up to, grown as the bracket is
        self.bounds = []

    def inputs(self, z) -> dict:
        case = dict(self.fixed)
        x = self.lo + z[1:] * self.width
        case.update({k: float(xi) for k, xi in zip(self.names, x, strict=True)})
        if self.opt.get("launch_angle"):
            case["impulse_ratio"] = np.tan(max(case["impact_angle"] - case["launch_angle"], 0.0))
        case.setdefault("contact_decel", case["vehicle_decel"])
        return case

    def parts(self, z):
        case = self.inputs(z)
        v = z[0] * self.V_SCALE
        if self.opt.get("impulse_ratio_fraction"):
            gam = case["impact_angle"]
            case["impulse_ratio"] = float(
                _mu_from_fraction(
                    v,
                    case["impulse_ratio_fraction"],
                    np.cos(gam),
                    np.sin(gam),
                    case["restitution"],
                    case["contact_distance"],
                    case["gravity"],
                    case["contact_decel"],
                )
            )
        a = _kernel_args(case, case["gravity"], case["contact_decel"])
        conv = self.opt.get("vehicle_convention", "momentum")
        s_p, p_n, v_cx = _throw_distance(v, *a, vehicle_convention=conv)
        return case, v, float(s_p), float(p_n), float(v_cx)

    def equality(self, z):
        case, _, s_p, _, _ = self.parts(z)
        return np.array([s_p - case["throw_distance"]])

    def inequalities(self, z):
        case, v, s_p, p_n, v_cx = self.parts(z)
        r = np.tan(case["impact_angle"])
        e, mu = case["restitution"], case["impulse_ratio"]
        out = [p_n / 1000.0, v_cx, _ke_bracket(e, mu, r)]
        if self.opt.get("sliding_rule", not self.opt.get("allow_sliding_reversal")):
            dv_b = -case["contact_decel"] * case["gravity"] * case["contact_distance"] / v
            mu_c = r * (v + dv_b) / ((1.0 + e) * v + dv_b)
            out.append(mu_c - mu)
        if self.opt.get("launch_angle"):
            out.append(case["impact_angle"] - case["launch_angle"])
        if self.opt.get("vehicle_travel") is not None or self.opt.get("rest_gap") is not None:
            phi = case.get("road_grade", 0.0)
            a_eff = case["vehicle_decel"] * np.cos(phi) + np.sin(phi)
            s_veh = (
                case["contact_distance"]
                + case["uniform_distance"]
                + v_cx**2 / (2.0 * a_eff * case["gravity"])
            )
            for key, model in (("vehicle_travel", s_veh), ("rest_gap", s_veh - s_p)):
                if self.opt.get(key) is not None:
                    tol = self.opt[f"{key}_tolerance"]
                    out += [tol - (model - self.opt[key]), tol + (model - self.opt[key])]
        return np.array(out, dtype=float)

    def start(self, speed_kmh: float, x: dict) -> np.ndarray:
        """An accepted sample as a point of ``z``."""
        z = (np.array([x[k] for k in self.names]) - self.lo) / np.where(
            self.width > 0, self.width, 1.0
        )
        return np.concatenate([[speed_kmh / KMH / self.V_SCALE], np.clip(z, 0, 1)])

    def polish(self, z):
        """The optimiser's inputs with the speed solved to the root finder's tolerance;
        ``None`` where no speed up to the search limit gives the throw distance."""
        from scipy.optimize import brentq

        def g(v):
            return self.equality(np.concatenate([[v / self.V_SCALE], z[1:]]))[0]

        if not g(SPEED_BOUNDS[0]) < 0 < g(SPEED_LIMIT):
            return None
        v = brentq(g, SPEED_BOUNDS[0], SPEED_LIMIT, xtol=1e-12, rtol=4 * np.finfo(float).eps)
        return np.concatenate([[v / self.V_SCALE], z[1:]])

    def feasible(self, z) -> bool:
        return z is not None and bool(np.all(self.inequalities(z) >= -1e-9))

    def optimise(self, sign: float, starts: list):
        """The least (``sign`` 1) or greatest (-1) feasible speed from the starts: the best
        of the optimiser's polished answers and of the starting samples themselves (so every
        sample lies inside the bounds even where SLSQP stops early)."""

        constraints = [
            {"type": "eq", "fun": self.equality},
            {"type": "ineq", "fun": self.inequalities},
        ]
        while max(v for v, _ in starts) / KMH >= self.top and self.top < SPEED_LIMIT:
            self.top = min(2.0 * self.top, SPEED_LIMIT)
        while True:
            self.bounds = [(SPEED_BOUNDS[0] / self.V_SCALE, self.top / self.V_SCALE)]
            self.bounds += [(0.0, 1.0)] * len(self.names)
            best, best_res, ties = self._optimise(sign, starts, constraints)
            v = best[0] * self.V_SCALE
            if sign > 0 or v < self.top * (1 - 1e-9) or self.top >= SPEED_LIMIT:
                break
            self.top = min(2.0 * self.top, SPEED_LIMIT)  # the maximum is at the top: grow it
        case = self.parts(best)[0]
        at = {k: case[k] for k in self.names}
        if "launch_angle" in at:  # within 1e-9 above γ, μ = tan(max(γ - θ, 0)) = 0: θ is γ
            at["launch_angle"] = min(at["launch_angle"], case["impact_angle"])
        if self.opt.get("launch_angle") or self.opt.get("impulse_ratio_fraction"):
            at["impulse_ratio"] = case["impulse_ratio"]
        return v * KMH, at, bool(best_res.success), str(best_res.message), self._spread(ties)

    def _spread(self, ties) -> tuple:
        """The inputs that differ between optima of equal speed (by more than 1e-6 of their
        box width, the optimiser's accuracy being about 1e-8 of it): the bound does not
        determine them."""
        if len(ties) < 2:
            return ()
        cases = [self.parts(z)[0] for z in ties]
        out = []
        for k in self.names:
            values = [c[k] for c in cases]
            lo, hi = self.box[k]
            if max(values) - min(values) > 1e-6 * max(hi - lo, 1e-12):
                out.append(k)
        return tuple(out)

    def _optimise(self, sign, starts, constraints):
        from scipy.optimize import minimize

        low, high = [b[0] for b in self.bounds], [b[1] for b in self.bounds]
        best, best_res = None, None
        optima = []  # (speed, z) of every converged, feasible optimiser answer, in start order
        points = [self.start(speed_kmh, x) for speed_kmh, x in starts]
        for i, z0 in enumerate(points):
            if i == len(starts):  # a restart from the best point when SLSQP stopped early
                if best_res.success:
                    break
            res = minimize(
                lambda z, s=sign: s * z[0],
                z0,
                method="SLSQP",
                bounds=self.bounds,
                constraints=constraints,
                options={"ftol": 1e-12, "maxiter": 500},
            )
            z = self.polish(np.clip(res.x, low, high))
            if res.success and self.feasible(z):
                optima.append(z)
            for cand in (z, z0):  # the start (an accepted sample) is a candidate too
                if self.feasible(cand) and (best is None or sign * cand[0] < sign * best[0]):
                    best, best_res = cand, res
                elif best is not None and cand is z and res.success and self.feasible(z):
                    if abs(cand[0] - best[0]) <= 1e-12 * abs(best[0]):  # the same optimum
                        best_res = res  # confirmed by a run that converged
            if i == len(starts) - 1 and best is not None and not best_res.success:
                points.append(best.copy())
        if best is None:
            raise RuntimeError("speed_bounds: the optimiser found no point meeting the constraints")
        # Optima of the same speed: the bound is the speed, and the point reported is the
        # first start's (not whichever the last bits of round-off favour); the inputs that
        # differ between them are not determined by the bound.
        ties = [z for z in optima if abs(z[0] - best[0]) <= 1e-9 * abs(best[0])]
        if ties and best_res.success:
            best = ties[0]
        return best, best_res, ties


def speed_bounds(result: Reconstruction, starts: int = 4) -> Bounds:
    """Least and greatest impact speed over the box of the uncertain inputs (optimised).

    The unknowns are the speed ``v_c`` and the uncertain inputs, scaled to ``[0, 1]`` over
    their box. The speed is minimised (maximised) by ``scipy.optimize.minimize`` (SLSQP)
    subject to ``s_p(v_c, inputs) = throw_distance`` and to the admissibility the samples
    satisfy: a positive normal impulse and vehicle speed after contact, Eq 5 >= 0,
    ``μ <= μ_c`` where the run applied it, ``θ <= γ`` for a measured launch angle, and the
    vehicle-travel and rest-gap tolerances. The optimiser starts from the ``starts``
    accepted samples with the lowest (highest) speeds of the whole run; the answer is the
    best of the points the optimiser returns that satisfy the constraints (to 1e-9 m of
    throw distance) and of the starting samples themselves. The speed is searched up to
    :data:`SPEED_LIMIT`: when accepted samples lie beyond it, or the optimum reaches it, the
    maximum is reported at the search limit (``at_limit``), never as converged.

    Parameters
    ----------
    result : Reconstruction
        A run of :func:`reconstruct` with at least one accepted sample.
    starts : int
        Starting points per direction, >= 1.

    Returns
    -------
    Bounds
    """
    starts = int(check("starts", starts, 1))
    low, high = result.extremes.get("low", []), result.extremes.get("high", [])
    if not low and not result.samples_above_limit:
        raise ValueError("speed_bounds needs at least one accepted sample")
    problem = _BoundProblem(result)
    if not problem.names and low and not result.samples_above_limit:
        # every input fixed: the box is one point, and its speed is the samples' (nothing to
        # optimise; SLSQP on the speed alone ran to its iteration limit for the maximum)
        why = "every input is fixed: the box is one point"
        return Bounds(
            speed_kmh_min=float(low[0][0]),
            speed_kmh_max=float(high[0][0]),
            at_min={},
            at_max={},
            box={},
            converged=(True, True),
            message=(why, why),
            at_limit=(False, False),
            not_unique=((), ()),
        )
    limit_kmh = SPEED_LIMIT * KMH
    found, limited = [], []
    for sign, picks in ((1.0, low[:starts]), (-1.0, high[:starts])):
        if sign < 0 and result.samples_above_limit:
            why = f"{result.samples_above_limit} accepted samples need more than the search limit"
            found.append((limit_kmh, {}, False, why, ()))
            limited.append(True)
            continue
        if not picks:  # every accepted sample is beyond the limit: the minimum is too
            why = "every accepted sample is beyond the search limit"
            found.append((limit_kmh, {}, False, why, ()))
            limited.append(True)
            continue
        v, at, ok, msg, spread = problem.optimise(sign, picks)
        at_limit = v >= limit_kmh * (1 - 1e-9)
        found.append((v, at, ok and not at_limit, "search limit" if at_limit else msg, spread))
        limited.append(bool(at_limit))
    (v_min, at_min, ok_min, msg_min, nu_min), (v_max, at_max, ok_max, msg_max, nu_max) = found
    return Bounds(
        speed_kmh_min=float(v_min),
        speed_kmh_max=float(v_max),
        at_min=at_min,
        at_max=at_max,
        box=problem.box,
        converged=(ok_min, ok_max),
        message=(msg_min, msg_max),
        at_limit=tuple(limited),
        not_unique=(nu_min, nu_max),
    )
