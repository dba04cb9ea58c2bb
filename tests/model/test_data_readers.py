"""pedthrow.data: the readers of data/ and the printed-number helpers, as a caller sees them.

(The contents of the data files are checked in tests/paper/test_data.py.)
"""

import locale

import numpy as np
import pytest

from pedthrow import data
from pedthrow.data import (
    PresetError,
    decimals_of,
    pedestrian,
    read_csv,
    round_printed,
    truncate_printed,
    vehicle,
)


def test_read_csv_skips_provenance_lines_and_reads_utf8_whatever_the_locale(tmp_path):
    path = tmp_path / "table.csv"
    path.write_bytes('# source: Brach 2016, μ and θ\nname,μ\nSUV,"0,5"\n'.encode())
    old = locale.setlocale(locale.LC_CTYPE)
    locale.setlocale(locale.LC_CTYPE, "C")  # an ASCII locale: the file is still UTF-8
    try:
        rows = read_csv(path)
    finally:
        locale.setlocale(locale.LC_CTYPE, old)
    assert rows == [{"name": "SUV", "μ": "0,5"}]


def test_an_empty_cell_is_none_and_a_number_is_a_float():
    assert data._number("  ") is None and data._number("") is None
    assert data._number(" 75.70 ") == 75.7 and isinstance(data._number("1"), float)
    assert pedestrian("male95").get("mass_kg") is None
    assert pedestrian("male50").get("mass_kg") == 75.7


def test_the_presets_are_read_from_their_own_files():
    assert list(data.vehicles()) == [row["name"] for row in read_csv(data.DATA / "vehicles.csv")]
    assert list(data.pedestrians()) == [
        row["name"] for row in read_csv(data.DATA / "pedestrians.csv")
    ]


def test_an_unknown_vehicle_lists_the_usable_presets_and_the_named_ones():
    with pytest.raises(PresetError) as exc:
        vehicle("bus")
    assert str(exc.value) == (
        "unknown vehicle 'bus'; presets with values: SUV, SUV-text, OneBox, average "
        "(compact, sedan, van, sports-car: named in the paper, no values printed)"
    )


def test_an_unknown_pedestrian_lists_the_usable_presets_and_the_named_ones():
    with pytest.raises(PresetError) as exc:
        pedestrian("giant")
    assert str(exc.value) == (
        "unknown pedestrian 'giant'; presets with values: male50, male50-text, child6 "
        "(male95, female5: named in the paper, no values printed)"
    )


def test_a_lookup_without_named_only_presets_says_nothing_of_them():
    table = {"A": data.Preset("A", "", {"m": 1.0}, "s")}
    with pytest.raises(PresetError) as exc:
        data._lookup("thing", table, 7)
    assert str(exc.value) == "unknown thing 7; presets with values: A"


def test_a_preset_is_found_whatever_the_case():
    assert vehicle("onebox") is vehicle("OneBox") and pedestrian("CHILD6").name == "child6"


@pytest.mark.parametrize(
    ("printed", "decimals"), [("12.40", 2), (" 3.5 ", 1), ("7", 0), ("-0.125", 3), ("", 0)]
)
def test_decimals_of_counts_the_printed_decimals(printed, decimals):
    assert decimals_of(printed) == decimals


@pytest.mark.parametrize(
    ("value", "decimals", "text"),
    [
        (2.345, 2, "2.35"),  # half away from zero from the shortest repr, not half-even
        (2.5, 0, "3"),
        (-2.5, 0, "-3"),
        (0.125, 2, "0.13"),
        (-0.001, 2, "0.00"),  # negative zero prints without its sign
        (-0.0, 1, "0.0"),
        (12.4, 2, "12.40"),
        (1234.5678, -2, "1.2E+3"),
        (1e300, 1, "1" + "0" * 300 + ".0"),
        (1e300, 15, "1" + "0" * 300 + "." + "0" * 15),  # every digit kept at many decimals
        (1.7976931348623157e308, 11, "17976931348623157" + "0" * 292 + "." + "0" * 11),
    ],
)
def test_round_printed_rounds_half_away_from_zero(value, decimals, text):
    assert round_printed(value, decimals) == text


@pytest.mark.parametrize(
    ("value", "decimals", "text"),
    [
        (0.1759, 3, "0.175"),
        (-0.1759, 3, "-0.175"),
        (2.999, 0, "2"),
        (-0.0004, 3, "0.000"),  # negative zero prints without its sign
        (-0.0, 2, "0.00"),
        (7.0, 2, "7.00"),
        (1e30, 2, "1" + "0" * 30 + ".00"),  # past decimal's default 28 digits
        (-1.7976931348623157e308, 3, "-17976931348623157" + "0" * 292 + ".000"),
    ],
)
def test_truncate_printed_cuts_toward_zero(value, decimals, text):
    assert truncate_printed(value, decimals) == text


def test_read_csv_keeps_a_quoted_cell_s_line_break_as_written(tmp_path):
    """The file is opened with newline="" (as the csv module asks): a line break inside a
    quoted cell comes back exactly as written, CRLF included, and CRLF row ends are read."""
    path = tmp_path / "table.csv"
    path.write_bytes(b'# provenance\r\nname,note\r\nA,"two\r\nlines"\r\nB,x\r\n')
    assert read_csv(path) == [{"name": "A", "note": "two\r\nlines"}, {"name": "B", "note": "x"}]


def test_sheet_reads_the_published_spreadsheet_of_that_name():
    rows = data.sheet("appendix_b")
    assert rows == read_csv(data.PUBLISHED / "appendix_b.csv") and rows


def test_a_preset_file_is_read_into_presets_with_their_values_and_source(tmp_path, monkeypatch):
    (tmp_path / "kinds.csv").write_text(
        "# provenance\nname,description,mass_kg,height_m,source\n"
        "Big,a big one, 1500 ,,Brach 2016\nNamed,only named,,,Brach 2016 text\n",
        encoding="utf-8",
    )
    monkeypatch.setattr(data, "DATA", tmp_path)
    got = data._presets("kinds.csv")
    assert list(got) == ["Big", "Named"]
    big = got["Big"]
    assert (big.name, big.description, big.source) == ("Big", "a big one", "Brach 2016")
    assert big.values == {"mass_kg": 1500.0, "height_m": None}
    assert big.provided == {"mass_kg": 1500.0} and big.has_values
    assert got["Named"].provided == {} and not got["Named"].has_values


def test_preset_names_that_differ_only_in_case_are_refused(tmp_path, monkeypatch):
    (tmp_path / "twins.csv").write_text(
        "name,description,mass_kg,source\nSUV,a,1,s\nsuv,b,2,s\n", encoding="utf-8"
    )
    monkeypatch.setattr(data, "DATA", tmp_path)
    with pytest.raises(ValueError) as exc:
        data._presets("twins.csv")
    assert str(exc.value) == "twins.csv: preset names differ only in case: ['SUV', 'suv']"


def test_truncate_printed_keeps_every_digit_of_the_largest_floats_and_many_decimals():
    """Enough decimal precision for any finite float at any number of decimals (the context
    grows with the decimals asked for)."""
    assert truncate_printed(1e308, 11) == "1" + "0" * 308 + "." + "0" * 11
    assert truncate_printed(-1.7976931348623157e308, 2) == "-17976931348623157" + "0" * 292 + ".00"
    assert truncate_printed(0.5, 200) == "0.5" + "0" * 199


def test_round_significant_each_rounds_each_value_to_its_own_or_a_given_scale():
    from pedthrow.data import round_significant_each

    got = round_significant_each([5.6090923719, -0.072087328, 0.0, float("nan"), -1e-300], 6)
    # floats within a unit in the last place of the rounded values: printed, they are them
    assert [f"{v:.10g}" for v in got[:3]] == ["5.60909", "-0.0720873", "0"] and np.isnan(got[3])
    assert got[4] == -1e-300  # its own scale: 6 digits of itself
    # a residual to 6 digits of the value it is the residual of: round-off is 0, never -0.0
    res = round_significant_each([-4.8e-12, 1.3925841952, 2.0], 6, scale=[7.09, 10.27, 0.0])
    assert [f"{v:.10g}" for v in res] == ["0", "1.3926", "2"] and str(res[0]) == "0.0"
    # a zero kept as it is loses its sign too (it has no scale to round to)
    assert str(round_significant_each([-0.0], 6)[0]) == "0.0"
    assert str(round_significant_each([-0.0, 1.0], 6, scale=[0.0, 0.0])[0]) == "0.0"
    # a scale in float32 rounds as the same scale in float64 (its power of ten is a float64)
    assert round_significant_each([1.23456789], 3, scale=np.float32([1.0]))[0] == 1.23
    assert round_significant_each([0.123456], 3, scale=[np.float32(0.5)])[0] == 0.123


def test_signed_printed_writes_every_sign_but_a_zero_has_none():
    """The sensitivity chart's ρ labels: +0.71 and -0.67, but a ρ of -0.0045 is 0.00, not
    -0.00 (a signed zero moves with the last bits of the arithmetic)."""
    from pedthrow.data import signed_printed

    assert [signed_printed(v, 2) for v in (0.713902, -0.66911, -0.0044889, 0.004, 0.0)] == [
        "+0.71",
        "-0.67",
        "0.00",
        "0.00",
        "0.00",
    ]
    assert signed_printed(-0.005, 2) == "-0.01" and signed_printed(0.005, 2) == "+0.01"
