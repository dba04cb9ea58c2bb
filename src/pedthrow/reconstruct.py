"""Impact speed from a measured throw distance, with an honest uncertainty range.

The Type II model (:mod:`pedthrow.throw`) is solved for the vehicle speed ``v_c`` that
gives the measured throw distance ``s_p``. Any input may be uncertain: a fixed value,
a uniform range, a triangular or a normal distribution (truncated to the input's
physical range). A seeded Monte Carlo draws the inputs, solves every sample at once
(``scipy.optimize.elementwise.find_root``, Chandrupatla's bracketing method, over
arrays), and returns the speed distribution with its percentiles.

Samples without a physical solution are counted by reason, never dropped silently.
A measured launch angle fixes ``μ = tan(γ - θ)`` per sample (the launch angle of this
model is ``γ - atan μ`` whatever the speed); a measured vehicle rest position keeps
only the samples whose vehicle travel lies within a tolerance of it.

As Brach (2016) puts it, reconstruction uncertainty "is a matter of how closely the
model's parameters match the specific accident being reconstructed": the ranges given
here are the reconstructionist's statement of that match, and the result is only as
honest as they are.
"""

from __future__ import annotations

import sys
import time
from dataclasses import dataclass, field

import numpy as np
from scipy.optimize.elementwise import find_root
from scipy.special import ndtr, ndtri

from ._validate import check
from .formulas import searle_speed_limits, toor_araszewski_speed
from .impact import GRAVITY, _ke_bracket
from .throw import _throw_distance, check_vehicle_convention

__all__ = [
    "Distribution",
    "Reconstruction",
    "fixed",
    "normal",
    "parse_distribution",
    "reconstruct",
    "sensitivity",
    "triangular",
    "uniform",
]

KMH = 3.6
SPEED_BOUNDS = (0.5, 70.0)  # m/s searched for a solution: 1.8 to 252 km/h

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
}
ORDER = tuple(RANGES)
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
        return f"normal, mean {p[0]}, sd {p[1]}{u} (truncated)"

    def check(self, name: str) -> None:
        """Raise ParameterError if the distribution's support leaves the physical range."""
        lo, hi, lo_c, hi_c, unit = RANGES[name]
        if self.kind == "normal":
            check(name, self.params[0], lo, hi, lower_closed=lo_c, upper_closed=hi_c, unit=unit)
        else:
            for x in (self.params[0], self.params[-1]):
                check(name, x, lo, hi, lower_closed=lo_c, upper_closed=hi_c, unit=unit)

    def sample(self, rng: np.random.Generator, n: int, name: str) -> np.ndarray:
        """``n`` draws (one array); a fixed value is returned as a 0-d array."""
        p = self.params
        if not self.uncertain:
            return np.asarray(float(p[0]))
        if self.kind == "uniform":
            return rng.uniform(p[0], p[1], n)
        if self.kind == "triangular":
            return rng.triangular(p[0], p[1], p[2], n)
        lo, hi = RANGES[name][:2]
        a, b = ndtr((lo - p[0]) / p[1]), ndtr((hi - p[0]) / p[1])
        x = p[0] + p[1] * ndtri(rng.uniform(a, b, n))
        # An open bound (e.g. f_p > 0) reached only through rounding is moved just inside.
        return np.clip(x, np.nextafter(lo, np.inf), np.nextafter(hi, -np.inf))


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


def _as_distribution(value) -> Distribution:
    return value if isinstance(value, Distribution) else fixed(value)


@dataclass(frozen=True)
class Reconstruction:
    """Result of :func:`reconstruct`.

    Attributes
    ----------
    speed_kmh : ndarray
        The solved impact speed of every sample, km/h; NaN where there is no physical solution.
    percentiles : dict
        ``{5: ..., 50: ..., 95: ...}`` (km/h) over the samples with a solution.
    samples, seed : int
    samples_without_solution : int
    reasons : dict
        Samples without solution, by reason.
    inputs : dict
        Each input's distribution, as given.
    draws : dict
        The drawn value of each uncertain input, per sample (SI units).
    formulas : dict
        Type I speeds for the same throw distance (km/h), for comparison.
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

    @property
    def valid(self) -> np.ndarray:
        return np.isfinite(self.speed_kmh)

    def as_dict(self) -> dict:
        """Plain-JSON summary (the keys of ``pedthrow speed --json``)."""
        out = {f"speed_kmh_p{int(q):02d}": v for q, v in self.percentiles.items()}
        return {
            **out,
            "samples": self.samples,
            "samples_without_solution": self.samples_without_solution,
            "reasons_without_solution": self.reasons,
            "seed": self.seed,
            "inputs": {k: d.describe(RANGES[k][4]) for k, d in self.inputs.items()},
            "formulas": self.formulas,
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
    )


def _solve(args: dict, target) -> tuple[np.ndarray, dict[str, np.ndarray]]:
    """Vectorised solve of ``s_p(v) = target``; returns speeds (NaN = none) and reason masks."""
    a = _kernel_args(args, args["gravity"], args["contact_decel"])

    def f(v, *p):
        return _throw_distance(v, *p[:-1])[0] - p[-1]

    shape = np.broadcast_shapes(*(x.shape for x in a), np.shape(target))
    lo = np.full(shape, SPEED_BOUNDS[0])
    hi = np.full(shape, SPEED_BOUNDS[1])
    p = (*a, np.asarray(target, dtype=float))
    f_lo, f_hi = f(lo, *p), f(hi, *p)
    bracketed = (f_lo < 0) & (f_hi > 0)
    v = np.full(shape, np.nan)
    if bracketed.any():
        sub = tuple(np.broadcast_to(x, shape)[bracketed] for x in p)
        res = find_root(
            f, (lo[bracketed], hi[bracketed]), args=sub, tolerances={"xatol": 1e-5, "xrtol": 1e-9}
        )
        v[bracketed] = np.where(res.success, res.x, np.nan)
    _, p_n, v_cx = _throw_distance(np.where(np.isfinite(v), v, 1.0), *a)
    stopped = np.isfinite(v) & ((p_n <= 0) | (v_cx <= 0))
    energy = np.isfinite(v) & (
        np.broadcast_to(
            _ke_bracket(args["restitution"], args["impulse_ratio"], np.tan(args["impact_angle"])),
            shape,
        )
        < -1e-12
    )
    reasons = {
        f"no speed from {SPEED_BOUNDS[0] * KMH:g} to {SPEED_BOUNDS[1] * KMH:g} km/h gives the "
        "throw distance": ~bracketed,
        "the vehicle would stop during contact": stopped,
        "the impulse ratio makes the contact create energy (Eq 5 < 0)": energy & ~stopped,
    }
    v = np.where(stopped | energy, np.nan, v)
    return v, reasons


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
    launch_angle=None,
    vehicle_travel=None,
    vehicle_travel_tolerance=0.5,
    vehicle_convention="momentum",
    samples=100_000,
    seed=0,
    percentiles=(5, 50, 95),
    progress=None,
    chunk=2**18,
) -> Reconstruction:
    """Monte Carlo reconstruction of the impact speed from a measured throw distance.

    Parameters
    ----------
    throw_distance : float or Distribution
        Measured ``s_p``, first contact to the pedestrian's rest, m (may carry its own
        measurement uncertainty).
    vehicle_mass, pedestrian_mass, impact_angle, restitution, impulse_ratio, ground_drag,
    launch_height, vehicle_decel, contact_distance, uniform_distance : float or Distribution
        As in :func:`pedthrow.throw.throw` (SI units, ``impact_angle`` in radians).
    gravity : float
        m/s².
    contact_decel : float, optional
        ``f_c`` during contact, in g; default: each sample's ``vehicle_decel``.
    launch_angle : float or Distribution, optional
        Measured launch angle, radians: sets ``μ = tan(γ - θ)`` per sample, replacing
        ``impulse_ratio``.
    vehicle_travel : float, optional
        Measured vehicle travel from first contact to rest, m: samples whose model
        vehicle travel is further than ``vehicle_travel_tolerance`` (m) from it are
        counted without solution.
    vehicle_convention : {"momentum", "sheet"}
        How the vehicle's speed after contact, and so its travel, is computed (see
        :func:`pedthrow.throw.vehicle_speed_after`); used only with ``vehicle_travel``.
    samples : int
        Number of Monte Carlo samples, >= 1.
    seed : int
        Seed of the ``numpy.random.Generator``: the same seed gives the same numbers.
    percentiles : sequence of float
        Percentiles of the speed to report.
    progress : bool, optional
        Show a progress bar on stderr; default: only if the run would take over about 2 s.
    chunk : int
        Samples solved at a time (memory), without effect on the result.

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
    }
    if launch_angle is not None:
        given["launch_angle"] = launch_angle
    dists = {k: _as_distribution(v) for k, v in given.items()}
    if launch_angle is not None:
        dists.pop("impulse_ratio")  # set per sample by the launch angle
    for name, d in dists.items():
        d.check(name)
    n = int(check("samples", samples, 1, 1e8))
    g = float(check("gravity", gravity, 0, lower_closed=False, unit="m/s²"))
    if contact_decel is not None:
        check("contact_decel", contact_decel, 0, unit="g")
    check_vehicle_convention(vehicle_convention)
    if vehicle_travel is not None:
        check("vehicle_travel", vehicle_travel, 0, lower_closed=False, unit="m")
        check("vehicle_travel_tolerance", vehicle_travel_tolerance, 0, lower_closed=False, unit="m")
    rng = np.random.default_rng(seed)
    draws = {name: dists[name].sample(rng, n, name) for name in ORDER if name in dists}
    reason_counts: dict[str, int] = {}
    if launch_angle is not None:
        surface_minus_launch = draws["impact_angle"] - draws["launch_angle"]
        draws["impulse_ratio"] = np.tan(np.clip(surface_minus_launch, 0.0, None))
        if not np.ndim(draws["impulse_ratio"]):
            draws["impulse_ratio"] = float(draws["impulse_ratio"])
        steep = np.broadcast_to(surface_minus_launch < 0, (n,))
    else:
        steep = np.zeros(n, dtype=bool)

    speed = np.full(n, np.nan)
    masks: dict[str, np.ndarray] = {}
    start = time.perf_counter()
    bar = None
    for i0 in range(0, n, chunk):
        i1 = min(i0 + chunk, n)
        part = {k: (v[i0:i1] if np.ndim(v) else v) for k, v in draws.items()}
        part["gravity"] = g
        part["contact_decel"] = part["vehicle_decel"] if contact_decel is None else contact_decel
        v, reasons = _solve(part, part["throw_distance"])
        v = np.broadcast_to(v, (i1 - i0,))
        speed[i0:i1] = v
        for key, mask in reasons.items():
            masks.setdefault(key, np.zeros(n, dtype=bool))[i0:i1] = np.broadcast_to(mask, v.shape)
        if bar is None and i1 < n:
            expected = (time.perf_counter() - start) * n / i1
            if progress or (progress is None and expected > 2.0):
                from tqdm import tqdm

                bar = tqdm(total=n, initial=i1, unit="sample", file=sys.stderr, leave=False)
        elif bar is not None:
            bar.update(i1 - i0)
    if bar is not None:
        bar.close()
    if steep.any():
        masks["the launch angle is above the surface angle (μ would be < 0)"] = steep
        speed[steep] = np.nan
    if vehicle_travel is not None:
        s_veh = _vehicle_travel(speed, draws, g, contact_decel, vehicle_convention)
        off = np.isfinite(speed) & (np.abs(s_veh - vehicle_travel) > vehicle_travel_tolerance)
        masks[
            f"the vehicle's travel is more than {vehicle_travel_tolerance:g} m from the "
            f"measured {vehicle_travel:g} m"
        ] = off
        speed[off] = np.nan
    for key, mask in masks.items():
        if mask.any():
            reason_counts[key] = int(mask.sum())
    speed_kmh = speed * KMH
    ok = np.isfinite(speed_kmh)
    pct = {
        q: (float(np.percentile(speed_kmh[ok], q)) if ok.any() else float("nan"))
        for q in percentiles
    }
    s_med = float(np.median(draws["throw_distance"]))
    f_p = np.broadcast_to(draws["ground_drag"], (n,))
    f_lo, f_hi = (float(np.percentile(f_p, 5)), float(np.percentile(f_p, 95)))
    v_min, _ = searle_speed_limits(s_med, f_lo, g)
    _, v_max = searle_speed_limits(s_med, f_hi, g)
    formulas = {
        "toor_araszewski_kmh": float(toor_araszewski_speed(s_med)) * KMH,
        "searle_min_kmh": float(v_min) * KMH,
        "searle_max_kmh": float(v_max) * KMH,
        "searle_friction": [f_lo, f_hi],
        "throw_distance": s_med,
    }
    uncertain = {k: v for k, v in draws.items() if np.ndim(v)}
    return Reconstruction(
        speed_kmh=speed_kmh,
        percentiles=pct,
        samples=n,
        seed=int(seed),
        samples_without_solution=int((~ok).sum()),
        reasons=reason_counts,
        inputs=dists,
        draws=uncertain,
        formulas=formulas,
        fixed_inputs={
            "gravity": g,
            "contact_decel": contact_decel,
            **{k: float(v) for k, v in draws.items() if not np.ndim(v)},
        },
    )


def _vehicle_travel(speed, draws, g, contact_decel, vehicle_convention="momentum"):
    f_c = draws["vehicle_decel"] if contact_decel is None else contact_decel
    v = np.where(np.isfinite(speed), speed, 1.0)
    _, _, v_cx = _throw_distance(
        v, *_kernel_args(draws, g, f_c), vehicle_convention=vehicle_convention
    )
    return (
        draws["contact_distance"]
        + draws["uniform_distance"]
        + v_cx**2 / (2.0 * draws["vehicle_decel"] * g)
    )


def sensitivity(result: Reconstruction, low: float = 5.0, high: float = 95.0):
    """How much each uncertain input moves the speed.

    For each uncertain input, one at a time: the speed with that input at its ``low`` and
    ``high`` percentile and every other input at its median (a tornado chart's bars); and
    Spearman's rank correlation between the input's draws and the solved speeds.

    Returns
    -------
    pandas.DataFrame sorted by swing (largest first): ``input``, ``low_value``,
    ``high_value``, ``speed_kmh_at_low``, ``speed_kmh_at_high``, ``swing_kmh``, ``spearman``.
    """
    import pandas as pd
    from scipy.stats import spearmanr

    names = [k for k in result.draws if k != "impulse_ratio" or "launch_angle" not in result.draws]
    medians = {k: float(np.median(v)) for k, v in result.draws.items()}
    base = {**result.fixed_inputs, **medians}
    rows = []
    ok = result.valid
    ok[200_000:] = False  # rank correlations from the first 200 000 samples: ample, and fast
    for name in names:
        lo, hi = np.percentile(result.draws[name], [low, high])
        case = {k: np.array([base[k]] * 2) for k in base if k not in ("gravity", "contact_decel")}
        case[name] = np.array([lo, hi])
        steep = np.zeros(2, dtype=bool)
        if "launch_angle" in case:
            diff = case["impact_angle"] - case["launch_angle"]
            case["impulse_ratio"], steep = np.tan(np.clip(diff, 0, None)), diff < 0
        case["gravity"] = base["gravity"]
        f_c = base["contact_decel"]
        case["contact_decel"] = case["vehicle_decel"] if f_c is None else f_c
        v, _ = _solve(case, case["throw_distance"])
        v = np.where(steep, np.nan, v)
        rho = (
            spearmanr(result.draws[name][ok], result.speed_kmh[ok]).statistic
            if ok.sum() > 2
            else np.nan
        )
        rows.append(
            {
                "input": name,
                "low_value": lo,
                "high_value": hi,
                "speed_kmh_at_low": v[0] * KMH,
                "speed_kmh_at_high": v[1] * KMH,
                "swing_kmh": abs(v[1] - v[0]) * KMH,
                "spearman": float(rho),
            }
        )
    df = pd.DataFrame(
        rows,
        columns=[
            "input",
            "low_value",
            "high_value",
            "speed_kmh_at_low",
            "speed_kmh_at_high",
            "swing_kmh",
            "spearman",
        ],
    )
    return df.sort_values("swing_kmh", ascending=False, ignore_index=True)
