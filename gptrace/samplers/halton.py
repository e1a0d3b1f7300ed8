"""``halton``: the randomised Halton sequence spread over the image (pbrt-v4's
``HaltonSampler``; J. H. Halton 1964; pixel mapping after L. Grünschloß, M. Raab, A.
Keller, "Enumerating Quasi-Monte Carlo Point Sequences in Elementary Intervals", MCQMC
2010).

Dimension k is the radical inverse in the k-th prime base. The first two (bases 2 and 3)
place the samples on the film: with ``2^e2 >= min(width, 128)`` and ``3^e3 >=
min(height, 128)``, the points of index a fall in pixel ``(x, y) mod (2^e2, 3^e3)`` when
the first e2 mirrored base-2 digits of a spell x and the first e3 base-3 digits spell y;
by the Chinese remainder theorem, those indices are ``o(x, y) + s 2^e2 3^e3``, and sample
s of a pixel takes that index for every dimension. Its position inside the pixel is the
radical inverse of what is left of the index (``a >> e2`` in base 2, ``a div 3^e3`` in
base 3). The first ``2^i 3^j`` samples of a pixel are thus stratified in elementary
boxes of the first two dimensions, and likewise for later dimension pairs in their bases.

Every dimension is randomised (``randomization``: ``permutedigits``, random digit
permutations per digit position, the default as in pbrt-v4, or ``owen``; see
:mod:`gptrace.samplers.radical_inverse`), the pixel dimensions included, with
permutations drawn from a hash of the seed, the dimension and the 128 x 128 tile of the
pixel: pixels 128 apart share their indices, and in pbrt-v4 their numbers too; here
they get other numbers, related within one seed (in base 2 a digit permutation is an
xor) and uncorrelated over seeds. Past the 1000 prime bases, dimensions reuse the bases
from the third on, with other permutations. Indices are 32-bit: they wrap after
2^32 / (2^e2 3^e3) samples per pixel (138,084 for films of 128 pixels or more).

The sampler needs the film size (:meth:`set_film_size`); without it, each pixel is a
tile of its own: one randomised Halton sequence per pixel.
"""
from __future__ import annotations

from gptrace import param
from gptrace.backend import Array2f, Float, UInt32, dr
from gptrace.registry import register

from .hashing import hash_words
from .radical_inverse import (PRIME_COUNT, base_table, inverse_radical_inverse,
                              scrambled_radical_inverse)
from .sequence import SequenceSampler, read_randomization

#: pbrt-v4's ``MaxHaltonResolution``: the pixel tile that one run of indices covers.
TILE = 128


def _scale(extent: int, base: int) -> tuple[int, int]:
    """(base^e, e) for the smallest e with base^e >= min(extent, TILE)."""
    scale, e = 1, 0
    while scale < min(extent, TILE):
        scale *= base
        e += 1
    return scale, e


@register("sampler", "halton")
class HaltonSampler(SequenceSampler):
    CONFIG = ("randomization", "width", "scales", "exponents", "inverses")
    #: The prime bases and their digit counts (:func:`~.radical_inverse.base_table`).
    bases = param.table()

    def configure(self, props) -> None:
        self.randomization = read_randomization(props, "permutedigits",
                                                ("permutedigits", "owen"))
        self.bases = base_table()
        self.set_film_size(None, None)

    def set_film_size(self, width, height) -> None:
        """The film's size in pixels (pbrt-v4 gives its samplers the full resolution);
        ``None``: unknown, one tile per pixel."""
        self.width = width
        (s2, e2), (s3, e3) = _scale(width or 1, 2), _scale(height or 1, 3)
        self.scales, self.exponents = (s2, s3), (e2, e3)
        # Multiplicative inverses of 3^e3 modulo 2^e2 and of 2^e2 modulo 3^e3.
        self.inverses = (pow(s3, -1, s2) if s2 > 1 else 0, pow(s2, -1, s3) if s3 > 1 else 0)

    def _pixel(self, pixel: UInt32) -> tuple[UInt32, UInt32]:
        if self.width is None:
            return pixel, dr.zeros(UInt32, dr.width(pixel))
        y = pixel // self.width
        return pixel - y * self.width, y

    def make_key(self, seed: UInt32, pixel: UInt32) -> UInt32:
        if self.width is None:
            return hash_words(seed, pixel)
        x, y = self._pixel(pixel)
        return hash_words(seed, x // TILE, y // TILE)

    def begin(self, pixel: UInt32) -> None:
        (s2, s3), (e2, e3) = self.scales, self.exponents
        stride = s2 * s3
        x, y = self._pixel(pixel)
        offset = dr.zeros(UInt32, dr.width(pixel))
        for value, base, scale, e, inverse in ((x % TILE, 2, s2, e2, self.inverses[0]),
                                               (y % TILE, 3, s3, e3, self.inverses[1])):
            if scale > 1:
                # The residue modulo `scale` that this pixel needs, lifted to the residue
                # modulo the stride that has it and is 0 modulo the other scale.
                residue = inverse_radical_inverse(value, base, e)
                offset += (residue * inverse % scale) * (stride // scale)
        self.index = offset % stride + self.index * stride

    def radical_inverse(self, d: UInt32) -> Float:
        s3, e2 = self.scales[1], self.exponents[0]
        a = dr.select(d == 0, self.index >> e2, dr.select(d == 1, self.index // s3, self.index))
        base_index = dr.select(d < PRIME_COUNT, d, 2 + (d - 2) % (PRIME_COUNT - 2))
        return scrambled_radical_inverse(self.bases, a, base_index, self.dimension_seed(d),
                                         self.randomization == "owen")

    def sample_1d(self, d: UInt32) -> Float:
        return self.radical_inverse(d)

    def sample_2d(self, d: UInt32) -> Array2f:
        return Array2f(self.radical_inverse(d), self.radical_inverse(d + 1))
