"""The analysis of the paper's multibody sections (notebooks 02 and 03), on any run table.

Notebooks 02 (average vehicle, Figures 4-6) and 03 (compact car, Figure 7) are the same
analysis on different data; they call this module and differ only in their parameters:
:func:`analyse` reads a run table (:mod:`pedthrow.analysis.runs`; default the paper's MADYMO file)
and fits every run (:func:`pedthrow.analysis.fit.fit_table`); :func:`draw` draws the requested
figures, every title naming the data's source; :func:`claims` evaluates the paper's
statements about its fits on the runs, compared with the paper only when the runs are the
paper's own.
"""

from __future__ import annotations

from dataclasses import dataclass
from pathlib import Path

import numpy as np
import pandas as pd

from pedthrow.analysis.fit import fit_table
from pedthrow.analysis.runs import load, source_label
from pedthrow.paper import checks
from pedthrow.paths import DATA, ROOT
from pedthrow.present import plotting

__all__ = ["FIGURES", "Section", "analyse", "claims", "draw", "locate", "user_claims"]

HAMACHER = DATA / "madymo_hamacher2012.csv"
# the status of a case asked for that the paper's file does not list
NOT_LISTED = "missing: not listed in the file"

# figure key -> (file name, title, [(column, y label)])
FIGURES = {
    "fig4": (
        "fig4_impact_energy_loss",
        "Figure 4: impact energy loss",
        [("ke_loss", "impact energy loss (Eq 5), J")],
    ),
    "fig5": (
        "fig5_impact_coefficients",
        "Figure 5: impact coefficients",
        [("restitution", "coefficient of restitution e"), ("impulse_ratio", "impulse ratio f_pc")],
    ),
    "fig6": (
        "fig6_percent_energy_loss",
        "Figure 6: percentage kinetic-energy loss",
        [("ke_loss_percent", "impact KE loss, % of vehicle's initial KE")],
    ),
    "fig7": (
        "fig7_compact_percent_energy_loss",
        "Figure 7: percentage kinetic-energy loss",
        [("ke_loss_percent", "impact KE loss, % of vehicle's initial KE")],
    ),
}
CSV_COLUMNS = [
    "run_id",
    "vehicle",
    "pedestrian",
    "speed_kmh",
    "status",
    "restitution",
    "impulse_ratio",
    "critical_impulse_ratio",
    "ground_drag",
    "ke_loss",
    "ke_loss_percent",
    "flags",
]


@dataclass
class Section:
    """What :func:`analyse` returns.

    ``results``: one row per run (:func:`pedthrow.analysis.fit.fit_table` columns; for the paper's
    file, one row per case asked for, in that order, "missing" where it has no values);
    ``source``: where the runs come from (for titles); ``paper_data``: the runs are the
    paper's own MADYMO file; ``paper_cases``: and every run is one of the section's cases
    (vehicle ``vehicle``, pedestrians ``pedestrians``), so comparing with the paper is
    meaningful; ``what``: the section's subject, e.g. "the average vehicle" (for runs that are
    not the paper's: "the runs of FILE").
    """

    results: pd.DataFrame
    source: str
    file: str
    paper_data: bool
    paper_cases: bool
    what: str


def locate(path) -> Path:
    """A results file named relative to the project root, or to the working directory."""
    if not path:
        return HAMACHER
    p = Path(path)
    if p.is_absolute():
        return p
    return ROOT / p if (ROOT / p).exists() else p.resolve()


def analyse(
    results_csv,
    *,
    vehicle: str,
    pedestrians,
    speeds_kmh,
    vehicle_decel_g: float,
    contact_distance_m: float,
    what: str,
) -> Section:
    """Read ``results_csv`` (a run table, or the paper's MADYMO file) and fit every run.

    For the paper's file only the section's cases are taken (``vehicle`` × ``pedestrians`` ×
    ``speeds_kmh``, each one row, missing values reported as such); any other table is taken
    whole. ``vehicle_decel_g`` and ``contact_distance_m`` are used where neither a run nor its
    preset gives them (the paper prints neither for these fits); each use is in ``assumed``.
    Each result's ``pedestrian`` is the group a line of the figures follows: the preset name,
    or the explicit mass and cg height, prefixed by the vehicle when the runs have several.
    """
    path = locate(results_csv)
    table = load(path)
    fitted = fit_table(
        table,
        defaults={"vehicle_decel_g": vehicle_decel_g, "contact_distance_m": contact_distance_m},
    )
    paper_data = bool(table.attrs.get("hamacher"))
    if paper_data:
        wanted = pd.DataFrame(
            [(vehicle, p, float(v)) for p in pedestrians for v in speeds_kmh],
            columns=["vehicle", "pedestrian", "speed_kmh"],
        )
        fitted = wanted.merge(fitted, on=["vehicle", "pedestrian", "speed_kmh"], how="left")
        fitted["status"] = fitted["status"].fillna(NOT_LISTED)
    else:
        veh = np.where(table.vehicle != "", table.vehicle, "explicit vehicle")
        ped = [
            p if p else f"{m:g} kg, h {h:g} m"
            for p, m, h in zip(
                table.pedestrian, table.pedestrian_mass_kg, table.cg_height_m, strict=True
            )
        ]
        several = len(set(veh)) > 1
        fitted["vehicle"] = veh
        fitted["pedestrian"] = [
            f"{v} / {p}" if several else p for v, p in zip(veh, ped, strict=True)
        ]
    paper_cases = paper_data and set(fitted.vehicle) == {vehicle}
    return Section(
        results=fitted.reset_index(drop=True),
        source=source_label(table),
        file=path.name,
        paper_data=paper_data,
        paper_cases=paper_cases,
        what=what if paper_cases else f"the runs of {path.name}",
    )


def draw(sec: Section, figures, out_dir):
    """Draw and save each figure of ``figures`` (keys of :data:`FIGURES`); returns them.

    Only fitted runs are plotted, one line per pedestrian group; the runs that wait for data
    are named on the axes. Titles name the section and the data's source.
    """
    import matplotlib.pyplot as plt

    res = sec.results
    # a case the paper's file does not list lacks its MADYMO values, as the plot's panel says
    # of cases listed without them (a status item not about MADYMO is a value not printed)
    plotted = res.assign(status=res.status.replace(NOT_LISTED, "missing: MADYMO row not listed"))
    fitted = res[res.status == "fitted"]
    if len(fitted):
        lo, hi = float(fitted.speed_kmh.min()), float(fitted.speed_kmh.max())
        xlim = (min(15.0, lo - 5.0), max(45.0, hi + 5.0))
    else:
        xlim = (15.0, 45.0)
    out = []
    for key in figures:
        name, title, panels = FIGURES[key]
        with plotting.style():
            fig, axes = plt.subplots(
                1,
                len(panels),
                figsize=(4.6 * len(panels) if len(panels) > 1 else 6.4, 4.4),
                constrained_layout=True,
                squeeze=False,
            )
            for k, (ax, (column, ylabel)) in enumerate(zip(axes[0], panels, strict=True)):
                plotting.plot_vs_speed(
                    ax,
                    plotted,
                    column,
                    marker="os"[k % 2],
                    source=f"data/{sec.file}" if sec.paper_data else sec.file,
                )
                ax.set(xlabel="vehicle speed, km/h", ylabel=ylabel, xlim=xlim)
                if column == "restitution":
                    ax.set_ylim(0, 1.05)
                if len(fitted) and k == len(panels) - 1:
                    ax.legend(loc="best", fontsize=8)
            fig.suptitle(f"{title}, {sec.what}\ndata: {sec.source}", fontsize=10)
            cols = [c for c in CSV_COLUMNS if c in res.columns]
            plotting.save_figure(fig, name, res[cols], out_dir)
        out.append(fig)
    return out


def figure_files(figures, out_dir) -> list[Path]:
    """The PNG :func:`draw` saves for each key of ``figures``, in the same order (``out_dir``
    empty: the project's ``figures/``, as :func:`pedthrow.present.plotting.figures_dir`)."""
    folder = plotting.figures_dir(out_dir)
    return [folder / f"{FIGURES[key][0]}.png" for key in figures]


def _monotonic(results: pd.DataFrame, column: str, sign: int) -> bool | None:
    fitted = results[results["status"] == "fitted"]
    verdicts = []
    for _, group in fitted.groupby("pedestrian"):
        # runs at the same speed are averaged: the claim is about the trend with speed
        values = group.groupby("speed_kmh")[column].mean().sort_index().to_numpy()
        if len(values) >= 2:
            verdicts.append(bool((sign * np.diff(values) > 0).all()))
    return all(verdicts) if verdicts else None


CLAIMS = (
    "e rises with speed",
    "f_pc falls with speed",
    "percentage KE loss falls with speed",
    "μ at or below the critical impulse ratio",
    "all matches exact",
    "mean f_p over the fits",
)


def user_claims(sec: Section, which=("all",)) -> pd.DataFrame:
    """The paper's statements evaluated on runs that are not the paper's: a plain table
    (``claim``, ``on these runs``, ``note``), not compared with the paper's values; ``which``
    selects them by the start of their claim, as :func:`claims` does ("all" for every one)."""
    res = sec.results
    fitted = res[res.status == "fitted"]

    def verdict(v, none="no fitted runs to judge"):
        return none if v is None else ("holds" if v else "does not hold")

    trend = "not judged: no pedestrian group has fitted runs at two or more speeds"
    rows = [
        (
            "e rises with speed (each pedestrian group)",
            verdict(_monotonic(res, "restitution", 1), trend),
        ),
        (
            "f_pc falls with speed (each pedestrian group)",
            verdict(_monotonic(res, "impulse_ratio", -1), trend),
        ),
        (
            "percentage KE loss falls with speed",
            verdict(_monotonic(res, "ke_loss_percent", -1), trend),
        ),
        (
            "μ at or below the critical impulse ratio",
            verdict(
                None
                if fitted.empty
                else bool((fitted.impulse_ratio <= fitted.critical_impulse_ratio + 1e-12).all())
            ),
        ),
        (
            "all matches exact (sum of squares zero)",
            verdict(None if fitted.empty else bool(fitted.exact.all())),
        ),
        (
            "mean f_p over the fits",
            "no fitted runs" if fitted.empty else f"{fitted.ground_drag.mean():.3f}",
        ),
    ]
    note = (
        f"on {len(fitted)} fitted of {len(res)} runs from {sec.source}; not the paper's runs, so "
        "not compared with its values (the paper: e rises, f_pc falls, the loss falls, "
        "μ ≤ μ_c, every match exact, mean f_p 0.42)"
    )
    if "all" not in which:
        rows = [r for r in rows if r[0].startswith(tuple(which))]
    return pd.DataFrame(
        [
            {"claim": c, "on these runs": v, "note": note if i == 0 else ""}
            for i, (c, v) in enumerate(rows)
        ],
        columns=["claim", "on these runs", "note"],
    )


def claims(sec: Section, which=("all",)) -> list:
    """The paper's checks (``pedthrow.paper.checks``) on the paper's own runs; ``which`` selects
    them by the start of their quantity ("all" for every one)."""
    rows = checks.madymo_claims(sec.results, sec.what)
    if "all" in which:
        return rows
    return [r for r in rows if r.quantity.startswith(tuple(which))]
