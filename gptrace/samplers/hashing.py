"""Hash-based randomisation shared by the stratified and low-discrepancy samplers.

- :func:`mix32`: Wellons' ``lowbias32`` integer finaliser (C. Wellons, "Prospecting for
  hash functions", 2018), a bijection of 32-bit words with full avalanche.
- :func:`hash_words`: several 32-bit words (seed, pixel, dimension, ...) to one.
- :func:`permute`: element ``i`` of the pseudo-random permutation of ``[0, n)`` chosen by
  ``seed``: Kensler's hashed permutation ("Correlated Multi-Jittered Sampling", Pixar
  technical memo 13-01, 2013, listing 3), by cycle walking; Mitsuba's ``permute_kensler``
  and pbrt-v4's ``PermutationElement`` are the same function.
- :func:`unit_float`: 32 random bits to a float in [0, 1).
"""
from __future__ import annotations

import numpy as np

from gptrace.backend import Float, UInt32, dr


def mix32(x: UInt32) -> UInt32:
    x = UInt32(x)
    x ^= x >> 16
    x *= 0x7FEB352D
    x ^= x >> 15
    x *= 0x846CA68B
    x ^= x >> 16
    return x


def hash_words(*words) -> UInt32:
    """One 32-bit hash of ``words`` (UInt32 arrays or ints); each word is mixed in after
    the previous ones, so the order matters and equal words in other places differ."""
    h = UInt32(0x9E3779B9)
    for w in words:
        h = mix32(h ^ UInt32(w & 0xFFFFFFFF if isinstance(w, int) else w)) + 0x632BE5AB
    return mix32(h)


#: The largest float32 below 1.
ONE_MINUS_EPSILON = float(np.nextafter(np.float32(1), np.float32(0)))


def unit_float(bits: UInt32) -> Float:
    """The top 24 bits as a float in [0, 1 - 2^-24]: exact in float32, never 1."""
    return Float(bits >> 8) * (1.0 / (1 << 24))


def in_stratum(stratum, offset: Float, count: int) -> Float:
    """``(stratum + offset) / count`` for an offset in [0, 1), kept below 1 (float32
    rounding of the sum can reach ``count``)."""
    return dr.minimum((Float(stratum) + offset) * (1.0 / count), ONE_MINUS_EPSILON)


def _kensler_round(i: UInt32, w, p: UInt32) -> UInt32:
    # Every step is a bijection of the low bits selected by the mask w (an xor, a
    # multiplication by an odd number, or an xor-shift to the right), so the round
    # permutes [0, w].
    i ^= p
    i *= 0xE170893D
    i ^= p >> 16
    i ^= (i & w) >> 4
    i ^= p >> 8
    i *= 0x0929EB3F
    i ^= p >> 23
    i ^= (i & w) >> 1
    i *= (p >> 27) | 1
    i *= 0x6935FA69
    i ^= (i & w) >> 11
    i *= 0x74DCB303
    i ^= (i & w) >> 2
    i *= 0x9E501CC3
    i ^= (i & w) >> 2
    i *= 0xC860A3DF
    i &= w
    i ^= i >> 5
    return i


def _mask(n):
    """The smallest 2^k - 1 >= n - 1 (n an int or a UInt32 array)."""
    if isinstance(n, int):
        return (1 << max(n - 1, 0).bit_length()) - 1
    w = UInt32(n) - 1
    for s in (1, 2, 4, 8, 16):
        w |= w >> s
    return w


@dr.syntax
def permute(i: UInt32, n, seed: UInt32) -> UInt32:
    """Element ``i`` (in [0, n)) of the permutation of ``[0, n)`` selected by ``seed``;
    ``n`` is an int or a per-lane UInt32 (>= 1)."""
    seed = UInt32(seed)
    if not isinstance(n, int):
        # Dr.Jit's LLVM kernels divide whole packets: lanes past the end of the array
        # (and lanes a symbolic loop has masked off) must not hold a divisor of 0.
        n = dr.maximum(UInt32(n), 1)
    w = _mask(n)
    i = _kensler_round(UInt32(i), w, seed)
    # Cycle walking: a round permutes [0, w], and repeating it from a value >= n ends
    # in [0, n) (fewer than two rounds on average, as w < 2n).
    while i >= n:
        i = _kensler_round(i, w, seed)
    # A rotation by the seed; reducing the seed first keeps i + seed from wrapping
    # around 2^32, which would break the bijection.
    return (i + seed % n) % n
