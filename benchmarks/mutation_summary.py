"""Kill rate of a mutmut run, per module and per function, from ``mutmut results --all true``.

Usage (``make mutate`` runs it)::

    .venv/bin/mutmut results --all true | python benchmarks/mutation_summary.py [--functions]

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


def summarise(lines):
    """``(by module, by function)``: Counters of status per module and per function."""
    modules: dict[str, Counter] = defaultdict(Counter)
    functions: dict[str, Counter] = defaultdict(Counter)
    for line in lines:
        m = LINE.match(line)
        if not m:
            continue
        name, status = m["name"], m["status"]
        module = name.split(".x_")[0].split(".xǁ")[0]
        modules[module][status] += 1
        functions[name][status] += 1
    return modules, functions


def rate(c: Counter) -> str:
    tried = c["killed"] + c["survived"]
    return f"{100.0 * c['killed'] / tried:.1f} %" if tried else "n/a"


def main(argv=None) -> int:
    argv = sys.argv[1:] if argv is None else argv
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
