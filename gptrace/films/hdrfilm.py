"""The ``hdrfilm`` film: filtered reconstruction with weight normalisation, as Mitsuba does.

Pixel (i, j) has its centre at (i + 0.5, j + 0.5) in film coordinates (x right, y down,
origin at the top-left corner). A sample at film position ``p`` adds ``w L`` and ``w`` to
every pixel whose centre lies within the filter radius, ``w = w(cx - p.x) w(cy - p.y)``;
pixels outside the film receive nothing. The developed pixel is ``Σ w L / Σ w`` (0 where
the weights sum to 0; filters with negative lobes may make the sum negative, and Mitsuba
divides by it then too). With the box filter every sample lands in its own pixel with weight 1,
so a pixel is the plain mean of its samples.
"""
from __future__ import annotations

import math

import numpy as np

from gptrace.backend import Array2f, Array3f, Array4f, Float, Int32, UInt32, dr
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

    def accumulate(self, pos: Array2f, L, spp: int) -> Float:
        """Filtered sums of one pass, as an (H*W*4,) buffer of (Σ w L, Σ w) per pixel; for a
        list of values at the same positions, the list of their buffers.

        Lane ``i`` holds sample ``i % spp`` of pixel ``i // spp``. Instead of scattering
        each sample to its neighbours (floating-point atomics add in a run-dependent
        order), every pixel gathers the samples of the neighbouring pixels that can reach
        it, sample by sample and one neighbour offset at a time, in a fixed order: the
        same seed then gives a bit-identical image. All of it is one kernel of one lane
        per pixel (a loop over the samples, ``spp`` opaque so that passes of any size
        share it), written straight into the interleaved buffer."""
        W, H = self.width, self.height
        f = self.rfilter
        values = [Array3f(v) for v in L] if isinstance(L, (list, tuple)) else [Array3f(L)]
        dr.eval(pos, values)
        n = dr.opaque(UInt32, spp)
        pixel = dr.arange(UInt32, W * H)
        px, py = Int32(pixel % W), Int32(pixel // W)
        if isinstance(f, BoxFilter):
            offsets = [(0, 0)]   # every sample lies inside its own pixel, with weight 1
        else:
            # A sample of pixel q can reach pixel p if |q + u - (p + 0.5)| <= r, u in [0, 1).
            r = range(math.ceil(-0.5 - f.radius), math.ceil(0.5 + f.radius))
            offsets = [(dx, dy) for dy in r for dx in r]
        cx, cy = Float(px) + 0.5, Float(py) + 0.5

        def body(s, acc):
            acc = list(acc)
            for dx, dy in offsets:
                qx, qy = px + dx, py + dy
                ok = (qx >= 0) & (qy >= 0) & (qx < W) & (qy < H)
                lane = (UInt32(qy) * W + UInt32(qx)) * n + s
                if isinstance(f, BoxFilter):
                    w = Float(1.0)
                else:
                    p = dr.gather(Array2f, pos, lane, ok)
                    w = dr.select(ok, f.eval(cx - p.x) * f.eval(cy - p.y), 0.0)
                for b, value in enumerate(values):
                    v = dr.gather(Array3f, value, lane, ok)
                    for c, term in enumerate((v.x * w, v.y * w, v.z * w, w)):
                        acc[CHANNELS * b + c] = acc[CHANNELS * b + c] + term
            return s + 1, tuple(acc)

        s, acc = dr.while_loop(
            (dr.zeros(UInt32, W * H), tuple(dr.zeros(Float, W * H)
                                           for _ in range(CHANNELS * len(values)))),
            lambda s, acc: s < n, body)
        # One packet scatter per buffer: a second scatter into the same buffer would
        # start a kernel of its own (Dr.Jit orders writes to a buffer by kernels).
        out = []
        for b in range(len(values)):
            buf = dr.empty(Float, W * H * CHANNELS)
            dr.scatter(buf, Array4f(*acc[CHANNELS * b:CHANNELS * (b + 1)]), pixel)
            out.append(buf)
        return out if isinstance(L, (list, tuple)) else out[0]

    def develop(self, buffer: np.ndarray) -> np.ndarray:
        """Normalised (H, W, 3) image from an accumulated (H*W*4,) buffer (or the
        (rows, W, 3) image of a buffer of whole rows)."""
        b = np.asarray(buffer).reshape(-1, self.width, CHANNELS)
        w = b[..., 3:4]
        out = np.zeros(b.shape[:-1] + (3,))
        # In float64 (the inputs cast in the ufunc's buffers, not copied first).
        return np.divide(b[..., :3], w, out=out, where=w != 0, dtype=np.float64)
