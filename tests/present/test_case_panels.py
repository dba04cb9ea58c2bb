"""What a reader sees on a case's panels (pedthrow.present.plotting.plot_case,
plot_energy_split, mark_printed): each line's colour, marker, data and label, the axes'
labels and limits, and the energy dots at their values."""

import matplotlib

matplotlib.use("Agg")

import matplotlib.pyplot as plt
import numpy as np
import pytest
from matplotlib.layout_engine import ConstrainedLayoutEngine

from pedthrow import data
from pedthrow.model.energy import energy_account
from pedthrow.model.throw import throw, trajectory, vehicle_path
from pedthrow.paper.sheet import inputs_from_sheet
from pedthrow.present import plotting

SHEET_A = inputs_from_sheet(data.sheet("appendix_a"))


@pytest.fixture(autouse=True)
def _close():
    yield
    plt.close("all")


def test_the_path_and_time_panels_draw_each_phase_and_body_with_its_colour_and_label():
    run = throw(**SHEET_A)
    _fig, (ax_path, ax_time) = plt.subplots(1, 2)
    frame = plotting.plot_case(ax_path, ax_time, run)
    ped, veh = trajectory(run), vehicle_path(run)
    path = [(ln.get_label(), ln.get_color(), ln.get_marker()) for ln in ax_path.lines]
    assert path == [
        ("pedestrian: contact", "0.5", "None"),
        ("pedestrian: flight", "C0", "None"),
        ("pedestrian: slide", "C1", "None"),
        ("vehicle at rest", "C3", "s"),
    ]
    for ln, phase in zip(ax_path.lines, ("contact", "flight", "slide"), strict=False):
        sel = ped["phase"] == phase
        assert np.array_equal(ln.get_xdata(), ped["x"][sel])
        assert np.array_equal(ln.get_ydata(), ped["y"][sel])
    rest = ax_path.lines[3]
    assert (list(rest.get_xdata()), list(rest.get_ydata())) == ([float(run.vehicle_travel)], [0.0])
    assert ax_path.get_xlabel() == "x, m (from first contact)"
    assert ax_path.get_ylabel() == "height of pedestrian cg, m"
    assert ax_path.get_title() == (
        f"$s_p$ = {float(run.throw_distance):.2f} m, d = {float(run.rest_gap):.2f} m"
    )
    assert ax_path.get_legend()._loc == 1  # upper right
    time = [(ln.get_label(), ln.get_color()) for ln in ax_time.lines]
    assert time == [("pedestrian", "C0"), ("vehicle front", "C3")]
    assert np.array_equal(ax_time.lines[1].get_xdata(), veh["t"])
    assert np.array_equal(ax_time.lines[1].get_ydata(), veh["x"])
    assert (ax_time.get_xlabel(), ax_time.get_ylabel()) == ("time from first contact, s", "x, m")
    assert ax_time.get_legend()._loc == 4  # lower right
    # the data: both bodies, the vehicle on the road
    assert list(frame.columns) == ["body", "phase", "t_s", "x_m", "y_m"]
    n = len(ped["t"])
    assert frame.body.tolist() == ["pedestrian"] * n + ["vehicle"] * len(veh["t"])
    vehicle = frame[frame.body == "vehicle"]
    assert np.array_equal(vehicle.t_s, veh["t"]) and np.array_equal(vehicle.x_m, veh["x"])
    assert (vehicle.y_m == 0).all() and (vehicle.phase == "").all()
    assert np.array_equal(frame.t_s[:n], ped["t"]) and np.array_equal(frame.y_m[:n], ped["y"])
    assert list(frame.index) == list(range(len(frame)))


def test_on_a_grade_the_path_panel_says_its_axes_are_along_and_above_the_road():
    run = throw(**SHEET_A, road_grade=np.radians(5.0))
    _fig, (ax_path, ax_time) = plt.subplots(1, 2)
    plotting.plot_case(ax_path, ax_time, run, title="mine")
    assert ax_path.get_xlabel() == "x along the road, m (from first contact)"
    assert ax_path.get_ylabel() == "pedestrian cg above the road, m"
    assert ax_path.get_title() == "mine"


def test_printed_values_are_large_open_diamonds_in_the_given_colour():
    _fig, ax = plt.subplots()
    plotting.mark_printed(ax, [1.0, 2.0], [3.0, 4.0], color="C3")
    plotting.mark_printed(ax, [5.0], [6.0], label="Table 1")
    a, b = ax.lines
    assert (a.get_linestyle(), a.get_marker(), a.get_markersize()) == ("None", "D", 10)
    assert (a.get_markerfacecolor(), a.get_markeredgecolor(), a.get_markeredgewidth()) == (
        "none",
        "C3",
        1.8,
    )
    assert (a.get_label(), a.get_zorder()) == ("printed in the paper", 5)
    assert list(a.get_xdata()) == [1.0, 2.0] and list(a.get_ydata()) == [3.0, 4.0]
    assert (b.get_label(), b.get_markeredgecolor()) == ("Table 1", "k")


def test_each_energy_term_is_a_dot_at_its_percentage_sources_above_a_grey_rule():
    run = throw(**SHEET_A)
    m_c, m_p = SHEET_A["vehicle_mass"], SHEET_A["pedestrian_mass"]
    _fig, ax = plt.subplots()
    table = plotting.plot_energy_split(ax, run, m_c, m_p)
    rows = plotting.energy_rows(energy_account(run, m_c, m_p))
    n = len(rows)
    assert ax.get_ylim() == (-0.7, n - 0.3)
    dots = [ln for ln in ax.lines if ln.get_marker() == "o"]
    assert len(dots) == n  # a complete case: every term drawn
    y = np.arange(n)[::-1]
    colours = {"source": "C2", "sink": "C3"}
    for dot, r, yi in zip(dots, rows.itertuples(), y, strict=True):
        assert list(dot.get_ydata()) == [yi]
        assert dot.get_xdata()[0] == pytest.approx(r.percent_of_vehicle_ke, rel=1e-12)
        assert (dot.get_color(), dot.get_markersize()) == (colours[r.side], 4.5)
    sources = int((rows.side == "source").sum())
    (rule,) = [ln for ln in ax.lines if list(ln.get_xdata()) == [0, 1]]
    assert list(rule.get_ydata()) == [y[sources - 1] - 0.5] * 2
    assert (rule.get_color(), rule.get_linewidth()) == ("0.6", 0.8)
    ticks = ax.get_yticklabels()
    assert [t.get_text() for t in ticks] == [f"{r.side}: {r.label}" for r in rows.itertuples()]
    assert [t.get_color() for t in ticks] == [colours[s] for s in rows.side]
    assert ax.get_xscale() == "log"
    known = rows.percent_of_vehicle_ke[rows.percent_of_vehicle_ke > 1e-9]
    floor = min(max(10.0 ** np.floor(np.log10(known.min())), 1e-4), 0.1)
    assert ax.get_xlim() == pytest.approx((floor / 1.5, 100.0 * 12.0))
    assert table.attrs["relative_residual"] == pytest.approx(0.0, abs=1e-12)
    assert list(table.columns) == list(energy_account(run, m_c, m_p).table().columns)


def test_the_case_figure_has_path_and_time_side_by_side_over_the_energy_account():
    run = throw(**SHEET_A)
    fig, (frame, split) = plotting.case_figure(
        run, SHEET_A["vehicle_mass"], SHEET_A["pedestrian_mass"], title="case"
    )
    ax_path, ax_time, ax_energy = fig.axes
    spans = [
        (ax.get_subplotspec().rowspan, ax.get_subplotspec().colspan)
        for ax in (ax_path, ax_time, ax_energy)
    ]
    grid = ax_path.get_subplotspec().get_gridspec()
    assert list(grid.get_height_ratios()) == [3, 3, 3.4]
    assert tuple(fig.get_size_inches()) == (9.0, 9.0)
    assert spans == [
        (range(0, 2), range(0, 1)),
        (range(0, 2), range(1, 2)),
        (range(2, 3), range(0, 2)),
    ]
    fig.canvas.draw()
    path, time, energy = (ax.get_position() for ax in (ax_path, ax_time, ax_energy))
    assert path.height == pytest.approx(time.height, rel=0.05)  # the same two rows
    assert path.y1 == pytest.approx(time.y1, abs=0.02) and path.y0 > energy.y1
    assert ax_path.get_xlabel() == "x, m (from first contact)" and len(frame) and len(split)
    # laid out by constrained layout: labels and titles kept apart, none cut at the edges
    assert isinstance(fig.get_layout_engine(), ConstrainedLayoutEngine)


def test_each_value_is_written_right_of_its_dot_and_an_exact_zero_at_the_axis_floor():
    """Appendix B (no braking during contact): its contact terms are exactly zero, written
    "0 %" at the floor of the axis without a dot; every other value beside its dot, 4 pt to
    its right, in its side's colour at 7 pt."""
    from matplotlib.text import Annotation

    sheet_b = inputs_from_sheet(data.sheet("appendix_b"))
    run = throw(**sheet_b)
    m_c, m_p = sheet_b["vehicle_mass"], sheet_b["pedestrian_mass"]
    _fig, ax = plt.subplots()
    plotting.plot_energy_split(ax, run, m_c, m_p)
    rows = plotting.energy_rows(energy_account(run, m_c, m_p))
    y = np.arange(len(rows))[::-1]
    colours = {"source": "C2", "sink": "C3"}
    floor = ax.get_xlim()[0] * 1.5
    zero = rows.percent_of_vehicle_ke < 1e-9
    assert zero.sum() >= 2
    notes = [t for t in ax.texts if not isinstance(t, Annotation)]
    assert [
        (t.get_text(), t.get_va(), t.get_ha(), t.get_fontsize(), t.get_color()) for t in notes
    ] == [("  0 %", "center", "left", 7, colours[side]) for side in rows.side[zero]]
    for t, yi in zip(notes, y[zero.to_numpy()], strict=True):
        assert t.get_position() == pytest.approx((floor, yi), rel=1e-12)
    values = [t for t in ax.texts if isinstance(t, Annotation)]
    drawn = rows[~zero]
    assert len(values) == len(drawn)
    for t, r, yi in zip(values, drawn.itertuples(), y[~zero.to_numpy()], strict=True):
        assert t.xy == pytest.approx((max(r.percent_of_vehicle_ke, floor), yi), rel=1e-12)
        assert (t.xyann, t.anncoords) == ((4, 0), "offset points")
        assert (t.get_va(), t.get_ha(), t.get_fontsize(), t.get_color()) == (
            "center",
            "left",
            7,
            colours[r.side],
        )
