"""``pedthrow case``: run one case and print the Appendix-style sheet."""

from __future__ import annotations

import sys

from ..sheet import VEHICLE_DECEL_ROWS, sheet_values
from .common import (
    add_case_options,
    add_vehicle_convention_option,
    critical_warning,
    dump_json,
    input_values,
    print_sheet,
    resolve,
    run_case,
)


def register(sub) -> None:
    p = sub.add_parser("case", help="run one case and print the Appendix-style sheet")
    add_case_options(p)
    add_vehicle_convention_option(p)
    p.set_defaults(func=run)


def run(args) -> int:
    case = resolve(args)
    omit = () if case.has_vehicle_decel else VEHICLE_DECEL_ROWS
    result = run_case(case.model_kwargs(), omit, vehicle_convention=args.vehicle_convention)
    warnings = critical_warning(case.kw["impulse_ratio"], float(result.critical_impulse_ratio))
    notes = case.notes()
    if args.json:
        out = {k: (None if k in omit else v) for k, v in sheet_values(result).items()}
        out["inputs"] = input_values(case.kw)
        out["warnings"] = warnings
        out["notes"] = notes
        out["vehicle_convention"] = args.vehicle_convention
        text = dump_json(out)
    for w in warnings:
        print(f"pedthrow: warning: {w}", file=sys.stderr)
    if args.json:
        print(text)
    else:
        print_sheet(case.kw, result, sources=case.sources, omit=omit)
        for line in warnings:
            print(f"  warning: {line}")
        for line in notes:
            print(f"  note: {line}")
        if args.vehicle_convention == "sheet":
            print(
                "  (vehicle rows v'c0, s2, sveh, tc1, tc, d under the sheet's convention, "
                "inferred from Appendix A; not momentum-consistent)"
            )
    return 0
