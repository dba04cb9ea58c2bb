"""A seeded random sample of mutmut's mutants per module, and its kill rate per module with a
95 % binomial (Clopper-Pearson) interval: ``make mutate-sample``.

A full mutation run of the whole package takes hours on 2 cores; a sample of N mutants per
module (all of a module's mutants when it has fewer) estimates each module's kill rate, with
its uncertainty stated, in a fraction of that time. The sample depends only on the seed and
on the code (mutmut names every mutant ``<module>.x_<function>__mutmut_<n>``), so a rerun at
the same commit draws the same mutants.

Steps (the Makefile runs them in order)::

    python benchmarks/mutate_sample.py generate            # mutants/ and their names
    python benchmarks/mutate_sample.py draw --per-module 40 --seed 0 > build/mutate_sample.txt
    mutmut run --max-children 2 $(cat build/mutate_sample.txt)
    mutmut results --all true > build/mutate_sample_results.txt
    python benchmarks/mutate_sample.py summary build/mutate_sample.txt \
        build/mutate_sample_results.txt > build/mutate_sample.md

The kill rate is ``killed / (killed + survived)``; "no tests" (no test of the selection
reaches the mutant) counts as survived here, since a mutant no test reaches is a behaviour
change nothing guards; timeouts count as killed (the mutant changed behaviour enough to hang),
unless a re-run in a fresh interpreter shows the tests pass (``--alive``: a child of mutmut's
fork server can deadlock on a lock held at the fork, and the wall-clock limit then stops it
without the mutant being to blame), and "not checked" (the run was stopped) is reported and
left out.
"""

from __future__ import annotations

import argparse
import json
import random
import re
import sys
from collections import defaultdict
from pathlib import Path

NAME = re.compile(r"^(?P<module>[\w.]+?)\.x[_ǁ].*__mutmut_\d+$")
LINE = re.compile(r"^\s*(?P<name>\S+__mutmut_\d+):\s*(?P<status>.+?)\s*$")
KILLED = {"killed", "timeout", "segfault", "caught by type check"}
SURVIVED = {"survived", "no tests"}
EQUIVALENT = re.compile(r"^\s*[-*]\s+`(?P<name>\S+__mutmut_\d+)`\s*[:—–-]\s*(?P<reason>.+)$")


def module_of(name: str) -> str:
    m = NAME.match(name)
    if not m:
        raise ValueError(f"not a mutmut mutant name: {name!r}")
    return m["module"]


def generate() -> list[str]:
    """Create ``mutants/`` as ``mutmut run`` does, without running a test; return every name."""
    import contextlib

    from mutmut.__main__ import create_mutants
    from mutmut.utils.file_utils import copy_also_copy_files, copy_src_dir, setup_source_paths

    Path("mutants").mkdir(exist_ok=True)
    with contextlib.redirect_stdout(sys.stderr):  # mutmut's progress lines are not names
        copy_src_dir()
        copy_also_copy_files()
        setup_source_paths()
        create_mutants(2)
    return names()


def names() -> list[str]:
    out = []
    for meta in sorted(Path("mutants").rglob("*.py.meta")):
        out.extend(json.loads(meta.read_text(encoding="utf-8"))["exit_code_by_key"])
    return sorted(out)


def draw(all_names: list[str], per_module: int, seed: int) -> list[str]:
    """``per_module`` mutants of each module (all of them when it has fewer), seeded.

    Each module's mutants are shuffled by their own generator, seeded with the seed and the
    module's name, and the first ``per_module`` are taken: a larger sample of the same seed
    contains the smaller one (``make mutate-sample-extend`` adds only the difference), and a
    module added or removed leaves the other modules' samples as they were.
    """
    by_module: dict[str, list[str]] = defaultdict(list)
    for n in sorted(all_names):
        by_module[module_of(n)].append(n)
    out = []
    for module in sorted(by_module):
        pool = list(by_module[module])
        random.Random(f"{seed}:{module}").shuffle(pool)
        out.extend(sorted(pool[:per_module]))
    return out


def undecided(sample: list[str], results: dict[str, str]) -> list[str]:
    """The mutants of the sample without a verdict yet (not run, or the run was stopped)."""
    return [n for n in sample if results.get(n, "not checked") == "not checked"]


def survivors(sample: list[str], results: dict[str, str]) -> list[str]:
    """The mutants of the sample that survived or that no test reached."""
    return [n for n in sample if results.get(n) in SURVIVED]


def read_equivalent(path: str | None) -> dict[str, str]:
    """``{mutant: reason}`` from the list of equivalent mutants (lines ``- `NAME`: reason``)."""
    if not path or not Path(path).exists():
        return {}
    out = {}
    for line in Path(path).read_text(encoding="utf-8").splitlines():
        m = EQUIVALENT.match(line)
        if m:
            out[m["name"]] = m["reason"]
    return out


def interval(k: int, n: int) -> tuple[float, float]:
    """Clopper-Pearson 95 % interval of a proportion k/n (scipy)."""
    from scipy.stats import binomtest

    ci = binomtest(k, n).proportion_ci(confidence_level=0.95, method="exact")
    return float(ci.low), float(ci.high)


def summary(
    sample: list[str],
    results: dict[str, str],
    equivalent: dict[str, str] | None = None,
    before: dict[str, str] | None = None,
) -> str:
    """The kill rate per module and overall, with Clopper-Pearson 95 % intervals, as Markdown.

    ``equivalent``: survivors classified as unable to change behaviour; they are counted
    apart, never as killed: the first rate counts them as survivors, the second leaves them
    out of the denominator. ``before``: the first run's verdicts, shown as its kill rate.
    """
    equivalent = equivalent or {}
    keys = ("killed", "survived", "equivalent", "not checked", "killed before", "decided before")
    rows = defaultdict(lambda: dict.fromkeys(keys, 0))
    for n in sample:
        status = results.get(n, "not checked")
        key = "killed" if status in KILLED else "survived" if status in SURVIVED else "not checked"
        if key == "survived" and n in equivalent:
            key = "equivalent"
        r = rows[module_of(n)]
        r[key] += 1
        if before is not None:
            b = before.get(n, "not checked")
            r["killed before"] += b in KILLED
            r["decided before"] += b in KILLED or b in SURVIVED

    def rate(k, n, digits=0):
        if not n:
            return "-", "-"
        lo, hi = interval(k, n)
        return f"{100 * k / n:.{digits}f} %", f"{100 * lo:.{digits}f}–{100 * hi:.{digits}f} %"

    head = "| module | sampled | killed | survived | equivalent | not run |"
    head += " kill rate | 95 % interval | kill rate, equivalent left out | 95 % interval |"
    sep = "|---|---:|---:|---:|---:|---:|---:|---|---:|---|"
    if before is not None:
        head += " first run | 95 % interval |"
        sep += "---:|---|"
    lines = [head, sep]
    tot = dict.fromkeys(keys, 0)
    for module in [*sorted(rows), "**all**"]:
        last = module == "**all**"
        r = tot if last else rows[module]
        if not last:
            for k in keys:
                tot[k] += r[k]
        k, s, e, nc = r["killed"], r["survived"], r["equivalent"], r["not checked"]
        d = 1 if last else 0
        cells = [*rate(k, k + s + e, d), *rate(k, k + s, d)]
        if before is not None:
            cells += rate(r["killed before"], r["decided before"], d)
        name = module if last else f"`{module}`"
        lines.append(
            f"| {name} | {k + s + e + nc} | {k} | {s} | {e} | {nc} | " + " | ".join(cells) + " |"
        )
    return "\n".join(lines) + "\n"


def read_results(path: str) -> dict[str, str]:
    out = {}
    for line in Path(path).read_text(encoding="utf-8").splitlines():
        m = LINE.match(line)
        if m:
            out[m["name"]] = m["status"]
    return out


def main(argv=None) -> int:
    p = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    sub = p.add_subparsers(dest="command", required=True)
    sub.add_parser("generate", help="create mutants/ and print every mutant's name")
    d = sub.add_parser("draw", help="print a seeded sample of the generated mutants")
    d.add_argument("--per-module", type=int, default=40)
    d.add_argument("--seed", type=int, default=0)
    for cmd, text in (
        ("undecided", "print the mutants of a sample without a verdict"),
        ("survivors", "print the mutants of a sample that survived or that no test reached"),
    ):
        c = sub.add_parser(cmd, help=text)
        c.add_argument("sample")
        c.add_argument("results")
    s = sub.add_parser("summary", help="kill rate per module of a sample, as Markdown")
    s.add_argument("sample")
    s.add_argument("results")
    s.add_argument("--equivalent", help="list of equivalent mutants (lines - `NAME`: reason)")
    s.add_argument("--before", help="the first run's results, shown beside the final ones")
    s.add_argument(
        "--recheck",
        help="mutants mutmut left alive that a test kills when re-run in a fresh interpreter "
        "(lines - `NAME`: test, reason); counted as killed, the first run shown beside",
    )
    s.add_argument(
        "--alive",
        help="mutants mutmut stopped as timeouts that pass every test of their selection when "
        "re-run in a fresh interpreter (a child deadlocked after mutmut's fork, not slowed by "
        "the mutant; lines - `NAME`: tests, reason); counted as survived, the first run beside",
    )
    a = p.parse_args(argv)
    if a.command == "generate":
        print("\n".join(generate()))
    elif a.command == "draw":
        print("\n".join(draw(names(), a.per_module, a.seed)))
    else:
        sample = Path(a.sample).read_text(encoding="utf-8").split()
        results = read_results(a.results)
        if a.command == "undecided":
            print("\n".join(undecided(sample, results)))
        elif a.command == "survivors":
            print("\n".join(survivors(sample, results)))
        else:
            before = read_results(a.before) if a.before else None
            if a.recheck:
                before = dict(results) if before is None else before
                results.update(dict.fromkeys(read_equivalent(a.recheck), "killed"))
            if a.alive:
                before = dict(results) if before is None else before
                results.update(dict.fromkeys(read_equivalent(a.alive), "survived"))
            sys.stdout.write(summary(sample, results, read_equivalent(a.equivalent), before))
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
