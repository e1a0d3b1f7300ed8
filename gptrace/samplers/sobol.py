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

``dimensions`` K (2 to 8, default 2: the padded sampler above) draws the first K
dimensions of every path from one point set instead of padding them: coordinate j < K
is Sobol' dimension j of the sample index under one nested shuffle per pixel (the one
of the draw at dimension 0), each coordinate with its own scramble, as pbrt-v4's global
``SobolSampler`` draws every dimension; the rest is padded as above. Sobol' dimensions
0 to K - 1 are a (t, K)-sequence with t = 0, 1, 3, 5, 8, 11, 15 for K = 2, ..., 8 (the
sum over the dimensions of the degree of their primitive polynomial less one), so
every power-of-two prefix of a pixel's samples is a (t, m, K)-net in them: the pixel
position and the following draws are stratified jointly, at the price of 2D
projections that are not all (0, 2)-nets (Sobol' dimensions 2 and 3 are a
(1, m, 2)-net for most m). K = 7 (the whole first bounce of ``path``) lowers the RMSE
by 1-4% on the Cornell boxes and by 12-23% on ``mi-matpreview`` at 64-256 spp
(``docs/samplers.md``) and costs up to 14% more per pass, so the default stays 2.
"""
from __future__ import annotations

from gptrace import param
from gptrace.backend import Array2f, Float, UInt32, dr
from gptrace.registry import register

from .hashing import unit_float
from .owen import nested_uniform_scramble, scramble
from .sequence import SequenceSampler, read_randomization
from .sobol_matrices import MATRICES, byte_table, sobol_bits, sobol_bits_lanes


@register("sampler", "sobol")
class SobolSampler(SequenceSampler):
    CONFIG = ("randomization", "dimensions")
    #: The generator matrices by byte, for the joint dimensions (``dimensions`` > 2).
    matrices = param.table()

    def configure(self, props) -> None:
        self.randomization = read_randomization(props, "fastowen")
        self.dimensions = props.int("dimensions", 2)
        if not 2 <= self.dimensions <= MATRICES.shape[0]:
            raise props.error(f"dimensions must be in [2, {MATRICES.shape[0]}] "
                              f"(got {self.dimensions})")
        self.matrices = byte_table() if self.dimensions > 2 else None

    def shuffled(self, d: UInt32) -> UInt32:
        return nested_uniform_scramble(self.index, self.dimension_seed(d, 0))

    def coordinate(self, i: UInt32, d: UInt32, axis: int) -> Float:
        bits = scramble(sobol_bits(i, axis), self.dimension_seed(d, 1 + axis), self.randomization)
        return unit_float(bits)

    def joint(self, j: UInt32, padded: Float) -> Float:
        """Coordinate ``j`` of the joint set where ``j < dimensions``, else ``padded``;
        for j = 0 and 1 the joint set is the padded draw at dimension 0."""
        k = self.dimensions
        i = self.shuffled(UInt32(0))
        jj = dr.minimum(j, k - 1)
        bits = scramble(sobol_bits_lanes(self.matrices, i, jj), self.dimension_seed(UInt32(0), 1 + jj),
                        self.randomization)
        return dr.select(j < k, unit_float(bits), padded)

    def sample_1d(self, d: UInt32) -> Float:
        x = self.coordinate(self.shuffled(d), d, 0)
        return x if self.dimensions == 2 else self.joint(d, x)

    def sample_2d(self, d: UInt32) -> Array2f:
        i = self.shuffled(d)
        x, y = self.coordinate(i, d, 0), self.coordinate(i, d, 1)
        if self.dimensions == 2:
            return Array2f(x, y)
        return Array2f(self.joint(d, x), self.joint(d + 1, y))
