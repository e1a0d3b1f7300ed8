"""The sampler interface.

A sampler produces the uniform numbers of one path, addressed as pbrt-v4's
``StartPixelSample`` does: by the pixel, the sample's index within that pixel (across all
passes of a render) and the dimension, the count of numbers the path has drawn so far.
:meth:`Sampler.start` is called once per pass with per-lane pixels and sample indices;
``next_1d``/``next_2d`` then advance the dimension. The same (seed, pixel, sample index,
dimension) always gives the same number, whatever the pass plan; different seeds give
independent streams.
"""
from __future__ import annotations

from gptrace.backend import Array2f, Float, UInt32, dr
from gptrace.plugin import Plugin


class Sampler(Plugin):
    kind = "sampler"

    def __init__(self, props=None):
        super().__init__(props)
        if props is None:  # a bare instance, as Dr.Jit makes when it copies loop state
            return
        self.sample_count = props.int("sample_count", 4)
        if self.sample_count < 1:
            raise props.error(f"sample_count must be >= 1 (got {self.sample_count})")
        self.base_seed = props.int("seed", 0)

    def set_film_size(self, width: int, height: int) -> None:
        """The film's size in pixels, for samplers whose sequences span the image
        (pbrt-v4 gives its samplers the full resolution); per-pixel samplers ignore it."""

    def start(self, seed, pixel: UInt32, sample_index: UInt32, dimension: int = 0) -> None:
        """Begin the paths of one pass: lane ``i`` is sample ``sample_index[i]`` of pixel
        ``pixel[i]`` (a linear index), at ``dimension``. ``seed``: an int or a UInt32."""
        raise NotImplementedError

    def seed_word(self, seed) -> UInt32:
        """``seed`` plus the plugin's ``seed``, mod 2^32, as an opaque UInt32: a new seed
        reuses the compiled kernels, and a frozen pass's recording (``seed`` a UInt32)."""
        if isinstance(seed, int):
            return dr.opaque(UInt32, (self.base_seed + seed) & 0xFFFFFFFF)
        return UInt32(seed) + (self.base_seed & 0xFFFFFFFF)

    def next_1d(self) -> Float:
        raise NotImplementedError

    def next_2d(self) -> Array2f:
        raise NotImplementedError
