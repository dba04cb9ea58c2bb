"""The last benchmark measurement is shown in the README and in the book's benchmarks page:
both show the block `make bench-readme` wrote, the same in each (a stale copy turns this red)."""

from __future__ import annotations

import importlib.util

from pedthrow.paths import ROOT

spec = importlib.util.spec_from_file_location("bench", ROOT / "benchmarks/bench.py")


def _block(path, begin, end):
    text = path.read_text(encoding="utf-8")
    assert text.count(begin) == 1 and text.count(end) == 1, path
    return text.split(begin, 1)[1].split(end, 1)[0]


def test_the_readme_and_the_book_show_the_same_benchmark_block():
    bench = importlib.util.module_from_spec(spec)
    spec.loader.exec_module(bench)
    assert [p.relative_to(ROOT).as_posix() for p in bench.BLOCK_PAGES] == [
        "README.md",
        "docs/benchmarks.md",
    ]
    readme, book = (_block(p, bench.BEGIN, bench.END) for p in bench.BLOCK_PAGES)
    assert "Measured by `make bench`" in readme
    assert book == readme
