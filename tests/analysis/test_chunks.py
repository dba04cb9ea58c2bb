"""pedthrow.analysis.reconstruct in chunks: the same seed gives the same numbers whatever the
chunk size, memory is bounded (the per-sample arrays hold the first RETAIN samples, the
percentiles over more come from float32 speeds), and the percentiles are those of every
accepted sample."""

import numpy as np
import pytest

import pedthrow.analysis.reconstruct as rec
from pedthrow.analysis.reconstruct import BLOCK, reconstruct
from tests.cases import APPENDIX_B_RANGES

CASE = APPENDIX_B_RANGES


@pytest.mark.parametrize("chunk", [1, 3000, BLOCK, 5 * BLOCK + 1, 10**6])
def test_chunk_size_changes_nothing(chunk):
    """Every chunk size, a whole number of seeded blocks, gives the same samples bit for bit."""
    n = 3 * BLOCK + 123  # a partial last block
    ref = reconstruct(18.76, **CASE, samples=n, seed=11)
    r = reconstruct(18.76, **CASE, samples=n, seed=11, chunk=chunk)
    assert np.array_equal(r.speed_kmh, ref.speed_kmh, equal_nan=True)
    assert all(np.array_equal(r.draws[k], ref.draws[k]) for k in ref.draws)
    assert r.percentiles == ref.percentiles and r.percentile_se == ref.percentile_se
    assert r.reasons == ref.reasons and r.extremes == ref.extremes


def test_each_block_has_its_own_generator_from_one_seed_sequence():
    """The draws of block k are those of the k-th generator spawned from SeedSequence(seed):
    a run of more samples starts with the samples of a shorter one."""
    short = reconstruct(18.76, **CASE, samples=BLOCK, seed=3)
    longer = reconstruct(18.76, **CASE, samples=2 * BLOCK + 5, seed=3)
    assert np.array_equal(longer.speed_kmh[:BLOCK], short.speed_kmh, equal_nan=True)
    seq = np.random.SeedSequence(3).spawn(3)
    rng = np.random.default_rng(seq[1])  # block 1: the inputs in their fixed order
    first = {k: CASE[k].sample(rng, BLOCK, k) for k in rec.ORDER if hasattr(CASE.get(k), "kind")}
    for k in ("impact_angle", "restitution", "impulse_ratio", "ground_drag", "launch_height"):
        assert np.array_equal(longer.draws[k][BLOCK : 2 * BLOCK], first[k]), k


def test_percentiles_beyond_the_retained_samples(monkeypatch):
    """Above RETAIN samples the per-sample arrays hold the first RETAIN, the percentiles are
    those of every accepted sample (float32 speeds, so within 1e-7 relative of float64), and
    do not depend on the chunk size."""
    n = 2 * BLOCK + 77
    full = reconstruct(18.76, **CASE, samples=n, seed=5)  # everything retained
    monkeypatch.setattr(rec, "RETAIN", 1000)
    a = reconstruct(18.76, **CASE, samples=n, seed=5)
    b = reconstruct(18.76, **CASE, samples=n, seed=5, chunk=1)
    assert a.retained == 1000 and a.speed_kmh.size == 1000 and a.draws["restitution"].size == 1000
    assert np.array_equal(a.speed_kmh, full.speed_kmh[:1000], equal_nan=True)
    assert a.percentiles == b.percentiles and a.percentile_se == b.percentile_se
    v = np.sort(full.speed_kmh[full.valid]).astype(np.float32).astype(float)
    for q in (5, 50, 95):
        assert a.percentiles[q] == pytest.approx(np.percentile(v, q), rel=1e-12)
        assert a.percentiles[q] == pytest.approx(full.percentiles[q], rel=1e-7)
        assert a.percentile_se[q] == pytest.approx(full.percentile_se[q], rel=1e-5, abs=1e-6)
    assert a.accepted == full.accepted and a.reasons == full.reasons
    # the extreme samples (the bounds' starts) are the whole run's, not the retained ones'
    assert a.extremes == full.extremes
    lowest = np.nanmin(full.speed_kmh)
    assert a.extremes["low"][0][0] == lowest


def test_memory_is_bounded_by_retain_and_four_bytes_a_sample(monkeypatch):
    """The result holds at most RETAIN samples per array; above that only the accepted
    speeds are kept for the percentiles, as float32."""
    monkeypatch.setattr(rec, "RETAIN", 500)
    tally = rec._Tally(10**6, ["restitution"], {"fraction": False, "launch_angle": False})
    assert tally.speed.size == tally.theta.size == tally.draws["restitution"].size == 500
    assert tally.store.dtype == np.float32 and tally.store.size == 10**6
    small = rec._Tally(400, ["restitution"], {"fraction": False, "launch_angle": False})
    assert small.store is None and small.speed.size == 400


def test_a_progress_bar_counts_samples_on_stderr_and_leaves_no_line(monkeypatch, capsys):
    """``progress=True``: after the first chunk a tqdm bar on stderr counts samples (its
    unit ``sample``), and it is cleared when the run ends (nothing on stdout)."""
    monkeypatch.setattr(rec, "BLOCK", 100)
    reconstruct(18.76, **CASE, samples=200, seed=3, chunk=1, progress=True)
    out, err = capsys.readouterr()
    assert out == ""
    assert "100/200 [" in err and "sample/s]" in err and "it/s" not in err
    assert err.endswith("\r")
