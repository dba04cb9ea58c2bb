"""The committed figures' texts (issue 17.1): no value shown as a signed zero."""

import re

import pytest

from pedthrow.paths import ROOT

PDFS = sorted((ROOT / "figures").glob("*.pdf"))
SIGNED_ZERO = re.compile(r"(?<![0-9.])[-−+]0(?:\.0+)?(?![0-9.])")


def test_the_pattern_finds_signed_zeros_and_nothing_else():
    found = SIGNED_ZERO.findall("ρ = -0.00, +0.0, −0 and 0.00; -0.01, +0.05, 10-0.5, x-0.001")
    assert found == ["-0.00", "+0.0", "−0"]


@pytest.mark.parametrize("pdf", PDFS, ids=[p.stem for p in PDFS])
def test_no_figure_shows_a_signed_zero(pdf):
    from pypdf import PdfReader

    text = " ".join(page.extract_text() for page in PdfReader(pdf).pages)
    assert SIGNED_ZERO.findall(text) == [], pdf.name
