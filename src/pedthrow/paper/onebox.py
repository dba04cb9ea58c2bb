"""The OneBox–Toor section's tables and texts (notebook 04), for any of its parameters.

:func:`printed_for` says whether the paper's printed Figure 8 and Appendix B values belong to
the case computed (they do only for the paper's vehicle, pedestrian, ``f_p`` and ``μ``);
:func:`exponent_table` and :func:`exponent_text` compute and state the model's speed exponent
at constant ``e`` over the speeds of the run; :func:`loss_table` and :func:`loss_text` tabulate
the impact KE loss with the closed form of Eq 5, which holds for ``μ = 0`` only, beside it
only where it applies.
"""

from __future__ import annotations

import numpy as np
import pandas as pd

from pedthrow.analysis.trends import local_speed_exponent
from pedthrow.model._validate import ParameterError
from pedthrow.model.energy import ke_loss_percent_frictionless, normal_energy
from pedthrow.model.formulas import TOOR_B
from pedthrow.model.impact import ke_loss

__all__ = [
    "PRINTED_PARAMETERS",
    "exponent_table",
    "exponent_text",
    "loss_table",
    "loss_text",
    "printed_for",
    "trend",
    "trend_label",
]

#: The parameters the paper's printed values of this section depend on (the speeds and the
#: grille angles only choose which of them a run has; t_0 is the hypothesis tested).
PRINTED_PARAMETERS = ("vehicle", "pedestrian", "ground_drag", "impulse_ratio")
_SYMBOL = {"ground_drag": "f_p", "impulse_ratio": "μ"}


def _show(value) -> str:
    return f"{value:g}" if isinstance(value, float | int) else str(value)


def printed_for(changed: dict, paper: dict) -> str:
    """The case the paper printed its values for, when it is not the case computed, else "".

    ``changed`` is ``{name: (value, paper's value)}`` of the parameters that differ from the
    paper's (:attr:`pedthrow.notebook.params.NotebookCase.changed`), ``paper`` the paper's
    values. The vehicle and pedestrian are named as a pair when either differs
    ("OneBox, child6"), then ``f_p`` and ``μ`` if they differ ("OneBox, child6, f_p = 0.6").
    """
    differ = [n for n in PRINTED_PARAMETERS if n in changed]
    if not differ:
        return ""
    parts = []
    if {"vehicle", "pedestrian"} & set(differ):
        parts += [_show(paper["vehicle"]), _show(paper["pedestrian"])]
    parts += [f"{_SYMBOL[n]} = {_show(paper[n])}" for n in differ if n in _SYMBOL]
    return ", ".join(parts)


def exponent_table(speeds, restitutions, angles_deg, **fixed):
    """The model's local exponent ``d ln v_c / d ln s_p`` at each constant ``e`` and angle.

    ``speeds`` in m/s; ``fixed`` as for :func:`pedthrow.model.throw.throw` (no speed,
    restitution or angle). Returns ``(table, skipped)``: the table indexed by speed in km/h,
    a column ``"e = …, …°"`` per pair computed; ``skipped`` lists ``(angle, e, reason)`` for each
    pair the model refuses (e.g. ``μ > 0`` at a vertical front with ``e = 1`` would create
    energy), and only those.
    """
    speeds = np.unique(np.asarray(speeds, dtype=float))
    columns, skipped = {}, []
    for angle in angles_deg:
        for e in restitutions:
            try:
                columns[f"e = {e:g}, {angle:g}°"] = local_speed_exponent(
                    speeds, restitution=e, impact_angle=np.radians(angle), **fixed
                )
            except ParameterError as exc:
                skipped.append((float(angle), float(e), exc.reason or exc.allowed))
    index = pd.Index((speeds * 3.6).round(1), name="speed, km/h")
    return pd.DataFrame(columns, index=index), skipped


def _pairs(skipped) -> str:
    by_reason: dict[str, list[str]] = {}
    for angle, e, reason in skipped:
        by_reason.setdefault(reason, []).append(f"e = {e:g} at {angle:g}°")
    return "; ".join(f"{', '.join(p)} ({r})" for r, p in by_reason.items())


def exponent_text(table: pd.DataFrame, skipped, impulse_ratio, b: float = TOOR_B) -> str:
    """What :func:`exponent_table` found, in words: the range of the exponent over the run's
    speeds, whether every value is below Eq 8's ``b`` and what that implies, and which pairs
    were not computed."""
    skip = (
        f" Not computed (μ = {impulse_ratio:g}): {_pairs(skipped)}; every other pair was."
        if skipped
        else ""
    )
    if table.empty:
        return "No exponent computed." + skip
    values = table.to_numpy()
    lo, hi = table.index.min(), table.index.max()
    over = f"at {lo:g} km/h" if lo == hi else f"over {lo:g}–{hi:g} km/h"
    text = f"Model exponent at constant e {over}: **{values.min():.3f} to {values.max():.3f}**, "
    if (values < b).all():
        text += (
            f"all below Eq 8's **{b}**: at every e computed the model's throw distance grows "
            "faster with speed than Eq 8's, so a match to Eq 8 at every speed needs e to fall "
            "as the speed rises."
        )
    else:
        above = table.columns[(values >= b).any(axis=0)]
        text += (
            f"**not** all below Eq 8's **{b}** (at or above it for {', '.join(above)}): "
            "where it is not below, the model's throw grows no faster than Eq 8's, and "
            "a falling e does not follow from the exponents alone."
        )
    return text + skip


def loss_table(series: dict, angles_deg: dict, vehicle_mass, pedestrian_mass, impulse_ratio):
    """The impact KE loss of each series, the model's and, for ``μ = 0``, the closed form.

    ``series`` maps a name to a frame of :func:`pedthrow.analysis.fit.restitution_series`
    (``speed_kmh``, ``restitution``, ``ke_loss_percent``), ``angles_deg`` the same name to the
    grille angle it was computed at. Columns: the model's Eq 5 percentage and its ratio to
    ``½ m̄ v_n²`` (:func:`pedthrow.model.energy.normal_energy`); with ``μ = 0`` also the closed
    form (:func:`pedthrow.model.energy.ke_loss_percent_frictionless`), its cap at ``e = 0`` and
    ``1 - e²``, which hold for ``μ = 0`` only (Eq 5's bracket gains ``2 μ tan γ - (1 + e) μ²``
    otherwise) and are left out for ``μ ≠ 0``.
    """
    rows = []
    for name, s in series.items():
        gamma = np.radians(float(angles_deg[name]))
        v = s.speed_kmh.to_numpy(dtype=float) / 3.6
        e = s.restitution.to_numpy(dtype=float)
        eq5 = ke_loss(v, vehicle_mass, pedestrian_mass, gamma, e, impulse_ratio)
        frame = {
            "series": name,
            "speed_kmh": s.speed_kmh.to_numpy(),
            "e": e,
            "KE loss % (model)": s.ke_loss_percent.to_numpy(),
        }
        if impulse_ratio == 0.0:
            frame["KE loss % (closed form)"] = ke_loss_percent_frictionless(
                vehicle_mass, pedestrian_mass, gamma, e
            )
            frame["cap at e = 0, %"] = ke_loss_percent_frictionless(
                vehicle_mass, pedestrian_mass, gamma, 0.0
            ) * np.ones_like(e)
        frame["loss / ½ m̄ v_n²"] = eq5 / normal_energy(v, vehicle_mass, pedestrian_mass, gamma)
        if impulse_ratio == 0.0:
            frame["1 - e²"] = 1.0 - e**2
        rows.append(pd.DataFrame(frame))
    return pd.concat(rows, ignore_index=True)


def loss_text(loss: pd.DataFrame, angles_deg: dict, impulse_ratio, asserted: bool) -> str:
    """What :func:`loss_table` shows, in words: for ``μ = 0`` the agreement with the closed form
    (said to be asserted only if ``asserted``) and the cap at each angle; otherwise that the
    closed form does not apply and the range of the loss over ``½ m̄ v_n²``."""
    by_angle = {float(angles_deg[name]): name for name in loss.series.unique()}
    if impulse_ratio == 0.0:
        caps = {
            a: float(loss.loc[loss.series == name, "cap at e = 0, %"].iloc[0])
            for a, name in sorted(by_angle.items(), reverse=True)
        }
        cap_text = ", ".join(f"{a:g}°: **{c:.3f} %**" for a, c in caps.items())
        where = " at the rows with e ≥ 0" if (loss["e"] < 0).any() else ""
        agree = (
            f"The closed form equals the model's Eq 5 percentage to 1e-12 (asserted{where})"
            if asserted
            else "The closed form is shown beside the model's Eq 5 percentage (not asserted)"
        )
        ratio = "; the loss over ½ m̄ v_n² equals 1 − e² (asserted)" if asserted else ""
        return f"{agree}{ratio}. The cap at e = 0 is {cap_text}."
    ratio = loss["loss / ½ m̄ v_n²"]
    return (
        f"With μ = {impulse_ratio:g} the closed form (μ = 0 only) does not apply and is not "
        "shown: Eq 5's bracket gains 2μ tan γ − (1 + e)μ², so the loss is no longer "
        "(1 − e²) of ½ m̄ v_n². Here it is "
        f"**{ratio.min():.4f} to {ratio.max():.4f}** of ½ m̄ v_n² (the model's Eq 5)."
    )


def trend(frames: dict, column: str, sign: int):
    """Whether ``column`` rises (``sign`` 1) or falls (-1) with speed in every frame, over the
    speeds where the matched ``e`` is physical only.

    ``frames`` maps a series name to a frame of
    :func:`pedthrow.analysis.fit.restitution_series` indexed by speed (km/h). Returns
    ``(holds, left_out)``: ``holds`` is None when a series has fewer than two physical speeds
    (no trend to judge); ``left_out`` maps each series with speeds left out to them, km/h.
    """
    verdicts, left_out = [], {}
    for name, frame in frames.items():
        ok = frame["physical"].to_numpy(dtype=bool)
        if not ok.all():
            left_out[name] = [float(v) for v in frame.index[~ok]]
        values = frame[column].to_numpy(dtype=float)[ok]
        if len(values) < 2:
            return None, left_out
        verdicts.append(bool((sign * np.diff(values) > 0).all()))
    return all(verdicts), left_out


def trend_label(label: str, left_out: dict) -> str:
    """``label`` of a :func:`trend` claim, naming the speeds it left out, if any."""
    if not left_out:
        return label
    gaps = "; ".join(
        f"{name}: {', '.join(f'{v:g}' for v in v_s)} km/h" for name, v_s in left_out.items()
    )
    return f"{label}, physical e only (left out: {gaps})"
