"""The figures of the multibody sections (pedthrow.paper.section.draw, notebooks 02 and 03): the
speed axis spans the paper's 15-45 km/h and 5 km/h beyond the fitted runs, and the restitution
panel is drawn on e's whole range, 0 to 1.05, while the other panels scale to their data."""

import matplotlib
import pandas as pd
import pytest

from pedthrow.paper import section
from pedthrow.present import plotting

matplotlib.use("Agg")


def _section(speeds, status=None):
    n = len(speeds)
    results = pd.DataFrame(
        {
            "run_id": [f"r{i}" for i in range(n)],
            "vehicle": ["average"] * n,
            "pedestrian": ["male50"] * n,
            "speed_kmh": [float(v) for v in speeds],
            "status": status or ["fitted"] * n,
            "restitution": [0.3, 0.4, 0.5][:n],
            "impulse_ratio": [0.9, 0.8, 0.7][:n],
            "ke_loss_percent": [30.0, 25.0, 20.0][:n],
        }
    )
    return section.Section(results, "runs.csv (test)", "runs.csv", False, False, "the runs")


@pytest.fixture
def saved(monkeypatch):
    """The figures :func:`section.draw` saves, by name, with the columns of their CSV."""
    out = {}
    monkeypatch.setattr(
        plotting, "save_figure", lambda fig, name, data, d=None: out.setdefault(name, list(data))
    )
    return out


def _limits(fig):
    import matplotlib.pyplot as plt

    limits = [(ax.get_xlim(), ax.get_ylim()) for ax in fig.axes]
    plt.close(fig)
    return limits


def test_the_speed_axis_spans_15_to_45_kmh_around_runs_inside_it(saved):
    [fig] = section.draw(_section([20, 30, 40]), ["fig5"], "unused")
    (e_x, e_y), (mu_x, mu_y) = _limits(fig)
    assert e_x == mu_x == (15.0, 45.0)
    assert e_y == (0.0, 1.05)  # e on its whole range
    assert 0.6 < mu_y[0] < 0.7 and 0.9 < mu_y[1] < 1.0  # f_pc scaled to its data
    assert saved == {
        "fig5_impact_coefficients": [
            "run_id",
            "vehicle",
            "pedestrian",
            "speed_kmh",
            "status",
            "restitution",
            "impulse_ratio",
            "ke_loss_percent",
        ]
    }


def test_the_speed_axis_reaches_5_kmh_beyond_runs_outside_15_to_45(saved):
    [fig] = section.draw(_section([12, 30, 50]), ["fig6"], "unused")
    [(x, y)] = _limits(fig)
    assert x == (7.0, 55.0)
    assert 15.0 < y[0] < 20.0 and 30.0 < y[1] < 35.0  # the KE loss, not e's range


def test_without_fitted_runs_the_speed_axis_is_the_papers_15_to_45_kmh(saved):
    missing = ["missing: MADYMO values"] * 2
    [fig] = section.draw(_section([20, 30], missing), ["fig5"], "unused")
    (e_x, e_y), (mu_x, _) = _limits(fig)
    assert e_x == mu_x == (15.0, 45.0) and e_y == (0.0, 1.05)


def _runs_csv(tmp_path, *run_ids):
    """A run table of the template's rows ``run_ids`` (examples/multibody_runs.csv)."""
    from pedthrow.paths import ROOT

    lines = (ROOT / "examples" / "multibody_runs.csv").read_text(encoding="utf-8").splitlines()
    header = next(i for i, line in enumerate(lines) if line.startswith("run_id,"))
    rows = [line for line in lines[header + 1 :] if line.split(",", 1)[0] in run_ids]
    assert len(rows) == len(run_ids)
    path = tmp_path / "runs.csv"
    path.write_text("\n".join([lines[header], *rows]) + "\n", encoding="utf-8")
    return path


KW = dict(vehicle_decel_g=0.8, contact_distance_m=0.0, what="the average vehicle")


def test_the_paper_file_gives_one_row_per_wanted_case_in_order_missing_where_not_listed():
    sec = section.analyse(
        "data/madymo_hamacher2012.csv",
        vehicle="SUV",
        pedestrians=["male50", "male95"],
        speeds_kmh=[40, 45],
        **KW,
    )
    res = sec.results
    assert res[["vehicle", "pedestrian", "speed_kmh"]].values.tolist() == [
        ["SUV", "male50", 40.0],
        ["SUV", "male50", 45.0],
        ["SUV", "male95", 40.0],
        ["SUV", "male95", 45.0],
    ]
    missing = "missing: not listed in the file"
    assert res.status.tolist() == ["fitted", missing, missing, missing]
    assert (sec.file, sec.paper_data, sec.paper_cases) == ("madymo_hamacher2012.csv", True, True)
    assert sec.what == "the average vehicle"
    assert "Hamacher" in sec.source
    assert list(res.index) == [0, 1, 2, 3]


def test_a_user_table_is_taken_whole_each_group_prefixed_by_its_vehicle_when_several(tmp_path):
    path = _runs_csv(
        tmp_path,
        "synthetic-average-male50-20",
        "synthetic-OneBox-child6-40",
        "synthetic-explicit-35",
    )
    sec = section.analyse(
        str(path), vehicle="average", pedestrians=["male50"], speeds_kmh=[20], **KW
    )
    assert sec.results.pedestrian.tolist() == [
        "average / male50",
        "explicit vehicle / 60 kg, h 0.9 m",
        "OneBox / child6",
    ]
    assert sec.results.vehicle.tolist() == ["average", "explicit vehicle", "OneBox"]
    assert (sec.file, sec.paper_data, sec.paper_cases) == ("runs.csv", False, False)
    assert sec.what == "the runs of runs.csv"


def test_a_user_table_of_one_vehicle_names_its_groups_by_pedestrian_alone(tmp_path):
    path = _runs_csv(tmp_path, "synthetic-average-male50-20", "synthetic-average-male50-30")
    sec = section.analyse(str(path), vehicle="average", pedestrians=["x"], speeds_kmh=[1], **KW)
    assert sec.results.pedestrian.tolist() == ["male50", "male50"]
    assert sec.results.status.tolist() == ["fitted", "fitted"]


def test_the_vehicle_deceleration_and_contact_distance_given_are_used_and_named(tmp_path):
    """A run of an explicit vehicle states neither a_2 nor x_L: analyse fits it with the values
    it is given (not the defaults 0.8 g, 0 m), and names them in ``assumed``."""
    from pedthrow.analysis.fit import fit_table
    from pedthrow.analysis.runs import load

    path = tmp_path / "runs.csv"
    path.write_text(
        "run_id,source_tool,vehicle,vehicle_mass_kg,bonnet_angle_deg,bonnet_angle_from,"
        "pedestrian,cg_height_m,pedestrian_mass_kg,bonnet_edge_height_m,speed_kmh,"
        "launch_speed_m_per_s,launch_angle_deg,throw_distance_m\n"
        "explicit,X,,1200,20,horizontal,,0.9,60,0.7,35,5,30,6\n",
        encoding="utf-8",
    )
    wanted = dict(vehicle="average", pedestrians=["x"], speeds_kmh=[1], what="the runs")
    given = section.analyse(str(path), vehicle_decel_g=0.5, contact_distance_m=0.3, **wanted)
    usual = section.analyse(str(path), vehicle_decel_g=0.8, contact_distance_m=0.0, **wanted)
    assert given.results.assumed.tolist() == ["vehicle_decel_g=0.5; contact_distance_m=0.3"]
    assert usual.results.assumed.tolist() == ["vehicle_decel_g=0.8; contact_distance_m=0"]
    direct = fit_table(load(path), defaults={"vehicle_decel_g": 0.5, "contact_distance_m": 0.3})
    columns = ["status", "restitution", "impulse_ratio", "ground_drag"]
    assert given.results[columns].values.tolist() == direct[columns].values.tolist()
    assert given.results.restitution[0] != pytest.approx(usual.results.restitution[0], abs=1e-3)
    assert given.results.ground_drag[0] != pytest.approx(usual.results.ground_drag[0], abs=1e-3)


def test_claims_select_by_the_start_of_their_quantity():
    sec = _section([20, 30, 40])
    sec.results["critical_impulse_ratio"] = 2.0
    sec.results["exact"] = True
    sec.results["ground_drag"] = 0.42
    every = section.claims(sec)
    assert len(every) == 6 and every == section.claims(sec, ("all",))
    assert [c.quantity for c in section.claims(sec, ("e rises", "mean"))] == [
        "e rises with speed (each pedestrian)",
        "mean f_p over the fits",
    ]


def _texts(fig):
    return [t.get_text() for ax in fig.axes for t in ax.texts]


def test_each_figure_has_its_size_markers_labels_and_title(saved):
    import matplotlib.pyplot as plt

    sec = _section([20, 30, 40])
    fig5, fig6 = section.draw(sec, ["fig5", "fig6"], "unused")
    assert tuple(fig5.get_size_inches()) == pytest.approx((9.2, 4.4))
    assert tuple(fig6.get_size_inches()) == pytest.approx((6.4, 4.4))
    e, mu = fig5.axes
    assert [ln.get_marker() for ln in e.lines] == ["o"] and [
        ln.get_marker() for ln in mu.lines
    ] == ["s"]
    assert [ax.get_xlabel() for ax in fig5.axes] == ["vehicle speed, km/h"] * 2
    assert [ax.get_ylabel() for ax in fig5.axes] == [
        "coefficient of restitution e",
        "impulse ratio f_pc",
    ]
    assert e.get_legend() is None  # the legend on the last panel only
    assert [t.get_text() for t in mu.get_legend().get_texts()] == ["male50"]
    assert mu.get_legend().get_texts()[0].get_fontsize() == 8
    assert (
        fig5._suptitle.get_text()
        == "Figure 5: impact coefficients, the runs\ndata: runs.csv (test)"
    )
    assert fig5._suptitle.get_fontsize() == 10
    assert fig6.axes[0].get_ylabel() == "impact KE loss, % of vehicle's initial KE"
    assert list(saved) == ["fig5_impact_coefficients", "fig6_percent_energy_loss"]
    plt.close("all")


def test_unfitted_cases_are_named_with_the_file_they_come_from(saved):
    import matplotlib.pyplot as plt

    sec = _section([20, 30, 40], ["fitted", "fitted", "missing: MADYMO values"])
    (fig,) = section.draw(sec, ["fig6"], "unused")
    assert _texts(fig) == ["no data for 1 of 3 cases:\nmale50 40 km/h\n(runs.csv)"]
    paper = section.Section(sec.results, "the paper", "madymo_hamacher2012.csv", True, True, "w")
    (fig,) = section.draw(paper, ["fig6"], "unused")
    assert _texts(fig)[0].endswith("\n(data/madymo_hamacher2012.csv)")
    plt.close("all")


def test_figure_files_are_the_pngs_draw_saves_in_the_order_asked(tmp_path):
    import matplotlib.pyplot as plt

    keys = ["fig6", "fig5"]
    figs = section.draw(_section([20, 30, 40]), keys, tmp_path)
    files = section.figure_files(keys, tmp_path)
    assert files == [
        tmp_path / "fig6_percent_energy_loss.png",
        tmp_path / "fig5_impact_coefficients.png",
    ]
    assert sorted(p.name for p in tmp_path.glob("*.png")) == sorted(p.name for p in files)
    for fig in figs:
        plt.close(fig)
