"""Brach (2016) Appendix A and Appendix B, row by row, from each sheet's printed inputs.

Each output row of data/published/appendix_{a,b}.csv is checked at its printed precision:
a 'reproduced' row must equal the printed value; a 'differs' row must equal the pinned
reproduced value (and not the printed one), so the test fails if the difference changes.
The reasons are in the data file and in notebook 01.
"""

import pytest

from pedthrow.data import decimals_of, round_printed, sheet
from pedthrow.model.throw import throw
from pedthrow.paper.sheet import OUTPUT_ROWS, inputs_from_sheet, sheet_values

SHEETS = ("appendix_a", "appendix_b")


def _cases():
    for name in SHEETS:
        rows = sheet(name)
        values = sheet_values(throw(**inputs_from_sheet(rows)))
        for row in rows:
            if row["section"] == "output":
                yield pytest.param(row, values[row["key"]], id=f"{name}-{row['key']}")


@pytest.mark.parametrize(("row", "value"), list(_cases()))
def test_sheet_row(row, value):
    got = round_printed(value, decimals_of(row["printed"]))
    if row["status"] == "reproduced":
        assert got == row["printed"], f"{row['symbol']}: {got} != printed {row['printed']}"
    else:
        assert row["status"] == "differs" and row["reason"], row
        assert got == row["reproduced"], (
            f"{row['symbol']}: documented {row['reproduced']}, got {got}"
        )
        assert got != row["printed"]


@pytest.mark.parametrize("name", SHEETS)
def test_every_sheet_row_is_covered(name):
    keys = [r["key"] for r in sheet(name) if r["section"] == "output"]
    assert keys == [r.key for r in OUTPUT_ROWS]


@pytest.mark.parametrize("name", SHEETS)
def test_rows_state_their_status(name):
    for r in sheet(name):
        if r["section"] == "output":
            assert r["status"] in ("reproduced", "differs")
            assert (r["status"] == "reproduced") == (r["reproduced"] == r["printed"])


def test_appendix_b_reproduces_except_the_rest_gap():
    differs = [r["key"] for r in sheet("appendix_b") if r["status"] == "differs"]
    assert differs == ["rest_gap"]


def test_rounding_like_a_spreadsheet():
    assert round_printed(2.345, 2) == "2.35"  # half away from zero (decimal repr), not half-even
    assert round_printed(-0.0, 2) == "0.00"
    assert round_printed(-4.993, 2) == "-4.99"


def test_comparison_table_shows_each_run_at_printed_precision():
    from pedthrow.paper.sheet import comparison

    rows = sheet("appendix_b")
    table = comparison(rows, {"run": sheet_values(throw(**inputs_from_sheet(rows)))})
    assert list(table["row"]) == [r["symbol"] for r in rows if r["section"] == "output"]
    assert (table["run"] == table["printed"]).sum() == len(table) - 1  # only d differs


def test_outputs_are_every_row_in_order_at_its_own_precision():
    from pedthrow.paper.sheet import EXTRA_ROWS, outputs

    rows = sheet("appendix_b")
    run = throw(**inputs_from_sheet(rows))
    values = sheet_values(run)
    got = outputs(run)
    assert [row for row, _ in got] == [*OUTPUT_ROWS, *EXTRA_ROWS]
    assert [text for _, text in got] == [
        round_printed(values[r.key], r.decimals) for r in (row for row, _ in got)
    ]
    shown = dict((row.key, text) for row, text in got)
    printed = {r["key"]: r["printed"] for r in rows if r["section"] == "output"}
    assert {k: shown[k] for k in printed if k != "rest_gap"} == {
        k: v for k, v in printed.items() if k != "rest_gap"
    }
    assert [r.decimals for r in EXTRA_ROWS] == [1, 3, 3]
    assert len(shown["ke_loss_percent"].split(".")[1]) == 3


def test_the_sheets_inputs_are_the_models_keyword_arguments_in_si():
    import math

    rows = sheet("appendix_a")
    printed = {r["key"]: float(r["printed"]) for r in rows if r["section"].startswith("input")}
    got = inputs_from_sheet(rows)
    assert got == {
        "vehicle_speed": printed["speed_kmh"] / 3.6,
        "vehicle_mass": printed["vehicle_mass"],
        "pedestrian_mass": printed["pedestrian_mass"],
        "impact_angle": math.radians(printed["impact_angle_deg"]),
        "restitution": printed["restitution"],
        "impulse_ratio": printed["impulse_ratio"],
        "ground_drag": printed["ground_drag"],
        "launch_height": printed["launch_height"],
        "vehicle_decel": printed["vehicle_decel"],
        "contact_distance": printed["contact_distance"],
        "uniform_distance": printed["uniform_distance"],
        "gravity": printed["gravity"],
    }
    assert got["vehicle_speed"] == pytest.approx(40 / 3.6) and got["gravity"] == 9.81


def test_the_comparison_table_has_its_columns_in_order_with_the_documented_reason():
    from pedthrow.paper.sheet import comparison

    rows = sheet("appendix_b")
    values = sheet_values(throw(**inputs_from_sheet(rows)))
    table = comparison(rows, {"run A": values, "run B": {k: v + 1.0 for k, v in values.items()}})
    out = [r for r in rows if r["section"] == "output"]
    assert list(table.columns) == [
        "row",
        "description",
        "printed",
        "run A",
        "run B",
        "documented difference (printed inputs)",
    ]
    assert table["description"].tolist() == [r["description"] for r in out]
    assert table["printed"].tolist() == [r["printed"] for r in out]
    assert table["run B"].tolist() == [
        round_printed(values[r["key"]] + 1.0, decimals_of(r["printed"])) for r in out
    ]
    assert table["documented difference (printed inputs)"].tolist() == [r["reason"] for r in out]
    assert table.set_index("row").loc["d", "documented difference (printed inputs)"] != ""


def test_sheet_values_write_a_negative_zero_as_zero():
    """A row whose value is -0.0 (e.g. a braking impulse of an unbraked contact) reads 0.0."""
    import math
    from types import SimpleNamespace

    import numpy as np

    from pedthrow.paper.sheet import EXTRA_ROWS

    result = SimpleNamespace(**{r.key: 1.5 for r in (*OUTPUT_ROWS, *EXTRA_ROWS)})
    result.braking_impulse = -0.0
    result.rest_gap = np.float64(-0.0)
    values = sheet_values(result)
    assert math.copysign(1.0, values["braking_impulse"]) == 1.0
    assert math.copysign(1.0, values["rest_gap"]) == 1.0
    assert values["launch_speed"] == 1.5 and list(values) == [
        r.key for r in (*OUTPUT_ROWS, *EXTRA_ROWS)
    ]
