"""pedthrow.reconstruct: impact speed from throw distance, Monte Carlo and Type I formulas."""

import json

import numpy as np
import pytest

from pedthrow.cli import main
from pedthrow.formulas import searle_speed_limits
from pedthrow.reconstruct import (
    Distribution,
    normal,
    parse_distribution,
    reconstruct,
    sensitivity,
    triangular,
    uniform,
)
from pedthrow.throw import throw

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


def test_solution_reproduces_the_throw_distance():
    r = reconstruct(18.76, **RANGES, samples=2000, seed=3)
    i = 17
    args = {k: (v[i] if np.ndim(v) else v) for k, v in {**r.fixed_inputs, **r.draws}.items()}
    s = throw(
        r.speed_kmh[i] / 3.6,
        args["vehicle_mass"],
        args["pedestrian_mass"],
        args["impact_angle"],
        args["restitution"],
        args["impulse_ratio"],
        args["ground_drag"],
        args["launch_height"],
        args["vehicle_decel"],
    )
    assert float(s.throw_distance) == pytest.approx(18.76, abs=1e-6)


def test_ranges_contain_50_kmh_and_seed_reproduces():
    a = reconstruct(18.76, **RANGES, samples=20_000, seed=7)
    b = reconstruct(18.76, **RANGES, samples=20_000, seed=7, chunk=3000)
    c = reconstruct(18.76, **RANGES, samples=20_000, seed=8)
    assert a.percentiles[5] < 50.0 < a.percentiles[95]
    assert np.array_equal(a.speed_kmh, b.speed_kmh, equal_nan=True)  # chunking has no effect
    assert a.percentiles != c.percentiles


def test_samples_without_solution_are_counted_with_reasons():
    # Contact distance larger than the throw distance: no speed can give it.
    r = reconstruct(
        2.0, **dict(APPENDIX_B, contact_distance=uniform(0.0, 4.0)), samples=1000, seed=0
    )
    assert 0 < r.samples_without_solution < 1000
    assert sum(r.reasons.values()) == r.samples_without_solution
    assert int(np.isnan(r.speed_kmh).sum()) == r.samples_without_solution
    # An impulse ratio that would create energy at a vertical front is refused per sample.
    e = reconstruct(
        18.76, **dict(APPENDIX_B, impulse_ratio=uniform(0.0, 2.0)), samples=1000, seed=0
    )
    assert any("create energy" in k for k in e.reasons)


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


def test_distributions_and_truncation():
    rng = np.random.default_rng(0)
    x = normal(0.05, 0.1).sample(rng, 10_000, "restitution")
    assert x.min() >= 0.0 and x.max() <= 1.0
    g = normal(0.5, 0.5).sample(rng, 10_000, "ground_drag")
    assert g.min() > 0.0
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
    v_min, v_max = searle_speed_limits(18.76, 0.6)
    assert r.formulas["searle_min_kmh"] == pytest.approx(float(v_min) * 3.6)
    assert r.formulas["searle_max_kmh"] == pytest.approx(float(v_max) * 3.6)
    assert r.formulas["toor_araszewski_kmh"] == pytest.approx(50.0, abs=0.05)
    assert v_min < v_max


def test_searle_formulas():
    v_min, v_max = searle_speed_limits(20.0, 0.7, 9.81)
    assert float(v_max) == pytest.approx(np.sqrt(2 * 0.7 * 9.81 * 20.0))
    assert float(v_min) == pytest.approx(np.sqrt(2 * 0.7 * 9.81 * 20.0 / (1 + 0.49)))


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
    code = main(
        [*SPEED, "--restitution", "0.1", "--impulse-ratio", "0", "--ground-drag", "0.6", *extra]
    )
    err = capsys.readouterr().err
    assert code == 2 and message in err and err.count("\n") == 1, err
