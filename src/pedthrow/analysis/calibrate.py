"""Calibrated priors: the Type II model's effective parameters fitted to real accidents.

In a wrap the restitution ``e`` and the impulse ratio ``μ`` of the point-mass impact are
effective parameters, not a restitution and a friction; their ranges have to come from
evidence. This module derives their distributions (and states those of ``f_p``) so that
the Type II model's **impact speed given the throw distance** matches the real-world
evidence of Wood, Simms & Walsh (2005, Table 1; :mod:`pedthrow.model.formulas`): their
mean curve and their 0.1 and 99.9 percentile curves, for wrap and forward projection.

Parametrisation (one family per projection type; the few free numbers keep the fit
identifiable: ``e`` and ``μ`` trade off against each other, and the speed-given-throw
curves constrain only their joint effect)

* ``f_p ~ normal(0.561, 0.101)`` (truncated at ± 3 sd, as every normal input of
  :func:`pedthrow.analysis.reconstruct.reconstruct`): Wood et al.'s (2005) pedestrian-ground
  retardation, measured independently of their throw fits. **Not fitted.**
* wrap: ``e ~ uniform(0, e_max)`` and ``μ = k μ_c`` with ``k ~ uniform(k_min, 1)``
  (:func:`pedthrow.analysis.reconstruct.reconstruct`'s ``impulse_ratio_fraction``). The fixed
  ends are the physical ones: ``e = 0`` (no rebound off the bonnet) and ``k = 1`` (tangential
  sliding ends at separation: the pedestrian leaves with the bonnet's velocity). ``e_max``
  widens the low-speed side (longer throws), ``k_min`` the high-speed side. ``μ`` as a
  fraction of ``μ_c`` carries to other bonnet angles; that transfer is an assumption (Wood
  et al. do not split their cases by vehicle).
* forward projection: ``e ~ uniform(0, e_max)``, ``μ = 0`` (at a vertical front
  ``μ_c = 0``: not calibrated).

Objective (:func:`residuals`): over a grid of throw distances ``S`` (default 5 to 25 m;
25 to 40 m held out), the relative differences in **speed** between the model's median
and Wood's mean, and between the model's 0.1 (99.9) percentile and Wood's 0.1 (99.9)
percentile curve, weighted 1 for the mean and 0.5 for each tail (:data:`WEIGHTS`);
minimised by ``scipy.optimize.least_squares``.
The model's percentiles come from a seeded sample of the parameters (common random
numbers, so the objective is a deterministic, continuous function of the free numbers),
each sample's speed at every ``S`` found by interpolating its throw distance over a
logarithmic speed grid (arrays, no per-sample loop). :func:`check_with_reconstruct` checks
the result through :func:`pedthrow.analysis.reconstruct.reconstruct` itself.

The calibration vehicle is the ``average`` preset (the mean of Hamacher et al.'s six
vehicles) for wrap and the ``OneBox`` preset for forward projection, with the ``male50``
pedestrian; Wood et al.'s cases are real accidents with many vehicles and pedestrians, so
the priors absorb that variety. The priors are written to
``data/priors/calibrated_priors.csv`` with their provenance (:func:`write_priors`) and read
back by :func:`read_priors`.
"""

from __future__ import annotations

import csv
import io
import math
from dataclasses import dataclass, field
from pathlib import Path

import numpy as np

from pedthrow.analysis.reconstruct import Distribution, fixed, normal, uniform
from pedthrow.model.formulas import wood_speed
from pedthrow.model.impact import GRAVITY
from pedthrow.model.throw import _throw_distance
from pedthrow.paths import CHECKOUT, DATA

__all__ = [
    "CALIBRATIONS",
    "FP_MEAN",
    "FP_SD",
    "PRIORS_FILE",
    "PRIOR_NAMES",
    "Calibration",
    "CalibrationResult",
    "Prior",
    "calibrate",
    "calibrated_on",
    "check_with_reconstruct",
    "model_speed_percentiles",
    "prior_files",
    "prior_for",
    "read_priors",
    "residuals",
    "write_priors",
]

PRIORS_FILE = DATA / "priors" / "calibrated_priors.csv"
FIT_FILE = DATA / "priors" / "calibration_fit.csv"
PRIOR_NAMES = ("calibrated-wrap", "calibrated-forward")
FIT_RANGE = (5.0, 25.0)  # m, the throws of Wood's curves the priors are fitted to
HOLDOUT_RANGE = (27.5, 40.0)  # m, the throws held out (same source, not fitted)
FP_MEAN, FP_SD = 0.561, 0.101  # Wood, Simms & Walsh (2005): ground retardation, mean ± sd
# The quantile of the model matched to each Wood curve: Wood's mean by the model's median.
MATCH = {"0.1": 0.001, "mean": 0.5, "99.9": 0.999}
# Weight of each curve's residuals in the objective: the mean curve (the central estimate of
# 185 cases) counts as much as the two extrapolated 0.1 / 99.9 percentile curves together.
WEIGHTS = {"0.1": 0.5, "mean": 1.0, "99.9": 0.5}
SPEED_GRID = np.geomspace(2.0, 60.0, 90)  # m/s: each sample's throw is interpolated over it
_CHUNK_ELEMENTS = 100_000  # samples x grid speeds computed at once by model_speed_percentiles
SOURCE = (
    "Wood D.P., Simms C.K., Walsh D.G. (2005), Vehicle-pedestrian collisions: validated models "
    "for pedestrian impact and projection, Proc IMechE Part D 219(2):183-195, Table 1 "
    "(transcribed from a secondary source; data/published/wood_2005.csv)"
)


@dataclass(frozen=True)
class Calibration:
    """What one prior is calibrated on: the projection, the case and the fitted numbers."""

    name: str
    projection: str  # "wrap" or "forward_projection" (Wood's curve)
    vehicle: str
    pedestrian: str
    free: tuple[str, ...]  # names of the fitted numbers, in order
    start: tuple[float, ...]
    lower: tuple[float, ...]
    upper: tuple[float, ...]


CALIBRATIONS = {
    "calibrated-wrap": Calibration(
        "calibrated-wrap",
        "wrap",
        "average",
        "male50",
        ("e_max", "k_min"),
        (0.2, 0.8),
        (0.0, 0.0),
        (1.0, 1.0),
    ),
    "calibrated-forward": Calibration(
        "calibrated-forward",
        "forward_projection",
        "OneBox",
        "male50",
        ("e_max",),
        (0.2,),
        (0.0,),
        (1.0,),
    ),
}


def _case(cal: Calibration) -> dict:
    """Fixed inputs of the calibration case (SI) from the presets in data/."""
    from pedthrow.data import pedestrian, vehicle

    v, p = vehicle(cal.vehicle), pedestrian(cal.pedestrian)
    return {
        "vehicle_mass": v.get("mass_kg"),
        "pedestrian_mass": p.get("mass_kg"),
        "impact_angle": math.radians(v.get("impact_angle_deg")),
        "launch_height": p.get("cg_height_m"),
    }


def _distributions(cal: Calibration, x) -> dict[str, Distribution]:
    """The prior's distributions for the free numbers ``x`` (in ``cal.free`` order)."""
    p = dict(zip(cal.free, (float(v) for v in x), strict=True))
    out = {"restitution": uniform(0.0, p["e_max"])}
    if "k_min" in p:
        out["impulse_ratio_fraction"] = uniform(p["k_min"], 1.0)
    else:
        out["impulse_ratio"] = fixed(0.0)
    out["ground_drag"] = normal(FP_MEAN, FP_SD)
    return out


def _base(samples: int, seed: int) -> np.ndarray:
    """Common random numbers: one uniform per parameter and sample (seeded)."""
    return np.random.default_rng(seed).uniform(size=(3, samples))


def _draw(dists: dict[str, Distribution], u: np.ndarray) -> dict[str, np.ndarray]:
    """Parameter samples from the base uniforms ``u`` (inverse CDFs; the truncated normal as
    :meth:`Distribution.sample` truncates it)."""
    from scipy.special import ndtr, ndtri

    out = {}
    for row, name in enumerate(("restitution", "impulse_ratio_fraction", "ground_drag")):
        d = dists.get(name)
        if d is None:
            continue
        p = d.params
        if d.kind == "fixed":
            out[name] = np.full(u.shape[1], p[0])
        elif d.kind == "uniform":
            out[name] = p[0] + (p[1] - p[0]) * u[row]
        elif d.kind == "normal":
            lo, hi = d.box(name)
            a, b = ndtr((lo - p[0]) / p[1]), ndtr((hi - p[0]) / p[1])
            out[name] = np.clip(p[0] + p[1] * ndtri(a + (b - a) * u[row]), lo, hi)
        else:  # pragma: no cover - the priors use no other kind
            raise ValueError(f"{name}: {d.kind} not supported here")
    if "impulse_ratio" in dists:
        out["impulse_ratio"] = np.full(u.shape[1], dists["impulse_ratio"].params[0])
    return out


def model_speed_percentiles(
    throw_distances,
    dists: dict[str, Distribution],
    case: dict,
    quantiles=(0.001, 0.5, 0.999),
    *,
    samples: int = 20_000,
    seed: int = 0,
    gravity: float = GRAVITY,
) -> np.ndarray:
    """The Type II model's impact-speed percentiles given the throw distance, m/s.

    Each sample of ``e``, ``μ`` (or ``k``) and ``f_p`` is run over :data:`SPEED_GRID`
    (no contact distance, no braking, level road); its speed at each throw distance is the
    log-log interpolation of its throw-distance curve (monotone in speed for these inputs),
    and the percentiles are taken over the samples.

    Parameters
    ----------
    throw_distances : array_like
        ``S``, m, > 0.
    dists : dict
        ``restitution``, ``ground_drag`` and ``impulse_ratio_fraction`` or ``impulse_ratio``.
    case : dict
        ``vehicle_mass`` (kg), ``pedestrian_mass`` (kg), ``impact_angle`` (γ, rad),
        ``launch_height`` (m).
    quantiles : sequence of float
        In (0, 1).
    samples, seed : int
        The seeded sample (common random numbers).

    Returns
    -------
    ndarray, shape (len(throw_distances), len(quantiles))
        m/s; NaN where a sample's throw is outside what :data:`SPEED_GRID` reaches.
    """
    s_targets = np.atleast_1d(np.asarray(throw_distances, dtype=float))
    d = _draw(dists, _base(samples, seed))
    gam = case["impact_angle"]
    c, s = np.cos(gam), np.sin(gam)
    e = d["restitution"]
    if "impulse_ratio_fraction" in d:
        mu = d["impulse_ratio_fraction"] * (s / c) / (1.0 + e)  # k μ_c, no braking impulse
    else:
        mu = d["impulse_ratio"]
    v = SPEED_GRID[:, None]
    log_targets = np.log(s_targets)
    log_s = np.empty((SPEED_GRID.size, samples))
    below = np.zeros((s_targets.size, samples), dtype=np.intp)
    # A few grid speeds at a time, so that each step's arrays stay in the processor's cache
    # (about twice as fast as the whole grid at once); every operation is element by element,
    # so the values are those of the whole grid at once, bit for bit.
    rows = max(1, _CHUNK_ELEMENTS // max(samples, 1))
    for a in range(0, SPEED_GRID.size, rows):
        s_p, _, _ = _throw_distance(
            v[a : a + rows],
            case["vehicle_mass"],
            case["pedestrian_mass"],
            c,
            s,
            e[None],
            mu[None],
            d["ground_drag"][None],
            case["launch_height"],
            0.0,
            gravity,
            0.0,
        )
        chunk = log_s[a : a + rows]
        np.log(s_p, out=chunk)
        for i, target in enumerate(log_targets):
            below[i] += np.count_nonzero(chunk < target, axis=0)
    log_v = np.log(SPEED_GRID)
    out = np.empty((s_targets.size, len(quantiles)))
    cols = np.arange(samples)
    for i, target in enumerate(log_targets):
        j = below[i]  # first grid speed reaching the target
        inside = (j > 0) & (j < SPEED_GRID.size)
        jj = np.clip(j, 1, SPEED_GRID.size - 1)
        s0, s1 = log_s[jj - 1, cols], log_s[jj, cols]
        speed = np.exp(log_v[jj - 1] + (target - s0) / (s1 - s0) * (log_v[jj] - log_v[jj - 1]))
        speed = np.where(inside, speed, np.nan)
        out[i] = np.quantile(speed, quantiles) if inside.all() else np.full(len(quantiles), np.nan)
    return out


def wood_targets(projection: str, throw_distances) -> np.ndarray:
    """Wood et al.'s 0.1, mean and 99.9 curves at ``throw_distances``, m/s, shape (n, 3)."""
    return np.stack([wood_speed(throw_distances, projection, p) for p in MATCH], axis=1)


def residuals(x, cal: Calibration, throw_distances, *, samples=20_000, seed=0) -> np.ndarray:
    """Relative speed residuals (model minus Wood, over Wood), flattened (S-major, then the
    0.1 / mean / 99.9 curves): the objective of :func:`calibrate`."""
    target = wood_targets(cal.projection, throw_distances)
    model = model_speed_percentiles(
        throw_distances,
        _distributions(cal, x),
        _case(cal),
        tuple(MATCH.values()),
        samples=samples,
        seed=seed,
    )
    w = np.array([WEIGHTS[c] for c in MATCH])
    return (w * (model - target) / target).ravel()


@dataclass(frozen=True)
class CalibrationResult:
    """One calibrated prior: the fitted numbers (rounded as written), its distributions and
    how well it matches Wood et al. inside and outside the fitted range."""

    calibration: Calibration
    x: tuple[float, ...]
    dists: dict
    fit_range: tuple[float, float]
    table: object = field(repr=False)  # pandas.DataFrame, one row per S
    settings: dict = field(default_factory=dict)
    optimizer: str = ""

    def summary(self, part: str) -> dict:
        """Max and RMS of the relative residuals, per curve, in ``part`` ("fit"/"holdout")."""
        t = self.table[self.table["part"] == part]
        out = {}
        for curve in MATCH:
            r = t[f"rel_{curve}"].to_numpy()
            out[curve] = (float(np.max(np.abs(r))), float(np.sqrt(np.mean(r**2))))
        return out


def calibrate(
    name: str,
    *,
    fit_range=FIT_RANGE,
    holdout_range=HOLDOUT_RANGE,
    step=2.5,
    samples=20_000,
    seed=0,
    decimals=2,
) -> CalibrationResult:
    """Fit one prior (``"calibrated-wrap"`` or ``"calibrated-forward"``) to Wood et al. (2005).

    ``scipy.optimize.least_squares`` (trust-region reflective, bounds ``cal.lower`` to
    ``cal.upper``, finite-difference step 0.02) over :func:`residuals` at the throw
    distances ``fit_range[0], fit_range[0] + step, ..., fit_range[1]``. The fitted numbers
    are rounded to ``decimals`` (the precision written) and every residual reported is that
    of the rounded numbers; the held-out distances are evaluated, never fitted.
    """
    import pandas as pd
    from scipy.optimize import least_squares

    cal = CALIBRATIONS[name]
    grid_fit = np.arange(fit_range[0], fit_range[1] + step / 2, step)
    grid_out = np.arange(holdout_range[0], holdout_range[1] + step / 2, step)
    res = least_squares(
        residuals,
        cal.start,
        args=(cal, grid_fit),
        kwargs={"samples": samples, "seed": seed},
        bounds=(cal.lower, cal.upper),
        diff_step=0.02,
        method="trf",
    )
    x = tuple(round(float(v), decimals) + 0.0 for v in res.x)
    dists = _distributions(cal, x)
    grid = np.concatenate([grid_fit, grid_out])
    model = model_speed_percentiles(
        grid, dists, _case(cal), tuple(MATCH.values()), samples=samples, seed=seed
    )
    target = wood_targets(cal.projection, grid)
    kmh = 3.6
    table = pd.DataFrame(
        {
            "prior": name,
            "throw_m": grid,
            "part": ["fit"] * grid_fit.size + ["holdout"] * grid_out.size,
            **{f"wood_{c}_kmh": target[:, i] * kmh for i, c in enumerate(MATCH)},
            **{
                f"model_{q}_kmh": model[:, i] * kmh
                for i, q in enumerate(("p0.1", "median", "p99.9"))
            },
            **{
                f"rel_{c}": (model[:, i] - target[:, i]) / target[:, i] for i, c in enumerate(MATCH)
            },
        }
    )
    settings = {
        "samples": samples,
        "seed": seed,
        "fit_range_m": f"{grid_fit[0]:g} to {grid_fit[-1]:g} step {step:g}",
        "holdout_range_m": f"{grid_out[0]:g} to {grid_out[-1]:g} step {step:g}",
        "decimals": decimals,
        "speed_grid": f"{SPEED_GRID.size} speeds, geometric {SPEED_GRID[0]:g} to "
        f"{SPEED_GRID[-1]:g} m/s",
    }
    return CalibrationResult(
        cal,
        x,
        dists,
        (float(grid_fit[0]), float(grid_fit[-1])),
        table,
        settings,
        f"least_squares trf: {res.nfev} evaluations, status {res.status}",
    )


def check_with_reconstruct(
    dists, vehicle_name, pedestrian_name, throw_distances, *, samples=20_000, seed=0
):
    """Median and 5-95 % band of :func:`reconstruct` (the ``speed`` command's path) with the
    prior, km/h, one row per throw distance: ``(p05, p50, p95)``."""
    from pedthrow.analysis.reconstruct import reconstruct
    from pedthrow.data import pedestrian, vehicle

    v, p = vehicle(vehicle_name), pedestrian(pedestrian_name)
    rows = []
    for s in np.atleast_1d(throw_distances):
        kw = {k: d for k, d in dists.items() if k != "impulse_ratio_fraction"}
        kw.setdefault("impulse_ratio", 0.0)
        with np.errstate(all="ignore"):
            r = reconstruct(
                float(s),
                vehicle_mass=v.get("mass_kg"),
                pedestrian_mass=p.get("mass_kg"),
                impact_angle=math.radians(v.get("impact_angle_deg")),
                launch_height=p.get("cg_height_m"),
                vehicle_decel=1.0,
                contact_decel=0.0,
                impulse_ratio_fraction=dists.get("impulse_ratio_fraction"),
                bonnet_edge_height=v.get("ble_height_m"),
                samples=samples,
                seed=seed,
                **kw,
            )
        rows.append((r.percentiles[5], r.percentiles[50], r.percentiles[95]))
    return np.array(rows)


# ----------------------------------------------------------------------------- the data file

COLUMNS = ("prior", "projection", "parameter", "distribution", "p1", "p2", "unit", "how", "source")
_HOW = {
    "restitution": "calibrated (upper end fitted; lower end 0 fixed)",
    "impulse_ratio_fraction": "calibrated (lower end fitted; upper end 1 fixed): μ = k μ_c",
    "impulse_ratio": "fixed, not calibrated (vertical front: μ_c = 0)",
    "ground_drag": "not fitted: Wood et al. (2005) ground retardation 0.561 ± 0.101 (mean ± sd)",
}


def _fmt(x: float, decimals: int = 3) -> str:
    text = f"{x:.{decimals}f}".rstrip("0").rstrip(".")
    return "0" if text in ("-0", "") else text


def write_priors(
    results: list[CalibrationResult], path: Path = PRIORS_FILE, fit_path: Path = FIT_FILE
):
    """Write the priors and the per-S fit table, each with ``#`` provenance lines.

    Files are written whole (to a temporary name, then renamed): nothing half-written.
    Returns the two paths.
    """
    lines = [
        "# Calibrated priors of the Type II model's effective parameters "
        "(pedthrow.analysis.calibrate).",
        f"# Source of the evidence: {SOURCE}.",
        "# Calibrated on: the model's impact speed given the throw distance against Wood et "
        "al.'s mean "
        "(matched by the model's median) and 0.1 / 99.9 percentile curves; wrap curve (185 real "
        "wrap accidents) for calibrated-wrap, forward-projection curve (21 real accidents) for "
        "calibrated-forward. Wood et al. do not split their cases by vehicle class: one prior per "
        "projection type.",
        "# Objective: least squares of the relative speed residuals (model - Wood) / Wood at "
        "each S of "
        "the fit range, weighted 1 for the mean curve and 0.5 for each of the 0.1 and 99.9 curves, "
        "scipy.optimize.least_squares (trf). Holdout S are the same source, not fitted: not "
        "independent evidence.",
        "# f_p (ground_drag) is not fitted: it is Wood et al.'s ground retardation, measured "
        "independently of the throw fits.",
    ]
    for r in results:
        c = r.calibration
        fit, out = r.summary("fit"), r.summary("holdout")
        lines.append(
            f"# {c.name}: case vehicle={c.vehicle}, pedestrian={c.pedestrian} (data/ presets), "
            f"fitted {', '.join(f'{n} = {_fmt(v, 2)}' for n, v in zip(c.free, r.x, strict=True))}; "
            + "; ".join(
                f"{part} {r.settings[part + '_range_m']} m: "
                + ", ".join(
                    f"{k} max {100 * m:.1f} % rms {100 * s:.1f} %" for k, (m, s) in summ.items()
                )
                for part, summ in (("fit", fit), ("holdout", out))
            )
        )
    s0 = results[0].settings
    lines.append(
        f"# Settings: samples {s0['samples']}, seed {s0['seed']}, {s0['speed_grid']}, fitted "
        "numbers "
        f"rounded to {s0['decimals']} decimals (residuals are those of the rounded numbers). "
        "Per-S residuals: data/priors/calibration_fit.csv. Rerun: pedthrow calibrate, or notebook "
        "08_real_world (make all)."
    )
    buf = io.StringIO()
    buf.write("\n".join(lines) + "\n")
    w = csv.writer(buf, lineterminator="\n")
    w.writerow(COLUMNS)
    for r in results:
        c = r.calibration
        proj = "wrap" if c.projection == "wrap" else "forward"
        for name, d in r.dists.items():
            p = [*list(d.params), None]
            w.writerow(
                [
                    c.name,
                    proj,
                    name,
                    d.kind,
                    _fmt(p[0]),
                    "" if p[1] is None else _fmt(p[1]),
                    "-",
                    _HOW[name],
                    "Wood, Simms & Walsh (2005) Table 1"
                    + (" and ground retardation" if name == "ground_drag" else ""),
                ]
            )
    _write_whole(path, buf.getvalue())

    import pandas as pd

    table = pd.concat([r.table for r in results], ignore_index=True)
    head = (
        "# Calibration fit of data/priors/calibrated_priors.csv: Wood et al. (2005) Table 1 curves "
        "(km/h) and the Type II model's 0.1 / 50 / 99.9 percentiles with the calibrated priors, "
        "per "
        "throw distance S; part = fit (used by the objective) or holdout (same source, not fitted: "
        "not independent evidence); rel_* = (model - Wood) / Wood.\n"
    )
    _write_whole(
        fit_path, head + table.to_csv(index=False, float_format="%.4f", lineterminator="\n")
    )
    return path, fit_path


def calibrated_on(name: str, vehicle: str, pedestrian: str) -> str:
    """Whether prior ``name``'s calibration used Wood's curve on this case, as notebook 08's
    table says it: in sample over the fit range (held out above it) only for the vehicle and
    pedestrian it was calibrated on (:data:`CALIBRATIONS`); on any other case, transferred."""
    case = CALIBRATIONS[name]
    if (case.vehicle, case.pedestrian) == (vehicle, pedestrian):
        top = f"{FIT_RANGE[1]:g} m"
        return f"yes for S ≤ {top}; S > {top} held out (same source)"
    return (
        f"no: calibrated on {case.vehicle}, {case.pedestrian}; transferred to {vehicle}, "
        f"{pedestrian}"
    )


def prior_files(figures: Path) -> tuple[Path, Path]:
    """Where a calibration run that writes its figures into ``figures`` writes its priors and
    their fit table: the committed ``data/priors/`` files when ``figures`` is the checkout's
    own ``figures/`` (``make all``), else a ``priors/`` folder inside ``figures`` (``make run``,
    nbval, ``make all NB_OUT=...``, an installed package), so that a rerun with other
    parameters never replaces the committed priors."""
    figures = Path(figures).resolve()
    if CHECKOUT is not None and figures == (CHECKOUT / "figures").resolve():
        return PRIORS_FILE, FIT_FILE
    return figures / "priors" / PRIORS_FILE.name, figures / "priors" / FIT_FILE.name


def _write_whole(path: Path, text: str) -> None:
    path = Path(path)
    path.parent.mkdir(parents=True, exist_ok=True)
    tmp = path.with_name(path.name + ".tmp")
    tmp.write_text(text, encoding="utf-8")
    tmp.replace(path)


@dataclass(frozen=True)
class Prior:
    """A prior read from the data file: its distributions and their provenance."""

    name: str
    projection: str
    dists: dict
    how: dict
    source: str

    def describe(self) -> str:
        return f"{self.name} ({PRIORS_FILE.relative_to(DATA.parent).as_posix()})"


def read_priors(path: Path = PRIORS_FILE) -> dict[str, Prior]:
    """The priors of ``data/priors/calibrated_priors.csv``, by name."""
    from pedthrow.data import read_csv

    out: dict[str, dict] = {}
    for row in read_csv(Path(path)):
        p = [float(row["p1"])] + ([float(row["p2"])] if row["p2"] else [])
        entry = out.setdefault(
            row["prior"],
            {"projection": row["projection"], "dists": {}, "how": {}, "source": row["source"]},
        )
        entry["dists"][row["parameter"]] = Distribution(row["distribution"], tuple(p))
        entry["how"][row["parameter"]] = row["how"]
    return {k: Prior(k, v["projection"], v["dists"], v["how"], v["source"]) for k, v in out.items()}


def prior_for(projection_kind: str, path: Path = PRIORS_FILE) -> Prior:
    """The calibrated prior for a projection (``"wrap"`` or ``"forward"``)."""
    priors = read_priors(path)
    name = {"wrap": "calibrated-wrap", "forward": "calibrated-forward"}.get(projection_kind)
    if name is None:
        raise ValueError(
            f"projection {projection_kind!r}: calibrated priors exist for wrap and forward only"
        )
    return priors[name]
