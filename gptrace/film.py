"""The ``hdrfilm`` film: filtered reconstruction with weight normalisation, as Mitsuba does.

Pixel (i, j) has its centre at (i + 0.5, j + 0.5) in film coordinates (x right, y down,
origin at the top-left corner). A sample at film position ``p`` adds ``w L`` and ``w`` to
every pixel whose centre lies within the filter radius, ``w = w(cx - p.x) w(cy - p.y)``;
pixels outside the film receive nothing. The developed pixel is ``Σ w L / Σ w`` (0 where
no weight arrived). With the box filter every sample lands in its own pixel with weight 1,
so a pixel is the plain mean of its samples.
"""
from __future__ import annotations

import math

import numpy as np

from .backend import Array2f, Array3f, Float, Int32, UInt32, dr
from .filters import BoxFilter

CHANNELS = 4  # R, G, B, filter weight


class Film:
    def __init__(self, width: int, height: int, rfilter=None):
        if width < 1 or height < 1:
            raise ValueError(f"hdrfilm: width and height must be >= 1 (got {width}x{height})")
        self.width, self.height = int(width), int(height)
        self.rfilter = rfilter if rfilter is not None else BoxFilter()

    @property
    def size(self):
        return self.width, self.height

    def accumulate(self, pos: Array2f, L: Array3f, spp: int) -> Float:
        """Filtered sums of one pass, as an (H*W*4,) buffer of (Σ w L, Σ w) per pixel.

        Lane ``i`` holds sample ``i % spp`` of pixel ``i // spp``. Instead of scattering
        each sample to its neighbours (floating-point atomics add in a run-dependent
        order), every pixel gathers the samples of the neighbouring pixels that can reach
        it, one neighbour offset at a time, and sums them with a block reduction: the
        same seed then gives a bit-identical image."""
        W, H = self.width, self.height
        f = self.rfilter
        L = Array3f(L)
        dr.eval(pos, L)
        if isinstance(f, BoxFilter):
            # Every sample lies inside its own pixel, with weight 1.
            rgb = [dr.block_sum(c, spp) for c in (L.x, L.y, L.z)]
            w = dr.full(Float, float(spp), W * H)
            return self._interleave(rgb + [w])
        # A sample of pixel q can reach pixel p if |q + u - (p + 0.5)| <= r, u in [0, 1).
        r = f.radius
        offsets = range(math.ceil(-0.5 - r), math.ceil(0.5 + r))
        pixel = dr.arange(UInt32, W * H * spp) // dr.opaque(UInt32, spp)
        px, py = Int32(pixel % W), Int32(pixel // W)
        sample = dr.arange(UInt32, W * H * spp) % dr.opaque(UInt32, spp)
        # Per lane (pixel p, sample s): the contributions of sample s of every neighbour
        # of p, in a fixed order, in one kernel; then one block sum per channel.
        acc = [dr.zeros(Float, W * H * spp) for _ in range(CHANNELS)]
        for dy in offsets:
            for dx in offsets:
                qx, qy = px + dx, py + dy
                ok = (qx >= 0) & (qy >= 0) & (qx < W) & (qy < H)
                lane = (UInt32(qy) * W + UInt32(qx)) * dr.opaque(UInt32, spp) + sample
                p = dr.gather(Array2f, pos, lane, ok)
                v = dr.gather(Array3f, L, lane, ok)
                w = f.eval(Float(px) + 0.5 - p.x) * f.eval(Float(py) + 0.5 - p.y)
                w = dr.select(ok, w, 0.0)
                for c, value in enumerate((v.x * w, v.y * w, v.z * w, w)):
                    acc[c] += value
        dr.eval(acc)
        sums = [dr.block_sum(a, spp) for a in acc]
        return self._interleave(sums)

    @staticmethod
    def _interleave(channels: list) -> Float:
        n = dr.width(channels[0])
        out = dr.zeros(Float, n * CHANNELS)
        idx = dr.arange(UInt32, n) * CHANNELS
        for c, value in enumerate(channels):
            dr.scatter(out, value, idx + c)
        return out

    def develop(self, buffer: np.ndarray) -> np.ndarray:
        """Normalised (H, W, 3) image from an accumulated (H*W*4,) buffer."""
        b = np.asarray(buffer, dtype=np.float64).reshape(self.height, self.width, CHANNELS)
        w = b[..., 3:4]
        return np.where(w > 0, b[..., :3] / np.where(w > 0, w, 1.0), 0.0)
