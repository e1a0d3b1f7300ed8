"""``sobol``: Owen-scrambled Sobol' points per pixel, padded across dimension pairs
(pbrt-v4's ``PaddedSobolSampler``; B. Burley, "Practical Hash-based Owen Scrambling",
JCGT 9(4), 2020, section 5).

Every 2D draw takes the (0, 2)-sequence of Sobol' dimensions 0 and 1, every 1D draw its
dimension 0. The draw at dimension d of pixel p uses, from a hash of (seed, p, d):

- Burley's nested shuffle of the sample index (its output bits depend only on the bits
  above them, so the first 2^k samples of the pixel are always one aligned block of 2^k
  sequence points: every power-of-two prefix is a (0, k, 2)-net, whatever the pass
  plan), which decorrelates the pairs;
- a randomisation of each coordinate (``randomization``: ``fastowen``, the default as in
  pbrt-v4, ``owen`` or ``permutedigits``; see :mod:`gptrace.samplers.owen`).

pbrt-v4 shuffles the index by a random permutation of [0, spp), which keeps only the
whole pixel a net; the nested shuffle keeps every prefix one, so ``sample_count`` is
only the default sample count here.
"""
from __future__ import annotations

from gptrace.backend import Array2f, Float, UInt32
from gptrace.registry import register

from .hashing import unit_float
from .owen import nested_uniform_scramble, scramble
from .sequence import SequenceSampler, read_randomization
from .sobol_matrices import sobol_bits


@register("sampler", "sobol")
class SobolSampler(SequenceSampler):
    CONFIG = ("randomization",)

    def configure(self, props) -> None:
        self.randomization = read_randomization(props, "fastowen")

    def shuffled(self, d: UInt32) -> UInt32:
        return nested_uniform_scramble(self.index, self.dimension_seed(d, 0))

    def coordinate(self, i: UInt32, d: UInt32, axis: int) -> Float:
        bits = scramble(sobol_bits(i, axis), self.dimension_seed(d, 1 + axis), self.randomization)
        return unit_float(bits)

    def sample_1d(self, d: UInt32) -> Float:
        return self.coordinate(self.shuffled(d), d, 0)

    def sample_2d(self, d: UInt32) -> Array2f:
        i = self.shuffled(d)
        return Array2f(self.coordinate(i, d, 0), self.coordinate(i, d, 1))
