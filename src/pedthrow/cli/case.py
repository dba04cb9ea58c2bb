"""``pedthrow case``: run one case and print the Appendix-style sheet."""

from __future__ import annotations

import json

from ..sheet import sheet_values
from ..throw import throw
from .common import (
    add_case_options,
    add_vehicle_convention_option,
    input_values,
    print_sheet,
    resolve_case,
)


def register(sub) -> None:
    p = sub.add_parser("case", help="run one case and print the Appendix-style sheet")
    add_case_options(p)
    add_vehicle_convention_option(p)
    p.set_defaults(func=run)


def run(args) -> int:
    kw = resolve_case(args)
    result = throw(**kw, vehicle_convention=args.vehicle_convention)
    if args.json:
        out = sheet_values(result)
        out["inputs"] = input_values(kw)
        out["vehicle_convention"] = args.vehicle_convention
        print(json.dumps(out, indent=2))
    else:
        print_sheet(kw, result)
        if args.vehicle_convention == "sheet":
            print(
                "  (vehicle rows v'c0, s2, sveh, tc1, tc, d under the sheet's convention, "
                "inferred from Appendix A; not momentum-consistent)"
            )
    return 0
