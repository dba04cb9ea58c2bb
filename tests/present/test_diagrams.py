"""pedthrow.present.diagrams draws what the package computes (Agg backend, no display)."""

import matplotlib

matplotlib.use("Agg")

import matplotlib.pyplot as plt
import numpy as np
import pytest

from pedthrow import data
from pedthrow.model.impact import impact
from pedthrow.model.throw import throw
from pedthrow.paper.sheet import inputs_from_sheet
from pedthrow.present import diagrams

SHEET_A = inputs_from_sheet(data.sheet("appendix_a"))
SHEET_B = inputs_from_sheet(data.sheet("appendix_b"))


@pytest.fixture(autouse=True)
def _close():
    yield
    plt.close("all")


def test_the_impulse_arrows_close_p_n_then_p_t_dashed_onto_p():
    """Appendix A has a tangential impulse: P_t is the one dashed arrow, drawn from the tip of
    an arrow from the origin (P_n) to the tip of another (P)."""
    _fig, ax = plt.subplots()
    diagrams.draw_impulses(ax, throw(**SHEET_A).impact)
    arrows = [
        (np.asarray(a.xyann, float), np.asarray(a.xy, float), a.arrow_patch.get_linestyle())
        for a in ax.texts
        if getattr(a, "arrow_patch", None) is not None
    ]
    dashed = [(tail, tip) for tail, tip, ls in arrows if ls == "--"]
    assert len(dashed) == 1
    tail, tip = dashed[0]
    assert np.isfinite(np.r_[tail, tip]).all() and not np.allclose(tail, tip)
    from_origin = [h for t, h, ls in arrows if ls == "-" and np.allclose(t, 0)]
    assert any(np.allclose(h, tail) for h in from_origin)  # P_n's tip
    assert any(np.allclose(h, tip) for h in from_origin)  # P's tip


@pytest.mark.parametrize("inputs", [SHEET_A, SHEET_B], ids=["Appendix A", "Appendix B"])
def test_impulse_vectors_are_the_package_s(inputs):
    run = throw(**inputs)
    _fig, ax = plt.subplots()
    frame = diagrams.draw_impulses(ax, run.impact).set_index("vector")
    p = frame.loc["P"]
    # the resultant impulse on the pedestrian is its momentum: m_p V_p, at the launch angle
    assert np.arctan2(p.y, p.x) == pytest.approx(float(run.launch_angle), abs=1e-12)
    assert p.magnitude == pytest.approx(
        inputs["pedestrian_mass"] * float(run.launch_speed), rel=1e-12
    )
    assert frame.loc["P_t", "magnitude"] == pytest.approx(
        inputs["impulse_ratio"] * frame.loc["P_n", "magnitude"], rel=1e-12, abs=1e-12
    )
    n = frame.loc["n (unit)"]
    assert np.arctan2(n.y, n.x) == pytest.approx(inputs["impact_angle"], abs=1e-12)
    texts = " ".join(t.get_text() for t in ax.texts)
    assert f"θ = γ − atan μ = {float(run.launch_angle_deg):.1f}°" in texts


def test_velocities_are_the_package_s():
    run = throw(**SHEET_A)
    _fig, ax = plt.subplots()
    frame = diagrams.draw_velocities(ax, run.impact, SHEET_A["vehicle_speed"]).set_index("vector")
    assert frame.loc["pedestrian after", "magnitude"] == pytest.approx(float(run.launch_speed))
    assert frame.loc["vehicle after (x)", "x"] == pytest.approx(float(run.vehicle_speed_after))


def test_a_diagram_is_for_one_case():
    many = impact(10.0, 1000.0, 50.0, np.radians([10.0, 20.0]), 0.5, 0.1)
    _fig, ax = plt.subplots()
    with pytest.raises(ValueError, match="one case"):
        diagrams.draw_impulses(ax, many)


def test_energy_against_mu_peaks_at_mu_c_and_ends_at_zero():
    _fig, ax = plt.subplots()
    gamma = np.radians(70.0)
    frame = diagrams.plot_ke_loss_vs_mu(ax, 12.0, 1500.0, 70.0, gamma, [0.2, 0.8], n=2001)
    for e, curve in frame.groupby("restitution"):
        peak = curve.loc[curve["ke_loss_J"].idxmax(), "impulse_ratio"]
        step = curve["impulse_ratio"].diff().max()
        assert peak == pytest.approx(np.tan(gamma) / (1 + e), abs=step)
        assert curve["ke_loss_J"].iloc[-1] == pytest.approx(0.0, abs=1e-9)
        assert curve["percent_of_relative_ke"].max() <= 100.0


def test_energy_against_mu_is_drawn_in_percent_of_half_reduced_mass_v_squared():
    """Eq 5's loss as a share of the relative kinetic energy ½ m̄ v_c², m̄ = m_c m_p/(m_c + m_p)."""
    _fig, ax = plt.subplots()
    frame = diagrams.plot_ke_loss_vs_mu(ax, 12.0, 1500.0, 70.0, np.radians(70.0), [0.2], n=51)
    relative_ke = 0.5 * (1500.0 * 70.0 / 1570.0) * 12.0**2
    expected = 100.0 * frame["ke_loss_J"] / relative_ke
    np.testing.assert_allclose(frame["percent_of_relative_ke"], expected, rtol=1e-12)
    np.testing.assert_allclose(ax.lines[0].get_ydata(), expected, rtol=1e-12)  # the curve drawn
    assert ax.get_ylabel() == "Eq 5 loss, % of ½ m̄ v_c²"


def test_explorer_figure_has_every_panel():
    run, ref = throw(**SHEET_A), throw(**SHEET_B)
    fig, (path, diagram, energy) = diagrams.explorer_figure(
        run,
        SHEET_A["vehicle_speed"],
        SHEET_A["vehicle_mass"],
        SHEET_A["pedestrian_mass"],
        reference=ref,
        reference_label="reference: Appendix B",
    )
    assert len(fig.axes) == 5
    assert set(diagram["panel"]) == {"impulses", "velocities"}
    assert "reference P" in set(diagram["vector"])
    assert len(path) and len(energy)
    labels = [t.get_text() for ax in fig.axes if ax.get_legend() for t in ax.get_legend().texts]
    assert "reference: Appendix B" in labels


def _lines(ax):
    """The lines of ``ax`` as (x data, y data, line) with the data as float arrays."""
    return [
        (np.asarray(ln.get_xdata(), float), np.asarray(ln.get_ydata(), float), ln)
        for ln in ax.lines
    ]


def test_angle_arcs_are_thin_lines_at_their_radii_thinner_than_the_surface():
    """γ, atan μ and θ are marked by arcs about the contact point (radii 0.3, 0.22, 0.7),
    drawn alike and thinner than the contact surface, so they read as annotations."""
    run = throw(**SHEET_A)
    _fig, ax = plt.subplots()
    diagrams.draw_impulses(ax, run.impact)
    lines = _lines(ax)
    arcs = [(np.hypot(x, y), ln) for x, y, ln in lines if len(x) == 40]
    assert sorted(round(float(r.mean()), 6) for r, _ in arcs) == [0.22, 0.3, 0.7]
    assert all(np.ptp(r) < 1e-12 for r, _ in arcs)  # circular about the contact point
    (surface,) = [ln for x, y, ln in lines if len(x) == 2 and ln.get_color() == "0.3"]
    widths = {ln.get_linewidth() for _, ln in arcs}
    assert len(widths) == 1 and widths.pop() < surface.get_linewidth()


def test_the_horizontal_and_the_vertical_through_the_contact_are_drawn_alike():
    """The two reference directions γ and θ are measured from: the same grey dotted line,
    thinner than the contact surface."""
    _fig, ax = plt.subplots()
    diagrams.draw_impulses(ax, throw(**SHEET_A).impact)
    lines = _lines(ax)
    (horizontal,) = [ln for x, y, ln in lines if list(x) == [0, 1.3] and list(y) == [0, 0]]
    (vertical,) = [ln for x, y, ln in lines if list(x) == [0, 0] and list(y) == [0, 0.8]]
    (surface,) = [ln for x, y, ln in lines if len(x) == 2 and ln.get_color() == "0.3"]
    for line in (horizontal, vertical):
        assert (line.get_color(), line.get_linestyle()) == ("0.6", ":")
    assert vertical.get_linewidth() == horizontal.get_linewidth() < surface.get_linewidth()


def _explorer_a_over_b(**kw):
    """Appendix A's run in the explorer figure with Appendix B's as the reference."""
    run, ref = throw(**SHEET_A), throw(**SHEET_B)
    fig, _ = diagrams.explorer_figure(
        run,
        SHEET_A["vehicle_speed"],
        SHEET_A["vehicle_mass"],
        SHEET_A["pedestrian_mass"],
        reference=ref,
        **kw,
    )
    return run, ref, fig


def test_the_explorer_draws_the_reference_in_both_panels_with_its_vehicle_at_rest():
    """The reference case: named in the path panel's legend and the timing panel's, and its
    vehicle's rest position marked on the road at its own travel."""
    run, ref, fig = _explorer_a_over_b(reference_label="reference: Appendix B")
    ax_path, ax_time = fig.axes[:2]
    for ax in (ax_path, ax_time):
        assert "reference: Appendix B" in [t.get_text() for t in ax.get_legend().texts]
    rest = [
        (x, y)
        for x, y, ln in _lines(ax_path)
        if ln.get_marker() == "s" and ln.get_markerfacecolor() == "white"
    ]
    assert len(rest) == 1
    assert (list(rest[0][0]), list(rest[0][1])) == ([float(ref.vehicle_travel)], [0.0])
    assert float(ref.vehicle_travel) != float(run.vehicle_travel)


def _text_overlaps(fig, ax):
    """Pairs of non-empty texts of ``ax`` whose drawn boxes overlap (by more than half a pixel)."""
    import itertools

    fig.canvas.draw()
    renderer = fig.canvas.get_renderer()
    boxes = [
        (t.get_text(), t.get_window_extent(renderer)) for t in ax.texts if t.get_text().strip()
    ]
    out = []
    for (a, ba), (b, bb) in itertools.combinations(boxes, 2):
        both = ba.intersection(ba, bb)
        if both is not None and both.width > 0.5 and both.height > 0.5:
            out.append((a, b))
    return out


ONEBOX_RUB = {**SHEET_B, "restitution": 0.5, "impulse_ratio": 0.05}  # explorer Try-it 1


@pytest.mark.parametrize(
    "inputs", [SHEET_A, SHEET_B, ONEBOX_RUB], ids=["Appendix A", "Appendix B", "OneBox, mu 0.05"]
)
@pytest.mark.parametrize("where", ["notebook 00", "explorer"])
def test_no_label_of_the_impulse_diagram_overlaps_another(inputs, where):
    run = throw(**inputs)
    if where == "notebook 00":  # diagrams.impact_diagram, as notebook 00 draws it
        fig, _ = diagrams.impact_diagram(run.impact, inputs["vehicle_speed"], title="t")
        ax = fig.axes[0]
    else:
        fig, _ = diagrams.explorer_figure(
            run, inputs["vehicle_speed"], inputs["vehicle_mass"], inputs["pedestrian_mass"]
        )
        ax = fig.axes[2]
    assert _text_overlaps(fig, ax) == []
    texts = [t.get_text() for t in ax.texts]
    speed = float(np.hypot(run.impact.pedestrian_vx, run.impact.pedestrian_vy))
    p = f"{speed * inputs['pedestrian_mass']:.0f}"  # |P| = m_p |V_p|, N s
    assert any(f"P = {p} N s" in t or f"P = $P_n$ = {p} N s" in t for t in texts), texts
    assert not any("-0.0°" in t for t in texts)  # no signed zero


def _arrows(ax):
    """The arrows of ``ax`` (annotations without text) as (tail, tip, width, style, colour)."""
    from matplotlib.colors import to_hex

    return [
        (
            tuple(np.round(a.xyann, 9)),
            tuple(np.round(a.xy, 9)),
            a.arrow_patch.get_linewidth(),
            a.arrow_patch.get_linestyle(),
            to_hex(a.arrow_patch.get_edgecolor()),
        )
        for a in ax.texts
        if isinstance(a, matplotlib.text.Annotation) and a.get_text() == ""
    ]


def test_the_impulse_table_names_each_vector_with_its_unit_and_the_axes_are_fixed():
    run, ref = throw(**SHEET_A), throw(**SHEET_B)
    _fig, ax = plt.subplots()
    frame = diagrams.draw_impulses(ax, run.impact, reference=ref.impact)
    assert list(frame.columns) == ["vector", "x", "y", "magnitude", "unit"]
    assert frame.vector.tolist() == [
        "n (unit)",
        "t (unit)",
        "P_n",
        "P_t",
        "P",
        "P_B (on vehicle)",
        "reference P",
    ]
    assert frame.unit.tolist() == ["-", "-", "N s", "N s", "N s", "N s", "N s"]
    pb = frame.set_index("vector").loc["P_B (on vehicle)"]
    assert (pb.x, pb.y, pb.magnitude) == (
        float(run.impact.braking_impulse),
        0.0,
        abs(float(run.impact.braking_impulse)),
    )
    assert ax.get_xlim() == (-1.15, 1.6) and ax.get_ylim() == (-1.5, 1.2)
    assert not ax.get_xticks().size and not ax.get_yticks().size
    assert ax.get_title() == "impulses on the pedestrian (μ = 1.67); dashed: reference"
    _fig, ax = plt.subplots()
    diagrams.draw_impulses(ax, run.impact, title="mine")
    assert ax.get_title() == "mine"


def test_each_impulse_arrow_has_its_colour_width_and_style_the_reference_thin_grey_dashed():
    run, ref = throw(**SHEET_A), throw(**SHEET_B)
    _fig, ax = plt.subplots()
    frame = diagrams.draw_impulses(ax, run.impact, reference=ref.impact).set_index("vector")
    k = 1.0 / frame.loc["P", "magnitude"]  # the resultant is drawn 1 unit long
    arrows = _arrows(ax)
    styles = [a[2:] for a in arrows]
    assert styles == [
        (1.0, "-", "#1f77b4"),  # n
        (1.0, "-", "#2ca02c"),  # t
        (2.0, "-", "#1f77b4"),  # P_n
        (2.0, "--", "#2ca02c"),  # P_t, from P_n's tip
        (2.6, "-", "#d62728"),  # P
        (1.4, "--", "#999999"),  # the reference
    ]
    tip = arrows[-1][1]
    assert tip == pytest.approx(
        (k * frame.loc["reference P", "x"], k * frame.loc["reference P", "y"]), abs=1e-9
    )
    assert arrows[4][1] == pytest.approx((k * frame.loc["P", "x"], k * frame.loc["P", "y"]))
    assert all(
        a.arrow_patch.get_arrowstyle().__class__.__name__ == "CurveFilledB"
        for a in ax.texts
        if isinstance(a, matplotlib.text.Annotation) and not a.get_text()
    )


def test_the_impulse_labels_are_in_their_vector_s_colour_p_n_at_its_tip_atan_mu_inside():
    """Appendix A (atan μ 59°, room inside the triangle of P_n, P_t and P): the name of P_n
    at P_n's tip, "atan μ" at the triangle's centroid, both in their vector's colour."""
    from matplotlib.colors import to_hex

    run = throw(**SHEET_A)
    _fig, ax = plt.subplots()
    frame = diagrams.draw_impulses(ax, run.impact).set_index("vector")
    k = 1.0 / frame.loc["P", "magnitude"]  # the resultant is drawn 1 unit long
    p_n_tip = k * frame.loc["P_n", ["x", "y"]].to_numpy(float)
    p_tip = k * frame.loc["P", ["x", "y"]].to_numpy(float)
    labels = {
        t.get_text(): (t.get_position(), to_hex(t.get_color()))
        for t in ax.texts
        if not isinstance(t, matplotlib.text.Annotation)
    }
    (where, colour) = labels["$P_n$ "]
    assert where == pytest.approx(tuple(p_n_tip), abs=1e-9) and colour == "#1f77b4"
    (where, colour) = labels["atan μ"]
    assert where == pytest.approx(tuple((p_n_tip + p_tip) / 3.0), abs=1e-9)
    assert colour == "#d62728"  # P's red, as its arc
    assert labels["$P_t$ = μ$P_n$"][1] == "#2ca02c" and labels[" P"][1] == "#d62728"


def test_angles_under_12_degrees_are_drawn_but_named_only_in_the_caption():
    run = throw(**ONEBOX_RUB)  # γ 0°, θ = −atan 0.05 ≈ −2.9°
    _fig, ax = plt.subplots()
    diagrams.draw_impulses(ax, run.impact)
    labels = [t.get_text() for t in ax.texts]
    assert "θ" not in labels and "γ" not in labels and "atan μ" not in labels
    arcs = [ln for ln in ax.lines if len(ln.get_xdata()) == 40]
    assert len(arcs) == 2  # θ and atan μ drawn; γ = 0 has no arc
    assert labels[-1].endswith("θ = γ − atan μ = -2.9°  (the launch)")
    _fig, ax = plt.subplots()
    diagrams.draw_impulses(ax, throw(**SHEET_A).impact)
    labels = [t.get_text() for t in ax.texts]
    assert {"θ", "γ", "atan μ"} <= set(labels)


def test_the_velocity_diagram_labels_each_speed_below_or_beside_its_arrow():
    run = throw(**SHEET_A)
    v = SHEET_A["vehicle_speed"]
    _fig, ax = plt.subplots()
    frame = diagrams.draw_velocities(ax, run.impact, v)
    assert list(frame.columns) == ["vector", "x", "y", "magnitude"]
    assert frame.vector.tolist() == [
        "vehicle before",
        "vehicle after (x)",
        "vehicle after (point-mass y)",
        "pedestrian after",
    ]
    texts = [(t.get_text(), t.get_position()) for t in ax.texts if t.get_text()]
    vcx = float(run.impact.vehicle_vx)
    speed = float(run.launch_speed)
    assert [t for t, _ in texts] == [
        f"vehicle before: {v:.2f} m/s",
        f"vehicle after: {vcx:.2f} m/s",
        f"pedestrian after: {speed:.2f} m/s",
    ]
    off = 0.07 * v
    assert texts[0][1] == pytest.approx((v, -1.8 * off))
    assert texts[1][1] == pytest.approx((vcx, -4.0 * off))
    styles = [a[2:] for a in _arrows(ax)]
    assert styles == [(1.2, ":", "#404040"), (2.0, "-", "#404040"), (2.0, "-", "#ff7f0e")]
    tails = [a[0] for a in _arrows(ax)]
    assert np.allclose(tails, [(0, -1.4 * off), (0, -3.6 * off), (0, 0)], rtol=0, atol=1e-9)
    vpy = float(run.impact.pedestrian_vy)
    assert ax.get_xlim() == pytest.approx(
        (-0.05 * v, 1.15 * max(v, float(run.impact.pedestrian_vx), vcx))
    )
    assert ax.get_ylim() == pytest.approx((min(vpy, 0) - 5.6 * off, max(vpy, 0) + 0.25 * v))
    assert (ax.get_xlabel(), ax.get_ylabel()) == ("velocity x, m/s", "velocity y, m/s")
    assert ax.get_title() == "velocities (the vehicle's along x, drawn below)"


def test_the_impact_diagram_stacks_both_tables_with_their_panel_and_unit():
    run = throw(**SHEET_A)
    fig, data_ = diagrams.impact_diagram(run.impact, SHEET_A["vehicle_speed"], title="case")
    assert fig._suptitle.get_text() == "case"
    assert data_.panel.tolist() == ["impulses"] * 6 + ["velocities"] * 4
    assert data_.unit.tolist()[6:] == ["m/s"] * 4
    assert tuple(fig.get_size_inches()) == (9.5, 4.2)


def test_the_energy_against_mu_legend_and_markers():
    _fig, ax = plt.subplots()
    frame = diagrams.plot_ke_loss_vs_mu(
        ax, 12.0, 1500.0, 70.0, np.radians(70.0), [0, 1], mark=(0.5, 0.3, "the fit"), n=11
    )
    assert (
        frame.restitution.dtype == float and frame.restitution.tolist() == [0.0] * 11 + [1.0] * 11
    )
    legend = ax.get_legend()
    handles = {
        t.get_text(): h for t, h in zip(legend.get_texts(), legend.legend_handles, strict=True)
    }
    assert list(handles) == ["e = 0", "e = 1", "μ_c: the peak", "μ_max: zero loss", "the fit"]
    peak, zero, fit = handles["μ_c: the peak"], handles["μ_max: zero loss"], handles["the fit"]
    assert (peak.get_marker(), peak.get_color()) == ("o", "0.3")
    assert (zero.get_marker(), zero.get_color(), zero.get_markerfacecolor()) == (
        "s",
        "0.3",
        "white",
    )
    assert (fit.get_marker(), fit.get_color(), fit.get_markersize()) == ("*", "k", 11)
    assert ax.get_title() == "energy lost in the contact against μ, γ = 70.0°"
    assert ax.get_xlabel() == "impulse ratio μ"
    assert frame.impulse_ratio.iloc[0] == 0.0 and len(frame) == 22


def test_the_explorer_figure_grid_and_the_reference_vehicle_against_time():
    from pedthrow.model.throw import vehicle_path

    _, ref, fig = _explorer_a_over_b(title="explorer")
    grid = fig.axes[0].get_subplotspec().get_gridspec()
    assert list(grid.get_width_ratios()) == [1.0, 1.0, 1.4]
    assert list(grid.get_height_ratios()) == [3, 3, 2.6]
    assert tuple(fig.get_size_inches()) == (11.5, 10.0)
    assert fig._suptitle.get_text() == "explorer" and fig._suptitle.get_fontsize() == 11
    ax_time = fig.axes[1]
    veh = vehicle_path(ref)
    dotted = [ln for ln in ax_time.lines if ln.get_linestyle() == ":"]
    assert len(dotted) == 1
    assert np.array_equal(dotted[0].get_xdata(), veh["t"]) and np.array_equal(
        dotted[0].get_ydata(), veh["x"]
    )
    assert (dotted[0].get_color(), dotted[0].get_linewidth()) == ("0.55", 1.2)


def _labels(ax):
    """The plain texts of ``ax`` (no annotations) by their text."""
    return {t.get_text(): t for t in ax.texts if not isinstance(t, matplotlib.text.Annotation)}


@pytest.mark.parametrize(
    ("inputs", "va"),
    [(ONEBOX_RUB, "bottom"), ({**SHEET_A, "impulse_ratio": 0.1}, "center")],
    ids=["OneBox, mu 0.05 (n along x)", "Appendix A, mu 0.1 (n steep)"],
)
def test_in_a_thin_triangle_p_n_is_named_beside_its_middle_and_p_t_below_its_tip(inputs, va):
    """atan μ under 25°: the name of P_n half-way along it, 0.07 off it against t (above it
    when n points forward, beside it when n is steep), P_t's name 0.12 along t below P's tip."""
    from matplotlib.colors import to_hex

    run = throw(**inputs)
    _fig, ax = plt.subplots()
    frame = diagrams.draw_impulses(ax, run.impact).set_index("vector")
    k = 1.0 / frame.loc["P", "magnitude"]
    n = frame.loc["n (unit)", ["x", "y"]].to_numpy(float)
    t = frame.loc["t (unit)", ["x", "y"]].to_numpy(float)
    p_n = k * frame.loc["P_n", ["x", "y"]].to_numpy(float)
    p = k * frame.loc["P", ["x", "y"]].to_numpy(float)
    labels = _labels(ax)
    name = labels["$P_n$"]
    assert name.get_position() == pytest.approx(tuple(0.5 * p_n - 0.07 * t), abs=1e-9)
    assert (name.get_ha(), name.get_va(), to_hex(name.get_color())) == ("center", va, "#1f77b4")
    assert (n[0] > 0.5) == (va == "bottom")
    tangential = labels["$P_t$ = μ$P_n$"]
    assert tangential.get_position() == pytest.approx(tuple(p + 0.12 * t), abs=1e-9)
    assert (tangential.get_ha(), tangential.get_va(), to_hex(tangential.get_color())) == (
        "left",
        "top",
        "#2ca02c",
    )
    assert "$P_n$ " not in labels  # not also at the tip


@pytest.mark.parametrize("fontsize", [9.0, 8.0])
def test_the_impulse_caption_is_in_the_lower_right_corner_half_a_point_smaller(fontsize):
    _fig, ax = plt.subplots()
    diagrams.draw_impulses(ax, throw(**SHEET_A).impact, fontsize=fontsize)
    caption = ax.texts[-1]
    assert caption.get_text().startswith("$P_n$ = ")
    assert caption.get_position() == (0.99, 0.01) and caption.get_transform() == ax.transAxes
    assert (caption.get_ha(), caption.get_va(), caption.get_color()) == ("right", "bottom", "0.15")
    assert caption.get_fontsize() == fontsize - 0.5


def test_the_explorer_draws_the_reference_pedestrian_dashed_grey_in_both_panels():
    from pedthrow.model.throw import trajectory

    _, ref, fig = _explorer_a_over_b(reference_label="reference: Appendix B")
    ax_path, ax_time = fig.axes[:2]
    ped = trajectory(ref)
    for ax, (x, y) in ((ax_path, ("x", "y")), (ax_time, ("t", "x"))):
        (line,) = [ln for ln in ax.lines if ln.get_label() == "reference: Appendix B"]
        assert (line.get_color(), line.get_linestyle(), line.get_linewidth()) == ("0.55", "--", 1.2)
        assert np.array_equal(line.get_xdata(), ped[x]) and np.array_equal(line.get_ydata(), ped[y])


def test_the_explorer_s_diagram_table_is_numbered_through_impulses_then_velocities():
    run, ref = throw(**SHEET_A), throw(**SHEET_B)
    _fig, (_path, diagram, _energy) = diagrams.explorer_figure(
        run,
        SHEET_A["vehicle_speed"],
        SHEET_A["vehicle_mass"],
        SHEET_A["pedestrian_mass"],
        reference=ref,
    )
    assert list(diagram.index) == list(range(11))
    assert diagram.panel.tolist() == ["impulses"] * 7 + ["velocities"] * 4
    assert diagram.unit.tolist()[7:] == ["m/s"] * 4


def test_the_energy_against_mu_curves_have_400_points_from_zero_to_mu_max_by_default():
    from pedthrow.model.impact import max_energy_impulse_ratio

    _fig, ax = plt.subplots()
    gamma = np.radians(70.0)
    frame = diagrams.plot_ke_loss_vs_mu(ax, 12.0, 1500.0, 70.0, gamma, [0.2, 0.8])
    assert len(frame) == 800 and frame.restitution.tolist() == [0.2] * 400 + [0.8] * 400
    for e, curve in frame.groupby("restitution"):
        mu = curve.impulse_ratio.to_numpy()
        assert mu[0] == 0.0 and mu[-1] == pytest.approx(float(max_energy_impulse_ratio(gamma, e)))
    assert [len(ln.get_xdata()) for ln in ax.lines if ln.get_label().startswith("e = ")] == [
        400
    ] * 2


def test_the_contact_surface_the_vehicle_side_and_the_unit_vectors_n_and_t():
    """The surface 1.8 long through the contact, the vehicle's side shaded 0.35 deep behind
    it (below everything), named at its middle, and n, t drawn 0.3 long from 0.8 down it."""
    from matplotlib.colors import to_hex

    _fig, ax = plt.subplots()
    frame = diagrams.draw_impulses(ax, throw(**SHEET_A).impact, fontsize=8.0).set_index("vector")
    n = frame.loc["n (unit)", ["x", "y"]].to_numpy(float)
    t = frame.loc["t (unit)", ["x", "y"]].to_numpy(float)
    (body,) = ax.patches
    corners = [-0.9 * t, 0.9 * t, 0.9 * t - 0.35 * n, -0.9 * t - 0.35 * n]
    assert body.get_xy()[:4] == pytest.approx(np.array(corners), abs=1e-12)
    assert to_hex(body.get_facecolor()) == "#e0e0e0" and body.get_zorder() == 0
    (surface,) = [ln for ln in ax.lines if ln.get_color() == "0.3"]
    assert np.column_stack(surface.get_data()) == pytest.approx(np.array(corners[:2]), abs=1e-12)
    assert surface.get_linewidth() == 1.5
    labels = _labels(ax)
    vehicle = labels["vehicle"]
    assert vehicle.get_position() == pytest.approx(tuple(0.5 * t - 0.2 * n), abs=1e-12)
    assert (vehicle.get_color(), vehicle.get_fontsize(), vehicle.get_ha(), vehicle.get_va()) == (
        "0.35",
        8.0,
        "center",
        "center",
    )
    arrows = _arrows(ax)[:2]
    base = tuple(np.round(-0.8 * t, 9))
    assert [a[0] for a in arrows] == [base, base]
    assert arrows[0][1] == pytest.approx(tuple(-0.8 * t + 0.3 * n), abs=1e-9)
    assert arrows[1][1] == pytest.approx(tuple(-0.8 * t + 0.3 * t), abs=1e-9)
    for name, colour, tip in (("n", "#1f77b4", arrows[0][1]), ("t", "#2ca02c", arrows[1][1])):
        label = labels[name]
        assert label.get_position() == pytest.approx(tip, abs=1e-9)
        assert (to_hex(label.get_color()), label.get_fontsize()) == (colour, 8.0)
    # an arrow's name leans away from it: n points forward and up, t forward and down
    assert (labels["n"].get_ha(), labels["n"].get_va()) == ("left", "bottom")
    assert (labels["t"].get_ha(), labels["t"].get_va()) == ("left", "top")
    p = labels[" P"]
    assert (p.get_ha(), p.get_va(), p.get_fontsize()) == ("left", "center", 8.0)


def test_the_velocity_diagram_marks_the_pedestrian_and_labels_its_launch_above_the_tip():
    run = throw(**SHEET_A)
    v = SHEET_A["vehicle_speed"]
    _fig, ax = plt.subplots()
    diagrams.draw_velocities(ax, run.impact, v, title="mine")
    (dot,) = [ln for ln in ax.lines if ln.get_marker() == "o"]
    assert (list(dot.get_xdata()), list(dot.get_ydata())) == ([0], [0])
    assert (dot.get_color(), dot.get_markersize()) == ("C1", 4)
    vpx, vpy = float(run.impact.pedestrian_vx), float(run.impact.pedestrian_vy)
    label = _labels(ax)[f"pedestrian after: {float(run.launch_speed):.2f} m/s"]
    assert label.get_position() == pytest.approx((vpx, vpy + 0.02 * v))
    assert (label.get_ha(), label.get_va(), label.get_color()) == ("left", "bottom", "C1")
    tip = _arrows(ax)[2][1]
    assert tip == pytest.approx((vpx, vpy), abs=1e-9)
    assert ax.get_aspect() == 1.0
    assert ax.get_title() == "mine" and ax.title.get_fontsize() == 10


def test_the_impact_diagram_gives_the_velocities_the_wider_panel():
    fig, _ = diagrams.impact_diagram(throw(**SHEET_A).impact, SHEET_A["vehicle_speed"])
    grid = fig.axes[0].get_subplotspec().get_gridspec()
    assert list(grid.get_width_ratios()) == [1, 1.2]
    assert fig._suptitle is None  # no title asked for


def test_a_launch_angle_that_is_zero_up_to_round_off_is_captioned_0_0_not_minus_0_0():
    """γ = atan μ = 45°: θ comes out at -1e-16 rad, shown as 0.0° (no signed zero)."""
    run = impact(12.0, 1500.0, 70.0, np.arctan(1.0), 0.4, 1.0)
    assert -1e-12 < float(run.launch_angle) < 0.0
    _fig, ax = plt.subplots()
    diagrams.draw_impulses(ax, run)
    assert ax.texts[-1].get_text().splitlines()[1:] == [
        "γ = 45.0°  (surface from the vertical)",
        "atan μ = 45.0°  (P from the normal)",
        "θ = γ − atan μ = 0.0°  (the launch)",
    ]


def test_the_impulse_caption_gives_the_magnitudes_and_the_three_angles_of_appendix_a():
    """γ 76.6°, μ = 1.67: atan μ = 59.1° (γ − θ), θ = 17.5°; P_t = 1.67 P_n, P = |(P_n, P_t)|."""
    _fig, ax = plt.subplots()
    diagrams.draw_impulses(ax, throw(**SHEET_A).impact)
    assert ax.texts[-1].get_text().splitlines() == [
        "$P_n$ = 360 N s, $P_t$ = 601 N s, P = 701 N s",
        "γ = 76.6°  (surface from the vertical)",
        "atan μ = 59.1°  (P from the normal)",
        "θ = γ − atan μ = 17.5°  (the launch)",
    ]
    assert f"{np.degrees(np.arctan(SHEET_A['impulse_ratio'])):.1f}" == "59.1"


def test_the_vehicle_s_speeds_end_at_their_arrow_s_tip_below_it():
    """Both vehicle labels are right-aligned at the tip's x (so they do not run past the
    arrow) and hang below it; the pedestrian's starts at its tip and stands above it."""
    run = throw(**SHEET_A)
    _fig, ax = plt.subplots()
    diagrams.draw_velocities(ax, run.impact, SHEET_A["vehicle_speed"])
    aligned = [(t.get_text(), t.get_ha(), t.get_va()) for t in ax.texts if t.get_text()]
    assert aligned == [
        ("vehicle before: 11.11 m/s", "right", "top"),
        ("vehicle after: 9.93 m/s", "right", "top"),
        ("pedestrian after: 9.26 m/s", "left", "bottom"),
    ]


def test_the_explorer_names_the_reference_reference_by_default():
    run, ref = throw(**SHEET_A), throw(**SHEET_B)
    fig, _ = diagrams.explorer_figure(
        run,
        SHEET_A["vehicle_speed"],
        SHEET_A["vehicle_mass"],
        SHEET_A["pedestrian_mass"],
        reference=ref,
    )
    ax_path, ax_time = fig.axes[:2]
    for ax in (ax_path, ax_time):
        assert [t.get_text() for t in ax.get_legend().texts][-1] == "reference"
