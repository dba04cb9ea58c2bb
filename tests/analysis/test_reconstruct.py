"""pedthrow.analysis.reconstruct: impact speed from throw distance, Monte Carlo and Type I
formulas."""

import json

import numpy as np
import pytest

from pedthrow.analysis.reconstruct import (
    INTERVAL_MEANING,
    REASON_BRACKET,
    REASON_REVERSAL,
    SPEED_LIMIT,
    XATOL,
    XRTOL,
    Distribution,
    normal,
    parse_distribution,
    percentile_standard_error,
    reconstruct,
    sensitivity,
    speed_bounds,
    triangular,
    uniform,
)
from pedthrow.cli import main
from pedthrow.model.formulas import searle_speed_limits
from pedthrow.model.impact import critical_impulse_ratio
from pedthrow.model.throw import throw

# Appendix B point values: OneBox, child, grille 0 deg, e 0.069, mu 0, f_p 0.60, a2 0.70.
APPENDIX_B = dict(
    vehicle_mass=2350.0,
    pedestrian_mass=23.0,
    impact_angle=0.0,
    restitution=0.069,
    impulse_ratio=0.0,
    ground_drag=0.6,
    launch_height=0.666,
    vehicle_decel=0.7,
)
RANGES = dict(
    APPENDIX_B,
    restitution=uniform(0.0, 0.3),
    ground_drag=uniform(0.45, 0.75),
    impact_angle=uniform(0.0, np.radians(10.0)),
    impulse_ratio=uniform(0.0, 0.1),
    launch_height=uniform(0.6, 0.7),
)


def test_point_values_return_appendix_b_speed():
    """Appendix B: s_p = 18.76 m at 50 km/h; the inverse within 0.1 km/h."""
    r = reconstruct(18.76, **APPENDIX_B, samples=5, seed=0)
    assert r.percentiles[50] == pytest.approx(50.0, abs=0.1)
    assert r.samples_without_solution == 0 and np.ptp(r.speed_kmh) == 0


def _throw_at(r, i, v):
    args = {k: (x[i] if np.ndim(x) else x) for k, x in {**r.fixed_inputs, **r.draws}.items()}
    return throw(
        v,
        args["vehicle_mass"],
        args["pedestrian_mass"],
        args["impact_angle"],
        args["restitution"],
        args["impulse_ratio"],
        args["ground_drag"],
        args["launch_height"],
        args["vehicle_decel"],
        contact_distance=args.get("contact_distance", 0.0),
        contact_decel=args.get("contact_decel"),
        road_grade=args.get("road_grade", 0.0),
    )


def test_solution_reproduces_the_throw_distance():
    """Every accepted sample, to the tolerance the root finder stops at.

    The solver stops within ``XATOL + XRTOL v`` of the root in speed, so the throw distance
    is within ``|ds_p/dv|`` times that (``ds_p/dv`` by central differences, 1e-4 m/s).
    """
    r = reconstruct(18.76, **RANGES, samples=400, seed=3)
    idx = np.flatnonzero(r.valid)
    assert idx.size > 200
    for i in idx:
        v = r.speed_kmh[i] / 3.6
        s = float(_throw_at(r, i, v).throw_distance)
        slope = (
            float(_throw_at(r, i, v + 1e-4).throw_distance)
            - float(_throw_at(r, i, v - 1e-4).throw_distance)
        ) / 2e-4
        assert abs(s - 18.76) <= abs(slope) * (XATOL + XRTOL * v) * (1 + 1e-6) + 1e-12, i


def test_ranges_contain_50_kmh_and_seed_reproduces():
    a = reconstruct(18.76, **RANGES, samples=20_000, seed=7)
    b = reconstruct(18.76, **RANGES, samples=20_000, seed=7, chunk=3000)
    c = reconstruct(18.76, **RANGES, samples=20_000, seed=8)
    assert a.percentiles[5] < 50.0 < a.percentiles[95]
    assert np.array_equal(a.speed_kmh, b.speed_kmh, equal_nan=True)  # chunking has no effect
    assert a.percentiles != c.percentiles


def test_samples_without_solution_are_counted_with_reasons():
    # Contact distance larger than the throw distance, no braking during contact: every
    # speed throws the pedestrian past 2 m, so no speed can give it.
    r = reconstruct(
        2.0,
        **dict(APPENDIX_B, contact_distance=uniform(0.0, 4.0)),
        contact_decel=0.0,
        samples=1000,
        seed=0,
    )
    assert 0 < r.samples_without_solution < 1000
    assert set(r.reasons) == {REASON_BRACKET}
    assert sum(r.reasons.values()) == r.samples_without_solution
    assert int(np.isnan(r.speed_kmh).sum()) == r.samples_without_solution
    assert np.all(r.draws["contact_distance"][~r.valid] > 2.0 - 0.5)
    # An impulse ratio that would create energy at a vertical front is refused per sample.
    e = reconstruct(
        18.76,
        **dict(APPENDIX_B, impulse_ratio=uniform(0.0, 2.0)),
        allow_sliding_reversal=True,
        samples=1000,
        seed=0,
    )
    assert any("create energy" in k for k in e.reasons)


def test_throw_beyond_the_first_bracket_is_solved_and_beyond_the_limit_is_kept():
    """The bracket grows past 252 km/h (70 m/s throws Appendix B's child 466.9 m): those
    throws are solved, not counted without solution; a throw no speed up to the search
    limit (1000 km/h) reaches is kept as beyond it, in the percentiles, never dropped."""
    r = reconstruct(
        uniform(18.0, 800.0), **APPENDIX_B, allow_sliding_reversal=True, samples=2000, seed=5
    )
    far = r.draws["throw_distance"] > 467.0
    assert far.any() and r.samples_without_solution == 0 and r.valid.all()
    assert np.all(r.speed_kmh[far] > 252.0)
    i = np.flatnonzero(far)[0]
    s = float(_throw_at(r, i, r.speed_kmh[i] / 3.6).throw_distance)
    assert s == pytest.approx(r.draws["throw_distance"][i], rel=1e-6)
    reach = float(throw(SPEED_LIMIT, **APPENDIX_B).throw_distance)  # what 1000 km/h throws
    beyond = reconstruct(
        uniform(0.5 * reach, 1.5 * reach),
        **APPENDIX_B,
        allow_sliding_reversal=True,
        samples=400,
        seed=1,
    )
    above = beyond.draws["throw_distance"] > reach
    assert beyond.samples_above_limit == int(above.sum()) > 0
    assert beyond.samples_without_solution == 0 and REASON_BRACKET not in beyond.reasons
    assert np.all(beyond.speed_kmh[above] == np.inf)
    share = above.mean()
    assert (beyond.percentiles[95] == np.inf) == (share > 0.05)
    assert beyond.as_dict()["percentiles_at_search_limit"] == [
        q for q in (5, 50, 95) if beyond.percentiles[q] == np.inf
    ]
    assert any("search limit" in w and "not dropped" in w for w in beyond.warnings)


NOTEBOOK_05 = dict(RANGES, ground_drag=uniform(0.40, 0.75))


def test_samples_above_the_critical_ratio_are_rejected_and_counted():
    """Notebook 05's ranges: about a third of the samples have μ > μ_c; they are rejected."""
    kept = reconstruct(18.76, **NOTEBOOK_05, samples=20_000, seed=1)
    loose = reconstruct(18.76, **NOTEBOOK_05, samples=20_000, seed=1, allow_sliding_reversal=True)
    n_rev = kept.reasons[REASON_REVERSAL]
    assert 0.25 < n_rev / 20_000 < 0.40
    assert REASON_REVERSAL not in loose.reasons and loose.samples_without_solution == 0
    assert kept.samples_without_solution == n_rev
    # every accepted sample has μ <= μ_c (Appendix B: no braking during contact, x_L = 0)
    ok = kept.valid
    mu_c = critical_impulse_ratio(
        kept.speed_kmh[ok] / 3.6,
        2350.0,
        kept.draws["impact_angle"][ok],
        kept.draws["restitution"][ok],
    )
    assert np.all(kept.draws["impulse_ratio"][ok] <= mu_c * (1 + 1e-12))
    # the rejected ones are exactly those the loose run solves with μ > μ_c
    rej = ~ok
    mu_c_rej = critical_impulse_ratio(
        loose.speed_kmh[rej] / 3.6,
        2350.0,
        loose.draws["impact_angle"][rej],
        loose.draws["restitution"][rej],
    )
    assert np.all(loose.draws["impulse_ratio"][rej] > mu_c_rej)
    assert kept.percentiles[50] != loose.percentiles[50]  # the result moves
    assert any("rejected" in w for w in kept.warnings)
    # rejected samples had launched the child downwards, or nearly
    assert np.nanmax(np.degrees(kept.launch_angle)) <= 10.0


def test_percentiles_are_those_of_the_accepted_samples():
    r = reconstruct(18.76, **RANGES, samples=5000, seed=2)
    v = r.speed_kmh[r.valid]
    for q in (5, 50, 95):
        assert r.percentiles[q] == np.percentile(v, q)
    assert r.as_dict()["interval_meaning"] == INTERVAL_MEANING
    assert "not a confidence interval" in INTERVAL_MEANING


def test_default_seed_is_zero():
    a = reconstruct(18.76, **RANGES, samples=500)
    b = reconstruct(18.76, **RANGES, samples=500, seed=0)
    assert a.seed == 0 and np.array_equal(a.speed_kmh, b.speed_kmh, equal_nan=True)


def test_percentile_standard_errors_match_replicates():
    """The order-statistic SE against the spread of the percentile over 40 seeds."""
    reps = [reconstruct(18.76, **RANGES, samples=2000, seed=s) for s in range(40)]
    for q in (5, 50, 95):
        spread = np.std([r.percentiles[q] for r in reps], ddof=1)
        se = np.median([r.percentile_se[q] for r in reps])
        assert 0.6 < se / spread < 1.6, (q, se, spread)
    d = reps[0].as_dict()
    for key in ("speed_kmh_p05_se", "speed_kmh_p50_se", "speed_kmh_p95_se"):
        assert d[key] > 0
    assert np.isnan(percentile_standard_error(np.array([1.0]), 50))


@pytest.mark.parametrize(
    "extra",
    [
        {},
        {"throw_distance": normal(18.76, 0.3)},
        {"allow_sliding_reversal": True},
    ],
)
def test_bounds_contain_every_sample(extra):
    kw = dict(RANGES)
    s_p = extra.pop("throw_distance", 18.76) if "throw_distance" in extra else 18.76
    r = reconstruct(s_p, **kw, **extra, samples=20_000, seed=4)
    b = speed_bounds(r)
    v = r.speed_kmh[r.valid]
    tol = (XATOL + XRTOL * v.max() / 3.6) * 3.6  # the root finder's, in km/h
    assert b.speed_kmh_min - tol <= v.min() and v.max() <= b.speed_kmh_max + tol
    assert b.converged == (True, True)
    # The optimiser's answer, not a sample: strictly outside the samples' range here.
    assert b.speed_kmh_min < v.min() - tol and b.speed_kmh_max > v.max() + tol
    for at in (b.at_min, b.at_max):
        for k, x in at.items():
            lo, hi = b.box[k]
            assert lo - 1e-12 <= x <= hi + 1e-12


def test_bounds_at_their_inputs_reproduce_the_speed():
    r = reconstruct(18.76, **RANGES, samples=5000, seed=4)
    b = speed_bounds(r)
    fixed = {**r.fixed_inputs, **b.at_min}
    s = throw(
        b.speed_kmh_min / 3.6,
        fixed["vehicle_mass"],
        fixed["pedestrian_mass"],
        fixed["impact_angle"],
        fixed["restitution"],
        fixed["impulse_ratio"],
        fixed["ground_drag"],
        fixed["launch_height"],
        fixed["vehicle_decel"],
    )
    assert float(s.throw_distance) == pytest.approx(18.76, abs=1e-9)
    # Appendix B's monotonic inputs: least speed at most e, least f_p, most h, steepest front
    assert b.at_min["restitution"] == pytest.approx(0.3)
    assert b.at_min["ground_drag"] == pytest.approx(0.45)


def test_rest_gap_filters_samples():
    point = reconstruct(18.76, **APPENDIX_B, samples=3, rest_gap=-5.008, rest_gap_tolerance=0.05)
    assert point.samples_without_solution == 0
    far = reconstruct(18.76, **APPENDIX_B, samples=3, rest_gap=0.0, rest_gap_tolerance=0.5)
    assert far.samples_without_solution == 3 and any("rest gap" in k for k in far.reasons)


def test_road_grade_and_contact_decel_reach_the_model():
    for kw in ({"road_grade": np.radians(4.0)}, {"contact_decel": 0.0}):
        suv = dict(
            vehicle_mass=1700.0,
            pedestrian_mass=75.7,
            impact_angle=np.radians(76.6),
            restitution=1.0,
            impulse_ratio=1.673,
            ground_drag=0.491,
            launch_height=0.959,
            vehicle_decel=0.8,
            contact_distance=1.11,
        )
        r = reconstruct(12.4, **suv, **kw, samples=2)
        base = reconstruct(12.4, **suv, samples=2)
        assert r.percentiles[50] != pytest.approx(base.percentiles[50], abs=0.05)
        s = throw(
            r.speed_kmh[0] / 3.6, *[suv[k] for k in list(suv)[:-1]], contact_distance=1.11, **kw
        )
        assert float(s.throw_distance) == pytest.approx(12.4, abs=1e-4)
        graded = [w for w in r.warnings if w.startswith("road grade")]
        if "road_grade" in kw:  # the Type I formulas do not know the grade: said so
            assert graded == [
                "road grade 4°: the model includes it, but the Type I formulas "
                "(Toor-Araszewski, Searle) are for a level road and are shown without it"
            ]
        else:
            assert graded == [] and not any("road grade" in w for w in base.warnings)


def test_launch_angle_sets_the_impulse_ratio():
    r = reconstruct(
        12.4,
        vehicle_mass=1700.0,
        pedestrian_mass=75.7,
        impact_angle=np.radians(76.6),
        restitution=1.0,
        impulse_ratio=0.0,
        ground_drag=0.491,
        launch_height=0.959,
        vehicle_decel=0.8,
        contact_distance=1.11,
        launch_angle=np.radians(17.465),
        samples=3,
        seed=0,
    )
    assert r.percentiles[50] == pytest.approx(40.0, abs=0.1)  # Table 1's case, inverted
    assert "impulse_ratio" not in r.inputs


def test_vehicle_rest_position_filters_samples():
    free = reconstruct(18.76, **RANGES, samples=5000, seed=1)
    kept = reconstruct(
        18.76, **RANGES, samples=5000, seed=1, vehicle_travel=13.76, vehicle_travel_tolerance=0.3
    )
    assert kept.samples_without_solution > free.samples_without_solution
    assert any("vehicle's travel" in k for k in kept.reasons)
    assert np.ptp(kept.speed_kmh[kept.valid]) < np.ptp(free.speed_kmh[free.valid])


def test_vehicle_travel_of_appendix_b_keeps_its_own_sample():
    """Appendix B's own vehicle travel (13.76 m) must keep the point sample."""
    r = reconstruct(
        18.76, **APPENDIX_B, samples=3, vehicle_travel=13.76, vehicle_travel_tolerance=0.05
    )
    assert r.samples_without_solution == 0


def test_distributions_and_truncation():
    rng = np.random.default_rng(0)
    x = normal(0.05, 0.1).sample(rng, 10_000, "restitution")
    assert x.min() >= 0.0 and x.max() <= 1.0
    g = normal(0.5, 0.5).sample(rng, 10_000, "ground_drag")
    assert g.min() > 0.0
    n = normal(0.6, 0.05).sample(rng, 100_000, "ground_drag")
    assert 0.45 <= n.min() and n.max() <= 0.75  # truncated at mean ± 3 sd
    assert normal(0.6, 0.05).box("ground_drag") == pytest.approx((0.45, 0.75))
    t = triangular(0.1, 0.2, 0.4).sample(rng, 10_000, "restitution")
    assert 0.1 <= t.min() and t.max() <= 0.4
    assert parse_distribution("0.3") == Distribution("fixed", (0.3,))
    assert parse_distribution("0:0.3") == uniform(0, 0.3)
    assert parse_distribution("normal:0.6:0.05") == normal(0.6, 0.05)
    assert parse_distribution("tri:0.1:0.2:0.3") == triangular(0.1, 0.2, 0.3)
    for bad in ("a", "1:2:3", "normal:0.6", "normal:0.6:-1", "0.5:0.1", "tri:0.3:0.1:0.2"):
        with pytest.raises(ValueError):
            parse_distribution(bad)


@pytest.mark.parametrize(
    ("name", "dist"),
    [
        ("restitution", uniform(0.0, 1.2)),
        ("ground_drag", uniform(0.0, 0.5)),
        ("impact_angle", uniform(0.0, 2.0)),
        ("restitution", normal(1.5, 0.1)),
    ],
)
def test_ranges_outside_physical_limits_raise(name, dist):
    with pytest.raises(ValueError, match=name):
        reconstruct(18.76, **dict(APPENDIX_B, **{name: dist}), samples=10)


def test_sensitivity_ranks_the_inputs():
    r = reconstruct(18.76, **RANGES, samples=20_000, seed=2)
    s = sensitivity(r)
    assert list(s.input[:2]) == ["restitution", "ground_drag"]
    assert (s.swing_kmh.diff().dropna() <= 0).all()
    assert (
        s.set_index("input").spearman["restitution"]
        < 0
        < s.set_index("input").spearman["ground_drag"]
    )


def test_type_i_formulas_reported():
    r = reconstruct(18.76, **APPENDIX_B, samples=5)
    v_min, v_max = searle_speed_limits(18.76, 0.6, launch_height=0.666)
    assert r.formulas["searle_min_kmh"] == pytest.approx(float(v_min) * 3.6)
    assert r.formulas["searle_max_kmh"] == pytest.approx(float(v_max) * 3.6)
    assert "projection (launch) speed" in r.formulas["searle_is"]
    assert r.formulas["toor_araszewski_kmh"] == pytest.approx(50.0, abs=0.05)
    assert "projection unknown" in r.formulas["toor_araszewski_applies"]
    assert v_min < v_max


def test_forward_case_gets_toor_and_the_impact_equivalent():
    r = reconstruct(18.76, **APPENDIX_B, samples=5, bonnet_edge_height=1.021)
    assert r.projection.kind == "forward"
    f = r.formulas
    assert f["toor_araszewski_applies"] == "forward projection"
    lo, hi = f["searle_impact_kmh"]
    k = (2350.0 + 23.0) / (1.069 * 2350.0)  # (m_c + m_p) / ((1 + e) m_c)
    assert lo == pytest.approx(f["searle_min_kmh"] * k) and hi == pytest.approx(
        f["searle_max_kmh"] * k
    )
    # A vertical front with μ = 0 launches horizontally: the model is Searle at θ = 0, so
    # its speed is Searle's maximum, as impact speed, to the root finder's tolerance.
    assert hi == pytest.approx(r.percentiles[50], abs=(XATOL + XRTOL * 14.0) * 3.6)
    assert lo < hi


def test_wrap_case_is_flagged_and_gets_no_forward_formula():
    """SUV / 50th male / 12.4 m (Table 1), with a 'plausible' restitution range."""
    r = reconstruct(
        12.4,
        vehicle_mass=1700.0,
        pedestrian_mass=75.7,
        impact_angle=np.radians(76.6),
        restitution=uniform(0.2, 0.6),
        impulse_ratio=uniform(0.0, 2.0),
        ground_drag=0.491,
        launch_height=0.959,
        vehicle_decel=0.8,
        contact_distance=1.11,
        bonnet_edge_height=0.965,
        samples=5000,
    )
    assert r.projection.kind == "wrap"
    assert r.formulas["toor_araszewski_kmh"] is None
    assert "not applicable" in r.formulas["toor_araszewski_applies"]
    assert r.formulas["searle_impact_kmh"] is None
    assert any("effective values" in w for w in r.warnings)
    implied = [w for w in r.warnings if "imply launch angles" in w]
    assert implied and r.as_dict()["launch_angle_deg_accepted"]["max"] > 40.0
    assert r.percentiles[5] > 45.0  # biased high against MADYMO's 40 km/h, hence the warnings


SPEED = ["speed", "--vehicle", "OneBox", "--pedestrian", "child6", "--throw-distance", "18.76"]


def test_speed_cli_json(capsys):
    code = main(
        [
            *SPEED,
            "--restitution",
            "0:0.3",
            "--ground-drag",
            "0.45:0.75",
            "--impulse-ratio",
            "0",
            "--samples",
            "5000",
            "--seed",
            "4",
            "--json",
        ]
    )
    out = json.loads(capsys.readouterr().out)
    assert code == 0
    for key in (
        "speed_kmh_p05",
        "speed_kmh_p50",
        "speed_kmh_p95",
        "samples",
        "samples_without_solution",
        "seed",
        "formulas",
    ):
        assert key in out
    assert out["speed_kmh_p05"] < 50.0 < out["speed_kmh_p95"] and out["seed"] == 4
    code = main(
        [
            *SPEED,
            "--restitution",
            "0.069",
            "--ground-drag",
            "0.6",
            "--impulse-ratio",
            "0",
            "--samples",
            "10",
            "--json",
        ]
    )
    assert json.loads(capsys.readouterr().out)["speed_kmh_p50"] == pytest.approx(50.0, abs=0.1)


@pytest.mark.parametrize(
    ("extra", "message"),
    [
        (["--restitution", "0:1.3"], "--restitution=1.3 is outside the allowed range [0, 1]"),
        (["--restitution", "0:x"], "argument --restitution:"),
        (["--ground-drag", "normal:0.6:-1"], "argument --ground-drag:"),
        (["--samples", "0"], "--samples=0 is outside"),
        (
            ["--bonnet-angle", "0:95"],
            "--bonnet-angle=95 deg is outside the allowed range [0, 90) deg",
        ),
        (
            ["--launch-angle", "0:95"],
            "--launch-angle=95 deg is outside the allowed range (-90, 90) deg",
        ),
    ],
)
def test_speed_cli_bad_input(capsys, extra, message):
    mu = [] if "--launch-angle" in extra else ["--impulse-ratio", "0"]  # the angle sets μ
    code = main([*SPEED, "--restitution", "0.1", *mu, "--ground-drag", "0.6", *extra])
    err = capsys.readouterr().err
    assert code == 2 and message in err and err.count("\n") == 1, err


def test_speed_cli_json_names_its_interval_bounds_projection_and_sources(capsys):
    code = main(
        [
            *SPEED,
            "--restitution",
            "0:0.3",
            "--ground-drag",
            "0.40:0.75",
            "--bonnet-angle",
            "0:10",
            "--impulse-ratio",
            "0:0.1",
            "--samples",
            "4000",
            "--bounds",
            "--json",
        ]
    )
    captured = capsys.readouterr()
    out = json.loads(captured.out)
    assert code == 0
    assert out["interval_meaning"] == INTERVAL_MEANING
    for key in ("speed_kmh_p05_se", "speed_kmh_p50_se", "speed_kmh_p95_se"):
        assert 0 < out[key] < 1.0
    assert out["projection"] == "forward"
    assert out["speed_kmh_min"] < out["speed_kmh_p05"] < out["speed_kmh_p95"] < out["speed_kmh_max"]
    assert set(out["at_min"]) == {"restitution", "ground_drag", "impact_angle", "impulse_ratio"}
    assert out["input_sources"]["vehicle_mass"] == "preset OneBox (text, Appendix B)"
    assert out["input_sources"]["restitution"] == "user"
    assert out["formulas"]["toor_araszewski_applies"] == "forward projection"
    assert REASON_REVERSAL in out["reasons_without_solution"]
    assert "fender vault" in out["not_covered"]
    assert "pedthrow: warning:" in captured.err


def test_speed_cli_wrap_case_warns_and_drops_toor(capsys):
    code = main(
        [
            "speed",
            "--vehicle",
            "SUV",
            "--pedestrian",
            "male50",
            "--throw-distance",
            "12.4",
            "--restitution",
            "0.2:0.6",
            "--launch-angle",
            "15:20",
            "--ground-drag",
            "0.491",
            "--samples",
            "2000",
        ]
    )
    captured = capsys.readouterr()
    assert code == 0
    assert "projection: wrap" in captured.out
    assert "Toor-Araszewski not applicable" in captured.out
    assert "effective values" in captured.err
    # the launch angle is given: neither asked for nor compared with the implied ones
    assert "--launch-angle)" not in captured.err and "imply launch angles" not in captured.err
    assert "from preset SUV (text, Appendix A)" in captured.err


def test_speed_cli_bonnet_angle_from_horizontal(capsys):
    base = [*SPEED, "--restitution", "0.069", "--ground-drag", "0.6", "--impulse-ratio", "0"]
    base += ["--samples", "2", "--json"]
    main([*base, "--bonnet-angle-from-horizontal", "90"])
    a = json.loads(capsys.readouterr().out)
    main([*base, "--bonnet-angle", "0"])
    b = json.loads(capsys.readouterr().out)
    assert a["speed_kmh_p50"] == b["speed_kmh_p50"]
    assert a["input_sources"]["bonnet_angle"] == "user (--bonnet-angle-from-horizontal)"


@pytest.mark.parametrize(
    ("extra", "message"),
    [
        (["--road-grade", "45"], "--road-grade=45 is outside the allowed range [-30, 30] deg"),
        (
            ["--bonnet-angle", "10", "--bonnet-angle-from-horizontal", "80"],
            "not both",
        ),
        (["--contact-decel", "-1"], "--contact-decel=-1 is outside"),
        (["--launch-angle", "17"], "--impulse-ratio is set by --launch-angle"),
    ],
)
def test_speed_cli_scene_bad_input(capsys, extra, message):
    code = main(
        [*SPEED, "--restitution", "0.1", "--impulse-ratio", "0", "--ground-drag", "0.6", *extra]
    )
    err = capsys.readouterr().err
    assert code == 2 and message in err and err.count("\n") == 1, err


def test_help_states_what_the_model_does_not_cover(capsys):
    with pytest.raises(SystemExit):
        main(["speed", "--help"])
    text = " ".join(capsys.readouterr().out.split())
    for word in ("fender vault", "roof vault", "somersault", "carry", "not a confidence interval"):
        assert word in text


def test_impulse_ratio_as_a_fraction_of_the_critical_ratio():
    """μ = k μ_c at each sample's speed: never rejected for reversal, k = 1 is μ_c itself."""
    kw = {k: v for k, v in RANGES.items() if k != "impulse_ratio"}
    r = reconstruct(
        18.76, **kw, impulse_ratio=0.0, impulse_ratio_fraction=uniform(0, 1), samples=5000
    )
    assert r.samples_without_solution == 0 and "impulse_ratio" not in r.inputs
    ok = r.valid
    mu_c = critical_impulse_ratio(
        r.speed_kmh[ok] / 3.6, 2350.0, r.draws["impact_angle"][ok], r.draws["restitution"][ok]
    )
    k = r.draws["impulse_ratio_fraction"][ok]
    assert r.draws["impulse_ratio"][ok] == pytest.approx(k * mu_c, rel=1e-12)
    b = speed_bounds(r)
    v = r.speed_kmh[ok]
    tol = (XATOL + XRTOL * 20.0) * 3.6
    assert b.speed_kmh_min - tol <= v.min() and v.max() <= b.speed_kmh_max + tol
    # with braking during contact (x_L > 0) μ_c depends on the speed; k = 1 still sits on it
    suv = dict(
        vehicle_mass=1700.0,
        pedestrian_mass=75.7,
        impact_angle=np.radians(76.6),
        restitution=1.0,
        impulse_ratio=0.0,
        ground_drag=0.491,
        launch_height=0.959,
        vehicle_decel=0.8,
        contact_distance=1.11,
    )
    one = reconstruct(12.4, **suv, impulse_ratio_fraction=1.0, samples=2)
    v = one.speed_kmh[0] / 3.6
    s = throw(
        v,
        1700.0,
        75.7,
        np.radians(76.6),
        1.0,
        one.draws["impulse_ratio"][0],
        0.491,
        0.959,
        0.8,
        contact_distance=1.11,
    )
    assert float(s.throw_distance) == pytest.approx(12.4, abs=1e-4)
    assert one.draws["impulse_ratio"][0] == pytest.approx(float(s.critical_impulse_ratio))


@pytest.mark.parametrize(
    ("text", "expected"),
    [
        ("uniform:0:0.3", uniform(0, 0.3)),
        ("u:0:0.3", uniform(0, 0.3)),
        ("UNIFORM:0:0.3", uniform(0, 0.3)),
        ("triangular:0.1:0.2:0.3", triangular(0.1, 0.2, 0.3)),
        ("n:0.6:0.05", normal(0.6, 0.05)),
        (" normal : 0.6 : 0.05 ", normal(0.6, 0.05)),
    ],
)
def test_every_distribution_spelling(text, expected):
    assert parse_distribution(text) == expected


def test_bad_distribution_message_names_the_forms():
    with pytest.raises(ValueError, match=r"'a': .*; use V, LOW:HIGH, tri:LOW:MODE:HIGH or normal"):
        parse_distribution("a")
    with pytest.raises(ValueError, match=r"'1:2:3': not a number; use V, LOW:HIGH"):
        parse_distribution("1:2:3")
    with pytest.raises(ValueError, match="needs low <= high"):
        parse_distribution("0.5:0.1")


def test_vehicle_travel_filter_uses_contact_decel_and_grade():
    """The travel filter's s_veh is throw()'s, with f_c and φ (SUV, Appendix A inputs)."""
    suv = dict(
        vehicle_mass=1700.0,
        pedestrian_mass=75.7,
        impact_angle=np.radians(76.6),
        restitution=1.0,
        impulse_ratio=1.673,
        ground_drag=0.491,
        launch_height=0.959,
        vehicle_decel=0.8,
        contact_distance=1.11,
        uniform_distance=0.3,
    )
    for extra in ({"contact_decel": 0.3}, {"road_grade": np.radians(5.0)}, {}):
        free = reconstruct(12.4, **suv, **extra, samples=2)
        v = free.speed_kmh[0] / 3.6
        s_veh = float(
            throw(
                v, *list(suv.values())[:8], contact_distance=1.11, uniform_distance=0.3, **extra
            ).vehicle_travel
        )
        kept = reconstruct(
            12.4, **suv, **extra, samples=2, vehicle_travel=s_veh, vehicle_travel_tolerance=1e-6
        )
        assert kept.samples_without_solution == 0, extra
        off = reconstruct(
            12.4,
            **suv,
            **extra,
            samples=2,
            vehicle_travel=s_veh + 0.01,
            vehicle_travel_tolerance=0.005,
        )
        assert off.samples_without_solution == 2, extra


def test_percentile_standard_error_by_hand():
    x = np.arange(100.0)  # n = 100, p = 0.5: rank sd 5, order statistics 45 and 55
    assert percentile_standard_error(x, 50) == 5.0
    # p = 0.05: sd √4.75 = 2.18; ranks floor(5 - 2.18) = 2 and ceil(5 + 2.18) = 8
    assert percentile_standard_error(x, 5) == 3.0
    assert percentile_standard_error(x[:2], 50) == 0.5  # clipped to the ends


def test_bounds_as_dict_names_what_it_is():
    r = reconstruct(18.76, **RANGES, samples=2000, seed=4)
    d = speed_bounds(r).as_dict()
    assert set(d) == {
        "speed_kmh_min",
        "speed_kmh_max",
        "at_min",
        "at_max",
        "bounds_box",
        "bounds_converged",
        "bounds_at_search_limit",
        "not_unique_at_min",
        "not_unique_at_max",
        "search_limit_kmh",
        "bounds_meaning",
    }
    assert d["bounds_box"]["restitution"] == [0.0, 0.3]
    assert d["bounds_converged"] == [True, True]
    assert "mean ± 3 sd" in d["bounds_meaning"] and "SLSQP" in d["bounds_meaning"]
    assert "not by" not in d["bounds_meaning"]


def test_sensitivity_bars_are_point_reconstructions():
    """A tornado end is the speed of the point case: that input at its 5th percentile over the
    accepted samples, the others at their medians (to the root finder's tolerance)."""
    r = reconstruct(18.76, **RANGES, samples=5000, seed=2)
    s = sensitivity(r).set_index("input")
    ok = r.valid
    med = {k: float(np.median(v[ok])) for k, v in r.draws.items()}
    for name in ("restitution", "ground_drag"):
        point = dict(APPENDIX_B, **med)
        point[name] = float(np.percentile(r.draws[name][ok], 5))
        one = reconstruct(18.76, **point, samples=1)
        tol = (XATOL + XRTOL * 20) * 3.6
        assert s.loc[name, "speed_kmh_at_low"] == pytest.approx(one.percentiles[50], abs=tol)


def test_percentile_standard_error_at_the_ends():
    x = np.arange(10.0)
    assert percentile_standard_error(x, 0) == 0.0  # ranks 0 and 0
    assert percentile_standard_error(x, 100) == 0.0  # ranks clipped to 9 and 9
    # n = 3, p = 0.05: floor(0.15 - 0.38) = -1 is clipped to rank 0 (not the last sample)
    assert percentile_standard_error(np.array([0.0, 1.0, 2.0]), 5) == 0.5


def test_the_critical_ratio_with_braking_during_contact():
    """SUV of Appendix A (x_L = 1.11 m, a_2 = f_c = 0.8): μ_c depends on the braking impulse.
    Each μ is accepted exactly when throw() at the solved speed says sliding does not reverse."""
    suv = dict(
        vehicle_mass=1700.0,
        pedestrian_mass=75.7,
        impact_angle=np.radians(76.6),
        restitution=1.0,
        ground_drag=0.491,
        launch_height=0.959,
        vehicle_decel=0.8,
        contact_distance=1.11,
    )
    decisions = []
    for mu in (1.9, 2.0, 2.05, 2.1):
        loose = reconstruct(12.4, **suv, impulse_ratio=mu, allow_sliding_reversal=True, samples=1)
        kept = reconstruct(12.4, **suv, impulse_ratio=mu, samples=1)
        v = loose.speed_kmh[0] / 3.6
        r = throw(v, *[suv[k] for k in list(suv)[:4]], mu, 0.491, 0.959, 0.8, contact_distance=1.11)
        reversed_ = bool(r.impact.sliding_reversed)
        assert bool(kept.valid[0]) == (not reversed_), mu
        assert np.isnan(kept.launch_angle[~kept.valid]).all()
        decisions.append(reversed_)
    assert decisions == [False, False, True, True]  # μ_c ≈ 2.02 here


def test_vehicle_pushed_back_is_counted_as_stopped():
    """A 50 kg 'vehicle' on a 75 kg pedestrian at e = 1 is pushed backwards: V'_c < 0."""
    r = reconstruct(
        5.0,
        vehicle_mass=50.0,
        pedestrian_mass=75.0,
        impact_angle=0.0,
        restitution=1.0,
        impulse_ratio=0.0,
        ground_drag=0.6,
        launch_height=0.9,
        vehicle_decel=0.7,
        samples=3,
    )
    assert r.reasons == {"the vehicle would stop during contact": 3}
    assert np.isnan(r.speed_kmh).all()


def test_energy_creating_samples_have_no_speed():
    r = reconstruct(
        18.76,
        **dict(APPENDIX_B, impulse_ratio=uniform(0.0, 2.0)),
        allow_sliding_reversal=True,
        samples=1000,
        seed=0,
    )
    n_energy = sum(n for k, n in r.reasons.items() if "create energy" in k)
    assert n_energy > 0
    assert int(np.isnan(r.speed_kmh).sum()) == r.samples_without_solution == sum(r.reasons.values())
    assert np.isnan(r.launch_angle[~r.valid]).all() and np.isfinite(r.launch_angle[r.valid]).all()
