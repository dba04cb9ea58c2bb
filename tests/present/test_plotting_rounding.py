"""What a figure shows does not depend on the last bits of the computation.

pedthrow.present.plotting rounds values to what is shown (:func:`shown`: no negative zero),
the energy account's closure to a bound (:func:`residual_text`), a figure's data CSV to
significant digits of each column (:func:`round_significant`) and the drawn coordinates to
five significant digits of each axis (:func:`round_figure`), so that two computations that
differ by BLAS round-off save the same PNG, PDF and CSV bytes.
"""

import matplotlib.pyplot as plt
import numpy as np
import pandas as pd
import pytest

from pedthrow.present import plotting


def test_shown_values_have_no_negative_zero():
    assert f"{plotting.shown(-4.1e-18, 5):.5f}" == "0.00000"
    assert f"{plotting.shown(-0.0, 2):.2f}" == "0.00"
    assert f"{plotting.shown(-0.004, 2):.2f}" == "0.00"
    assert f"{plotting.shown(-0.006, 2):.2f}" == "-0.01"  # a real negative stays negative
    df = pd.DataFrame({"name": ["a", "b"], "v": [-1e-17, 1.234567]})
    out = plotting.shown(df, 5)
    assert out.to_string().count("-") == 0 and list(out["name"]) == ["a", "b"]
    assert out["v"].tolist() == [0.0, 1.23457]
    assert not np.signbit(plotting.shown(np.array([-0.0, -1e-9]), 3)).any()


def test_round_significant_removes_round_off_beside_larger_values():
    out = plotting.round_significant([1.0, -4e-18, 0.123456789123, np.nan], 9)
    assert out[1] == 0.0 and not np.signbit(out[1])
    assert out[2] == pytest.approx(0.12345679, abs=1e-15)  # 9 digits of the largest, 1.0
    assert np.isnan(out[3])
    assert plotting.round_significant([123456.7], 3)[0] == 123000.0


def test_residual_text_is_a_bound_for_round_off_and_a_value_otherwise():
    assert plotting.residual_text(3e-16 * 2e5, 2e5) == (
        "sources − sinks: closes to better than 1e-12 of ½ m_c v_c²"
    )
    assert plotting.residual_text(-1e-16 * 2e5, 2e5) == plotting.residual_text(3e-16 * 2e5, 2e5)
    assert "= 0.0012 of" in plotting.residual_text(0.0012 * 2e5, 2e5)
    assert "does not close" in plotting.residual_text(0.0012 * 2e5, 2e5)
    assert plotting.residual_text(None, 2e5) == "incomplete (a sink is not known)"


def _figure(scale):
    """A figure of a curve, markers, bars, a filled band and an annotation, its data multiplied
    by ``scale`` (1 + a few ulps stands for another BLAS kernel's last bits)."""
    x = np.linspace(0.0, 10.0, 400)
    y = np.sin(x) * 3.0 * scale
    with plotting.style():
        fig, (a, b) = plt.subplots(1, 2)
        a.plot(x, y, label="curve")
        a.plot(x[::40], y[::40], "o")
        a.fill_between(x, y - 0.5 * scale, y + 0.5 * scale, alpha=0.3)
        a.scatter(x[::50], y[::50] * 0.5)
        a.annotate("peak", (x[np.argmax(y)], y.max()))
        b.barh([0, 1, 2], np.array([0.013, 12.5, 2000.0]) * scale)
        b.set_xscale("symlog", linthresh=1.0)
        b.set_xlim(-1.0, 2000.0 * scale * 8)
    # a column whose second half is zero up to round-off (-2.8e-11 for the second "kernel")
    zero = np.where(x < 5.0, np.cos(x), (1.0 - scale) * 7.0)
    data = pd.DataFrame({"x": x, "y": y, "zero_beyond_5": zero})
    return fig, data


def test_figures_differing_in_the_last_bits_save_the_same_bytes(tmp_path):
    paths = []
    for i, scale in enumerate((1.0, 1.0 + 4e-12)):
        fig, data = _figure(scale)
        paths.append(plotting.save_figure(fig, "fig", data, tmp_path / str(i)))
        plt.close(fig)
    (a, b) = paths
    for suffix in (".png", ".pdf", ".csv"):
        assert a.with_suffix(suffix).read_bytes() == b.with_suffix(suffix).read_bytes(), suffix
    text = b.with_suffix(".csv").read_text()
    assert "-0," not in text and "-0\n" not in text and "e-1" not in text


def test_without_rounding_the_same_figures_differ(tmp_path):
    """The check above can fail: unrounded, the two figures' PDFs are not the same bytes."""
    out = []
    for i, scale in enumerate((1.0, 1.0 + 4e-12)):
        fig, _ = _figure(scale)
        fig.savefig(tmp_path / f"{i}.pdf", metadata=plotting._PDF_META)
        plt.close(fig)
        out.append((tmp_path / f"{i}.pdf").read_bytes())
    assert out[0] != out[1]


def test_rounding_moves_nothing_a_reader_can_see():
    fig, _ = _figure(1.0)
    ax = fig.axes[0]
    before = ax.get_lines()[0].get_ydata().copy()
    lims = ax.get_ylim()
    plotting.round_figure(fig)
    after = ax.get_lines()[0].get_ydata()
    span = lims[1] - lims[0]
    assert np.max(np.abs(after - before)) <= 1e-4 * span
    assert np.allclose(ax.get_ylim(), lims, rtol=0, atol=1e-4 * span)
    bars = [p.get_width() for p in fig.axes[1].patches]
    assert bars == pytest.approx([0.013, 12.5, 2000.0], rel=1e-5)  # log axis: per value
    plt.close(fig)


def test_rounding_leaves_every_bar_where_it_was_drawn():
    """Each bar keeps its corner, width and height (to the rounding): none is moved up by
    its height or stretched."""
    fig, _ = _figure(1.0)
    ax = fig.axes[1]
    before = [(*p.get_xy(), p.get_width(), p.get_height()) for p in ax.patches]
    span = np.ptp(ax.get_ylim())
    plotting.round_figure(fig)
    after = [(*p.get_xy(), p.get_width(), p.get_height()) for p in ax.patches]
    assert len(after) == len(before) == 3
    for (x0, y0, w0, h0), (x1, y1, w1, h1) in zip(before, after, strict=True):
        assert (x1, w1) == pytest.approx((x0, w0), rel=1e-5, abs=1e-12)  # log x: per value
        assert (y1, h1) == pytest.approx((y0, h0), rel=0, abs=1e-4 * span)
    assert [p.get_y() for p in ax.patches] == pytest.approx([-0.4, 0.6, 1.6], abs=1e-4 * span)
    plt.close(fig)


def test_bars_differing_in_the_last_bits_are_drawn_the_same():
    """Bars are rounded like lines: two computations a few ulps apart draw the same bars (a
    bar's PDF coordinates, written to 1e-6 pt, then never straddle a rounding edge)."""
    drawn = []
    for scale in (1.0, 1.0 + 4e-12):
        with plotting.style():
            fig, ax = plt.subplots()
            ax.bar(np.arange(4), np.array([0.37, 1.234567, 2.5, 3.3]) * scale)
            ax.hist(np.linspace(0.0, 7.3, 101) * scale, bins=9, bottom=0.5 * scale)
        plotting.round_figure(fig)
        drawn.append([(*p.get_xy(), p.get_width(), p.get_height()) for p in ax.patches])
        plt.close(fig)
    assert len(drawn[0]) == 13
    assert drawn[0] == drawn[1]


def _labelled(scale):
    """Axes 0-10 by 0-3 with a label in data coordinates at (10/3, √2) times ``scale`` and one
    in axes fractions."""
    fig, ax = plt.subplots()
    ax.plot([0.0, 10.0], [0.0, 3.0])
    ax.set(xlim=(0.0, 10.0), ylim=(0.0, 3.0))
    ax.text(10.0 / 3.0 * scale, np.sqrt(2.0) * scale, "in data")
    ax.text(0.123456789 * scale, 0.5, "in axes", transform=ax.transAxes)
    return fig, ax


def test_a_label_in_data_coordinates_is_rounded_to_its_axes_one_in_axes_fractions_is_not():
    positions = []
    for scale in (1.0, 1.0 + 4e-12):
        fig, ax = _labelled(scale)
        plotting.round_figure(fig)
        positions.append([tuple(map(float, t.get_position())) for t in ax.texts])
        plt.close(fig)
    (data_a, axes_a), (data_b, axes_b) = positions
    # 5 digits of each axis' span: x to 1e-3 (span 10), y to 1e-4 (span 3)
    assert data_a == data_b == pytest.approx((3.333, 1.4142), abs=1e-12)
    assert axes_a == (0.123456789, 0.5) and axes_b == (0.123456789 * (1.0 + 4e-12), 0.5)


def test_shown_keeps_a_series_of_whole_numbers_or_names_as_it_is():
    whole = pd.Series([1, -2, 3])
    assert plotting.shown(whole, 2).dtype == whole.dtype and plotting.shown(whole, 2).tolist() == [
        1,
        -2,
        3,
    ]
    names = pd.Series(["male50", "child6"])
    assert plotting.shown(names, 2).tolist() == ["male50", "child6"]
    assert plotting.shown(pd.Series([-1e-9, 0.123456]), 3).tolist() == [0.0, 0.123]


def test_a_saved_figure_carries_no_software_version_and_no_date(tmp_path):
    from PIL import Image

    fig, ax = plt.subplots()
    ax.plot([0.0, 1.0], [0.0, 1.0])
    png = plotting.save_figure(fig, "fig9_meta", pd.DataFrame({"x": [0.0]}), tmp_path)
    plt.close(fig)
    with Image.open(png) as image:
        assert image.text == {}
    pdf = (tmp_path / "fig9_meta.pdf").read_bytes()
    for key in (b"/Creator", b"/Producer", b"/CreationDate", b"/ModDate", b"Matplotlib"):
        assert key not in pdf, key


def test_each_axis_keeps_its_own_limits_rounded_to_its_own_span():
    fig, ax = plt.subplots()
    ax.plot([0.0, 1.0], [0.0, 1.0])
    ax.set(xlim=(-0.123456789, 10.000000001), ylim=(0.0, 3.0000000004))
    plotting.round_figure(fig)
    assert ax.get_xlim() == pytest.approx((-0.123, 10.0), abs=1e-12)  # 5 digits of 10
    assert ax.get_ylim() == pytest.approx((0.0, 3.0), abs=1e-12)
    plt.close(fig)


def test_every_kind_of_artist_in_data_coordinates_is_rounded_to_its_axes():
    """Axes 0-10 by 0-1 (x to 1e-3, y to 1e-4 of the span): a line, scatter offsets, a band,
    vertical lines (a line collection), an annotation and its text in data coordinates; on a
    log axis each value to 5 significant digits of itself."""
    third = 1.0 / 3.0
    fig, (ax, log) = plt.subplots(1, 2)
    ax.set(xlim=(0.0, 10.0), ylim=(0.0, 1.0))
    ax.plot([third, 2 * third], [third / 7, third])
    ax.scatter([5 * third], [2 * third / 7])
    ax.fill_between([third, 2.0], [0.1 / 3, 0.1 / 3], [0.2 / 3, 0.2 / 3])
    ax.vlines([7 * third], 0.1 / 7, 0.9 / 7)
    ax.annotate("a", (4 * third, 0.5 / 7), xytext=(8 * third, 0.6 / 7))
    log.set_yscale("log")
    log.plot([0.0, 1.0], [third, 2000 * third])
    plotting.round_figure(fig)
    (line,) = ax.get_lines()
    assert list(line.get_xdata()) == pytest.approx([0.333, 0.667], abs=1e-12)
    assert list(line.get_ydata()) == pytest.approx([0.0476, 0.3333], abs=1e-12)
    dots, band, rules = ax.collections
    assert np.asarray(dots.get_offsets()) == pytest.approx(np.array([[1.667, 0.0952]]), abs=1e-12)
    assert set(np.round(band.get_paths()[0].vertices[:, 0], 12)) == {0.333, 2.0}
    assert set(np.round(band.get_paths()[0].vertices[:, 1], 12)) == {0.0333, 0.0667}
    assert np.asarray(rules.get_segments()[0]) == pytest.approx(
        np.array([[2.333, 0.0143], [2.333, 0.1286]]), abs=1e-12
    )
    (note,) = ax.texts
    assert note.xy == pytest.approx((1.333, 0.0714), abs=1e-12)
    assert note.xyann == pytest.approx((2.667, 0.0857), abs=1e-12)
    assert list(log.get_lines()[0].get_ydata()) == pytest.approx([0.33333, 666.67], rel=1e-12)
    plt.close(fig)


def test_shown_of_an_array_or_a_list_is_the_array_rounded():
    got = plotting.shown(np.array([1.23456, -0.0000004, 2.6e-3]), 3)
    assert isinstance(got, np.ndarray) and got.dtype == np.float64
    assert got.tolist() == [1.235, 0.0, 0.003]
    assert plotting.shown([0.125, 10.0], 2).tolist() == [0.12, 10.0]


def test_a_log_axis_line_with_a_gap_or_in_float32_is_rounded_like_float64_data():
    """On a log axis each value is rounded to 5 significant digits of itself: a missing value
    (None) is a gap (NaN) and the line is still rounded; float32 data gives the float64 values
    of those digits, the same as the float64 data would."""
    fig, ax = plt.subplots()
    ax.set_yscale("log")
    (gap,) = ax.plot([1.0, 2.0], [1.23456789123, None])
    (single,) = ax.plot([1.0, 2.0], np.array([1.23456789, 3.33333333], dtype=np.float32))
    as64 = np.array([1.23456789, 3.33333333], dtype=np.float32).astype(np.float64)
    plotting.round_figure(fig)
    plt.close(fig)
    y = gap.get_data(orig=True)[1]
    assert y.dtype == np.float64 and np.isnan(y[1])
    assert y[0] == plotting._per_value([1.23456789123], 5)[0] == pytest.approx(1.2346, rel=1e-15)
    y = single.get_data(orig=True)[1]
    assert y.dtype == np.float64 and y.tolist() == plotting._per_value(as64, 5).tolist()
    assert y.tolist() == pytest.approx([1.2346, 3.3333], rel=1e-15)


def test_a_saved_figure_s_csv_has_unix_line_ends_on_every_system(tmp_path, monkeypatch):
    """The CSV beside a figure ends its lines with "\\n" even where the system's line end is
    "\\r\\n" (Windows), so it is the same file, byte for byte, everywhere."""
    import os

    monkeypatch.setattr(os, "linesep", "\r\n")
    fig = plt.figure(figsize=(1.0, 1.0), dpi=20)
    plotting.save_figure(
        fig, "fig9_ends", pd.DataFrame({"x": [0.5, 1.0], "n": ["a", "b"]}), tmp_path
    )
    plt.close(fig)
    assert (tmp_path / "fig9_ends.csv").read_bytes() == b"x,n\n0.5,a\n1,b\n"
