"""``multijitter``: correlated multi-jittered sampling (A. Kensler, "Correlated
Multi-Jittered Sampling", Pixar technical memo 13-01, 2013; Mitsuba's
``src/samplers/multijitter.cpp``).

The ``sample_count`` N is rounded up to ``n_x n_y`` with ``n_y = floor(sqrt(N))`` and
``n_x = ceil(N / n_y)`` (Mitsuba 3.9.1's rounding and warning). A 2D draw puts sample
``s = pi(j)`` of a run of N consecutive indices in cell ``(x, y) = (s mod n_x, s div
n_x)`` of the n_x x n_y grid, and in that cell at sub-stratum ``(sigma_y(y), sigma_x(x))``
of the n_y x n_x sub-grid, with one permutation sigma_x of the columns' sub-strata and
one sigma_y of the rows' (Kensler's correlated shuffle): the N points then also fall in N
distinct strata of each axis. A 1D draw is stratified into N. The permutations are drawn
per (pixel, dimension, run); ``jitter`` (default true) adds a uniform offset inside the
sub-stratum.
"""
from __future__ import annotations

import math

from gptrace.backend import Array2f, Float, UInt32
from gptrace.registry import register

from .hashing import in_stratum, permute
from .sequence import SequenceSampler, round_sample_count


@register("sampler", "multijitter")
class MultijitterSampler(SequenceSampler):
    CONFIG = ("sample_count", "nx", "ny", "use_jitter")

    def configure(self, props) -> None:
        self.use_jitter = props.bool("jitter", True)
        self.ny = math.isqrt(self.sample_count)
        self.nx = -(-self.sample_count // self.ny)
        round_sample_count(self, props, self.nx * self.ny, "sample count rounded up to")

    def offset(self, d: UInt32, salt: int) -> Float:
        return self.jitter(d, salt) if self.use_jitter else Float(0.5)

    def sample_1d(self, d: UInt32) -> Float:
        n = self.sample_count
        s = permute(self.index % n, n, self.dimension_seed(d, self.index // n, 0))
        return in_stratum(s, self.offset(d, 0), n)

    def sample_2d(self, d: UInt32) -> Array2f:
        n, nx, ny = self.sample_count, self.nx, self.ny
        run = self.index // n
        s = permute(self.index % n, n, self.dimension_seed(d, run, 1))
        y = s // nx
        x = s - y * nx
        sx = permute(x, nx, self.dimension_seed(d, run, 2))
        sy = permute(y, ny, self.dimension_seed(d, run, 3))
        # Column x holds sub-strata x * ny + sigma_y(y) of the N along the first axis,
        # row y sub-strata y * nx + sigma_x(x) along the second.
        return Array2f(in_stratum(x * ny + sy, self.offset(d, 0), n),
                       in_stratum(y * nx + sx, self.offset(d, 1), n))
