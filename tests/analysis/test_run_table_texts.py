"""What a user of a run table reads: the refusals of a bad file in full, the figure-title
label of a table's source, each run's projection, and the CSV a table is written as."""

import io

import numpy as np
import pandas as pd
import pytest

from pedthrow.analysis import runs

HEADER = (
    "run_id,source_tool,vehicle,pedestrian,speed_kmh,launch_speed_m_per_s,launch_angle_deg,"
    "throw_distance_m"
)
REF_HEADER = HEADER.replace("source_tool,", "source_tool,source_reference,")


def _read(tmp_path, text, name="runs.csv"):
    path = tmp_path / name
    path.write_text(text, encoding="utf-8")
    return runs.read_runs(path)


def _refusal(fn):
    with pytest.raises(runs.RunTableError) as exc:
        fn()
    return str(exc.value)


@pytest.mark.parametrize(
    ("row", "what"),
    [
        (
            "r1,MADYMO,SUV,male50,40,10,20,15,x",
            "9 cells but the header has 8: 1 cell after column throw_distance_m, the first 'x' "
            "(a comma inside a cell that is not quoted?)",
        ),
        (
            '"r1",MADYMO,SUV,male50,40,10,20,15,"a, b"',
            "9 cells but the header has 8: 1 cell after column throw_distance_m, the first "
            "'a, b' (a comma inside a cell that is not quoted?)",
        ),
        (
            "r1,MADYMO,SUV,male50,40,10,20,15,,",
            "10 cells but the header has 8: 2 empty cells after column throw_distance_m (a "
            "trailing comma?)",
        ),
    ],
)
def test_a_row_with_surplus_cells_is_refused_naming_them(tmp_path, row, what):
    text = f"# a comment\n{HEADER}\n{row}\n"
    assert _refusal(lambda: _read(tmp_path, text)) == (
        f"runs.csv: row 1 (run_id 'r1') (line 3): {what}"
    )


def test_quoted_rows_keep_their_line_numbers_and_comments():
    text = f'# one\n{HEADER}\n"r,1",M,SUV,male50,40,10,20,15\n# two\n\n"r2",M,,,30,8,20,10\n'
    comments, header, rows, lines = runs.split_table(text, "t.csv")
    assert comments == ["# one", "# two"]
    assert header == HEADER.split(",")
    assert [r[0] for r in rows] == ["r,1", "r2"] and lines == [3, 6]


@pytest.mark.parametrize(
    ("data", "message"),
    [
        (
            b"a,b\n1,2\n\xe9,3\n",
            "x.csv: the file is not UTF-8 (byte 0xe9 on line 3; probably Latin-1 or "
            "Windows-1252); save it as CSV UTF-8",
        ),
        (
            b"\xff\xfea\x00",
            "x.csv: the file is UTF-16 (it starts with a UTF-16 byte-order mark); save it as "
            "CSV UTF-8",
        ),
        (b"a\x00b", "x.csv: the file is binary (it holds NUL bytes), not a CSV table"),
    ],
)
def test_a_file_that_is_not_utf8_text_is_refused_in_one_line(data, message):
    assert _refusal(lambda: runs.decode_table(data, "x.csv")) == message


def test_a_byte_order_mark_is_dropped():
    assert runs.decode_table(b"\xef\xbb\xbfa,b\n", "x.csv") == "a,b\n"


def test_an_unknown_preset_is_named_with_its_row_and_the_presets(tmp_path):
    table = _read(
        tmp_path, f"{HEADER}\nr0,M,SUV,male50,40,10,20,15\nr1,M,nocar,male50,40,10,20,15\n"
    )
    assert _refusal(lambda: runs.resolve(table)) == (
        "runs.csv: row 2 (run_id 'r1'), column vehicle: unknown preset 'nocar' (presets: "
        "OneBox, SUV, SUV-text, average, compact, sedan, sports-car, van)"
    )


def test_the_source_label_names_tools_one_reference_and_the_file(tmp_path):
    one = _read(tmp_path, f"{HEADER}\nr1,toolA,SUV,male50,40,10,20,15\n")
    assert runs.source_label(one) == "toolA, runs.csv"
    same = _read(
        tmp_path,
        f"{REF_HEADER}\nr1,toolA,Smith 2020,SUV,male50,40,10,20,15\n"
        "r2,toolA,Smith 2020,SUV,male50,30,8,20,10\n",
        "mine.csv",
    )
    assert runs.source_label(same) == "toolA, Smith 2020, mine.csv"
    two = _read(
        tmp_path,
        f"{REF_HEADER}\nr1,toolA,Smith 2020,SUV,male50,40,10,20,15\n"
        "r2,toolB,Jones,SUV,male50,30,8,20,10\n",
        "two.csv",
    )
    assert runs.source_label(two) == "toolA + toolB, two.csv"


def test_each_runs_projection_by_the_one_classifier():
    got = runs.projection_type([0.6, 1.0, 0.9, np.nan], [0.8, 0.8, np.nan, 0.8], [0.1] * 4)
    assert got.tolist() == ["forward", "wrap", "unknown", "unknown"]
    # a bonnet (γ >= 45°) makes h <= b a wrap; b broadcasts; no γ: the height rule alone
    assert runs.projection_type([0.6, 0.6], 0.8, [0.1, 1.2]).tolist() == ["forward", "wrap"]
    assert runs.projection_type(0.6, 0.8).tolist() == ["forward"]
    assert runs.projection_type([0.6], [0.8], [np.nan]).tolist() == ["forward"]


def test_a_table_is_written_as_csv_in_chunks_without_signed_zeros():
    df = pd.DataFrame(
        {
            "x": [1.23456789, -0.0, np.inf, np.nan, 2e-7],
            "n": np.array([1, 2, 3, 4, 5], dtype=np.int64),
            "t": ["a", None, "-1", "b,c", "@x"],
        }
    )
    buf = io.StringIO()
    runs.write_table_csv(df, buf, digits=3, chunk=2)
    assert buf.getvalue() == "x,n,t\n1.23,1,a\n0,2,\n,3,'-1\n,4,\"b,c\"\n2e-07,5,'@x\n"
    assert runs.table_csv(df) == ("x,n,t\n1.23456789,1,a\n0,2,\n,3,'-1\n,4,\"b,c\"\n2e-07,5,'@x\n")
    assert runs.table_csv(pd.DataFrame({"=a": [np.nan]})) == '\'=a\n""\n'


def test_the_schema_block_of_a_readme_is_rewritten_once(tmp_path):
    readme = tmp_path / "README.md"
    readme.write_text(f"# Data\n{runs.SCHEMA_BEGIN}\nold\n{runs.SCHEMA_END}\nafter\n", "utf-8")
    assert runs.update_readme(readme) is True
    assert readme.read_text(encoding="utf-8") == (
        f"# Data\n{runs.SCHEMA_BEGIN}\n{runs.schema_markdown()}{runs.SCHEMA_END}\nafter\n"
    )
    assert runs.update_readme(readme) is False
    assert runs.schema_markdown().splitlines()[:3] == [
        "| column | unit | required | allowed | meaning |",
        "|---|---|---|---|---|",
        "| `run_id` | - | yes | text | identifier of the run, unique in the table |",
    ]


def test_a_columns_range_is_open_or_closed_at_each_end():
    closed = runs.Column("x", "m", "float", "no", "d", 0.0, 1.0)
    opened = runs.Column("x", "m", "float", "no", "d", 0.0, 1.0, False, False)
    assert [closed.contains(v) for v in (0.0, 1.0, -1e-12, 1 + 1e-12)] == [True, True, False, False]
    assert [opened.contains(v) for v in (0.0, 1.0, 0.5)] == [False, False, True]
    assert (closed.allowed(), opened.allowed()) == ("[0, 1]", "(0, 1)")
    assert runs.Column("x", "m", "float", "no", "d").allowed() == "(-inf, inf)"
    assert runs.Column("k", "-", "str", "no", "d", choices=("a", "b")).allowed() == '"a" or "b"'


def test_the_readme_is_rewritten_in_utf8_whatever_the_locale(tmp_path):
    """Under an ASCII locale (LC_CTYPE=C) the README, with its μ and °, is still written
    as UTF-8, not in the locale's encoding."""
    import locale

    readme = tmp_path / "README.md"
    readme.write_text(f"# Data (μ, °)\n{runs.SCHEMA_BEGIN}\nold\n{runs.SCHEMA_END}\n", "utf-8")
    saved = locale.setlocale(locale.LC_CTYPE)
    try:
        locale.setlocale(locale.LC_CTYPE, "C")
        assert runs.update_readme(readme) is True
    finally:
        locale.setlocale(locale.LC_CTYPE, saved)
    assert readme.read_bytes().decode("utf-8") == (
        f"# Data (μ, °)\n{runs.SCHEMA_BEGIN}\n{runs.schema_markdown()}{runs.SCHEMA_END}\n"
    )


HEADER6 = "run_id,source_tool,speed_kmh,launch_speed_m_per_s,launch_angle_deg,throw_distance_m"


@pytest.mark.parametrize(
    "text, message",
    [
        (
            "run_id,source_tool,speed_kmh,speed_kmh,launch_speed_m_per_s,launch_angle_deg,"
            "throw_distance_m\nr1,madymo,40,40,10,5,20\n",
            "header: column 'speed_kmh' appears twice",
        ),
        (
            "run_id,source_tool,speed_kmh,launch_speed_m_per_s\nr1,madymo,40,10\n",
            "header: required columns 'launch_angle_deg', 'throw_distance_m' are missing",
        ),
        (
            f"{HEADER6}\nr1,madymo,40,10,5\n",
            "row 1 (run_id 'r1') (line 2): 5 cells but the header has 6: no cell for column "
            "throw_distance_m",
        ),
        (
            f"{HEADER6}\nr1,madymo,40,10\n",
            "row 1 (run_id 'r1') (line 2): 4 cells but the header has 6: no cell for column "
            "launch_angle_deg (nor for the 1 after it)",
        ),
    ],
    ids=["repeated column", "two required missing", "one cell short", "two cells short"],
)
def test_a_run_table_s_header_and_short_rows_are_refused_in_full(tmp_path, text, message):
    from pedthrow.analysis.runs import RunTableError, read_runs

    path = tmp_path / "runs.csv"
    path.write_text(text, encoding="utf-8")
    with pytest.raises(RunTableError) as exc:
        read_runs(path)
    assert str(exc.value) == f"{path.name}: {message}"


GOOD = "r1,MADYMO,SUV,male50,40,9.4,17.5,12.4"
ANGLE_HEADER = HEADER.replace("speed_kmh,", "speed_kmh,bonnet_angle_deg,bonnet_angle_from,")


@pytest.mark.parametrize(
    ("text", "message"),
    [
        (HEADER + "\n", "no data rows"),
        (
            f"{HEADER}\n{GOOD}\nr2,MADYMO,SUV,male50,40,9.4,17.5,1240\n",
            "row 2 (run_id 'r2'), column throw_distance_m: 1240 is outside the allowed range "
            "(0, 300] m (check the unit)",
        ),
        (
            f"{HEADER}\nr1,MADYMO,SUV,male50,nan,9.4,17.5,12.4\n",
            "row 1 (run_id 'r1'), column speed_kmh: nan is outside the allowed range (0, 200] "
            "km/h (check the unit)",
        ),
        (
            f"{HEADER}\nr1,,SUV,male50,40,9.4,17.5,12.4\n",
            "row 1 (run_id 'r1'), column source_tool: a value is required",
        ),
        (
            f"{HEADER}\n{GOOD}\nr3,MADYMO,SUV,male50,30,9,17,12\nr1,MADYMO,SUV,male50,30,9,17,12\n",
            "row 3 (run_id 'r1'), column run_id: repeats row 1",
        ),
        (
            f"{ANGLE_HEADER}\nr1,MADYMO,SUV,male50,40,70,,9.4,17.5,12.4\n",
            "row 1 (run_id 'r1'), column bonnet_angle_from: required with bonnet_angle_deg "
            '("vertical" or "horizontal")',
        ),
        (
            f"{ANGLE_HEADER}\nr1,MADYMO,SUV,male50,40,70,up,9.4,17.5,12.4\n",
            "row 1 (run_id 'r1'), column bonnet_angle_from: 'up' is not \"vertical\" or "
            '"horizontal"',
        ),
        (
            "run_id,source_tool,speed_mph,colour,launch_speed_m_per_s,launch_angle_deg,"
            "throw_distance_m\n",
            "header: unknown columns 'speed_mph' (did you mean 'speed_kmh' (km/h)?), 'colour'; "
            "the columns and their units are listed in data/README.md",
        ),
    ],
    ids=[
        "no rows",
        "out of range",
        "nan",
        "empty required",
        "repeated run_id",
        "angle without side",
        "unknown side",
        "two unknown columns",
    ],
)
def test_each_column_check_refuses_in_full(tmp_path, text, message):
    assert _refusal(lambda: _read(tmp_path, text)) == f"runs.csv: {message}"


def test_a_run_table_that_cannot_be_read_is_named_with_the_reason(tmp_path):
    missing = tmp_path / "none.csv"
    assert _refusal(lambda: runs.read_runs(missing)) == (
        f"{missing}: cannot read the run table (No such file or directory)"
    )


def test_update_readme_by_default_rewrites_the_data_folders_readme(tmp_path, monkeypatch):
    monkeypatch.setattr("pedthrow.paths.DATA", tmp_path)
    readme = tmp_path / "README.md"
    readme.write_text(f"# Data\n{runs.SCHEMA_BEGIN}\nold\n{runs.SCHEMA_END}\n", "utf-8")
    assert runs.update_readme() is True
    assert readme.read_text(encoding="utf-8") == (
        f"# Data\n{runs.SCHEMA_BEGIN}\n{runs.schema_markdown()}{runs.SCHEMA_END}\n"
    )
    assert runs.update_readme() is False
