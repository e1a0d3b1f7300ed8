"""The hash-based building blocks of the samplers: Kensler's permutation is a bijection
of [0, n) for constant and per-lane n, chosen uniformly enough that every element's
image is uniform over seeds; the word hash and the float conversion."""
import numpy as np

from gptrace.backend import UInt32, dr
from gptrace.samplers.hashing import ONE_MINUS_EPSILON, hash_words, in_stratum, mix32, permute, unit_float
from gptrace.validation.stats import chi2_test


def test01_permute_is_a_bijection():
    """For n = 1..70 and 50 seeds each, i -> permute(i, n, seed) permutes [0, n); also
    with n per lane; and a seed near 2^32 (where i + seed would wrap) too."""
    for n in range(1, 71):
        seeds = np.arange(50, dtype=np.uint32) * 0x9E3779B9
        i = np.tile(np.arange(n, dtype=np.uint32), len(seeds))
        s = np.repeat(seeds, n)
        p = np.asarray(permute(UInt32(i), n, UInt32(s))).reshape(len(seeds), n)
        assert all(np.array_equal(np.sort(row), np.arange(n)) for row in p), n
    n = np.repeat(np.arange(1, 40, dtype=np.uint32), 39)
    i = np.tile(np.arange(39, dtype=np.uint32), 39)
    keep = i < n
    p = np.asarray(permute(UInt32(i[keep]), UInt32(n[keep]), UInt32(12345)))
    start = 0
    for m in range(1, 40):
        assert np.array_equal(np.sort(p[start:start + m]), np.arange(m))
        start += m
    q = np.asarray(permute(dr.arange(UInt32, 3), 3, UInt32(0xFFFFFFFF)))
    assert sorted(q.tolist()) == [0, 1, 2]


def test02_permute_uniform_over_seeds():
    """Over 2^15 seeds, the image of each element of [0, 7) is uniform (chi-square)."""
    seeds = UInt32(mix32(dr.arange(UInt32, 1 << 15)))
    for i in range(7):
        p = np.asarray(permute(UInt32(i), 7, seeds))
        counts = np.bincount(p, minlength=7)
        assert chi2_test(counts, np.full(7, len(p) / 7))[2] > 1e-4, i


def test03_hash_and_floats():
    """hash_words depends on every word and on their order; unit_float and in_stratum
    stay in [0, 1)."""
    x = dr.arange(UInt32, 1000)
    a, b = np.asarray(hash_words(x, 7)), np.asarray(hash_words(7, x))
    assert len(np.unique(a)) == 1000
    assert np.flatnonzero(a == b).tolist() == [7]  # only where the words are the same
    assert np.asarray(hash_words(x, 7, 0)).tolist() != a.tolist()
    assert float(unit_float(UInt32(0xFFFFFFFF))[0]) == ONE_MINUS_EPSILON
    assert float(in_stratum(UInt32(8), unit_float(UInt32(0xFFFFFFFF)), 9)[0]) < 1
