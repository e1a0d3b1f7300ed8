"""``zsobol``: Owen-scrambled Sobol' points in Morton order over the image (A. G. M. Ahmed
and P. Wonka, "Screen-Space Blue-Noise Diffusion of Monte Carlo Sampling Error via
Hierarchical Ordering of Pixels", SIGGRAPH Asia 2020; pbrt-v4's ``ZSobolSampler``).

With spp = 2^l (``sample_count`` rounded up to a power of two, with pbrt-v4's warning
when it is not one) and the film inside a 2^r x 2^r square, sample s of pixel (x, y) is
the point of index ``(morton(x, y) << l) | s`` of one image-wide sequence, morton
interleaving the bits of x and y: the samples of an aligned 2^k x 2^k block of pixels
are one aligned block of 4^k 2^l sequence points, a (0, 2k + l, 2)-net in every dimension
pair. That index is shuffled per dimension pair by permuting each base-4 digit (and the
last odd bit, for odd l) by a permutation chosen by a hash of the digits above it, the
dimension and the seed (Ahmed and Wonka's random tree traversal), which maps aligned
blocks onto aligned blocks and so keeps every such net; 2D draws then take Sobol'
dimensions 0 and 1 and 1D draws dimension 0 of the shuffled index, each coordinate
randomised by a hash of (seed, dimension) (``randomization``: ``fastowen``, the default
as in pbrt-v4, ``owen`` or ``permutedigits``; :mod:`gptrace.samplers.owen`).

Sample indices past 2^l continue in further runs above the pixels' digits, so a render
of several times ``sample_count`` stays one sequence; the index bits beyond 32, which the
32-bit generator matrices cannot take, go into the scramble seeds.

The sampler needs the film size (:meth:`set_film_size`); without it, each pixel is a
film of its own, with its own scrambles.
"""
from __future__ import annotations

import itertools
import warnings

import numpy as np

from gptrace import param
from gptrace.backend import Array2f, Float, UInt32, dr
from gptrace.registry import register

from .hashing import hash_words, unit_float
from .owen import scramble
from .sequence import SequenceSampler, read_randomization
from .sobol_matrices import sobol_bits

UInt64 = dr.uint64_array_t(UInt32)

#: The 24 permutations of a base-4 digit, row p maps digit i to PERMUTATIONS[p][i].
PERMUTATIONS = np.array(list(itertools.permutations(range(4))), dtype=np.uint32)


def spread_bits(v: UInt32) -> UInt32:
    """The low 16 bits of v moved to the even bit positions."""
    v = UInt32(v) & 0x0000FFFF
    v = (v ^ (v << 8)) & 0x00FF00FF
    v = (v ^ (v << 4)) & 0x0F0F0F0F
    v = (v ^ (v << 2)) & 0x33333333
    v = (v ^ (v << 1)) & 0x55555555
    return v


def morton(x: UInt32, y: UInt32) -> UInt32:
    """The Morton (Z-order) code of (x, y): x in the even bits, y in the odd ones."""
    return spread_bits(x) | (spread_bits(y) << 1)


@register("sampler", "zsobol")
class ZSobolSampler(SequenceSampler):
    STATE = {**SequenceSampler.STATE, "morton_index": UInt64}
    CONFIG = ("randomization", "log2_spp", "log2_res", "width")
    #: :data:`PERMUTATIONS` on the device, row after row.
    permutations = param.table()

    def configure(self, props) -> None:
        self.randomization = read_randomization(props, "fastowen")
        self.permutations = param.Table(digit=(UInt32, PERMUTATIONS))
        self.log2_spp = (self.sample_count - 1).bit_length()
        if self.sample_count != 1 << self.log2_spp:
            warnings.warn(f"{props.where}: sampler 'zsobol': non power-of-two sample count "
                          f"{self.sample_count} will perform suboptimally", stacklevel=2)
        self.set_film_size(None, None)

    def set_film_size(self, width, height) -> None:
        """The film's size in pixels; ``None``: unknown, one film per pixel."""
        self.width = width
        self.log2_res = 0 if width is None else (max(width, height, 1) - 1).bit_length()
        if self.log2_res > 16:
            raise ValueError(f"zsobol: film of {width} x {height} pixels exceeds 65536")

    def make_key(self, seed: UInt32, pixel: UInt32) -> UInt32:
        return hash_words(seed, pixel) if self.width is None else hash_words(seed)

    def begin(self, pixel: UInt32) -> None:
        if self.width is None:
            code = dr.zeros(UInt32, dr.width(pixel))
        else:
            y = pixel // self.width
            code = morton(pixel - y * self.width, y)
        run = self.index >> self.log2_spp
        sample = self.index & ((1 << self.log2_spp) - 1)
        # [run | pixel's 2r bits | l sample bits]
        self.morton_index = ((((UInt64(run) << (2 * self.log2_res)) | UInt64(code))
                              << self.log2_spp) | UInt64(sample))

    def shuffled_index(self, d: UInt32) -> tuple[UInt32, UInt32]:
        """The sequence index of this sample for dimension d: (low 32 bits, the rest)."""
        odd = self.log2_spp & 1
        digits = self.log2_res + (self.log2_spp + 1) // 2
        m = self.morton_index
        index = m >> (2 * digits - odd) << (2 * digits - odd)  # the runs, not shuffled
        for i in range(digits - 1, odd - 1, -1):
            shift = 2 * i - odd
            higher = m >> (shift + 2)
            h = hash_words(self.key, d, UInt32(higher), UInt32(higher >> 32))
            digit = UInt32(m >> shift) & 3
            digit = self.permutations.gather("digit", (h % 24) * 4 + digit)
            index |= UInt64(digit) << shift
        if odd:
            higher = m >> 1
            flip = hash_words(self.key, d, UInt32(higher), UInt32(higher >> 32), 1) & 1
            index |= UInt64((UInt32(m) & 1) ^ flip)
        return UInt32(index), UInt32(index >> 32)

    def coordinate(self, i: UInt32, high: UInt32, d: UInt32, axis: int) -> Float:
        seed = self.dimension_seed(d, high, axis)
        return unit_float(scramble(sobol_bits(i, axis), seed, self.randomization))

    def sample_1d(self, d: UInt32) -> Float:
        i, high = self.shuffled_index(d)
        return self.coordinate(i, high, d, 0)

    def sample_2d(self, d: UInt32) -> Array2f:
        i, high = self.shuffled_index(d)
        return Array2f(self.coordinate(i, high, d, 0), self.coordinate(i, high, d, 1))
