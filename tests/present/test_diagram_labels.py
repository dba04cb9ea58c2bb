"""The impulse and velocity diagrams' labels as a reader sees them: each at the size asked
for, where its arrow or arc puts it, aligned away from the arrow; a single impulse named as
the resultant; angles written to 0.1° without a signed zero."""

from __future__ import annotations

import matplotlib.text
import numpy as np
import pytest
from matplotlib.figure import Figure

from pedthrow import data
from pedthrow.model.throw import throw
from pedthrow.paper.sheet import inputs_from_sheet
from pedthrow.present import diagrams

SHEET_A = inputs_from_sheet(data.sheet("appendix_a"))  # atan μ 59°: labels inside the triangle
THIN = {**SHEET_A, "impulse_ratio": 0.1}  # atan μ under 25°: a thin triangle


def _ax():
    return Figure().add_subplot()


def _plain(ax):
    return [t for t in ax.texts if not isinstance(t, matplotlib.text.Annotation)]


@pytest.mark.parametrize("inputs", [SHEET_A, THIN], ids=["wide triangle", "thin triangle"])
def test_every_impulse_label_is_drawn_at_the_size_asked_for(inputs):
    ax = _ax()
    diagrams.draw_impulses(ax, throw(**inputs).impact, fontsize=7.0)
    *labels, caption = _plain(ax)
    texts = [t.get_text() for t in labels]
    assert {"n", "t", "γ", " P"} <= set(texts)
    assert {"$P_n$ ", "$P_t$ = μ$P_n$"} <= set(texts) or {"$P_n$", "$P_t$ = μ$P_n$"} <= set(texts)
    assert {t.get_text(): t.get_fontsize() for t in labels} == dict.fromkeys(texts, 7.0)
    assert caption.get_fontsize() == 6.5


def test_without_a_tangential_impulse_the_resultant_is_named_p_n():
    ax = _ax()
    frame = diagrams.draw_impulses(ax, throw(**{**SHEET_A, "impulse_ratio": 0.0}).impact)
    texts = [t.get_text() for t in _plain(ax)]
    assert " P = $P_n$" in texts and " P" not in texts
    assert not any("P_t" in t for t in texts[:-1])
    p = frame.set_index("vector").loc["P", "magnitude"]
    assert texts[-1].startswith(f"P = $P_n$ = {p:.0f} N s\nγ = ")
    assert frame.set_index("vector").loc["t (unit)", "magnitude"] == 1.0


@pytest.mark.parametrize(
    ("angle", "text"),
    [(np.radians(28.64), "28.6"), (np.radians(-2.86), "-2.9"), (-1e-9, "0.0"), (0.0, "0.0")],
)
def test_angles_are_written_in_degrees_to_a_tenth_without_a_signed_zero(angle, text):
    assert diagrams._degrees(angle) == text


def test_an_arrow_is_solid_by_default_and_its_label_sits_off_its_tip_away_from_it():
    ax = _ax()
    diagrams._arrow(ax, (1.0, 2.0), (-0.5, -0.25), "C3", label="v", text_offset=(0.1, 0.2))
    arrow, label = ax.texts
    assert arrow.arrow_patch.get_linestyle() == "-"
    assert arrow.arrow_patch.get_linewidth() == 2.0
    assert tuple(arrow.xy) == (0.5, 1.75) and tuple(arrow.xyann) == (1.0, 2.0)
    assert label.get_position() == pytest.approx((0.6, 1.95))
    assert (label.get_text(), label.get_ha(), label.get_va()) == ("v", "right", "top")
    assert label.get_fontsize() == 9
    ax = _ax()
    diagrams._arrow(ax, (0.0, 0.0), (0.5, 0.25), "C3", label="w", fontsize=6)
    label = ax.texts[1]
    assert (label.get_ha(), label.get_va(), label.get_fontsize()) == ("left", "bottom", 6)


def test_an_arc_label_leans_out_from_the_vertex_at_its_middle():
    ax = _ax()
    diagrams._arc(ax, 0.5, 0.0, np.pi / 2, "0.2", "θ", fontsize=7)
    (line,) = ax.lines
    assert np.hypot(line.get_xdata(), line.get_ydata()) == pytest.approx(np.full(40, 0.5))
    (label,) = ax.texts
    r = 1.12 * 0.5
    assert label.get_position() == pytest.approx((r * np.cos(np.pi / 4), r * np.sin(np.pi / 4)))
    assert (label.get_ha(), label.get_va(), label.get_fontsize()) == ("left", "bottom", 7)
    ax = _ax()
    diagrams._arc(ax, 0.5, 1.0, 1.0, "0.2", "θ")
    assert not ax.lines and not ax.texts  # a zero angle: nothing drawn


def test_the_pedestrian_s_velocity_arrow_starts_at_the_origin_labelled_above_its_tip():
    run = throw(**SHEET_A)
    v = SHEET_A["vehicle_speed"]
    ax = _ax()
    diagrams.draw_velocities(ax, run.impact, v)
    (arrow,) = [
        a
        for a in ax.texts
        if isinstance(a, matplotlib.text.Annotation) and a.arrow_patch.get_edgecolor()[0] > 0.9
    ]
    vpx, vpy = float(run.impact.pedestrian_vx), float(run.impact.pedestrian_vy)
    assert tuple(arrow.xyann) == (0.0, 0.0)
    assert tuple(arrow.xy) == pytest.approx((vpx, vpy))
    (label,) = [t for t in _plain(ax) if t.get_text().startswith("pedestrian after")]
    assert label.get_position() == pytest.approx((vpx, vpy + 0.02 * v))


def test_each_energy_curve_s_peak_and_zero_are_marked_on_the_curve():
    from pedthrow.model.impact import ke_loss

    ax = _ax()
    gamma, args = np.radians(70.0), (12.0, 1500.0, 70.0)
    frame = diagrams.plot_ke_loss_vs_mu(ax, *args, gamma, [0.2, 0.8], n=11)
    relative_ke = 0.5 * (1500.0 * 70.0 / 1570.0) * 12.0**2
    for i, e in enumerate((0.2, 0.8)):
        curve, peak, zero = ax.lines[3 * i : 3 * i + 3]
        mu_c = np.tan(gamma) / (1 + e)
        assert peak.get_xdata()[0] == pytest.approx(mu_c)
        expected = 100.0 * ke_loss(*args, gamma, e, mu_c) / relative_ke
        assert peak.get_ydata()[0] == pytest.approx(expected, rel=1e-12)
        assert peak.get_ydata()[0] >= frame[frame.restitution == e].percent_of_relative_ke.max()
        assert zero.get_xdata()[0] == curve.get_xdata()[-1] and zero.get_ydata()[0] == 0.0
        assert peak.get_color() == zero.get_color() == curve.get_color() == f"C{i}"
