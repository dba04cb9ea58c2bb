"""Kill rate of a mutmut run, per module and per function, from ``mutmut results --all true``.

Usage (``make mutate`` runs it)::

    .venv/bin/mutmut results --all true | python benchmarks/mutation_summary.py [--functions]
    python benchmarks/mutation_summary.py [--functions] RUN1 RUN2 ...

With files (``mutmut results --all true`` saved, optionally gzipped), the runs are overlaid
in order: the mutants are those of the last file (today's code), and each takes its verdict
from the last run that decided it ("not checked" decides nothing). This is how a re-run of
the survivors (``make mutate-survivors``) is combined with the full run it re-examines.
``--void=PATTERN`` (repeatable, fnmatch on mutant names) drops the earlier runs' verdicts of
the functions whose code changed in between.

Reads lines ``<module>.x_<function>__mutmut_<n>: <status>`` and prints, per module, the
mutants in each status and the kill rate ``killed / (killed + survived)``: mutants with no
test that reaches them ("no tests") and mutants not yet run ("not checked") are counted and
shown, never silently folded into either side. ``--functions`` adds one line per function
with survivors, most survivors first.
"""

from __future__ import annotations

import re
import sys
from collections import Counter, defaultdict

LINE = re.compile(r"^\s*(?P<name>[\w.ǁ]+)__mutmut_\d+:\s*(?P<status>.+?)\s*$")


def verdicts(lines) -> dict[str, str]:
    """``{mutant: status}`` from the lines of ``mutmut results --all true``."""
    out = {}
    for line in lines:
        m = LINE.match(line)
        if m:
            out[line.split(":")[0].strip()] = m["status"]
    return out


def overlay(runs: list[dict[str, str]], void=()) -> dict[str, str]:
    """The mutants of the last run, each with the last decided verdict over ``runs``.

    ``void``: patterns (fnmatch) of mutants whose verdicts in the earlier runs do not count,
    those of functions whose code changed between the runs (mutmut numbers a function's
    mutants in order, so a changed function's numbers need not name the same mutation).
    """
    from fnmatch import fnmatch

    out = {}
    for name, status in runs[-1].items():
        out[name] = status
        earlier = runs[:-1] if not any(fnmatch(name, p) for p in void) else []
        for run in reversed([*earlier, runs[-1]]):
            if run.get(name, "not checked") != "not checked":
                out[name] = run[name]
                break
    return out


def _open(path):
    import gzip

    if str(path).endswith(".gz"):
        return gzip.open(path, "rt", encoding="utf-8")
    return open(path, encoding="utf-8")


def summarise(lines_or_verdicts):
    """``(by module, by function)``: Counters of status per module and per function."""
    modules: dict[str, Counter] = defaultdict(Counter)
    functions: dict[str, Counter] = defaultdict(Counter)
    v = lines_or_verdicts
    items = v.items() if isinstance(v, dict) else verdicts(v).items()
    for mutant, status in items:
        name = mutant.split("__mutmut_")[0]
        module = name.split(".x_")[0].split(".xǁ")[0]
        modules[module][status] += 1
        functions[name][status] += 1
    return modules, functions


def rate(c: Counter) -> str:
    tried = c["killed"] + c["survived"]
    return f"{100.0 * c['killed'] / tried:.1f} %" if tried else "n/a"


def main(argv=None) -> int:
    argv = sys.argv[1:] if argv is None else argv
    void = [a.split("=", 1)[1] for a in argv if a.startswith("--void=")]
    files = [a for a in argv if not a.startswith("--")]
    if files:
        runs = []
        for path in files:
            with _open(path) as fh:
                runs.append(verdicts(fh))
        modules, functions = summarise(overlay(runs, void))
    else:
        modules, functions = summarise(sys.stdin)
    if not modules:
        print("no mutmut results on standard input", file=sys.stderr)
        return 2
    statuses = sorted({s for c in modules.values() for s in c})
    head = ["module", *statuses, "kill rate (killed / (killed + survived))"]
    print(" | ".join(head))
    total = Counter()
    for module in sorted(modules):
        c = modules[module]
        total.update(c)
        print(" | ".join([module, *(str(c[s]) for s in statuses), rate(c)]))
    print(" | ".join(["all", *(str(total[s]) for s in statuses), rate(total)]))
    if "--functions" in argv:
        print()
        ranked = sorted(functions.items(), key=lambda kv: -kv[1]["survived"])
        for name, c in ranked:
            if c["survived"]:
                print(f"{c['survived']:5d} survived of {sum(c.values()):5d}  {name}")
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
