"""The energy-account panel (pedthrow.present.plotting.plot_energy_split) reads as an account:
no symmetric-log axis, no "e+03 %", no negative sink, no label over another, the closure as a
bound, at the sizes notebook 01, the case report and the explorer draw it."""

import itertools

import matplotlib

matplotlib.use("Agg")

import matplotlib.pyplot as plt
import numpy as np
import pytest

from pedthrow import data
from pedthrow.model.energy import energy_account
from pedthrow.model.throw import throw
from pedthrow.paper.sheet import inputs_from_sheet
from pedthrow.present import diagrams, plotting

SHEET_A = inputs_from_sheet(data.sheet("appendix_a"))
SHEET_B = inputs_from_sheet(data.sheet("appendix_b"))
CASES = {
    "Appendix A": (SHEET_A, {}),
    "Appendix B": (SHEET_B, {}),
    "Appendix A uphill 5 deg": (SHEET_A, {"road_grade": np.radians(5.0)}),
    "Appendix A downhill 5 deg": (SHEET_A, {"road_grade": np.radians(-5.0)}),
}


@pytest.fixture(autouse=True)
def _close():
    yield
    plt.close("all")


def _run(key):
    inputs, extra = CASES[key]
    return throw(**inputs, **extra), inputs


def _panel(size, run, inputs):
    """The energy axes as notebook 01 (8 x 4.4 in), the case report (plotting.case_figure) or
    the explorer (diagrams.explorer_figure) draws it."""
    m_c, m_p = inputs["vehicle_mass"], inputs["pedestrian_mass"]
    with plotting.style():
        if size == "notebook 01":
            fig, ax = plt.subplots(figsize=(8.0, 4.4), constrained_layout=True)
            plotting.plot_energy_split(ax, run, m_c, m_p)
        elif size == "case report":
            fig, _ = plotting.case_figure(run, m_c, m_p, title="case")
            ax = fig.axes[-1]
        else:
            fig, _ = diagrams.explorer_figure(run, inputs["vehicle_speed"], m_c, m_p, title="x")
            ax = fig.axes[-1]
        fig.canvas.draw()
    return fig, ax


def _overlaps(fig, texts):
    renderer = fig.canvas.get_renderer()
    boxes = [(t.get_text(), t.get_window_extent(renderer)) for t in texts if t.get_text().strip()]
    return [
        (a, b)
        for (a, ba), (b, bb) in itertools.combinations(boxes, 2)
        if ba.overlaps(bb)
        and ba.intersection(ba, bb).width > 0.5
        and ba.intersection(ba, bb).height > 0.5
    ]


@pytest.mark.parametrize("size", ["notebook 01", "case report", "explorer"])
@pytest.mark.parametrize("key", list(CASES))
def test_no_label_of_the_energy_panel_overlaps_another(size, key):
    fig, ax = _panel(size, *_run(key))
    texts = [*ax.texts, *ax.get_yticklabels(), *ax.get_xticklabels(), ax.xaxis.label]
    assert _overlaps(fig, texts) == []


@pytest.mark.parametrize("size", ["notebook 01", "case report", "explorer"])
def test_every_label_of_the_energy_panel_lies_inside_the_figure(size):
    """The axis label (the closure bound after it) and the value labels are drawn whole: none
    runs off an edge at the size each user sees the panel (its axis label ran to the right
    edge of notebook 01's figure, cutting its last character)."""
    fig, ax = _panel(size, *_run(next(iter(CASES))))
    renderer = fig.canvas.get_renderer()
    page = fig.bbox
    for t in [*ax.texts, *ax.get_yticklabels(), ax.xaxis.label, fig._suptitle]:
        if t is None or not t.get_text().strip():
            continue
        box = t.get_window_extent(renderer)
        assert page.x0 <= box.x0 and box.x1 <= page.x1 - 1, (size, t.get_text(), box, page)


@pytest.mark.parametrize("key", list(CASES))
def test_the_axis_is_logarithmic_in_plain_percent(key):
    _fig, ax = _panel("notebook 01", *_run(key))
    assert ax.get_xscale() == "log"
    ticks = [t.get_text() for t in ax.get_xticklabels() if t.get_text()]
    assert ticks and all(t.endswith(" %") and "e" not in t and "10^" not in t for t in ticks)
    shown = " ".join(t.get_text() for t in ax.texts)
    assert "e+" not in shown and "e-" not in shown, shown


@pytest.mark.parametrize("key", list(CASES))
def test_no_term_is_negative_and_the_account_still_balances(key):
    run, inputs = _run(key)
    account = energy_account(run, inputs["vehicle_mass"], inputs["pedestrian_mass"])
    rows = plotting.energy_rows(account)
    known = rows.dropna(subset=["energy_J"])
    assert (known.energy_J >= 0).all()
    balance = (
        known[known.side == "source"].energy_J.sum() - known[known.side == "sink"].energy_J.sum()
    )
    assert abs(balance) < 1e-9 * account.vehicle_ke
    # every negative term of the model's own table is booked on the other side, renamed
    table = account.table().set_index("term")
    for r in rows[rows.flipped].itertuples():
        assert table.loc[r.term, "energy_J"] < 0
        assert r.side != table.loc[r.term, "side"]
        assert "sink" not in r.label or "booked" in r.label


def test_the_contact_is_booked_as_brake_work_and_its_own_dissipation():
    """Appendix A: the contact's drop in kinetic energy is the brake's work over the vehicle's
    speed during contact plus the contact's own dissipation (pedthrow.model.energy), both
    positive sinks; the dissipation also gives its share of the plastic maximum ½ m̄ v_c²."""
    run, inputs = _run("Appendix A")
    _fig, ax = _panel("notebook 01", run, inputs)
    labels = [t.get_text() for t in ax.get_yticklabels()]
    assert "sink: contact: braking work" in labels
    assert "sink: contact: its own dissipation" in labels
    assert not any(lab.startswith("source: contact") for lab in labels)
    shown = [t.get_text() for t in ax.texts]
    assert "3.60 %  (84.4 % of ½ m̄ v_c²)" in shown  # the share of the plastic maximum
    assert "100 %" in shown and "79.9 %" in shown and "13.4 %" in shown
    assert not any(s.startswith("-") for s in shown)


def test_exact_zeros_are_written_zero_and_the_closure_is_a_bound():
    run, inputs = _run("Appendix B")  # no braking during contact: its terms are exactly zero
    _fig, ax = _panel("notebook 01", run, inputs)
    shown = [t.get_text().strip() for t in ax.texts]
    assert shown.count("0 %") >= 2
    label = ax.get_xlabel()
    assert "closes to better than 1e-12 of ½ m_c v_c²" in label
    assert "e-16" not in label and "e-17" not in label


def test_sources_come_first_and_every_term_of_a_complete_case_is_known():
    inputs = SHEET_A
    run = throw(**inputs)
    account = energy_account(run, inputs["vehicle_mass"], inputs["pedestrian_mass"])
    rows = plotting.energy_rows(account)
    assert rows.energy_J.notna().all()  # a complete case: nothing is "not known"
    assert list(rows.side).index("sink") == (rows.side == "source").sum()  # sources first


@pytest.mark.parametrize(("grade", "right"), [(0.0, 1200.0), (-10.0, 12000.0)])
def test_the_log_axis_ends_twelve_times_the_decade_above_the_largest_term(grade, right):
    """On the level the largest term is the vehicle's 100 %; 10° downhill the braking work
    exceeds it (the descent adds energy), so the axis runs a decade further."""
    run = throw(**{**SHEET_A, "road_grade": np.radians(grade)})
    from matplotlib.figure import Figure

    ax = Figure().add_subplot()
    table = plotting.plot_energy_split(ax, run, SHEET_A["vehicle_mass"], SHEET_A["pedestrian_mass"])
    largest = table.percent_of_vehicle_ke.abs().max()
    assert 10.0 ** np.ceil(np.log10(largest)) * 12.0 == right
    assert ax.get_xlim()[1] == right
    assert ax.xaxis.get_major_locator().tick_values(0, 1)[-1] == right / 12.0
