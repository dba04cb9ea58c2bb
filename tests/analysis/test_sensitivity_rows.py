"""The sensitivity table without pandas: the same rows, in pandas' order; the launch-angle
percentiles in one call; rank correlations whatever the sort."""

import numpy as np
import pandas as pd
import pytest
from scipy.stats import rankdata

from pedthrow.analysis.reconstruct import (
    SENSITIVITY_COLUMNS,
    _by_swing,
    _ranks,
    _sensitivity_table,
    reconstruct,
    sensitivity,
    sensitivity_rows,
)
from tests.cases import APPENDIX_B_RANGES

CASE = dict(APPENDIX_B_RANGES, bonnet_edge_height=1.021)


@pytest.fixture(scope="module")
def onebox():
    return reconstruct(18.76, **CASE, samples=30_000, seed=0)


def _pandas_order(rows):
    df = pd.DataFrame(rows, columns=list(SENSITIVITY_COLUMNS))
    # stable: ties in input order on every processor (pandas' default quicksort leaves them in
    # numpy's quicksort order, which is another on AVX-512 machines)
    return df.sort_values("swing_kmh", ascending=False, kind="stable", ignore_index=True)


def test_sensitivity_is_the_pandas_sort_of_its_rows(onebox):
    rows = _sensitivity_table(onebox, 5.0, 95.0, True)
    pd.testing.assert_frame_equal(sensitivity(onebox), _pandas_order(rows))
    # an inadmissible end (impact_angle at its 5th percentile here) sorts last, as NaN
    assert sensitivity(onebox)["input"].iloc[-1] == "impact_angle"


@pytest.mark.parametrize("seed", range(6))
def test_order_by_swing_is_pandas_with_ties_and_nan(seed):
    rng = np.random.default_rng(seed)
    swings = rng.choice([0.0, 0.1, 1.8, 9.1, np.nan, 10.7], size=9)
    rows = [dict.fromkeys(SENSITIVITY_COLUMNS, 0.0) | {"input": f"x{i}", "swing_kmh": s}
            for i, s in enumerate(swings)]  # fmt: skip
    assert [r["input"] for r in _by_swing(rows)] == list(_pandas_order(rows)["input"])


def test_ties_keep_the_order_of_the_inputs():
    rows = [dict.fromkeys(SENSITIVITY_COLUMNS, 0.0) | {"input": f"x{i}", "swing_kmh": s}
            for i, s in enumerate([1.0, np.nan, 2.0, 1.0, 2.0, np.nan, 1.0])]  # fmt: skip
    assert [r["input"] for r in _by_swing(rows)] == ["x2", "x4", "x0", "x3", "x6", "x1", "x5"]


def test_rows_for_the_command_line_print_what_the_table_holds(onebox):
    table = sensitivity(onebox)
    rows = sensitivity_rows(onebox, rank_correlation=False)
    assert [r["input"] for r in rows] == list(table["input"])
    for r, t in zip(rows, table.itertuples(), strict=True):
        assert r["spearman"] is None
        for key in ("low_value", "high_value", "speed_kmh_at_low", "speed_kmh_at_high"):
            assert np.array_equal(r[key], getattr(t, key), equal_nan=True)


@pytest.mark.parametrize("n", [2, 3, 10, 1001])
def test_ranks_are_scipys_average_ranks_with_ties(n):
    rng = np.random.default_rng(n)
    x = np.round(rng.uniform(0, 3, n), 1)  # many ties
    assert np.array_equal(_ranks(x), rankdata(x) - 1.0)


def test_launch_angle_percentiles_in_one_call_are_the_separate_ones(onebox):
    ok = ~np.isnan(onebox.speed_kmh)
    a = np.degrees(onebox.launch_angle[ok])
    qs = (0, 5, 50, 95, 100)
    want = {q: float(np.percentile(a, q)) for q in qs}
    assert onebox.launch_angle_percentiles_deg() == want
    assert onebox.launch_angle_percentiles_deg() == want  # the cached copy
    assert onebox.launch_angle_percentiles_deg((25, 75)) == {
        q: float(np.percentile(a, q)) for q in (25, 75)
    }


def test_rows_by_default_carry_the_tables_rank_correlations():
    small = reconstruct(18.76, **CASE, samples=400, seed=0)
    rows = sensitivity_rows(small)
    table = sensitivity(small)
    assert [r["input"] for r in rows] == list(table["input"])
    got = np.array([r["spearman"] for r in rows], dtype=float)
    assert np.isfinite(got).any()
    assert np.array_equal(got, table["spearman"].to_numpy(dtype=float), equal_nan=True)
