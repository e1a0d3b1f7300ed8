"""The base-2 scrambles: each is nested (an output bit depends only on the input bits
above it), so it keeps a (0, m, 2)-net a net; each scrambled number is uniform over
seeds; and the nested shuffle of an index maps every aligned block of 2^k onto one."""
import numpy as np
import pytest

from gptrace.backend import UInt32, dr
from gptrace.samplers.hashing import mix32, unit_float
from gptrace.samplers.owen import RANDOMIZATIONS, nested_uniform_scramble, scramble
from gptrace.samplers.sobol_matrices import sobol_bits
from gptrace.validation.stats import chi2_test

from .sequences import is_net


@pytest.mark.parametrize("randomization", RANDOMIZATIONS)
def test01_nested(randomization):
    """Flipping input bit j (counted from the top) never changes output bits above j."""
    rng = np.random.default_rng(1)
    x = rng.integers(0, 1 << 32, 4096, dtype=np.uint64).astype(np.uint32)
    seed = UInt32(rng.integers(0, 1 << 32, 4096, dtype=np.uint64).astype(np.uint32))
    base = np.asarray(scramble(UInt32(x), seed, randomization))
    for j in range(32):
        bit = np.uint32(1 << (31 - j))
        flipped = np.asarray(scramble(UInt32(x ^ bit), seed, randomization))
        above = np.uint32((0xFFFFFFFF << (32 - j)) & 0xFFFFFFFF) if j else np.uint32(0)
        assert np.array_equal(base & above, flipped & above), j
        assert np.all((base ^ flipped) & bit), j  # and the bit itself changes


@pytest.mark.parametrize("randomization", RANDOMIZATIONS)
def test02_keeps_nets(randomization):
    """The first 2^10 Sobol' points, each axis scrambled with its own seed, stay a
    (0, 10, 2)-net."""
    i = dr.arange(UInt32, 1024)
    for seed in (1, 2, 3):
        x = unit_float(scramble(sobol_bits(i, 0), UInt32(mix32(UInt32(seed))), randomization))
        y = unit_float(scramble(sobol_bits(i, 1), UInt32(mix32(UInt32(seed + 99))), randomization))
        assert is_net(np.asarray(x), np.asarray(y), 10)


@pytest.mark.parametrize("randomization", RANDOMIZATIONS)
def test03_uniform_over_seeds(randomization):
    """A fixed number scrambled with 2^16 seeds is uniform (chi-square on 64 bins)."""
    seeds = mix32(dr.arange(UInt32, 1 << 16) + 17)
    for x in (0, 0x80000000, 0x12345678):
        u = np.asarray(unit_float(scramble(UInt32(x), seeds, randomization)))
        counts = np.histogram(u, bins=64, range=(0, 1))[0]
        assert chi2_test(counts, np.full(64, len(u) / 64))[2] > 1e-4, x


def test04_index_shuffle_keeps_aligned_blocks():
    """nested_uniform_scramble of the indices of any aligned block of 2^k is an aligned
    block of 2^k (a bijection of it)."""
    for seed in (5, 6):
        for k in (0, 3, 8):
            for start in (0, 1 << k, 37 << k):
                idx = np.asarray(nested_uniform_scramble(dr.arange(UInt32, 1 << k) + start,
                                                         UInt32(mix32(UInt32(seed)))))
                lo = idx.min() >> k << k
                assert np.array_equal(np.sort(idx), lo + np.arange(1 << k))
