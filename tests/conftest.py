"""Shared test settings."""

import os

from hypothesis import HealthCheck, settings

# Deterministic property tests: the same examples on every run (no database, derandomised).
settings.register_profile(
    "pedthrow",
    derandomize=True,
    database=None,
    max_examples=200,
    deadline=None,
    suppress_health_check=[HealthCheck.too_slow],
)
settings.load_profile(os.environ.get("HYPOTHESIS_PROFILE", "pedthrow"))
