"""Build the pedthrow book (Sphinx + myst-nb) into an output folder: ``make docs``.

The book's sources live in three places of the checkout: the pages and ``conf.py`` in
``docs/``, the executed notebooks in ``notebooks/*.ipynb`` and the figures in ``figures/``.
Sphinx reads one source folder, so this script first stages them side by side in a folder
of its own (``build/docs-src`` by default; nothing in the checkout is written), together
with MathJax 2 from the ``jupyter-server-mathjax`` package (served from the book itself, so
the equations typeset offline), then runs ``sphinx-build``. The notebooks are rendered as
stored: myst-nb never executes them (``nb_execution_mode = "off"``); ``make all`` does.

Staged files keep their modification times, so a second build into the same folder only
re-reads what changed.

Usage: ``python docs/make_book.py --out build/docs [--stage build/docs-src] [--strict]``
"""

from __future__ import annotations

import argparse
import shutil
import sys
from importlib.util import find_spec
from pathlib import Path

DOCS = Path(__file__).resolve().parent
ROOT = DOCS.parent
NOTEBOOKS = ROOT / "notebooks"
FIGURES = ROOT / "figures"
# Files of docs/ that are not part of the book's sources.
NOT_STAGED = {"make_book.py", "__pycache__"}


def _sync(src: Path, dst: Path, names: list[str]) -> None:
    """Copy ``names`` from ``src`` into ``dst`` (times kept) and remove anything else there."""
    dst.mkdir(parents=True, exist_ok=True)
    for stale in dst.iterdir():
        if stale.name not in names:
            shutil.rmtree(stale) if stale.is_dir() else stale.unlink()
    for name in names:
        s, d = src / name, dst / name
        if s.is_dir():
            shutil.copytree(s, d, dirs_exist_ok=True, copy_function=shutil.copy2)
        elif not d.exists() or d.stat().st_mtime_ns != s.stat().st_mtime_ns:
            shutil.copy2(s, d)


def stage(dest: Path) -> Path:
    """Stage the book's sources in ``dest``: docs/, the notebooks, the figures and MathJax."""
    dest.mkdir(parents=True, exist_ok=True)
    pages = sorted(p.name for p in DOCS.iterdir() if p.name not in NOT_STAGED)
    keep = {*pages, "notebooks", "figures", "_mathjax", "_generated", "api"}
    for stale in dest.iterdir():  # a page removed from docs/ leaves the book too
        if stale.name not in keep:
            shutil.rmtree(stale) if stale.is_dir() else stale.unlink()
    for name in pages:
        s, d = DOCS / name, dest / name
        if s.is_dir():
            _sync(s, d, sorted(p.name for p in s.iterdir() if p.name not in NOT_STAGED))
        elif not d.exists() or d.stat().st_mtime_ns != s.stat().st_mtime_ns:
            shutil.copy2(s, d)
    notebooks = sorted(p.name for p in NOTEBOOKS.glob("[0-9][0-9]_*.ipynb"))
    if not notebooks:
        raise SystemExit(f"no executed notebooks in {NOTEBOOKS} (make all writes them)")
    _sync(NOTEBOOKS, dest / "notebooks", notebooks)
    _sync(FIGURES, dest / "figures", sorted(p.name for p in FIGURES.glob("*.png")))
    # MathJax 2.7 as jupyter-server-mathjax ships it; conf.py puts _mathjax on
    # html_static_path, so the book serves it from _static/mathjax/.
    # found without importing the package (its import starts jupyter_server's: seconds)
    mathjax = Path(find_spec("jupyter_server_mathjax").submodule_search_locations[0]) / "static"
    if not (dest / "_mathjax" / "mathjax" / "MathJax.js").exists():
        shutil.copytree(mathjax, dest / "_mathjax" / "mathjax", dirs_exist_ok=True)
    # autosummary writes api/MODULE.rst into the staging folder and leaves a page it wrote
    # alone while its text is the same; a module that no longer exists loses its page.
    for page in (dest / "api").glob("*.rst") if (dest / "api").is_dir() else ():
        try:
            gone = find_spec(page.stem) is None
        except ModuleNotFoundError:
            gone = True
        if gone:
            page.unlink()
    generate(dest / "_generated")
    return dest


# Mutation runs whose results are committed (benchmarks/results/), oldest first, and the
# functions whose code changed between them (their earlier verdicts do not count). The names
# are mutmut's at the time of the runs, before the package was split into layers.
MUTATION_RUNS = ("mutate_run1_55d7f28.txt.gz", "mutate_run2_76c88ec.txt.gz")
MUTATION_VOID = tuple(
    f"pedthrow.{f}__mutmut_*"
    for f in (
        "reconstruct.x_reconstruct",
        "reconstruct.x_speed_bounds",
        "fit.x__closed_form_arrays",
        "throw.x_trajectory",
        "throw.x_vehicle_path",
        "fit.x_round_trip",
        "fit.x_restitution_series",
        "reconstruct.x__as_distribution",
    )
)


def _function(mutmut_name: str) -> str:
    """``pedthrow.fit.fit_table`` for mutmut's ``pedthrow.fit.x_fit_table``; a method
    ``pedthrow.reconstruct.xǁDistributionǁcheck`` is ``pedthrow.reconstruct.Distribution.check``."""
    if ".xǁ" in mutmut_name:
        module, rest = mutmut_name.split(".xǁ", 1)
        return f"{module}.{rest.replace('ǁ', '.')}"
    module, rest = mutmut_name.split(".x_", 1)
    return f"{module}.{rest}"


def _write(path: Path, text: str) -> None:
    """Write ``text`` unless the file already holds it (its time then stays, and Sphinx
    does not re-read the pages that include it)."""
    if not path.exists() or path.read_text(encoding="utf-8") != text:
        path.write_text(text, encoding="utf-8")


def _command(argv: list[str]) -> str:
    """``pedthrow ARGV`` run in this process: the command line, its output and exit status."""
    import contextlib
    import io

    from pedthrow.cli import main as pedthrow

    out, err = io.StringIO(), io.StringIO()
    with contextlib.redirect_stdout(out), contextlib.redirect_stderr(err):
        status = pedthrow(argv)
    shown = " ".join(a if " " not in a else repr(a) for a in argv)
    text = f"$ pedthrow {shown}\n{out.getvalue()}{err.getvalue()}"
    return text.rstrip("\n") + (f"\n$ echo $?\n{status}\n" if status else "\n")


def _importlinter_contract(pyproject: Path) -> str:
    """The ``[tool.importlinter]`` tables of ``pyproject``, with the comment above them."""
    lines = pyproject.read_text(encoding="utf-8").splitlines()
    start = next(i for i, line in enumerate(lines) if line.strip() == "[tool.importlinter]")
    while start > 0 and lines[start - 1].startswith("#"):
        start -= 1
    end = start
    for i in range(start, len(lines)):
        line = lines[i].strip()
        if line.startswith("[") and "importlinter" not in line:
            break
        end = i + 1
    block = lines[start:end]
    while block and (not block[-1].strip() or block[-1].startswith("#")):
        block.pop()  # the comment that introduces the next table
    return "\n".join(block) + "\n"


def generate(dest: Path) -> None:
    """What the pages include that code computes at build time, from the checkout's files:
    the reproduction status (the notebooks' saved checks), the mutation-testing table (the
    committed mutmut results) and the outputs of a few ``pedthrow`` commands."""
    import gzip
    import runpy
    from collections import Counter

    from pedthrow.notebook.build import status_markdown

    dest.mkdir(parents=True, exist_ok=True)
    status = status_markdown(FIGURES / "checks")
    summary, _, details = status.partition("\n\nReproduced under")
    if not details:
        summary, _, details = status.partition("\n\nWhat differs")
        details = "What differs" + details if details else ""
    else:
        details = "Reproduced under" + details
    # The summary is included by index.md, at the root; the details by conventions.md.
    _write(dest / "status_summary.md", summary.strip() + "\n")
    _write(
        dest / "status_details.md",
        details.strip() + "\n",
    )

    mutation = runpy.run_path(str(ROOT / "benchmarks" / "mutation_summary.py"))
    runs = []
    for name in MUTATION_RUNS:
        with gzip.open(ROOT / "benchmarks" / "results" / name, "rt", encoding="utf-8") as fh:
            runs.append(mutation["verdicts"](fh))
    modules, functions = mutation["summarise"](mutation["overlay"](runs, MUTATION_VOID))
    statuses = ["killed", "survived", "no tests", "not checked", "timeout"]
    rows = [
        "| module (at the time of the runs) | mutants | kill rate | " + " | ".join(statuses) + " |",
        "|---|" + "---:|" * (len(statuses) + 2),
    ]
    total: Counter = Counter()

    def kill_rate(c: Counter) -> float:
        return c["killed"] / max(1, c["killed"] + c["survived"])

    for module in sorted(modules, key=lambda m: -kill_rate(modules[m])):
        c = modules[module]
        total.update(c)
        rows.append(
            f"| `{module}` | {sum(c.values()):,} | {mutation['rate'](c)} | "
            + " | ".join(f"{c[s]:,}" for s in statuses)
            + " |"
        )
    rows.append(
        f"| **all** | **{sum(total.values()):,}** | **{mutation['rate'](total)}** | "
        + " | ".join(f"**{total[s]:,}**" for s in statuses)
        + " |"
    )
    ranked = sorted(functions.items(), key=lambda kv: (-kv[1]["survived"], kv[0]))[:10]
    rows += [
        "",
        "The ten functions with the most survivors:",
        "",
        "| function (at the time of the runs) | survived | mutants |",
        "|---|---:|---:|",
        *(f"| `{_function(n)}` | {c['survived']:,} | {sum(c.values()):,} |" for n, c in ranked),
    ]
    _write(dest / "mutation.md", "\n".join(rows) + "\n")

    _write(dest / "importlinter.toml", _importlinter_contract(ROOT / "pyproject.toml"))

    commands = {
        "presets.txt": ["presets"],
        "case_sheet_a.txt": ["case", "--sheet", "A"],
        "toor.txt": ["toor", "--throw-distance", "18.76"],
        "missing.txt": ["case", "--vehicle", "SUV", "--speed-kmh", "40"],
        "bad_value.txt": ["case", "--sheet", "A", "--restitution", "1.5"],
    }
    for name, argv in commands.items():
        _write(dest / name, _command(argv))
    return None


def build(out: Path, stage_dir: Path | None = None, strict: bool = False, quiet: bool = True):
    """Stage the sources and run sphinx-build (html) into ``out``; returns its exit status."""
    from sphinx.cmd.build import build_main

    out = Path(out).resolve()
    src = stage(Path(stage_dir).resolve() if stage_dir else out.parent / f"{out.name}-src")
    args = ["-b", "html", "-d", str(out / ".doctrees"), "-j", "auto"]
    if strict:
        args += ["-W", "--keep-going"]
    if quiet:
        args.append("-q")
    return build_main([*args, str(src), str(out)])


def main(argv: list[str] | None = None) -> int:
    p = argparse.ArgumentParser(
        prog="python docs/make_book.py", description=__doc__.splitlines()[0]
    )
    p.add_argument("--out", type=Path, default=ROOT / "build" / "docs", help="output folder")
    p.add_argument("--stage", type=Path, help="staging folder (default: OUT-src beside OUT)")
    p.add_argument("--strict", action="store_true", help="turn Sphinx warnings into errors")
    p.add_argument("--verbose", action="store_true", help="Sphinx's progress output")
    a = p.parse_args(argv)
    status = build(a.out, a.stage, strict=a.strict, quiet=not a.verbose)
    if status == 0:
        print(f"the book: {(a.out / 'index.html').resolve()}")
    return status


if __name__ == "__main__":
    sys.exit(main())
