"""The multibody sections (pedthrow.paper.section) on a case the paper's MADYMO file does not
list, and the paper's claims on runs that are not its case (review P4, P6):

* Figure 7's panel for a case the file does not list says its MADYMO values are missing, not
  "also not printed: not listed in the file" (the file's listing is not a value);
* the claims evaluated on such runs are those asked for (notebook 03's ``claims``), as the
  checks against the paper are.
"""

import matplotlib
import matplotlib.pyplot as plt
import pandas as pd
import pytest

from pedthrow.paper import section
from pedthrow.present import plotting

matplotlib.use("Agg")


@pytest.fixture
def saved(monkeypatch):
    """The CSV data of the figures :func:`section.draw` saves, by name."""
    out = {}
    monkeypatch.setattr(
        plotting, "save_figure", lambda fig, name, data, d=None: out.setdefault(name, data)
    )
    return out


def _onebox_child6():
    return section.analyse(
        section.HAMACHER,
        vehicle="OneBox",
        pedestrians=["child6"],
        speeds_kmh=[20, 30, 40],
        vehicle_decel_g=0.8,
        contact_distance_m=0.0,
        what="the OneBox, not the paper's compact car",
    )


def test_a_case_the_file_does_not_list_waits_for_its_madymo_values_and_nothing_else(saved):
    sec = _onebox_child6()
    assert (sec.results.status == section.NOT_LISTED).all()
    (fig,) = section.draw(sec, ["fig7"], "")
    text = " ".join(" ".join(t.get_text() for t in fig.findobj(matplotlib.text.Text)).split())
    plt.close(fig)
    assert "Missing: MADYMO launch speed, angle and throw distance for child6 at 20, 30, 40" in text
    assert "not printed" not in text and "not listed in the file" not in text, text
    # the figure's CSV keeps each run's status as the file gives it
    data = saved["fig7_compact_percent_energy_loss"]
    assert (data.status == section.NOT_LISTED).all()


def test_the_claims_on_runs_not_the_papers_case_are_those_asked_for():
    sec = _onebox_child6()
    every = section.user_claims(sec)
    assert len(every) == len(section.CLAIMS) == len(section.user_claims(sec, ["all"]))
    asked = section.user_claims(sec, ["percentage KE loss", "μ"])
    assert asked.claim.tolist() == [
        "percentage KE loss falls with speed",
        "μ at or below the critical impulse ratio",
    ]
    assert asked.note.iloc[0] == every.note.iloc[0]
    none = section.user_claims(sec, ["no such claim"])
    assert none.empty and list(none.columns) == ["claim", "on these runs", "note"]
    assert isinstance(none, pd.DataFrame)


def _runs(impulse_ratio, critical, restitution, ke_loss, exact=True):
    """A results file's fitted runs of one pedestrian group at 20, 30, 40 km/h."""
    return pd.DataFrame(
        {
            "status": "fitted",
            "pedestrian": "child6",
            "speed_kmh": [20.0, 30.0, 40.0],
            "restitution": restitution,
            "impulse_ratio": impulse_ratio,
            "critical_impulse_ratio": critical,
            "ke_loss_percent": ke_loss,
            "exact": exact,
            "ground_drag": [0.40, 0.45, 0.50],
        }
    )


def _verdicts(results):
    sec = section.Section(results, "runs.csv", "runs.csv", False, False, "the runs of runs.csv")
    table = section.user_claims(sec)
    assert table.note.iloc[0].startswith(f"on 3 fitted of {len(results)} runs from runs.csv;")
    return table["on these runs"].tolist()


def test_the_claims_on_fitted_runs_read_as_the_paper_states_them_or_not():
    critical = [0.035, 0.030, 0.025]
    # e rises, f_pc falls, the loss falls; μ at μ_c, one within rounding of it
    at_critical = [0.035, 0.030, 0.025 + 1e-12]
    holds = _runs(at_critical, critical, [0.1, 0.2, 0.3], [60.0, 55.0, 50.0])
    assert _verdicts(holds) == ["holds", "holds", "holds", "holds", "holds", "0.450"]
    # e falls, f_pc rises, the loss rises; one μ half a unit above μ_c; one match not exact
    against = _runs(
        [0.01, 0.02, 0.525], critical, [0.3, 0.2, 0.1], [50.0, 55.0, 60.0], [True, False, True]
    )
    assert _verdicts(against) == ["does not hold"] * 5 + ["0.450"]
