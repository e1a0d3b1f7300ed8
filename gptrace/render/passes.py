"""Passes: the parts a render's samples per pixel are split into, the unit of work.

A pass (:class:`PassSpec`) traces samples ``offset`` to ``offset + spp - 1`` of every
pixel with the render's seed; traced (:func:`gptrace.render.trace_pass`), it is its film
sums and bad-sample counts on the host (:class:`PassSums`). :func:`plan_passes` splits a
number of samples per pixel into passes of at most ``max_lanes`` paths, so that memory
is O(pixels) whatever the spp.
"""
from __future__ import annotations

import math
from dataclasses import dataclass, field

import numpy as np

# 2M lanes: 1 spp a pass at 1920 x 1080, whose peak is 53 MB below 4M lanes' (2 spp a
# pass) at 16 spp and more; twice as many passes are merged, each on the device in
# 0.1 s at that size (docs/benchmarks.md, "Memory").
DEFAULT_MAX_LANES = 1 << 21
#: The kinds of bad radiance sample a pass counts, in the order it checks them.
BAD_KINDS = ("NaN", "Inf", "negative")


@dataclass(frozen=True)
class PassSpec:
    """One pass: samples ``offset`` to ``offset + spp - 1`` of every pixel, with ``seed``."""

    index: int
    seed: int
    spp: int
    offset: int


@dataclass
class PassSums:
    """A traced pass on the host: what :class:`gptrace.render.Accumulator` merges."""

    spec: PassSpec
    buffers: np.ndarray      # (B, H*W*4) float32: the image's and the AOVs' filtered sums
    bad: np.ndarray          # (3, H*W) bad samples per kind and pixel
    seconds: float = 0.0     # tracing time
    #: The Dr.Jit arrays ``buffers`` views, where the pass was traced in this process:
    #: the merge reads them instead of a copy. Not pickled (a cluster sends ``buffers``).
    device: list | None = field(default=None, compare=False, repr=False)

    def __getstate__(self):
        return {**self.__dict__, "device": None}


def plan_passes(width: int, height: int, spp: int, max_lanes: int = DEFAULT_MAX_LANES,
                min_passes: int = 4) -> list[int]:
    """Samples per pixel of each pass: as few passes as the lane budget allows, but at
    least ``min_passes`` (when spp permits) so that a standard error can be estimated."""
    if spp < 1:
        raise ValueError(f"spp must be >= 1 (got {spp})")
    per_pass = max(1, min(spp, max_lanes // max(width * height, 1)))
    passes = max(math.ceil(spp / per_pass), min(min_passes, spp))
    base, extra = divmod(spp, passes)
    return [base + (1 if k < extra else 0) for k in range(passes)]
