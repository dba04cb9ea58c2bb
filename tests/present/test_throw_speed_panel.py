"""plotting.throw_speed_panel (notebook 08): each layer drawn from the data it is given, and
labelled as what it is."""

import matplotlib

matplotlib.use("agg")

import matplotlib.pyplot as plt
import numpy as np
import pandas as pd
import pytest

from pedthrow.present import plotting


def test_each_layer_is_drawn_from_its_data_and_labelled():
    s = np.array([5.0, 10.0, 20.0])
    model = pd.DataFrame(
        {"p05": [20.0, 30.0, 45.0], "p50": [25.0, 38.0, 55.0], "p95": [30, 46, 65]}
    )
    runs = pd.DataFrame({"throw_distance_m": [8.0, 15.0], "speed_kmh": [30.0, 40.0]})
    with plotting.style():
        fig, ax = plt.subplots()
        plotting.throw_speed_panel(
            ax,
            s,
            {
                "low": s,
                "mean": 2 * s,
                "high": 3 * s,
                "band_label": "evidence band",
                "mean_label": "evidence mean",
            },
            [("A", model, "C0", True), ("B", model + 5, "C3", False)],
            [(4 * s, ":", "C2", "a relation")],
            [(runs, "o", "the model's own runs")],
            xlim=(0, 25),
            ylim=(0, 100),
            title="panel",
        )
    labels = [h.get_label() for h in ax.get_legend_handles_labels()[0]]
    assert labels == [
        "evidence band",
        "evidence mean",
        "A: median",
        "A: 5–95 %",
        "B: median",
        "a relation",
        "the model's own runs",
    ]
    lines = {ln.get_label(): ln for ln in ax.get_lines()}
    assert np.array_equal(lines["evidence mean"].get_ydata(), 2 * s)
    assert np.array_equal(lines["A: median"].get_ydata(), model.p50)
    assert np.array_equal(lines["B: median"].get_ydata(), model.p50 + 5)
    assert np.array_equal(lines["a relation"].get_ydata(), 4 * s)
    runs_line = lines["the model's own runs"]
    assert np.array_equal(runs_line.get_xdata(), runs.throw_distance_m)  # S on x, speed on y
    assert np.array_equal(runs_line.get_ydata(), runs.speed_kmh)
    assert runs_line.get_markerfacecolor() == "none"  # open markers: the model's, not evidence
    assert ax.get_xlim() == (0, 25) and ax.get_ylim() == (0, 100)
    assert ax.get_xlabel() == "throw distance S, m" and ax.get_ylabel() == "impact speed, km/h"
    plt.close(fig)


def test_each_layer_has_its_colour_style_and_band_shading():
    from matplotlib.colors import to_rgba

    s = np.array([5.0, 10.0])
    model = pd.DataFrame({"p05": [20.0, 30.0], "p50": [25.0, 38.0], "p95": [30.0, 46.0]})
    runs = pd.DataFrame({"throw_distance_m": [8.0], "speed_kmh": [30.0]})
    evidence = {"low": s, "mean": 2 * s, "high": 3 * s, "band_label": "b", "mean_label": "m"}
    fig, ax = plt.subplots()
    plotting.throw_speed_panel(
        ax,
        s,
        evidence,
        [("A", model, "C0", True)],
        [(4 * s, "--", "C2", "Searle")],
        [(runs, "^", "runs")],
        xlim=(0, 25),
        ylim=(0, 100),
        title="the panel",
    )
    band, model_band = ax.collections
    assert band.get_facecolor()[0] == pytest.approx(to_rgba("0.85"))
    assert model_band.get_facecolor()[0] == pytest.approx(to_rgba("C0", 0.18))
    top = band.get_paths()[0].vertices
    assert set(np.round(top[:, 1], 9)) >= {5.0, 10.0, 15.0, 30.0}  # from low to high
    model_edges = model_band.get_paths()[0].vertices[:, 1]
    assert set(np.round(model_edges, 9)) == {20.0, 30.0, 46.0}  # from p05 to p95, not from 0
    lines = {ln.get_label(): ln for ln in ax.get_lines()}
    mean = lines["m"]
    assert (mean.get_color(), mean.get_linestyle(), mean.get_linewidth()) == ("k", "-", 2)
    assert np.array_equal(mean.get_xdata(), s)
    assert (lines["A: median"].get_color(), lines["A: median"].get_linestyle()) == ("C0", "-")
    assert (lines["Searle"].get_color(), lines["Searle"].get_linestyle()) == ("C2", "--")
    run = lines["runs"]
    assert (run.get_marker(), run.get_color(), run.get_linestyle()) == ("^", "C4", "None")
    assert ax.get_title() == "the panel"
    plt.close(fig)


def test_the_style_and_the_figures_folder(tmp_path):
    import matplotlib as mpl

    with plotting.style():
        assert mpl.rcParams["axes.spines.top"] is False and mpl.rcParams["font.size"] == 10
        assert mpl.rcParams["savefig.dpi"] == 150 and mpl.rcParams["pdf.fonttype"] == 42
        assert mpl.rcParams["legend.frameon"] is False and mpl.rcParams["axes.grid"] is True
    assert plotting.figures_dir(tmp_path / "new") == tmp_path / "new"
    assert (tmp_path / "new").is_dir()


def test_a_saved_figure_is_a_png_a_pdf_and_its_data(tmp_path):
    fig, ax = plt.subplots()
    ax.plot([0, 1], [0, 1])
    data = pd.DataFrame({"x": [0.0, 1.0 / 3.0], "label": ["a", "b"]})
    png = plotting.save_figure(fig, "fig9_test", data, tmp_path)
    assert png == tmp_path / "fig9_test.png"
    assert png.read_bytes()[:8] == b"\x89PNG\r\n\x1a\n"
    assert (tmp_path / "fig9_test.pdf").read_bytes()[:5] == b"%PDF-"
    assert (tmp_path / "fig9_test.csv").read_text() == "x,label\n0,a\n0.333333,b\n"
    plt.close(fig)


def test_a_saved_pdf_embeds_each_font_once_as_truetype_with_its_text(tmp_path):
    # A minus sign and μ are beyond Latin-1: with ps.fonttype 3, matplotlib 3.11's PDF
    # backend put them in a second subset of DejaVu Sans, embedded (and subset) twice.
    from pypdf import PdfReader

    with plotting.style():
        fig, ax = plt.subplots()
        ax.plot([-1.0, 1.0], [-2.0, 2.0])
        ax.set_xlabel("speed (km/h)")
        ax.set_ylabel("μ, γ −1")
        plotting.save_figure(fig, "fig9_fonts", pd.DataFrame({"x": [0.0]}), tmp_path)
        plt.close(fig)
    reader = PdfReader(tmp_path / "fig9_fonts.pdf")
    (page,) = reader.pages
    fonts = [f.get_object() for f in page["/Resources"]["/Font"].values()]
    names = [str(f["/BaseFont"]).split("+", 1)[1] for f in fonts]
    assert names == ["DejaVuSans"]
    (descendant,) = fonts[0]["/DescendantFonts"]
    assert descendant.get_object()["/Subtype"] == "/CIDFontType2"  # TrueType, not Type 3
    text = page.extract_text()
    assert "speed (km/h)" in text and "μ, γ −1" in text and "−1.0" in text


def test_a_percentage_is_written_to_three_significant_figures_without_an_exponent():
    assert [plotting._percent(v) for v in (100.0, 3.8712, 0.012345, 0, 250.4)] == [
        "100",
        "3.87",
        "0.0123",
        "0",
        "250",
    ]
