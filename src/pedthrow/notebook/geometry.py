"""A notebook's default geometry ranges against the presets a run computes.

Notebook 05's ranges ``grille_angle_deg`` (0:10) and ``launch_height_m`` (0.6:0.7) were chosen
for the paper's vehicle and pedestrian (OneBox, child6). A run that chooses another preset and
leaves such a range at its default computes a geometry that may contradict that preset (the
SUV's launch surface is at 76.6°, male50's cg at 0.959 m). :func:`default_range_conflicts`
finds each range left at its default, for a preset that is not the paper's, whose own value
lies outside it; :meth:`RangeConflict.warning` says so in one bold sentence, with the range,
the preset's value and how to give a range for the case. No range is made from the preset:
the paper publishes none, so the reader gives it.
"""

from __future__ import annotations

import math
from collections.abc import Mapping
from dataclasses import dataclass

from pedthrow.analysis.reconstruct import parse_distribution
from pedthrow.data import Preset
from pedthrow.notebook import params
from pedthrow.notebook.params import NotebookCase

__all__ = ["GEOMETRY_RANGES", "RangeConflict", "default_range_conflicts"]


@dataclass(frozen=True)
class _Geometry:
    preset: str  # the preset parameter: "vehicle" or "pedestrian"
    column: str  # the preset's column in data/vehicles.csv or data/pedestrians.csv
    what: str  # the column in words
    unit: str  # the unit of both the range and the column, as printed after a number
    model: str  # the reconstruction input the range sets
    to_model: float  # its unit to the model's (degrees to radians)


#: The range parameters checked, each with the preset column its default was chosen to hold.
GEOMETRY_RANGES = {
    "grille_angle_deg": _Geometry(
        "vehicle", "impact_angle_deg", "impact angle", "°", "impact_angle", math.pi / 180
    ),
    "launch_height_m": _Geometry(
        "pedestrian", "cg_height_m", "cg height", " m", "launch_height", 1.0
    ),
}


@dataclass(frozen=True)
class RangeConflict:
    """A range parameter left at its default whose range does not hold the preset's value."""

    parameter: str  # "grille_angle_deg"
    range_text: str  # the default as given: "0:10"
    low: float  # the range's support, in the parameter's unit
    high: float
    preset_parameter: str  # "vehicle"
    preset: str  # the run's preset: "SUV"
    paper_preset: str  # the preset the default was chosen for: "OneBox"
    column: str  # "impact_angle_deg"
    what: str  # "impact angle"
    value: float  # the preset's value, in the parameter's unit
    unit: str

    def warning(self) -> str:
        """One bold Markdown sentence, its period outside the bold (the ``make run`` summary
        quotes it whole, as a sentence of its own): the parameter, the range used, the preset's
        value and how to give a range."""
        return (
            f"**Warning: {self.parameter} is at its default {self.range_text}, chosen for the "
            f"paper's {self.paper_preset}, and the {self.preset} preset's {self.what} "
            f"{self.value:g}{self.unit} lies outside it: give a range for this case, "
            f"`-p {self.parameter} LOW:HIGH` around {self.value:g}**."
        )

    def short(self) -> str:
        """A figure's note: ``"default grille_angle_deg 0:10 leaves out the SUV's 76.6°"``."""
        return (
            f"default {self.parameter} {self.range_text} leaves out the {self.preset}'s "
            f"{self.value:g}{self.unit}"
        )


def default_range_conflicts(
    case: NotebookCase, presets: Mapping[str, Preset]
) -> list[RangeConflict]:
    """The geometry ranges of ``case`` (:data:`GEOMETRY_RANGES`) left at their defaults while
    their preset (``presets["vehicle"]``, ``presets["pedestrian"]``) is not the paper's and the
    preset's own value lies outside the range, in that order. A range set for the run, the
    paper's preset, or a preset that prints no value for the column is no conflict."""
    out = []
    given = {**params.defaults(case.notebook), **case.values}  # a parameter not passed: default
    for parameter, geometry in GEOMETRY_RANGES.items():
        kind = geometry.preset
        if parameter not in given or parameter in case.changed or kind not in case.changed:
            continue
        value = presets[kind].values.get(geometry.column)
        if value is None:
            continue
        text = str(given[parameter])
        dist = parse_distribution(text)
        if dist.kind == "normal":  # cut at mean ± 3 sd and at the input's physical range
            box = dist.scaled(geometry.to_model).box(geometry.model)
            low, high = (x / geometry.to_model for x in box)
        else:
            low, high = dist.box(geometry.model)  # the numbers given: no unit to convert
        if low <= value <= high:
            continue
        out.append(
            RangeConflict(
                parameter=parameter,
                range_text=text,
                low=low,
                high=high,
                preset_parameter=kind,
                preset=presets[kind].name,
                paper_preset=str(case.changed[kind][1]),
                column=geometry.column,
                what=geometry.what,
                value=float(value),
                unit=geometry.unit,
            )
        )
    return out
