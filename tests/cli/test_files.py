"""Outputs that never destroy and one-line errors for every OS failure (issue 19 items 2-4).

pedthrow.files refuses devices, FIFOs, folders, symbolic links and inputs as outputs, checks
every path before any work, writes through a temporary file and a rename (honouring the
umask), leaves nothing behind on a failure or a signal, and writes several files all or none;
every command that writes uses it. The CLI turns OS failures, a closed pipe, memory errors and
bad case files into one line; options are never abbreviated. Devices, FIFOs and links are
made in tmp_path only."""

import errno
import os
import signal
import socket
import stat
import subprocess
import sys
import textwrap
import time
from pathlib import Path

import pandas as pd
import pytest

from pedthrow import files
from pedthrow.cli import main
from pedthrow.paths import ROOT

FIXTURES = Path(__file__).resolve().parents[1] / "fixtures"
CASES = FIXTURES / "cases"
TABLE = ROOT / "examples" / "multibody_runs.csv"


def one_line(capsys, *argv, code=2):
    got = main(list(argv))
    out, err = capsys.readouterr()
    assert got == code, (got, out, err)
    assert err.count("\n") == 1 and "Traceback" not in err, err
    return err


def leftovers(folder):
    return sorted(p.name for p in Path(folder).iterdir() if p.name.startswith(".pedthrow-"))


# --- the kinds of path an output may not be -------------------------------------------------


def make_fifo(tmp_path):
    p = tmp_path / "fifo"
    os.mkfifo(p)
    return p


def make_device(tmp_path):
    p = tmp_path / "null-device"
    try:
        os.mknod(p, 0o600 | stat.S_IFCHR, os.makedev(1, 3))  # the null device's numbers
    except PermissionError:
        pytest.skip("creating a device node needs root")
    return p


def make_folder(tmp_path):
    p = tmp_path / "folder"
    p.mkdir()
    return p


def make_link(tmp_path):
    target = tmp_path / "target.csv"
    target.write_text("the link's target\n", encoding="utf-8")
    p = tmp_path / "link.csv"
    p.symlink_to(target)
    return p


def make_dangling_link(tmp_path):
    p = tmp_path / "dangling.csv"
    p.symlink_to(tmp_path / "nowhere.csv")
    return p


KINDS = {
    "fifo": (make_fifo, "a FIFO"),
    "device": (make_device, "a device"),
    "folder": (make_folder, "a folder"),
    "symlink": (make_link, "a symbolic link"),
    "dangling symlink": (make_dangling_link, "a symbolic link"),
}


def snapshot(p: Path):
    st = os.lstat(p)
    link = os.readlink(p) if stat.S_ISLNK(st.st_mode) else None
    return (stat.S_IFMT(st.st_mode), st.st_ino, link)


@pytest.mark.parametrize("kind", list(KINDS))
def test_check_output_refuses_what_is_not_a_regular_file(tmp_path, kind):
    make, words = KINDS[kind]
    p = make(tmp_path)
    with pytest.raises(files.OutputError, match=words):
        files.check_output(p, option="--out")


@pytest.mark.parametrize("kind", list(KINDS))
def test_fit_out_never_replaces_what_is_not_a_regular_file(tmp_path, capsys, kind):
    make, words = KINDS[kind]
    p = make(tmp_path)
    before = snapshot(p)
    target = tmp_path / "target.csv"
    target_text = target.read_text(encoding="utf-8") if target.exists() else None
    err = one_line(capsys, "fit", "--csv", str(TABLE), "--out", str(p))
    assert "--out" in err and words in err
    assert snapshot(p) == before  # still the same device / FIFO / folder / link
    if target_text is not None:
        assert target.read_text(encoding="utf-8") == target_text  # the link's target untouched
    assert leftovers(tmp_path) == []


def test_help_says_what_happens_to_a_symbolic_link(capsys):
    with pytest.raises(SystemExit):
        main(["fit", "--help"])
    out = " ".join(capsys.readouterr().out.split())
    assert "symbolic link is refused" in out


@pytest.mark.parametrize(
    "where, words",
    [
        ("missing/out.csv", "does not exist"),
        ("afile/out.csv", "a part of the path is a file"),
    ],
)
def test_an_output_in_no_folder_or_under_a_file_is_refused(tmp_path, capsys, where, words):
    (tmp_path / "afile").write_text("x", encoding="utf-8")
    err = one_line(capsys, "fit", "--csv", str(TABLE), "--out", str(tmp_path / where))
    assert words in err


@pytest.mark.skipif(os.geteuid() == 0, reason="root writes in a read-only folder")
def test_an_output_in_a_read_only_folder_is_refused(tmp_path, capsys):
    ro = tmp_path / "ro"
    ro.mkdir()
    ro.chmod(0o500)
    try:
        err = one_line(capsys, "fit", "--csv", str(TABLE), "--out", str(ro / "out.csv"))
        assert "cannot write in" in err
    finally:
        ro.chmod(0o700)


def test_out_equal_to_the_input_table_is_refused_and_the_table_kept(tmp_path, capsys):
    table = tmp_path / "runs.csv"
    table.write_bytes(TABLE.read_bytes())
    other_spelling = tmp_path / "." / "runs.csv"
    hard_link = tmp_path / "same-file.csv"
    os.link(table, hard_link)
    for out in (table, other_spelling, hard_link):
        err = one_line(capsys, "fit", "--csv", str(table), "--out", str(out))
        assert "is an input of this command" in err
    assert table.read_bytes() == TABLE.read_bytes()


def test_two_outputs_may_not_be_the_same_file(tmp_path):
    with pytest.raises(files.OutputError, match="is also --grid"):
        files.check_outputs({"--grid": tmp_path / "a.csv", "--details": tmp_path / "a.csv"})


def test_two_outputs_whose_identity_cannot_be_checked_are_taken_as_different(tmp_path, monkeypatch):
    """A file removed between the checks (os.path.samefile fails): the two paths differ, so
    both are kept; no traceback."""
    a, b = tmp_path / "a.csv", tmp_path / "b.csv"
    a.write_text("a", encoding="utf-8")
    b.write_text("b", encoding="utf-8")

    def vanished(p, q):
        raise FileNotFoundError(errno.ENOENT, "No such file or directory", str(q))

    monkeypatch.setattr(os.path, "samefile", vanished)
    assert files.check_outputs({"--grid": a, "--details": b}) == {"--grid": a, "--details": b}


def test_the_folder_probe_is_named_as_the_temporary_files_are(tmp_path, monkeypatch):
    """check_output tries the folder by creating (and removing) a file in it, named
    .pedthrow-….tmp like the temporary files of a write (docs/your-runs.md), so a tool that
    skips temporary files skips it too; nothing is left."""
    import tempfile

    made = []
    real = tempfile.mkstemp

    def mkstemp(*args, **kw):
        fd, name = real(*args, **kw)
        made.append(Path(name))
        return fd, name

    monkeypatch.setattr(tempfile, "mkstemp", mkstemp)
    assert files.check_output(tmp_path / "out.csv") == tmp_path / "out.csv"
    assert [p.parent for p in made] == [tmp_path]  # one probe, in the folder
    assert made[0].name.startswith(".pedthrow-") and made[0].name.endswith(".tmp"), made
    assert list(tmp_path.iterdir()) == []


# --- writing ------------------------------------------------------------------------------


@pytest.mark.parametrize("mask, mode", [(0o022, 0o644), (0o077, 0o600), (0o002, 0o664)])
def test_a_new_output_honours_the_umask(tmp_path, mask, mode):
    old = os.umask(mask)
    try:
        p = files.write_text(tmp_path / "out.csv", "a\n")
    finally:
        os.umask(old)
    assert stat.S_IMODE(p.stat().st_mode) == mode


def test_a_replaced_output_keeps_its_permissions_and_gets_the_new_content(tmp_path):
    p = tmp_path / "out.csv"
    p.write_text("old\n", encoding="utf-8")
    p.chmod(0o640)
    files.write_text(p, "new\n")
    assert p.read_text(encoding="utf-8") == "new\n"
    assert stat.S_IMODE(p.stat().st_mode) == 0o640
    assert leftovers(tmp_path) == []


def test_fit_out_writes_the_table_with_the_umask(tmp_path, capsys):
    old = os.umask(0o022)
    try:
        assert main(["fit", "--csv", str(TABLE), "--out", str(tmp_path / "f.csv")]) == 0
    finally:
        os.umask(old)
    assert stat.S_IMODE((tmp_path / "f.csv").stat().st_mode) == 0o644  # was 0600
    assert "table written to" in capsys.readouterr().out


def test_a_failing_writer_leaves_the_old_file_and_no_temporary_file(tmp_path):
    p = tmp_path / "out.csv"
    p.write_text("old\n", encoding="utf-8")

    def writer(tmp):
        Path(tmp).write_text("half", encoding="utf-8")
        raise OSError(errno.ENOSPC, "No space left on device")

    with pytest.raises(OSError, match="No space"):
        files.write_all({p: writer})
    assert p.read_text(encoding="utf-8") == "old\n"
    assert leftovers(tmp_path) == []


def test_ctrl_c_during_a_write_leaves_no_temporary_file(tmp_path):
    def writer(tmp):
        Path(tmp).write_text("half", encoding="utf-8")
        raise KeyboardInterrupt

    with pytest.raises(KeyboardInterrupt):
        files.write_all({tmp_path / "out.csv": writer})
    assert list(tmp_path.iterdir()) == []


def test_several_files_are_written_all_or_none(tmp_path):
    a, b = tmp_path / "a.csv", tmp_path / "b.csv"
    a.write_text("old a\n", encoding="utf-8")

    def fails(tmp):
        raise OSError(errno.EIO, "Input/output error")

    with pytest.raises(OSError):
        files.write_all({a: "new a\n", b: fails})
    assert a.read_text(encoding="utf-8") == "old a\n" and not b.exists()
    assert leftovers(tmp_path) == []


def test_a_rename_that_fails_midway_puts_the_first_files_back(tmp_path, monkeypatch):
    a, b, c = tmp_path / "a.csv", tmp_path / "b.csv", tmp_path / "c.csv"
    a.write_text("old a\n", encoding="utf-8")
    real = os.replace
    calls = []

    def replace(src, dst):
        calls.append(dst)
        if Path(dst) == c:
            raise OSError(errno.EXDEV, "Invalid cross-device link")
        return real(src, dst)

    monkeypatch.setattr(files.os, "replace", replace)
    with pytest.raises(OSError):
        files.write_all({a: "new a\n", b: "new b\n", c: "new c\n"})
    monkeypatch.undo()
    assert a.read_text(encoding="utf-8") == "old a\n"
    assert not b.exists() and not c.exists()
    assert leftovers(tmp_path) == []


def test_sigterm_during_a_write_leaves_the_old_file_and_no_temporary_file(tmp_path):
    p = tmp_path / "out.csv"
    p.write_text("old\n", encoding="utf-8")
    started = tmp_path / "started"
    code = textwrap.dedent(
        f"""
        import time
        from pathlib import Path
        from pedthrow import files

        def writer(tmp):
            Path(tmp).write_text("half", encoding="utf-8")
            Path({str(started)!r}).write_text("", encoding="utf-8")
            time.sleep(60)

        files.write_all({{Path({str(p)!r}): writer}})
        """
    )
    proc = subprocess.Popen([sys.executable, "-c", code])
    try:
        deadline = time.monotonic() + 60
        while not started.exists():
            assert time.monotonic() < deadline and proc.poll() is None
            time.sleep(0.05)
        proc.send_signal(signal.SIGTERM)
        assert proc.wait(timeout=60) == 128 + signal.SIGTERM
    finally:
        proc.kill()
    started.unlink()
    assert p.read_text(encoding="utf-8") == "old\n"
    assert leftovers(tmp_path) == []


# --- commands: every output checked before any work ------------------------------------------


def test_simulate_refuses_a_bad_output_before_running_anything(tmp_path, capsys, monkeypatch):
    import pedthrow.multibody.grid as grid

    def never(*a, **k):
        raise AssertionError("the grid ran before the outputs were checked")

    monkeypatch.setattr(grid, "run_grid", never)
    grid_csv = tmp_path / "grid.csv"
    err = one_line(
        capsys,
        "simulate",
        "--grid",
        str(grid_csv),
        "--details",
        str(make_folder(tmp_path)),
    )
    assert "--details" in err and "a folder" in err
    err = one_line(capsys, "simulate", "--grid", str(grid_csv), "--details", str(grid_csv))
    assert "is also --grid" in err
    assert not grid_csv.exists()


def test_simulate_writes_grid_details_and_sensitivity_all_or_none(tmp_path, capsys, monkeypatch):
    import pedthrow.multibody.grid as grid

    small = pd.DataFrame({"run_id": ["a"], "x": [1.0]})
    monkeypatch.setattr(grid, "run_grid", lambda *a, **k: ["result"])
    monkeypatch.setattr(grid, "run_table", lambda results: small)
    monkeypatch.setattr(grid, "details_table", lambda results: small)
    monkeypatch.setattr(grid, "sensitivity_table", lambda **k: small)
    real = grid.write_csv

    def write_csv(df, path, *header):
        if "-details.csv." in Path(path).name:  # the temporary file of --details
            raise OSError(errno.ENOSPC, "No space left on device", str(path))
        return real(df, path, *header)

    monkeypatch.setattr(grid, "write_csv", write_csv)
    out = {k: tmp_path / f"{k}.csv" for k in ("grid", "details", "sensitivity")}
    argv = ["simulate", "--grid", str(out["grid"]), "--details", str(out["details"])]
    argv += ["--sensitivity", str(out["sensitivity"]), "--fronts", "SUV"]
    err = one_line(capsys, *argv)
    assert "No space left on device" in err
    assert list(tmp_path.iterdir()) == []  # not the grid alone: nothing
    monkeypatch.setattr(grid, "write_csv", real)
    assert main(argv) == 0
    assert sorted(p.name for p in tmp_path.iterdir()) == [
        "details.csv",
        "grid.csv",
        "sensitivity.csv",
    ]


def free_port():
    with socket.socket() as s:
        s.bind(("127.0.0.1", 0))
        return s.getsockname()[1]


@pytest.mark.parametrize("address", ["tcp://127.0.0.1:{port}", "not a scheduler address"])
def test_a_bad_scheduler_address_is_refused_within_seconds(tmp_path, capsys, address):
    pytest.importorskip("distributed")
    t = time.monotonic()
    err = one_line(
        capsys,
        "simulate",
        "--grid",
        str(tmp_path / "g.csv"),
        "--scheduler",
        address.format(port=free_port()),
    )
    assert time.monotonic() - t < 20  # 5 s of connection attempts (30 s and a traceback before)
    assert "--scheduler" in err and "no Dask scheduler answered" in err
    assert list(tmp_path.iterdir()) == []


def test_report_refuses_a_bad_out_folder_before_the_analysis(tmp_path, capsys, monkeypatch):
    import pedthrow.cli.speed as speed

    def never(args):
        raise AssertionError("the analysis ran before the output was checked")

    monkeypatch.setattr(speed, "analyse", never)
    case = CASES / "base.toml"
    a_file = tmp_path / "file"
    a_file.write_text("x", encoding="utf-8")
    err = one_line(capsys, "report", str(case), "--out", str(a_file))
    assert err == f"pedthrow: error: --out {a_file}: not a folder\n"
    under = a_file / "sub" / "x"
    err = one_line(capsys, "report", str(case), "--out", str(under))
    assert err == f"pedthrow: error: --out {under}: {a_file} is a file, not a folder\n"
    out = tmp_path / "reports"
    out.mkdir()
    (out / "base.html").mkdir()  # the report's file name is taken by a folder
    err = one_line(capsys, "report", str(case), "--out", str(out))
    taken = "is a folder; only a regular file is replaced"
    assert err == f"pedthrow: error: --out {out / 'base.html'}: {taken}\n"
    os.mkfifo(out / "base.pdf")
    (out / "base.html").rmdir()
    err = one_line(capsys, "report", str(case), "--out", str(out))
    taken = "is a FIFO (named pipe); only a regular file is replaced"
    assert err == f"pedthrow: error: --out {out / 'base.pdf'}: {taken}\n"


def test_report_refuses_an_out_folder_it_cannot_create_naming_both(tmp_path, capsys, monkeypatch):
    import pedthrow.cli.speed as speed

    def never(args):
        raise AssertionError("the analysis ran before the output was checked")

    monkeypatch.setattr(speed, "analyse", never)
    ro = tmp_path / "ro"
    ro.mkdir()
    ro.chmod(0o500)
    if os.access(ro, os.W_OK):  # root writes anywhere: answer as for anyone else
        real = os.access
        monkeypatch.setattr(
            os, "access", lambda p, mode, **kw: False if Path(p) == ro else real(p, mode, **kw)
        )
    out = ro / "reports" / "today"
    try:
        err = one_line(capsys, "report", str(CASES / "base.toml"), "--out", str(out))
    finally:
        ro.chmod(0o700)
    assert err == f"pedthrow: error: --out {out}: cannot create it in {ro}\n"


def test_report_refuses_an_out_folder_under_a_folder_it_cannot_search(
    tmp_path, capsys, monkeypatch
):
    """Creating a folder needs both write and search (x) permission on its parent: a parent
    with rw- and no x is refused before the analysis."""
    import pedthrow.cli.speed as speed

    def never(args):
        raise AssertionError("the analysis ran before the output was checked")

    monkeypatch.setattr(speed, "analyse", never)
    parent = tmp_path / "no-search"
    parent.mkdir()
    parent.chmod(0o600)
    if os.access(parent, os.X_OK):  # root searches any folder: answer as for anyone else
        real = os.access
        monkeypatch.setattr(
            os,
            "access",
            lambda p, mode, **kw: not mode & os.X_OK if Path(p) == parent else real(p, mode, **kw),
        )
    out = parent / "reports"
    try:
        err = one_line(capsys, "report", str(CASES / "base.toml"), "--out", str(out))
    finally:
        parent.chmod(0o700)
    assert err == f"pedthrow: error: --out {out}: cannot create it in {parent}\n"


# --- one line for every OS failure -----------------------------------------------------------


def test_a_closed_pipe_ends_quietly():
    # pedthrow presets | head -1 with the reader already gone: the first write meets a closed
    # pipe whatever the timing (with head, a short output can fit the pipe before it exits)
    read, write = os.pipe()
    os.close(read)
    try:
        proc = subprocess.run(
            [sys.executable, "-m", "pedthrow", "presets"],
            stdout=write,
            capture_output=False,
            stderr=subprocess.PIPE,
            text=True,
        )
    finally:
        os.close(write)
    assert proc.returncode == 141
    assert proc.stderr == "", proc.stderr


def test_a_closed_pipe_with_a_large_output_ends_quietly():
    proc = subprocess.run(
        f"{sys.executable} -m pedthrow fit --csv {TABLE} | head -c 10 >/dev/null; "
        "echo status ${PIPESTATUS[0]}",
        shell=True,
        executable="/bin/bash",
        capture_output=True,
        text=True,
        check=True,
    )
    assert proc.stdout.splitlines()[-1] in ("status 141", "status 0")  # 0: written before
    assert proc.stderr == "", proc.stderr


def test_after_a_closed_pipe_stdout_goes_to_the_null_device(tmp_path, capsys, monkeypatch):
    """In-process (the two tests above run the installed package): status 141, nothing on
    stderr, and what is still written to stdout goes nowhere, so the exit flush is silent."""
    import pedthrow.cli.presets as presets

    def closed(args):
        raise BrokenPipeError(errno.EPIPE, "Broken pipe")

    monkeypatch.setattr(presets, "run", closed)
    path = tmp_path / "stdout"
    with open(path, "w", encoding="utf-8") as stdout, monkeypatch.context() as m:
        m.setattr(sys, "stdout", stdout)
        code = main(["presets"])
        print("written after the pipe closed", file=stdout, flush=True)
    assert code == 141
    assert capsys.readouterr().err == ""
    assert path.read_text(encoding="utf-8") == ""


def test_a_file_that_is_not_utf8_is_one_line_naming_the_byte(capsys, monkeypatch):
    import pedthrow.cli.presets as presets

    def reads(args):
        b"caf\xe9s".decode("utf-8")  # as a read of a Latin-1 file fails

    monkeypatch.setattr(presets, "run", reads)  # register() binds run when main builds
    err = one_line(capsys, "presets")
    assert err == "pedthrow: error: a file is not UTF-8 (invalid continuation byte at byte 3)\n"


@pytest.mark.parametrize(
    "exc, words",
    [
        (OSError(errno.ENOSPC, "No space left on device", "/x/out.csv"), "/x/out.csv: No space"),
        (PermissionError(errno.EACCES, "Permission denied", "/x"), "/x: Permission denied"),
        (MemoryError(), "out of memory"),
    ],
)
def test_an_os_failure_or_memory_error_is_one_line(capsys, monkeypatch, exc, words):
    import pedthrow.cli.presets as presets

    def fails(args):
        raise exc

    monkeypatch.setattr(presets, "run", fails)  # register() binds run when main builds
    err = one_line(capsys, "presets")
    assert words in err


def test_options_are_never_abbreviated(capsys):
    err = one_line(capsys, "speed", "--throw", "12", "--vehicle", "SUV", "--pedestrian", "male50")
    assert "--throw" in err
    err = one_line(capsys, "fit", "--cs", str(TABLE))
    assert "--cs" in err


# --- case files checked like the command line -------------------------------------------------


CASE_FILE_REFUSALS = {
    "misspelt_key.toml": "[speed] throw-distnce: not an option of pedthrow speed; did you mean "
    "'throw-distance'? (names are written in full; pedthrow speed --help lists them)",
    "abbreviation.toml": "[speed] bound: not an option of pedthrow speed; did you mean 'bounds'? "
    "(names are written in full; pedthrow speed --help lists them)",
    "help.toml": "[speed] help: help is not a key: the options are listed by pedthrow speed --help",
    "flag_as_text.toml": "[speed] bounds: a flag: must be true or false, not 'yes'",
    "value_as_flag.toml": "[speed] samples: takes a value (a number or text), not true",
    "misspelt_table.toml": "unknown table 'sped'; did you mean 'speed'? (a case file holds "
    "title, speed)",
    "misspelt_title.toml": "unknown key 'titel'; did you mean 'title'? (a case file holds "
    "title, speed)",
    "given_twice.toml": "[speed] throw_distance: given twice (also as throw-distance)",
    "list_value.toml": "[speed] samples: must be a number or text",
    "bad_value.toml": "[speed] argument --samples: invalid integer value: 'many'",
    "title_not_text.toml": "title must be text (in quotes)",
    "latin1.toml": "the file is not UTF-8 (byte 0xe9 on line 1); save it as UTF-8",
}


@pytest.mark.parametrize("name", list(CASE_FILE_REFUSALS))
def test_a_bad_case_file_is_refused_in_one_line(tmp_path, capsys, name, monkeypatch):
    monkeypatch.chdir(CASES)  # the file as a user in its folder names it
    err = one_line(capsys, "report", name, "--out", str(tmp_path))
    assert err == f"pedthrow: error: {name}: {CASE_FILE_REFUSALS[name]}\n"
    assert list(tmp_path.iterdir()) == []


# each differs from base.toml's [speed] table (or its whole text) as its name says
EDITED_CASES = {
    "date_value": (
        'samples = 2000\n',
        "samples = 1979-05-27\n",
        "[speed] samples: must be a number or text",
    ),
    "error_in_value": (
        "samples = 2000\n",
        'samples = "x: error: y"\n',
        "[speed] argument --samples: invalid integer value: 'x: error: y'",
    ),
    "unknown_key": (
        'title = "',
        'zzz = 1\ntitle = "',
        "unknown key 'zzz' (a case file holds title, speed)",
    ),
    "no_speed_table": ("[speed]", "[nospeed]", "unknown table 'nospeed'; did you mean 'speed'? "
                       "(a case file holds title, speed)"),
    "json_key": ("samples = 2000\n", "json = true\n",
                 "[speed] json: json is not a key: the report is HTML and PDF"),
    "bad_toml": ("samples = 2000\n", "samples = \n", "Invalid value (at line 12, column 11)"),
}  # fmt: skip


@pytest.mark.parametrize("edit", list(EDITED_CASES))
def test_a_case_file_edited_in_one_place_is_refused_in_one_line(tmp_path, capsys, edit):
    old, new, message = EDITED_CASES[edit]
    text = (CASES / "base.toml").read_text(encoding="utf-8")
    assert old in text
    (tmp_path / "c.toml").write_text(text.replace(old, new, 1), encoding="utf-8")
    out = tmp_path / "out"
    err = one_line(capsys, "report", str(tmp_path / "c.toml"), "--out", str(out))
    assert err == f"pedthrow: error: {tmp_path / 'c.toml'}: {message}\n"
    assert not out.exists()


def test_a_case_file_without_a_speed_table_or_that_cannot_be_read(tmp_path, capsys):
    (tmp_path / "t.toml").write_text('title = "only a title"\n', encoding="utf-8")
    err = one_line(capsys, "report", str(tmp_path / "t.toml"))
    assert err == f"pedthrow: error: {tmp_path / 't.toml'}: no [speed] table of options\n"
    err = one_line(capsys, "report", str(tmp_path / "none.toml"))
    missing = tmp_path / "none.toml"
    assert err == f"pedthrow: error: cannot read {missing}: No such file or directory\n"
    (tmp_path / "l.toml").write_bytes(b'title = "a"\n# caf\xe9\n[speed]\n')
    err = one_line(capsys, "report", str(tmp_path / "l.toml"))
    assert err == (
        f"pedthrow: error: {tmp_path / 'l.toml'}: the file is not UTF-8 (byte 0xe9 on line 2); "
        "save it as UTF-8\n"
    )


def test_the_fixture_case_file_itself_is_good():
    from pedthrow.cli.report import read_case, speed_argv

    argv = speed_argv(read_case(CASES / "base.toml"), "base.toml")
    assert argv == [
        "speed", "--vehicle", "SUV", "--pedestrian", "male50", "--throw-distance", "12.4",
        "--launch-angle", "16.5:18.5", "--restitution", "0.9:1", "--ground-drag", "0.42:0.55",
        "--samples", "2000", "--seed", "1", "--bounds",
    ]  # fmt: skip


def test_a_case_file_s_flags_are_given_when_true_and_bounds_once():
    from pedthrow.cli.report import speed_argv

    table = {"throw_distance": 12.4, "bounds": True, "allow-sliding-reversal": False}
    assert speed_argv({"speed": table}, "c.toml") == [
        "speed",
        "--throw-distance",
        "12.4",
        "--bounds",
    ]
    table = {"throw-distance": "12", "allow_sliding_reversal": True}
    assert speed_argv({"speed": table}, "c.toml") == [
        "speed", "--throw-distance", "12", "--allow-sliding-reversal", "--bounds",
    ]  # fmt: skip


def test_a_limit_message_prints_the_value_given_not_a_rounding_of_it():
    from pedthrow.cli.common import one_line as message
    from pedthrow.model._validate import ParameterError

    text = message(ParameterError("samples", 100000001.0, "[1, 1e+08]"))
    assert text == "--samples=100000001 is outside the allowed range [1, 1e+08]"  # not 1e+08


def test_check_output_refuses_a_socket_naming_it(tmp_path):
    import tempfile

    with tempfile.TemporaryDirectory(dir="/tmp") as short:  # AF_UNIX paths are short
        p = Path(short) / "s"
        with socket.socket(socket.AF_UNIX) as s:
            s.bind(str(p))
            with pytest.raises(files.OutputError, match=r"is a socket; only a regular file"):
                files.check_output(p)
