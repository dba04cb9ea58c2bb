"""The paper's claims about its fits (e rises and f_pc falls with speed, the loss falls, μ ≤ μ_c,
every match exact, mean f_p) judged on fitted tables whose trend is known: the verdict's
direction is what a reader takes away, so a reversed or flat series must give the right word."""

import pandas as pd
import pytest

from pedthrow.paper import checks
from pedthrow.paper.section import user_claims


def _table(e, mu, loss, *, speeds=(20, 30, 40), pedestrian="male50", mu_c=None, exact=True):
    n = len(speeds)
    return pd.DataFrame(
        {
            "pedestrian": [pedestrian] * n,
            "speed_kmh": list(speeds),
            "status": ["fitted"] * n,
            "restitution": e,
            "impulse_ratio": mu,
            "ke_loss_percent": loss,
            "critical_impulse_ratio": mu_c if mu_c is not None else [2.0] * n,
            "exact": [exact] * n,
            "ground_drag": [0.40, 0.42, 0.44][:n],
        }
    )


RISING, FALLING, FLAT = [0.1, 0.2, 0.3], [0.9, 0.8, 0.7], [0.5, 0.5, 0.5]


def _verdicts(results):
    rows = checks.madymo_claims(results, "test")
    return {c.quantity: c.reproduced for c in rows}


def test_the_paper_s_trends_hold_on_a_table_that_has_them():
    v = _verdicts(_table(RISING, FALLING, FALLING))
    assert v["e rises with speed (each pedestrian)"] == "holds"
    assert v["f_pc falls with speed (each pedestrian)"] == "holds"
    assert v["percentage KE loss falls with speed"] == "holds"
    assert v["μ at or below the critical impulse ratio"] == "holds"
    assert v["all matches exact (sum of squares zero)"] == "holds"


@pytest.mark.parametrize("series", [FALLING, FLAT], ids=["reversed", "flat"])
def test_a_reversed_or_flat_series_is_not_a_rise(series):
    v = _verdicts(_table(series, FALLING, FALLING))
    assert v["e rises with speed (each pedestrian)"] == "does not hold"


@pytest.mark.parametrize("series", [RISING, FLAT], ids=["reversed", "flat"])
def test_a_reversed_or_flat_series_is_not_a_fall(series):
    v = _verdicts(_table(RISING, series, series))
    assert v["f_pc falls with speed (each pedestrian)"] == "does not hold"
    assert v["percentage KE loss falls with speed"] == "does not hold"


def test_trends_are_judged_in_speed_order_within_each_pedestrian():
    """Rows out of speed order, two pedestrian groups: each group rises on its own."""
    a = _table([0.3, 0.1, 0.2], FALLING, FALLING, speeds=(40, 20, 30))
    b = _table([0.6, 0.7, 0.8], FALLING, FALLING, pedestrian="male95")
    v = _verdicts(pd.concat([a, b], ignore_index=True))
    assert v["e rises with speed (each pedestrian)"] == "holds"
    # one group falling makes the claim fail for the table
    c = _table([0.8, 0.7, 0.6], FALLING, FALLING, pedestrian="male95")
    v = _verdicts(pd.concat([a, c], ignore_index=True))
    assert v["e rises with speed (each pedestrian)"] == "does not hold"


def test_mu_above_critical_and_inexact_matches_are_reported():
    v = _verdicts(_table(RISING, FALLING, FALLING, mu_c=[1.0, 0.85, 0.6], exact=False))
    assert v["μ at or below the critical impulse ratio"] == "does not hold"
    assert v["all matches exact (sum of squares zero)"] == "does not hold"


def test_mean_ground_drag_is_the_mean_of_the_fits():
    rows = checks.madymo_claims(_table(RISING, FALLING, FALLING), "test")
    mean = next(c for c in rows if c.quantity == "mean f_p over the fits")
    assert float(mean.reproduced) == pytest.approx(0.42, abs=5e-4)


def test_no_fitted_rows_is_no_data_not_a_verdict():
    t = _table(RISING, FALLING, FALLING)
    t["status"] = "missing: launch speed"
    rows = checks.madymo_claims(t, "test")
    assert {c.outcome for c in rows} == {"no data"} and {c.reproduced for c in rows} == {""}


class _Sec:
    def __init__(self, results):
        self.results = results
        self.source = "a test table"


@pytest.mark.parametrize(
    ("e", "expected"), [(RISING, "holds"), (FALLING, "does not hold"), (FLAT, "does not hold")]
)
def test_user_claims_say_the_direction_found(e, expected):
    out = user_claims(_Sec(_table(e, FALLING, FALLING))).set_index("claim")["on these runs"]
    assert out["e rises with speed (each pedestrian group)"] == expected
    assert out["f_pc falls with speed (each pedestrian group)"] == "holds"
    assert out["mean f_p over the fits"] == "0.420"


CLAIM_NAMES = [
    "e rises with speed (each pedestrian)",
    "f_pc falls with speed (each pedestrian)",
    "percentage KE loss falls with speed",
    "μ at or below the critical impulse ratio",
    "all matches exact (sum of squares zero)",
    "mean f_p over the fits",
]


def test_without_fitted_runs_every_claim_is_no_data_saying_what_is_missing():
    t = _table(RISING, FALLING, FALLING)
    t["status"] = "missing: launch speed"
    missing = "no MADYMO values for the test runs in data/madymo_hamacher2012.csv"
    got = checks.madymo_claims(t, "the test runs")
    assert got == [checks.claim(q, None, missing) for q in CLAIM_NAMES[:5]] + [
        checks.no_data("mean f_p over the fits", "0.42", missing)
    ]


@pytest.mark.parametrize(("n", "runs"), [(1, "1 fitted run"), (2, "2 fitted runs")])
def test_a_trend_without_two_speeds_says_how_many_runs_were_fitted(n, runs):
    t = _table([0.3, 0.4][:n], [0.8, 0.7][:n], [20.0, 18.0][:n], speeds=(30, 30)[:n])
    t["pedestrian"] = ["male50", "male95"][:n]
    why = (
        f"a trend needs fitted runs at two or more speeds of one pedestrian (the test runs has "
        f"{runs} at no more than one speed each)"
    )
    got = checks.madymo_claims(t, "the test runs")
    assert [c.quantity for c in got] == CLAIM_NAMES
    assert got[:3] == [checks.claim(q, None, why) for q in CLAIM_NAMES[:3]]
    assert [c.reproduced for c in got[3:5]] == ["holds", "holds"]
    assert got[5] == checks.check("mean f_p over the fits", "0.42", [0.40, 0.41][n - 1])


def test_claims_that_hold_and_fail_read_back_in_full():
    got = checks.madymo_claims(_table(RISING, RISING, FALLING, exact=False), "x")
    assert [(c.quantity, c.printed, c.reproduced, c.outcome, c.expected, c.why) for c in got] == [
        (CLAIM_NAMES[0], "stated", "holds", "reproduced", "reproduced", ""),
        (CLAIM_NAMES[1], "stated", "does not hold", "differs", "reproduced", "see notebook"),
        (CLAIM_NAMES[2], "stated", "holds", "reproduced", "reproduced", ""),
        (CLAIM_NAMES[3], "stated", "holds", "reproduced", "reproduced", ""),
        (CLAIM_NAMES[4], "stated", "does not hold", "differs", "reproduced", "see notebook"),
        (CLAIM_NAMES[5], "0.42", "0.42", "reproduced", "reproduced", ""),
    ]


def test_mu_exactly_at_the_critical_ratio_is_at_or_below_it():
    t = _table(RISING, FALLING, FALLING, mu_c=FALLING)
    assert _verdicts(t)["μ at or below the critical impulse ratio"] == "holds"


USER_CLAIMS = [
    "e rises with speed (each pedestrian group)",
    "f_pc falls with speed (each pedestrian group)",
    "percentage KE loss falls with speed",
    "μ at or below the critical impulse ratio",
    "all matches exact (sum of squares zero)",
    "mean f_p over the fits",
]


def test_user_claims_table_in_full_with_its_note_on_the_first_row():
    t = _table(RISING, FALLING, RISING, exact=False)
    out = user_claims(_Sec(t))
    assert list(out.columns) == ["claim", "on these runs", "note"]
    assert out["claim"].tolist() == USER_CLAIMS
    assert out["on these runs"].tolist() == [
        "holds",
        "holds",
        "does not hold",
        "holds",
        "does not hold",
        "0.420",
    ]
    assert out["note"].tolist() == [
        "on 3 fitted of 3 runs from a test table; not the paper's runs, so not compared with "
        "its values (the paper: e rises, f_pc falls, the loss falls, μ ≤ μ_c, every match "
        "exact, mean f_p 0.42)",
        *[""] * 5,
    ]


def test_user_claims_without_fitted_runs_or_without_two_speeds_say_so():
    t = _table(RISING, FALLING, FALLING)
    t["status"] = ["fitted", "missing: x", "unfittable"]
    out = user_claims(_Sec(t))["on these runs"].tolist()
    trend = "not judged: no pedestrian group has fitted runs at two or more speeds"
    assert out == [trend, trend, trend, "holds", "holds", "0.400"]
    t["status"] = "missing: x"
    out = user_claims(_Sec(t))
    none = "no fitted runs to judge"
    assert out["on these runs"].tolist() == [trend, trend, trend, none, none, "no fitted runs"]
    assert out["note"][0].startswith("on 0 fitted of 3 runs from a test table;")


def test_user_trends_average_runs_at_the_same_speed():
    """Two runs at 30 km/h (e 0.2 and 0.4, mean 0.3) between 0.25 at 20 and 0.35 at 40: a rise."""
    t = pd.concat(
        [
            _table([0.25, 0.2, 0.35], [0.9] * 3, [1.0] * 3, speeds=(20, 30, 40)),
            _table([0.4], [0.9], [1.0], speeds=(30,)),
        ],
        ignore_index=True,
    )
    out = user_claims(_Sec(t)).set_index("claim")["on these runs"]
    assert out[USER_CLAIMS[0]] == "holds"
    assert out[USER_CLAIMS[1]] == "does not hold"  # flat
