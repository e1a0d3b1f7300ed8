"""``halton``: the prime tables; stratified prefixes in each dimension pair's bases;
pbrt-v4's mapping of sequence indices to pixels (with the film size) and its 128-pixel
tiles randomised apart; dimensions past the prime table; the error slope (the shared
properties: test_sequence.py)."""
import math

import numpy as np
import pytest

from gptrace.errors import SceneError
from gptrace.loader import load_plugin
from gptrace.samplers.halton import HaltonSampler
from gptrace.samplers.radical_inverse import BLOCK, DIGITS, PRIMES, SCALE

from .sequences import check_error_slope, draw, lanes, make, one_per_box

SPEC = {"type": "halton"}


def test01_parameters_and_tables():
    """randomization: permutedigits (default) or owen. The tables: the first 1000 primes
    and, per base, the n digits that set a value (b^n <= 2^23 < b^(n+1))."""
    s = load_plugin(SPEC)
    assert isinstance(s, HaltonSampler) and s.randomization == "permutedigits"
    assert load_plugin({**SPEC, "randomization": "owen"}).randomization == "owen"
    with pytest.raises(SceneError, match="randomization 'fastowen'"):
        load_plugin({**SPEC, "randomization": "fastowen"})
    assert PRIMES[:6].tolist() == [2, 3, 5, 7, 11, 13] and PRIMES[-1] == 7919
    assert all(math.isqrt(int(p)) ** 2 != p and all(int(p) % q for q in range(2, math.isqrt(int(p)) + 1))
               for p in PRIMES[::37])
    for b, n, block, scale in zip(PRIMES.tolist(), DIGITS.tolist(), BLOCK.tolist(), SCALE.tolist()):
        assert block == b ** n <= 1 << 23 < b ** (n + 1) and scale == 2.0 ** 24 / block


@pytest.mark.parametrize("randomization", ["permutedigits", "owen"])
@pytest.mark.parametrize("film", [None, (40, 30)])
def test02_prefixes_stratify(randomization, film):
    """For every pixel (of a 40 x 30 film, or without a film size): the first
    b1^i b2^j samples of the dimension pair of bases (b1, b2) fall one per box of
    b1^-i x b2^-j, for the pixel pair (2, 3) and the next pairs (5, 7), (11, 13)."""
    s = make({**SPEC, "randomization": randomization}, film)
    spp = 450
    pixels = 12
    pixel = np.repeat(np.arange(0, 40 * 30, 100)[:pixels], spp)
    index = np.tile(np.arange(spp), pixels)
    u = draw(s, pixel, index, pattern="222")
    for p in range(pixels):
        v = u[:, p * spp:(p + 1) * spp]
        for a, (b1, b2) in zip((0, 2, 4), ((2, 3), (5, 7), (11, 13))):
            for n1 in (1, b1, b1 * b1):
                for n2 in (1, b2, b2 * b2):
                    if n1 * n2 <= spp:
                        k = n1 * n2
                        assert one_per_box(v[a, :k], v[a + 1, :k], n1, n2), (p, a, n1, n2)


def radical_inverse(a, base):
    a = a.astype(np.int64)
    out, f = np.zeros(len(a)), 1.0 / base
    while np.any(a):
        out += (a % base) * f
        a //= base
        f /= base
    return out


def test03_pixel_mapping():
    """With the film size, sample s of pixel (x, y) is the index a = o(x, y) + s 2^e2 3^e3
    whose mirrored digits spell the pixel: floor(phi_2(a) 2^e2) = x mod 2^e2 and
    floor(phi_3(a) 3^e3) = y mod 3^e3 (pbrt-v4's enumeration); pixels own disjoint
    indices."""
    W, H, spp = 20, 10, 4
    s = make(SPEC, film=(W, H))
    s2, s3 = s.scales
    assert (s2, s3) == (32, 27) and s.exponents == (5, 3)
    pixel, index = lanes(W * H, spp)
    draw(s, pixel, index, pattern="")
    a = np.asarray(s.index)
    assert len(np.unique(a)) == len(a)
    x, y = pixel % W, pixel // W
    assert np.array_equal(np.floor(radical_inverse(a, 2) * s2 + 1e-9), x % s2)
    assert np.array_equal(np.floor(radical_inverse(a, 3) * s3 + 1e-9), y % s3)
    assert np.array_equal(a // (s2 * s3), index)


def test04_tiles_randomised_apart():
    """Pixels 128 apart share their sequence indices (pbrt-v4's 128-pixel tiles, where
    they share their numbers too) but not their randomisation: their numbers differ at
    every address, and over 256 seeds the numbers of one address in the two tiles are
    uncorrelated (|r| < 5 / 16). Within one seed they stay related: in base 2 a digit
    permutation is an xor, the same for every index."""
    s = make(SPEC, film=(300, 2))
    pixel, index = np.array([5, 133]).repeat(4), np.tile(np.arange(4), 2)
    u = np.stack([draw(s, pixel, index, seed=k, pattern="22") for k in range(256)])
    a, b = u[:, :, :4], u[:, :, 4:]
    assert not np.any(a == b)
    for k in range(4):
        for i in range(4):
            assert abs(np.corrcoef(a[:, k, i], b[:, k, i])[0, 1]) < 5 / 16, (k, i)


def test05_past_the_prime_table():
    """Dimension 1000 reuses base 5 (dimension 2's) with another randomisation: its
    prefixes stratify into 5^2 and it is uncorrelated with dimension 2."""
    s = make(SPEC)
    pixel, index = lanes(64, 25)
    u2 = draw(s, pixel, index, dimension=2, pattern="1")[0]
    u1000 = draw(s, pixel, index, dimension=1000, pattern="1")[0]
    for p in range(64):
        assert one_per_box(u1000[p * 25:(p + 1) * 25], np.zeros(25), 25, 1)
    assert abs(np.corrcoef(u2, u1000)[0, 1]) < 5 / np.sqrt(len(u2))


def test06_error_slope():
    """Measured slopes: -0.98 (dimensions 0-1) and -0.92 (2-3, bases 5 and 7) per
    pixel without a film size; -1.03 and -0.98 on an 8 x 8 film over 16 seeds; the
    Halton rate O(log^2 n / n)."""
    counts = [4, 16, 64, 256, 1024]
    check_error_slope(SPEC, counts, -1.1, -0.85)
    check_error_slope(SPEC, counts, -1.1, -0.85, film=(8, 8), pixels=64, seeds=16)
