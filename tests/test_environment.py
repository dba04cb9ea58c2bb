"""environment.yml, pyproject.toml and requirements.lock pin the same packages and versions."""

import re
import tomllib

from pedthrow.paths import ROOT

DESIGN_CARD = {
    "jupyterlab",
    "numpy",
    "scipy",
    "pandas",
    "matplotlib",
    "seaborn",
    "papermill",
    "nbval",
    "jupytext",
    "pytest",
    "hypothesis",
    "ipykernel",
}


def _norm(name):
    return re.sub(r"[-_.]+", "-", name).lower()


def _pyproject():
    meta = tomllib.loads((ROOT / "pyproject.toml").read_text())["project"]
    specs = list(meta["dependencies"]) + [
        d for g in meta["optional-dependencies"].values() for d in g
    ]
    out = {}
    for spec in specs:
        name, version = spec.split("==")
        out[_norm(name)] = version
    return out


def _lock():
    out = {}
    for line in (ROOT / "requirements.lock").read_text().splitlines():
        if line and not line.startswith("#"):
            name, version = line.split("==")
            out[_norm(name)] = version
    return out


def _environment_yml():
    out = {}
    for line in (ROOT / "environment.yml").read_text().splitlines():
        m = re.match(r"^\s+- ([A-Za-z0-9_.-]+)=([0-9][^\s#]*)", line)
        if m:
            out[_norm(m.group(1))] = m.group(2)
    return out


def test_pyproject_pins_every_dependency_exactly():
    assert all(v for v in _pyproject().values())


def test_three_files_agree():
    pyproject, lock, env = _pyproject(), _lock(), _environment_yml()
    env.pop("python")
    assert set(env) == set(pyproject)
    for name, version in pyproject.items():
        assert lock.get(name) == version, f"{name}: pyproject {version}, lock {lock.get(name)}"
        assert env[name] == version, f"{name}: pyproject {version}, environment.yml {env[name]}"


def test_design_card_packages_are_all_there():
    assert DESIGN_CARD <= set(_pyproject())


def test_python_version():
    assert "python=3.11" in (ROOT / "environment.yml").read_text()
    assert (
        tomllib.loads((ROOT / "pyproject.toml").read_text())["project"]["requires-python"]
        == ">=3.11"
    )
