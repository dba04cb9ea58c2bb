"""Wood, Simms & Walsh (2005) Table 1: wrap and forward-projection speed from throw distance."""

import numpy as np
import pytest

from pedthrow.data import read_csv
from pedthrow.model._validate import ParameterError
from pedthrow.model.formulas import SEARLE_AS_IMPACT, wood_coefficients, wood_relations, wood_speed
from pedthrow.paths import PUBLISHED

# Wood, Simms & Walsh (2005) Table 1 as in the project's shared reference
# (wood_simms_walsh_2005_table1.csv): model, percentile, So, C, D, A, B, cases.
TABLE_1 = [
    ("wrap", "0.1", 1.9, 2.3, 0.51, None, None, 185),
    ("wrap", "mean", 1.6, 4.0, 0.47, None, None, 185),
    ("wrap", "99.9", 1.2, 5.3, 0.46, None, None, 185),
    ("forward_projection", "0.1", None, None, None, 2.5, -1.2, 21),
    ("forward_projection", "mean", None, None, None, 3.7, -1.5, 21),
    ("forward_projection", "99.9", None, None, None, 4.6, -1.0, 21),
]


def test_coefficients_are_table_1_as_transcribed():
    got = wood_coefficients()
    assert len(got) == len(TABLE_1)
    for model, pct, so, c, d, a, b, n in TABLE_1:
        assert got[(model, pct)] == {
            "So_m": so,
            "C": c,
            "D": d,
            "A": a,
            "B": b,
            "n_real_cases": float(n),
        }


def test_data_file_names_its_source():
    head = (PUBLISHED / "wood_2005.csv").read_text().splitlines()[0]
    assert "Wood D.P., Simms C.K., Walsh D.G. (2005)" in head and "Table 1" in head
    assert all(
        r["source"].startswith("Wood, Simms & Walsh (2005) Table 1")
        for r in read_csv(PUBLISHED / "wood_2005.csv")
    )


def test_wrap_mean_at_10_20_30_m_is_about_39_57_69_kmh():
    v = wood_speed([10.0, 20.0, 30.0], "wrap", "mean") * 3.6
    assert v == pytest.approx([39.15, 56.60, 69.41], abs=0.01)


def test_the_default_curve_is_the_wrap_mean():
    assert wood_speed(20.0) == wood_speed(20.0, "wrap") == wood_speed(20.0, "wrap", "mean")


def test_forward_curves_are_a_sqrt_s_plus_b_in_m_per_s():
    assert float(wood_speed(16.0, "forward_projection", "mean")) == pytest.approx(3.7 * 4 - 1.5)
    assert float(wood_speed(16.0, "forward", "0.1")) == pytest.approx(2.5 * 4 - 1.2)
    assert float(wood_speed(16.0, "forward", "99.9")) == pytest.approx(4.6 * 4 - 1.0)


@pytest.mark.parametrize("model", ["wrap", "forward_projection"])
def test_band_is_ordered_low_mean_high(model):
    s = np.linspace(5, 50, 46)
    lo, mid, hi = (wood_speed(s, model, p) for p in ("0.1", "mean", "99.9"))
    assert np.all(lo < mid) and np.all(mid < hi)


@pytest.mark.parametrize(
    "model, distance, message",
    [
        # inside the wrap curve's offset S_o = 1.6 m
        ("wrap", 1.5, "throw_distance=1.5 is outside the allowed range (1.6, inf) m"),
        # below (B / A)² = (1.5 / 3.7)², where the forward curve is zero
        (
            "forward_projection",
            0.1,
            "throw_distance=0.1 is outside the allowed range (0.164354, inf) m",
        ),
    ],
)
def test_a_throw_off_the_curve_is_refused_naming_throw_distance_and_its_range(
    model, distance, message
):
    with pytest.raises(ParameterError) as err:
        wood_speed(distance, model, "mean")
    assert str(err.value) == message
    assert err.value.parameter == "throw_distance"


def test_a_forward_curve_with_b_not_negative_takes_any_positive_throw(monkeypatch):
    """A table (DATA follows PEDTHROW_ROOT) whose forward row has B >= 0: the curve is positive
    at every S > 0, so no throw distance above 0 is refused; 0 still is."""
    import pedthrow.model.formulas as formulas

    row = {"So_m": None, "C": None, "D": None, "A": 2.0, "B": 0.5, "n_real_cases": 21.0}
    monkeypatch.setattr(
        formulas, "wood_coefficients", lambda: {("forward_projection", "mean"): row}
    )
    assert wood_speed(0.01, "forward_projection", "mean") == pytest.approx(0.7)
    with pytest.raises(ParameterError) as err:
        wood_speed(0.0, "forward_projection", "mean")
    assert str(err.value) == "throw_distance=0.0 is outside the allowed range (0, inf) m"


def test_unknown_curve_is_refused_by_name():
    with pytest.raises(ValueError, match="percentile"):
        wood_speed(10.0, "wrap", "median")


def test_relations_say_which_applies():
    w = wood_relations(10.0, "wrap")
    assert w["wrap"]["applies"] is True and w["forward_projection"]["applies"] is False
    assert "185 real wrap" in w["wrap"]["applicability"]
    assert wood_relations(10.0, "unknown")["wrap"]["applies"] is None
    assert w["wrap"]["p0_1_kmh"] < w["wrap"]["mean_kmh"] < w["wrap"]["p99_9_kmh"]


def test_searle_sentence_distinguishes_wrap_from_forward():
    assert "conservative lower bound" in SEARLE_AS_IMPACT["wrap"]
    assert "not a lower bound" in SEARLE_AS_IMPACT["forward"]


def test_a_speed_the_curve_does_not_reach_is_none_and_the_other_relation_still_given():
    """At 0.5 m the wrap curve is below its S_o for every percentile: its speeds are None (not
    a number, not an empty text); the forward-projection relation still gives its three."""
    from pedthrow.model.formulas import wood_relations

    out = wood_relations(0.5, "wrap")
    assert [out["wrap"][k] for k in ("p0_1_kmh", "mean_kmh", "p99_9_kmh")] == [None] * 3
    assert out["wrap"]["applies"] is True and out["forward_projection"]["applies"] is False
    fwd = [out["forward_projection"][k] for k in ("p0_1_kmh", "mean_kmh", "p99_9_kmh")]
    assert all(isinstance(x, float) for x in fwd) and fwd == sorted(fwd)


@pytest.mark.parametrize(
    ("model", "percentile", "named"),
    [
        ("wrap", "median", "'wrap', percentile 'median'"),
        ("bus", "mean", "'bus', percentile 'mean'"),
    ],
)
def test_an_unknown_curve_s_refusal_names_it_and_lists_the_curves(model, percentile, named):
    with pytest.raises(ValueError) as exc:
        wood_speed(10.0, model, percentile)
    assert type(exc.value) is ValueError
    assert str(exc.value) == (
        f"wood_speed: model {named}: allowed ['forward_projection', 'wrap'] and "
        "['0.1', 'mean', '99.9']"
    )
