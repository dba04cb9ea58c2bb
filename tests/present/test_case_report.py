"""pedthrow report CASE.toml: a self-contained HTML file and an A4 PDF from one template,
byte-identical on rerun, that open in Chromium (issue 9 item 10, issue 18 item 8). The
tables are read back in test_case_report_tables.py."""

import base64
import io
import re
import shutil
import struct
import sys
import tomllib
from html.parser import HTMLParser
from pathlib import Path

import lxml.html
import pypdf
import pytest

from pedthrow.cli import build_parser, main
from pedthrow.cli.report import speed_argv
from pedthrow.paths import ROOT

EXAMPLES = sorted((ROOT / "examples").glob("*.toml"))
CHROMIUM = shutil.which("chromium") or "/usr/bin/chromium"


class Assets(HTMLParser):
    def __init__(self):
        super().__init__()
        self.refs = []

    def handle_starttag(self, tag, attrs):
        for k, v in attrs:
            if k in ("src", "href"):
                self.refs.append(v)


@pytest.fixture(scope="module")
def report(tmp_path_factory):
    tmp = tmp_path_factory.mktemp("case")
    case = tmp / "child.toml"
    text = (ROOT / "examples" / "onebox_child_appendix_b.toml").read_text(encoding="utf-8")
    case.write_text(re.sub(r"samples = \d+", "samples = 5000", text), encoding="utf-8")
    out = tmp / "out"
    assert main(["report", str(case), "--out", str(out)]) == 0
    first = {p.name: p.read_bytes() for p in out.iterdir()}
    assert main(["report", str(case), "--out", str(out)]) == 0
    second = {p.name: p.read_bytes() for p in out.iterdir()}
    return out, first, second


def test_examples_are_valid_speed_cases():
    assert {p.stem for p in EXAMPLES} >= {
        "onebox_child_appendix_b",
        "suv_male50_table1",
        "adult_wrap_average_vehicle",
    }
    for path in EXAMPLES:
        argv = speed_argv(tomllib.loads(path.read_text(encoding="utf-8")), path.name)
        args = build_parser().parse_args(argv)
        assert args.bounds and args.command == "speed"


def test_report_files_are_self_contained_and_reproducible(report):
    _, first, second = report
    assert set(first) == {"child.html", "child.pdf"}
    assert first == second  # byte-identical rerun
    html = first["child.html"].decode("utf-8")
    parser = Assets()
    parser.feed(html)
    assert parser.refs and all(r.startswith("data:image/png;base64,") for r in parser.refs)
    assert "<script" not in html
    text = " ".join(lxml.html.fromstring(html).text_content().split())
    for needle in (
        "1 Inputs and their sources",
        "preset OneBox (text, Appendix B)",
        "Projection: forward",
        "2 Projection type",
        "3 Impact speed: input-propagated percentiles",
        "not a confidence interval",
        "Monte Carlo SE",
        "4 Deterministic bounds over the input box",
        "5 Type I relations",
        "Toor–Araszewski",
        "projection (launch) speed",
        "6 Sensitivity",
        "Trajectory of sample",
        "the accepted sample nearest the median",
        "8 Warnings",
        "fender vault",
        "seed 1",
        "pedthrow report",
        "inputs digest (SHA-256)",
        "case file (SHA-256)",
    ):
        assert needle in text, needle
    pdf = first["child.pdf"]
    assert pdf.startswith(b"%PDF")
    meta = pypdf.PdfReader(io.BytesIO(pdf)).metadata
    assert meta["/CreationDate"] == _fixed_pdf_date()  # fixed: reruns are identical


def _png_chunk_types(data: bytes) -> list[bytes]:
    """The chunk types of a PNG file, in order."""
    assert data[:8] == b"\x89PNG\r\n\x1a\n"
    types, i = [], 8
    while i < len(data):
        (length,) = struct.unpack(">I", data[i : i + 4])
        types.append(data[i + 4 : i + 8])
        i += 12 + length
    return types


def test_embedded_pngs_carry_no_text_chunk():
    """A figure as the report embeds it (``data:image/png;base64,`` + casereport._png) is a
    PNG of image chunks only: no tEXt/iTXt/zTXt (matplotlib's "Software: Matplotlib version
    ..." is left out), so the report's bytes do not depend on the matplotlib version."""
    import matplotlib.figure

    from pedthrow.present.casereport import _png

    fig = matplotlib.figure.Figure(figsize=(1, 1))
    fig.add_subplot().plot([0, 1])
    png = base64.b64decode(_png(fig), validate=True)
    types = _png_chunk_types(png)
    assert types[:2] == [b"IHDR", b"pHYs"] and types[-1] == b"IEND"
    assert set(types[2:-1]) == {b"IDAT"}  # image data only, in one or more chunks
    assert b"Matplotlib" not in png


def test_bad_case_file_is_one_line(tmp_path, capsys):
    bad = tmp_path / "bad.toml"
    bad.write_text('title = "x"\n', encoding="utf-8")
    assert main(["report", str(bad)]) == 2
    err = capsys.readouterr().err
    assert "no [speed] table" in err and err.count("\n") == 1
    assert main(["report", str(tmp_path / "missing.toml")]) == 2
    assert capsys.readouterr().err.count("\n") == 1
    latin = tmp_path / "latin.toml"
    latin.write_bytes('title = "Stra\u00dfe"\n'.encode("latin-1"))
    assert main(["report", str(latin)]) == 2
    err = capsys.readouterr().err
    assert "latin.toml" in err and err.count("\n") == 1


@pytest.mark.skipif(not Path(CHROMIUM).exists(), reason="Debian chromium is not installed")
def test_report_opens_in_chromium(report):
    from playwright.sync_api import sync_playwright

    out, _, _ = report
    with sync_playwright() as pw:
        browser = pw.chromium.launch(executable_path=CHROMIUM, args=["--no-sandbox"])
        page = browser.new_page()
        page.goto((out / "child.html").as_uri())
        assert "OneBox" in page.title()
        widths = page.eval_on_selector_all("img", "els => els.map(e => e.naturalWidth)")
        assert len(widths) == 3 and all(w > 100 for w in widths)
        assert page.locator("h2", has_text="Warnings").count() == 1
        browser.close()


def test_missing_typesetting_extra_is_one_line(tmp_path, capsys, monkeypatch):
    monkeypatch.setitem(sys.modules, "xhtml2pdf", None)  # import raises ImportError
    case = EXAMPLES[0]
    assert main(["report", str(case), "--out", str(tmp_path)]) == 2
    err = capsys.readouterr().err
    assert "pip install 'pedthrow[report]'" in err and err.count("\n") == 1
    assert not any(tmp_path.iterdir())


def _fixed_pdf_date():
    """The PDF's fixed date: SOURCE_DATE_EPOCH where it is set (make sets 0), else reportlab's
    invariant date, 2000-01-01; either way the same on every rerun."""
    import os
    import time

    epoch = os.environ.get("SOURCE_DATE_EPOCH")
    if epoch is None:
        return "D:20000101000000+00'00'"
    return time.strftime("D:%Y%m%d%H%M%S+00'00'", time.gmtime(int(epoch)))
