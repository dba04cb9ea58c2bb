"""How a run's contact is given: a contact time t_0 becomes the contact distance x_L = v_c t_0
(a time must never be used as a distance), an explicit distance wins over a time, and the two
ways of giving the same contact fit the same."""

import pytest

from pedthrow.analysis import runs
from pedthrow.analysis.fit import fit_table

HEAD = "run_id,source_tool,vehicle,pedestrian,speed_kmh,launch_speed_m_per_s,launch_angle_deg,"
HEAD += "throw_distance_m,contact_time_s,contact_distance_m\n"


def _table(tmp_path, rows):
    path = tmp_path / "t.csv"
    path.write_text(HEAD + "\n".join(rows) + "\n", encoding="utf-8")
    return runs.read_runs(path)


def test_a_contact_time_becomes_a_distance_at_the_vehicle_speed(tmp_path):
    t = _table(
        tmp_path,
        [
            "t-only-40,test,SUV,male50,40,9.4,17.5,12.4,0.12,",
            "t-only-20,test,SUV,male50,20,4.0,17.5,4.0,0.3,",
        ],
    )
    r = runs.resolve(t)
    assert r.contact_distance.tolist() == pytest.approx([40 / 3.6 * 0.12, 20 / 3.6 * 0.3])
    assert "contact" not in r.assumed.iloc[0]


def test_an_explicit_distance_wins_over_a_time(tmp_path):
    r = runs.resolve(_table(tmp_path, ["both,test,SUV,male50,40,9.4,17.5,12.4,0.12,0.5"]))
    assert r.contact_distance.iloc[0] == pytest.approx(0.5)


def test_time_and_the_equivalent_distance_fit_the_same(tmp_path):
    x_l = 40 / 3.6 * 0.09
    t = _table(
        tmp_path,
        [
            "by-time,test,SUV,male50,40,9.4,17.5,12.4,0.09,",
            f"by-distance,test,SUV,male50,40,9.4,17.5,12.4,,{x_l!r}",
        ],
    )
    f = fit_table(t)
    cols = ["restitution", "impulse_ratio", "ground_drag", "residual_ssq"]
    assert f.loc[0, cols].tolist() == pytest.approx(f.loc[1, cols].tolist(), abs=1e-9)
    # and a different contact gives a different fit (the contact reaches the model)
    g = fit_table(_table(tmp_path, ["no-contact,test,SUV,male50,40,9.4,17.5,12.4,,0"]))
    assert abs(g.loc[0, "ground_drag"] - f.loc[0, "ground_drag"]) > 1e-4


def test_a_distance_and_a_time_that_disagree_by_more_than_5_percent_are_flagged(tmp_path):
    """At 40 km/h, t_0 = 0.12 s is x_L = 1.33 m: 0.5 m is used and flagged; 1.3 m (2.5 %
    off) is used without the flag."""
    f = fit_table(
        _table(
            tmp_path,
            [
                "far,test,SUV,male50,40,9.4,17.5,12.4,0.12,0.5",
                "near,test,SUV,male50,40,9.4,17.5,12.4,0.12,1.3",
            ],
        )
    )
    assert f.loc[0, "flags"] == (
        "contact_distance_m 0.5 m used; v_c t_0 = 1.33 m differs by more than 5 %"
    )
    assert "v_c t_0" not in f.loc[1, "flags"]
