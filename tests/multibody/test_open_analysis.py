"""Brach's analysis on the open model (issue 20.4) and its comparison with published evidence
(issue 20.3): fits from the separation state, flagged runs out of the claims, the evidence's
formulas and verdicts. Everything here is about the OPEN model."""

from __future__ import annotations

import numpy as np
import pandas as pd
import pytest

from pedthrow.multibody import analysis, validation
from pedthrow.paths import DATA, FIGURES

GENERATED = DATA / "generated"
#: The claims table's columns, in the order a reader sees them.
CLAIM_TABLE_COLUMNS = ["model", "separation", "front", "claim", "holds", "of", "verdict"]


@pytest.fixture(scope="module")
def tables():
    runs = pd.read_csv(GENERATED / "open_multibody.csv", comment="#")
    details = pd.read_csv(GENERATED / "open_multibody_details.csv", comment="#")
    return runs, details


@pytest.fixture(scope="module")
def subset(tables):
    """Two fronts' adult-male series, enough for every claim and both kinds of flag."""
    runs, details = tables
    keep = runs.run_id.str.contains("-male50-") & runs.vehicle.isin(["SUV", "sedan"])
    return runs[keep].reset_index(drop=True), details


def test_fits_use_the_launch_state_at_separation(subset):
    runs, details = subset
    fits = analysis.fit_runs(runs, details)
    d = details.set_index("run_id").loc[fits.run_id]
    ok = (fits.status == "fitted").to_numpy()
    assert ok.sum() >= 4
    np.testing.assert_allclose(fits.launch_height[ok], d.launch_height[ok], rtol=1e-12)
    np.testing.assert_allclose(
        fits.contact_distance[ok], np.maximum(d.launch_position[ok], 0), rtol=1e-12
    )
    # the separation's height is not the standing cg height the earlier fits used
    assert (np.abs(d.launch_height[ok] - runs.cg_height_m[ok].to_numpy()) > 0.01).any()
    standing = analysis.fit_runs(runs, details, launch_state="standing")
    sok = (standing.status == "fitted").to_numpy()
    np.testing.assert_allclose(standing.launch_height[sok], runs.cg_height_m[sok], rtol=1e-12)
    np.testing.assert_allclose(
        standing.contact_distance[sok], runs.contact_distance_m[sok], rtol=1e-12
    )


def test_alternative_separation_fits_its_own_launch(subset):
    runs, details = subset
    alt = analysis.fit_runs(runs, details, separation="last_before_landing")
    d = details.set_index("run_id").loc[alt.run_id]
    ok = (alt.status == "fitted").to_numpy()
    assert ok.any()
    np.testing.assert_allclose(alt.launch_height[ok], d.alt_launch_height[ok], rtol=1e-12)
    assert (alt.separation == "last_before_landing").all()
    # a run with no landing has no alternative separation: named, not fitted
    none = d.alt_launch_speed.isna().to_numpy()
    assert alt.status[none].str.startswith("not representable").all()


def test_each_fit_names_its_front_and_why_a_run_is_not_fitted(tables):
    """The front is read from the run's notes (the run table's vehicle column holds the
    preset: low-sedan's is "sedan"); a run launched above its surface angle is named with
    the angle, the allowed range and the reason."""
    runs, details = tables
    ids = ["open-SUV-male50-20kmh", "open-low-sedan-child6-30kmh", "open-OneBox-male50-20kmh"]
    some = runs.set_index("run_id").loc[ids].reset_index()
    fits = analysis.fit_runs(some, details)
    assert list(fits.front) == ["SUV", "low-sedan", "OneBox"]
    assert list(fits.status[:2]) == ["fitted", "fitted"]
    theta = some.launch_angle_deg[2]
    assert fits.gamma_deg[2] == 0.0 and theta > 0
    assert fits.status[2] == (
        f"not representable: launch_angle_deg={theta:.4g} outside (-90, 0] "
        "(the point-mass model launches at γ - atan μ <= γ)"
    )


@pytest.fixture(scope="module")
def all_fits(tables):
    """The fits of every committed 3-D run at the primary separation (about 3 s)."""
    return analysis.fit_runs(*tables)


def test_flagged_runs_are_out_of_the_claims_and_listed(all_fits):
    fits = all_fits
    flagged = fits["flags"].fillna("") != ""
    carry = fits["flags"].str.contains("carry", na=False)
    # the low sedan nearly stops under the 95th male at 20 km/h (3-D grid): a carry
    assert list(fits.run_id[carry]) == ["open-low-sedan-male95-20kmh"]
    table = analysis.claims(fits)
    assert (table.model == analysis.MODEL_LABEL).all()
    assert set(table.separation) == {"primary"}
    clean = fits[(fits.status == "fitted") & ~flagged]
    for front, g in clean.groupby("front"):
        row = table[(table.front == front) & table.claim.str.startswith("μ")].iloc[0]
        assert row["of"] == len(g)  # the flagged runs are not counted
    assert set(table.front) == set(clean.front)
    out = analysis.excluded_runs(fits)
    assert list(out.run_id) == list(fits.run_id[flagged])
    carried = out[out["flags"].str.contains("carry")].iloc[0]
    assert analysis.FLAG_MEANING["carry"] in carried.reason


def test_trend_verdicts_read_the_sorted_series():
    base = dict(front="F", separation="primary", status="fitted", flags="", ground_drag=0.5)
    rows = [
        {
            **base,
            "pedestrian": "p",
            "speed_kmh": v,
            "restitution": e,
            "impulse_ratio": mu,
            "ke_loss_percent": k,
            "critical_impulse_ratio": 1.0,
            "residual_ssq": 0.0,
        }
        for v, e, mu, k in ((40, 0.3, 0.5, 50), (20, 0.1, 0.7, 70), (30, 0.2, 0.6, 60))
    ]
    rows.append({**rows[0], "speed_kmh": 50, "restitution": 0.05, "flags": "carry"})
    t = analysis.claims(pd.DataFrame(rows)).set_index("claim")
    assert t.loc["e rises with speed", "verdict"] == "holds"  # the carry run is out
    assert t.loc["f_pc falls with speed", "verdict"] == "holds"
    rows[1]["restitution"] = 0.25  # 20 km/h above 30 km/h: e no longer rises
    t = analysis.claims(pd.DataFrame(rows)).set_index("claim")
    assert t.loc["e rises with speed", "verdict"] == "fails"


def test_the_mean_f_p_leaves_out_fits_that_do_not_determine_it():
    base = dict(front="F", separation="primary", status="fitted", flags="", pedestrian="p")
    base |= dict(restitution=0.3, impulse_ratio=0.5, ke_loss_percent=50.0)
    base |= dict(critical_impulse_ratio=1.0, residual_ssq=0.0)
    rows = [
        {**base, "speed_kmh": 20, "ground_drag": 0.4, "ground_drag_determined": True},
        {**base, "speed_kmh": 30, "ground_drag": 0.6, "ground_drag_determined": True},
        # no slide at the fit: 3.0 is only the smallest f_p that gives its throw
        {**base, "speed_kmh": 40, "ground_drag": 3.0, "ground_drag_determined": False},
    ]
    t = analysis.claims(pd.DataFrame(rows))
    row = t[t.claim.str.startswith("mean fitted f_p")].iloc[0]
    assert row.verdict == "0.50" and row["of"] == 2
    for r in rows:
        r["ground_drag_determined"] = False
    row = analysis.claims(pd.DataFrame(rows))
    row = row[row.claim.str.startswith("mean fitted f_p")].iloc[0]
    assert row.verdict == "no data" and row["of"] == 0


def test_the_mean_f_p_takes_every_run_of_a_table_without_the_determined_column():
    """A fits table without ``ground_drag_determined`` (written before that column): every
    fitted run counts in the mean f_p."""
    base = dict(front="F", separation="primary", status="fitted", flags="", pedestrian="p")
    base |= dict(restitution=0.3, impulse_ratio=0.5, ke_loss_percent=50.0)
    base |= dict(critical_impulse_ratio=1.0, residual_ssq=0.0)
    rows = [{**base, "speed_kmh": v, "ground_drag": f} for v, f in ((20, 0.4), (30, 0.7))]
    t = analysis.claims(pd.DataFrame(rows))
    row = t[t.claim.str.startswith("mean fitted f_p")].iloc[0]
    assert row.verdict == "0.55" and row["of"] == 2


def test_an_exact_match_is_a_sum_of_squares_below_1e_10():
    """The claim reads "sum of squares < 1e-10": a run at 1e-10 is not an exact match."""
    base = dict(front="F", separation="primary", status="fitted", flags="", pedestrian="p")
    base |= dict(restitution=0.3, impulse_ratio=0.5, ke_loss_percent=50.0)
    base |= dict(critical_impulse_ratio=1.0, ground_drag=0.4)
    rows = [{**base, "speed_kmh": v, "residual_ssq": r} for v, r in ((20, 0.0), (30, 1e-10))]
    t = analysis.claims(pd.DataFrame(rows)).set_index("claim")
    exact = t.loc["all matches exact (sum of squares < 1e-10)"]
    assert (exact["holds"], exact["of"], exact["verdict"]) == (1, 2, "fails")
    rows[1]["residual_ssq"] = 0.99e-10
    t = analysis.claims(pd.DataFrame(rows)).set_index("claim")
    assert t.loc["all matches exact (sum of squares < 1e-10)", "verdict"] == "holds"


def test_wood_band_is_table_1():
    wood = validation.read_reference(validation.WOOD_CSV)
    band = validation.wood_speed_band([10.0], "wrap", wood)
    assert band["mean"][0] == pytest.approx(4.0 * (10 - 1.6) ** 0.47)
    assert band["low"][0] == pytest.approx(2.3 * (10 - 1.9) ** 0.51)
    assert band["high"][0] == pytest.approx(5.3 * (10 - 1.2) ** 0.46)
    fwd = validation.wood_speed_band([9.0], "forward_projection", wood)
    assert fwd["mean"][0] == pytest.approx(3.7 * 3 - 1.5)
    assert (
        validation.wood_speed_band([1.0], "wrap", wood)["low"][0]
        != validation.wood_speed_band([1.0], "wrap", wood)["low"][0]
    )  # NaN below S_o: no speed, not zero


#: A head-strike reference row at 40 km/h (Forman et al. 2015's ranges, as the notebook reads them).
CORRIDOR_X = dict(
    source_id="X",
    evidence_level="SECONDARY",
    speed_kmh=40.0,
    head_impact_time_min_s=0.135,
    head_impact_time_max_s=0.141,
    head_wad_min_m=2.175,
    head_wad_max_m=2.2,
)


def test_head_strike_inside_and_outside_are_signed():
    ref = pd.DataFrame(
        [
            CORRIDOR_X,
            dict(
                source_id="Y",
                evidence_level="SECONDARY",
                speed_kmh=np.nan,
                head_impact_time_min_s=0.125,
                head_impact_time_max_s=0.125,
                head_wad_min_m=np.nan,
                head_wad_max_m=np.nan,
            ),
        ]
    )
    det = pd.DataFrame(
        dict(
            run_id=["a", "b", "c", "d"],
            front=["low-sedan", "SUV", "average", "low-sedan"],
            pedestrian=["male50", "male50", "child6", "male95"],
            speed_kmh=[40.0, 40.0, 40.0, 30.0],
            head_impact_time=[0.138, 0.120, np.nan, 0.138],
            head_wad=[2.19, 2.30, np.nan, 2.19],
        )
    )
    out = validation.head_strike_comparison(det, ref)
    assert list(out.run_id) == ["a", "b", "c"]  # the 30 km/h run and the speedless row skipped
    assert list(out.inside) == [True, False, False]
    assert out.time_outside_by_s[1] == pytest.approx(0.120 - 0.135)
    assert out.wad_outside_by_m[1] == pytest.approx(2.30 - 2.2)
    assert list(out.comparable) == [True, False, False]


def _two_head_strikes_at_40() -> pd.DataFrame:
    """Two runs' head-strike measures at 40 km/h (low sedan and SUV, 50th male)."""
    return pd.DataFrame(
        dict(
            run_id=["a", "b"],
            front=["low-sedan", "SUV"],
            pedestrian=["male50", "male50"],
            speed_kmh=[40.0, 40.0],
            head_impact_time=[0.138, 0.120],
            head_wad=[2.19, 2.30],
        )
    )


def test_head_strike_rows_carry_the_runs_measures_under_their_names():
    ref = pd.DataFrame([CORRIDOR_X])
    det = _two_head_strikes_at_40()
    out = validation.head_strike_comparison(det, ref)
    assert list(out.columns) == [
        "source_id",
        "evidence_level",
        "run_id",
        "front",
        "pedestrian",
        "speed_kmh",
        "comparable",
        "head_impact_time",
        "head_wad",
        "time_outside_by_s",
        "wad_outside_by_m",
        "time_inside",
        "wad_inside",
        "inside",
    ]
    assert list(out.head_impact_time) == [0.138, 0.120]
    assert list(out.head_wad) == [2.19, 2.30]


def test_a_forward_projection_run_is_judged_by_woods_forward_relation():
    """A run whose cg is below a near-vertical front's leading edge is a forward projection
    (classify_projection): its band is Wood's forward relation; the other a wrap's."""
    runs = pd.DataFrame(
        dict(
            run_id=["fwd", "wrap"],
            notes=["open-model front OneBox; 3-D", "open-model front SUV; 3-D"],
            pedestrian=["child6", "male50"],
            speed_kmh=[30.0, 40.0],
            throw_distance_m=[9.0, 12.0],
            cg_height_m=[0.6, 0.96],
            bonnet_edge_height_m=[1.0, 0.965],
            bonnet_angle_deg=[10.0, 76.6],
        )
    )
    wood = validation.read_reference(validation.WOOD_CSV)
    out = validation.throw_comparison(runs, wood)
    assert list(out.projection) == ["forward_projection", "wrap"]
    assert list(out.front) == ["OneBox", "SUV"]
    for i, kind in enumerate(out.projection):
        band = validation.wood_speed_band([out.throw_distance_m[i]], kind, wood)
        assert (out.v_low[i], out.v_mean[i], out.v_high[i]) == pytest.approx(
            (band["low"][0], band["mean"][0], band["high"][0])
        )
    assert out.v_mean[0] == pytest.approx(3.7 * 3 - 1.5)  # A √S + B at S = 9 m (Table 1)


def test_reference_files_carry_their_sources():
    for path in (validation.PMHS_CSV, validation.WOOD_CSV):
        text = path.read_text(encoding="utf-8")
        assert text.startswith("#")
        table = validation.read_reference(path)
        assert "source" in table.columns and table.source.notna().all()
    pmhs = validation.read_reference(validation.PMHS_CSV)
    assert pmhs.evidence_level.str.startswith("SECONDARY").all()  # say so wherever shown
    forman = pmhs[pmhs.source_id.str.startswith("Forman")].iloc[0]
    assert (forman.head_impact_time_min_s, forman.head_impact_time_max_s) == (0.135, 0.141)
    assert (forman.head_wad_min_m, forman.head_wad_max_m) == (2.175, 2.2)


def test_open_model_strikes_the_head_later_than_the_cadavers(tables):
    """docs/open-multibody.md and notebook 07: no comparable 3-D run (sedan-like front, adult
    male, 40 km/h) falls in Forman et al. (2015)'s secondary ranges; every one strikes later,
    the average front's lower and the low sedan's higher on the front."""
    _, details = tables
    ref = validation.read_reference(validation.PMHS_CSV)
    out = validation.head_strike_comparison(details, ref)
    forman = out[out.source_id.str.startswith("Forman") & out.comparable]
    assert len(forman) == 4
    assert not forman.inside.any()
    assert (forman.time_outside_by_s > 0).all()
    wad = forman.set_index("front").wad_outside_by_m
    assert (wad["average"] < 0).all() and (wad["low-sedan"] > 0).all()


def test_open_throws_inside_the_real_world_band_but_the_low_sedan_adults_at_20(tables):
    """Notebook 07 and docs/open-multibody.md: 78 of the 80 3-D throws lie inside Wood et al.
    (2005)'s band; the low sedan's adult males at 20 km/h are thrown too short for the speed
    (the carry and fall-off regime of a braking front)."""
    runs, _ = tables
    out = validation.throw_comparison(runs, validation.read_reference(validation.WOOD_CSV))
    assert len(out) == len(runs) == 80
    outside = out[~out.inside]
    assert list(outside.run_id) == ["open-low-sedan-male50-20kmh", "open-low-sedan-male95-20kmh"]
    assert (outside.speed_m_per_s > outside.v_high).all()
    # the band is the 0.1-99.9 percentile of Wood et al.'s speeds at the run's throw
    r = out.iloc[0]
    band = validation.wood_speed_band(
        [r.throw_distance_m], r.projection, validation.read_reference(validation.WOOD_CSV)
    )
    assert (r.v_low, r.v_high) == pytest.approx((band["low"][0], band["high"][0]))


def scan_runs(case_list):
    """Stand-ins for the calibration scan's runs (no simulation): each run's head strike
    follows from its stiffness scale k, so a row can be traced to its case."""
    from types import SimpleNamespace

    return [
        SimpleNamespace(
            head_impact_time=0.125 * k,
            head_wad=1.5 + k,
            head_impact_speed=10.0 - k,
            head_impact_part="bonnet" if k < 2 else "windscreen",
            launch_speed=9.0 + k,
        )
        for k in (c[3]["stiffness_scale"] for c in case_list)
    ]


def test_stiffness_scan_runs_each_scale_cut_at_0_5_s_and_tabulates_its_head_strike(monkeypatch):
    from pedthrow.multibody import calibration

    seen = []

    def fake_grid(case_list, **kw):
        seen.append((list(case_list), kw))
        return scan_runs(case_list)

    monkeypatch.setattr(calibration, "run_grid", fake_grid)
    scan = calibration.stiffness_scan(scales=(0.5, 2), workers=3, side="right")
    assert seen == [
        (
            [
                (
                    "low-sedan",
                    "male50",
                    40.0,
                    {"stiffness_scale": k, "max_time": 0.5, "side": "right"},
                )
                for k in (0.5, 2.0)
            ],
            {"workers": 3},
        )
    ]
    assert list(scan.columns) == [
        "case",
        "stiffness_scale",
        "head_impact_time_s",
        "head_wad_m",
        "head_impact_speed_m_per_s",
        "head_impact_part",
        "launch_speed_m_per_s",
    ]
    assert scan.to_dict("list") == {
        "case": ["low-sedan/male50/40 km/h"] * 2,
        "stiffness_scale": [0.5, 2.0],
        "head_impact_time_s": [0.0625, 0.25],
        "head_wad_m": [2.0, 3.5],
        "head_impact_speed_m_per_s": [9.5, 8.0],
        "head_impact_part": ["bonnet", "windscreen"],
        "launch_speed_m_per_s": [9.5, 11.0],
    }
    # the scan's table is what adopted_scale reads: 0.25 s is the one inside [0.2, 0.3] s
    assert calibration.adopted_scale(scan, 0.2, 0.3) == 2.0


def test_adopted_scale_is_the_one_inside_the_range_nearest_its_middle_or_nan():
    from pedthrow.multibody.calibration import adopted_scale

    scan = pd.DataFrame(
        {"stiffness_scale": [0.5, 1.0, 2.0, 4.0], "head_impact_time_s": [0.2, 0.15, 0.115, 0.1]}
    )
    # 0.15 s and 0.115 s are both inside [0.11, 0.16] s; 0.15 s is nearer its middle 0.135 s
    assert adopted_scale(scan, 0.11, 0.16) == 1.0
    assert adopted_scale(scan, 0.105, 0.125) == 2.0  # only 0.115 s inside
    assert np.isnan(adopted_scale(scan, 0.3, 0.4))  # none inside: nothing calibrated


def _as_printed(fresh: pd.DataFrame) -> pd.DataFrame:
    """A fresh table as a CSV writes it (6 significant digits) and reads it back."""
    from io import StringIO

    return pd.read_csv(StringIO(fresh.to_csv(index=False, float_format="%.6g")))


def _same_table(fresh: pd.DataFrame, committed: pd.DataFrame) -> None:
    pd.testing.assert_frame_equal(
        _as_printed(fresh).reset_index(drop=True),
        committed.reset_index(drop=True),
        check_dtype=False,
        rtol=5e-6,
    )


def test_fresh_fits_claims_and_exclusions_are_notebook_07s_tables(all_fits):
    """fit_runs -> claims and excluded_runs of the committed runs give figures/ext_open_claims
    (its primary-separation rows) and ext_open_excluded.csv, every column and value; the
    columns are the documented ones."""
    fits = all_fits
    assert list(fits.columns) == list(analysis.FIT_COLUMNS)
    table = analysis.claims(fits)
    assert list(table.columns) == CLAIM_TABLE_COLUMNS
    assert (table.holds.dtype, table["of"].dtype) == ("Int64", "Int64")
    committed = pd.read_csv(FIGURES / "ext_open_claims.csv")
    _same_table(table, committed[committed.separation == "primary"])
    out = analysis.excluded_runs(fits)
    assert list(out.columns) == ["run_id", "front", "pedestrian", "speed_kmh", "flags", "reason"]
    _same_table(out, pd.read_csv(FIGURES / "ext_open_excluded.csv"))


def test_fresh_evidence_comparisons_are_notebook_07s_tables(tables):
    runs, details = tables
    wood = validation.read_reference(validation.WOOD_CSV)
    throw = validation.throw_comparison(runs, wood)
    assert list(throw.columns) == [
        "run_id",
        "front",
        "pedestrian",
        "speed_kmh",
        "throw_distance_m",
        "projection",
        "v_low",
        "v_mean",
        "v_high",
        "speed_m_per_s",
        "inside",
    ]
    _same_table(throw, pd.read_csv(FIGURES / "ext_open_throw_wood.csv"))
    head = validation.head_strike_comparison(
        details, validation.read_reference(validation.PMHS_CSV)
    )
    _same_table(head, pd.read_csv(FIGURES / "ext_open_head_strike.csv"))


def _fit_row(**given):
    """One committed run's row (SUV, 50th male, 20 km/h) with ``given`` changed."""
    runs = pd.read_csv(GENERATED / "open_multibody.csv", comment="#")
    details = pd.read_csv(GENERATED / "open_multibody_details.csv", comment="#")
    row = runs[runs.run_id == "open-SUV-male50-20kmh"].merge(
        details[["run_id", "launch_height", "launch_position"]], on="run_id"
    )
    return row.assign(**given)


def test_a_launch_at_the_surface_angle_is_fitted_and_one_above_it_is_named():
    """The rejection "launched above γ" on both sides of γ (the SUV's 76.6 deg here, its
    preset's impact_angle_deg): at γ the run is fitted, 0.01 deg above it is not
    representable; a run with no launch speed is named too."""
    gamma = 76.6
    at, above, none = (
        analysis.fit_runs(_fit_row(**kw))
        for kw in (
            {"launch_angle_deg": gamma},
            {"launch_angle_deg": gamma + 0.01},
            {"launch_speed_m_per_s": np.nan},
        )
    )
    assert at.gamma_deg[0] == gamma and at.status[0] == "fitted"
    assert above.status[0] == (
        "not representable: launch_angle_deg=76.61 outside (-90, 76.6] "
        "(the point-mass model launches at γ - atan μ <= γ)"
    )
    assert none.status[0] == "not representable: launch_speed=nan outside finite (no value)"
    assert above.restitution.isna().all() and list(above.columns) == list(analysis.FIT_COLUMNS)


def test_fit_runs_names_the_columns_it_cannot_find_and_bad_options():
    row = _fit_row().drop(columns=["launch_height"])
    with pytest.raises(KeyError, match="columns launch_height are neither in the runs"):
        analysis.fit_runs(row)
    with pytest.raises(ValueError, match="separation='x' is not one of primary, last_before"):
        analysis.fit_runs(row, separation="x")
    with pytest.raises(ValueError, match="launch_state='x' is not 'separation' or 'standing'"):
        analysis.fit_runs(row, launch_state="x")


def test_an_excluded_run_gives_the_reason_of_each_flag():
    fits = pd.DataFrame(
        dict(
            run_id=["a", "b", "c"],
            front=["F"] * 3,
            pedestrian=["p"] * 3,
            speed_kmh=[20.0, 30.0, 40.0],
            flags=["carry;odd_flag", "", np.nan],
        )
    )
    out = analysis.excluded_runs(fits)
    assert out.to_dict("list") == {
        "run_id": ["a"],
        "front": ["F"],
        "pedestrian": ["p"],
        "speed_kmh": [20.0],
        "flags": ["carry;odd_flag"],
        "reason": [analysis.FLAG_MEANING["carry"] + "; odd_flag"],
    }


def test_adopted_scale_prefers_the_middle_over_a_time_nearer_the_upper_end():
    from pedthrow.multibody.calibration import adopted_scale

    scan = pd.DataFrame({"stiffness_scale": [1.0, 2.0], "head_impact_time_s": [0.155, 0.13]})
    assert adopted_scale(scan, 0.11, 0.16) == 2.0  # 0.13 s is nearer the middle, 0.135 s
    assert adopted_scale(scan, 0.13, 0.155) == 1.0  # a tie at the bounds: the first
    assert adopted_scale(scan, 0.131, 0.154) != adopted_scale(scan, 0.131, 0.154)  # none: NaN


@pytest.mark.parametrize(
    ("value", "by"),
    [(0.9, -0.1), (1.0, 0.0), (1.5, 0.0), (2.0, 0.0), (2.25, 0.25), (np.nan, np.nan)],
)
def test_outside_by_is_signed_and_zero_on_the_bounds(value, by):
    got = validation.outside_by([value], 1.0, 2.0)[0]
    assert got == pytest.approx(by, nan_ok=True)
    assert np.isnan(validation.outside_by([1.5], None, 2.0)[0])  # a missing bound: NaN


def test_a_nan_written_as_text_is_no_flag():
    """A flags cell that reads "nan" (a float NaN turned to text) or a "nan" among the flags is
    no flag: the fit's row has no flags and an excluded run gives only its real flags' reasons."""
    fits = analysis.fit_runs(_fit_row(flags="nan"))
    assert fits["flags"][0] == "" and fits.status[0] == "fitted"
    table = pd.DataFrame(
        dict(run_id=["a"], front=["F"], pedestrian=["p"], speed_kmh=[20.0], flags=["carry;nan"])
    )
    assert list(analysis.excluded_runs(table).reason) == [analysis.FLAG_MEANING["carry"]]


def test_fit_runs_names_the_details_table_it_would_read_the_missing_columns_from():
    row = _fit_row().drop(columns=["launch_height", "launch_position"])
    with pytest.raises(KeyError) as err:
        analysis.fit_runs(row)
    assert err.value.args[0] == (
        "fit_runs: columns launch_height, launch_position are neither in the runs nor in the "
        "details table (data/generated/open_multibody_details.csv)"
    )


def test_head_strike_rows_of_two_sources_at_one_speed_are_numbered_on():
    """Two reference rows at the run's speed: one row per (source, run), the second source's
    rows after the first's, numbered 0, 1, 2, ... (not each source's from 0 again)."""
    ref = pd.DataFrame([CORRIDOR_X, {**CORRIDOR_X, "source_id": "Z"}])
    det = _two_head_strikes_at_40()
    out = validation.head_strike_comparison(det, ref)
    assert list(out.index) == [0, 1, 2, 3]
    assert list(out.source_id) == ["X", "X", "Z", "Z"]
    assert list(out.run_id) == ["a", "b", "a", "b"]
    assert out.loc[3, "time_outside_by_s"] == pytest.approx(0.120 - 0.135)


@pytest.mark.parametrize(
    ("vehicle", "expected"),
    [
        ("OneBox", (0.0, "vehicles.csv OneBox impact_angle_deg")),  # Appendix B: 0 deg
        ("SUV", (76.6, "vehicles.csv SUV impact_angle_deg")),
        ("sedan", (70.0, "the run's bonnet angle")),  # no impact_angle_deg in its preset
    ],
)
def test_the_launch_surface_angle_is_the_presets_else_the_runs_bonnet_angle(vehicle, expected):
    got = analysis.launch_surface_angle_deg({"vehicle": vehicle, "bonnet_angle_deg": 70.0})
    assert got == expected


def test_fresh_fits_are_the_committed_fits_table_every_column_and_value(all_fits):
    """fit_runs of the committed runs gives figures/ext_open_fig5_coefficients.csv (the fits
    behind notebook 07's figures): each run's front, γ, flags, status (or why not fitted),
    the fitted e, μ, f_p and the inputs used, to the 6 digits printed."""
    _same_table(all_fits, pd.read_csv(FIGURES / "ext_open_fig5_coefficients.csv"))


def test_a_throw_on_the_edges_of_woods_band_is_inside_and_at_s_o_there_is_no_speed():
    """inside is v_low <= v <= v_high: runs at exactly the 0.1 and 99.9 percentile speeds of
    their throw are inside, one 1e-9 m/s below the low edge is not; at S = S_o (1.9 m for the
    0.1 percentile, 1.6 m for the mean) the wrap relation gives no speed (NaN), not 0."""
    wood = validation.read_reference(validation.WOOD_CSV)
    band = validation.wood_speed_band([10.0], "wrap", wood)
    low, high = band["low"][0], band["high"][0]
    speeds = [low * 3.6, high * 3.6, (low - 1e-9) * 3.6]
    runs = pd.DataFrame(
        dict(
            run_id=["low", "high", "below"],
            notes=["open-model front SUV; 3-D"] * 3,
            pedestrian=["male50"] * 3,
            speed_kmh=speeds,
            throw_distance_m=[10.0] * 3,
            cg_height_m=[0.96] * 3,
            bonnet_edge_height_m=[0.965] * 3,
            bonnet_angle_deg=[76.6] * 3,
        )
    )
    out = validation.throw_comparison(runs, wood)
    assert list(out.projection) == ["wrap"] * 3
    assert list(out.speed_m_per_s[:2]) == [low, high]
    assert list(out.inside) == [True, True, False]
    at_so = validation.wood_speed_band([1.9, 1.6], "wrap", wood)
    assert np.isnan(at_so["low"][0]) and np.isnan(at_so["mean"][1])
    assert at_so["mean"][0] == pytest.approx(4.0 * 0.3**0.47)


def test_throw_comparison_returns_its_speeds_as_floats_and_inside_as_booleans():
    """Wood's band speeds are float columns even where a projection has no run (NaN), not
    object columns; ``inside`` is a boolean column."""
    wood = validation.read_reference(validation.WOOD_CSV)
    runs = pd.read_csv(GENERATED / "open_multibody.csv", comment="#", nrows=3)
    out = validation.throw_comparison(runs, wood)
    for k in ("v_low", "v_mean", "v_high", "speed_m_per_s", "throw_distance_m"):
        assert out[k].dtype == np.float64, k
    assert out["inside"].dtype == bool


def test_claims_of_fits_with_no_clean_fitted_run_are_an_empty_table_with_its_columns():
    fits = pd.DataFrame(
        {"status": ["failed", "fitted"], "flags": ["", "carry"], "separation": ["primary"] * 2}
        | {"front": ["F", "F"], "pedestrian": ["p", "p"], "speed_kmh": [20.0, 30.0]}
    )
    table = analysis.claims(fits)
    assert table.empty
    assert list(table.columns) == CLAIM_TABLE_COLUMNS
    assert (table.holds.dtype, table["of"].dtype) == ("Int64", "Int64")


def _clean_fit(front, separation, speed_kmh):
    """A fitted, unflagged run's row of a fits table (what :func:`analysis.claims` reads)."""
    return dict(front=front, separation=separation, status="fitted", flags="", pedestrian="p") | {
        "speed_kmh": speed_kmh,
        "restitution": 0.3,
        "impulse_ratio": 0.5,
        "ke_loss_percent": 50.0,
        "critical_impulse_ratio": 1.0,
        "residual_ssq": 0.0,
        "ground_drag": 0.4,
    }


def test_claims_rows_come_in_the_order_of_the_fits_separations_and_fronts():
    """One block of rows per (separation, front), in the order they first appear in the fits
    (the primary separation's before the alternative's, the low sedan before the SUV, as
    given), each block the claims in CLAIMS' order and the mean f_p last."""
    fits = pd.DataFrame(
        [
            _clean_fit(front, sep, v)
            for sep in ("primary", "last_before_landing")
            for front in ("low-sedan", "SUV")
            for v in (20.0, 30.0)
        ]
    )
    table = analysis.claims(fits)
    blocks = [
        ("primary", "low-sedan"),
        ("primary", "SUV"),
        ("last_before_landing", "low-sedan"),
        ("last_before_landing", "SUV"),
    ]
    per_block = len(analysis.CLAIMS) + 1
    assert list(zip(table.separation, table.front, strict=True)) == [
        b for b in blocks for _ in range(per_block)
    ]
    assert list(table.claim[:per_block]) == [
        *(name for name, _, _ in analysis.CLAIMS),
        "mean fitted f_p (paper: 0.42 over the MADYMO fits; runs whose fit determines f_p)",
    ]
    assert list(table.index) == list(range(len(blocks) * per_block))


def test_fit_runs_refuses_runs_without_a_run_id_by_that_name():
    """A runs table without its ``run_id`` column is refused with KeyError 'run_id', whether
    its launch columns are its own or would be read from the details table by run id."""
    row = _fit_row()
    details = row[["run_id", "launch_height", "launch_position"]]
    without_id = row.drop(columns=["run_id"])
    for runs, given in (
        (without_id, None),
        (without_id.drop(columns=["launch_height", "launch_position"]), details),
    ):
        with pytest.raises(KeyError) as err:
            analysis.fit_runs(runs, given)
        assert err.value.args == ("run_id",)


def test_adopted_scale_counts_a_time_on_either_bound_as_inside():
    """The range is closed, [t_min, t_max]: a head impact time exactly on a bound is inside
    (the only one inside here, so adopted)."""
    from pedthrow.multibody.calibration import adopted_scale

    scan = pd.DataFrame({"stiffness_scale": [1.0, 2.0], "head_impact_time_s": [0.2, 0.11]})
    assert adopted_scale(scan, 0.11, 0.16) == 2.0  # on the lower bound
    assert adopted_scale(scan, 0.05, 0.11) == 2.0  # on the upper bound
    assert adopted_scale(scan, 0.2, 0.3) == 1.0


def test_adopted_scale_reads_head_impact_times_given_as_objects_or_text_as_seconds():
    """A scan whose head impact times are not a float column (None for a run without a head
    strike, or the numbers as text, as a CSV read with dtype=str gives them) is read as the
    floats they stand for: None and an empty cell are no strike, never inside the range."""
    from io import StringIO

    from pedthrow.multibody.calibration import adopted_scale

    scan = pd.DataFrame(
        {
            "stiffness_scale": [0.5, 1.0, 2.0],
            "head_impact_time_s": pd.Series([None, 0.15, 0.115], dtype=object),
        }
    )
    assert adopted_scale(scan, 0.11, 0.16) == 1.0
    assert adopted_scale(scan, 0.105, 0.125) == 2.0
    assert np.isnan(adopted_scale(scan, 0.3, 0.4))
    text = pd.read_csv(
        StringIO("stiffness_scale,head_impact_time_s\n0.5,\n1.0,0.15\n2.0,0.115\n"), dtype=str
    ).assign(stiffness_scale=lambda t: t.stiffness_scale.astype(float))
    assert not pd.api.types.is_numeric_dtype(text.head_impact_time_s)  # text, not numbers
    assert adopted_scale(text, 0.11, 0.16) == 1.0
    assert adopted_scale(text, 0.105, 0.125) == 2.0
