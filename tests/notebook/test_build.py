"""The build helpers behind make all / make sync, and the README status table."""

from pathlib import Path

import nbformat
import pytest

from pedthrow.notebook.build import (
    STATUS_BEGIN,
    STATUS_END,
    clean,
    pair_differences,
    status_markdown,
)
from pedthrow.paths import FIGURES, NOTEBOOKS, ROOT

STEMS = sorted(p.with_suffix("") for p in NOTEBOOKS.glob("[0-9][0-9]_*.py"))


@pytest.mark.parametrize("stem", STEMS, ids=lambda s: s.name)
def test_pairs_in_sync_and_parameters_tagged(stem):
    assert pair_differences(stem) == []
    nb = nbformat.read(stem.with_suffix(".ipynb"), as_version=4)
    tagged = [c for c in nb.cells if "parameters" in c.metadata.get("tags", [])]
    assert len(tagged) == 1
    assert nb.cells[0].cell_type == "markdown" and "Paper section" in nb.cells[0].source


@pytest.mark.parametrize("stem", STEMS, ids=lambda s: s.name)
def test_committed_notebooks_have_no_volatile_metadata(stem):
    nb = nbformat.read(stem.with_suffix(".ipynb"), as_version=4)
    assert set(nb.metadata) <= {"kernelspec", "language_info", "jupytext"}
    for cell in nb.cells:
        assert not {"papermill", "execution", "ExecuteTime"} & set(cell.metadata)
        if cell.cell_type == "code":
            assert not any(o.get("output_type") == "error" for o in cell.outputs)


def test_sync_check_detects_an_edit(tmp_path):
    src = STEMS[0]
    (tmp_path / "x.py").write_text(src.with_suffix(".py").read_text() + "\n# %%\n1 + 1\n")
    (tmp_path / "x.ipynb").write_text(src.with_suffix(".ipynb").read_text())
    assert pair_differences(tmp_path / "x")


def test_clean_removes_timestamps():
    nb = nbformat.v4.new_notebook()
    nb.metadata["papermill"] = {"start_time": "2026-01-01"}
    cell = nbformat.v4.new_code_cell("1")
    cell.metadata["papermill"] = {"duration": 1.0}
    cell.metadata["execution"] = {"iopub.execute_input": "2026"}
    nb.cells.append(cell)
    clean(nb)
    assert "papermill" not in nb.metadata and not cell.metadata


def test_clean_drops_a_widgets_view_and_keeps_every_other_output():
    """A widget's view (a random model id) goes, its text/plain stays; a stream output and an
    error (no "data") are kept as they are."""
    nb = nbformat.v4.new_notebook()
    cell = nbformat.v4.new_code_cell("w")
    view = {"model_id": "0a1b", "version_major": 2, "version_minor": 0}
    cell.outputs = [
        nbformat.v4.new_output("stream", name="stdout", text="hello\n"),
        nbformat.v4.new_output(
            "display_data",
            data={"text/plain": "Slider()", "application/vnd.jupyter.widget-view+json": view},
        ),
        nbformat.v4.new_output("error", ename="ValueError", evalue="x", traceback=[]),
    ]
    nb.cells.append(cell)
    clean(nb)
    stream, shown, error = cell.outputs
    assert (stream.output_type, stream.text) == ("stream", "hello\n")
    assert shown.data == {"text/plain": "Slider()"}
    assert (error.output_type, error.ename) == ("error", "ValueError")


def test_readme_status_matches_the_notebooks_checks():
    readme = (ROOT / "README.md").read_text(encoding="utf-8")
    block = readme.split(STATUS_BEGIN, 1)[1].split(STATUS_END, 1)[0].strip()
    assert block == status_markdown(FIGURES / "checks", detail=False)
    full = status_markdown(FIGURES / "checks")
    assert full.startswith(block) and "What differs, and why:" in full  # the book's page


def test_every_figure_has_png_pdf_and_csv():
    pngs = sorted(FIGURES.glob("*.png"))
    assert pngs
    for png in pngs:
        assert png.with_suffix(".pdf").exists() and png.with_suffix(".csv").exists()
        prefix = png.name.split("_")[0]
        # figN_<slug> after the paper's figure N; ext_<slug> for figures beyond the paper
        assert prefix == "ext" or (prefix.startswith("fig") and prefix[3:].isdigit()), png.name


@pytest.mark.parametrize("stem", STEMS, ids=lambda s: s.name)
def test_papermill_sees_every_parameter(stem):
    """`papermill --help-notebook` explains every parameter: one literal a line, with a comment."""
    import papermill

    nb = nbformat.read(stem.with_suffix(".ipynb"), as_version=4)
    cell = next(c for c in nb.cells if "parameters" in c.metadata.get("tags", []))
    names = [line.split(":")[0] for line in cell.source.splitlines() if line and line[0].isalpha()]
    found = papermill.inspect_notebook(str(stem.with_suffix(".ipynb")))
    assert list(found) == names
    assert all(found[n]["help"] for n in names)


# make run: parameters without a shell, a folder per run, refusals before any kernel starts.


def _run_env(monkeypatch, nb, params, name=""):
    monkeypatch.setenv("PEDTHROW_NB", nb)
    monkeypatch.setenv("PEDTHROW_PARAMS", params)
    monkeypatch.setenv("PEDTHROW_RUN_NAME", name)


def test_make_run_splits_params_like_words_and_never_runs_them(monkeypatch, tmp_path):
    from pedthrow.notebook.build import _from_environment

    marker = tmp_path / "ran"
    _run_env(
        monkeypatch, "03", f"""-y 'speeds_kmh: [20, 40]' -r vehicle "x`touch {marker}`;$(id)" """
    )
    number, params, name = _from_environment(None)
    assert number == "03" and name is None
    assert params == ["-y", "speeds_kmh: [20, 40]", "-r", "vehicle", f"x`touch {marker}`;$(id)"]
    assert not marker.exists()


def test_make_run_without_params_or_name_in_the_environment_runs_with_none(monkeypatch):
    """``python -m pedthrow.notebook.build run --from-env`` with only PEDTHROW_NB set (no
    PEDTHROW_PARAMS, no PEDTHROW_RUN_NAME: outside make) runs the notebook with no parameter
    and the default name."""
    from pedthrow.notebook import build

    calls = []
    monkeypatch.setattr(build, "run", lambda *a, **kw: calls.append((a, kw)) or 0)
    monkeypatch.setenv("PEDTHROW_NB", "01")
    monkeypatch.delenv("PEDTHROW_PARAMS", raising=False)
    monkeypatch.delenv("PEDTHROW_RUN_NAME", raising=False)
    assert build.main(["run", "--from-env"]) == 0
    assert calls == [(("01", "pedthrow", 600, [], None), {"name": None, "page": True})]


def test_make_run_refuses_shell_text_as_a_value_with_one_line(monkeypatch, tmp_path, capsys):
    from pedthrow.notebook.build import main

    marker = tmp_path / "ran"
    _run_env(monkeypatch, "01", f"-r pedestrian 'male50`touch {marker}`'")
    assert main(["run", "--from-env", "--out", str(tmp_path / "out")]) == 2
    err = capsys.readouterr().err.strip().splitlines()
    assert len(err) == 1 and "unknown pedestrian" in err[0] and not marker.exists()


def test_make_run_refuses_an_unclosed_quote_and_a_figures_dir(monkeypatch, tmp_path, capsys):
    from pedthrow.notebook.build import main

    _run_env(monkeypatch, "01", "-r pedestrian 'male50")
    assert main(["run", "--from-env"]) == 2
    assert "PARAMS" in capsys.readouterr().err
    _run_env(monkeypatch, "01", f"-r figures_dir {ROOT / 'figures'}")
    assert main(["run", "--from-env"]) == 2
    assert capsys.readouterr().err == (
        "error: figures_dir is chosen by the run (its folder's figures/); "
        "name the run folder with NAME=... instead\n"
    )


def test_run_names_are_per_parameter_set_and_safe():
    from pedthrow.notebook.build import run_name

    a = run_name("01_single_suv_case", {"speed_kmh": 30.0})
    b = run_name("01_single_suv_case", {"speed_kmh": 35.0})
    assert a == "01_speed_kmh=30" and a != b
    odd = run_name("02_average_vehicle", {"vehicle": "../../etc", "speeds_kmh": [20.0, 40.0]})
    assert "/" not in odd and not odd.startswith(".")
    long = run_name("02_average_vehicle", {"pedestrians": ["male50"] * 40})
    assert len(long) <= 60 and long != run_name("02_average_vehicle", {"pedestrians": ["x"] * 40})


def test_a_run_never_empties_a_folder_it_did_not_write(tmp_path, capsys):
    from pedthrow.notebook.build import run

    mine = tmp_path / "mine"
    mine.mkdir()
    (mine / "notes.txt").write_text("a user's file")
    assert run("01", "pedthrow", 60, ["-p", "speed_kmh", "30"], mine, page=False) == 2
    assert (mine / "notes.txt").read_text() == "a user's file"
    assert "not written by a run" in capsys.readouterr().err


def test_run_names_outside_the_allowed_characters_are_refused(tmp_path, capsys):
    from pedthrow.notebook.build import run

    assert run("01", "pedthrow", 60, [], None, name="../figures", page=False) == 2
    assert capsys.readouterr().err == (
        "error: run name '../figures': use up to 100 letters, digits and ._=+,- "
        "(starting with a letter or digit)\n"
    )
    for bad in ("-x", "a/b", "a" * 101, ""):
        assert run("01", "pedthrow", 60, [], tmp_path / "o", name=bad, page=False) == 2
        assert capsys.readouterr().err.startswith(f"error: run name {bad!r}: ")
    assert not (tmp_path / "o").exists()


def test_kernels_are_started_over_ipc_and_not_interrupted_at_shutdown(monkeypatch):
    """No "Kernel is running over TCP without encryption" (IPC sockets) and no
    "[IPKernelApp] ERROR | KeyboardInterrupt" (an idle kernel is not sent SIGINT when it is
    shut down); an interrupt outside a shutdown (a cell that times out) still goes through."""
    import asyncio

    from jupyter_client.manager import AsyncKernelManager

    from pedthrow.notebook.build import papermill_options

    options = papermill_options()
    km = options["kernel_manager_class"](config=options["config"])
    other = options["kernel_manager_class"](config=options["config"])
    assert km.transport == "ipc"
    # each kernel its own sockets, never "kernel-ipc" in the working folder
    assert km.ip != other.ip and Path(km.ip).is_absolute()
    sent = []

    async def interrupt(self):
        sent.append(self.shutting_down)

    monkeypatch.setattr(AsyncKernelManager, "_async_interrupt_kernel", interrupt)
    km.shutting_down = True
    asyncio.run(km._async_interrupt_kernel())
    km.shutting_down = False
    asyncio.run(km._async_interrupt_kernel())
    assert sent == [False]


def test_kernels_start_in_the_notebooks_folder_and_log_to_the_file_given(monkeypatch, tmp_path):
    """Two notebooks run side by side in one process: each kernel is started in its own
    folder (``cwd``) and writes its log to its own file (``stderr``); without them the kernel
    inherits this process's folder and stderr."""
    import asyncio

    from jupyter_client.manager import AsyncKernelManager

    from pedthrow.notebook.build import papermill_options

    launched = []

    async def launch(self, kernel_cmd, **kw):
        launched.append(kw)

    monkeypatch.setattr(AsyncKernelManager, "_async_launch_kernel", launch)
    with open(tmp_path / "kernel.log", "w", encoding="utf-8") as log:
        options = papermill_options(cwd=tmp_path / "notebooks", stderr=log)
        km = options["kernel_manager_class"](config=options["config"])
        asyncio.run(km._async_launch_kernel(["python"], env={}))
        plain = papermill_options()
        asyncio.run(plain["kernel_manager_class"]()._async_launch_kernel(["python"], env={}))
    assert launched[0] == {"env": {}, "cwd": str(tmp_path / "notebooks"), "stderr": log}
    assert launched[1] == {"env": {}}


def _notebook_with_markdown(*texts):
    nb = nbformat.v4.new_notebook()
    for text in texts:
        cell = nbformat.v4.new_code_cell("display(Markdown(...))")
        cell.outputs = [
            nbformat.v4.new_output("display_data", data={"text/markdown": text, "text/plain": "x"})
        ]
        nb.cells.append(cell)
    return nb


def test_a_run_summary_states_the_bold_sentences_of_the_notebooks_markdown():
    from pedthrow.notebook.build import _headlines

    nb = _notebook_with_markdown(
        "**Not the paper's case**: speed_kmh = 30 (the paper's 40). Some context.",
        "Fitted: **e = 1.000**, **f_pc = 1.67**. Nothing bold here. `V_p` is **9.4 m/s**.",
        "Fitted: **e = 1.000**, **f_pc = 1.67**.",  # said again: stated once
    )
    nb.cells[0].outputs.append(nbformat.v4.new_output("stream", text="**not markdown**. "))
    assert _headlines(nb) == ["Fitted: e = 1.000, f_pc = 1.67.", "V_p is 9.4 m/s."]
    many = _notebook_with_markdown(*(f"**Result {i}**." for i in range(12)))
    assert _headlines(many) == [f"Result {i}." for i in range(8)]
    long = _headlines(_notebook_with_markdown("**" + "x" * 300 + "**"), width=50)
    assert long == ["x" * 49 + "…"]


def test_a_run_page_shares_one_mathjax_copy_with_the_runs_beside_it(monkeypatch, tmp_path):
    """The page loads MathJax from ``../mathjax`` (configured for its one web font) with the
    figure style in its head; the package's MathJax is copied there by the first run only."""
    import shutil
    from importlib.resources import files

    from pedthrow.notebook.build import MATHJAX_CONFIG, PAGE_CSS, _run_page

    copies = []

    def copytree(src, dst, dirs_exist_ok=False):
        copies.append((Path(str(src)), Path(dst)))
        Path(dst).mkdir(parents=True, exist_ok=dirs_exist_ok)
        (Path(dst) / "MathJax.js").write_text("// MathJax")

    monkeypatch.setattr(shutil, "copytree", copytree)
    nb = _notebook_with_markdown("**e = 0.5**.")
    pages = []
    for run in ("01_a", "01_b"):
        (tmp_path / "run" / run).mkdir(parents=True)
        pages.append(_run_page(nb, tmp_path / "run" / run / "01_single_suv_case.html"))
    static = Path(str(files("jupyter_server_mathjax") / "static"))
    assert copies == [(static, tmp_path / "run" / "mathjax")]
    assert (static / "MathJax.js").is_file()
    assert pages[1] == tmp_path / "run" / "01_b" / "01_single_suv_case.html"
    html = pages[1].read_text(encoding="utf-8")
    assert html.count(MATHJAX_CONFIG) == 1
    assert (
        MATHJAX_CONFIG
        + '<script src="../mathjax/MathJax.js?config=TeX-AMS-MML_HTMLorMML-full,Safe"'
    ) in html
    assert PAGE_CSS + "</head>" in html and "e = 0.5" in html


def test_the_readme_status_is_rewritten_in_utf8_whatever_the_locale(tmp_path):
    """Under an ASCII locale (LC_CTYPE=C) the README, with its μ, is read and written as
    UTF-8, not in the locale's encoding."""
    import locale

    from pedthrow.notebook.build import write_status

    readme = tmp_path / "README.md"
    readme.write_text(f"# μ\n{STATUS_BEGIN}\nold\n{STATUS_END}\n", encoding="utf-8")
    saved = locale.setlocale(locale.LC_CTYPE)
    try:
        locale.setlocale(locale.LC_CTYPE, "C")
        assert write_status(readme, FIGURES / "checks") is True
    finally:
        locale.setlocale(locale.LC_CTYPE, saved)
    assert readme.read_bytes().decode("utf-8") == (
        f"# μ\n{STATUS_BEGIN}\n{status_markdown(FIGURES / 'checks', detail=False)}\n{STATUS_END}\n"
    )


def test_a_run_page_is_written_in_utf8_whatever_the_locale(tmp_path):
    """Under an ASCII locale (LC_CTYPE=C) the page, with its μ and °, is still UTF-8 (as
    its <meta charset> says), not the locale's encoding."""
    import locale

    from pedthrow.notebook.build import _run_page

    (tmp_path / "run" / "mathjax").mkdir(parents=True)
    (tmp_path / "run" / "mathjax" / "MathJax.js").write_text("// MathJax")
    (tmp_path / "run" / "01_a").mkdir()
    nb = _notebook_with_markdown("**μ = 0.5 at 45°**.")
    saved = locale.setlocale(locale.LC_CTYPE)
    try:
        locale.setlocale(locale.LC_CTYPE, "C")
        page = _run_page(nb, tmp_path / "run" / "01_a" / "01_single_suv_case.html")
    finally:
        locale.setlocale(locale.LC_CTYPE, saved)
    html = page.read_bytes().decode("utf-8")
    assert "μ = 0.5 at 45°" in html and '<meta charset="utf-8"/>' in html


def test_check_sync_exits_0_for_pairs_in_sync_and_1_naming_the_pair_out_of_sync(tmp_path, capsys):
    from pedthrow.notebook.build import main

    (tmp_path / "a.py").write_text("# %%\n1 + 1\n")
    nb = nbformat.v4.new_notebook()
    nb.cells.append(nbformat.v4.new_code_cell("1 + 1"))
    nbformat.write(nb, tmp_path / "a.ipynb")
    assert main(["check-sync", str(tmp_path / "a.py")]) == 0
    assert capsys.readouterr().out == "1 notebook pairs in sync\n"
    (tmp_path / "a.py").write_text("# %%\n1 + 2\n")
    assert main(["check-sync", str(tmp_path / "a")]) == 1
    assert capsys.readouterr().err.splitlines() == [
        "a: cell 0 differs",
        "out of sync: run 'make all' (the .py files are the source)",
    ]


HELP = {
    (): """\
usage: python -m pedthrow.notebook.build [-h] {execute,run,check-sync,status} ...

Build helpers behind ``make all``, ``make run`` and ``make sync`` (not physics).

positional arguments:
  {execute,run,check-sync,status}
    status              rewrite the README's reproduction status from figures/checks/

options:
  -h, --help            show this help message and exit
""",
    ("run",): """\
usage: python -m pedthrow.notebook.build run [-h] [--kernel KERNEL] [--timeout TIMEOUT]
                                             [--out OUT] [--name NAME] [--no-page] [--from-env]
                                             [number] ...

positional arguments:
  number
  params

options:
  -h, --help         show this help message and exit
  --kernel KERNEL
  --timeout TIMEOUT
  --out OUT          output folder (default build/run/NAME)
  --name NAME        NAME of build/run/NAME (default from the params)
  --no-page          do not write the run's HTML page
  --from-env         take NB, PARAMS, NAME from PEDTHROW_NB, PEDTHROW_PARAMS, PEDTHROW_RUN_NAME
""",
    ("execute",): """\
usage: python -m pedthrow.notebook.build execute [-h] [--out OUT] [--jobs JOBS] [--kernel KERNEL]
                                                 [--timeout TIMEOUT]
                                                 stems [stems ...]

positional arguments:
  stems

options:
  -h, --help         show this help message and exit
  --out OUT          write the .ipynb here (default: beside)
  --jobs JOBS        notebooks executed at once, in the order given
  --kernel KERNEL
  --timeout TIMEOUT
""",
}


@pytest.mark.parametrize("words", list(HELP), ids=lambda w: " ".join(w) or "top")
def test_build_help_texts(monkeypatch, capsys, words):
    from pedthrow.notebook.build import main

    monkeypatch.setenv("COLUMNS", "100")
    with pytest.raises(SystemExit) as exc:
        main([*words, "--help"])
    assert exc.value.code == 0
    assert capsys.readouterr().out == HELP[words]


def _checks(folder):
    from pedthrow.paper.checks import SHEET_CONVENTION

    folder.mkdir(parents=True)
    head = "quantity,unit,printed,reproduced,status,why,expected\n"
    (folder / "01_a.csv").write_text(
        head + "Table 1: e,,1.00,1.00,reproduced,,reproduced\n"
        "Table 1: f,,1.67,1.60,differs,rounded in the paper,differs\n"
        f"Eq 5: v,,2.0,2.1 / 2.0,{SHEET_CONVENTION},the sheet adds m_c,x\n",
        encoding="utf-8",
    )
    (folder / "02_b.csv").write_text(
        head + "f falls,,stated,,no data,no MADYMO values,no data\n"
        "e rises,,stated,,no data,no MADYMO values,no data\n"
        "Table 2: e,,0.5,0.5,reproduced,,reproduced\n",
        encoding="utf-8",
    )
    (folder / "notes.txt").write_text("not a checks table")
    return folder


STATUS_SUMMARY = """\
| notebook | checks | reproduced | reproduced under the sheet's convention (inferred) \
| differs (explained) | no data |
|---|---:|---:|---:|---:|---:|
| [01_a](notebooks/01_a.ipynb) | 3 | 1 | 1 | 1 | 0 |
| [02_b](notebooks/02_b.ipynb) | 3 | 1 | 0 | 0 | 2 |
| all | 6 | 2 | 1 | 1 | 2 |

**2 of 6 checks reproduced; 1 more reproduced under the sheet's vehicle convention, which is \
inferred from the numbers (not printed) and not momentum-consistent; 1 differ, each with its \
reason; 2 wait for data.**"""


def test_status_tables_from_a_folder_of_checks(tmp_path):
    checks = _checks(tmp_path / "checks")
    assert status_markdown(checks, detail=False) == STATUS_SUMMARY
    assert status_markdown(checks) == STATUS_SUMMARY + (
        "\n\nReproduced under the sheet's convention (inferred), and why (reproduced column: "
        "momentum-consistent model, then the sheet's convention):\n\n"
        "| notebook | quantity | printed | reproduced | why |\n|---|---|---|---|---|\n"
        "| 01 | Eq 5: v | 2.0 | 2.1 / 2.0 | the sheet adds m_c |\n\n"
        "What differs, and why:\n\n"
        "| notebook | quantity | printed | reproduced | why |\n|---|---|---|---|---|\n"
        "| 01 | Table 1: f | 1.67 | 1.60 | rounded in the paper |\n\n"
        "What waits for data:\n\n"
        "- 02: e rises (no MADYMO values)\n- 02: f falls (no MADYMO values)"
    )


def test_build_status_rewrites_the_readme_block_once(monkeypatch, tmp_path, capsys):
    from pedthrow.notebook import build

    checks = _checks(tmp_path / "figures" / "checks")
    readme = tmp_path / "README.md"
    readme.write_text(f"# Title\n{STATUS_BEGIN}\nold\n{STATUS_END}\ntail\n", encoding="utf-8")
    monkeypatch.setattr(build, "ROOT", tmp_path)
    monkeypatch.setattr(build, "FIGURES", checks.parent)
    assert build.main(["status"]) == 0
    assert capsys.readouterr().out == "README status updated\n"
    assert readme.read_text(encoding="utf-8") == (
        f"# Title\n{STATUS_BEGIN}\n{STATUS_SUMMARY}\n{STATUS_END}\ntail\n"
    )
    assert build.main(["status"]) == 0
    assert capsys.readouterr().out == "README status unchanged\n"


def test_the_input_notebook_names_its_kernel_and_pairing_with_stable_ids():
    from pedthrow.notebook.build import _to_ipynb

    nb = _to_ipynb(NOTEBOOKS / "01_single_suv_case.py", "mykernel")
    assert nb.metadata["kernelspec"] == {
        "name": "mykernel",
        "display_name": "pedthrow (Python 3.11)",
        "language": "python",
    }
    assert nb.metadata["jupytext"]["formats"] == "ipynb,py:percent"
    assert [c["id"] for c in nb.cells] == [f"cell-{i:03d}" for i in range(len(nb.cells))]


class _TTY:
    def __init__(self):
        self.text = []

    def write(self, s):
        self.text.append(s)

    def flush(self):
        pass

    def isatty(self):
        return True


def _fake_papermill(monkeypatch, calls, fail=None):
    import papermill
    from papermill.exceptions import PapermillExecutionError

    def execute_notebook(src, dst, parameters, kernel_name, execution_timeout, progress_bar, **kw):
        src_nb = nbformat.read(src, as_version=4)
        calls.append(
            dict(
                kernel=src_nb.metadata["kernelspec"]["name"],
                parameters=parameters,
                kernel_name=kernel_name,
                timeout=execution_timeout,
                bar=progress_bar,
            )
        )
        if fail:
            raise PapermillExecutionError(3, 3, "x", "ValueError", fail, [])
        figures = Path(parameters["figures_dir"])
        (figures / "fig_b.png").write_bytes(b"png")
        (figures / "fig_a.png").write_bytes(b"png")
        (figures / "checks").mkdir()
        (figures / "checks" / "01_single_suv_case.csv").write_text("quantity\n")
        out = nbformat.v4.new_output("display_data", data={"text/markdown": "Fitted: **e = 0.9**."})
        src_nb.cells.append(nbformat.v4.new_code_cell("print()", outputs=[out]))
        nbformat.write(src_nb, dst)

    monkeypatch.setattr(papermill, "execute_notebook", execute_notebook)


def test_a_run_executes_its_input_and_prints_its_summary(monkeypatch, tmp_path):
    import io

    from pedthrow.notebook.build import _RUN_MARK as RUN_MARK
    from pedthrow.notebook.build import run

    calls = []
    _fake_papermill(monkeypatch, calls)
    out, err = io.StringIO(), io.StringIO()
    folder = tmp_path / "r"
    args = ["-p", "speed_kmh", "30"]
    assert run("01", "kern", 77, args, folder, page=False, out=out, err=err) == 0
    assert calls == [
        dict(
            kernel="kern",
            parameters={"figures_dir": str(folder / "figures"), "speed_kmh": 30},
            kernel_name="kern",
            timeout=77,
            bar=False,
        )
    ]
    assert err.getvalue() == ""
    assert out.getvalue().splitlines() == [
        f"running 01_single_suv_case into {folder}/",
        "01_single_suv_case: speed_kmh = 30 (the paper's 40)",
        "results:",
        "  Fitted: e = 0.9.",
        "figures:",
        f"  {folder / 'figures' / 'fig_a.png'}",
        f"  {folder / 'figures' / 'fig_b.png'}",
        f"checks: {folder / 'figures' / 'checks' / '01_single_suv_case.csv'}",
        f"notebook: {folder / '01_single_suv_case.ipynb'}",
    ]
    assert sorted(p.name for p in folder.iterdir()) == [
        RUN_MARK,
        "01_single_suv_case.ipynb",
        "figures",
        "kernel.log",
    ]


def test_a_run_on_a_terminal_shows_a_progress_bar_and_a_stop_exits_1(monkeypatch, tmp_path):
    import io

    from pedthrow.notebook.build import run

    calls = []
    _fake_papermill(monkeypatch, calls, fail="speed too high")
    out, err = io.StringIO(), _TTY()
    assert run("01", "pedthrow", 600, [], tmp_path / "r", page=False, out=out, err=err) == 1
    assert calls[0]["bar"] == {"file": err, "desc": "01", "unit": "cell"}
    assert "".join(err.text) == "01_single_suv_case stopped: ValueError: speed too high\n"
    assert not (tmp_path / "r" / "01_single_suv_case.input.ipynb").exists()


def test_a_run_of_the_papers_case_without_figures_says_so(monkeypatch, tmp_path):
    import io

    import papermill

    from pedthrow.notebook.build import run

    def execute_notebook(src, dst, **kw):
        nbformat.write(nbformat.read(src, as_version=4), dst)

    monkeypatch.setattr(papermill, "execute_notebook", execute_notebook)
    out = io.StringIO()
    folder = tmp_path / "r"
    assert run("01", "pedthrow", 600, [], folder, page=False, out=out, err=io.StringIO()) == 0
    assert out.getvalue().splitlines()[1:] == [
        "01_single_suv_case: the paper's case (no parameter changed)",
        "figures: none",
        f"notebook: {folder / '01_single_suv_case.ipynb'}",
    ]


def test_run_folder_names_in_full():
    from pedthrow.notebook.build import run_name

    assert run_name("01_single_suv_case", {}) == "01"
    assert run_name("02_average_vehicle", {"vehicle": "../../etc", "speeds_kmh": [20.0, 40.0]}) == (
        "02_vehicle=.._.._etc_speeds_kmh=_20,_40"
    )
    assert run_name("05_x", {"restitution": "0:0.3", "flag": True}) == (
        "05_restitution=0_0.3_flag=True"
    )
    long = run_name("02_average_vehicle", {"pedestrians": ["male50"] * 40})
    assert long == "02_pedestrians=_male50,_male50,_male50,_male50,_mal-f520bf30"


def test_a_run_name_with_nothing_usable_in_its_stem_is_run_not_a_dot_folder():
    """A stem whose first two characters are all dots, underscores or not allowed, and no
    parameter: nothing is left of the name, so it is "run" (never ".." or "é_", which a
    run folder may not be called)."""
    from pedthrow.notebook.build import _RUN_NAME, run_name

    for stem in ("..x", "._x", "__init", "é_x", "  x"):
        assert run_name(stem, {}) == "run"
    assert _RUN_NAME.fullmatch(run_name("..x", {}))


def test_a_notebook_is_found_by_number_or_name_and_refused_listing_them():
    from pedthrow.notebook.build import resolve_notebook

    assert resolve_notebook("notebooks/05_speed_from_throw.ipynb").name == "05_speed_from_throw.py"
    assert resolve_notebook(" 8 ").name == "08_real_world.py"
    assert resolve_notebook("0").name == "00_impact_mechanics.py"
    with pytest.raises(ValueError) as exc:
        resolve_notebook("99")
    assert str(exc.value) == (
        "no notebook '99'; give NB as a number or a name: "
        + ", ".join(p.stem for p in sorted(NOTEBOOKS.glob("[0-9][0-9]_*.py")))
    )


def test_a_run_refuses_a_file_or_a_link_as_its_folder(tmp_path, capsys):
    from pedthrow.notebook.build import run

    a_file = tmp_path / "f"
    a_file.write_text("x")
    link = tmp_path / "l"
    link.symlink_to(tmp_path)
    for target in (a_file, link):
        assert run("01", "pedthrow", 60, [], target, page=False) == 2
        assert capsys.readouterr().err == (
            f"error: {target} exists and is not a folder a run wrote; choose another\n"
        )


def test_a_run_without_a_folder_goes_to_build_run_name(monkeypatch, tmp_path):
    import io

    from pedthrow.notebook import build

    calls = []
    _fake_papermill(monkeypatch, calls)
    monkeypatch.setattr(build, "BUILD", tmp_path / "build")
    out = io.StringIO()
    assert (
        build.run("1", "k", 5, ["-p", "speed_kmh", "30"], page=False, out=out, err=io.StringIO())
        == 0
    )
    folder = tmp_path / "build" / "run" / "01_speed_kmh=30"
    assert out.getvalue().splitlines()[0] == f"running 01_single_suv_case into {folder}/"
    assert (folder / "01_single_suv_case.ipynb").is_file()
    out = io.StringIO()
    assert build.run("1", "k", 5, [], name="mine", page=False, out=out, err=io.StringIO()) == 0
    assert (tmp_path / "build" / "run" / "mine" / "01_single_suv_case.ipynb").is_file()


def test_build_run_passes_its_options_on(monkeypatch, capsys):
    from pedthrow.notebook import build

    calls = []
    monkeypatch.setattr(build, "run", lambda *a, **kw: calls.append((a, kw)) or 0)
    assert build.main(["run", "01", "--", "-p", "speed_kmh", "30"]) == 0
    assert build.main(["run", "--kernel", "k", "--timeout", "9", "--out", "o", "2"]) == 0
    assert build.main(["run", "--name", "n", "--no-page", "3", "-p", "x", "1"]) == 0
    assert calls == [
        (("01", "pedthrow", 600, ["-p", "speed_kmh", "30"], None), {"name": None, "page": True}),
        (("2", "k", 9, [], Path("o")), {"name": None, "page": True}),
        (("3", "pedthrow", 600, ["-p", "x", "1"], None), {"name": "n", "page": False}),
    ]
    assert build.main(["run"]) == 2
    assert capsys.readouterr().err == (
        "error: name the notebook: make run NB=01 PARAMS='-p speed_kmh 30'\n"
    )


def test_build_run_from_the_environment_passes_nb_params_and_name(monkeypatch):
    from pedthrow.notebook import build

    calls = []
    monkeypatch.setattr(build, "run", lambda *a, **kw: calls.append((a, kw)) or 0)
    _run_env(monkeypatch, "04", "-p ground_drag 0.5")
    monkeypatch.setenv("PEDTHROW_RUN_NAME", "fp")
    assert build.main(["run", "--from-env"]) == 0
    assert calls == [
        (("04", "pedthrow", 600, ["-p", "ground_drag", "0.5"], None), {"name": "fp", "page": True})
    ]


def test_build_execute_gives_papermill_notebook_files_it_reads_without_a_warning(
    monkeypatch, tmp_path
):
    """papermill reads and writes its notebooks by name and warns of a file not ending in
    .ipynb or .json: execute's temporary notebooks are named so that no run warns."""
    import warnings

    import papermill
    from papermill.iorw import load_notebook_node, write_ipynb

    from pedthrow.notebook import build

    def execute_notebook(src, dst, **kw):  # as papermill's own: read, then write, by name
        write_ipynb(load_notebook_node(src), dst)

    monkeypatch.setattr(papermill, "execute_notebook", execute_notebook)
    with warnings.catch_warnings(record=True) as caught:
        warnings.simplefilter("always")
        build.execute(NOTEBOOKS / "01_single_suv_case", "pedthrow", 7, out_dir=tmp_path)
    assert [str(w.message) for w in caught if issubclass(w.category, UserWarning)] == []
    assert (tmp_path / "01_single_suv_case.ipynb").is_file()


def test_build_execute_writes_the_cleaned_notebook_and_says_so(monkeypatch, tmp_path, capsys):
    import papermill

    from pedthrow.notebook import build

    seen = []

    def execute_notebook(src, dst, **kw):
        nb = nbformat.read(src, as_version=4)
        seen.append({k: v for k, v in kw.items() if k not in ("config", "kernel_manager_class")})
        nb.metadata["papermill"] = {"duration": 1.0}
        nb.cells[0].metadata["execution"] = {"t": 1}
        nbformat.write(nb, dst)

    monkeypatch.setattr(papermill, "execute_notebook", execute_notebook)
    stem = NOTEBOOKS / "01_single_suv_case"
    assert build.main(["execute", str(stem) + ".py", "--out", str(tmp_path), "--timeout", "7"]) == 0
    assert seen == [
        dict(
            kernel_name="pedthrow",
            execution_timeout=7,
            progress_bar=False,
            request_save_on_cell_execute=False,
        )
    ]
    written = nbformat.read(tmp_path / "01_single_suv_case.ipynb", as_version=4)
    assert "papermill" not in written.metadata and "execution" not in written.cells[0].metadata
    assert written.metadata["kernelspec"]["name"] == "pedthrow"
    out = capsys.readouterr().out.splitlines()
    n_code = sum(c.cell_type == "code" for c in written.cells)
    assert out[0] == (
        f"executing notebooks/01_single_suv_case.py ({n_code} code cells, kernel pedthrow)"
    )
    assert out[1].startswith(f"executed {tmp_path / '01_single_suv_case.ipynb'} in ")
    assert out[1].endswith(" s") and len(out) == 2


def test_a_stated_result_is_cut_at_220_characters_by_default():
    from pedthrow.notebook.build import _headlines

    assert _headlines(_notebook_with_markdown("**" + "y" * 220 + "**")) == ["y" * 220]
    assert _headlines(_notebook_with_markdown("**" + "y" * 221 + "**")) == ["y" * 219 + "…"]


def test_a_source_without_a_header_is_paired_with_its_ipynb(tmp_path):
    from pedthrow.notebook.build import _to_ipynb

    src = tmp_path / "09_x.py"
    src.write_text("# %%\n1 + 1\n", encoding="utf-8")
    nb = _to_ipynb(src, "k")
    assert nb.metadata["jupytext"]["formats"] == "ipynb,py:percent"
    assert "FORMATS" not in nb.metadata["jupytext"]
    committed = _to_ipynb(NOTEBOOKS / "01_single_suv_case.py", "k").metadata["jupytext"]
    assert committed == {
        "formats": "ipynb,py:percent",
        "text_representation": {"extension": ".py", "format_name": "percent"},
    }


def test_build_execute_flushes_each_line_before_papermill_runs_and_after(monkeypatch, tmp_path):
    """The "executing" line reaches the terminal before the notebook runs (minutes), the
    "executed" line as soon as it is done: each is flushed, not left in a buffer."""
    import sys

    import papermill

    from pedthrow.notebook import build

    events = []

    class _Recorder:
        def write(self, s):
            events.append(("write", s))

        def flush(self):
            events.append(("flush", None))

    def execute_notebook(src, dst, **kw):
        events.append(("papermill", None))
        nbformat.write(nbformat.read(src, as_version=4), dst)

    monkeypatch.setattr(papermill, "execute_notebook", execute_notebook)
    monkeypatch.setattr(sys, "stdout", _Recorder())
    build.execute(NOTEBOOKS / "01_single_suv_case", "pedthrow", 7, out_dir=tmp_path)
    monkeypatch.undo()
    kinds = [k for k, _ in events]
    written = [s for k, s in events if k == "write" and s.strip()]
    assert written[0].startswith("executing ") and written[1].startswith("executed ")
    assert kinds.index("papermill") > kinds.index("flush")
    assert kinds[-1] == "flush"


def test_pair_differences_names_a_missing_notebook_a_cell_count_and_a_tag(tmp_path):
    """What check-sync prints for each way a pair can differ: the .ipynb missing, another
    number of cells, a cell whose tags differ (the parameters tag), each cell in order."""
    from pedthrow.notebook.build import pair_differences

    (tmp_path / "a.py").write_text('# %% tags=["parameters"]\nx = 1\n\n# %%\ny = 2\n')
    assert pair_differences(tmp_path / "a") == ["a.ipynb is missing"]
    nb = nbformat.v4.new_notebook()
    nb.cells.append(nbformat.v4.new_code_cell("x = 1"))
    nbformat.write(nb, tmp_path / "a.ipynb")
    assert pair_differences(tmp_path / "a") == ["a: 2 cells in .py, 1 in .ipynb"]
    nb.cells.append(nbformat.v4.new_code_cell("y = 3"))
    nbformat.write(nb, tmp_path / "a.ipynb")
    assert pair_differences(tmp_path / "a") == ["a: cell 0 differs", "a: cell 1 differs"]
    nb.cells[0].metadata["tags"] = ["parameters"]
    nb.cells[1].source = "y = 2"
    nbformat.write(nb, tmp_path / "a.ipynb")
    assert pair_differences(tmp_path / "a") == []
