"""What the calibration writes and returns, checked cheaply (small samples, no fit): the two
files' provenance lines, rows and number formats, the priors read back, each prior's case and
distributions, the model's percentiles and residuals, and the refusal of an unknown projection."""

import numpy as np
import pandas as pd
import pytest

from pedthrow.analysis.calibrate import (
    CALIBRATIONS,
    SOURCE,
    CalibrationResult,
    Prior,
    _base,
    _case,
    _distributions,
    _draw,
    _fmt,
    model_speed_percentiles,
    prior_for,
    read_priors,
    residuals,
    write_priors,
)
from pedthrow.analysis.reconstruct import Distribution

FORWARD, WRAP = CALIBRATIONS["calibrated-forward"], CALIBRATIONS["calibrated-wrap"]
HOW_E = "calibrated (upper end fitted; lower end 0 fixed)"
HOW_MU = "fixed, not calibrated (vertical front: μ_c = 0)"
HOW_FP = "not fitted: Wood et al. (2005) ground retardation 0.561 ± 0.101 (mean ± sd)"


def _result():
    table = pd.DataFrame(
        {
            "prior": [FORWARD.name] * 2,
            "throw_m": [10.0, 30.0],
            "part": ["fit", "holdout"],
            "model_median_kmh": [31.234567, 55.5],
            "rel_0.1": [0.01, -0.2],
            "rel_mean": [-0.03, 0.04],
            "rel_99.9": [0.123456, 0.0],
        }
    )
    settings = {
        "samples": 1000,
        "seed": 3,
        "fit_range_m": "10 to 10 step 2.5",
        "holdout_range_m": "30 to 30 step 2.5",
        "decimals": 2,
        "speed_grid": "90 speeds, geometric 2 to 60 m/s",
    }
    x = (0.07,)
    return CalibrationResult(FORWARD, x, _distributions(FORWARD, x), (10.0, 10.0), table, settings)


def test_a_results_fit_summary_is_max_and_rms_per_curve():
    r = _result()
    assert r.summary("fit") == {
        "0.1": (0.01, 0.01),
        "mean": (0.03, 0.03),
        "99.9": (0.123456, 0.123456),
    }
    assert r.summary("holdout") == {"0.1": (0.2, 0.2), "mean": (0.04, 0.04), "99.9": (0.0, 0.0)}


def test_the_priors_file_written_line_by_line(tmp_path):
    path, fit_path = write_priors([_result()], tmp_path / "p.csv", tmp_path / "f.csv")
    assert (path, fit_path) == (tmp_path / "p.csv", tmp_path / "f.csv")
    assert path.read_text(encoding="utf-8").splitlines() == [
        "# Calibrated priors of the Type II model's effective parameters "
        "(pedthrow.analysis.calibrate).",
        f"# Source of the evidence: {SOURCE}.",
        "# Calibrated on: the model's impact speed given the throw distance against Wood et "
        "al.'s mean (matched by the model's median) and 0.1 / 99.9 percentile curves; wrap curve "
        "(185 real wrap accidents) for calibrated-wrap, forward-projection curve (21 real "
        "accidents) for calibrated-forward. Wood et al. do not split their cases by vehicle "
        "class: one prior per projection type.",
        "# Objective: least squares of the relative speed residuals (model - Wood) / Wood at each "
        "S of the fit range, weighted 1 for the mean curve and 0.5 for each of the 0.1 and 99.9 "
        "curves, scipy.optimize.least_squares (trf). Holdout S are the same source, not fitted: "
        "not independent evidence.",
        "# f_p (ground_drag) is not fitted: it is Wood et al.'s ground retardation, measured "
        "independently of the throw fits.",
        "# calibrated-forward: case vehicle=OneBox, pedestrian=male50 (data/ presets), fitted "
        "e_max = 0.07; fit 10 to 10 step 2.5 m: 0.1 max 1.0 % rms 1.0 %, mean max 3.0 % rms "
        "3.0 %, 99.9 max 12.3 % rms 12.3 %; holdout 30 to 30 step 2.5 m: 0.1 max 20.0 % rms "
        "20.0 %, mean max 4.0 % rms 4.0 %, 99.9 max 0.0 % rms 0.0 %",
        "# Settings: samples 1000, seed 3, 90 speeds, geometric 2 to 60 m/s, fitted numbers "
        "rounded to 2 decimals (residuals are those of the rounded numbers). Per-S residuals: "
        "data/priors/calibration_fit.csv. Rerun: pedthrow calibrate, or notebook 08_real_world "
        "(make all).",
        "prior,projection,parameter,distribution,p1,p2,unit,how,source",
        f'calibrated-forward,forward,restitution,uniform,0,0.07,-,{HOW_E},"Wood, Simms & Walsh '
        '(2005) Table 1"',
        f'calibrated-forward,forward,impulse_ratio,fixed,0,,-,"{HOW_MU}","Wood, Simms & Walsh '
        '(2005) Table 1"',
        f'calibrated-forward,forward,ground_drag,normal,0.561,0.101,-,{HOW_FP},"Wood, Simms & '
        'Walsh (2005) Table 1 and ground retardation"',
    ]
    assert SOURCE.startswith("Wood D.P., Simms C.K., Walsh D.G. (2005)")


def test_the_fit_table_written_to_four_decimals(tmp_path):
    _, fit_path = write_priors([_result()], tmp_path / "p.csv", tmp_path / "f.csv")
    assert fit_path.read_text(encoding="utf-8").splitlines() == [
        "# Calibration fit of data/priors/calibrated_priors.csv: Wood et al. (2005) Table 1 curves "
        "(km/h) and the Type II model's 0.1 / 50 / 99.9 percentiles with the calibrated priors, "
        "per throw distance S; part = fit (used by the objective) or holdout (same source, not "
        "fitted: not independent evidence); rel_* = (model - Wood) / Wood.",
        "prior,throw_m,part,model_median_kmh,rel_0.1,rel_mean,rel_99.9",
        "calibrated-forward,10.0000,fit,31.2346,0.0100,-0.0300,0.1235",
        "calibrated-forward,30.0000,holdout,55.5000,-0.2000,0.0400,0.0000",
    ]


def test_the_written_priors_read_back_with_their_provenance(tmp_path):
    path, _ = write_priors([_result()], tmp_path / "p.csv", tmp_path / "f.csv")
    assert read_priors(path) == {
        "calibrated-forward": Prior(
            "calibrated-forward",
            "forward",
            {
                "restitution": Distribution("uniform", (0.0, 0.07)),
                "impulse_ratio": Distribution("fixed", (0.0,)),
                "ground_drag": Distribution("normal", (0.561, 0.101)),
            },
            {"restitution": HOW_E, "impulse_ratio": HOW_MU, "ground_drag": HOW_FP},
            "Wood, Simms & Walsh (2005) Table 1",
        )
    }


def test_numbers_are_written_without_trailing_zeros_or_signed_zero():
    assert [_fmt(v) for v in (0.0, -0.0001, 1.23456, 2.0, 0.5)] == ["0", "0", "1.235", "2", "0.5"]
    assert _fmt(0.125, 2) == "0.12" and _fmt(-1.5) == "-1.5"


def test_the_committed_priors_by_projection_and_their_file():
    assert prior_for("wrap").name == "calibrated-wrap"
    assert prior_for("forward").name == "calibrated-forward"
    assert prior_for("wrap").describe() == "calibrated-wrap (data/priors/calibrated_priors.csv)"
    with pytest.raises(ValueError) as exc:
        prior_for("unknown")
    assert str(exc.value) == (
        "projection 'unknown': calibrated priors exist for wrap and forward only"
    )


def test_each_calibration_case_from_its_presets():
    assert _case(WRAP) == {
        "vehicle_mass": 1642.0,
        "pedestrian_mass": 75.7,
        "impact_angle": pytest.approx(1.2444197566719568, abs=1e-12),
        "launch_height": 0.959,
    }
    assert _case(FORWARD) == {
        "vehicle_mass": 2350.0,
        "pedestrian_mass": 75.7,
        "impact_angle": 0.0,
        "launch_height": 0.959,
    }


def test_each_priors_distributions_and_their_samples():
    wrap = _distributions(WRAP, (0.82, 0.69))
    assert wrap == {
        "restitution": Distribution("uniform", (0.0, 0.82)),
        "impulse_ratio_fraction": Distribution("uniform", (0.69, 1.0)),
        "ground_drag": Distribution("normal", (0.561, 0.101)),
    }
    u = _base(50, 0)
    d = _draw(wrap, u)
    assert list(d) == ["restitution", "impulse_ratio_fraction", "ground_drag"]
    assert d["restitution"] == pytest.approx(0.82 * u[0])
    assert d["impulse_ratio_fraction"] == pytest.approx(0.69 + 0.31 * u[1])
    assert ((d["ground_drag"] > 0.0) & (d["ground_drag"] < 1.5)).all()
    fwd = _draw(_distributions(FORWARD, (0.07,)), u)
    assert sorted(fwd) == ["ground_drag", "impulse_ratio", "restitution"]
    assert (fwd["impulse_ratio"] == 0.0).all() and fwd["impulse_ratio"].shape == (50,)
    assert (fwd["ground_drag"] == d["ground_drag"]).all()  # common random numbers


def test_model_percentiles_in_kmh_and_nan_beyond_the_speed_grid():
    wrap = _distributions(WRAP, (0.82, 0.69))
    got = model_speed_percentiles([2.0, 10.0, 20.0, 5000.0], wrap, _case(WRAP), samples=400, seed=1)
    assert got[:3] * 3.6 == pytest.approx(
        np.array([[11.340, 15.075, 19.202], [27.375, 38.543, 50.841], [39.039, 55.397, 73.218]]),
        abs=0.01,
    )
    assert np.isnan(got[3]).all()
    quartiles = model_speed_percentiles(
        [10.0], wrap, _case(WRAP), (0.25, 0.75), samples=400, seed=1
    )
    assert quartiles * 3.6 == pytest.approx(np.array([[35.943, 41.679]]), abs=0.01)


def test_residuals_are_weighted_relative_differences_from_wood():
    got = residuals((0.07,), FORWARD, [10.0, 20.0], samples=400, seed=1)
    assert got == pytest.approx([0.07614, 0.00695, -0.03579, 0.05185, -0.02063, -0.03563], abs=1e-4)


def test_an_interrupted_write_of_the_priors_leaves_the_old_file_and_a_tmp_beside_it(
    tmp_path, monkeypatch
):
    """Written whole: the text goes to NAME.tmp, renamed over NAME only when complete; a
    failed rename leaves the old file as it was and the new text in NAME.tmp."""
    from pathlib import Path

    old = tmp_path / "p.csv"
    old.write_text("old priors\n", encoding="utf-8")

    def fail(self, target):
        raise OSError("interrupted")

    monkeypatch.setattr(Path, "replace", fail)
    with pytest.raises(OSError, match="interrupted"):
        write_priors([_result()], old, tmp_path / "f.csv")
    assert sorted(p.name for p in tmp_path.iterdir()) == ["p.csv", "p.csv.tmp"]
    assert old.read_text(encoding="utf-8") == "old priors\n"
    assert (
        (tmp_path / "p.csv.tmp")
        .read_text(encoding="utf-8")
        .startswith("# Calibrated priors of the Type II model's effective parameters")
    )


def test_the_priors_files_are_written_in_utf8_whatever_the_locale(tmp_path):
    """Under an ASCII locale (LC_CTYPE=C) the priors file, with its μ_c, is still UTF-8."""
    import locale

    saved = locale.setlocale(locale.LC_CTYPE)
    try:
        locale.setlocale(locale.LC_CTYPE, "C")
        path, fit_path = write_priors([_result()], tmp_path / "p.csv", tmp_path / "f.csv")
    finally:
        locale.setlocale(locale.LC_CTYPE, saved)
    assert "fixed, not calibrated (vertical front: μ_c = 0)" in path.read_bytes().decode("utf-8")
    assert fit_path.read_bytes().decode("utf-8").startswith("# Calibration fit of ")


def test_a_result_with_more_numbers_than_free_parameters_is_refused_and_nothing_written(tmp_path):
    """The provenance line names each free parameter with its fitted number: a result whose
    ``x`` does not match ``calibration.free`` is refused, not written with the list cut."""
    r = _result()
    bad = CalibrationResult(FORWARD, (0.07, 0.5), r.dists, r.fit_range, r.table, r.settings)
    assert FORWARD.free == ("e_max",)
    with pytest.raises(ValueError, match=r"^zip\(\) argument 2 is longer than argument 1$"):
        write_priors([bad], tmp_path / "p.csv", tmp_path / "f.csv")
    assert list(tmp_path.iterdir()) == []


def test_a_calibration_rerun_writes_its_priors_beside_its_figures_not_over_the_committed_ones(
    tmp_path, monkeypatch
):
    """Notebook 08 recalibrates by default: only make all, which writes the checkout's own
    figures/, rewrites data/priors/; make run, nbval and NB_OUT write into their figures
    folder's priors/, so a rerun with other parameters leaves the committed priors alone."""
    from pedthrow.analysis import calibrate as cal
    from pedthrow.paths import CHECKOUT

    assert cal.prior_files(CHECKOUT / "figures") == (cal.PRIORS_FILE, cal.FIT_FILE)
    assert cal.prior_files(CHECKOUT / "figures" / ".." / "figures") == (
        cal.PRIORS_FILE,
        cal.FIT_FILE,
    )
    run = tmp_path / "run" / "figures"
    assert cal.prior_files(run) == (
        run / "priors" / "calibrated_priors.csv",
        run / "priors" / "calibration_fit.csv",
    )
    assert cal.prior_files(CHECKOUT / "build" / "nbval" / "08_real_world")[0].is_relative_to(
        CHECKOUT / "build"
    )
    monkeypatch.setattr(cal, "CHECKOUT", None)  # an installed package: never its own data
    assert cal.prior_files(CHECKOUT / "figures")[0] == CHECKOUT / "figures" / "priors" / (
        "calibrated_priors.csv"
    )


def test_a_prior_is_in_sample_only_on_the_case_it_was_calibrated_on():
    """Notebook 08's table: "yes" (in sample up to 25 m) only for the calibration's own vehicle
    and pedestrian; another vehicle or pedestrian is a transfer, and says from what to what."""
    from pedthrow.analysis.calibrate import calibrated_on

    own = "yes for S ≤ 25 m; S > 25 m held out (same source)"
    assert calibrated_on("calibrated-wrap", "average", "male50") == own
    assert calibrated_on("calibrated-forward", "OneBox", "male50") == own
    assert calibrated_on("calibrated-wrap", "SUV", "male50") == (
        "no: calibrated on average, male50; transferred to SUV, male50"
    )
    assert calibrated_on("calibrated-forward", "OneBox", "child6") == (
        "no: calibrated on OneBox, male50; transferred to OneBox, child6"
    )
