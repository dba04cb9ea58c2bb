"""The one place that knows where the project's folders are.

The package is installed from ``src/`` in editable mode, so the project root is
two levels above this file. ``PEDTHROW_ROOT`` overrides it (for an installed copy
used with a checkout elsewhere).
"""

from __future__ import annotations

import os
from pathlib import Path

__all__ = ["BUILD", "DATA", "FIGURES", "NOTEBOOKS", "PUBLISHED", "ROOT"]

ROOT = Path(os.environ.get("PEDTHROW_ROOT", Path(__file__).resolve().parents[2]))
DATA = ROOT / "data"
PUBLISHED = DATA / "published"
FIGURES = ROOT / "figures"
NOTEBOOKS = ROOT / "notebooks"
BUILD = ROOT / "build"
