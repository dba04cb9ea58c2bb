"""Checks against the paper: printed value, reproduced value, status and why.

Every notebook ends with such a table. A check states what it expects ("reproduced",
"differs" with the reason, or "no data" with what is missing); :func:`assert_expected`
fails on any check whose outcome is not the expected one, so a difference that appears,
disappears or changes is caught. The tables are saved as CSV and collected into the
README's reproduction status (``python -m pedthrow.notebook.build status``).
"""

from __future__ import annotations

from dataclasses import dataclass
from pathlib import Path

import pandas as pd

from pedthrow.data import decimals_of, round_printed

__all__ = [
    "SHEET_CONVENTION",
    "Check",
    "agreement",
    "assert_expected",
    "check",
    "check_conventions",
    "check_within",
    "claim",
    "madymo_claims",
    "no_data",
    "not_compared",
    "round_trip_check",
    "save_checks",
    "sheet_checks",
    "summary",
    "table",
    "waiting_for_data",
]

COLUMNS = ["quantity", "unit", "printed", "reproduced", "status", "why"]
# The status of a printed value that pedthrow's momentum-consistent model does not give but the
# vehicle convention inferred from the sheet's numbers does
# (pedthrow.model.throw.vehicle_speed_after).
SHEET_CONVENTION = "reproduced under the sheet's convention (inferred)"
STATUSES = ("reproduced", SHEET_CONVENTION, "differs", "no data")


@dataclass(frozen=True)
class Check:
    quantity: str
    unit: str
    printed: str
    reproduced: str
    outcome: str  # "reproduced", SHEET_CONVENTION, "differs" or "no data"
    expected: str
    why: str

    @property
    def status(self) -> str:
        return self.outcome if not self.why else f"{self.outcome}: {self.why}"


def check(
    quantity: str,
    printed: str,
    value: float,
    *,
    unit: str = "",
    expect: str = "reproduced",
    why: str = "",
    pinned: str | None = None,
) -> Check:
    """Compare ``value`` with the ``printed`` string at the printed precision.

    ``expect="differs"`` needs ``why`` and ``pinned``: the reproduced value, at the
    printed precision, that the difference is documented with. The outcome is then
    "differs" only if the value still rounds to ``pinned``.
    """
    printed = str(printed).strip()
    shown = round_printed(float(value), decimals_of(printed))
    if shown == printed:
        outcome = "reproduced"
    elif expect == "differs" and pinned is not None and shown != pinned:
        outcome = "changed"
    else:
        outcome = "differs"
    if expect == "differs" and not (why and pinned):
        raise ValueError(f"{quantity}: an expected difference needs why= and pinned=")
    return Check(
        quantity, unit, printed, shown, outcome, expect, why if outcome != "reproduced" else ""
    )


def check_conventions(
    quantity: str,
    printed: str,
    momentum_value: float,
    sheet_value: float,
    *,
    unit: str = "",
    pinned: str,
    why: str,
) -> Check:
    """A printed value checked under both vehicle conventions (``vehicle_convention``).

    Expected outcome :data:`SHEET_CONVENTION`: the momentum-consistent model gives
    ``pinned`` (not the printed value) and the sheet's inferred convention gives the printed
    value. Any other combination is reported as it is ("reproduced" if the momentum model
    reproduces, "changed" if it no longer rounds to ``pinned``, else "differs"), so
    :func:`assert_expected` catches it. ``why`` says what each convention gives and that the
    sheet's is an inference.
    """
    if not (why and pinned):
        raise ValueError(f"{quantity}: a sheet-convention check needs why= and pinned=")
    printed = str(printed).strip()
    dec = decimals_of(printed)
    momentum, sheet = (
        round_printed(float(momentum_value), dec),
        round_printed(float(sheet_value), dec),
    )
    if momentum == printed:
        outcome = "reproduced"
    elif momentum != pinned:
        outcome = "changed"
    elif sheet == printed:
        outcome = SHEET_CONVENTION
    else:
        outcome = "differs"
    return Check(
        quantity,
        unit,
        printed,
        f"{momentum} (sheet: {sheet})",
        outcome,
        SHEET_CONVENTION,
        why if outcome != "reproduced" else "",
    )


def check_within(quantity: str, low: str, high: str, value: float, *, unit: str = "") -> Check:
    """A value that the paper gives as a range ``[low, high]``."""
    dec = max(decimals_of(low), decimals_of(high))
    shown = round_printed(float(value), dec)
    inside = float(low) <= float(shown) <= float(high)
    return Check(
        quantity,
        unit,
        f"{low} to {high}",
        shown,
        "reproduced" if inside else "differs",
        "reproduced",
        "" if inside else "outside the printed range",
    )


def no_data(quantity: str, printed: str, why: str, *, unit: str = "") -> Check:
    """A check that waits for data the project does not have."""
    return Check(quantity, unit, str(printed), "", "no data", "no data", why)


def not_compared(checks: list[Check], what: str = "") -> list[Check]:
    """The checks against the paper ``checks`` as "no data" for a run that is not the paper's
    case: each keeps its quantity, unit and printed value; nothing computed is compared with
    the paper's printed results. ``what`` names what was computed instead ("the SUV preset,
    not the paper's compact car"), in the why."""
    why = "not the paper's case" + (f" (computed for {what})" if what else "")
    return [no_data(c.quantity, c.printed, why, unit=c.unit) for c in checks]


def claim(quantity: str, holds: bool | None, why_if_no_data: str) -> Check:
    """A qualitative claim of the paper ('e rises with speed'); ``None`` when there is no data."""
    if holds is None:
        return no_data(quantity, "stated", why_if_no_data)
    return Check(
        quantity,
        "",
        "stated",
        "holds" if holds else "does not hold",
        "reproduced" if holds else "differs",
        "reproduced",
        "" if holds else "see notebook",
    )


def agreement(quantity: str, agrees: bool, *, expect: bool = True, why: str = "") -> Check:
    """A printed equation or statement that agrees, or is documented not to, with the derivation."""
    if not expect and not why:
        raise ValueError(f"{quantity}: an expected disagreement needs why=")
    return Check(
        quantity,
        "",
        "printed form",
        "agrees" if agrees else "disagrees",
        "reproduced" if agrees else "differs",
        "reproduced" if expect else "differs",
        "" if agrees else why,
    )


def table(checks: list[Check]) -> pd.DataFrame:
    """The checks as a DataFrame with the columns of the notebooks' final table."""
    rows = [
        {
            "quantity": c.quantity,
            "unit": c.unit,
            "printed": c.printed,
            "reproduced": c.reproduced,
            "status": c.outcome,
            "why": c.why,
            "expected": c.expected,
        }
        for c in checks
    ]
    return pd.DataFrame(rows, columns=[*COLUMNS, "expected"])


def assert_expected(df: pd.DataFrame, hint: str = "") -> None:
    """Raise AssertionError naming every check whose outcome is not the expected one."""
    bad = df[df["status"] != df["expected"]]
    if len(bad):
        lines = [hint] if hint else []
        lines += [
            f"{r.quantity}: expected {r.expected}, got {r.status} ({r.reproduced} vs printed "
            f"{r.printed})"
            for r in bad.itertuples()
        ]
        raise AssertionError("unexpected result against the paper:\n" + "\n".join(lines))


def save_checks(df: pd.DataFrame, notebook: str, directory: str | Path) -> Path:
    """Write the checks of ``notebook`` to ``directory/checks/<notebook>.csv``."""
    out = Path(directory) / "checks"
    out.mkdir(parents=True, exist_ok=True)
    path = out / f"{notebook}.csv"
    df.to_csv(path, index=False, lineterminator="\n")
    return path


def summary(frames: dict[str, pd.DataFrame]) -> pd.DataFrame:
    """Counts per notebook: reproduced / under the sheet's convention / differs / no data,
    and in all."""
    rows = []
    for name, df in frames.items():
        counts = df["status"].value_counts()
        rows.append(
            {
                "notebook": name,
                "checks": len(df),
                **{status: int(counts.get(status, 0)) for status in STATUSES},
            }
        )
    out = pd.DataFrame(rows)
    if len(out):
        total = out.drop(columns="notebook").sum()
        out.loc[len(out)] = {"notebook": "all", **{k: int(v) for k, v in total.items()}}
    return out


def _monotonic(results: pd.DataFrame, column: str, sign: int) -> bool | None:
    fitted = results[results["status"] == "fitted"]
    if fitted.empty:
        return None
    verdicts = []
    for _, group in fitted.groupby("pedestrian"):
        values = group.sort_values("speed_kmh")[column].to_numpy()
        if len(values) < 2:
            continue
        verdicts.append(bool((sign * (values[1:] - values[:-1]) > 0).all()))
    return all(verdicts) if verdicts else None


def sheet_checks(
    sheet_rows: list[dict[str, str]],
    values: dict[str, float],
    label: str,
    run: str,
    *,
    documented: dict[str, tuple[str, str]] | None = None,
    skip: tuple[str, ...] = (),
) -> list[Check]:
    """One check per output row of a published sheet (``data/published/appendix_*.csv``).

    ``values`` are a model run's sheet values (:func:`pedthrow.paper.sheet.sheet_values`). The
    expected differences are the sheet file's own (its ``status``, ``reproduced`` and
    ``reason`` columns, which describe the run from the printed inputs), or, for another
    run, ``documented``: ``{key: (pinned value, why)}``; every other row must reproduce.
    """
    out = []
    for r in sheet_rows:
        if r["section"] != "output" or r["key"] in skip:
            continue
        if documented is None:
            known = (r["reproduced"], r["reason"]) if r["status"] == "differs" else None
        else:
            known = documented.get(r["key"])
        kw = {"expect": "differs", "pinned": known[0], "why": known[1]} if known else {}
        out.append(
            check(
                f"{label} {r['symbol']} ({run})",
                r["printed"],
                values[r["key"]],
                unit=r["unit"],
                **kw,
            )
        )
    return out


def waiting_for_data(results: pd.DataFrame) -> str:
    """Markdown naming the rows of a fitted table (:func:`pedthrow.paper.section.analyse`) that
    wait for data, and what each lacks; rows that have their data but were not fitted
    ("not reached", "unfittable") are named apart, with their reason."""
    status = results["status"].astype(str)
    missing = results[status.str.startswith("missing")]
    other = results[(status != "fitted") & ~status.str.startswith("missing")]
    if missing.empty and other.empty:
        return f"All {len(results)} cases have data and were fitted."
    out = []
    if not missing.empty:
        cases = "; ".join(
            f"{r.pedestrian} {r.speed_kmh:g} km/h ({r.status.removeprefix('missing: ')})"
            for r in missing.itertuples()
        )
        out.append(
            f"**{len(missing)} of {len(results)} cases wait for data:** {cases}. "
            "To fill them in, see `data/README.md`."
        )
    if not other.empty:
        cases = "; ".join(
            f"{r.pedestrian} {r.speed_kmh:g} km/h ({r.status})" for r in other.itertuples()
        )
        out.append(
            f"**{len(other)} of {len(results)} cases have data but were not fitted:** {cases}."
        )
    return " ".join(out)


def round_trip_check(trip: pd.DataFrame, tolerance: float = 1e-6) -> Check:
    """The fitting method's self-check: every parameter recovered within ``tolerance``; where
    the pedestrian does not slide (``ground_drag_determined`` False) f_p is not determined,
    and the label says at how many speeds only its lower end was checked."""
    label = f"self-check: the fit recovers e, μ, f_p within {tolerance:g}"
    if "ground_drag_determined" in trip:
        free = int((~trip["ground_drag_determined"].astype(bool)).sum())
        if free:
            label += (
                f" (at {free} of {len(trip)} speeds no slide: f_p not determined, "
                "the fitted lowest f_p not above the true one)"
            )
    return agreement(label, bool((trip["max_abs_error"] < tolerance).all()))


def madymo_claims(results: pd.DataFrame, what: str) -> list[Check]:
    """The paper's statements about its MADYMO fits, checked on a fitted table
    (:func:`pedthrow.paper.section.analyse`).

    'e rises and f_pc falls with speed; the percentage loss falls; f_p averages 0.42;
    μ stays at or below critical; all matches were exact'. Each is "no data" while no
    case of ``results`` has been fitted.
    """
    fitted = results[results["status"] == "fitted"]
    missing = f"no MADYMO values for {what} in data/madymo_hamacher2012.csv"
    # a trend needs one pedestrian fitted at two or more speeds: say so when runs were fitted
    trend = (
        missing
        if fitted.empty
        else f"a trend needs fitted runs at two or more speeds of one pedestrian ({what} has "
        f"{len(fitted)} fitted run{'s' if len(fitted) != 1 else ''} at no more than one speed "
        "each)"
    )
    out = [
        claim(
            "e rises with speed (each pedestrian)", _monotonic(results, "restitution", +1), trend
        ),
        claim(
            "f_pc falls with speed (each pedestrian)",
            _monotonic(results, "impulse_ratio", -1),
            trend,
        ),
        claim(
            "percentage KE loss falls with speed",
            _monotonic(results, "ke_loss_percent", -1),
            trend,
        ),
        claim(
            "μ at or below the critical impulse ratio",
            None
            if fitted.empty
            else bool((fitted.impulse_ratio <= fitted.critical_impulse_ratio + 1e-12).all()),
            missing,
        ),
        claim(
            "all matches exact (sum of squares zero)",
            None if fitted.empty else bool(fitted.exact.all()),
            missing,
        ),
    ]
    if fitted.empty:
        out.append(no_data("mean f_p over the fits", "0.42", missing))
    else:
        out.append(check("mean f_p over the fits", "0.42", float(fitted.ground_drag.mean())))
    return out
