"""Notebook parameters: read, parsed, type-checked and range-checked before a run.

Every notebook's parameters cell (tagged ``parameters``) holds one annotated literal a
line, ``name: type = value  # help``. Its values are the paper's own case, and the notebook's
own settings (:data:`SETTINGS`: samples, seeds, self-check values, titles, ...). This module

* reads those defaults from the notebook's jupytext source (:func:`defaults`);
* parses papermill's command-line options (``-p``, ``-r``, ``-y``, ``-f``) the way
  papermill does (:func:`parse_papermill_args`);
* checks names, types and values before anything runs (:func:`check`), so that
  ``python -m pedthrow.notebook.build run`` refuses a misspelt name, a wrong type or a value the
  package would reject with one line;
* resolves every preset parameter to its canonical name (:func:`canonical`: ``"suv"`` is
  ``"SUV"``, as :func:`pedthrow.data.vehicle` finds it), once, so that a lowercase or mixed-case
  preset finds the same published rows and is the same "paper's case";
* tells a notebook whether it runs the paper's own case (:func:`notebook_case`), so that
  checks against the paper are asserted only then, and builds the labels that say what was
  computed (:meth:`NotebookCase.subject`, :meth:`NotebookCase.tag`, :func:`case_label`), and
  which parameters a run gave that it does not apply (:attr:`NotebookCase.unused`).
"""

from __future__ import annotations

import ast
import math
from dataclasses import dataclass, field
from pathlib import Path

from pedthrow.model._validate import ParameterError
from pedthrow.model._validate import check as _range
from pedthrow.paths import NOTEBOOKS

__all__ = [
    "PRESET_PARAMETERS",
    "SELECTS_FROM",
    "SETTINGS",
    "MissingPresetValue",
    "NotebookCase",
    "NotebookParameterError",
    "canonical",
    "case_label",
    "case_of",
    "check",
    "defaults",
    "is_setting",
    "notebook_case",
    "parse_papermill_args",
    "require",
]

_INF = float("inf")


@dataclass(frozen=True)
class Parameter:
    """One line of a parameters cell."""

    name: str
    type: str  # "str", "float", "int", "bool" or "list"
    default: object
    help: str


def _source(stem: str | Path) -> Path:
    path = Path(stem)
    if path.suffix != ".py":
        path = path.with_suffix(".py") if path.parent != Path(".") else NOTEBOOKS / f"{path}.py"
    return path


def parameters(stem: str | Path) -> dict[str, Parameter]:
    """The parameters of notebook ``stem`` (a name like ``"01_single_suv_case"`` or a path),
    read from the tagged cell of its jupytext ``.py`` source, in order."""
    text = _source(stem).read_text(encoding="utf-8")
    marker = '# %% tags=["parameters"]'
    if marker not in text:
        return {}
    cell = text.split(marker, 1)[1].split("\n# %%", 1)[0]
    out = {}
    for line in cell.splitlines():
        if not line or not line[0].isalpha():
            continue
        node = ast.parse(line).body[0]
        if isinstance(node, ast.AnnAssign):
            name, kind = node.target.id, ast.unparse(node.annotation)
        else:
            name, kind = node.targets[0].id, None
        value = ast.literal_eval(node.value)
        kind = kind or type(value).__name__
        help_text = line.split("#", 1)[1].strip() if "#" in line else ""
        out[name] = Parameter(name, kind, value, help_text)
    return out


def defaults(stem: str | Path) -> dict[str, object]:
    """``{name: default}`` of notebook ``stem``'s parameters cell (the paper's case)."""
    return {name: p.default for name, p in parameters(stem).items()}


def _resolve(value: str):
    """A ``-p`` value as papermill types it: True/False/None, int, float, else str."""
    if value in ("True", "False"):
        return value == "True"
    if value == "None":
        return None
    for kind in (int, float):
        try:
            return kind(value)
        except ValueError:
            pass
    return value


def parse_papermill_args(args: list[str]) -> dict[str, object]:
    """The parameters papermill would inject for ``args`` (``-p NAME VALUE``,
    ``-r NAME VALUE``, ``-y YAML``, ``-f FILE``, and their long forms).

    Raises ValueError (one line) on anything else.
    """
    import yaml

    out: dict[str, object] = {}
    i = 0
    while i < len(args):
        opt = args[i]
        if opt in ("-p", "--parameters", "-r", "--parameters_raw"):
            if i + 2 >= len(args):
                raise ValueError(f"{opt} needs a NAME and a VALUE")
            name, value = args[i + 1], args[i + 2]
            out[name] = value if opt in ("-r", "--parameters_raw") else _resolve(value)
            i += 3
        elif opt in ("-y", "--parameters_yaml", "-f", "--parameters_file"):
            if i + 1 >= len(args):
                raise ValueError(f"{opt} needs a value")
            text = args[i + 1]
            if opt in ("-f", "--parameters_file"):
                text = Path(text).read_text(encoding="utf-8")
            try:
                loaded = yaml.safe_load(text)
            except yaml.YAMLError as exc:
                first = str(exc).splitlines()[0]
                raise ValueError(f"{opt} {text!r} is not valid YAML ({first})") from None
            if not isinstance(loaded, dict):
                raise ValueError(f"{opt} {text!r} must be a YAML mapping, e.g. 'speed_kmh: 30'")
            out.update(loaded)
            i += 2
        else:
            raise ValueError(
                f"unexpected {opt!r}: give parameters as -p NAME VALUE or -y 'NAME: [1, 2]'"
            )
    return out


# --- value checks, by parameter name ------------------------------------------------------


def _preset(kind: str):
    def fn(name, value):
        from pedthrow import data

        table = data.vehicles() if kind == "vehicle" else data.pedestrians()
        lookup = data.vehicle if kind == "vehicle" else data.pedestrian
        values = value if isinstance(value, list) else [value]
        if isinstance(value, list) and not value:
            raise ValueError(f"{name}=[] is empty; give at least one of: {', '.join(table)}")
        for v in values:
            try:
                lookup(v)
            except ValueError as exc:
                raise ValueError(f"{name}: {exc}") from None

    return fn


def _interval(lo, hi, lo_c=True, hi_c=True, unit=""):
    def fn(name, value):
        values = value if isinstance(value, list) else [value]
        if isinstance(value, list) and not value:
            raise ValueError(f"{name}=[] is empty; give at least one value")
        for v in values:
            _range(name, v, lo, hi, lower_closed=lo_c, upper_closed=hi_c, unit=unit)

    return fn


def _distribution(lo, hi, lo_c=True, hi_c=True, unit=""):
    def fn(name, value):
        from pedthrow.analysis.reconstruct import parse_distribution

        try:
            dist = parse_distribution(str(value))
        except ValueError as exc:
            raise ValueError(f"{name}={value!r}: {exc}") from None
        points = [dist.params[0]] if dist.kind == "normal" else [dist.params[0], dist.params[-1]]
        for v in points:
            _range(name, v, lo, hi, lower_closed=lo_c, upper_closed=hi_c, unit=unit)

    return fn


def _scan(name, value):
    if len(value) != 3:
        raise ValueError(f"{name}={value!r} needs three numbers: start, stop, step")
    start, stop, step = (float(v) for v in value)
    _range(name, start, 0.0, _INF, unit="s")
    _range(name, step, 0.0, _INF, lower_closed=False, unit="s")
    if not stop > start:
        raise ValueError(f"{name}={value!r}: stop must be greater than start")
    if (stop - start) / step > 100_000:
        raise ValueError(f"{name}={value!r}: more than 100000 steps; use a larger step")


_POSITIVE = _interval(0.0, _INF, False, False)
_NONNEG = _interval(0.0, _INF)
_ANGLE = _interval(0.0, 90.0, True, False, "deg")

#: The value check of every parameter name a notebook uses (a name used by two notebooks
#: means the same quantity in both; 05's inputs are distributions, hence ``_distribution``).
VALUE_CHECKS = {
    "vehicle": _preset("vehicle"),
    "selfcheck_vehicle": _preset("vehicle"),
    "pedestrian": _preset("pedestrian"),
    "pedestrians": _preset("pedestrian"),
    "speed_kmh": _interval(0.0, 300.0, False, True, "km/h"),
    "speeds_kmh": _interval(0.0, 300.0, False, True, "km/h"),
    "grille_angles_deg": _ANGLE,
    "bonnet_angle_deg": _ANGLE,
    "road_grade_deg": _interval(-30.0, 30.0, unit="deg"),  # throw's |φ| <= π/6
    "assumed_vehicle_decel_g": _interval(0.0, _INF, False, False, "g"),
    "assumed_contact_distance_m": _interval(0.0, _INF, unit="m"),
    "selfcheck_restitution": _interval(0.0, 1.0),
    "selfcheck_impulse_ratio": _NONNEG,
    "selfcheck_ground_drag": _POSITIVE,
    "reconstruction_contact_time_s": _interval(0.0, _INF, unit="s"),
    "scan_contact_times_s": _scan,
    "samples": _interval(1, 10_000_000),
    "seed": _interval(0, 2**63 - 1),
    "tolerance": _interval(0.0, 1.0, False, False),
}
# Names whose meaning depends on the notebook: a number in 06, a distribution in 05.
# (lower, upper, lower closed, upper closed, unit): the ranges of
# pedthrow.analysis.reconstruct.RANGES.
_SCALAR_OR_DISTRIBUTION = {
    "restitution": (0.0, 1.0, True, True, ""),
    "impulse_ratio": (0.0, _INF, True, False, ""),
    "ground_drag": (0.0, _INF, False, False, ""),
    "launch_height_m": (0.0, _INF, True, False, "m"),
    "grille_angle_deg": (0.0, 90.0, True, False, "deg"),
    "throw_distance_m": (0.0, _INF, False, False, "m"),
}

_TYPE_WORDS = {
    "str": "text",
    "float": "a number",
    "int": "a whole number",
    "bool": "True or False",
    "list": "a list (use -y 'NAME: [1, 2]')",
}


def _type_ok(kind: str, value, default) -> bool:
    if kind == "bool":
        return isinstance(value, bool)
    if kind == "int":
        return isinstance(value, int) and not isinstance(value, bool)
    if kind == "float":
        return isinstance(value, (int, float)) and not isinstance(value, bool)
    if kind == "list":
        if not isinstance(value, list):
            return False
        inner = {type(x).__name__ for x in default} if default else set()
        if inner <= {"float", "int"} and inner:
            return all(_type_ok("float", x, None) for x in value)
        if inner == {"str"}:
            return all(isinstance(x, str) for x in value)
        return True
    return isinstance(value, str)


def check(stem: str | Path, values: dict[str, object]) -> None:
    """Raise ValueError (one line, naming the parameter, its value and what is allowed) if
    ``values`` has a name notebook ``stem`` does not take, a value of the wrong type, or a
    value the package would reject."""
    known = parameters(stem)
    name_of = _source(stem).stem
    unknown = [n for n in values if n not in known]
    if unknown:
        raise ValueError(
            f"{name_of} has no parameter {', '.join(map(repr, unknown))}; "
            f"it takes: {', '.join(known)}"
        )
    for name, value in values.items():
        p = known[name]
        is_spec = name in _SCALAR_OR_DISTRIBUTION and p.type == "str"
        if is_spec and _type_ok("float", value, None):
            value = str(value)
        if not _type_ok(p.type, value, p.default):
            raise ValueError(
                f"{name}={value!r} has the wrong type: {name_of} expects "
                f"{_TYPE_WORDS.get(p.type, p.type)} (default {p.default!r})"
            )
        try:
            if is_spec:
                _distribution(*_SCALAR_OR_DISTRIBUTION[name])(name, value)
            elif name in _SCALAR_OR_DISTRIBUTION:
                _interval(*_SCALAR_OR_DISTRIBUTION[name])(name, value)
            elif name in VALUE_CHECKS:
                VALUE_CHECKS[name](name, value)
        except ParameterError as exc:
            raise ValueError(str(exc)) from None


#: Parameters that name presets, and the kind of preset each names.
PRESET_PARAMETERS = {
    "vehicle": "vehicle",
    "selfcheck_vehicle": "vehicle",
    "pedestrian": "pedestrian",
    "pedestrians": "pedestrian",
}


def canonical(name: str, value):
    """``value`` of parameter ``name`` with every preset spelt as in ``data/*.csv``.

    A preset is found ignoring case (:func:`pedthrow.data.vehicle`), so ``"suv"``, ``"Suv"``
    and ``"SUV"`` are the same preset; this gives its one spelling, ``"SUV"``, by which the
    published tables (``data/madymo_hamacher2012.csv``, ...) name it. Lists are resolved item
    by item; a parameter that names no preset, or a name no preset has, is returned unchanged
    (:func:`check` refuses the latter with one sentence).
    """
    from pedthrow import data

    kind = PRESET_PARAMETERS.get(name)
    if kind is None:
        return value
    lookup = data.vehicle if kind == "vehicle" else data.pedestrian

    def one(v):
        if not isinstance(v, str):
            return v
        try:
            return lookup(v).name
        except ValueError:
            return v

    return [one(v) for v in value] if isinstance(value, list) else one(value)


def _same(a, b) -> bool:
    if isinstance(a, list) and isinstance(b, list):
        return len(a) == len(b) and all(_same(x, y) for x, y in zip(a, b, strict=True))
    if isinstance(a, bool) or isinstance(b, bool):  # a bool is an int: compare as bools
        return isinstance(a, bool) and isinstance(b, bool) and a == b
    if isinstance(a, (int, float)) and isinstance(b, (int, float)):
        return math.isclose(a, b)
    return a == b


def _and(items) -> str:
    items = [str(i) for i in items]
    return items[0] if len(items) == 1 else ", ".join(items[:-1]) + " and " + items[-1]


def case_label(vehicle=None, pedestrian=None, speed_kmh=None) -> str:
    """What was computed, in words: ``"SUV, male50, 40 km/h"``.

    Each argument may be omitted (left out of the label), one value or a list
    (``["male50", "male95"]`` gives ``"male50 and male95"``; speeds ``"20, 30 and 40 km/h"``).
    Presets are given in their canonical spelling (:func:`canonical`).
    """
    parts = []
    for name, value in (("vehicle", vehicle), ("pedestrian", pedestrian)):
        if value is not None and value != []:
            value = canonical(name, value)
            parts.append(_and(value) if isinstance(value, list) else str(value))
    if speed_kmh is not None and speed_kmh != []:
        speeds = speed_kmh if isinstance(speed_kmh, list) else [speed_kmh]
        parts.append(_and(_show(float(v)) for v in speeds) + " km/h")
    return ", ".join(parts)


#: Notebook settings: parameters that choose how a notebook computes, draws or labels the
#: paper's case (sample counts, seeds, tolerances, self-check values, assumptions the paper does
#: not print, titles, output files), not the case itself. Their defaults are the notebook's,
#: not the paper's (the paper has no such setting), and are named "default" in the labels. A
#: name means the same in every notebook that has it.
SETTINGS = frozenset(
    {
        "figures_dir",
        "assert_against_paper",
        "samples",
        "calibration_samples",
        "seed",
        "tolerance",
        "hand_digits",
        "rubbing_ratio",
        "clipping_drag",
        "reference",
        "recalibrate",
        "figures",
        "claims",
        "notebook",
        "subject",
        "selfcheck_vehicle",
        "selfcheck_restitution",
        "selfcheck_impulse_ratio",
        "selfcheck_ground_drag",
        "assumed_vehicle_decel_g",
        "assumed_contact_distance_m",
        "frame_times_s",
        "runs_csv",
        "details_csv",
        "sensitivity_csv",
        "frames_csv",
        "convergence_csv",
        "calibration_csv",
        "planar_csv",
        "planar_details_csv",
        "pmhs_csv",
        "wood_csv",
    }
)
#: Notebooks that reproduce no case of the paper: every parameter is a notebook setting.
OWN_CASE_NOTEBOOKS = frozenset({"08_real_world"})
#: ``{file parameter: parameters that select rows of its default file}``: with a file other
#: than the default (a run table of one's own), these select nothing; the file is taken whole
#: (:func:`pedthrow.paper.section.analyse`).
SELECTS_FROM = {"results_csv": ("vehicle", "pedestrians", "speeds_kmh")}


def is_setting(stem: str, name: str) -> bool:
    """Whether parameter ``name`` of notebook ``stem`` is a notebook setting (:data:`SETTINGS`),
    not part of the paper's case."""
    return name in SETTINGS or _source(stem).stem in OWN_CASE_NOTEBOOKS


_ARTICLES = ("the ", "a ", "an ")


def _bare(words: str) -> str:
    """``words`` without a leading article: "the compact car" is "compact car"."""
    for article in _ARTICLES:
        if words.lower().startswith(article):
            return words[len(article) :]
    return words


@dataclass(frozen=True)
class NotebookCase:
    """What a notebook run computes, against the paper's case.

    Attributes
    ----------
    paper : bool
        True when every parameter has its default (the paper's case with the notebook's own
        settings): only then are the checks against the paper asserted.
    changed : dict
        ``{name: (value, default)}`` of the parameters that differ (the default of a
        parameter of the paper's case is the paper's value).
    values : dict
        ``{name: value}`` of every parameter checked, presets resolved to their canonical
        names (:func:`canonical`): what the notebook computes with.
    settings : frozenset
        The names of ``values`` that are notebook settings (:func:`is_setting`), not the paper's
        case.
    """

    notebook: str
    paper: bool
    changed: dict = field(default_factory=dict)
    values: dict = field(default_factory=dict)
    settings: frozenset = frozenset()

    def resolved(self, *names: str):
        """The resolved values of ``names`` (one value for one name, else a tuple):
        ``vehicle, pedestrian = run_case.resolved("vehicle", "pedestrian")``."""
        out = tuple(self.values[n] for n in names)
        return out[0] if len(out) == 1 else out

    @property
    def same_case(self) -> bool:
        """True when every parameter of the paper's case has the paper's value (notebook
        settings may differ): what is computed may be compared with the paper's printed
        results."""
        return all(n in self.settings for n in self.changed)

    @property
    def unused(self) -> dict:
        """``{name: file parameter}`` of the parameters that select nothing in this run: they
        select rows of a default file (:data:`SELECTS_FROM`) and the run gives another."""
        files = [f for f in SELECTS_FROM if f in self.changed and not _same_file(*self.changed[f])]
        if not files:
            return {}
        try:  # every such parameter of the notebook, given in this run or not
            known = set(parameters(self.notebook)) | set(self.values)
        except OSError:
            known = set(self.values)
        return {n: f for f in files for n in SELECTS_FROM[f] if n in known}

    def _change(self, name: str) -> str:
        value, default = self.changed[name]
        whose = "default" if name in self.settings else "the paper's"
        text = f"{name} = {_quoted(value)} ({whose} {_quoted(default)}"
        unused = [n for n, f in self.unused.items() if f == name]
        if unused:
            verb = "selects" if len(unused) == 1 else "select"
            text += f"; taken whole: {_and(unused)} {verb} rows of the paper's file only"
        if name in self.unused:
            text += f"; selects no rows of {self.unused[name]}"
        return text + ")"

    @property
    def changes(self) -> str:
        """The parameters that differ, comma-separated: ``name = value (the paper's value)``
        for the paper's case, ``name = value (default value)`` for a notebook setting, each
        saying when it is not applied (:attr:`unused`)."""
        return ", ".join(self._change(k) for k in self.changed)

    @property
    def note(self) -> str:
        """One sentence: empty for the default run, else which parameters differ."""
        if self.paper:
            return ""
        head = (
            "Not the paper's case"
            if not self.same_case
            else "Not the paper's case with the notebook's default settings"
        )
        return f"**{head}**: {self.changes}. The checks against the paper are shown, not asserted."

    def subject(self, paper: str, name: str = "vehicle", words: str = "subject") -> str:
        """What a section's figures are about, in words.

        ``paper`` is the paper's words for it (e.g. "the compact car"); a run that gives its own
        words in parameter ``words`` (the notebook's ``subject``) is named by them, and the
        paper's words are then that parameter's default. When parameter ``name`` has the
        paper's value, the paper's words are returned ("my van (the paper's compact car)" with
        the run's own); else the words name the preset computed and the paper's vehicle it is
        not: "the SUV preset, not the paper's compact car", or with the run's own words
        "my van (the SUV preset), not the paper's compact car".
        """
        own = None
        if words in self.changed:
            own, paper = self.changed[words]
        if name not in self.changed:  # the paper's vehicle, named by the run's words if any
            return paper if own is None else f"{own} (the paper's {_bare(paper)})"
        value = _show(self.changed[name][0])
        if own is None:
            computed = f"the {value} preset"
        elif value.lower() in own.lower():
            computed = own
        else:
            computed = f"{own} (the {value} preset)"
        return f"{computed}, not the paper's {_bare(paper)}"

    def tag(self, label: str, *names: str) -> str:
        """``label`` (a check's quantity, a legend entry) as it is for the paper's values of
        ``names``; if one of them differs, followed by what was computed and what the paper
        printed its value for: "e at 20 km/h (SUV, male50; the paper's: OneBox, child6)"."""
        differ = [n for n in names if n in self.changed]
        if not differ:
            return label
        computed = ", ".join(_show(self.values[n]) for n in names)
        paper = ", ".join(
            _show(self.changed[n][1] if n in self.changed else self.values[n]) for n in names
        )
        return f"{label} ({computed}; the paper's: {paper})"


def _show(v) -> str:
    if isinstance(v, float):
        return f"{v:g}"
    if isinstance(v, list):
        return "[" + ", ".join(_show(x) for x in v) + "]"
    return str(v)


def _same_file(a, b) -> bool:
    """Whether two file parameters name one file (from the project root, as notebooks read
    them)."""
    from pedthrow.paths import ROOT

    return (
        isinstance(a, str) and isinstance(b, str) and (ROOT / a).resolve() == (ROOT / b).resolve()
    )


def _quoted(v) -> str:
    """:func:`_show`, with text that has spaces in quotes: ``subject = "the OneBox"``."""
    shown = _show(v)
    return f'"{shown}"' if isinstance(v, str) and " " in shown else shown


def notebook_case(stem: str, **values) -> NotebookCase:
    """Check the physics parameters ``values`` of notebook ``stem`` (raising ValueError with
    one sentence if one is unknown, of the wrong type or out of range), resolve its presets to
    their canonical names (:func:`canonical`) and compare them with the paper's case, the
    notebook's defaults."""
    try:
        check(stem, values)
    except ValueError as exc:
        raise NotebookParameterError(str(exc)) from None
    values = {k: canonical(k, v) for k, v in values.items()}
    paper_values = {k: canonical(k, v) for k, v in defaults(stem).items()}
    changed = {k: (v, paper_values[k]) for k, v in values.items() if not _same(v, paper_values[k])}
    settings = frozenset(k for k in values if is_setting(stem, k))
    return NotebookCase(_source(stem).stem, not changed, changed, values, settings)


#: Parameters that say where outputs go or whether to assert, not what is computed.
NOT_PHYSICS = ("figures_dir", "assert_against_paper")


def case_of(stem: str, namespace: dict) -> NotebookCase:
    """:func:`notebook_case` for every parameter of notebook ``stem`` found in
    ``namespace`` (a notebook's ``globals()``), except those in :data:`NOT_PHYSICS`."""
    names = [n for n in parameters(stem) if n not in NOT_PHYSICS and n in namespace]
    return notebook_case(stem, **{n: namespace[n] for n in names})


class NotebookParameterError(ValueError):
    """A notebook parameter the package rejects (its message is the one sentence shown)."""


def require(preset, keys: tuple[str, ...] | list[str], kind: str, notebook: str = "") -> None:
    """Raise ValueError with one sentence if the preset lacks one of ``keys``.

    ``preset`` is a :class:`pedthrow.data.Preset`; ``kind`` is ``"vehicle"`` or
    ``"pedestrian"``. The sentence names the missing values, says that the paper does
    not print them, and lists the presets that have them all.
    """
    from pedthrow import data

    missing = [k for k in keys if preset.get(k) is None]
    if not missing:
        return
    table = data.vehicles() if kind == "vehicle" else data.pedestrians()
    complete = [n for n, p in table.items() if all(p.get(k) is not None for k in keys)]
    where = "notebook " + notebook + " needs" if notebook else "this needs"
    raise MissingPresetValue(
        f"{kind} {preset.name!r} has no {', '.join(missing)} in data/{kind}s.csv (the paper "
        f"does not print it; see data/README.md to add it), which {where}; presets with these "
        f"values: {', '.join(complete)}"
    )


class MissingPresetValue(ValueError):
    """A preset lacks a value the computation needs (the paper does not print it)."""


# --- the "Try it" prompts --------------------------------------------------------------------

_NUMBER = r"[-+]?(?:\d+\.?\d*|\.\d+)(?:[eE][-+]?\d+)?"


def _literal(text: str):
    text = text.strip().strip("`").strip()
    try:
        return ast.literal_eval(text)
    except (ValueError, SyntaxError):
        return text


def try_it_prompts(stem: str | Path) -> list[dict[str, object]]:
    """The parameter sets the "Try it" bullets of notebook ``stem`` name, one dict a bullet.

    A bullet names a parameter as ``name = value`` in backticks, as "`name` to VALUE"
    (VALUE a number or in backticks), or as ``-p name value``; only the notebook's own
    parameter names count, so a bullet about a slider or a CLI command gives nothing and
    is left out.
    """
    import re

    known = parameters(stem)
    text = _source(stem).read_text(encoding="utf-8")
    if "## Try it" not in text:
        return []
    section = text.split("## Try it", 1)[1].split("\n# %%", 1)[0]
    lines = [ln[2:] if ln.startswith("# ") else ln.lstrip("#") for ln in section.splitlines()]
    bullets, current = [], None
    for ln in lines:
        if ln.startswith("* "):
            current = [ln[2:]]
            bullets.append(current)
        elif current is not None and ln.startswith("  "):
            current.append(ln.strip())
        else:
            current = None
    out = []
    for words in bullets:
        bullet = " ".join(words)
        found: dict[str, object] = {}
        for name, value in re.findall(r"`(\w+)\s*=\s*([^`]+)`", bullet):
            found.setdefault(name, _literal(value))
        for name, value in re.findall(rf"`(\w+)`\s+to\s+(`[^`]+`|{_NUMBER})", bullet):
            found.setdefault(name, _literal(value))
        for name, value in re.findall(r"-p (\w+) ([^\s'`]+)", bullet):
            found.setdefault(name, _resolve(value))
        found = {k: v for k, v in found.items() if k in known}
        if found:
            out.append(found)
    return out
