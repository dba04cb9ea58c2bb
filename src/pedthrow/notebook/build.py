"""Build helpers behind ``make all``, ``make run`` and ``make sync`` (not physics).

``python -m pedthrow.notebook.build execute notebooks/01_single_suv_case``
    Convert the jupytext ``.py`` to a notebook, execute it headless with papermill
    (explicit kernel and timeout), strip volatile metadata (timestamps, durations)
    and write it back as the committed ``.ipynb`` (or into ``--out``). Several notebooks
    with ``--jobs N`` (``make all``): N at a time, in the order given, from one process.
``python -m pedthrow.notebook.build run 01 -- -p speed_kmh 30``
    Execute a notebook with other parameters into its own folder ``build/run/NAME/``
    (notebook, figures, checks, an HTML page) and print a summary; committed files are not
    touched. ``make run`` passes ``NB`` and ``PARAMS`` through the environment
    (``PEDTHROW_NB``, ``PEDTHROW_PARAMS``, split like a shell's words by :mod:`shlex`, never
    run by a shell).
``python -m pedthrow.notebook.build check-sync notebooks/01_single_suv_case ...``
    Exit 1 if a ``.py``/``.ipynb`` pair holds different cells.

The kernels run over local IPC sockets (not TCP) and are shut down by request, not
interrupted first, so a successful build prints no kernel warnings.
"""

from __future__ import annotations

import argparse
import os
import re
import shlex
import sys
import tempfile
import time
from pathlib import Path

from pedthrow.paths import BUILD, FIGURES, NOTEBOOKS, ROOT

__all__ = [
    "check_sync",
    "clean",
    "execute",
    "execute_all",
    "pair_differences",
    "papermill_options",
    "resolve_notebook",
    "run",
    "run_name",
]

# Notebook-level metadata kept; everything else papermill or nbclient adds per run is dropped.
_KEEP_NB_METADATA = ("kernelspec", "language_info", "jupytext")


def _read_py(py: Path):
    import jupytext

    return jupytext.read(py, fmt="py:percent")


def _to_ipynb(py: Path, kernel: str):
    nb = _read_py(py)
    nb.metadata["kernelspec"] = {
        "name": kernel,
        "display_name": "pedthrow (Python 3.11)",
        "language": "python",
    }
    nb.metadata.setdefault("jupytext", {})["formats"] = "ipynb,py:percent"
    for i, cell in enumerate(nb.cells):
        cell["id"] = f"cell-{i:03d}"  # stable ids: jupytext would draw random ones
    return nb


def clean(nb):
    """Drop per-run metadata (timestamps, durations, papermill bookkeeping) in place."""
    nb.metadata = {k: v for k, v in nb.metadata.items() if k in _KEEP_NB_METADATA}
    nb.metadata.get("jupytext", {}).pop("text_representation", None)
    for cell in nb.cells:
        for key in ("papermill", "execution", "ExecuteTime", "collapsed", "scrolled"):
            cell.metadata.pop(key, None)
        for output in cell.get("outputs", []):
            # A widget's view carries a random model id; its text/plain repr stays.
            output.get("data", {}).pop("application/vnd.jupyter.widget-view+json", None)
    return nb


def _kernel_manager_class(cwd: Path | None = None, stderr=None):
    """A kernel manager that talks to its kernel over IPC sockets and, at shutdown, does not
    interrupt a kernel that has finished every cell; its kernel starts in ``cwd`` and writes
    what it logs to the file ``stderr`` (default: this process's), so that two notebooks can
    run side by side in one process (papermill's own ``cwd`` changes the process's folder).

    jupyter_client's shutdown sends SIGINT before the shutdown request; an idle ipykernel
    then logs ``[IPKernelApp] ERROR | KeyboardInterrupt`` although nothing failed. A cell that
    times out is still interrupted (nbclient interrupts it explicitly, not through shutdown),
    and a kernel that does not stop after the request is killed as before.
    """
    import uuid

    from jupyter_client.manager import AsyncKernelManager
    from jupyter_core.paths import jupyter_runtime_dir
    from traitlets import default

    class QuietKernelManager(AsyncKernelManager):
        @default("ip")
        def _unique_ipc_path(self) -> str:
            # jupyter_client's default IPC path is "kernel-ipc" in the working folder, shared
            # by kernels started side by side there (make all, the notebook-run tests): each
            # kernel gets its own sockets in the private runtime folder instead (removed at
            # shutdown with the connection file).
            if self.transport != "ipc":
                return super()._ip_default()
            runtime = Path(jupyter_runtime_dir())
            runtime.mkdir(mode=0o700, parents=True, exist_ok=True)
            return str(runtime / f"pedthrow-{uuid.uuid4().hex}-ipc")

        async def _async_interrupt_kernel(self) -> None:
            if self.shutting_down:
                return
            await super()._async_interrupt_kernel()

        async def _async_launch_kernel(self, kernel_cmd, **kw) -> None:
            if cwd is not None:
                kw["cwd"] = str(cwd)
            if stderr is not None:
                kw["stderr"] = stderr
            await super()._async_launch_kernel(kernel_cmd, **kw)

    return QuietKernelManager


def papermill_options(cwd: Path | None = None, stderr=None) -> dict:
    """Keyword arguments for ``papermill.execute_notebook`` that keep the kernel quiet: IPC
    transport (ipykernel warns "Kernel is running over TCP without encryption" on TCP) and
    :func:`_kernel_manager_class` (kernel in ``cwd``, its log to ``stderr``). Errors in cells
    are reported by papermill as before."""
    from traitlets.config import Config

    config = Config()
    config.KernelManager.transport = "ipc"
    config.AsyncKernelManager.transport = "ipc"
    return {"config": config, "kernel_manager_class": _kernel_manager_class(cwd, stderr)}


def _shown_path(path: Path) -> str:
    return str(path.relative_to(ROOT) if path.is_relative_to(ROOT) else path)


def execute(stem: Path, kernel: str, timeout: int, out_dir: Path | None = None) -> Path:
    """Execute ``stem.py`` with papermill and write the cleaned ``stem.ipynb`` (beside it, or
    into ``out_dir``). Says what it does: a line when it starts, one when it is done."""
    import nbformat
    import papermill

    py = stem.with_suffix(".py")
    out = stem.with_suffix(".ipynb") if out_dir is None else Path(out_dir) / f"{stem.name}.ipynb"
    nb = _to_ipynb(py, kernel)
    code_cells = sum(c.cell_type == "code" for c in nb.cells)
    print(f"executing {_shown_path(py)} ({code_cells} code cells, kernel {kernel})", flush=True)
    start = time.perf_counter()
    with tempfile.TemporaryDirectory() as tmp:
        src, dst = Path(tmp) / "in.ipynb", Path(tmp) / "out.ipynb"
        nbformat.write(nb, src)
        papermill.execute_notebook(
            str(src),
            str(dst),
            kernel_name=kernel,
            execution_timeout=timeout,
            progress_bar=False,
            request_save_on_cell_execute=False,
            **papermill_options(cwd=py.parent),
        )
        done = clean(nbformat.read(dst, as_version=4))
    out.parent.mkdir(parents=True, exist_ok=True)
    nbformat.write(done, out)
    print(f"executed {_shown_path(out)} in {time.perf_counter() - start:.0f} s", flush=True)
    return out


def _execute_or_say(stem: Path, kernel: str, timeout: int, out_dir: Path | None) -> str | None:
    """:func:`execute`, returning what went wrong as one text instead of raising it (an
    exception raised in a worker process may not survive the way back to its parent)."""
    try:
        execute(stem, kernel, timeout, out_dir)
    except Exception as exc:  # reported by name; then make all exits 1
        return f"{type(exc).__name__}: {exc}"
    return None


def execute_all(
    stems: list[Path], kernel: str, timeout: int, out_dir: Path | None = None, jobs: int = 1
) -> int:
    """:func:`execute` every notebook of ``stems``, ``jobs`` at a time, started in the order
    given; returns 0, or 1 when any failed (each named on stderr with what went wrong). Like
    ``make``, after a failure no more notebooks are started, and those running are finished.

    One process drives every notebook: papermill and nbformat are imported here once, and on
    Linux the worker processes are forked from it, so they start with both imported (a
    papermill process of its own per notebook spends about a second importing them, mostly
    in jsonschema's format checkers). Each notebook still runs in a kernel of its own.
    """
    if jobs < 1:
        raise ValueError(f"jobs={jobs} is outside the allowed range [1, inf)")
    if jobs == 1 or len(stems) < 2:
        results = []
        for s in stems:
            results.append((s, _execute_or_say(s, kernel, timeout, out_dir)))
            if results[-1][1] is not None:  # like make: stop at the first failure
                break
    else:
        import multiprocessing
        from concurrent.futures import FIRST_COMPLETED, ProcessPoolExecutor, wait

        import nbformat  # noqa: F401 - imported before the workers are forked
        import papermill  # noqa: F401

        context = multiprocessing.get_context("fork" if sys.platform == "linux" else None)
        waiting, running, results = list(stems), {}, []
        with ProcessPoolExecutor(max_workers=jobs, mp_context=context) as pool:
            while waiting or running:
                # like make: after a failure no more are started; those running are finished
                while waiting and len(running) < jobs and all(w is None for _, w in results):
                    stem = waiting.pop(0)
                    running[pool.submit(_execute_or_say, stem, kernel, timeout, out_dir)] = stem
                if not running:
                    break
                done, _ = wait(running, return_when=FIRST_COMPLETED)
                results += [(running.pop(f), f.result()) for f in done]
    failed = [(s, why) for s, why in results if why is not None]
    for s, why in failed:
        print(f"error: {_shown_path(s.with_suffix('.py'))} failed: {why}", file=sys.stderr)
    return 1 if failed else 0


def pair_differences(stem: Path) -> list[str]:
    """Differences between the cells of ``stem.py`` and ``stem.ipynb`` (empty if in sync)."""
    import nbformat

    py_nb = _read_py(stem.with_suffix(".py"))
    ipynb = stem.with_suffix(".ipynb")
    if not ipynb.exists():
        return [f"{ipynb.name} is missing"]
    ip_nb = nbformat.read(ipynb, as_version=4)
    a = [(c.cell_type, c.source.strip(), tuple(c.metadata.get("tags", ()))) for c in py_nb.cells]
    b = [(c.cell_type, c.source.strip(), tuple(c.metadata.get("tags", ()))) for c in ip_nb.cells]
    if len(a) != len(b):
        return [f"{stem.name}: {len(a)} cells in .py, {len(b)} in .ipynb"]
    return [
        f"{stem.name}: cell {i} differs"
        for i, (x, y) in enumerate(zip(a, b, strict=True))
        if x != y
    ]


def check_sync(stems: list[Path]) -> int:
    problems = [p for s in stems for p in pair_differences(s)]
    for p in problems:
        print(p, file=sys.stderr)
    if problems:
        print("out of sync: run 'make all' (the .py files are the source)", file=sys.stderr)
        return 1
    print(f"{len(stems)} notebook pairs in sync")
    return 0


def resolve_notebook(number: str) -> Path:
    """The notebook source that ``NB`` names: ``1``, ``01``, ``01_single_suv_case`` or
    ``01_single_suv_case.py`` / ``.ipynb`` (optionally with ``notebooks/``).

    Raises ValueError (one line, listing the notebooks) if none or several match.
    """
    sources = sorted(NOTEBOOKS.glob("[0-9][0-9]_*.py"))
    text = Path(str(number).strip()).name
    for suffix in (".py", ".ipynb"):
        text = text.removesuffix(suffix)
    if text.isdigit():
        text = f"{int(text):02d}"
    matches = [p for p in sources if p.stem == text or p.stem.split("_", 1)[0] == text]
    if len(matches) != 1:
        listing = ", ".join(p.stem for p in sources)
        raise ValueError(f"no notebook {number!r}; give NB as a number or a name: {listing}")
    return matches[0]


_RUN_NAME = re.compile(r"[A-Za-z0-9][A-Za-z0-9._=+,-]{0,99}")
_RUN_MARK = ".pedthrow-run"  # in every folder a run writes, so that a rerun may replace it


def run_name(stem: str, values: dict) -> str:
    """The folder name of a run: the notebook's number and the parameters it sets, e.g.
    ``01_speed_kmh=30`` (characters other than letters, digits and ``._=+,-`` become ``_``;
    long names are cut and given a hash of the whole, so two parameter sets never share one;
    "run" when nothing is left, e.g. a stem starting with ``..`` and no parameter)."""
    import hashlib

    from pedthrow.notebook.params import _show

    text = "_".join([stem[:2], *(f"{k}={_show(v)}" for k, v in values.items())])
    name = re.sub(r"[^A-Za-z0-9._=+,-]+", "_", text).strip("._") or "run"
    if len(name) > 60:
        name = f"{name[:51]}-{hashlib.sha256(text.encode()).hexdigest()[:8]}"
    return name


def _headlines(nb, limit: int = 8, width: int = 220) -> list[str]:
    """The notebook's stated results: each sentence of its Markdown outputs that puts something
    in bold, without the markup, in order (the "not the paper's case" note is said apart)."""
    found = []
    for cell in nb.cells:
        for output in cell.get("outputs", []):
            text = str(output.get("data", {}).get("text/markdown", ""))
            for sentence in re.split(r"(?<=[.!?])\s+(?=[A-Z*`])", text):
                if "**" not in sentence or sentence.startswith("**Not the paper's case"):
                    continue
                line = " ".join(sentence.replace("**", "").replace("`", "").split())
                if len(line) > width:
                    line = line[: width - 1].rstrip() + "…"
                if line and line not in found:
                    found.append(line)
    return found[:limit]


def _run_page(nb, page: Path) -> Path:
    """``page``: the executed notebook as one HTML file (figures embedded; MathJax from a copy
    shared by the runs beside it, so equations render offline)."""
    import shutil
    from importlib.resources import files

    from nbconvert import HTMLExporter

    mathjax = page.parent.parent / "mathjax"
    if not (mathjax / "MathJax.js").exists():
        shutil.copytree(files("jupyter_server_mathjax") / "static", mathjax, dirs_exist_ok=True)
    exporter = HTMLExporter(
        template_name="lab",
        mathjax_url="../mathjax/MathJax.js?config=TeX-AMS-MML_HTMLorMML-full,Safe",
    )
    body, _ = exporter.from_notebook_node(nb)
    body = body.replace(
        '<script src="../mathjax/MathJax.js',
        MATHJAX_CONFIG + '<script src="../mathjax/MathJax.js',
        1,
    )
    page.write_text(body.replace("</head>", PAGE_CSS + "</head>", 1), encoding="utf-8")
    return page


def _prepare(out_dir: Path) -> None:
    """Empty ``out_dir`` if an earlier run wrote it (it holds the run mark); refuse a folder
    that a run did not write, so nothing a user owns is removed."""
    import shutil

    if out_dir.exists() or out_dir.is_symlink():
        if out_dir.is_symlink() or not out_dir.is_dir():
            raise ValueError(f"{out_dir} exists and is not a folder a run wrote; choose another")
        if any(out_dir.iterdir()):
            if not (out_dir / _RUN_MARK).is_file():
                raise ValueError(
                    f"{out_dir} is not empty and was not written by a run; choose another folder"
                )
            shutil.rmtree(out_dir)
    (out_dir / "figures").mkdir(parents=True, exist_ok=True)
    (out_dir / _RUN_MARK).write_text("written by python -m pedthrow.notebook.build run\n")


def run(
    number: str,
    kernel: str,
    timeout: int,
    params: list[str],
    out_dir: Path | None = None,
    *,
    name: str | None = None,
    page: bool = True,
    out=None,
    err=None,
) -> int:
    """Run notebook ``number`` with papermill parameters into its own folder.

    The folder is ``out_dir`` if given, else ``build/run/NAME/`` with ``NAME`` from ``name`` or
    :func:`run_name`. It receives the executed notebook, its figures and checks table
    (``figures/``), the kernel's log and, with ``page``, an HTML page of the run; a folder an
    earlier run wrote is emptied first, any other is refused. The parameters are checked first
    (:func:`pedthrow.notebook.params.check`): an unknown name, a wrong type, a value the
    package rejects or ``figures_dir`` (the run chooses it) exits 2 with one line on stderr,
    before any kernel starts. A notebook that stops exits 1 with its one-sentence reason. On
    success a summary is printed: the parameters that differ from the paper's case, the
    notebook's stated results, the figures, the page. ``out`` and ``err`` are the streams
    written to (default ``sys.stdout``, ``sys.stderr``); nothing else is process-wide, so runs
    may go side by side in threads.
    """
    out = sys.stdout if out is None else out
    err = sys.stderr if err is None else err
    import nbformat
    import papermill
    from papermill.exceptions import PapermillExecutionError

    from pedthrow.notebook import params as nbparams

    try:
        py = resolve_notebook(number)
        values = nbparams.parse_papermill_args(params)
        if "figures_dir" in values:
            raise ValueError(
                "figures_dir is chosen by the run (its folder's figures/); "
                "name the run folder with NAME=... instead"
            )
        nbparams.check(py.stem, values)
        if name is not None and not _RUN_NAME.fullmatch(name):
            raise ValueError(
                f"run name {name!r}: use up to 100 letters, digits and ._=+,- "
                "(starting with a letter or digit)"
            )
        out_dir = (
            Path(out_dir)
            if out_dir is not None
            else BUILD / "run" / (name or run_name(py.stem, values))
        )
        _prepare(out_dir)
    except (ValueError, OSError) as exc:
        print(f"error: {exc}", file=err)
        return 2
    fig_dir = out_dir / "figures"
    src, dst = out_dir / f"{py.stem}.input.ipynb", out_dir / f"{py.stem}.ipynb"
    nbformat.write(_to_ipynb(py, kernel), src)
    # What the kernel logs goes to a log file, so that a refusal is one line.
    log = out_dir / "kernel.log"
    tty = getattr(err, "isatty", lambda: False)()
    bar = {"file": err, "desc": py.stem[:2], "unit": "cell"} if tty else False
    print(f"running {py.stem} into {_shown_path(out_dir)}/", file=out, flush=True)
    try:
        with open(log, "w", encoding="utf-8") as fh:
            papermill.execute_notebook(
                str(src),
                str(dst),
                parameters={"figures_dir": str(fig_dir), **values},
                kernel_name=kernel,
                execution_timeout=timeout,
                progress_bar=bar,
                **papermill_options(cwd=py.parent, stderr=fh),
            )
    except PapermillExecutionError as exc:
        print(f"{py.stem} stopped: {exc.ename}: {exc.evalue}", file=err)
        return 1
    finally:
        src.unlink()
    done = nbformat.read(dst, as_version=4)
    case = nbparams.notebook_case(
        py.stem, **{k: v for k, v in values.items() if k not in nbparams.NOT_PHYSICS}
    )
    lines = [
        f"{py.stem}: " + ("the paper's case (no parameter changed)" if case.paper else case.changes)
    ]
    heads = _headlines(done)
    if heads:
        lines += ["results:", *(f"  {h}" for h in heads)]
    figures = sorted(fig_dir.glob("*.png"))
    lines.append("figures:" + ("" if figures else " none"))
    lines += [f"  {_shown_path(f)}" for f in figures]
    checks = sorted((fig_dir / "checks").glob("*.csv"))
    lines += [f"checks: {_shown_path(c)}" for c in checks]
    lines.append(f"notebook: {_shown_path(dst)}")
    if page:
        lines.append(f"page: {_shown_path(_run_page(done, out_dir / f'{py.stem}.html'))}")
    print("\n".join(lines), file=out)
    return 0


STATUS_BEGIN = (
    "<!-- status:begin (written by make all: python -m pedthrow.notebook.build status) -->"
)
STATUS_END = "<!-- status:end -->"


def status_markdown(checks_dir: Path, *, detail: bool = True) -> str:
    """The reproduction status table, built from the notebooks' saved checks.

    ``detail``: also every check reproduced under the sheet's convention, every difference
    with its reason and every check that waits for data (the book's status page); without it,
    the summary table and its sentence (the README's)."""
    import pandas as pd

    from pedthrow.paper.checks import SHEET_CONVENTION, summary

    frames = {
        p.stem: pd.read_csv(p, dtype=str, keep_default_na=False)
        for p in sorted(checks_dir.glob("*.csv"))
    }
    counts = summary(frames)
    lines = [
        "| notebook | checks | reproduced | reproduced under the sheet's convention (inferred) "
        "| differs (explained) | no data |",
        "|---|---:|---:|---:|---:|---:|",
    ]
    for _, r in counts.iterrows():
        nb = r["notebook"]
        name = nb if nb == "all" else f"[{nb}](notebooks/{nb}.ipynb)"
        lines.append(
            f"| {name} | {r['checks']} | {r['reproduced']} | {r[SHEET_CONVENTION]} "
            f"| {r['differs']} | {r['no data']} |"
        )
    total = counts.iloc[-1] if len(counts) else None
    if total is not None:
        lines += [
            "",
            f"**{total['reproduced']} of {total['checks']} checks reproduced; "
            f"{total[SHEET_CONVENTION]} more reproduced under the sheet's vehicle convention, "
            f"which is inferred from the numbers (not printed) and not momentum-consistent; "
            f"{total['differs']} differ, each with its reason; {total['no data']} "
            "wait for data.**",
        ]
    if not detail:
        return "\n".join(lines)
    sheet_rows = [
        f"| {name[:2]} | {r.quantity} | {r.printed} | {r.reproduced} | {r.why} |"
        for name, df in frames.items()
        for r in df[df.status == SHEET_CONVENTION].itertuples()
    ]
    if sheet_rows:
        lines += [
            "",
            "Reproduced under the sheet's convention (inferred), and why (reproduced column: "
            "momentum-consistent model, then the sheet's convention):",
            "",
            "| notebook | quantity | printed | reproduced | why |",
            "|---|---|---|---|---|",
            *sheet_rows,
        ]
    lines += [
        "",
        "What differs, and why:",
        "",
        "| notebook | quantity | printed | reproduced | why |",
        "|---|---|---|---|---|",
    ]
    for name, df in frames.items():
        for r in df[df.status == "differs"].itertuples():
            lines.append(f"| {name[:2]} | {r.quantity} | {r.printed} | {r.reproduced} | {r.why} |")
    waiting = sorted(
        {
            (name[:2], r.quantity, r.why)
            for name, df in frames.items()
            for r in df[df.status == "no data"].itertuples()
        }
    )
    if waiting:
        lines += ["", "What waits for data:", ""]
        lines += [f"- {nb}: {q} ({why})" for nb, q, why in waiting]
    return "\n".join(lines)


def write_status(readme: Path, checks_dir: Path) -> bool:
    """Rewrite the status block of ``readme``; return True if it changed."""
    text = readme.read_text(encoding="utf-8")
    head, rest = text.split(STATUS_BEGIN, 1)
    _, tail = rest.split(STATUS_END, 1)
    new = f"{head}{STATUS_BEGIN}\n{status_markdown(checks_dir, detail=False)}\n{STATUS_END}{tail}"
    if new != text:
        readme.write_text(new, encoding="utf-8")
    return new != text


# The MathJax 2 of jupyter-server-mathjax serves one web font, STIX-Web, and no TeX fonts: the
# output jax must be told to use it (and not to look for local or image fonts), or hats, bars
# and bold vectors fall back to stray characters.
MATHJAX_CONFIG = """<script type="text/x-mathjax-config">
MathJax.Hub.Config({
  "HTML-CSS": {availableFonts: [], preferredFont: null, webFont: "STIX-Web", imageFont: null,
               scale: 100, linebreaks: {automatic: true}},
  SVG: {font: "STIX-Web"},
  messageStyle: "none"
});
MathJax.Hub.Register.StartupHook("End", function () { document.body.dataset.mathjax = "done"; });
</script>
"""
# Figures as wide as the text column (the inline PNGs are drawn at 100 dpi).
PAGE_CSS = """<style>
.jp-OutputArea-output img, .jp-RenderedImage img { width: 100%; max-width: 60em; height: auto; }
</style>
"""


def _from_environment(a) -> tuple[str, list[str], str | None]:
    """``make run``'s NB, PARAMS and NAME, from ``PEDTHROW_NB``, ``PEDTHROW_PARAMS`` (split
    like a shell's words by :func:`shlex.split`; nothing is run) and ``PEDTHROW_RUN_NAME``."""
    number = os.environ.get("PEDTHROW_NB", "")
    try:
        params = shlex.split(os.environ.get("PEDTHROW_PARAMS", ""))
    except ValueError as exc:  # e.g. an unclosed quote
        raise ValueError(f"PARAMS: {exc}") from None
    return number, params, os.environ.get("PEDTHROW_RUN_NAME") or None


def main(argv: list[str] | None = None) -> int:
    p = argparse.ArgumentParser(
        prog="python -m pedthrow.notebook.build", description=__doc__.splitlines()[0]
    )
    sub = p.add_subparsers(dest="cmd", required=True)
    e = sub.add_parser("execute")
    e.add_argument("stems", nargs="+", type=Path)
    e.add_argument("--out", type=Path, default=None, help="write the .ipynb here (default: beside)")
    e.add_argument(
        "--jobs", type=int, default=1, help="notebooks executed at once, in the order given"
    )
    r = sub.add_parser("run")
    r.add_argument("number", nargs="?", default=None)
    for q in (e, r):
        q.add_argument("--kernel", default="pedthrow")
        q.add_argument("--timeout", type=int, default=600)
    r.add_argument("--out", type=Path, default=None, help="output folder (default build/run/NAME)")
    r.add_argument("--name", default=None, help="NAME of build/run/NAME (default from the params)")
    r.add_argument("--no-page", action="store_true", help="do not write the run's HTML page")
    r.add_argument(
        "--from-env",
        action="store_true",
        help="take NB, PARAMS, NAME from PEDTHROW_NB, PEDTHROW_PARAMS, PEDTHROW_RUN_NAME",
    )
    r.add_argument("params", nargs=argparse.REMAINDER)
    c = sub.add_parser("check-sync")
    c.add_argument("stems", nargs="*", type=Path)
    sub.add_parser("status", help="rewrite the README's reproduction status from figures/checks/")
    a = p.parse_args(argv)
    if a.cmd == "status":
        changed = write_status(ROOT / "README.md", FIGURES / "checks")
        print("README status " + ("updated" if changed else "unchanged"))
        return 0
    if a.cmd == "execute":
        stems = [s.with_suffix("") for s in a.stems]
        try:
            return execute_all(stems, a.kernel, a.timeout, a.out, a.jobs)
        except ValueError as exc:
            print(f"error: {exc}", file=sys.stderr)
            return 2
    if a.cmd == "run":
        params = a.params[1:] if a.params[:1] == ["--"] else a.params
        number, name = a.number, a.name
        if a.from_env:
            try:
                number, params, name = _from_environment(a)
            except ValueError as exc:
                print(f"error: {exc}", file=sys.stderr)
                return 2
        if not number:
            print(
                "error: name the notebook: make run NB=01 PARAMS='-p speed_kmh 30'",
                file=sys.stderr,
            )
            return 2
        return run(number, a.kernel, a.timeout, params, a.out, name=name, page=not a.no_page)
    return check_sync([s.with_suffix("") for s in a.stems])


if __name__ == "__main__":
    sys.exit(main())
