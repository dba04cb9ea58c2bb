"""``pedthrow case``: run one case and print the Appendix-style sheet."""

from __future__ import annotations

import json

from ..sheet import sheet_values
from ..throw import throw
from .common import add_case_options, input_values, print_sheet, resolve_case
from .scene import (
    NOT_COVERED_HELP,
    add_scene_options,
    apply_scene,
    case_checks,
    prepare_scene,
)


def register(sub) -> None:
    p = sub.add_parser(
        "case",
        help="run one case and print the Appendix-style sheet",
        description="Run one case and print the Appendix-style sheet. " + NOT_COVERED_HELP,
    )
    add_case_options(p)
    add_scene_options(p)
    p.set_defaults(func=run)


def run(args) -> int:
    prepare_scene(args)
    kw = apply_scene(args, resolve_case(args))
    result = throw(**kw)
    checks = case_checks(args, kw, critical_impulse_ratio=float(result.critical_impulse_ratio))
    if args.json:
        out = sheet_values(result)
        out["inputs"] = input_values(kw)
        out.update(checks)
        print(json.dumps(out, indent=2))
    else:
        print_sheet(kw, result)
    return 0
