"""make nbval's plugin (tests/nbval_figures.py): each notebook nbval re-executes writes into a
folder of its own under build/nbval/, emptied when its first cell is set up, never into the
committed figures/."""

from __future__ import annotations

import os
from pathlib import Path
from types import SimpleNamespace

from tests import nbval_figures


def _cell(stem: str):
    return SimpleNamespace(path=Path("notebooks") / f"{stem}.ipynb")


def test_each_notebook_gets_its_own_emptied_folder(tmp_path, monkeypatch):
    monkeypatch.setattr(nbval_figures, "BUILD", tmp_path)
    monkeypatch.delenv("PEDTHROW_FIGURES", raising=False)  # restored after the test
    folder = tmp_path / "nbval" / "01_single_suv_case"
    folder.mkdir(parents=True)
    (folder / "left_from_last_time.png").write_text("old", encoding="utf-8")

    nbval_figures.pytest_runtest_setup(_cell("01_single_suv_case"))
    assert os.environ["PEDTHROW_FIGURES"] == str(folder)
    assert list(folder.iterdir()) == []
    # the notebook's later cells keep what its first cells wrote
    (folder / "fig1_suv_trajectory.png").write_text("new", encoding="utf-8")
    nbval_figures.pytest_runtest_setup(_cell("01_single_suv_case"))
    assert [p.name for p in folder.iterdir()] == ["fig1_suv_trajectory.png"]

    nbval_figures.pytest_runtest_setup(_cell("02_average_vehicle"))
    assert os.environ["PEDTHROW_FIGURES"] == str(tmp_path / "nbval" / "02_average_vehicle")
    assert (tmp_path / "nbval" / "02_average_vehicle").is_dir()
    assert (folder / "fig1_suv_trajectory.png").is_file()  # the first notebook's stay


def test_a_test_that_is_not_a_notebook_is_left_alone(tmp_path, monkeypatch):
    monkeypatch.setattr(nbval_figures, "BUILD", tmp_path)
    monkeypatch.setenv("PEDTHROW_FIGURES", "somewhere")
    nbval_figures.pytest_runtest_setup(SimpleNamespace(path=Path("tests") / "test_x.py"))
    assert os.environ["PEDTHROW_FIGURES"] == "somewhere"
    assert not (tmp_path / "nbval").exists()


def test_make_nbval_loads_the_plugin():
    makefile = (Path(__file__).resolve().parents[2] / "Makefile").read_text(encoding="utf-8")
    nbval = makefile[makefile.index("NBVAL := ") :].split("\n\n", 1)[0]
    assert "-p tests.nbval_figures" in nbval and "--nbval " in nbval
