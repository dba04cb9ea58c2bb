"""The case report's texts and tables as :func:`report_context` builds them, read back whole
from small reconstructions built here (200 samples of Appendix B's OneBox and child): the
sentences about filtering, the Searle and Toor–Araszewski cells when a value is missing or
not finite, the table ids and headers the template and the HTML rely on, the inputs table's
extra rows, the figures' labels and colours, the sample the trajectory is run at.

Only the Reconstruction (analysis code) is shared between tests; every context, table and
figure is built in the test that reads it.
"""

from __future__ import annotations

import dataclasses
import math
from types import SimpleNamespace

import numpy as np
import pytest

from pedthrow.analysis.reconstruct import (
    KMH,
    SPEED_BOUNDS,
    SPEED_LIMIT,
    fixed,
    reconstruct,
    sensitivity,
    uniform,
)
from pedthrow.model.throw import throw
from pedthrow.present import casereport
from tests.cases import APPENDIX_B_RANGES

THROW = 18.76  # m, Appendix B


def _reconstruct(**kw):
    return reconstruct(THROW, samples=200, seed=1, **{**APPENDIX_B_RANGES, **kw})


@pytest.fixture(scope="module")
def forward():
    """h 0.6-0.7 m below b = 0.8 m: a forward projection; a third of the samples rejected."""
    return _reconstruct(bonnet_edge_height=0.8)


@pytest.fixture(scope="module")
def sens(forward):
    return sensitivity(forward)


def _context(result, *, sources=None, omit=(), sens=None, bounds=None, **extra):
    analysis = {"result": result, "bounds": bounds, "sources": sources or {}, "omit": omit}
    analysis.update(extra)
    if sens is not None:
        analysis["sensitivity"] = sens
    return casereport.report_context(analysis, title="test case", command="pedthrow report x")


def test_inputs_table_id_header_rows_and_extra_rows_in_order(forward):
    sources = {"vehicle_mass": "user", "contact_decel": "= a_2 (default)"}
    t = _context(forward, sources=sources, omit=("vehicle_decel",))["inputs"]
    assert t["id"] == "t-inputs"
    assert t["columns"] == ["input", "symbol", "value or distribution", "unit", "source"]
    assert t["widths"] == [27, 8, 22, 7, 36]
    assert t["rows"] == [
        ["throw distance", "s_p", "18.76", "m", ""],
        ["vehicle mass", "m_c", "2350", "kg", "user"],
        ["pedestrian mass", "m_p", "23", "kg", ""],
        ["launch surface angle from the vertical", "γ", "uniform 0 to 10", "°", ""],
        ["restitution", "e", "uniform 0 to 0.3", "", ""],
        ["impulse ratio", "μ", "uniform 0 to 0.1", "", ""],
        ["ground drag", "f_p", "uniform 0.45 to 0.75", "", ""],
        ["pedestrian cg (launch) height", "h", "uniform 0.6 to 0.7", "m", ""],
        [
            "vehicle deceleration after contact",
            "a_2",
            "not given",
            "g",
            "not needed: x_L = 0 and no vehicle travel or rest gap",
        ],
        ["vehicle travel during contact", "x_L", "0", "m", ""],
        ["vehicle travel before braking", "s_1", "0", "m", ""],
        ["road grade", "φ", "0", "°", ""],
        ["gravity", "g", "9.81", "m/s²", ""],
        ["vehicle deceleration during contact", "a_1", "= a_2", "g", "= a_2 (default)"],
    ]
    assert t["notes"] == [
        "Angles are shown in degrees (the model works in radians); ranges are the "
        "reconstructionist's statement of how closely the model's parameters match this "
        "accident (Brach 2016)."
    ]


def test_an_input_without_a_label_is_shown_by_its_name_spaced(forward):
    r = dataclasses.replace(forward, inputs={**forward.inputs, "tyre_scuff_length": fixed(2.0)})
    rows = _context(r, sources={"tyre_scuff_length": "scene"})["inputs"]["rows"]
    assert ["tyre scuff length", "", "2", "", "scene"] in rows


def test_after_filtering_the_meaning_says_how_many_were_rejected_and_why_it_matters(forward):
    mc = _context(forward)["mc"]
    assert mc["meaning"][1] == (
        "After filtering: 60 of 200 samples (30.0 %) were rejected (reasons below). The "
        "percentiles are conditional on admissibility and on the scene constraints: the "
        "accepted inputs are no longer independent nor distributed as stated (compare the "
        "accepted samples' inputs with the stated ones below)."
    )
    assert (mc["samples"], mc["accepted"], mc["accepted_share"]) == (200, 140, "70.0")
    assert mc["rejected"]["id"] == "t-rejected"
    assert mc["rejected"]["columns"] == ["reason", "samples", "share of all, %"]
    assert [row[1:] for row in mc["rejected"]["rows"]] == [["60", "30.0"]]


def test_without_filtering_the_meaning_says_nothing_was_filtered():
    r = _reconstruct(impulse_ratio=0.0, bonnet_edge_height=0.8)
    assert r.valid.all()
    mc = _context(r)["mc"]
    assert mc["meaning"][1] == "Every sample has an admissible solution: nothing was filtered."
    assert mc["rejected"] is None
    assert mc["accepted_share"] == "100.0"


def test_percentile_and_accepted_input_tables_with_their_ids_and_headers(forward):
    mc = _context(forward)["mc"]
    t = mc["table"]
    assert t["id"] == "t-percentiles"
    assert t["columns"] == ["quantity", "impact speed, km/h", "Monte Carlo SE, km/h"]
    assert [row[0] for row in t["rows"]] == ["5th percentile", "median", "95th percentile"]
    assert [row[1] for row in t["rows"]] == [
        casereport.num(forward.percentiles[q], 1) for q in (5, 50, 95)
    ]
    a = mc["accepted_inputs"]
    assert a["id"] == "t-accepted-inputs"
    assert a["columns"] == [
        "input",
        "unit",
        "stated",
        "accepted 5th pct",
        "accepted median",
        "accepted 95th pct",
    ]
    assert a["numeric"] == [False, False, False, True, True, True]
    gamma = np.degrees(forward.draws["impact_angle"][forward.valid])
    assert a["rows"][0] == [
        "launch surface angle from the vertical γ",
        "°",
        "uniform 0 to 10",
        *(casereport.sig(x) for x in np.percentile(gamma, [5, 50, 95])),
    ]


def test_launch_angle_sentence_gives_the_range_and_the_5th_to_95th_percentile(forward):
    theta = forward.launch_angle_percentiles_deg()
    n = casereport.num
    assert _context(forward)["mc"]["launch_angle"] == (
        f"Launch angle of the accepted samples: {n(theta[0])}° to {n(theta[100])}° "
        f"(5th to 95th percentile {n(theta[5])}° to {n(theta[95])}°)."
    )


def test_a_bound_at_the_lower_search_limit_names_that_limit():
    lo, hi = SPEED_BOUNDS[0] * KMH, SPEED_LIMIT * KMH
    assert casereport._search_limit(lo) == (
        f"at the search limit ({casereport.num(lo, 1)} km/h): the true value may be lower"
    )
    assert casereport.num(lo, 1) == "1.8"
    assert casereport._search_limit(hi) == (
        f"at the search limit ({casereport.num(hi, 1)} km/h): the true value may be higher"
    )
    assert casereport._search_limit(0.5 * (lo + hi)) == "inside the search range"


def test_projection_rules_are_attributed_and_say_what_decided_the_case(forward):
    p = _context(forward)["projection"]
    assert p["kind"] == "forward"
    t = p["table"]
    assert t["id"] == "t-projection-rules"
    assert t["columns"] == ["rule", "made by", "in this case"]
    assert [row[1:] for row in t["rows"][:2]] == [
        [casereport.RULE_SOURCE, "decided the case"],
        ["the pedthrow project (not in Brach 2016)", "did not apply"],
    ]
    assert t["rows"][2][2] == "applied (by projection)"


def test_type_one_rows_show_toor_and_both_searle_ranges(forward):
    t = _context(forward)["type1"]
    f = forward.formulas
    assert t["id"] == "t-type1"
    assert t["columns"] == ["relation", "speed of", "km/h", "applies to"]
    rows = {row[0]: row[1:] for row in t["rows"]}
    assert rows["Toor–Araszewski (Brach 2016 Eq 8)"] == [
        "impact speed",
        casereport.num(f["toor_araszewski_kmh"], 1),
        "forward projection",
    ]
    assert rows["Toor–Araszewski (Brach 2016 Eq 8)"][1] == "50.0"
    n = casereport.num
    assert rows["Searle, minimum to maximum"] == [
        "projection (launch) speed",
        f"{n(f['searle_min_kmh'])} to {n(f['searle_max_kmh'])}",
        f["searle_is"],
    ]
    imp = f["searle_impact_kmh"]
    assert rows["Searle, as impact speed"] == [
        "impact speed",
        f"{n(imp[0])} to {n(imp[1])}",
        f["searle_impact_note"],
    ]
    assert rows["Wood et al. (2005), wrap (real accidents)"][1] == (
        "54.8 (0.1–99.9 %: 35.0 to 71.3)"
    )


@pytest.mark.parametrize("end", ["searle_min_kmh", "searle_max_kmh"])
@pytest.mark.parametrize("value", [math.inf, math.nan])
def test_a_non_finite_searle_end_is_said_to_be_not_computable(forward, end, value):
    r = dataclasses.replace(forward, formulas={**forward.formulas, end: value})
    rows = {row[0]: row[2] for row in _context(r)["type1"]["rows"]}
    assert rows["Searle, minimum to maximum"] == (
        "not computable (the slide would start before the launch: f_p h > s)"
    )


def test_missing_toor_and_searle_impact_speeds_are_shown_as_dashes(forward):
    f = {**forward.formulas, "toor_araszewski_kmh": None, "searle_impact_kmh": None}
    rows = {
        row[0]: row[2]
        for row in _context(dataclasses.replace(forward, formulas=f))["type1"]["rows"]
    }
    assert rows["Toor–Araszewski (Brach 2016 Eq 8)"] == "—"
    assert rows["Searle, as impact speed"] == "—"


def test_searle_values_a_hair_off_the_range_ends_are_not_called_the_ends(forward):
    lo, hi = forward.inputs["ground_drag"].box("ground_drag")
    assert casereport._which_ends(forward, "ground_drag", (lo, hi)) == "the ends of its range"
    near = (lo * (1 + 1e-9), hi * (1 - 1e-9))
    assert casereport._which_ends(forward, "ground_drag", near) == "the values the analysis used"
    assert casereport._which_ends(forward, "vehicle_mass", (1.0, 2.0)) == "fixed"


def test_relations_carried_by_the_result_get_a_table_each():
    result = SimpleNamespace(
        formulas={"toor_araszewski_kmh": 50.0, "ravani_kmh": 41.25, "ravani_note": "a note"},
        relations={"wood": {"mean_kmh": 52.25, "fit": "Table 1"}, "extra": 0.5},
    )
    tables = casereport._further_relations(result)
    assert [t["id"] for t in tables] == ["t-relation-ravani", "t-relation-wood", "t-relation-extra"]
    assert [t["rows"] for t in tables] == [
        [["ravani", "km/h", "41.2"], ["ravani note", "", "a note"]],
        [["mean kmh", "km/h", "52.2"], ["fit", "", "Table 1"]],
        [["value", "", "0.5"]],
    ]
    assert tables[0]["columns"] == ["quantity", "unit", "value"]


def test_sensitivity_table_id_header_and_rows(forward, sens):
    t = _context(forward, sens=sens)["sensitivity"]
    assert t["id"] == "t-sensitivity"
    assert t["columns"] == [
        "input",
        "unit",
        "5th pct value",
        "95th pct value",
        "speed at 5th, km/h",
        "speed at 95th, km/h",
        "swing, km/h",
    ]
    s = next(sens.itertuples())
    assert len(t["rows"]) == len(sens)
    assert t["rows"][0][4:] == [
        casereport.num(s.speed_kmh_at_low, 1),
        casereport.num(s.speed_kmh_at_high, 1),
        casereport.num(s.swing_kmh, 1),
    ]


def test_priors_named_in_the_result_options_are_shown(forward):
    r = dataclasses.replace(forward, options={**forward.options, "priors": "calibrated (Table 1)"})
    assert _context(r)["priors"] == "calibrated (Table 1)"
    assert _context(r, priors={"set": "a", "source": "b"})["priors"] == "set: a; source: b"
    assert _context(forward)["priors"] is None


def test_median_sample_speed_and_inputs_as_shown(forward):
    ms = _context(forward)["median_sample"]
    i = casereport.median_sample(forward)
    assert ms["index"] == i
    assert ms["speed"] == casereport.num(forward.speed_kmh[i], 1)
    assert ms["table"]["id"] == "t-median-sample"
    assert ms["table"]["rows"][0] == ["throw distance s_p", "m", "18.76"]
    gamma = forward.draws["impact_angle"][i]
    assert ms["table"]["rows"][3] == [
        "launch surface angle from the vertical γ",
        "°",
        casereport.num(math.degrees(gamma), 2),
    ]


def test_the_trajectory_is_the_model_run_at_the_median_sample(forward):
    i = casereport.median_sample(forward)
    res = casereport._median_case({"result": forward}, i)
    d = {**forward.fixed_inputs, **{k: v[i] for k, v in forward.draws.items()}}
    ref = throw(
        forward.speed_kmh[i] / KMH,
        d["vehicle_mass"],
        d["pedestrian_mass"],
        d["impact_angle"],
        d["restitution"],
        d["impulse_ratio"],
        d["ground_drag"],
        d["launch_height"],
        d["vehicle_decel"],
        gravity=d["gravity"],
    )
    assert float(res.throw_distance) == pytest.approx(float(ref.throw_distance), rel=1e-12)
    assert float(res.launch_speed) == pytest.approx(float(ref.launch_speed), rel=1e-12)


def test_figures_labels_band_colours_captions_and_two_trajectory_panels(forward, sens, monkeypatch):
    from matplotlib.colors import to_rgb

    drawn = []
    monkeypatch.setattr(casereport, "_png", lambda fig: drawn.append(fig) or "png")
    analysis = {
        "result": forward,
        "bounds": _bounds(speed_kmh_max=58.96),
        "omit": ("vehicle_decel",),
        "sensitivity": sens,
    }
    figs = casereport.figures(analysis)
    speed, tornado, trajectory = drawn
    (ax,) = speed.axes
    assert (ax.get_xlabel(), ax.get_ylabel()) == ("impact speed, km/h", "samples")
    handles, texts = ax.get_legend_handles_labels()
    p = forward.percentiles
    assert texts == [
        "accepted samples",
        "5th–95th percentile",
        f"median {casereport.num(p[50])} km/h",
        "bounds 40.0–59.0 km/h",
        "Toor–Araszewski",
        "Searle as impact speed",
    ]
    band = handles[1]
    assert (band.get_x(), band.get_x() + band.get_width()) == pytest.approx((p[5], p[95]))
    (ax,) = tornado.axes
    colours = {tuple(b.get_facecolor()[:3]) for b in ax.patches}
    assert colours == {to_rgb("C0"), to_rgb("C1")}
    assert [t.get_text() for t in ax.get_yticklabels()] == [
        casereport._LABEL[k][1] for k in sens.input
    ]
    assert len(trajectory.axes) == 2
    i = casereport.median_sample(forward)
    assert [(f["id"], f["sample"], f["png"]) for f in figs] == [
        ("fig-speed", "accepted", "png"),
        ("fig-sensitivity", "sensitivity", "png"),
        ("fig-trajectory", str(i), "png"),
    ]
    assert figs[0]["drawn_from"] == "all 140 accepted samples"
    assert figs[2]["drawn_from"] == f"sample {i}, the accepted sample nearest the median"
    assert figs[2]["caption"].endswith(
        "and both against time. The vehicle's rest position uses a stand-in a_2 (not given)."
    )


def test_the_inputs_table_lists_derived_mu_the_bonnet_edge_and_the_scene_measurements(forward):
    inputs = {k: v for k, v in forward.inputs.items() if k != "impulse_ratio"}
    options = {
        **forward.options,
        "vehicle_travel": 21.5,
        "vehicle_travel_tolerance": 0.5,
        "rest_gap": 3.25,
        "rest_gap_tolerance": 0.25,
    }
    r = dataclasses.replace(forward, inputs=inputs, options=options)
    sources = {"impulse_ratio": "from θ", "bonnet_edge_height": "measured"}
    t = _context(r, sources=sources)["inputs"]
    assert t["rows"][-5:] == [
        ["impulse ratio", "μ", "per sample", "", "from θ"],
        ["bonnet leading-edge height", "b", "0.8", "m", "measured"],
        ["gravity", "g", "9.81", "m/s²", ""],
        [
            "measured vehicle travel to rest",
            "",
            "21.5",
            "m",
            "user; samples kept within ± 0.5 m",
        ],
        [
            "measured rest gap (vehicle minus pedestrian rest)",
            "d",
            "3.25",
            "m",
            "user; samples kept within ± 0.25 m",
        ],
    ]
    assert t["notes"][1] == "The scene measurements below the inputs filter the samples."
    no_b = dataclasses.replace(forward, options={**forward.options, "bonnet_edge_height": None})
    rows = _context(no_b, sources={"bonnet_edge_height": "not measured"})["inputs"]["rows"]
    assert ["bonnet leading-edge height", "b", "not given", "m", "not measured"] in rows


@pytest.mark.parametrize(
    ("kw", "kind", "applied"),
    [
        (
            dict(bonnet_edge_height=0.5),
            "wrap",
            ["decided the case", "did not apply", "not applied (by projection)"],
        ),
        ({}, "unknown", ["not applicable: no b", "did not apply", "applied (by projection)"]),
        (
            dict(
                bonnet_edge_height=0.8,
                impact_angle=uniform(math.radians(50.0), math.radians(60.0)),
            ),
            "wrap",
            ["overridden by the next rule", "decided the case", "not applied (by projection)"],
        ),
        (
            dict(bonnet_edge_height=0.5, allow_sliding_reversal=False),
            "wrap",
            ["decided the case", "did not apply", "applied (chosen)"],
        ),
    ],
    ids=["wrap by height", "unknown", "wrap by surface", "wrap, rule chosen"],
)
def test_each_projection_rule_says_what_it_did_and_searle_is_read_by_the_kind(kw, kind, applied):
    r = reconstruct(THROW, samples=50, seed=1, **{**APPENDIX_B_RANGES, **kw})
    ctx = _context(r)
    assert ctx["projection"]["kind"] == kind
    assert [row[2] for row in ctx["projection"]["table"]["rows"]] == applied
    assert ctx["wrap_searle"] == casereport.SEARLE_MEANING[kind]


def _bounds(**kw):
    b = dict(
        speed_kmh_min=40.04,
        speed_kmh_max=SPEED_LIMIT * KMH,
        at_min={"restitution": 0.1, "impact_angle": math.radians(5.0)},
        at_max={"restitution": 0.25, "impact_angle": math.radians(7.5)},
        not_unique=[("impact_angle",), ()],
        converged=(True, False),
        message=("Optimization terminated successfully", "Iteration limit reached"),
    )
    b.update(kw)
    d = {"bounds_meaning": "least and greatest speed over the box", "at_limit": [False, True]}
    return SimpleNamespace(**b, as_dict=lambda: d)


def test_bounds_tables_rows_status_and_the_ridge_note(forward):
    ctx = _context(forward, bounds=_bounds())["bounds"]
    hi = casereport.num(SPEED_LIMIT * KMH, 1)
    assert ctx["meaning"] == "Least and greatest speed over the box"
    assert ctx["table"]["id"] == "t-bounds"
    assert ctx["table"]["columns"] == ["quantity", "unit", "at the minimum", "at the maximum"]
    assert ctx["table"]["rows"] == [
        ["impact speed", "km/h", "40.0", hi],
        ["restitution e", "", "0.1", "0.25"],
        ["launch surface angle from the vertical γ", "°", "not unique (ridge)", "7.50"],
    ]
    assert ctx["status"]["id"] == "t-bounds-status"
    assert ctx["status"]["rows"] == [
        ["optimiser", "converged", "did not converge"],
        ["optimiser's message", "Optimization terminated successfully", "Iteration limit reached"],
        [
            "search range of the speed",
            "inside the search range",
            f"at the search limit ({hi} km/h): the true value may be higher",
        ],
        ["at limit", "False", "True"],
    ]
    assert ctx["ridge_note"] == (
        "“not unique (ridge)”: the bound does not fix launch surface angle from the vertical γ: "
        "optimiser runs from different starts reached the same speed with them at different "
        "values (for example where the throw depends only on γ − atan μ), so no single value "
        "is the input at that bound."
    )


def test_bounds_that_fix_every_input_have_no_ridge_note(forward):
    ctx = _context(forward, bounds=_bounds(not_unique=[(), ()]))["bounds"]
    assert ctx["ridge_note"] == ""
    assert ctx["table"]["rows"][2][2] == "5.00"


def test_the_rendered_page_carries_every_table_and_sentence_of_the_context(forward, sens):
    import lxml.html

    ctx = _context(forward, sens=sens, bounds=_bounds())
    page = casereport.render_html(ctx, [], medium="html")
    tree = lxml.html.fromstring(page)
    text = " ".join(tree.text_content().split())
    assert tree.findtext(".//title") == "test case" and tree.findtext(".//h1") == "test case"
    css = (casereport.TEMPLATES / "case_report.css").read_text(encoding="utf-8")
    assert css.strip() and css in page  # embedded: no external style sheet
    tables = [
        ctx["inputs"],
        ctx["projection"]["table"],
        ctx["mc"]["table"],
        ctx["mc"]["rejected"],
        ctx["mc"]["accepted_inputs"],
        ctx["bounds"]["table"],
        ctx["bounds"]["status"],
        ctx["type1"],
        ctx["sensitivity"],
        ctx["median_sample"]["table"],
    ]
    for t in tables:
        (shown,) = tree.xpath(f"//table[@id='{t['id']}']")
        cells = [[" ".join(c.text_content().split()) for c in tr] for tr in shown.iter("tr")]
        assert cells == [t["columns"], *t["rows"]], t["id"]
    for sentence in [
        *ctx["mc"]["meaning"],
        ctx["mc"]["launch_angle"],
        ctx["wrap_searle"],
        ctx["bounds"]["ridge_note"],
        *ctx["type1"]["notes"],
        f"Accepted samples: 140 of 200 ({ctx['mc']['accepted_share']} %).",
        f"Sample {ctx['median_sample']['index']}, the accepted sample nearest the median: "
        f"{ctx['median_sample']['speed']} km/h.",
    ]:
        assert " ".join(sentence.split()) in text
    assert "@font-face" not in page  # the fonts are the PDF's only
