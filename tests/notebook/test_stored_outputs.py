"""The committed, executed notebooks show every figure they save, and what they show is the
saved file.

nbval skips ``image/png`` outputs by default and compares only their text/plain
(``"<IPython.core.display.Image object>"`` for a saved figure shown by
:func:`pedthrow.notebook.figure.saved_figure`); this test is what catches a figure that
disappears from a notebook (the book's browser test then checks that each image loads on its
page)."""

import base64

import nbformat
import pytest

from pedthrow.paths import FIGURES, NOTEBOOKS

NOTEBOOK_FILES = sorted(NOTEBOOKS.glob("[0-9][0-9]_*.ipynb"))


def _saved_figures(ipynb) -> int:
    """How many figures the notebook's source saves (calls of plotting.save_figure)."""
    return ipynb.with_suffix(".py").read_text(encoding="utf-8").count("save_figure(")


def _images(ipynb) -> list[bytes]:
    nb = nbformat.read(ipynb, as_version=4)
    return [
        base64.b64decode(o["data"]["image/png"])
        for c in nb.cells
        if c.cell_type == "code"
        for o in c.outputs
        if "image/png" in o.get("data", {})
    ]


def _inline_images(ipynb) -> int:
    return len(_images(ipynb))


@pytest.mark.parametrize("ipynb", NOTEBOOK_FILES, ids=lambda p: p.stem)
def test_every_saved_figure_is_shown_in_the_executed_notebook(ipynb):
    """Each figure a notebook saves is also shown inline: the executed .ipynb embeds at least
    as many PNGs as the notebook has save_figure calls."""
    assert _inline_images(ipynb) >= _saved_figures(ipynb), (
        f"{ipynb.name}: a saved figure is not shown inline"
    )


def test_the_figure_check_fails_when_a_figure_disappears(tmp_path):
    ipynb = next(p for p in NOTEBOOK_FILES if _saved_figures(p))
    nb = nbformat.read(ipynb, as_version=4)
    for c in nb.cells:
        if c.cell_type == "code":
            c.outputs = [o for o in c.outputs if "image/png" not in o.get("data", {})]
    stripped = tmp_path / ipynb.name
    nbformat.write(nb, stripped)
    (tmp_path / ipynb.with_suffix(".py").name).write_text(
        ipynb.with_suffix(".py").read_text(encoding="utf-8"), encoding="utf-8"
    )
    with pytest.raises(AssertionError, match="not shown inline"):
        test_every_saved_figure_is_shown_in_the_executed_notebook(stripped)


SHOWING_FILES = [
    p for p in NOTEBOOK_FILES if "saved_figure(" in p.with_suffix(".py").read_text("utf-8")
]


@pytest.mark.parametrize("ipynb", SHOWING_FILES, ids=lambda p: p.stem)
def test_each_figure_shown_is_the_committed_file_byte_for_byte(ipynb):
    """A notebook that shows its saved figures (every one but the explorer's live figure)
    embeds exactly the bytes of a PNG in figures/, each a different one: the reader of the
    notebook sees the committed figure, from the same `make all`."""
    files = {p.read_bytes(): p.name for p in FIGURES.glob("*.png")}
    shown = _images(ipynb)
    assert shown
    unknown = [i for i, b in enumerate(shown) if b not in files]
    assert not unknown, f"{ipynb.name}: images {unknown} are not files of figures/"
    names = [files[b] for b in shown]
    assert len(set(names)) == len(names), names
