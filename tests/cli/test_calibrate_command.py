"""``pedthrow calibrate`` as a command: the samples and seed it fits with (its defaults
20000 and 0), the files it writes (the committed ones unless --output-dir), its one-line
refusal and its printed lines. The fit is a stand-in here (milliseconds); the real fit, byte
for byte, is tests/analysis/test_calibrate.py's."""

from types import SimpleNamespace

import pytest

import pedthrow.analysis.calibrate as cal
from pedthrow.cli import main

FITTED = {"calibrated-wrap": (0.8125, 0.6875), "calibrated-forward": (0.0625,)}


@pytest.fixture
def stand_in(monkeypatch):
    """calibrate() and write_priors() recorded: what each is asked, and what it returns."""
    seen = {"calibrate": [], "write": []}

    def fitted(name, **kw):
        seen["calibrate"].append((name, kw))
        parts = {"fit": {"mean": (0.0125, 0.5)}, "holdout": {"mean": (0.0456, 0.5)}}
        return SimpleNamespace(
            calibration=cal.CALIBRATIONS[name], x=FITTED[name], summary=parts.__getitem__
        )

    def written(results, *paths):
        seen["write"].append((results, paths))
        return list(paths) or [cal.PRIORS_FILE, cal.FIT_FILE]

    monkeypatch.setattr(cal, "calibrate", fitted)
    monkeypatch.setattr(cal, "write_priors", written)
    return seen


def test_calibrate_fits_each_prior_with_20000_samples_and_seed_0_by_default(capsys, stand_in):
    assert main(["calibrate"]) == 0
    assert stand_in["calibrate"] == [
        ("calibrated-wrap", {"samples": 20_000, "seed": 0}),
        ("calibrated-forward", {"samples": 20_000, "seed": 0}),
    ]
    # without --output-dir: write_priors' own defaults, the committed data/priors/ files
    [(results, paths)] = stand_in["write"]
    assert paths == ()
    assert [r.calibration.name for r in results] == list(cal.PRIOR_NAMES)
    out = capsys.readouterr().out.splitlines()
    assert out[-2:] == [f"wrote {cal.PRIORS_FILE}", f"wrote {cal.FIT_FILE}"]


@pytest.mark.parametrize("samples", [1000, 1500])
def test_calibrate_passes_samples_seed_and_output_dir_on(capsys, stand_in, tmp_path, samples):
    """1000 samples, the fewest the 0.1 and 99.9 percentiles need, are taken."""
    argv = ["calibrate", "--samples", str(samples), "--seed", "7", "--output-dir", str(tmp_path)]
    assert main(argv) == 0
    assert stand_in["calibrate"] == [
        (name, {"samples": samples, "seed": 7})
        for name in ("calibrated-wrap", "calibrated-forward")
    ]
    [(results, paths)] = stand_in["write"]
    assert paths == (tmp_path / "calibrated_priors.csv", tmp_path / "calibration_fit.csv")
    assert [r.x for r in results] == [FITTED["calibrated-wrap"], FITTED["calibrated-forward"]]
    assert capsys.readouterr().out.splitlines() == [
        "calibrated-wrap: e_max = 0.8125, k_min = 0.6875; median vs Wood mean: fit max 1.2 %, "
        "holdout max 4.6 %",
        "calibrated-forward: e_max = 0.0625; median vs Wood mean: fit max 1.2 %, holdout max 4.6 %",
        f"wrote {tmp_path / 'calibrated_priors.csv'}",
        f"wrote {tmp_path / 'calibration_fit.csv'}",
    ]


@pytest.mark.parametrize("samples", ["0", "999"])
def test_calibrate_refuses_fewer_than_1000_samples_in_one_line_before_fitting(
    capsys, stand_in, samples
):
    assert main(["calibrate", "--samples", samples]) == 2
    out, err = capsys.readouterr()
    assert out == ""
    assert err == (
        f"pedthrow: error: --samples={samples} is below 1000 (the 0.1 and 99.9 percentiles "
        "need at least 1000)\n"
    )
    assert stand_in == {"calibrate": [], "write": []}


def test_calibrate_refuses_a_negative_seed_in_one_line(capsys, stand_in):
    assert main(["calibrate", "--seed", "-1"]) == 2
    assert capsys.readouterr().err.splitlines()[-1] == (
        "pedthrow calibrate: error: argument --seed: -1 is negative; give an integer >= 0"
    )
    assert stand_in["calibrate"] == []
