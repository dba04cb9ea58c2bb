"""pytest plugin for ``make nbval`` (``-p tests.nbval_figures``): the notebooks nbval re-executes
in one pytest process each save their figures and checks into a folder of their own,
``build/nbval/NAME/`` (``PEDTHROW_FIGURES``, emptied first), never into the committed
``figures/``.

nbval starts each notebook's kernel when the notebook's first cell is set up, in an
environment copied from this process's: the folder is set just before that.
"""

from __future__ import annotations

import os
import shutil

import pytest

from pedthrow.paths import BUILD


@pytest.hookimpl(tryfirst=True)
def pytest_runtest_setup(item):
    if item.path.suffix != ".ipynb":
        return
    out = BUILD / "nbval" / item.path.stem
    if os.environ.get("PEDTHROW_FIGURES") != str(out):
        shutil.rmtree(out, ignore_errors=True)
        out.mkdir(parents=True)
        os.environ["PEDTHROW_FIGURES"] = str(out)
