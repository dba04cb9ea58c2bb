"""pedthrow.files called directly: the one-line refusal a caller reads for each bad output path,
and what a write leaves on disk (content, encoding, temporary names, return values).

The commands' use of it, signals, permissions and the all-or-nothing rollback are tested in
tests/cli/test_files.py; here each refusal's whole message is pinned, in milliseconds.
"""

import errno
import os
import signal
import socket
import stat
import tempfile
import threading
from pathlib import Path

import pytest

from pedthrow import files


def refusal(path, **kw) -> str:
    with pytest.raises(files.OutputError) as exc:
        files.check_output(path, **kw)
    assert isinstance(exc.value, ValueError) and "\n" not in str(exc.value)
    return str(exc.value)


@pytest.mark.parametrize("name", ["", ".", "..", "/"])
def test_a_path_that_names_no_file_is_refused_with_the_option(name):
    assert refusal(name, option="--out") == f"--out {name}: not a file name"
    assert refusal(name) == f"{name}: not a file name"


def test_a_path_under_a_file_is_refused_naming_the_path(tmp_path):
    (tmp_path / "afile").write_text("x", encoding="utf-8")
    p = tmp_path / "afile" / "out.csv"
    assert refusal(p, option="--grid") == (
        f"--grid {p}: a part of the path is a file, not a folder"
    )


def test_a_folder_replaced_by_a_file_after_the_path_was_examined_is_named(tmp_path, monkeypatch):
    """The path is examined (nothing there), then its folder is found to be a file: the
    message names that file (a folder swapped for a file between the two looks)."""
    a_file = tmp_path / "afile"
    a_file.write_text("x", encoding="utf-8")
    p = a_file / "out.csv"
    real = os.lstat

    def lstat(path, *args, **kw):
        if Path(path) == p:
            raise FileNotFoundError(errno.ENOENT, "No such file or directory")
        return real(path, *args, **kw)

    monkeypatch.setattr(files.os, "lstat", lstat)
    assert refusal(p, option="--out") == f"--out {p}: {a_file} is a file, not a folder"


def test_a_path_that_cannot_be_examined_says_why(tmp_path):
    p = tmp_path / ("x" * 300)
    assert refusal(p, option="--out") == f"--out {p}: cannot be examined (File name too long)"


def test_a_folder_is_refused_in_full(tmp_path):
    assert refusal(tmp_path, option="--out") == (
        f"--out {tmp_path}: is a folder; only a regular file is replaced"
    )


def test_a_symbolic_link_is_refused_saying_what_happens_to_links(tmp_path):
    p = tmp_path / "link.csv"
    p.symlink_to(tmp_path / "target.csv")
    assert refusal(p, option="--details") == (
        f"--details {p}: is a symbolic link; only a regular file is replaced; symbolic links "
        "are refused (a link is neither followed nor replaced; give the link's target instead)"
    )


def test_a_fifo_is_refused_in_full(tmp_path):
    p = tmp_path / "fifo"
    os.mkfifo(p)
    assert refusal(p) == f"{p}: is a FIFO (named pipe); only a regular file is replaced"


def test_a_missing_folder_is_named(tmp_path):
    p = tmp_path / "no" / "out.csv"
    assert refusal(p, option="--out") == (f"--out {p}: the folder {tmp_path / 'no'} does not exist")


def test_an_output_that_is_an_input_is_refused_naming_the_input(tmp_path):
    table = tmp_path / "runs.csv"
    table.write_text("a\n", encoding="utf-8")
    assert refusal(table, option="--out", inputs=[None, table]) == (
        f"--out {table}: is an input of this command ({table}); not overwritten"
    )
    link = tmp_path / "same.csv"
    os.link(table, link)  # the same file under another name
    assert refusal(link, option="--out", inputs=[str(table)]) == (
        f"--out {link}: is an input of this command ({table}); not overwritten"
    )
    # an input not yet written, named by the same path
    new = tmp_path / "new.csv"
    assert (
        refusal(new, inputs=[new]) == f"{new}: is an input of this command ({new}); not overwritten"
    )
    assert (
        files.check_output(tmp_path / "other.csv", inputs=[table, None]) == tmp_path / "other.csv"
    )


def test_an_input_that_cannot_be_examined_is_not_taken_for_the_output(tmp_path):
    long_name = tmp_path / ("x" * 300)  # stat raises "File name too long"
    out = tmp_path / "out.csv"
    assert files.check_output(out, option="--out", inputs=[long_name]) == out


def test_a_read_only_file_is_refused(tmp_path, monkeypatch):
    p = tmp_path / "out.csv"
    p.write_text("old\n", encoding="utf-8")
    monkeypatch.setattr(files.os, "access", lambda path, mode: False)  # root may write anyway
    assert refusal(p, option="--out") == f"--out {p}: the file is read-only; not replaced"
    monkeypatch.undo()
    assert p.read_text(encoding="utf-8") == "old\n"


def test_a_folder_that_refuses_a_new_file_is_named_with_the_reason(tmp_path, monkeypatch):
    def mkstemp(*args, **kw):
        raise PermissionError(errno.EACCES, "Permission denied")

    monkeypatch.setattr(tempfile, "mkstemp", mkstemp)
    p = tmp_path / "out.csv"
    assert refusal(p, option="--out") == (
        f"--out {p}: cannot write in {tmp_path} (Permission denied)"
    )


def test_a_good_path_comes_back_expanded_and_leaves_nothing(tmp_path, monkeypatch):
    monkeypatch.setenv("HOME", str(tmp_path))
    assert files.check_output("~/out.csv", option="--out") == tmp_path / "out.csv"
    existing = tmp_path / "old.csv"
    existing.write_text("old\n", encoding="utf-8")
    assert files.check_output(existing) == existing
    assert sorted(p.name for p in tmp_path.iterdir()) == ["old.csv"]
    assert existing.read_text(encoding="utf-8") == "old\n"


def test_check_outputs_skips_none_and_refuses_one_file_named_twice(tmp_path):
    a, b = tmp_path / "a.csv", tmp_path / "b.csv"
    assert files.check_outputs({"--grid": a, "--details": None, "--sensitivity": str(b)}) == {
        "--grid": a,
        "--sensitivity": b,
    }
    (tmp_path / "x").mkdir()
    with pytest.raises(files.OutputError) as exc:
        files.check_outputs({"--grid": a, "--details": str(tmp_path / "x" / ".." / "a.csv")})
    assert str(exc.value) == (
        f"--details {tmp_path / 'x' / '..' / 'a.csv'}: is also --grid; give two different files"
    )
    with pytest.raises(files.OutputError, match=r"^--out .*: is an input of this command"):
        files.check_outputs({"--out": a}, inputs=[None, a])


def test_check_outputs_refuses_one_existing_file_under_two_names(tmp_path):
    """Two existing files are two outputs; a hard link to the first is the same file."""
    a, b, link = tmp_path / "a.csv", tmp_path / "b.csv", tmp_path / "link.csv"
    a.write_text("a\n", encoding="utf-8")
    b.write_text("b\n", encoding="utf-8")
    assert files.check_outputs({"--grid": a, "--details": b}) == {"--grid": a, "--details": b}
    os.link(a, link)
    with pytest.raises(files.OutputError) as exc:
        files.check_outputs({"--grid": a, "--details": link})
    assert str(exc.value) == f"--details {link}: is also --grid; give two different files"


def test_write_all_writes_text_bytes_and_writers_and_returns_the_paths(tmp_path, monkeypatch):
    monkeypatch.setenv("HOME", str(tmp_path))
    seen = []

    def writer(tmp):
        seen.append(Path(tmp))
        Path(tmp).write_bytes(b"%PDF")

    got = files.write_all(
        {"~/a.txt": "μ=0.5\r\n", tmp_path / "b.bin": b"\x00\xff", tmp_path / "c.pdf": writer}
    )
    assert got == [tmp_path / "a.txt", tmp_path / "b.bin", tmp_path / "c.pdf"]
    assert (tmp_path / "a.txt").read_bytes() == "μ=0.5\r\n".encode()  # UTF-8, line ends kept
    assert (tmp_path / "b.bin").read_bytes() == b"\x00\xff"
    assert (tmp_path / "c.pdf").read_bytes() == b"%PDF"
    # the writer is given a temporary file beside the target, named after it
    assert [p.parent for p in seen] == [tmp_path]
    assert seen[0].name.startswith(".pedthrow-c.pdf.") and seen[0].name.endswith(".tmp")
    assert sorted(p.name for p in tmp_path.iterdir()) == ["a.txt", "b.bin", "c.pdf"]


def test_write_all_encodes_text_as_asked(tmp_path):
    files.write_all({tmp_path / "a.txt": "\u00b5 m"}, encoding="latin-1")  # the micro sign
    assert (tmp_path / "a.txt").read_bytes() == b"\xb5 m"
    assert files.write_text(tmp_path / "b.txt", "é", encoding="latin-1") == tmp_path / "b.txt"
    assert (tmp_path / "b.txt").read_bytes() == b"\xe9"
    assert files.write_text(tmp_path / "c.txt", "é") == tmp_path / "c.txt"
    assert (tmp_path / "c.txt").read_bytes() == "é".encode()


def test_write_all_replaces_several_files_and_leaves_no_backup(tmp_path):
    a, b = tmp_path / "a.csv", tmp_path / "b.csv"
    a.write_text("old a\n", encoding="utf-8")
    b.write_text("old b\n", encoding="utf-8")
    assert files.write_all({a: "new a\n", b: "new b\n"}) == [a, b]
    assert (a.read_text(encoding="utf-8"), b.read_text(encoding="utf-8")) == ("new a\n", "new b\n")
    assert sorted(p.name for p in tmp_path.iterdir()) == ["a.csv", "b.csv"]


def test_write_all_refuses_a_bad_path_before_writing_any(tmp_path):
    a = tmp_path / "a.csv"
    with pytest.raises(files.OutputError, match=r": is a folder; only a regular file is replaced$"):
        files.write_all({a: "new\n", tmp_path: "x"})
    assert list(tmp_path.iterdir()) == []


def test_a_failed_rename_puts_back_every_replaced_file(tmp_path, monkeypatch):
    a, b, c = tmp_path / "a.csv", tmp_path / "b.csv", tmp_path / "c.csv"
    a.write_text("old a\n", encoding="utf-8")
    b.write_text("old b\n", encoding="utf-8")
    real = os.replace

    def replace(src, dst):
        if Path(dst) == c:
            raise OSError(errno.EXDEV, "Invalid cross-device link")
        return real(src, dst)

    monkeypatch.setattr(files.os, "replace", replace)
    with pytest.raises(OSError, match="cross-device"):
        files.write_all({a: "new a\n", b: "new b\n", c: "new c\n"})
    monkeypatch.undo()
    assert a.read_text(encoding="utf-8") == "old a\n" and b.read_text(encoding="utf-8") == "old b\n"
    assert sorted(p.name for p in tmp_path.iterdir()) == ["a.csv", "b.csv"]


@pytest.mark.parametrize(
    ("mode", "what"),
    [
        (stat.S_IFDIR, "a folder"),
        (stat.S_IFLNK, "a symbolic link"),
        (stat.S_IFIFO, "a FIFO (named pipe)"),
        (stat.S_IFCHR, "a device"),
        (stat.S_IFBLK, "a device"),
        (stat.S_IFSOCK, "a socket"),
        (0, "not a regular file"),
    ],
)
def test_each_kind_of_non_file_is_named_in_the_refusal(mode, what):
    assert files._kind(mode | 0o644) == what


def test_a_socket_is_refused_in_full(tmp_path):
    p = tmp_path / "s"
    with socket.socket(socket.AF_UNIX) as sock:
        sock.bind(str(p))
        assert refusal(p, option="--out") == (
            f"--out {p}: is a socket; only a regular file is replaced"
        )


def test_write_all_from_a_worker_thread_writes_without_touching_signals(tmp_path):
    """signal.signal works only in the main thread: elsewhere the write goes ahead without a
    SIGTERM handler (and the main thread's handler is left as it was)."""
    before = signal.getsignal(signal.SIGTERM)
    errors = []

    def work():
        try:
            files.write_all({tmp_path / "a.txt": "from a thread\n"})
        except BaseException as exc:  # reported below
            errors.append(exc)

    t = threading.Thread(target=work)
    t.start()
    t.join()
    assert errors == []
    assert (tmp_path / "a.txt").read_text(encoding="utf-8") == "from a thread\n"
    assert signal.getsignal(signal.SIGTERM) is before
    assert sorted(p.name for p in tmp_path.iterdir()) == ["a.txt"]
