"""Sample generators. ``independent``: one PCG32 stream per wavefront lane.

Seeding follows Mitsuba's ``independent`` sampler: lane ``i`` of a pass with seed ``s``
gets ``PCG32(initstate, initseq) = sample_tea_32(s, i)``, so every (seed, lane) pair has
its own decorrelated state and stream. The same seed gives a bit-identical pass; distinct
seeds give independent passes.
"""
from __future__ import annotations

from .backend import PCG32, Array2f, Float, UInt32, dr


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


class IndependentSampler:
    """Uniform, independent samples in [0, 1) from PCG32 (O'Neill 2014)."""

    DRJIT_STRUCT = {"rng": PCG32}  # symbolic loops carry the generator state

    def __init__(self, sample_count: int = 4, seed: int = 0):
        if sample_count < 1:
            raise ValueError(f"sampler: sample_count must be >= 1 (got {sample_count})")
        self.sample_count = int(sample_count)
        self.base_seed = int(seed)
        self.rng: PCG32 | None = None

    def seed(self, seed: int, wavefront_size: int) -> None:
        """Start a pass of ``wavefront_size`` lanes; the seed is opaque so that new seeds
        reuse the compiled kernel."""
        s = dr.opaque(UInt32, (self.base_seed + int(seed)) & 0xFFFFFFFF)
        lane = dr.arange(UInt32, wavefront_size)
        v0, v1 = sample_tea_32(s + dr.zeros(UInt32, wavefront_size), lane)
        self.rng = PCG32(wavefront_size, v0, v1)

    def next_1d(self) -> Float:
        return self.rng.next_float32()

    def next_2d(self) -> Array2f:
        u1 = self.rng.next_float32()
        u2 = self.rng.next_float32()
        return Array2f(u1, u2)
