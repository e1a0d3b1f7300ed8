"""``stratified``: jittered sampling, one sample per stratum (Mitsuba's
``src/samplers/stratified.cpp``).

The ``sample_count`` N is rounded up to a square r^2 (with Mitsuba's warning). Each run
of N consecutive sample indices of a pixel is one stratified set: for a 1D draw, sample
``j`` takes stratum ``pi(j)`` of N, for a 2D draw cell ``pi(j)`` of the r x r grid, with
``pi`` a random permutation of [0, N) drawn per (pixel, dimension, run) so that
dimensions are not correlated, and a uniform position inside (``jitter``, default true;
without it the cell centre, a biased deterministic pattern as in Mitsuba).
"""
from __future__ import annotations

import math

from gptrace.backend import Array2f, Float, UInt32
from gptrace.registry import register

from .hashing import in_stratum, permute
from .sequence import SequenceSampler, round_sample_count


@register("sampler", "stratified")
class StratifiedSampler(SequenceSampler):
    CONFIG = ("sample_count", "resolution", "use_jitter")

    def configure(self, props) -> None:
        self.use_jitter = props.bool("jitter", True)
        self.resolution = math.isqrt(self.sample_count - 1) + 1
        round_sample_count(self, props, self.resolution ** 2,
                          "sample count should be square and power of two, rounding to")

    def stratum(self, d: UInt32) -> UInt32:
        """The stratum of this lane's sample in its run's permutation for dimension d."""
        n = self.sample_count
        return permute(self.index % n, n, self.dimension_seed(d, self.index // n))

    def offset(self, d: UInt32, salt: int) -> Float:
        return self.jitter(d, salt) if self.use_jitter else Float(0.5)

    def sample_1d(self, d: UInt32) -> Float:
        return in_stratum(self.stratum(d), self.offset(d, 0), self.sample_count)

    def sample_2d(self, d: UInt32) -> Array2f:
        p = self.stratum(d)
        r = self.resolution
        y = p // r
        x = p - y * r
        return Array2f(in_stratum(x, self.offset(d, 0), r), in_stratum(y, self.offset(d, 1), r))
