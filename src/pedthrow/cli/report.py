"""``pedthrow report CASE.toml``: a case report (one self-contained HTML file and a PDF).

The case file holds a ``title`` and the options of ``pedthrow speed`` under ``[speed]`` (names
without the leading dashes, ``-`` or ``_`` between words; ``true`` for a flag). It is checked
like the command line: an unknown key or table is refused with the nearest valid name, no
abbreviation is accepted, and each value must be of its option's type. The report always
includes the bounds. Example files: ``examples/*.toml``.
"""

from __future__ import annotations

import difflib
import hashlib
import os
import tomllib
from pathlib import Path

from pedthrow.cli.common import UsageError
from pedthrow.files import SYMLINKS, OutputError, check_output

DEFAULT_OUT = "build/case-reports"
TOP_LEVEL = {"title": "the report's title (text)", "speed": "the table of pedthrow speed options"}
# options of pedthrow speed that do not belong in a case file
NOT_IN_CASE = {
    "help": "help is not a key: the options are listed by pedthrow speed --help",
    "json": "json is not a key: the report is HTML and PDF",
}


def register(sub) -> None:
    p = sub.add_parser(
        "report",
        help="case report from a case file: one self-contained HTML file and a PDF",
        description=__doc__.splitlines()[0].replace("``", ""),  # no reST markup in --help
    )
    p.add_argument("case", type=Path, metavar="CASE.toml", help="case file (see examples/)")
    p.add_argument(
        "--out",
        type=Path,
        default=None,
        metavar="DIR",
        help=f"output folder (default {DEFAULT_OUT}/ in the current folder; created if "
        "missing); NAME.html and NAME.pdf in it are replaced whole if they are regular files, "
        f"refused if they are folders, devices or FIFOs; a symbolic link is {SYMLINKS}",
    )
    p.set_defaults(func=run)


def _speed_actions() -> dict:
    """``{key: argparse action}`` of ``pedthrow speed``'s options, keys without dashes."""
    from pedthrow.cli import build_parser

    parser = build_parser()
    sub = next(a for a in parser._actions if a.dest == "command")  # the subcommands
    speed = sub.choices["speed"]
    out = {}
    for action in speed._actions:
        for opt in action.option_strings:
            if opt.startswith("--"):
                out[opt[2:]] = action
    return out


def _nearest(key: str, valid) -> str:
    near = difflib.get_close_matches(key, list(valid), n=1, cutoff=0.6)
    return f"; did you mean {near[0]!r}?" if near else ""


def check_case(case: dict, source: str) -> None:
    """Refuse (one line) what a case file may not hold: unknown tables and keys (the nearest
    valid name given), a title that is not text."""
    for key, value in case.items():
        if key not in TOP_LEVEL:
            what = "table" if isinstance(value, dict) else "key"
            raise UsageError(
                f"pedthrow: error: {source}: unknown {what} {key!r}{_nearest(key, TOP_LEVEL)} "
                f"(a case file holds {', '.join(TOP_LEVEL)})"
            )
    if "title" in case and not isinstance(case["title"], str):
        raise UsageError(f"pedthrow: error: {source}: title must be text (in quotes)")


def speed_argv(case: dict, source: str) -> list[str]:
    """The ``pedthrow speed`` arguments of a case file's ``[speed]`` table.

    Every key must be a ``pedthrow speed`` option, written out in full; a flag takes
    ``true`` or ``false``, any other option a number or text.
    """
    table = case.get("speed")
    if not isinstance(table, dict) or not table:
        raise UsageError(f"pedthrow: error: {source}: no [speed] table of options")
    actions = _speed_actions()
    valid = [k for k in actions if k not in NOT_IN_CASE]
    argv = ["speed"]
    seen: dict[str, str] = {}
    for key, value in table.items():
        name = str(key).replace("_", "-")
        where = f"pedthrow: error: {source}: [speed] {key}"
        if name in NOT_IN_CASE:
            raise UsageError(f"{where}: {NOT_IN_CASE[name]}")
        if name not in actions:
            raise UsageError(
                f"{where}: not an option of pedthrow speed{_nearest(name, valid)} "
                "(names are written in full; pedthrow speed --help lists them)"
            )
        if name in seen:
            raise UsageError(f"{where}: given twice (also as {seen[name]})")
        seen[name] = str(key)
        action = actions[name]
        flag = action.nargs == 0
        if isinstance(value, dict | list):
            raise UsageError(f"{where}: must be {'true or false' if flag else 'a number or text'}")
        if flag:
            if not isinstance(value, bool):
                raise UsageError(f"{where}: a flag: must be true or false, not {value!r}")
            if value:
                argv.append("--" + name)
            continue
        if isinstance(value, bool):
            raise UsageError(f"{where}: takes a value (a number or text), not {str(value).lower()}")
        if not isinstance(value, int | float | str):
            raise UsageError(f"{where}: must be a number or text")
        argv += ["--" + name, str(value)]
    if "--bounds" not in argv:
        argv.append("--bounds")
    return argv


def read_case(path: Path) -> dict:
    """The case file as a dict: UTF-8 (with or without a byte-order mark) TOML, checked."""
    try:
        data = path.read_bytes()
    except OSError as exc:
        raise UsageError(f"pedthrow: error: cannot read {path}: {exc.strerror}") from None
    try:
        text = data.decode("utf-8-sig")
    except UnicodeDecodeError as exc:
        line = data.count(b"\n", 0, exc.start) + 1
        raise UsageError(
            f"pedthrow: error: {path}: the file is not UTF-8 (byte 0x{data[exc.start]:02x} on "
            f"line {line}); save it as UTF-8"
        ) from None
    try:
        case = tomllib.loads(text)
    except tomllib.TOMLDecodeError as exc:
        raise UsageError(f"pedthrow: error: {path}: {exc}") from None
    check_case(case, str(path))
    return case


def check_out_dir(out: Path, name: str, case_path: Path) -> None:
    """Refuse, before the analysis, an output folder the report cannot be written into."""
    if out.exists() or out.is_symlink():
        if not out.is_dir():
            raise UsageError(f"pedthrow: error: --out {out}: not a folder")
        for path in (out / f"{name}.html", out / f"{name}.pdf"):
            try:
                check_output(path, option="--out", inputs=[case_path])
            except OutputError as exc:
                raise UsageError(f"pedthrow: error: {exc}") from None
        return
    parent = out
    while not parent.exists():  # the folder is created: its nearest existing ancestor
        if parent.parent == parent:
            break
        parent = parent.parent
    if not parent.is_dir():
        raise UsageError(f"pedthrow: error: --out {out}: {parent} is a file, not a folder")
    if not os.access(parent, os.W_OK | os.X_OK):
        raise UsageError(f"pedthrow: error: --out {out}: cannot create it in {parent}")


def run(args) -> int:
    from pedthrow.cli import build_parser
    from pedthrow.cli.speed import analyse
    from pedthrow.present.casereport import write_case_report

    try:  # the typesetting tools are the "report" extra, imported when a report is written
        import jinja2  # noqa: F401
        import xhtml2pdf  # noqa: F401
    except ImportError as exc:
        raise UsageError(
            f"pedthrow: error: the case report needs {exc.name}: pip install 'pedthrow[report]'"
        ) from None
    case = read_case(args.case)
    raw = args.case.read_bytes()  # read_case has read it: its digest goes into the report
    argv = speed_argv(case, str(args.case))
    try:
        speed_args = build_parser().parse_args(argv)
    except UsageError as exc:  # e.g. a value of the wrong form: name the case file
        text = str(exc).split(": error: ", 1)[-1]
        raise UsageError(f"pedthrow: error: {args.case}: [speed] {text}") from None
    out = args.out if args.out is not None else Path(DEFAULT_OUT)  # the current folder's
    check_out_dir(Path(out).expanduser(), args.case.stem, args.case)  # before the analysis
    analysis = analyse(speed_args)
    if not analysis["result"].valid.any():
        raise UsageError(f"pedthrow: error: {args.case}: no sample has an admissible solution")
    command = f"pedthrow report {args.case.as_posix()}"
    if args.out is not None:
        command += f" --out {args.out.as_posix()}"
    import numpy as np

    # as in pedthrow speed: inputs that overflow the model are refused by analyse(); an
    # overflow in a sensitivity end or a figure is shown as "n/a", not warned about
    with np.errstate(all="ignore"):
        html_path, pdf_path = write_case_report(
            analysis,
            out,
            name=args.case.stem,
            title=str(case.get("title", args.case.stem)),
            command=command,
            case_sha256=hashlib.sha256(raw).hexdigest(),
        )
    print(f"wrote {html_path}")
    print(f"wrote {pdf_path}")
    return 0
