"""Fixtures shared by the command-line tests."""

import pytest


class ReconstructionStopped(Exception):
    """Raised by the stand-in reconstruction of :func:`reconstruct_calls`."""


@pytest.fixture
def reconstruct_calls(monkeypatch):
    """Replace ``pedthrow.analysis.reconstruct.reconstruct`` by a stand-in that records each
    call as ``(throw_distance, keyword arguments)`` and stops the command there
    (:class:`ReconstructionStopped`): what a command passes on, without a Monte Carlo run."""
    import pedthrow.analysis.reconstruct as rec

    seen = []

    def recorded(throw_distance, **kw):
        seen.append((throw_distance, kw))
        raise ReconstructionStopped

    monkeypatch.setattr(rec, "reconstruct", recorded)
    return seen
