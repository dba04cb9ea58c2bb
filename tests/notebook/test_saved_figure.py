"""pedthrow.notebook.figure.saved_figure: a notebook shows the PNG it saved, at the size the
inline backend would show the figure, and the figure is closed (not drawn again)."""

import base64

import matplotlib

matplotlib.use("agg")

import matplotlib.pyplot as plt
import pandas as pd
import pytest

from pedthrow.notebook.figure import saved_figure
from pedthrow.present import plotting


def _saved(tmp_path, **kw):
    with plotting.style():
        fig, ax = plt.subplots(**kw)
        ax.plot([0.0, 1.0], [0.0, 2.0])
        png = plotting.save_figure(fig, "fig9_shown", pd.DataFrame({"x": [0.0]}), tmp_path)
    return fig, png


def test_the_file_is_shown_at_the_inline_size_and_the_figure_is_closed(tmp_path):
    from PIL import Image

    fig, png = _saved(tmp_path)
    assert fig.number in plt.get_fignums()
    shown = saved_figure(fig, png)
    assert fig.number not in plt.get_fignums()
    assert shown.data == png.read_bytes()
    with Image.open(png) as img:
        assert img.info["dpi"][0] == pytest.approx(150, abs=0.02)  # plotting.STYLE's savefig.dpi
        # the inline backend draws the figure at its own 100 dpi: 2/3 of the file's width
        assert shown.width == round(img.width * 100 / 150)
    data, meta = shown._repr_png_()  # what the notebook stores: base64 text and the width
    assert base64.b64decode(data) == png.read_bytes() and meta == {"width": shown.width}


def test_the_width_follows_the_figure_dpi(tmp_path):
    from PIL import Image

    fig, png = _saved(tmp_path, dpi=72)
    shown = saved_figure(fig, png)
    with Image.open(png) as img:
        assert shown.width == round(img.width * 72 / 150)


def test_a_file_that_is_not_a_png_is_refused_by_name(tmp_path):
    fig, png = _saved(tmp_path)
    pdf = png.with_suffix(".pdf")
    with pytest.raises(ValueError, match=r"png='.*fig9_shown\.pdf' is not a PNG file"):
        saved_figure(fig, pdf)
    plt.close(fig)


def test_a_png_without_a_resolution_is_shown_at_its_own_width(tmp_path):
    from PIL import Image

    fig, png = _saved(tmp_path)
    bare = tmp_path / "bare.png"
    with Image.open(png) as img:
        img.save(bare)  # no dpi given: Pillow writes no pHYs chunk
        width = img.width
    with Image.open(bare) as img:
        assert "dpi" not in img.info
    assert saved_figure(fig, bare).width == width


def test_the_figure_given_is_closed_not_the_current_one(tmp_path):
    fig, png = _saved(tmp_path)
    other = plt.figure()  # now the current figure
    shown = saved_figure(fig, png)
    assert fig.number not in plt.get_fignums() and other.number in plt.get_fignums()
    assert shown.format == "png"  # read from the bytes
    plt.close(other)
