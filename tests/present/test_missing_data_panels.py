"""A panel of the paper's multibody sections without its data says what is missing, why and
how to add it (pedthrow.present.plotting.plot_vs_speed, waiting_panel): no empty axes."""

import matplotlib

matplotlib.use("Agg")

import matplotlib.pyplot as plt
import pandas as pd
import pytest

from pedthrow.present import plotting


@pytest.fixture(autouse=True)
def _close():
    yield
    plt.close("all")


def _text(ax) -> str:
    return " ".join(" ".join(t.get_text() for t in ax.texts).split())


def test_a_panel_without_fitted_rows_names_each_missing_case_and_what_else_is_not_printed():
    results = pd.DataFrame(
        {
            "pedestrian": ["child", "child", "adult"],
            "speed_kmh": [30.0, 40.0, 30.0],
            "status": [
                "missing: MADYMO launch speed, MADYMO throw distance, launch height",
                "missing: MADYMO launch speed",
                "missing: MADYMO launch angle, bonnet edge height",
            ],
            "launch_speed": [float("nan")] * 3,
        }
    )
    _fig, ax = plt.subplots()
    assert plotting.plot_vs_speed(ax, results, "launch_speed") == 0
    assert not ax.lines and not ax.axison
    text = _text(ax)
    assert "WAITING FOR DATA" in text
    assert (
        "Missing: MADYMO launch speed, angle and throw distance for child at 30, 40 km/h; "
        "adult at 30 km/h; also not printed: launch height, bonnet edge height "
        "Why: the multibody results of Hamacher, Eckstein & Paas (IRCOBI 2012) are not "
        "available to this project; Brach quotes only Table 1's case "
        "To add: fill in data/madymo_hamacher2012.csv"
    ) in text


def _some_fitted(status):
    return pd.DataFrame(
        {
            "pedestrian": ["male50", "male50", "male95", "male95"],
            "speed_kmh": [20.0, 30.0, 20.0, 27.5],
            "status": status,
            "restitution": [0.3, 0.4, 0.2, 0.3],
        }
    )


def test_a_panel_with_some_fitted_rows_draws_them_and_names_the_rest_in_its_corner():
    results = _some_fitted(["fitted", "fitted", "missing: MADYMO values", "missing: MADYMO values"])
    _fig, ax = plt.subplots()
    n = plotting.plot_vs_speed(ax, results, "restitution", source="runs.csv", color="C5")
    assert n == 2
    (line,) = ax.lines
    assert list(line.get_xdata()) == [20.0, 30.0] and list(line.get_ydata()) == [0.3, 0.4]
    assert (line.get_color(), line.get_marker(), line.get_label()) == ("C5", "o", "male50")
    (note,) = ax.texts
    assert (
        note.get_text() == "no data for 2 of 4 cases:\nmale95 20 km/h, male95 27.5 km/h\n(runs.csv)"
    )
    assert note.get_position() == (0.02, 0.97) and note.get_transform() == ax.transAxes
    assert (note.get_va(), note.get_ha(), note.get_fontsize(), note.get_color()) == (
        "top",
        "left",
        8,
        "0.35",
    )


def test_rows_with_data_that_were_not_fitted_are_called_not_fitted():
    results = _some_fitted(["fitted", "unfittable", "fitted", "missing: x"])
    _fig, ax = plt.subplots()
    assert plotting.plot_vs_speed(ax, results, "restitution", label="{pedestrian} runs") == 2
    assert [ln.get_label() for ln in ax.lines] == ["male50 runs", "male95 runs"]
    assert [ln.get_color() for ln in ax.lines] == ["C0", "C1"]
    assert ax.texts[0].get_text().startswith("not fitted for 2 of 4 cases:\n")
    assert ax.texts[0].get_text().endswith("\n(data/madymo_hamacher2012.csv)")


def test_the_waiting_panel_is_a_framed_box_with_its_heading_and_three_paragraphs():
    _fig, ax = plt.subplots(figsize=(6.0, 4.0))
    plotting.waiting_panel(ax, what="the runs", why="not published", how="add them")
    heading, body = ax.texts
    assert heading.get_text() == "WAITING FOR DATA"
    assert (heading.get_fontsize(), heading.get_fontweight(), heading.get_color()) == (
        12,
        "bold",
        "#8a5a00",
    )
    assert body.get_text() == "Missing: the runs\n\nWhy: not published\n\nTo add: add them"
    assert body.get_position() == (0.06, 0.78) and body.get_fontsize() == 9
    (box,) = ax.patches
    assert box.get_facecolor()[:3] == pytest.approx(matplotlib.colors.to_rgb("#fff4e0"))
    assert box.get_edgecolor()[:3] == pytest.approx(matplotlib.colors.to_rgb("#d08c00"))
    assert not ax.axison


def test_the_waiting_panel_wraps_its_text_to_the_axes_width():
    _fig, ax = plt.subplots(figsize=(3.0, 4.0))
    plotting.waiting_panel(ax, what="x " * 60, why="y")
    width = max(len(line) for line in ax.texts[1].get_text().splitlines())
    chars = max(30, int(0.85 * ax.get_position().width * 3.0 * 72 / (9.0 * 0.6)))
    assert chars - 5 < width <= chars


def test_the_waiting_panel_s_box_heading_and_text_are_placed_in_axes_fractions():
    _fig, ax = plt.subplots(figsize=(6.0, 4.0))
    plotting.waiting_panel(ax, what="the runs", why="not published")
    heading, body = ax.texts
    for text in (heading, body):
        assert text.get_transform() == ax.transAxes
    assert heading.get_position() == (0.5, 0.9)
    assert (heading.get_ha(), heading.get_va()) == ("center", "top")
    assert (body.get_ha(), body.get_va(), body.get_color()) == ("left", "top", "0.15")
    assert body.get_linespacing() == 1.3
    assert " ".join(body.get_text().split()).endswith(
        "To add: fill in data/madymo_hamacher2012.csv as data/README.md describes, then run "
        "make all"
    )
    (box,) = ax.patches
    assert box.get_transform() == ax.transAxes
    assert (box.get_x(), box.get_y(), box.get_width(), box.get_height()) == (0.02, 0.02, 0.96, 0.96)
    assert box.get_linewidth() == 1.2
    assert box.get_boxstyle().pad == 0.01 and type(box.get_boxstyle()).__name__ == "Round"


def test_fitted_lines_are_solid_unless_a_line_style_is_given():
    results = _some_fitted(["fitted"] * 4)
    _fig, ax = plt.subplots()
    plotting.plot_vs_speed(ax, results, "restitution", marker="s")
    plotting.plot_vs_speed(ax, results, "restitution", linestyle="--")
    assert [(ln.get_linestyle(), ln.get_marker()) for ln in ax.lines] == [
        ("-", "s"),
        ("-", "s"),
        ("--", "o"),
        ("--", "o"),
    ]
    assert [list(ln.get_xdata()) for ln in ax.lines[:2]] == [[20.0, 30.0], [20.0, 27.5]]
    assert not ax.texts  # nothing missing: no note
