"""Radical inverses in prime bases, randomised digit by digit.

The radical inverse of ``a = sum_k d_k b^k`` in base b is ``phi_b(a) = sum_k d_k
b^-(k+1)`` (the digits mirrored about the radix point; Halton 1964). The randomised forms
replace digit k by ``pi_k(d_k)`` for a random permutation pi_k of the b digits, and take
every digit position that a 32-bit index can fill, zeros beyond the last digit of ``a``
included (a permuted 0 is not 0):

- ``permutedigits``: pi_k chosen by (seed, k) (Faure's and Braaten–Weller's random digit
  permutations, as pbrt-v4's ``ScrambledRadicalInverse``);
- ``owen``: pi_k chosen by (seed, k, the digits already produced), Owen's nested
  scramble in base b (pbrt-v4's ``OwenScrambledRadicalInverse``).

Either keeps the stratification of Halton prefixes (a permutation of the digits at one
position maps intervals of b^-k onto intervals of b^-k) and makes every value uniform
over seeds. An index has n digits per base, the most with b^n <= 2^23; the value is the
centre of its cell of b^-n, rounded down to a multiple of 2^-24, which float32 holds
exactly and which never leaves the cell's intervals of b^-k (its distance to their
edges is at least b^-n / 2 >= 2^-24). The index's digits past the n-th choose the
permutations (they enter the seed), so indices b^n apart are not the same number.
The digit counts are per base and the base is per lane, so the digit loop is a symbolic
loop.
"""
from __future__ import annotations

import math

import numpy as np

from gptrace import param
from gptrace.backend import Float, UInt32, dr

from .hashing import hash_words, permute

#: pbrt-v4's ``PrimeTableSize``: how many dimensions have their own base.
PRIME_COUNT = 1000


def first_primes(count: int) -> np.ndarray:
    limit = int(count * (math.log(count) + math.log(math.log(count)))) + 10
    sieve = np.ones(limit, dtype=bool)
    sieve[:2] = False
    for p in range(2, int(limit ** 0.5) + 1):
        if sieve[p]:
            sieve[p * p::p] = False
    return np.flatnonzero(sieve)[:count].astype(np.uint32)


PRIMES = first_primes(PRIME_COUNT)
#: Digits of base b that set a value: the most n with b^n <= 2^23.
DIGITS = np.array([math.floor(23 / math.log2(int(b)) + 1e-12) for b in PRIMES], np.uint32)
#: b^n, and 2^24 / b^n (which maps a value's cell centre to 24-bit fixed point).
BLOCK = np.array([int(b) ** int(n) for b, n in zip(PRIMES, DIGITS)], np.uint32)
SCALE = np.array([2.0 ** 24 / int(q) for q in BLOCK], np.float64)

Float64 = dr.float64_array_t(Float)


def base_table() -> param.Table:
    """The bases on the device, a row each: ``primes``, ``digits``, ``block``, ``scale``
    (:data:`PRIMES`, :data:`DIGITS`, :data:`BLOCK`, :data:`SCALE`)."""
    return param.Table(primes=(UInt32, PRIMES), digits=(UInt32, DIGITS),
                       block=(UInt32, BLOCK), scale=(Float64, SCALE))


@dr.syntax
def scrambled_radical_inverse(bases: param.Table, a: UInt32, base_index: UInt32,
                              seed: UInt32, owen: bool) -> Float:
    """``phi_b(a)`` with permuted digits, b the prime number ``base_index`` (per lane)
    of ``bases`` (:func:`base_table`); ``owen`` selects nested permutations
    (trace-time)."""
    # Lanes a symbolic loop has masked off gather 0, and Dr.Jit's LLVM kernels divide
    # whole packets, lanes past the array's end included: none may divide by 0.
    base = dr.maximum(bases.gather("primes", base_index), 2)
    count = bases.gather("digits", base_index)
    block = dr.maximum(bases.gather("block", base_index), 2)
    scale = bases.gather("scale", base_index)
    a = UInt32(a)
    high = a // block
    a = a - high * block
    seed = hash_words(seed, high)
    mirrored = dr.zeros(UInt32, dr.width(a))  # the permuted digits, most significant first
    k = dr.zeros(UInt32, dr.width(a))
    while k < count:
        rest = a // base
        digit = a - rest * base
        if dr.hint(owen, mode="scalar"):
            digit_seed = hash_words(seed, k, mirrored)
        else:
            digit_seed = hash_words(seed, k)
        mirrored = mirrored * base + permute(digit, base, digit_seed)
        a = rest
        k += 1
    # floor() is exact here: the product is an odd multiple of 1/2 for b = 2 and at
    # least 2^-23 away from an integer otherwise.
    return Float(dr.floor((Float64(mirrored) + 0.5) * scale)) * (1.0 / (1 << 24))


def inverse_radical_inverse(value: UInt32, base: int, digits: int) -> UInt32:
    """The index whose ``digits`` base-``base`` digits, mirrored, are those of
    ``value``: ``floor(phi_b(a) b^digits) = value`` for ``a < b^digits``."""
    value = UInt32(value)
    index = dr.zeros(UInt32, dr.width(value))
    for _ in range(digits):
        index = index * base + value % base
        value = value // base
    return index
