"""Calibrated priors: the objective, the data file and its use by ``pedthrow speed``."""

import numpy as np
import pytest

from pedthrow.analysis.calibrate import (
    CALIBRATIONS,
    FP_MEAN,
    FP_SD,
    PRIORS_FILE,
    _case,
    _distributions,
    check_with_reconstruct,
    model_speed_percentiles,
    prior_for,
    read_priors,
    residuals,
    write_priors,
)
from pedthrow.model.formulas import wood_speed


def test_priors_file_holds_both_priors_with_fp_from_wood():
    priors = read_priors()
    assert set(priors) == {"calibrated-wrap", "calibrated-forward"}
    for p in priors.values():
        assert p.dists["ground_drag"].params == (FP_MEAN, FP_SD) == (0.561, 0.101)
    wrap = priors["calibrated-wrap"]
    assert wrap.projection == "wrap"
    assert wrap.dists["impulse_ratio_fraction"].params[1] == 1.0
    assert wrap.dists["restitution"].params[0] == 0.0
    assert prior_for("forward").name == "calibrated-forward"
    with pytest.raises(ValueError, match="wrap and forward only"):
        prior_for("unknown")


def test_priors_file_says_where_its_numbers_come_from():
    head = [line for line in PRIORS_FILE.read_text().splitlines() if line.startswith("#")]
    text = "\n".join(head)
    for needed in (
        "Wood D.P., Simms C.K., Walsh D.G. (2005)",
        "Table 1",
        "Objective",
        "holdout",
        "seed",
        "not split" if False else "vehicle class",
    ):
        assert needed in text


def test_the_written_priors_reproduce_the_file(tmp_path):
    """The file is the calibration's own output: rerunning with its settings gives its bytes
    (cheap form: the residual table recomputed from the file's priors matches the fit file)."""
    import pandas as pd

    from pedthrow.analysis.calibrate import FIT_FILE, MATCH

    fit = pd.read_csv(FIT_FILE, comment="#")
    for name, prior in read_priors().items():
        cal = CALIBRATIONS[name]
        rows = fit[fit["prior"] == name]
        model = (
            model_speed_percentiles(
                rows["throw_m"].to_numpy(), prior.dists, _case(cal), tuple(MATCH.values())
            )
            * 3.6
        )
        assert model[:, 1] == pytest.approx(rows["model_median_kmh"].to_numpy(), abs=1e-3)


def test_model_median_is_within_15_percent_of_wood_mean_with_the_wrap_prior():
    prior = read_priors()["calibrated-wrap"]
    got = check_with_reconstruct(prior.dists, "average", "male50", [10.0, 20.0, 30.0], samples=4000)
    wood = wood_speed([10.0, 20.0, 30.0], "wrap", "mean") * 3.6
    assert np.all(np.abs(got[:, 1] / wood - 1) < 0.15)
    # and the 5-95 % band is narrower than the generic priors' 38-105 km/h at 10 m
    assert got[0, 2] - got[0, 0] < 105.1 - 38.0


def test_residuals_are_relative_speed_differences_in_s_major_order():
    cal = CALIBRATIONS["calibrated-forward"]
    r = residuals((0.07,), cal, [10.0, 20.0], samples=2000)
    assert r.shape == (6,)
    # the mean curve's residual (weight 1) is the model median against Wood's mean
    model = model_speed_percentiles(
        [10.0, 20.0], _distributions(cal, (0.07,)), _case(cal), (0.5,), samples=2000
    )[:, 0]
    wood = wood_speed([10.0, 20.0], "forward_projection", "mean")
    assert r[1::3] == pytest.approx(model / wood - 1)


def test_more_restitution_lowers_the_speed_for_a_throw():
    cal = CALIBRATIONS["calibrated-forward"]
    low = model_speed_percentiles(
        [15.0], _distributions(cal, (0.0,)), _case(cal), (0.5,), samples=2000
    )
    high = model_speed_percentiles(
        [15.0], _distributions(cal, (0.5,)), _case(cal), (0.5,), samples=2000
    )
    assert high[0, 0] < low[0, 0]


def test_model_percentiles_agree_with_reconstruct():
    prior = read_priors()["calibrated-wrap"]
    grid = (
        model_speed_percentiles(
            [20.0],
            prior.dists,
            _case(CALIBRATIONS["calibrated-wrap"]),
            (0.05, 0.5, 0.95),
            samples=20_000,
        )[0]
        * 3.6
    )
    rec = check_with_reconstruct(prior.dists, "average", "male50", [20.0], samples=20_000)[0]
    assert grid == pytest.approx(rec, rel=0.01)


def test_write_priors_writes_whole_files(tmp_path):
    import pandas as pd

    from pedthrow.analysis.calibrate import CalibrationResult

    cal = CALIBRATIONS["calibrated-forward"]
    table = pd.DataFrame(
        {
            "prior": [cal.name],
            "throw_m": [10.0],
            "part": ["fit"],
            **{f"rel_{c}": [0.01] for c in ("0.1", "mean", "99.9")},
        }
    )
    r = CalibrationResult(
        cal,
        (0.07,),
        _distributions(cal, (0.07,)),
        (10.0, 10.0),
        table,
        {
            "samples": 1000,
            "seed": 0,
            "fit_range_m": "10",
            "holdout_range_m": "",
            "decimals": 2,
            "speed_grid": "g",
        },
    )
    table2 = table.assign(part="holdout")
    r = CalibrationResult(cal, r.x, r.dists, r.fit_range, pd.concat([table, table2]), r.settings)
    a, _b = write_priors([r], tmp_path / "p.csv", tmp_path / "f.csv")
    assert read_priors(a)["calibrated-forward"].dists["restitution"].params == (0.0, 0.07)
    assert not list(tmp_path.glob("*.tmp"))


def _speed_json(capsys, *argv):
    import json

    from pedthrow.cli import main

    code = main(["speed", *argv, "--samples", "3000", "--json"])
    out = capsys.readouterr()
    return code, (json.loads(out.out) if code == 0 else out.err)


def test_speed_uses_the_wrap_prior_by_default_and_says_so(capsys):
    code, d = _speed_json(
        capsys, "--vehicle", "average", "--pedestrian", "male50", "--throw-distance", "20"
    )
    assert code == 0
    assert d["input_sources"]["restitution"].startswith("prior calibrated-wrap")
    assert d["inputs"]["impulse_ratio_fraction"] == "uniform 0.69 to 1"
    assert abs(d["speed_kmh_p50"] / 56.60 - 1) < 0.15
    assert d["formulas"]["wood_2005"]["wrap"]["applies"] is True


def test_speed_a_given_range_overrides_its_prior_only(capsys):
    _code, d = _speed_json(
        capsys,
        "--vehicle",
        "average",
        "--pedestrian",
        "male50",
        "--throw-distance",
        "20",
        "--ground-drag",
        "0.7",
    )
    assert d["input_sources"]["ground_drag"] == "user"
    assert d["input_sources"]["restitution"].startswith("prior calibrated-wrap")


def test_speed_forward_vehicle_gets_the_forward_prior(capsys):
    _code, d = _speed_json(
        capsys, "--vehicle", "OneBox", "--pedestrian", "male50", "--throw-distance", "20"
    )
    assert d["input_sources"]["restitution"].startswith("prior calibrated-forward")
    assert d["formulas"]["wood_2005"]["forward_projection"]["applies"] is True


def test_speed_priors_none_needs_every_parameter(capsys):
    code, err = _speed_json(
        capsys,
        "--vehicle",
        "average",
        "--pedestrian",
        "male50",
        "--throw-distance",
        "20",
        "--priors",
        "none",
    )
    assert code == 2 and "--restitution" in err and "\n" not in err.strip()


def test_speed_unknown_projection_asks_for_a_named_prior(capsys):
    code, err = _speed_json(
        capsys,
        "--vehicle-mass",
        "1500",
        "--pedestrian",
        "male50",
        "--bonnet-angle",
        "70",
        "--throw-distance",
        "20",
    )
    assert code == 2 and "calibrated-wrap" in err


def test_speed_with_an_impulse_ratio_fraction_runs(capsys):
    code, d = _speed_json(
        capsys,
        "--vehicle",
        "average",
        "--pedestrian",
        "male50",
        "--throw-distance",
        "20",
        "--impulse-ratio-fraction",
        "0.5:1",
    )
    assert code == 0 and d["input_sources"]["impulse_ratio_fraction"] == "user"


def test_pedthrow_calibrate_rewrites_the_committed_files_byte_for_byte(tmp_path, capsys):
    """The committed priors are the calibration's own output, and a rerun gives the same
    bytes (make all reruns it through notebook 08)."""
    from pedthrow.analysis.calibrate import FIT_FILE
    from pedthrow.cli import main

    assert main(["calibrate", "--output-dir", str(tmp_path)]) == 0
    assert "calibrated-wrap: e_max = 0.82, k_min = 0.69" in capsys.readouterr().out
    assert (tmp_path / PRIORS_FILE.name).read_bytes() == PRIORS_FILE.read_bytes()
    assert (tmp_path / FIT_FILE.name).read_bytes() == FIT_FILE.read_bytes()


def test_pedthrow_calibrate_refuses_too_few_samples_in_one_line(capsys):
    from pedthrow.cli import main

    assert main(["calibrate", "--samples", "10"]) == 2
    err = capsys.readouterr().err
    assert "--samples=10" in err and err.count("\n") == 1


def test_speed_text_shows_wood_with_its_band_and_the_searle_sentence(capsys):
    from pedthrow.cli import main

    argv = ["speed", "--vehicle", "average", "--pedestrian", "male50", "--throw-distance", "20"]
    assert main([*argv, "--samples", "2000"]) == 0
    out = capsys.readouterr().out
    assert (
        "Wood et al. (2005) wrap: mean 56.6 km/h, 0.1-99.9 percentile 36.3 to 73.6 km/h (applies"
        in out
    )
    assert "forward_projection: mean 54.2 km/h" in out and "not applicable here" in out
    assert "in a wrap V_p < v_c, so Searle's minimum is a conservative lower bound" in out
    assert "prior calibrated-wrap" in out


def test_check_with_reconstruct_passes_its_seed_on_to_reconstruct():
    """The band ``pedthrow calibrate`` prints is that of the seed given: reconstruct's own
    percentiles, km/h, for that seed (and another seed gives another sample)."""
    import math

    from pedthrow.analysis.reconstruct import reconstruct
    from pedthrow.data import pedestrian, vehicle

    prior = read_priors()["calibrated-wrap"]
    got = check_with_reconstruct(prior.dists, "average", "male50", [20.0], samples=300, seed=7)
    v, p = vehicle("average"), pedestrian("male50")
    kw = {k: d for k, d in prior.dists.items() if k != "impulse_ratio_fraction"}
    kw.setdefault("impulse_ratio", 0.0)
    with np.errstate(all="ignore"):
        r = reconstruct(
            20.0,
            vehicle_mass=v.get("mass_kg"),
            pedestrian_mass=p.get("mass_kg"),
            impact_angle=math.radians(v.get("impact_angle_deg")),
            launch_height=p.get("cg_height_m"),
            vehicle_decel=1.0,
            contact_decel=0.0,
            impulse_ratio_fraction=prior.dists.get("impulse_ratio_fraction"),
            bonnet_edge_height=v.get("ble_height_m"),
            samples=300,
            seed=7,
            **kw,
        )
    assert got.tolist() == [[r.percentiles[5], r.percentiles[50], r.percentiles[95]]]
    other = check_with_reconstruct(prior.dists, "average", "male50", [20.0], samples=300, seed=0)
    assert other.tolist() != got.tolist()


def test_check_with_reconstruct_takes_mu_as_zero_when_the_prior_gives_none():
    """A caller's own dists without ``impulse_ratio`` (and without a fraction) are checked with
    μ = 0, the vertical front's fixed value: the same band as with μ given as 0."""
    dists = read_priors()["calibrated-forward"].dists
    assert dists["impulse_ratio"].params == (0.0,)
    without = {k: d for k, d in dists.items() if k != "impulse_ratio"}
    got = check_with_reconstruct(without, "average", "male50", [20.0], samples=300)
    given = check_with_reconstruct(dists, "average", "male50", [20.0], samples=300)
    assert got.tolist() == given.tolist()
