"""Figure helpers: one style, applied explicitly, and one saver for PNG + PDF + data CSV.

Nothing here changes matplotlib's state on import. ``save_figure`` writes fixed
metadata (no dates, no software versions) and rounds what is drawn and written to a fixed
precision first (:func:`round_figure`, :func:`shown`), so that rebuilt figures are
byte-identical, on this machine and on one whose BLAS rounds the last bits differently.
"""

from __future__ import annotations

import math
from pathlib import Path

import matplotlib as mpl
import numpy as np
import pandas as pd

from pedthrow.data import round_significant_each
from pedthrow.paths import FIGURES

__all__ = [
    "CSV_DIGITS",
    "DRAWN_DIGITS",
    "RESIDUAL_BOUND",
    "STYLE",
    "case_figure",
    "energy_rows",
    "figures_dir",
    "mark_printed",
    "plot_case",
    "plot_energy_split",
    "plot_vs_speed",
    "residual_text",
    "round_figure",
    "round_significant",
    "save_figure",
    "shown",
    "style",
    "throw_speed_panel",
    "waiting_panel",
]

STYLE = {
    "figure.figsize": (7.0, 4.2),
    "figure.dpi": 100,
    "savefig.dpi": 150,
    "savefig.bbox": "tight",
    "font.size": 10,
    "axes.grid": True,
    "grid.alpha": 0.3,
    "axes.spines.top": False,
    "axes.spines.right": False,
    "legend.frameon": False,
    "lines.linewidth": 1.6,
    "lines.markersize": 5,
    # TrueType (Type 42) fonts in vector files: text stays text that editors and publishers'
    # checks accept. ps.fonttype too: besides PostScript, matplotlib 3.11's PDF backend sizes
    # its font subsets by it (256 characters for Type 3), so without it every PDF with a
    # character beyond Latin-1 (the minus sign, μ) embedded DejaVu Sans twice, each copy
    # subset by fontTools on its own.
    "pdf.fonttype": 42,
    "ps.fonttype": 42,
    "svg.hashsalt": "pedthrow",
}

_PNG_META = {"Software": None}
_PDF_META = {"Creator": None, "Producer": None, "CreationDate": None, "ModDate": None}

DRAWN_DIGITS = 5
"""Drawn coordinates are rounded to 5 significant digits of their axis' span (linear axes: at
most 10⁻⁴ of the span, a tenth of a pixel of a 7-inch axis at the saved 150 dpi) or of each
value (log and symmetric-log axes): far coarser than the last-bit differences between BLAS
kernels (about 10⁻¹⁰ of a value after a fit), far finer than anything a reader can see."""
RESIDUAL_BOUND = 1e-12
"""An energy account whose sources minus sinks is below this fraction of ``½ m_c v_c²`` is
shown as closing "to better than" it: the residual itself is round-off, not a result."""
CSV_DIGITS = 9
"""A figure's data CSV: each numeric column rounded to 9 significant digits of its largest
magnitude (so round-off of a zero, e.g. -4e-18 beside values of order 1, is written as 0),
then printed with 6 significant digits."""


def shown(values, decimals: int):
    """``values`` rounded to ``decimals`` places, as they are shown, with no negative zero.

    For a number, an array, a Series or a DataFrame (numeric columns only; others are kept).
    ``-0.000004`` at 5 decimals is ``0.0``, never ``-0.0`` (which prints as ``-0.00000``).

    Parameters
    ----------
    values : float, array_like, pandas.Series or pandas.DataFrame
    decimals : int
        Places kept, as in the format that shows them (``.5f`` → 5).
    """
    if isinstance(values, pd.DataFrame):
        out = values.copy()
        for col in out.columns:
            if pd.api.types.is_float_dtype(out[col]):
                out[col] = out[col].round(decimals) + 0.0
        return out
    if isinstance(values, pd.Series):
        return values.round(decimals) + 0.0 if pd.api.types.is_float_dtype(values) else values
    if np.ndim(values) == 0:
        return float(np.round(float(values), decimals)) + 0.0
    return np.round(np.asarray(values, dtype=float), decimals) + 0.0


def _quantum(scale: float, digits: int) -> float:
    """The power of ten that keeps ``digits`` significant digits of ``scale`` (0 if none)."""
    if not np.isfinite(scale) or scale <= 0.0:
        return 0.0
    return 10.0 ** (math.floor(math.log10(scale)) - digits + 1)


def _round_to(values, quantum: float):
    a = np.asarray(values, dtype=float)
    if quantum == 0.0 or a.size == 0:
        return a + 0.0
    with np.errstate(invalid="ignore", over="ignore"):
        return np.round(a / quantum) * quantum + 0.0


def round_significant(values, digits: int, scale: float | None = None):
    """``values`` rounded to ``digits`` significant digits of ``scale`` (default: the largest
    finite magnitude in ``values``), with no negative zero; NaN and inf are kept.

    With ``scale=None`` and one value this is ordinary rounding to significant digits.
    """
    a = np.asarray(values, dtype=float)
    if scale is None:
        finite = np.abs(a[np.isfinite(a)])
        scale = float(finite.max()) if finite.size else 0.0
    return _round_to(a, _quantum(scale, digits))


def _per_value(values, digits: int):
    """Each value to ``digits`` significant digits of itself (log axes)."""
    return round_significant_each(values, digits)


def _axis_rounder(ax, which: str, digits: int):
    """A function rounding data coordinates of axis ``which`` ("x" or "y") of ``ax``."""
    if (ax.get_xscale() if which == "x" else ax.get_yscale()) != "linear":
        return lambda v: _per_value(v, digits)
    low, high = ax.get_xlim() if which == "x" else ax.get_ylim()
    q = _quantum(abs(float(high) - float(low)), digits)
    return lambda v: _round_to(v, q)


def _round_xy(xy, rx, ry):
    a = np.asarray(xy, dtype=float)
    if a.size == 0:
        return a
    a = a.reshape(-1, 2).copy()
    a[:, 0], a[:, 1] = rx(a[:, 0]), ry(a[:, 1])
    return a


def residual_text(residual: float | None, scale: float, bound: float = RESIDUAL_BOUND) -> str:
    """How an energy account's closure is shown: as a bound when it is round-off.

    Parameters
    ----------
    residual : float or None
        Sources minus sinks, J (None: a sink is not known).
    scale : float
        ``½ m_c v_c²``, J, the energy the residual is compared with.
    bound : float
        Below ``bound * scale`` the account is shown as closing "to better than" ``bound``;
        above it the residual is shown to two significant digits (a model error, not round-off).
    """
    if residual is None:
        return "incomplete (a sink is not known)"
    relative = abs(residual) / scale
    if relative < bound:
        return f"sources − sinks: closes to better than {bound:.0e} of ½ m_c v_c²"
    return f"sources − sinks = {relative:.2g} of ½ m_c v_c² (does not close)"


def round_figure(fig, digits: int = DRAWN_DIGITS) -> None:
    """Round every data coordinate drawn on ``fig``, in place, before it is saved.

    Lines, markers and scatter offsets, bars and other patches in data coordinates, filled
    areas and line collections, text and annotation anchors, and each axis' limits: on a linear
    axis to ``10**-digits`` of its span (the span as drawn, so the limits autoscaling gives are
    kept), on a log or symmetric-log axis to ``digits`` significant digits of each value. What
    is drawn then no longer depends on the last bits of the computation (a BLAS kernel that
    rounds differently), so the PNG and PDF bytes do not either. Artists in other coordinates
    (axes fractions, points) are left alone.
    """
    import matplotlib.collections as mcoll
    import matplotlib.patches as mpatches
    import matplotlib.text as mtext

    for ax in fig.get_axes():
        rx, ry = _axis_rounder(ax, "x", digits), _axis_rounder(ax, "y", digits)
        limits = (ax.get_xlim(), ax.get_ylim())  # from the data as computed (autoscale)
        data = ax.transData
        for line in ax.get_lines():
            if line.get_transform() == data:
                x, y = line.get_data(orig=True)
                try:
                    line.set_data(rx(x), ry(y))
                except (TypeError, ValueError):  # categorical or date data: left as drawn
                    pass
        for coll in ax.collections:
            if coll.get_offset_transform() == data and len(coll.get_offsets()):
                coll.set_offsets(_round_xy(coll.get_offsets(), rx, ry))
            if coll.get_transform() != data:
                continue
            if isinstance(coll, mcoll.LineCollection):
                coll.set_segments([_round_xy(s, rx, ry) for s in coll.get_segments()])
            elif isinstance(coll, mcoll.PolyCollection):
                paths = coll.get_paths()
                verts = [_round_xy(p.vertices, rx, ry) for p in paths]
                codes = [p.codes for p in paths]
                if all(c is not None for c in codes):
                    coll.set_verts_and_codes(verts, codes)
                else:
                    coll.set_verts(verts, closed=False)
        for patch in ax.patches:
            # A patch's transform is its own (a Rectangle's: from its unit box) then the data's:
            # the data's is what says the patch is in data coordinates.
            if patch.get_data_transform() != data:
                continue
            if isinstance(patch, mpatches.Rectangle):
                (x0, y0), w, h = patch.get_xy(), patch.get_width(), patch.get_height()
                try:
                    x1, y1 = rx([x0, x0 + w]), ry([y0, y0 + h])
                except (TypeError, ValueError):  # unit (e.g. date) coordinates: left as drawn
                    continue
                patch.set_xy((x1[0], y1[0]))
                patch.set_width(x1[1] - x1[0])
                patch.set_height(y1[1] - y1[0])
            elif isinstance(patch, mpatches.Polygon):
                patch.set_xy(_round_xy(patch.get_xy(), rx, ry))
        for text in ax.texts:
            if isinstance(text, mtext.Annotation):
                if text.xycoords == "data":
                    text.xy = tuple(_round_xy([text.xy], rx, ry)[0])
                if (text.anncoords or text.xycoords) == "data":
                    text.xyann = tuple(_round_xy([text.xyann], rx, ry)[0])
            elif not isinstance(text, mtext.Annotation) and text.get_transform() == data:
                x, y = text.get_position()
                try:
                    text.set_position(tuple(_round_xy([(x, y)], rx, ry)[0]))
                except (TypeError, ValueError):
                    pass
        for which, (low, high), r in (("x", limits[0], rx), ("y", limits[1], ry)):
            if isinstance(low, float | np.floating) and isinstance(high, float | np.floating):
                new = r([low, high])
                if np.all(np.isfinite(new)) and new[0] != new[1]:
                    (ax.set_xlim if which == "x" else ax.set_ylim)(*new, auto=None)


def style():
    """Context manager applying the project's plot style (``with style(): ...``)."""
    return mpl.rc_context(STYLE)


def figures_dir(directory: str | Path | None = None) -> Path:
    """Where figures go: ``directory`` if given and not empty, else ``figures/``."""
    out = Path(directory) if directory else FIGURES
    out.mkdir(parents=True, exist_ok=True)
    return out


def save_figure(fig, name: str, data: pd.DataFrame, directory: str | Path | None = None) -> Path:
    """Save ``fig`` as ``name.png`` and ``name.pdf`` with ``data`` as ``name.csv`` beside them.

    Parameters
    ----------
    fig : matplotlib.figure.Figure
    name : str
        ``figN_<slug>`` after the paper's figure number.
    data : pandas.DataFrame
        The plotted values, written with 6 significant digits (after rounding each column to
        :data:`CSV_DIGITS` significant digits of its largest magnitude: no round-off of a zero,
        no negative zero).
    directory : path, optional
        Defaults to the project's ``figures/``.

    Returns
    -------
    Path of the PNG.

    Notes
    -----
    What is drawn is rounded first (:func:`round_figure`), in place: a figure shown after it is
    saved shows the rounded coordinates, a thousandth of a pixel from the computed ones.
    """
    out = figures_dir(directory)
    png = out / f"{name}.png"
    round_figure(fig)
    fig.savefig(png, metadata=_PNG_META)
    fig.savefig(out / f"{name}.pdf", metadata=_PDF_META)
    table = data.copy()
    for col in table.columns:
        if pd.api.types.is_float_dtype(table[col]):
            table[col] = round_significant(table[col].to_numpy(), CSV_DIGITS)
    table.to_csv(out / f"{name}.csv", index=False, float_format="%.6g", lineterminator="\n")
    return png


def plot_vs_speed(
    ax,
    results: pd.DataFrame,
    column: str,
    *,
    label: str = "{pedestrian}",
    marker: str = "o",
    source: str = "data/madymo_hamacher2012.csv",
    **kwargs,
) -> int:
    """Plot ``column`` of the fitted rows of a fitted table (:func:`pedthrow.paper.section.analyse`)
    against speed, one line per pedestrian; name the missing cases on the axes (and
    ``source``, the file they are missing from). Returns the number of points plotted."""
    fitted = results[results["status"] == "fitted"]
    for i, (ped, group) in enumerate(fitted.groupby("pedestrian", sort=False)):
        group = group.sort_values("speed_kmh")
        ax.plot(
            group.speed_kmh,
            group[column],
            marker=marker,
            color=kwargs.get("color", f"C{i}"),
            linestyle=kwargs.get("linestyle", "-"),
            label=label.format(pedestrian=ped),
        )
    missing = results[results["status"] != "fitted"]
    if fitted.empty:
        by_ped: dict[str, list[str]] = {}
        for r in missing.itertuples():
            by_ped.setdefault(r.pedestrian, []).append(f"{r.speed_kmh:g}")
        groups: dict[str, list[str]] = {}
        for ped, speeds in by_ped.items():
            groups.setdefault(", ".join(speeds), []).append(ped)
        also = list(
            dict.fromkeys(
                item
                for r in missing.itertuples()
                for item in str(r.status).removeprefix("missing: ").split(", ")
                if not item.startswith("MADYMO")
            )
        )
        waiting_panel(
            ax,
            what="MADYMO launch speed, angle and throw distance for "
            + "; ".join(f"{' and '.join(p)} at {v} km/h" for v, p in groups.items())
            + (f"; also not printed: {', '.join(also)}" if also else ""),
            why="the multibody results of Hamacher, Eckstein & Paas (IRCOBI 2012) are not "
            "available to this project; Brach quotes only Table 1's case",
        )
    elif len(missing):
        names = sorted({f"{r.pedestrian} {r.speed_kmh:g} km/h" for r in missing.itertuples()})
        ax.text(
            0.02,
            0.97,
            ("no data" if missing.status.str.startswith("missing").all() else "not fitted")
            + f" for {len(missing)} of {len(results)} cases:\n"
            + "\n".join(_wrap(", ".join(names), 48))
            + f"\n({source})",
            transform=ax.transAxes,
            va="top",
            ha="left",
            fontsize=8,
            color="0.35",
        )
    return len(fitted)


def waiting_panel(
    ax,
    what: str,
    why: str,
    how: str = "fill in data/madymo_hamacher2012.csv as data/README.md describes, "
    "then run make all",
) -> None:
    """Turn ``ax`` into a panel that says the figure waits for data: no empty axes.

    Parameters
    ----------
    ax : matplotlib.axes.Axes
        The axes the figure would have drawn on; its frame and ticks are removed, its title
        is kept.
    what : str
        The cases or values that are missing.
    why : str
        Why they are missing (e.g. the source is not available to the project).
    how : str
        How to add them.
    """
    import matplotlib.patches as mpatches

    width_in = ax.get_position().width * ax.figure.get_figwidth()
    fontsize = 9.0
    chars = max(30, int(0.85 * width_in * 72 / (fontsize * 0.6)))
    lines = []
    for head, body in (("Missing: ", what), ("Why: ", why), ("To add: ", how)):
        lines += [*_wrap(head + body, chars), ""]
    ax.set_axis_off()
    ax.add_patch(
        mpatches.FancyBboxPatch(
            (0.02, 0.02),
            0.96,
            0.96,
            boxstyle="round,pad=0.01",
            transform=ax.transAxes,
            facecolor="#fff4e0",
            edgecolor="#d08c00",
            linewidth=1.2,
        )
    )
    ax.text(
        0.5,
        0.9,
        "WAITING FOR DATA",
        transform=ax.transAxes,
        ha="center",
        va="top",
        fontsize=12,
        fontweight="bold",
        color="#8a5a00",
    )
    ax.text(
        0.06,
        0.78,
        "\n".join(lines).strip(),
        transform=ax.transAxes,
        ha="left",
        va="top",
        fontsize=fontsize,
        color="0.15",
        linespacing=1.3,
    )


def mark_printed(ax, x, y, label: str = "printed in the paper", color: str = "k") -> None:
    """Draw values printed in the paper as distinct markers (large open diamonds) so they
    stand apart from the reproduced curves drawn beside them."""
    ax.plot(
        x,
        y,
        linestyle="none",
        marker="D",
        markersize=10,
        markerfacecolor="none",
        markeredgecolor=color,
        markeredgewidth=1.8,
        label=label,
        zorder=5,
    )


def _wrap(text: str, width: int) -> list[str]:
    import textwrap

    return textwrap.wrap(text, width)


def plot_case(ax_path, ax_time, result, title: str = ""):
    """Draw one case: the pedestrian's path (height against x) with the vehicle's rest
    position, and both bodies' x against time (on a road grade, in the road's frame: x along
    and height normal to the road). Returns the plotted data as a DataFrame."""
    import numpy as np

    from pedthrow.model.throw import trajectory, vehicle_path

    ped, veh = trajectory(result), vehicle_path(result)
    for phase, colour in (("contact", "0.5"), ("flight", "C0"), ("slide", "C1")):
        sel = ped["phase"] == phase
        ax_path.plot(ped["x"][sel], ped["y"][sel], color=colour, label=f"pedestrian: {phase}")
    ax_path.plot([float(result.vehicle_travel)], [0.0], "s", color="C3", label="vehicle at rest")
    graded = float(np.asarray(getattr(result, "road_grade", 0.0)).reshape(())) != 0.0
    ax_path.set(
        xlabel="x along the road, m (from first contact)"
        if graded
        else "x, m (from first contact)",
        ylabel="pedestrian cg above the road, m" if graded else "height of pedestrian cg, m",
        title=title
        or f"$s_p$ = {float(result.throw_distance):.2f} m, d = {float(result.rest_gap):.2f} m",
    )
    ax_path.legend(loc="upper right")
    ax_time.plot(ped["t"], ped["x"], color="C0", label="pedestrian")
    ax_time.plot(veh["t"], veh["x"], color="C3", label="vehicle front")
    ax_time.set(xlabel="time from first contact, s", ylabel="x, m")
    ax_time.legend(loc="lower right")
    return pd.concat(
        [
            pd.DataFrame(
                {
                    "body": "pedestrian",
                    "phase": ped["phase"],
                    "t_s": ped["t"],
                    "x_m": ped["x"],
                    "y_m": ped["y"],
                }
            ),
            pd.DataFrame(
                {
                    "body": "vehicle",
                    "phase": "",
                    "t_s": veh["t"],
                    "x_m": veh["x"],
                    "y_m": np.zeros_like(veh["x"]),
                }
            ),
        ],
        ignore_index=True,
    )


# Names of a term booked on the other side because its value is negative (a sink that gives
# energy back, a source that takes it), so that no bar reads "negative sink".
_FLIPPED = {
    "impact_loss_change": "contact: impact loss lowered by braking",
    "pedestrian_climb": "pedestrian: descent along the grade",
    "vehicle_climb": "vehicle: descent along the grade",
}


def energy_rows(account):
    """The terms of an energy account as a reader sees them: every value positive.

    A term whose value is negative is booked on the other side (a sink of −1 kJ is a source
    of 1 kJ; ``sources − sinks`` is unchanged) under a name that says what it does
    (:data:`_FLIPPED`, e.g. "contact: impact loss lowered by braking"). Zero terms of the
    sheet's convention (momentum runs) and the four grade terms on the level are left out;
    a sink the model cannot compute stays, its value NaN.

    Returns a DataFrame: ``side`` ("source" or "sink"), ``term``, ``label``, ``energy_J``,
    ``percent_of_vehicle_ke`` and ``percent_of_reduced_ke`` (all >= 0 or NaN), ``flipped``;
    sources first, each side in the account's order.
    """
    from pedthrow.model.energy import GRADE_TERMS, SHORT

    table = account.table()
    hidden = table.term.eq("sheet_excess") & table.energy_J.eq(0.0)  # momentum convention
    if account.road_grade == 0.0:  # the grade's four terms are exactly zero on the level
        hidden |= table.term.isin(GRADE_TERMS)
    rows = table[~hidden].copy()
    flipped = rows.energy_J < 0
    rows["flipped"] = flipped
    rows.loc[flipped, "side"] = rows.loc[flipped, "side"].map({"source": "sink", "sink": "source"})
    for column in ("energy_J", "percent_of_vehicle_ke", "percent_of_reduced_ke"):
        rows[column] = rows[column].abs()
    rows["label"] = [
        _FLIPPED.get(t, f"{SHORT[t]} (negative, booked as a {side})") if f else SHORT[t]
        for t, f, side in zip(rows.term, rows.flipped, rows.side, strict=True)
    ]
    rows["order"] = rows.side.map({"source": 0, "sink": 1})
    rows = rows.sort_values("order", kind="stable").drop(columns=["order", "description"])
    return rows.reset_index(drop=True)


def _percent(v: float) -> str:
    """A percentage to three significant figures, without an exponent: 100, 3.87, 0.0124."""
    import math

    if v == 0:
        return "0"
    decimals = max(0, 2 - math.floor(math.log10(abs(v))))
    return f"{v:.{decimals}f}"


def plot_energy_split(ax, result, vehicle_mass, pedestrian_mass):
    """The case's energy account (:func:`pedthrow.model.energy.energy_account`) as one dot
    per term on a logarithmic axis of percent of the vehicle's initial kinetic energy
    ``½ m_c v_c²``, sources (green) above sinks (red).

    The terms span four decades (the vehicle's braking against its vertical velocity), so
    the axis is logarithmic, its ticks written as percentages (0.01 %, 0.1 %, ..., 100 %);
    every value is also written beside its dot. A negative term is booked on the other side
    under a name that says so (:func:`energy_rows`): no "negative sink" is drawn. The
    impact-loss terms also give their share of ``½ m̄ v_c²``, the most a plastic head-on impact
    of the two masses could dissipate. A sink the model cannot compute (the vehicle's
    braking without ``a_2`` or ``v'_c0``) is named "not known", not drawn. The x label says
    how well the account closes, as a bound, not as its round-off.

    Returns the account's table (:meth:`pedthrow.model.energy.EnergyAccount.table`: J and
    both percentages, signed as the model books them) with ``relative_residual`` in its
    attributes.
    """
    import numpy as np
    from matplotlib.ticker import FixedLocator, NullFormatter, NullLocator

    from pedthrow.model.energy import energy_account

    account = energy_account(result, vehicle_mass, pedestrian_mass)
    table = account.table()
    rows = energy_rows(account)
    values = rows.percent_of_vehicle_ke.to_numpy(float)
    # below 1e-9 % (1e-11 of ½ m_c v_c²) a term is the model's round-off of an exact zero
    zero = np.isfinite(values) & (values < 1e-9)
    known = values[np.isfinite(values) & ~zero]
    top = 10.0 ** np.ceil(np.log10(known.max())) if known.size else 100.0
    floor = 10.0 ** np.floor(np.log10(known.min())) if known.size else 0.01
    floor = min(max(floor, top * 1e-6), 0.1)
    right = top * 12.0  # room for the value written right of the largest dot
    y = np.arange(len(rows))[::-1].astype(float)
    colours = {"source": "C2", "sink": "C3"}
    for yi, r in zip(y, rows.itertuples(), strict=True):
        colour = colours[r.side]
        v = r.percent_of_vehicle_ke
        if not np.isfinite(v):
            ax.text(floor, yi, "  not known (not computed)", va="center", fontsize=7, color="0.3")
            continue
        if v < 1e-9:  # an exact zero (e.g. no braking during the contact): no dot
            ax.text(floor, yi, "  0 %", va="center", fontsize=7, color=colour)
            continue
        shown = max(v, floor)
        ax.plot([floor, shown], [yi, yi], color=colour, lw=2.2, alpha=0.45, solid_capstyle="butt")
        ax.plot([shown], [yi], "o", color=colour, ms=4.5)
        text = f"{_percent(v)} %" if v >= floor else f"{_percent(v)} % (below the axis)"
        if r.term.startswith("impact_loss") or r.term == "contact_dissipation":
            text += f"  ({_percent(r.percent_of_reduced_ke)} % of ½ m̄ v_c²)"
        ax.annotate(
            text,
            (shown, yi),
            xytext=(4, 0),
            textcoords="offset points",
            va="center",
            ha="left",
            fontsize=7,
            color=colour,
        )
    n_sources = int((rows.side == "source").sum())
    if 0 < n_sources < len(rows):
        ax.axhline(y[n_sources - 1] - 0.5, color="0.6", lw=0.8)
    ax.set_xscale("log")
    ax.set_xlim(floor / 1.5, right)
    decades = 10.0 ** np.arange(np.log10(floor), np.log10(top) + 0.5)
    ax.xaxis.set_major_locator(FixedLocator(decades))
    ax.xaxis.set_major_formatter(lambda x, _pos: f"{x:g} %")
    ax.xaxis.set_minor_locator(NullLocator())
    ax.xaxis.set_minor_formatter(NullFormatter())
    ax.set_ylim(-0.7, len(rows) - 0.3)
    ax.set_yticks(y, [f"{r.side}: {r.label}" for r in rows.itertuples()], fontsize=7)
    for tick, side in zip(ax.get_yticklabels(), rows.side, strict=True):
        tick.set_color(colours[side])
    ax.grid(axis="y", visible=False)
    residual = account.residual
    closes = residual_text(residual, account.vehicle_ke)
    ax.set_xlabel(f"% of the vehicle's initial kinetic energy ½ m_c v_c² (log axis)\n{closes}")
    ax.xaxis.label.set_fontsize(8)
    ax.tick_params(axis="x", labelsize=8)
    table.attrs["relative_residual"] = (
        None if residual is None else float(residual / account.vehicle_ke)
    )
    return table


def case_figure(result, vehicle_mass, pedestrian_mass, title: str = ""):
    """One figure of a case: the pedestrian's path and the vehicle's rest position, both
    bodies against time, and the energy account (:func:`plot_energy_split`).
    Returns ``(fig, (path data, energy table))``."""
    import matplotlib.pyplot as plt

    fig = plt.figure(figsize=(9.0, 9.0), constrained_layout=True)
    grid = fig.add_gridspec(3, 2, height_ratios=[3, 3, 3.4])
    ax_path = fig.add_subplot(grid[0:2, 0])
    ax_time = fig.add_subplot(grid[0:2, 1])
    ax_energy = fig.add_subplot(grid[2, :])
    data = plot_case(ax_path, ax_time, result, title=title)
    split = plot_energy_split(ax_energy, result, vehicle_mass, pedestrian_mass)
    return fig, (data, split)


def throw_speed_panel(
    ax,
    throw_m,
    evidence: dict,
    models: list[tuple[str, pd.DataFrame, str, bool]],
    lines: list[tuple[np.ndarray, str, str, str]],
    runs: list[tuple[pd.DataFrame, str, str]],
    *,
    xlim,
    ylim,
    title: str,
) -> None:
    """One panel of impact speed against throw distance: real-world evidence, the model's
    percentile bands, Type I relations and the open multibody model's runs (notebook 08).

    Parameters
    ----------
    ax : matplotlib Axes
    throw_m : array
        Throw distances S of the curves, m.
    evidence : dict
        ``{"low", "mean", "high"}``: arrays of speed (km/h) at ``throw_m``, and
        ``"band_label"``, ``"mean_label"``: the band drawn grey, its mean black.
    models : list of (name, frame, colour, label_band)
        ``frame`` with columns ``p05``, ``p50``, ``p95`` (km/h) at ``throw_m``; the median is
        drawn as a line and the 5–95 % band shaded (labelled when ``label_band``).
    lines : list of (speed_kmh, linestyle, colour, label)
        Further relations at ``throw_m`` (Toor–Araszewski, Searle).
    runs : list of (frame, marker, label)
        Multibody runs, ``throw_distance_m`` against ``speed_kmh``, drawn as open markers.
    xlim, ylim : (float, float)
        Axis ranges, m and km/h.
    title : str
    """
    ax.fill_between(
        throw_m, evidence["low"], evidence["high"], color="0.85", label=evidence["band_label"]
    )
    ax.plot(throw_m, evidence["mean"], "k-", lw=2, label=evidence["mean_label"])
    for name, frame, colour, label_band in models:
        ax.plot(throw_m, frame["p50"], "-", color=colour, label=f"{name}: median")
        ax.fill_between(
            throw_m,
            frame["p05"],
            frame["p95"],
            color=colour,
            alpha=0.18,
            label=f"{name}: 5–95 %" if label_band else None,
        )
    for speed, linestyle, colour, label in lines:
        ax.plot(throw_m, speed, linestyle, color=colour, label=label)
    for frame, marker, label in runs:
        ax.plot(
            frame["throw_distance_m"],
            frame["speed_kmh"],
            marker,
            color="C4",
            mfc="none",
            label=label,
        )
    ax.set(
        xlim=xlim, ylim=ylim, xlabel="throw distance S, m", ylabel="impact speed, km/h", title=title
    )
