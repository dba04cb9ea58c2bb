"""benchmarks/mutate_sample.py: the seeded per-module sample and its kill-rate table."""

import importlib.util

import pytest

from pedthrow.paths import ROOT

spec = importlib.util.spec_from_file_location("mutate_sample", ROOT / "benchmarks/mutate_sample.py")
ms = importlib.util.module_from_spec(spec)
spec.loader.exec_module(ms)

NAMES = [f"pedthrow.model.impact.x_impact__mutmut_{i}" for i in range(1, 51)] + [
    f"pedthrow.cli.xǁParserǁerror__mutmut_{i}" for i in range(1, 4)
]


def test_module_of_plain_functions_and_methods():
    assert ms.module_of("pedthrow.analysis.fit.x_fit_throw__mutmut_12") == "pedthrow.analysis.fit"
    assert ms.module_of("pedthrow.cli.xǁParserǁerror__mutmut_3") == "pedthrow.cli"
    with pytest.raises(ValueError, match="not a mutmut mutant name"):
        ms.module_of("also copying data")


def test_the_draw_is_seeded_and_per_module():
    a = ms.draw(NAMES, 10, seed=0)
    assert a == ms.draw(list(reversed(NAMES)), 10, seed=0)
    assert a != ms.draw(NAMES, 10, seed=1)
    assert sum(n.startswith("pedthrow.model.impact.") for n in a) == 10
    assert sum(n.startswith("pedthrow.cli.") for n in a) == 3  # fewer than 10: all of them


def test_a_larger_sample_of_the_same_seed_contains_the_smaller():
    small, large = ms.draw(NAMES, 5, seed=0), ms.draw(NAMES, 20, seed=0)
    assert set(small) <= set(large)
    assert sum(n.startswith("pedthrow.model.impact.") for n in large) == 20
    # another module's mutants do not change this module's sample
    only_impact = [n for n in NAMES if n.startswith("pedthrow.model.impact.")]
    assert [n for n in small if n in only_impact] == ms.draw(only_impact, 5, seed=0)


def rows_of(table):
    return {
        r.split("|")[1].strip(): [c.strip() for c in r.split("|")[2:-1]]
        for r in table.splitlines()[2:]
    }


def test_the_summary_counts_and_its_interval():
    sample = NAMES[:10] + NAMES[-3:]
    results = {n: "killed" for n in NAMES[:8]}
    results.update({NAMES[8]: "survived", NAMES[9]: "no tests"})
    results.update({NAMES[-3]: "timeout", NAMES[-2]: "survived"})  # NAMES[-1] not run
    rows = rows_of(ms.summary(sample, results))
    impact = ["10", "8", "2", "0", "0", "80 %", "44–97 %", "80 %", "44–97 %"]
    assert rows["`pedthrow.model.impact`"] == impact
    assert rows["`pedthrow.cli`"][:6] == ["3", "1", "1", "0", "1", "50 %"]
    assert rows["**all**"][:6] == ["13", "9", "3", "0", "1", "75.0 %"]
    lo, hi = ms.interval(8, 10)
    assert (round(lo, 4), round(hi, 4)) == (0.4439, 0.9748)  # Clopper-Pearson, 95 %
    assert ms.undecided(sample, results) == [NAMES[-1]]
    assert ms.survivors(sample, results) == [NAMES[8], NAMES[9], NAMES[-2]]


def test_equivalent_mutants_are_never_counted_as_killed(tmp_path):
    sample = NAMES[:10]
    results = {n: "killed" for n in NAMES[:8]}
    results.update({NAMES[8]: "survived", NAMES[9]: "survived"})
    listing = tmp_path / "equivalent.md"
    listing.write_text(f"# Equivalent\n\n- `{NAMES[9]}`: a default every caller overrides\n")
    eq = ms.read_equivalent(str(listing))
    assert eq == {NAMES[9]: "a default every caller overrides"}
    row = rows_of(ms.summary(sample, results, eq))["`pedthrow.model.impact`"]
    # 8 killed of 10 with the equivalent one counted as surviving; 8 of 9 with it left out
    assert row == ["10", "8", "1", "1", "0", "80 %", "44–97 %", "89 %", "52–100 %"]


def test_the_final_table_shows_the_first_run_beside_it():
    sample = NAMES[:10]
    first = {n: "killed" for n in NAMES[:6]} | {n: "survived" for n in NAMES[6:10]}
    final = {n: "killed" for n in NAMES[:9]} | {NAMES[9]: "survived"}
    row = rows_of(ms.summary(sample, final, before=first))["`pedthrow.model.impact`"]
    assert row[5] == "90 %" and row[9] == "60 %"


def _impact_row(tmp_path, results, option, listing):
    """The ``pedthrow.model.impact`` row of ``summary`` over NAMES[:10] with ``results`` and a
    list file (``option``: --recheck or --alive) holding ``listing``."""
    import contextlib
    import io

    files = {"listing.md": listing, "sample.txt": "\n".join(NAMES[:10])}
    files["results.txt"] = "".join(f"    {n}: {s}\n" for n, s in results.items())
    for name, text in files.items():
        (tmp_path / name).write_text(text)
    buf = io.StringIO()
    with contextlib.redirect_stdout(buf):
        argv = ["summary", str(tmp_path / "sample.txt"), str(tmp_path / "results.txt")]
        ms.main([*argv, option, str(tmp_path / "listing.md")])
    return rows_of(buf.getvalue())["`pedthrow.model.impact`"]


def test_rechecked_mutants_count_as_killed_with_mutmut_s_verdict_beside(tmp_path):
    results = {n: "killed" for n in NAMES[:8]} | {NAMES[8]: "survived", NAMES[9]: "survived"}
    listing = f"- `{NAMES[8]}`: tests/model/test_impact.py, a cached value\n"
    row = _impact_row(tmp_path, results, "--recheck", listing)
    assert row[:6] == ["10", "9", "1", "0", "0", "90 %"] and row[9] == "80 %"


def test_timeouts_that_pass_in_a_fresh_interpreter_count_as_survived(tmp_path):
    results = {n: "killed" for n in NAMES[:8]} | {NAMES[8]: "timeout", NAMES[9]: "timeout"}
    listing = f"- `{NAMES[9]}`: tests/model/test_impact.py pass, a deadlocked child\n"
    row = _impact_row(tmp_path, results, "--alive", listing)
    # 9 killed (one of them a timeout), 1 survived; mutmut's own verdict beside: 10 of 10
    assert row[:6] == ["10", "9", "1", "0", "0", "90 %"] and row[9] == "100 %"


def _documented_table(tmp_path, commit: str) -> str:
    """The summary of a committed sample: mutmut's verdicts, overlaid by the rechecks."""
    import gzip

    res = ROOT / "benchmarks/results"
    verdicts = tmp_path / f"results_{commit}.txt"
    verdicts.write_bytes(
        gzip.decompress((res / f"mutate_sample_results_{commit}.txt.gz").read_bytes())
    )
    sample = (res / f"mutate_sample_{commit}.txt").read_text(encoding="utf-8").split()
    results = ms.read_results(str(verdicts))
    before = dict(results)
    results.update(
        dict.fromkeys(ms.read_equivalent(str(res / f"mutation_recheck_{commit}.md")), "killed")
    )
    results.update(
        dict.fromkeys(ms.read_equivalent(str(res / f"mutation_alive_{commit}.md")), "survived")
    )
    equivalent = ms.read_equivalent(str(res / f"mutation_equivalent_{commit}.md"))
    table = ms.summary(sample, results, equivalent, before)
    assert (res / f"mutate_sample_{commit}_final.md").read_text(encoding="utf-8") == table
    assert table in (ROOT / "docs/mutation-testing.md").read_text(encoding="utf-8")
    return table


def _rates(table: str) -> dict[str, int]:
    """Each module's kill rate with the equivalent mutants left out, in per cent."""
    return {m: int(row[7][:-2]) for m, row in rows_of(table).items() if m != "**all**"}


def test_the_documented_seed_2_estimate_is_computed_from_the_committed_verdicts(tmp_path):
    """The seed-2 table in docs/mutation-testing.md is what the summary computes from the
    committed sample, mutmut's verdicts and the rechecks (not typed in by hand)."""
    total = rows_of(_documented_table(tmp_path, "ca5a941"))["**all**"]
    assert total[:6] == ["440", "397", "30", "13", "0", "90.2 %"]


def test_the_documented_seed_3_estimate_is_computed_from_the_committed_verdicts(tmp_path):
    """The seed-3 table in docs/mutation-testing.md is what the summary computes from the
    committed files; the four modules it found below 85 % with the equivalent left out."""
    table = _documented_table(tmp_path, "effc5f3")
    total = rows_of(table)["**all**"]
    assert total[:6] == ["870", "800", "44", "19", "7", "92.7 %"]
    below = [m for m, rate in _rates(table).items() if rate < 85]
    assert below == [
        "`pedthrow.analysis.runs`",
        "`pedthrow.cli.common`",
        "`pedthrow.multibody.grid`",
        "`pedthrow.present.casereport`",
    ]


def test_the_documented_seed_4_estimate_is_computed_from_the_committed_verdicts(tmp_path):
    """The seed-4 table in docs/mutation-testing.md is what the summary computes from the
    committed files; the one module it found below 85 % with the equivalent left out."""
    table = _documented_table(tmp_path, "4dfc710")
    total = rows_of(table)["**all**"]
    assert total[:6] == ["870", "822", "31", "17", "0", "94.5 %"]
    below = [m for m, rate in _rates(table).items() if rate < 85]
    assert below == ["`pedthrow.present.plotting`"]


def test_the_documented_seed_5_estimate_is_computed_from_the_committed_verdicts(tmp_path):
    """The latest estimate: the seed-5 table in docs/mutation-testing.md and the README's
    figures are what the summary computes from the committed files; no module below 85 %."""
    table = _documented_table(tmp_path, "6e13e7d")
    total = rows_of(table)["**all**"]
    assert total[:6] == ["870", "830", "29", "11", "0", "95.4 %"]
    readme = (ROOT / "README.md").read_text(encoding="utf-8")
    assert f"**{total[5]} killed (95 % interval {total[6]})**" in readme
    assert f"{total[7]} with the {total[3]}\nequivalent mutants" in readme
    assert f"mutmut's own verdicts: {total[9]}, {total[10]}" in readme
    rates = _rates(table)
    assert len(rates) == 44 and min(rates.values()) == 85
    at_the_line = [m.strip("`").removeprefix("pedthrow.") for m, r in rates.items() if r == 85]
    assert f"none of the 44 modules is below it; {len(at_the_line)} are at 85 %" in readme
    assert all(f"`{m}`" in readme for m in at_the_line)
