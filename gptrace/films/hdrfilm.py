"""The ``hdrfilm`` film: filtered reconstruction with weight normalisation, as Mitsuba does.

The film is ``width`` x ``height`` pixels (:attr:`size`: what a sensor's field of view
and aspect ratio refer to); the image rendered is its crop window, :attr:`crop_size`
pixels from :attr:`crop_offset` on (``crop_offset_x/y``, ``crop_width/height``; the whole
film by default). Image pixel (i, j) has its centre at (i + 0.5, j + 0.5) in image
coordinates (x right, y down, origin at the crop window's top-left corner); a sensor
sees the film position ``(p + crop_offset) / size`` (:meth:`film_uv`). A sample at ``p``
adds ``w L`` and ``w`` to every image pixel whose centre lies within the filter radius,
``w = w(cx - p.x) w(cy - p.y)``; pixels outside the image receive nothing. The samples
cover the image's pixels, and with ``sample_border`` also a border of
``ceil(radius - 0.5)`` pixels around it (:attr:`border`), whose samples reach the image's
edge pixels through the filter. The developed pixel is ``Σ w L / Σ w`` (0 where the
weights sum to 0; filters with negative lobes may make the sum negative, and Mitsuba
divides by it then too). With the box filter every sample lands in its own pixel with
weight 1, so a pixel is the plain mean of its samples.

``pixel_format`` names what is recorded, as Mitsuba writes it: ``rgb`` (R, G, B),
``xyz`` (X, Y, Z: CIE 1931 of the linear sRGB radiance,
:data:`gptrace.core.color.SRGB_TO_XYZ`), ``luminance`` (Y); with ``_alpha`` / ``a``
(``luminance_alpha``, ``rgba``, ``xyza``) an alpha channel A as well, the filtered mean
of the integrator's ``valid`` (1 where a path found something, 0 where it escaped to no
environment or hit only hidden emitters). The colour is converted sample by sample
before filtering, so the filtered sums, the image and its standard errors are those of
the output channels (the conversion is linear: the same image as converting after).
"""
from __future__ import annotations

import math
import warnings

import numpy as np

from gptrace.backend import Array2f, Array3f, Array4f, Bool, Float, Float64, Int32, Int64, UInt32, dr
from gptrace import limits
from gptrace.core import variant
from gptrace.core.color import SRGB_TO_XYZ, luminance
from gptrace.core.wavelengths import spectrum_to_srgb
from gptrace.filters.box import BoxFilter
from gptrace.plugin import Plugin
from gptrace.registry import register

CHANNELS = 4  # R, G, B, filter weight

#: The output channels of each ``pixel_format`` (without alpha), as Mitsuba names them.
COLOR_CHANNELS = {"rgb": ("R", "G", "B"), "xyz": ("X", "Y", "Z"), "luminance": ("Y",)}
#: Each pixel format: (its colour channels' format, whether it has alpha).
PIXEL_FORMATS = {"luminance": ("luminance", False), "luminance_alpha": ("luminance", True),
                 "rgb": ("rgb", False), "rgba": ("rgb", True),
                 "xyz": ("xyz", False), "xyza": ("xyz", True)}
#: The name of the alpha channel (an AOV of the render, ``valid`` filtered).
ALPHA = "A"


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
        if fmt not in PIXEL_FORMATS:
            raise props.error(f"pixel_format '{fmt}' is not one of "
                              f"{', '.join(PIXEL_FORMATS)}")
        if variant.is_mono() and PIXEL_FORMATS[fmt][0] != "luminance":
            # Mitsuba's mono variant records luminance whatever the format asked for.
            mono = "luminance_alpha" if PIXEL_FORMATS[fmt][1] else "luminance"
            warnings.warn(f"{props.where}: film 'hdrfilm': the mono variant records "
                          f"pixel_format '{mono}' (was '{fmt}'), as Mitsuba's", stacklevel=2)
            fmt = mono
        self.pixel_format = fmt
        self.color, self.alpha = PIXEL_FORMATS[fmt]
        comp = props.string("component_format", "float16").lower()
        if comp not in ("float16", "float32", "uint32"):
            raise props.error(f"component_format '{comp}' is not one of float16, float32, "
                              "uint32")
        ff = props.string("file_format", "openexr").lower()
        if ff not in ("openexr", "exr"):
            raise props.error(f"file_format '{ff}' is not supported (gptrace writes OpenEXR)")
        crop = [props.int(name, default) for name, default in (
            ("crop_offset_x", 0), ("crop_offset_y", 0), ("crop_width", width),
            ("crop_height", height))]
        ox, oy, cw, ch = crop
        if min(ox, oy) < 0 or min(cw, ch) < 1 or ox + cw > width or oy + ch > height:
            raise props.error(f"crop window offset ({ox}, {oy}) size ({cw}, {ch}) does not "
                              f"lie within the {width}x{height} film (offsets >= 0, sizes "
                              ">= 1, offset + size <= the film's)")
        # None: the whole film, whatever size it is given later (Sensor.set_film_size).
        self._crop = None if crop == [0, 0, width, height] else tuple(crop)
        self.sample_border = props.bool("sample_border", False)
        self.rfilter = None
        for key, child in props.children():
            self.rfilter = props.ctx.build(child, "rfilter", key)
        if self.rfilter is None:
            self.rfilter = props.ctx.build({"type": "gaussian"}, "rfilter", "rfilter")
        # component_format only shapes Mitsuba's output file: gptrace writes float32.
        props.raw("banner")   # read and ignored, whatever its value, as by Mitsuba 3.9.1
        self.width, self.height = width, height

    @property
    def color_channels(self) -> tuple:
        """The names of the image's colour channels (the first 1 or 3 of its 3)."""
        return COLOR_CHANNELS[self.color]

    @property
    def channels(self) -> tuple:
        """The output channels, colour first, then A if the format has alpha."""
        return self.color_channels + ((ALPHA,) if self.alpha else ())

    @property
    def crop_offset(self) -> tuple[int, int]:
        return (0, 0) if self._crop is None else self._crop[:2]

    @property
    def crop_size(self) -> tuple[int, int]:
        """(width, height) of the image: the crop window."""
        return (self.width, self.height) if self._crop is None else self._crop[2:]

    @property
    def border(self) -> int:
        """Pixels sampled beyond each edge of the image: ``ceil(radius - 0.5)`` with
        ``sample_border`` (Mitsuba's ``border_size``), else 0."""
        return math.ceil(self.rfilter.radius - 0.5) if self.sample_border else 0

    @property
    def sample_grid(self) -> tuple[int, int]:
        """(width, height) of the pixels that are sampled: the image and its border."""
        W, H = self.crop_size
        return W + 2 * self.border, H + 2 * self.border

    def sample_position(self, pixel: UInt32, u: Array2f) -> Array2f:
        """Image position of the sample ``u`` in [0, 1)² of sample-grid pixel ``pixel``
        (row-major over :attr:`sample_grid`; outside the image in the border)."""
        GW = self.sample_grid[0]
        x, y = pixel % GW, pixel // GW
        return Array2f(Float(x) - self.border, Float(y) - self.border) + u

    def grid_pixel(self, pixel: UInt32) -> UInt32:
        """The sample-grid pixel of image pixel ``pixel`` (row-major over the image)."""
        W = self.crop_size[0]
        b, GW = self.border, self.sample_grid[0]
        return (pixel // W + b) * GW + pixel % W + b

    def film_uv(self, pos: Array2f) -> Array2f:
        """The film position in [0, 1]² (of the whole film) of image position ``pos``."""
        ox, oy = self.crop_offset
        return Array2f((pos.x + ox) * (1.0 / self.width),
                       (pos.y + oy) * (1.0 / self.height))

    def record(self, L: Array3f) -> Array3f:
        """What the film records of radiance ``L`` (linear sRGB): itself, its CIE XYZ, or
        its luminance in all three slots."""
        if self.color == "rgb":
            return L
        if self.color == "luminance":
            y = luminance(L)
            return Array3f(y, y, y)
        return Array3f(*(L.x * r[0] + L.y * r[1] + L.z * r[2] for r in SRGB_TO_XYZ))

    def preview_rgb(self, image: np.ndarray) -> np.ndarray:
        """Linear sRGB of a developed image of the film's colour channels, for a preview."""
        if self.color == "xyz":
            return image @ np.linalg.inv(np.asarray(SRGB_TO_XYZ)).T
        return image

    @property
    def size(self):
        """(width, height) of the whole film (the crop window is :attr:`crop_size`)."""
        return self.width, self.height

    def accumulate(self, pos: Array2f, L, spp: int) -> Float:
        """Filtered sums of one pass, as an (H*W*4,) buffer of (Σ w L, Σ w) per image
        pixel; for a list of values at the same positions, the list of their buffers.
        ``L`` (or the list's first value) is the radiance, recorded as the pixel format
        says (:meth:`record`).

        Lane ``i`` holds sample ``i % spp`` of sample-grid pixel ``i // spp``
        (:attr:`sample_grid`), at image position ``pos`` (:meth:`sample_position`).
        Instead of scattering each sample to its neighbours (floating-point atomics add
        in a run-dependent order), every pixel gathers the samples of the neighbouring
        pixels that can reach it, sample by sample and one neighbour offset at a time,
        in a fixed order: the same seed then gives a bit-identical image. All of it is
        one kernel of one lane per pixel (a loop over the samples, ``spp`` opaque so
        that passes of any size share it), written straight into the interleaved buffer.
        """
        W, H = self.crop_size
        border, GW = self.border, self.sample_grid[0]
        f = self.rfilter
        values = [Array3f(v) for v in L] if isinstance(L, (list, tuple)) else [Array3f(L)]
        values[0] = self.record(values[0])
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
                qx, qy = px + dx + border, py + dy + border   # in the sample grid
                ok = (qx >= 0) & (qy >= 0) & (qx < GW) & (qy < H + 2 * border)
                lane = (UInt32(qy) * GW + UInt32(qx)) * n + s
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

    def splat_block(self) -> "SplatBlock":
        """An empty :class:`SplatBlock` of the image, for a light tracer's pass."""
        return SplatBlock(self)

    def develop(self, buffer: np.ndarray) -> np.ndarray:
        """Normalised (H, W, 3) image from an accumulated (H*W*4,) buffer (or the
        (rows, W, 3) image of a buffer of whole rows)."""
        b = np.asarray(buffer).reshape(-1, self.crop_size[0], CHANNELS)
        w = b[..., 3:4]
        out = np.zeros(b.shape[:-1] + (3,))
        # In float64 (the inputs cast in the ufunc's buffers, not copied first).
        return np.divide(b[..., :3], w, out=out, where=w != 0, dtype=np.float64)


#: A splat's value in the splat block's integers: fixed point with 28 fraction bits
#: (a resolution of 3.7e-9).
SPLAT_SCALE = 2.0 ** 28
#: The largest splat value kept (larger ones are clamped): a pixel's sum in one pass may
#: reach 2^63 / 2^28 = 2^35, 2^10 splats at the limit.
SPLAT_MAX = 2.0 ** 25


class SplatBlock:
    """The splats of one light-tracing pass (Mitsuba's ``ImageBlock::put`` of a
    normalised block, weight channel unused), added deterministically.

    A splat of value ``L`` at image position ``p`` adds ``L w_ij / Σ w`` to each pixel
    (i, j) of its filter footprint (``w_ij = w(i + 0.5 - p.x) w(j + 0.5 - p.y)``, the
    sum over the whole footprint, pixels outside the image included, which receive
    nothing). Splats land on any pixel from any lane, so they are added with atomic
    scatters; floating-point atomics add in a run-dependent order, so the block holds
    each channel as a 64-bit integer in fixed point (``round(v 2^28)``): integer sums do
    not depend on the order, and a pass's sums are bit-identical run to run. Splat
    values are clamped to ±``SPLAT_MAX``; non-finite ones are left out.
    """

    def __init__(self, film: Film):
        self.film = film
        W, H = film.crop_size
        self.sums = dr.zeros(Int64, W * H * 3)

    def put(self, pos: Array2f, value, active=True, wavelengths=None) -> None:
        """Splat ``value`` (radiance, recorded as the film's pixel format says) at image
        position ``pos``: linear sRGB, or a spectrum of the variant's, which becomes
        linear sRGB as Mitsuba's ``ImageBlock::put`` turns it (a spectral one at its
        ``wavelengths`` by ``spectrum_to_srgb``, a mono one the grey ``(L, L, L)``)."""
        film, f = self.film, self.film.rfilter
        W, H = film.crop_size
        if variant.is_spectral():
            value = spectrum_to_srgb(value, wavelengths)
        elif variant.is_mono():
            value = Array3f(value.x, value.x, value.x)
        v = film.record(Array3f(value))
        q = [Int64(dr.round(dr.clip(c, -SPLAT_MAX, SPLAT_MAX) * SPLAT_SCALE))
             for c in (v.x, v.y, v.z)]
        # A non-finite splat has no integer: it is left out (not counted).
        active = Bool(active) & dr.isfinite(v.x) & dr.isfinite(v.y) & dr.isfinite(v.z)
        if isinstance(f, BoxFilter):
            taps = [(Int32(dr.floor(pos.x)), Int32(dr.floor(pos.y)), Float(1.0))]
        else:
            # The pixels whose centres lie within the radius: x0 + k, k < ceil(2 r) + 1.
            n = math.ceil(2 * f.radius) + 1
            x0 = Int32(dr.ceil(pos.x - 0.5 - f.radius))
            y0 = Int32(dr.ceil(pos.y - 0.5 - f.radius))
            wx = [f.eval(Float(x0 + k) + 0.5 - pos.x) for k in range(n)]
            wy = [f.eval(Float(y0 + k) + 0.5 - pos.y) for k in range(n)]
            norm = dr.rcp(sum(wx[1:], wx[0]) * sum(wy[1:], wy[0]))
            taps = [(x0 + i, y0 + j, wx[i] * wy[j] * norm) for j in range(n) for i in range(n)]
        for x, y, w in taps:
            ok = active & (x >= 0) & (y >= 0) & (x < W) & (y < H) & (w != 0)
            index = (UInt32(y) * W + UInt32(x)) * 3
            for c in range(3):
                qc = q[c] if isinstance(f, BoxFilter) else Int64(
                    dr.round(dr.clip(v[c] * w, -SPLAT_MAX, SPLAT_MAX) * SPLAT_SCALE))
                dr.scatter_add(self.sums, qc, index + c, ok)

    def film_sums(self, spp: int) -> Float:
        """The pass's (H*W*4,) film buffer: (Σ splats, spp) per pixel, the sums in float32
        from the exact integers, so that a pixel's ratio is Σ splats / spp."""
        W, H = self.film.crop_size
        rgb = Float(Float64(self.sums) * (1.0 / SPLAT_SCALE))
        pixel = dr.arange(UInt32, W * H)
        s = [dr.gather(Float, rgb, pixel * 3 + c) for c in range(3)]
        buf = dr.empty(Float, W * H * CHANNELS)
        dr.scatter(buf, Array4f(s[0], s[1], s[2], dr.full(Float, float(spp), W * H)), pixel)
        return buf
