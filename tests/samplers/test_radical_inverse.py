"""Randomised radical inverses: prefixes of b^j points stratify into b^j intervals in
every base; a digit permutation changes digit k from digit k alone (permutedigits) or
from the digits up to k (owen); every value is uniform over seeds; the inverse radical
inverse used for Halton's pixel mapping."""
import numpy as np
import pytest

from gptrace.backend import UInt32, dr
from gptrace.samplers.hashing import mix32
from gptrace.samplers.radical_inverse import (PRIMES, base_table, inverse_radical_inverse,
                                              scrambled_radical_inverse)
from gptrace.validation.stats import chi2_test


def ri(a, base_index, seed, owen):
    a = np.asarray(a, np.uint32)
    return np.asarray(scrambled_radical_inverse(base_table(), UInt32(a),
                                                UInt32(np.full(len(a), base_index, np.uint32)),
                                                UInt32(seed), owen), np.float64)


@pytest.mark.parametrize("owen", [False, True])
def test01_prefixes_stratify(owen):
    """The first b^j indices (and those of an aligned later block) fill the b^j
    intervals of [0, 1) one each, for bases 2 to 7919."""
    for k, j in ((0, 12), (1, 7), (2, 5), (3, 4), (10, 2), (100, 1), (999, 1)):
        b = int(PRIMES[k])
        n = b ** j
        for start in (0, 3 * n):
            v = ri(np.arange(start, start + n), k, 12345, owen)
            assert np.array_equal(np.sort(np.floor(v * n).astype(np.int64)), np.arange(n)), b


def digits(v, b, count):
    """The first ``count`` base-b digits of values v."""
    return np.stack([np.floor(v * b ** (k + 1)).astype(np.int64) % b for k in range(count)])


@pytest.mark.parametrize("owen", [False, True])
def test02_digit_structure(owen):
    """Changing digit j of the index changes output digit j, leaves the digits before it
    and, with plain digit permutations, after it too."""
    rng = np.random.default_rng(2)
    for k in (1, 2):  # bases 3 and 5: six digits are exact in float32
        b = int(PRIMES[k])
        a = rng.integers(0, b ** 6, 2000)
        base = digits(ri(a, k, 777, owen), b, 6)
        for j in range(6):
        # add 1 to digit j, modulo b
            d = (a // b ** j) % b
            other = a - d * b ** j + ((d + 1) % b) * b ** j
            changed = digits(ri(other, k, 777, owen), b, 6)
            assert np.array_equal(changed[:j], base[:j])
            assert np.all(changed[j] != base[j])
            if not owen:
                assert np.array_equal(changed[j + 1:], base[j + 1:])


@pytest.mark.parametrize("owen", [False, True])
def test03_uniform_over_seeds(owen):
    """One index under 2^14 seeds gives values uniform on [0, 1) (chi-square on 63 bins)."""
    seeds = np.asarray(mix32(dr.arange(UInt32, 1 << 14) + 5))
    for k, a in ((0, 0), (1, 5), (4, 1234)):
        v = ri(np.full(len(seeds), a), k, seeds, owen)
        counts = np.histogram(v, bins=63, range=(0, 1))[0]
        assert chi2_test(counts, np.full(63, len(v) / 63))[2] > 1e-4, (k, a)


def test04_inverse_radical_inverse():
    """floor(phi_b(a) b^j) = v for a = inverse_radical_inverse(v, b, j), all v < b^j."""
    for b, j in ((2, 7), (3, 5)):
        v = np.arange(b ** j, dtype=np.uint32)
        a = np.asarray(inverse_radical_inverse(UInt32(v), b, j)).astype(np.int64)
        phi, f, x = np.zeros(len(a)), 1.0 / b, a.copy()
        for _ in range(j):
            phi += (x % b) * f
            x //= b
            f /= b
        assert np.array_equal(np.floor(phi * b ** j + 1e-9).astype(np.int64), v)
