"""pedthrow.paths: which folder is a checkout, which checkout is built, and where outputs go."""

from pathlib import Path

import pytest

from pedthrow import paths


def make_checkout(root: Path, *, pyproject=True, vehicles=True, notebooks=True) -> Path:
    root.mkdir(parents=True, exist_ok=True)
    if pyproject:
        (root / "pyproject.toml").write_text("[project]\nname = 'pedthrow'\n")
    if vehicles:
        (root / "data").mkdir(exist_ok=True)
        (root / "data" / "vehicles.csv").write_text("name\n")
    if notebooks:
        (root / "notebooks").mkdir(exist_ok=True)
    return root


def test_a_checkout_has_pyproject_vehicles_and_notebooks(tmp_path):
    assert paths.is_checkout(make_checkout(tmp_path / "all"))


@pytest.mark.parametrize("missing", ["pyproject", "vehicles", "notebooks"])
def test_a_folder_missing_one_mark_of_a_checkout_is_not_one(tmp_path, missing):
    assert not paths.is_checkout(make_checkout(tmp_path / missing, **{missing: False}))


def test_pedthrow_root_names_the_checkout_as_given(tmp_path, monkeypatch):
    named = tmp_path / "somewhere" / ".." / "built"
    monkeypatch.setenv("PEDTHROW_ROOT", str(tmp_path / "not this one"))
    # the environment passed in is the one read, not the process's
    assert paths.find_checkout({"PEDTHROW_ROOT": str(named)}) == (tmp_path / "built").resolve()


def test_without_pedthrow_root_the_package_s_own_checkout_or_none():
    here = Path(paths.__file__).resolve().parents[2]
    expected = here if paths.is_checkout(here) else None
    assert paths.find_checkout({}) == expected
    assert paths.find_checkout({"PEDTHROW_ROOT": ""}) == expected


def test_an_output_folder_variable_moves_the_outputs(tmp_path, monkeypatch):
    default = tmp_path / "default"
    monkeypatch.delenv("PEDTHROW_TEST_FOLDER", raising=False)
    assert paths._folder("PEDTHROW_TEST_FOLDER", default) == default
    monkeypatch.setenv("PEDTHROW_TEST_FOLDER", "")
    assert paths._folder("PEDTHROW_TEST_FOLDER", default) == default
    monkeypatch.setenv("PEDTHROW_TEST_FOLDER", str(tmp_path / "x" / ".." / "moved"))
    assert paths._folder("PEDTHROW_TEST_FOLDER", default) == (tmp_path / "moved").resolve()


def test_without_an_environment_given_the_process_s_is_read(tmp_path, monkeypatch):
    monkeypatch.setenv("PEDTHROW_ROOT", str(tmp_path / "a" / ".." / "built"))
    assert paths.find_checkout() == (tmp_path / "built").resolve()
    monkeypatch.delenv("PEDTHROW_ROOT")
    assert paths.find_checkout() == paths.find_checkout({})


def test_pedthrow_root_is_expanded_from_home(tmp_path, monkeypatch):
    monkeypatch.setenv("HOME", str(tmp_path))
    assert paths.find_checkout({"PEDTHROW_ROOT": "~/co"}) == (tmp_path / "co").resolve()
    monkeypatch.setenv("PEDTHROW_TEST_FOLDER", "~/out")
    assert paths._folder("PEDTHROW_TEST_FOLDER", tmp_path) == (tmp_path / "out").resolve()


@pytest.mark.parametrize("where", ["data/VEHICLES.CSV", "DATA/vehicles.csv", "pyproject.TOML"])
def test_the_marks_of_a_checkout_are_the_exact_names(tmp_path, where):
    root = make_checkout(tmp_path / "co", pyproject=False, vehicles=False)
    (root / where).parent.mkdir(parents=True, exist_ok=True)
    (root / where).write_text("x\n")
    if where != "pyproject.TOML":
        (root / "pyproject.toml").write_text("[project]\n")
    else:
        (root / "data").mkdir(exist_ok=True)
        (root / "data" / "vehicles.csv").write_text("name\n")
    assert not paths.is_checkout(root)


def test_is_checkout_takes_a_string(tmp_path):
    assert paths.is_checkout(str(make_checkout(tmp_path / "co")))


def test_without_pedthrow_root_the_checkout_the_package_sits_in_is_found(tmp_path, monkeypatch):
    """The folder two levels above src/pedthrow, when it is a checkout; None when it is not."""
    root = make_checkout(tmp_path / "co")
    monkeypatch.setattr(paths, "__file__", str(root / "src" / "pedthrow" / "paths.py"))
    assert paths.find_checkout({}) == root.resolve()
    assert paths.find_checkout({"PEDTHROW_ROOT": ""}) == root.resolve()
    bare = tmp_path / "installed"
    bare.mkdir()
    monkeypatch.setattr(paths, "__file__", str(bare / "src" / "pedthrow" / "paths.py"))
    assert paths.find_checkout({}) is None
