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

from gptrace.backend import Array2f, Array3f, Float, Int32, UInt32, dr
from gptrace import limits
from gptrace.filters.box import BoxFilter
from gptrace.plugin import Plugin
from gptrace.registry import register

CHANNELS = 4  # R, G, B, filter weight


#: The most pixels a film may have (``gptrace.limits``, ``film_pixels``, 2^28 by default):
#: its device buffers hold 4 floats a pixel, Dr.Jit indexes arrays with 32-bit integers,
#: and a pass traces at least one lane per pixel.


@register("film", "hdrfilm")
class Film(Plugin):
    def __init__(self, props):
        width, height = props.int("width", 768), props.int("height", 576)
        if width < 1 or height < 1:
            raise props.error(f"width and height must be >= 1 (got {width}x{height})")
        limits.check("film_pixels", width * height, f"{width}x{height}")
        fmt = props.string("pixel_format", "rgb").lower()
        if fmt not in ("rgb", "rgba"):
            raise props.error(f"pixel_format '{fmt}' is not supported (rgb, rgba)")
        comp = props.string("component_format", "float16").lower()
        if comp not in ("float16", "float32"):
            raise props.error(f"component_format '{comp}' is not supported (float16, float32)")
        ff = props.string("file_format", "openexr").lower()
        if ff not in ("openexr", "exr"):
            raise props.error(f"file_format '{ff}' is not supported (gptrace writes OpenEXR)")
        for name in ("crop_offset_x", "crop_offset_y"):
            if props.has(name) and props.int(name) != 0:
                raise props.error(f"'{name}' (film cropping) is not supported")
        for name, full in (("crop_width", width), ("crop_height", height)):
            if props.has(name) and props.int(name) != full:
                raise props.error(f"'{name}' (film cropping) is not supported")
        if props.has("sample_border") and props.bool("sample_border"):
            raise props.error("sample_border=true is not supported")
        self.rfilter = None
        for key, child in props.children():
            self.rfilter = props.ctx.build(child, "rfilter", key)
        if self.rfilter is None:
            self.rfilter = props.ctx.build({"type": "gaussian"}, "rfilter", "rfilter")
        # pixel_format and component_format only shape Mitsuba's output file; gptrace
        # checks them and always writes RGB float32 EXR with standard errors.
        self.width, self.height = width, height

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
            w = dr.opaque(Float, float(spp), W * H)  # opaque: passes differ in spp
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
