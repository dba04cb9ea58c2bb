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


def test_the_build_benchmark_keeps_the_least_of_alternating_runs(monkeypatch):
    bench = importlib.util.module_from_spec(spec)
    spec.loader.exec_module(bench)
    order, builds, floors = [], iter([30.0, 24.0, 26.0]), iter([15.0, 19.0, 16.0])
    monkeypatch.setattr(bench, "_step", lambda *a, **k: None)
    monkeypatch.setattr(bench, "_time_make_all", lambda env: order.append("all") or next(builds))
    monkeypatch.setattr(bench, "_time_floor", lambda n: order.append("floor") or next(floors))
    r = bench.bench_build(rounds=3)
    assert order == ["all", "floor"] * 3
    assert (r["make_all_s"], r["empty_s"]) == (24.0, 15.0)
    assert r["make_all_runs"] == [30.0, 24.0, 26.0] and r["empty_runs"] == [15.0, 19.0, 16.0]
    assert r["notebooks"] == len(list((ROOT / "notebooks").glob("[0-9][0-9]_*.py")))
    assert bench.BUILD_ROUNDS == 2
