"""``ldsampler``: a scrambled (0, 2)-sequence padded across dimensions (T. Kollig and A.
Keller, "Efficient multidimensional sampling", Eurographics 2002; Mitsuba's
``src/samplers/ldsampler.cpp``, after Mitsuba 0.5's default sampler).

The ``sample_count`` is rounded up to a power of two that is a square, 4^k (Mitsuba's
rounding and warning). Every 2D draw takes the first N points of the (0, 2)-sequence of
van der Corput (base 2) and Sobol's second dimension, a (0, 2k, 2)-net, in an order
shuffled per (pixel, dimension, run of N indices), each axis randomised by an xor with a
random word (a random digital shift, which keeps the net); a 1D draw takes the van der
Corput coordinate, stratified into N. Mitsuba draws one shift per pixel for all
dimensions, so that the positions inside the strata repeat from one dimension to the
next; here every dimension has its own.
"""
from __future__ import annotations

from gptrace.backend import Array2f, Float, UInt32
from gptrace.registry import register

from .hashing import permute, unit_float
from .sequence import SequenceSampler, round_sample_count
from .sobol_matrices import sobol_bits


@register("sampler", "ldsampler")
class LowDiscrepancySampler(SequenceSampler):
    CONFIG = ("sample_count",)

    def configure(self, props) -> None:
        r = 2
        while r * r < self.sample_count:
            r = 1 << r.bit_length()  # the next power of two
        round_sample_count(self, props, r * r,
                          "sample count should be square and power of two, rounding to")

    def coordinates(self, d: UInt32, axes: int) -> list:
        """Axes 0..axes-1 of this sample's point of the (0, 2)-sequence for dimension d:
        the point is chosen by a permutation of the run, each axis shifted by its own
        random word."""
        n = self.sample_count
        run = self.index // n
        i = permute(self.index % n, n, self.dimension_seed(d, run, axes))
        return [unit_float(sobol_bits(i, k) ^ self.dimension_seed(d, run, axes, 1 + k))
                for k in range(axes)]

    def sample_1d(self, d: UInt32) -> Float:
        return self.coordinates(d, 1)[0]

    def sample_2d(self, d: UInt32) -> Array2f:
        return Array2f(*self.coordinates(d, 2))
