"""pedthrow.paper.checks: a documented difference is pinned, so a changed result fails."""

import numpy as np
import pandas as pd
import pytest

from pedthrow.data import sheet
from pedthrow.model.throw import throw
from pedthrow.paper import checks
from pedthrow.paper.sheet import inputs_from_sheet, sheet_values


def test_reproduced_and_documented_difference():
    assert checks.check("x", "9.27", 9.2714).outcome == "reproduced"
    c = checks.check("x", "9.95", 9.933, expect="differs", pinned="9.93", why="momentum")
    assert (c.outcome, c.expected, c.reproduced) == ("differs", "differs", "9.93")
    changed = checks.check("x", "9.95", 9.941, expect="differs", pinned="9.93", why="momentum")
    assert changed.outcome == "changed"
    with pytest.raises(ValueError, match="needs why"):
        checks.check("x", "9.95", 9.933, expect="differs")


def test_assert_expected_fails_on_any_unexpected_outcome():
    ok = checks.table([checks.check("a", "1.0", 1.04)])
    checks.assert_expected(ok)
    bad = checks.table([checks.check("a", "1.0", 1.06)])
    with pytest.raises(AssertionError, match="a: expected reproduced, got differs"):
        checks.assert_expected(bad, hint="a hint")


def test_sheet_checks_follow_the_published_file():
    rows = sheet("appendix_b")
    got = checks.sheet_checks(rows, sheet_values(throw(**inputs_from_sheet(rows))), "B", "run")
    assert all(c.outcome == c.expected for c in got)
    assert [c.quantity for c in got if c.outcome == "differs"] == ["B d (run)"]


def test_agreement_and_no_data_and_summary():
    rows = [
        checks.agreement("eq", True),
        checks.agreement("eq1", False, expect=False, why="w"),
        checks.no_data("claim", "0.42", "missing"),
    ]
    df = checks.table(rows)
    checks.assert_expected(df)
    s = checks.summary({"nb": df})
    assert s.iloc[-1].to_dict() == {
        "notebook": "all",
        "checks": 3,
        "reproduced": 1,
        checks.SHEET_CONVENTION: 0,
        "differs": 1,
        "no data": 1,
    }


def test_range_check():
    assert checks.check_within("angle", "9.7", "10.4", 10.0).outcome == "reproduced"
    assert checks.check_within("angle", "9.7", "10.4", 10.6).outcome == "differs"


def test_waiting_for_data_names_cases():
    res = pd.DataFrame(
        {"pedestrian": ["male95"], "speed_kmh": [20.0], "status": ["missing: MADYMO values"]}
    )
    assert "male95 20 km/h (MADYMO values)" in checks.waiting_for_data(res)


def test_sheet_convention_status():
    c = checks.check_conventions("v", "9.95", 9.933, 9.952, pinned="9.93", why="inferred")
    assert (c.outcome, c.expected) == (checks.SHEET_CONVENTION, checks.SHEET_CONVENTION)
    assert c.reproduced == "9.93 (sheet: 9.95)"
    moved = checks.check_conventions("v", "9.95", 9.941, 9.952, pinned="9.93", why="inferred")
    assert moved.outcome == "changed"
    neither = checks.check_conventions("v", "9.95", 9.933, 9.97, pinned="9.93", why="inferred")
    assert neither.outcome == "differs"
    with pytest.raises(ValueError, match="needs why= and pinned="):
        checks.check_conventions("v", "9.95", 9.933, 9.952, pinned="", why="")
    counts = checks.summary({"nb": checks.table([c, neither])}).iloc[-1].to_dict()
    assert counts[checks.SHEET_CONVENTION] == 1 and counts["differs"] == 1


def test_the_checks_table_reads_back_each_check_in_its_column():
    c = checks.check("launch speed", "9.95", 9.9512, unit="m/s")
    held, failed = checks.claim("e rises", True, "-"), checks.claim("e rises", False, "-")
    df = checks.table([c, held, failed])
    assert list(df.columns) == [*checks.COLUMNS, "expected"]
    assert df.iloc[0][["quantity", "unit", "printed"]].tolist() == ["launch speed", "m/s", "9.95"]
    assert df.iloc[1][["printed", "reproduced", "status"]].tolist() == [
        "stated",
        "holds",
        "reproduced",
    ]
    assert df.iloc[2][["printed", "reproduced", "status"]].tolist() == [
        "stated",
        "does not hold",
        "differs",
    ]


def test_the_fit_self_check_holds_only_if_every_parameter_is_recovered_within_tolerance():
    trip = pd.DataFrame({"speed_kmh": [20.0, 30.0, 40.0], "max_abs_error": [1e-9, 3e-8, 5e-7]})
    held = checks.round_trip_check(trip)
    assert held.quantity == "self-check: the fit recovers e, μ, f_p within 1e-06"
    assert (held.reproduced, held.outcome) == ("agrees", "reproduced")
    failed = checks.round_trip_check(trip, tolerance=1e-7)
    assert failed.quantity == "self-check: the fit recovers e, μ, f_p within 1e-07"
    assert (failed.reproduced, failed.outcome, failed.expected) == (
        "disagrees",
        "differs",
        "reproduced",
    )
    # "within" is strictly below: an error of exactly the tolerance is not recovered
    edge = checks.round_trip_check(trip, tolerance=5e-7)
    assert (edge.reproduced, edge.outcome) == ("disagrees", "differs")
    assert checks.round_trip_check(trip, tolerance=np.nextafter(5e-7, 1.0)).outcome == "reproduced"


def test_the_fit_self_check_says_where_f_p_was_not_determined():
    trip = pd.DataFrame({"max_abs_error": [1e-16, 1e-15], "ground_drag_determined": [False, True]})
    held = checks.round_trip_check(trip)
    assert held.quantity == (
        "self-check: the fit recovers e, μ, f_p within 1e-06 (at 1 of 2 speeds no slide: f_p "
        "not determined, the fitted lowest f_p not above the true one)"
    )
    assert held.outcome == "reproduced"
    every = checks.round_trip_check(trip.assign(ground_drag_determined=True))
    assert every.quantity == "self-check: the fit recovers e, μ, f_p within 1e-06"


# --- every field of every kind of check, as the notebooks' final table shows it ---------------


def test_a_reproduced_check_has_every_field_and_no_why():
    got = checks.check("launch speed", " 9.27 ", 9.2714, unit="m/s", why="unused")
    assert got == checks.Check(
        "launch speed", "m/s", "9.27", "9.27", "reproduced", "reproduced", ""
    )
    assert got.status == "reproduced"


def test_a_documented_difference_has_every_field_and_its_why_in_the_status():
    got = checks.check("d", "1.35", 1.3312, unit="m", expect="differs", pinned="1.33", why="w")
    assert got == checks.Check("d", "m", "1.35", "1.33", "differs", "differs", "w")
    assert got.status == "differs: w"
    moved = checks.check("d", "1.35", 1.3412, expect="differs", pinned="1.33", why="w")
    assert (moved.outcome, moved.expected, moved.reproduced, moved.why) == (
        "changed",
        "differs",
        "1.34",
        "w",
    )
    plain = checks.check("d", "1.35", 1.3312)  # no difference was expected
    assert plain == checks.Check("d", "", "1.35", "1.33", "differs", "reproduced", "")
    with pytest.raises(ValueError, match=r"^d: an expected difference needs why= and pinned=$"):
        checks.check("d", "1.35", 1.3312, expect="differs", why="w")


def test_a_sheet_convention_check_has_every_field_and_keeps_its_why_unless_reproduced():
    got = checks.check_conventions("v", " 9.95", 9.933, 9.952, unit="m/s", pinned="9.93", why="w")
    assert got == checks.Check(
        "v",
        "m/s",
        "9.95",
        "9.93 (sheet: 9.95)",
        checks.SHEET_CONVENTION,
        checks.SHEET_CONVENTION,
        "w",
    )
    assert got.status == f"{checks.SHEET_CONVENTION}: w"
    same = checks.check_conventions("v", "9.95", 9.951, 9.952, pinned="9.93", why="w")
    assert same == checks.Check(
        "v", "", "9.95", "9.95 (sheet: 9.95)", "reproduced", checks.SHEET_CONVENTION, ""
    )
    neither = checks.check_conventions("v", "9.95", 9.933, 9.97, pinned="9.93", why="w")
    assert (neither.outcome, neither.why) == ("differs", "w")
    with pytest.raises(ValueError, match=r"^v: a sheet-convention check needs why= and pinned=$"):
        checks.check_conventions("v", "9.95", 9.933, 9.952, pinned="9.93", why="")


def test_a_range_check_has_every_field():
    inside = checks.check_within("angle", "9.7", "10.45", 10.0, unit="deg")
    assert inside == checks.Check(
        "angle", "deg", "9.7 to 10.45", "10.00", "reproduced", "reproduced", ""
    )
    outside = checks.check_within("angle", "9.7", "10.4", 10.46)
    assert outside == checks.Check(
        "angle", "", "9.7 to 10.4", "10.5", "differs", "reproduced", "outside the printed range"
    )


def test_no_data_claims_and_agreements_have_every_field():
    assert checks.no_data("mean f_p", 0.42, "no runs", unit="-") == checks.Check(
        "mean f_p", "-", "0.42", "", "no data", "no data", "no runs"
    )
    assert checks.no_data("mean f_p", "0.42", "no runs").status == "no data: no runs"
    assert checks.claim("e rises", None, "no runs") == checks.Check(
        "e rises", "", "stated", "", "no data", "no data", "no runs"
    )
    assert checks.claim("e rises", True, "x") == checks.Check(
        "e rises", "", "stated", "holds", "reproduced", "reproduced", ""
    )
    assert checks.claim("e rises", False, "x") == checks.Check(
        "e rises", "", "stated", "does not hold", "differs", "reproduced", "see notebook"
    )
    assert checks.agreement("Eq 2", True) == checks.Check(
        "Eq 2", "", "printed form", "agrees", "reproduced", "reproduced", ""
    )
    assert checks.agreement("Eq 1", False, expect=False, why="w") == checks.Check(
        "Eq 1", "", "printed form", "disagrees", "differs", "differs", "w"
    )
    assert checks.agreement("Eq 1", False, why="w").expected == "reproduced"
    assert checks.agreement("Eq 1", True, expect=False, why="w").why == ""
    with pytest.raises(ValueError, match=r"^Eq 1: an expected disagreement needs why=$"):
        checks.agreement("Eq 1", False, expect=False)


def test_the_checks_table_has_its_columns_even_when_empty():
    empty = checks.table([])
    assert list(empty.columns) == [*checks.COLUMNS, "expected"] and len(empty) == 0
    checks.assert_expected(empty)
    df = checks.table(
        [checks.check("d", "1.35", 1.3312, unit="m", expect="differs", pinned="1.33", why="w")]
    )
    assert df.iloc[0].tolist() == ["d", "m", "1.35", "1.33", "differs", "w", "differs"]


def test_assert_expected_names_every_unexpected_check_with_its_values():
    df = checks.table(
        [checks.check("a", "1.0", 1.06), checks.check("b", "2.0", 2.0), checks.check("c", "3", 4)]
    )
    with pytest.raises(AssertionError) as err:
        checks.assert_expected(df, hint="notebook 01")
    assert str(err.value) == (
        "unexpected result against the paper:\nnotebook 01\n"
        "a: expected reproduced, got differs (1.1 vs printed 1.0)\n"
        "c: expected reproduced, got differs (4 vs printed 3)"
    )
    with pytest.raises(AssertionError) as err:
        checks.assert_expected(df.iloc[:1])
    assert (
        str(err.value).splitlines()[1] == "a: expected reproduced, got differs (1.1 vs printed 1.0)"
    )


def test_saved_checks_are_a_csv_named_after_the_notebook(tmp_path):
    df = checks.table([checks.check("a", "1.0", 1.04, unit="m")])
    path = checks.save_checks(df, "01_appendix", tmp_path / "out")
    assert path == tmp_path / "out" / "checks" / "01_appendix.csv"
    assert path.read_bytes() == (
        b"quantity,unit,printed,reproduced,status,why,expected\na,m,1.0,1.0,reproduced,,reproduced\n"
    )


def test_the_summary_counts_each_status_per_notebook_and_in_all():
    a = checks.table([checks.check("x", "1.0", 1.0), checks.check("y", "1.0", 2.0)])
    b = checks.table([checks.no_data("z", "1", "w")])
    s = checks.summary({"00": a, "01": b})
    assert list(s.columns) == ["notebook", "checks", *checks.STATUSES]
    assert s.values.tolist() == [
        ["00", 2, 1, 0, 1, 0],
        ["01", 1, 0, 0, 0, 1],
        ["all", 3, 1, 0, 1, 1],
    ]
    assert checks.summary({}).empty


def test_sheet_checks_carry_the_rows_unit_symbol_and_documented_differences():
    rows = sheet("appendix_b")
    values = sheet_values(throw(**inputs_from_sheet(rows)))
    got = checks.sheet_checks(rows, values, "B", "run", skip=("range",))
    out = [r for r in rows if r["section"] == "output" and r["key"] != "range"]
    assert [c.quantity for c in got] == [f"B {r['symbol']} (run)" for r in out]
    assert [c.unit for c in got] == [r["unit"] for r in out]
    assert [c.printed for c in got] == [r["printed"] for r in out]
    d = got[[r["key"] for r in out].index("rest_gap")]
    assert (d.outcome, d.expected, d.reproduced) == ("differs", "differs", d.reproduced)
    assert d.why == next(r["reason"] for r in rows if r["key"] == "rest_gap")
    # another run: only the documented rows may differ, with the given pin and reason
    other = checks.sheet_checks(
        rows, values, "B", "other", documented={"rest_gap": (d.reproduced, "mine")}
    )
    assert [(c.quantity, c.why) for c in other if c.expected == "differs"] == [
        ("B d (other)", "mine")
    ]
    assert all(c.outcome == c.expected for c in other)


def test_waiting_for_data_names_missing_and_unfitted_cases_apart():
    res = pd.DataFrame(
        {
            "pedestrian": ["male95", "male50", "child6"],
            "speed_kmh": [20.0, 32.5, 40.0],
            "status": ["missing: MADYMO values", "unfittable", "fitted"],
        }
    )
    assert checks.waiting_for_data(res) == (
        "**1 of 3 cases wait for data:** male95 20 km/h (MADYMO values). "
        "To fill them in, see `data/README.md`. "
        "**1 of 3 cases have data but were not fitted:** male50 32.5 km/h (unfittable)."
    )
    assert checks.waiting_for_data(res.iloc[2:]) == "All 1 cases have data and were fitted."
    assert checks.waiting_for_data(res.iloc[1:]) == (
        "**1 of 2 cases have data but were not fitted:** male50 32.5 km/h (unfittable)."
    )


def test_checks_not_compared_are_no_data_not_the_papers_case_keeping_what_was_printed():
    """Review P5: a run that is not the paper's case is not judged against the paper's printed
    results: each check becomes "no data: not the paper's case", naming what was computed."""
    rows = [
        checks.check("mean f_p over the fits", "0.42", 0.49),
        checks.claim("μ at or below the critical impulse ratio", True, "no data"),
        checks.check("launch speed", "9.4", 9.4, unit="m/s"),
    ]
    got = checks.not_compared(rows, "the SUV preset, not the paper's average vehicle")
    assert [(c.quantity, c.unit, c.printed) for c in got] == [
        (c.quantity, c.unit, c.printed) for c in rows
    ]
    assert {(c.outcome, c.expected, c.reproduced) for c in got} == {("no data", "no data", "")}
    assert got[0].status == (
        "no data: not the paper's case (computed for the SUV preset, not the paper's average "
        "vehicle)"
    )
    assert checks.not_compared(rows)[0].status == "no data: not the paper's case"
    checks.assert_expected(checks.table(got))
