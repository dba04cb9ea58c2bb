"""make report: every executed notebook as HTML with its figures embedded, and an index."""

from html.parser import HTMLParser

import nbformat
import pytest

from pedthrow.build import report
from pedthrow.paths import NOTEBOOKS


class Links(HTMLParser):
    def __init__(self):
        super().__init__()
        self.hrefs, self.imgs = [], []

    def handle_starttag(self, tag, attrs):
        a = dict(attrs)
        if tag == "a" and "href" in a:
            self.hrefs.append(a["href"])
        if tag == "img" and "src" in a:
            self.imgs.append(a["src"])


@pytest.fixture(scope="module")
def built(tmp_path_factory):
    out = tmp_path_factory.mktemp("report")
    report(out)
    return out


NOTEBOOK_FILES = sorted(NOTEBOOKS.glob("[0-9][0-9]_*.ipynb"))


@pytest.mark.parametrize("ipynb", NOTEBOOK_FILES, ids=lambda p: p.stem)
def test_each_notebook_page_exists_with_its_images_embedded(built, ipynb):
    page = built / f"{ipynb.stem}.html"
    assert page.exists()
    parser = Links()
    parser.feed(page.read_text(encoding="utf-8"))
    nb = nbformat.read(ipynb, as_version=4)
    images = sum(
        "image/png" in o.get("data", {})
        for c in nb.cells
        if c.cell_type == "code"
        for o in c.outputs
    )
    embedded = [s for s in parser.imgs if s.startswith("data:image/png;base64,")]
    assert len(embedded) >= images
    assert all(s.startswith("data:") for s in parser.imgs)  # nothing to fetch
    html = page.read_text(encoding="utf-8")
    assert "mathjax/MathJax.js" in html and (built / "mathjax" / "MathJax.js").exists()
    assert "libs/mathjax" not in html  # MathJax is local: the equations render offline


def test_index_links_every_notebook_in_order_and_shows_figures(built):
    parser = Links()
    text = (built / "index.html").read_text(encoding="utf-8")
    parser.feed(text)
    pages = [h for h in parser.hrefs if h.endswith(".html")]
    expected = [f"{p.stem}.html" for p in NOTEBOOK_FILES]
    assert [p for p in pages if p in expected][: len(expected)] == expected
    assert parser.imgs and all((built / src).exists() for src in parser.imgs)
    assert "Reproduction status" in text and "<table>" in text
    assert "make all" in text
