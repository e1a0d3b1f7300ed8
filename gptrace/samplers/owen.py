"""Randomisations of base-2 digits (32-bit fixed-point numbers in [0, 1)).

A *nested* scramble (Owen 1995, "Randomly permuted (t,m,s)-nets and (t,s)-sequences")
flips each bit of a number with a probability-1/2 choice that depends only on the bits
above it; it maps every elementary interval onto an elementary interval of the same
shape, so a (t, m, s)-net stays one, and over random seeds every scrambled point is
uniform in [0, 1). The scrambles here differ in how the choices are drawn:

- ``owen``: one hash per bit of the bits above it (pbrt-v4's ``OwenScrambler``); exact;
- ``fastowen``: Burley's hash-based form ("Practical Hash-based Owen Scrambling", JCGT
  9(4), 2020): reverse the bits, apply a Laine–Karras permutation (each bit changed only
  by the bits below it), reverse back; the hash is Vegdahl's improved one (2021), as in
  pbrt-v4's ``FastOwenScrambler``;
- ``permutedigits``: a random digital shift, one xor for all bits (Kollig and Keller,
  "Efficient multidimensional sampling", Eurographics 2002); it keeps nets too, but
  every point of a set moves by the same low bits.

:func:`nested_uniform_scramble` applied to a sample *index* is Burley's shuffle: its
output bits depend only on the input bits above them, so the first 2^k indices map onto
one aligned block of 2^k, and every power-of-two prefix of a (0, 2)-sequence stays a
(0, m, 2)-net in the shuffled order.
"""
from __future__ import annotations

from gptrace.backend import UInt32, dr

from .hashing import mix32

RANDOMIZATIONS = ("fastowen", "owen", "permutedigits")


def laine_karras(x: UInt32, seed: UInt32) -> UInt32:
    """A permutation of 32-bit words in which bit j depends only on bits < j and on the
    seed (Vegdahl's constants; a multiplication by an even number carries bits upwards
    only, one by an odd number is a bijection)."""
    x = UInt32(x)
    x ^= x * 0x3D20ADEA
    x += seed
    x *= (UInt32(seed) >> 16) | 1
    x ^= x * 0x05526C56
    x ^= x * 0x53A22864
    return x


def nested_uniform_scramble(x: UInt32, seed: UInt32) -> UInt32:
    """Burley's hash-based Owen scramble of a 32-bit fixed-point number."""
    return dr.brev(laine_karras(dr.brev(UInt32(x)), seed))


def owen_scramble(x: UInt32, seed: UInt32) -> UInt32:
    """Owen's scramble with one hashed choice per bit: bit 31 - b flips when bit b of a
    hash of the b bits above it (and the seed) is set."""
    x = UInt32(x)
    seed = UInt32(seed)
    x ^= (seed & 1) << 31
    for b in range(1, 32):
        above = x & (0xFFFFFFFF << (32 - b) & 0xFFFFFFFF)
        flip = (mix32(above ^ seed) >> b) & 1
        x ^= flip << (31 - b)
    return x


def scramble(x: UInt32, seed: UInt32, randomization: str) -> UInt32:
    """``x`` randomised by ``randomization`` (one of :data:`RANDOMIZATIONS`)."""
    if randomization == "fastowen":
        return nested_uniform_scramble(x, seed)
    if randomization == "owen":
        return owen_scramble(x, seed)
    if randomization == "permutedigits":
        return UInt32(x) ^ seed
    raise ValueError(f"unknown randomization {randomization!r}")
