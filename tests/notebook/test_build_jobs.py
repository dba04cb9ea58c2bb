"""``make all``'s driver: every notebook executed from one process, N at a time
(:func:`pedthrow.notebook.build.execute_all`). The notebooks are stood in for by a function that
writes a file per call, so no kernel starts; on Linux the workers are forked and inherit it."""

from __future__ import annotations

import time
from pathlib import Path

import pytest

from pedthrow.notebook import build


def _stand_in(record: Path, fail: set[str] = frozenset(), seconds: float = 0.0):
    def execute(stem, kernel, timeout, out_dir=None):
        (record / f"{stem.name}.called").write_text(f"{kernel} {timeout} {out_dir}")
        if stem.name in fail:  # at once, before any other notebook can end
            raise RuntimeError(f"cell 3 of {stem.name} raised")
        time.sleep(seconds)
        return stem

    return execute


def _called(record: Path) -> dict[str, str]:
    return {p.stem: p.read_text() for p in record.glob("*.called")}


@pytest.mark.parametrize("jobs", [1, 2])
def test_every_notebook_is_executed_once_with_the_kernel_timeout_and_folder_given(
    monkeypatch, tmp_path, jobs
):
    monkeypatch.setattr(build, "execute", _stand_in(tmp_path))
    stems = [Path("notebooks") / f"0{i}_x" for i in range(4)]
    assert build.execute_all(stems, "kern", 17, Path("/out"), jobs=jobs) == 0
    assert _called(tmp_path) == {s.name: "kern 17 /out" for s in stems}


@pytest.mark.parametrize("jobs", [1, 2])
def test_a_failed_notebook_is_named_with_its_error_and_exits_1(monkeypatch, tmp_path, jobs, capsys):
    monkeypatch.setattr(build, "execute", _stand_in(tmp_path, fail={"01_x"}))
    stems = [Path("notebooks") / "00_x", Path("notebooks") / "01_x"]
    assert build.execute_all(stems, "pedthrow", 600, jobs=jobs) == 1
    err = capsys.readouterr().err
    assert err == "error: notebooks/01_x.py failed: RuntimeError: cell 3 of 01_x raised\n"


def test_one_at_a_time_stops_at_the_first_failure(monkeypatch, tmp_path, capsys):
    monkeypatch.setattr(build, "execute", _stand_in(tmp_path, fail={"01_x"}))
    stems = [Path("notebooks") / f"0{i}_x" for i in range(4)]
    assert build.execute_all(stems, "pedthrow", 600, jobs=1) == 1
    assert sorted(_called(tmp_path)) == ["00_x", "01_x"]
    assert "01_x" in capsys.readouterr().err


def test_side_by_side_a_failure_starts_no_more_of_the_waiting_notebooks(monkeypatch, tmp_path):
    # Two at a time: 00 fails at once while 01 runs for a second; 01 is finished and none of the
    # others is started.
    monkeypatch.setattr(build, "execute", _stand_in(tmp_path, fail={"00_x"}, seconds=1.0))
    stems = [Path("notebooks") / f"0{i}_x" for i in range(8)]
    assert build.execute_all(stems, "pedthrow", 600, jobs=2) == 1
    assert sorted(_called(tmp_path)) == ["00_x", "01_x"]


def test_jobs_below_one_are_refused_naming_the_range(tmp_path):
    with pytest.raises(ValueError, match=r"^jobs=0 is outside the allowed range \[1, inf\)$"):
        build.execute_all([Path("notebooks/00_x")], "pedthrow", 600, jobs=0)


def test_build_execute_passes_jobs_out_kernel_and_timeout_on(monkeypatch, capsys):
    seen = {}

    def execute_all(stems, kernel, timeout, out_dir=None, jobs=1):
        seen.update(stems=stems, kernel=kernel, timeout=timeout, out=out_dir, jobs=jobs)
        return 1

    monkeypatch.setattr(build, "execute_all", execute_all)
    argv = ["execute", "notebooks/07_a.py", "notebooks/00_b", "--jobs", "2", "--kernel", "k"]
    assert build.main([*argv, "--timeout", "9", "--out", "o"]) == 1
    assert seen == {
        "stems": [Path("notebooks/07_a"), Path("notebooks/00_b")],
        "kernel": "k",
        "timeout": 9,
        "out": Path("o"),
        "jobs": 2,
    }
    assert build.main(["execute", "notebooks/07_a"]) == 1
    assert seen["jobs"] == 1 and seen["out"] is None and seen["kernel"] == "pedthrow"
    assert seen["timeout"] == 600


def test_build_execute_refuses_jobs_below_one_with_one_line_and_exit_2(capsys):
    assert build.main(["execute", "notebooks/00_x", "--jobs", "0"]) == 2
    captured = capsys.readouterr()
    assert captured.err == "error: jobs=0 is outside the allowed range [1, inf)\n"
    assert captured.out == ""
