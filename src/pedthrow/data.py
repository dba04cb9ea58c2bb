"""Readers for the project's data files (``data/``): presets and published values.

In a checkout they are read from its ``data/``; in an installed package without a checkout,
from the package's own copy (``pedthrow/_data``, package data built from ``data/``), so
``pip install .`` or a wheel works anywhere (:data:`pedthrow.paths.DATA`).

The files are never written by code. Empty cells are values the paper does not
print; they are returned as ``None``, never filled in.
"""

from __future__ import annotations

import csv
from dataclasses import dataclass
from decimal import ROUND_DOWN, ROUND_HALF_UP, Decimal, localcontext
from functools import cache
from pathlib import Path

import numpy as np

from pedthrow.paths import DATA, PUBLISHED

__all__ = [
    "PresetError",
    "decimals_of",
    "pedestrian",
    "pedestrians",
    "read_csv",
    "round_printed",
    "round_significant_each",
    "sheet",
    "signed_printed",
    "truncate_printed",
    "vehicle",
    "vehicles",
]


class PresetError(ValueError):
    """An unknown preset name, or a preset value the paper does not print."""


def read_csv(path: Path) -> list[dict[str, str]]:
    """Rows of a data CSV as dicts of strings; ``#`` lines at the top are its provenance."""
    with open(path, newline="", encoding="utf-8") as fh:
        lines = [line for line in fh if not line.startswith("#")]
    return list(csv.DictReader(lines))


def _number(text: str) -> float | None:
    text = text.strip()
    return float(text) if text else None


@dataclass(frozen=True)
class Preset:
    """One row of ``data/vehicles.csv`` or ``data/pedestrians.csv``; ``None`` = not printed."""

    name: str
    description: str
    values: dict[str, float | None]
    source: str

    def get(self, key: str) -> float | None:
        return self.values[key]

    @property
    def provided(self) -> dict[str, float]:
        """The values the paper prints for this preset (empty: a name without values)."""
        return {k: v for k, v in self.values.items() if v is not None}

    @property
    def has_values(self) -> bool:
        """False for a preset the paper only names (every value cell empty)."""
        return bool(self.provided)


@cache
def _presets(filename: str) -> dict[str, Preset]:
    out = {}
    for row in read_csv(DATA / filename):
        name, desc, source = row.pop("name"), row.pop("description"), row.pop("source")
        out[name] = Preset(name, desc, {k: _number(v) for k, v in row.items()}, source)
    folded = [name.casefold() for name in out]
    if len(set(folded)) != len(folded):  # the lookup ignores case, so names must differ in more
        raise ValueError(f"{filename}: preset names differ only in case: {sorted(out)}")
    return out


def vehicles() -> dict[str, Preset]:
    """All vehicle presets, by name."""
    return _presets("vehicles.csv")


def pedestrians() -> dict[str, Preset]:
    """All pedestrian presets, by name."""
    return _presets("pedestrians.csv")


def _lookup(kind: str, table: dict[str, Preset], name: str) -> Preset:
    """The preset ``name``, ignoring case (``"suv"`` is ``"SUV"``); the canonical name is kept."""
    found = {key.casefold(): preset for key, preset in table.items()}.get(str(name).casefold())
    if found is None:
        usable = [p.name for p in table.values() if p.has_values]
        named = [p.name for p in table.values() if not p.has_values]
        text = f"unknown {kind} {name!r}; presets with values: {', '.join(usable)}"
        if named:
            text += f" ({', '.join(named)}: named in the paper, no values printed)"
        raise PresetError(text)
    return found


def vehicle(name: str) -> Preset:
    """The vehicle preset ``name``, case-insensitive (see ``data/vehicles.csv``)."""
    return _lookup("vehicle", vehicles(), name)


def pedestrian(name: str) -> Preset:
    """The pedestrian preset ``name``, case-insensitive (see ``data/pedestrians.csv``)."""
    return _lookup("pedestrian", pedestrians(), name)


def sheet(name: str) -> list[dict[str, str]]:
    """Rows of a published spreadsheet, ``"appendix_a"`` or ``"appendix_b"``."""
    return read_csv(PUBLISHED / f"{name}.csv")


def decimals_of(printed: str) -> int:
    """Number of decimals in a printed value (``"12.40"`` → 2)."""
    printed = printed.strip()
    return len(printed.split(".")[1]) if "." in printed else 0


def round_printed(value: float, decimals: int) -> str:
    """Round half away from zero, as a spreadsheet prints, to ``decimals`` places.

    Negative zero prints as ``0.00``.
    """
    q = Decimal(1).scaleb(-decimals)
    with localcontext() as ctx:  # enough digits for any finite float (up to 1.8e308)
        ctx.prec = 330 + decimals
        text = str(Decimal(repr(float(value))).quantize(q, rounding=ROUND_HALF_UP))
    if text.startswith("-") and Decimal(text) == 0:
        text = text[1:]
    return text


def signed_printed(value: float, decimals: int) -> str:
    """:func:`round_printed` with its sign always written (``+0.71``, ``-0.67``), except for a
    value that rounds to zero, which has none (``0.00``, not ``-0.00`` or ``+0.00``)."""
    text = round_printed(value, decimals)
    return text if text.startswith("-") or Decimal(text) == 0 else "+" + text


def round_significant_each(values, digits: int, scale=None) -> np.ndarray:
    """Each of ``values`` rounded to ``digits`` significant digits of its own ``scale``
    (default: its own magnitude), as floats; NaN, inf and a value whose scale is zero or not
    finite are kept, and no ``-0.0`` is made. Vectorised (whole columns of a table). Each
    result is the rounded quotient times a power of ten, within a unit in the last place of
    the rounded decimal: printed to ``digits`` or more significant digits it reads as it.

    ``scale`` (an array like ``values``) rounds a value to the digits of another: a residual
    to those of the value it is the residual of, so that round-off comes out as 0.
    """
    a = np.asarray(values, dtype=float)
    s = np.abs(a) if scale is None else np.abs(np.asarray(scale, dtype=float))
    out = a + 0.0
    ok = np.isfinite(a) & np.isfinite(s) & (s > 0.0)
    if ok.any():
        q = 10.0 ** (np.floor(np.log10(s[ok])) - digits + 1)
        out[ok] = np.round(a[ok] / q) * q + 0.0
    return out


def truncate_printed(value: float, decimals: int) -> str:
    """Truncate toward zero to ``decimals`` places (the other way a text may shorten a number).

    Like :func:`round_printed`, from the float's shortest decimal representation, so
    ``0.1759`` → ``"0.175"`` at 3 decimals; negative zero prints as ``0.000``.
    """
    q = Decimal(1).scaleb(-decimals)
    with localcontext() as ctx:  # enough digits for any finite float (up to 1.8e308)
        ctx.prec = 330 + decimals
        text = str(Decimal(repr(float(value))).quantize(q, rounding=ROUND_DOWN))
    if text.startswith("-") and Decimal(text) == 0:
        text = text[1:]
    return text
