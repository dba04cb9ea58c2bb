"""A JSON result that is not a finite number (NaN or infinity, not valid JSON) is never
printed: the command says so in one line on stderr and exits with status 2."""

import math

import pytest

from pedthrow.cli import main
from pedthrow.cli.common import UsageError, dump_json

MESSAGE = "pedthrow: error: a result is not a finite number for these inputs"


@pytest.mark.parametrize("bad", [math.nan, math.inf, -math.inf])
def test_dump_json_refuses_a_result_that_is_not_finite_in_one_line(bad):
    with pytest.raises(UsageError) as exc:
        dump_json({"throw_distance": 12.5, "nested": [1.0, bad]})
    assert str(exc.value) == MESSAGE


def test_dump_json_prints_finite_results_indented():
    assert dump_json({"a": 1.5, "b": [None, "x"]}) == (
        '{\n  "a": 1.5,\n  "b": [\n    null,\n    "x"\n  ]\n}'
    )


def test_a_command_whose_json_result_is_nan_prints_nothing_and_says_why(capsys, monkeypatch):
    import pedthrow.cli.case as case

    monkeypatch.setattr(case, "sheet_values", lambda result: {"throw_distance": math.nan})
    assert main(["case", "--sheet", "A", "--json"]) == 2
    out, err = capsys.readouterr()
    assert out == ""
    assert err.splitlines()[-1] == MESSAGE  # after the case's own warnings
