"""The ``hdrfilm`` film: filtered splatting with weight normalisation, as Mitsuba does.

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

    def new_buffer(self) -> Float:
        return dr.zeros(Float, self.width * self.height * CHANNELS)

    def splat(self, buffer: Float, pos: Array2f, L: Array3f, active=True) -> None:
        """Accumulate samples ``L`` taken at film positions ``pos`` into ``buffer``."""
        W, H = self.width, self.height
        f = self.rfilter
        if isinstance(f, BoxFilter):
            ix, iy = Int32(dr.floor(pos.x)), Int32(dr.floor(pos.y))
            ok = active & (ix >= 0) & (iy >= 0) & (ix < W) & (iy < H)
            base = UInt32(iy * W + ix) * CHANNELS
            for c, value in enumerate((L.x, L.y, L.z, Float(1.0))):
                dr.scatter_reduce(dr.ReduceOp.Add, buffer, value, base + c, ok)
            return
        r = f.radius
        # Pixels whose centres lie within the radius: ceil(p - 0.5 - r) .. floor(p - 0.5 + r).
        x0 = Int32(dr.ceil(pos.x - 0.5 - r))
        y0 = Int32(dr.ceil(pos.y - 0.5 - r))
        count = int(math.ceil(2 * r))
        wx = [f.eval(Float(x0 + k) + 0.5 - pos.x) for k in range(count + 1)]
        wy = [f.eval(Float(y0 + k) + 0.5 - pos.y) for k in range(count + 1)]
        for ky in range(count + 1):
            py = y0 + ky
            for kx in range(count + 1):
                px = x0 + kx
                w = wx[kx] * wy[ky]
                ok = active & (px >= 0) & (py >= 0) & (px < W) & (py < H) & (w > 0)
                base = UInt32(py * W + px) * CHANNELS
                for c, value in enumerate((L.x * w, L.y * w, L.z * w, w)):
                    dr.scatter_reduce(dr.ReduceOp.Add, buffer, value, base + c, ok)

    def develop(self, buffer: np.ndarray) -> np.ndarray:
        """Normalised (H, W, 3) image from an accumulated (H*W*4,) buffer."""
        b = np.asarray(buffer, dtype=np.float64).reshape(self.height, self.width, CHANNELS)
        w = b[..., 3:4]
        return np.where(w > 0, b[..., :3] / np.where(w > 0, w, 1.0), 0.0)
