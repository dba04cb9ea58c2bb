"""``pedthrow case``: run one case and print the Appendix-style sheet."""

from __future__ import annotations

import json

from ..sheet import sheet_values
from ..throw import throw
from .common import add_case_options, input_values, print_sheet, resolve_case


def register(sub) -> None:
    p = sub.add_parser("case", help="run one case and print the Appendix-style sheet")
    add_case_options(p)
    p.set_defaults(func=run)


def run(args) -> int:
    kw = resolve_case(args)
    result = throw(**kw)
    if args.json:
        out = sheet_values(result)
        out["inputs"] = input_values(kw)
        print(json.dumps(out, indent=2))
    else:
        print_sheet(kw, result)
    return 0
