"""``independent``: uniform, independent samples in [0, 1) from PCG32 (O'Neill 2014).

Each (seed, pixel, sample index) has its own generator, seeded by hashing the three with
the Tiny Encryption Algorithm, as Mitsuba's ``independent`` sampler seeds per lane
(``src/samplers/independent.cpp``); the dimension is the position in that generator's
stream. A sample therefore does not depend on the pass it is drawn in.
"""
from __future__ import annotations

from gptrace.backend import PCG32, Array2f, Float, Int64, UInt32, dr
from gptrace.registry import register

from .sampler import Sampler


def sample_tea_32(v0: UInt32, v1: UInt32, rounds: int = 4) -> tuple[UInt32, UInt32]:
    """The Tiny Encryption Algorithm used as a hash (Zafar et al., "GPU random numbers via
    the tiny encryption algorithm", HPG 2010): two decorrelated 32-bit words from (v0, v1)."""
    v0, v1 = UInt32(v0), UInt32(v1)
    total = UInt32(0)
    for _ in range(rounds):
        total += 0x9E3779B9
        v0 += ((v1 << 4) + 0xA341316C) ^ (v1 + total) ^ ((v1 >> 5) + 0xC8013EA4)
        v1 += ((v0 << 4) + 0xAD90777D) ^ (v0 + total) ^ ((v0 >> 5) + 0x7E95761E)
    return v0, v1


@register("sampler", "independent")
class IndependentSampler(Sampler):
    DRJIT_STRUCT = {"rng": PCG32}  # symbolic loops carry the generator state

    def __init__(self, props=None):
        super().__init__(props)
        self.rng: PCG32 | None = None

    def start(self, seed, pixel: UInt32, sample_index: UInt32, dimension: int = 0) -> None:
        s = self.seed_word(seed)
        key, stream = sample_tea_32(s + dr.zeros(UInt32, dr.width(pixel)), pixel)
        state, seq = sample_tea_32(key ^ sample_index, stream)
        # seed() rather than the constructor, which would add each lane's position in the
        # array to both words: the stream must not depend on where a sample sits.
        self.rng = PCG32(dr.width(pixel))
        self.rng.seed(state, seq)
        if dimension:
            self.rng += dr.opaque(Int64, dimension)  # skip ahead in O(log n) (Brown 1994)

    def next_1d(self) -> Float:
        return self.rng.next_float32()

    def next_2d(self) -> Array2f:
        u1 = self.rng.next_float32()
        u2 = self.rng.next_float32()
        return Array2f(u1, u2)
