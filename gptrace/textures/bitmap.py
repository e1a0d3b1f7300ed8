"""``bitmap``: a texture looked up in an image file (Mitsuba's ``src/textures/bitmap.cpp``).

The value at ``(u, v) = to_uv (uv)`` (a 2D affine map: rows and columns 0, 1 and 3 of a
4x4 ``to_uv``) is a Dr.Jit texture lookup, the one Mitsuba 3.9.1 makes: texel (i, j),
column i and row j counted from the image's top left, is centred at
``((i + ½) / W, (j + ½) / H)``; ``filter_type`` ``bilinear`` (default) weighs the four
nearest texels, ``nearest`` takes the one holding the point; ``wrap_mode`` ``repeat``
(default), ``mirror`` or ``clamp`` maps indices outside the image back into it.

8- and 16-bit files (PNG, JPEG) hold sRGB-encoded values, decoded unless ``raw``; EXR
and RGBE values are linear. Grey images give one channel, repeated in R, G and B by
``eval``; alpha is dropped. Storage follows Mitsuba's ``format``: ``auto`` (default)
keeps 8-bit data as bytes, decoded at each lookup by Dr.Jit's float32 sRGB curve, and
other data of at most 16 bits per channel as half floats; ``variant`` keeps float32,
``fp16`` half floats. An image with a side of 1 texel is repeated to 2 along it (what
Mitsuba's resampling gives).

``eval_1`` is the channel, or the luminance ``0.212671 R + 0.715160 G + 0.072169 B``;
``mean`` is its average over the texels, in each of the three channels returned (the
channel average BSDFs take of it is then Mitsuba's ``mean()``). ``eval_1_grad`` is
Mitsuba's gradient of that value's bilinear interpolant, for ``bumpmap``: texel-space
partials mapped by the transposed linear part of ``to_uv`` and scaled by (W, H), the
true gradient for square images or an axis-aligned ``to_uv``.

As in Mitsuba, texels outside [0, 1] are accepted, also in a reflectance, with a
warning unless ``raw``.
"""
from __future__ import annotations

import warnings
from functools import lru_cache
from pathlib import Path

import numpy as np

from gptrace.backend import NAME, Array1f, Array2f, Array3f, Array4f, Bool, Float, dr
from gptrace.core import spectral_value, variant
from gptrace.core.color import LUMINANCE, luminance
from gptrace.core.srgb_model import srgb_model_eval
from gptrace.readers.image import read_image
from gptrace.registry import register

from .texture import Texture

if NAME == "cuda":
    import drjit.cuda as _device
else:
    import drjit.llvm as _device

FILTERS = {"bilinear": dr.FilterMode.Linear, "nearest": dr.FilterMode.Nearest}
WRAPS = {"repeat": dr.WrapMode.Repeat, "mirror": dr.WrapMode.Mirror,
         "clamp": dr.WrapMode.Clamp}
FORMATS = ("auto", "variant", "fp16")


@lru_cache(maxsize=2)
def _code_values(srgb: bool) -> np.ndarray:
    """(256,) float64: the value a lookup of an 8-bit texel gives each code 0 .. 255 (the
    texture's own decoding, by Dr.Jit's sRGB curve if ``srgb``)."""
    codes = np.repeat(np.arange(256, dtype=np.uint8).reshape(1, 256, 1), 2, axis=0)
    texture = _device.Texture2f8u(_device.TensorXu8(codes), srgb=srgb, use_accel=False,
                                  filter_mode=dr.FilterMode.Nearest)
    centres = (np.arange(256, dtype=np.float32) + np.float32(0.5)) / np.float32(256)
    value = texture.eval(Array2f(Float(centres), Float(np.full(256, 0.25, np.float32))))[0]
    return np.asarray(value, np.float64)


def _choice(props, name: str, default: str, options) -> str:
    value = props.string(name, default)
    if value not in options:
        raise props.error(f"'{name}' must be one of {', '.join(map(repr, options))} "
                          f"(got {value!r})")
    return value


@register("texture", "bitmap")
class Bitmap(Texture):
    variants = ("rgb", "spectral", "mono")

    def __init__(self, props):
        if not props.has("filename"):
            raise props.error("missing required parameter 'filename'")
        self.filename = props.string("filename")
        self.filter = _choice(props, "filter_type", "bilinear", FILTERS)
        self.wrap = _choice(props, "wrap_mode", "repeat", WRAPS)
        fmt = _choice(props, "format", "auto", FORMATS)
        self.raw = props.bool("raw", False)
        accel = props.bool("accel", True)
        m = np.asarray(props.transform("to_uv"), np.float64)[np.ix_([0, 1, 3], [0, 1, 3])]
        # The affine rows (the third is (0, 0, 1)), as the float32 literals kernels use.
        self.to_uv = [[float(np.float32(x)) for x in row] for row in m[:2]]

        image = read_image(self.filename)
        # Mitsuba resamples an image below 2x2 texels to 2 along that axis: a copy.
        for axis in (0, 1):
            if image.pixels.shape[axis] < 2:
                image.pixels = np.repeat(image.pixels, 2, axis=axis)
        self.resolution = (image.width, image.height)
        modes = {"use_accel": accel, "filter_mode": FILTERS[self.filter],
                 "wrap_mode": WRAPS[self.wrap]}
        #: In the spectral variant, a colour image holds the sRGB model's coefficients.
        self.spectral = variant.is_spectral() and not self.raw and image.colour().shape[2] == 3
        if self.spectral:   # its texels' model spectra lie in [0, 1]
            self._spectral_texels(image, fmt, modes)
        elif image.pixels.dtype == np.uint8 and fmt == "auto":
            colour = image.colour()
            self.texture = _device.Texture2f8u(
                _device.TensorXu8(np.ascontiguousarray(colour)),
                srgb=image.srgb and not self.raw, **modes)
            self.channels = colour.shape[2]
            # The mean from the codes' histogram, with each code's value as the lookups
            # decode it: no decoded copy of the image on the host. Every code decodes
            # into [0, 1], so no texel is out of range.
            means = image.histogram() @ _code_values(image.srgb and not self.raw)
            means, outside = means / (image.width * image.height), False
        else:
            values = image.linear(self.raw)
            if fmt == "fp16" or (fmt == "auto" and image.pixels.dtype.itemsize <= 2):
                values = values.astype(np.float16).astype(np.float32)
            self.texture = _device.Texture2f(_device.TensorXf(np.ascontiguousarray(values)),
                                             **modes)
            self.channels = values.shape[2]
            means = values.reshape(-1, self.channels).mean(axis=0, dtype=np.float64)
            single = values[..., 0] if self.channels == 1 else luminance(values)
            outside = bool(single.min() < 0 or single.max() > 1)
        if not self.spectral:
            self._mean = float(means[0] if self.channels == 1
                               else means @ np.asarray(LUMINANCE))
        if not self.spectral and not self.raw and outside:
            warnings.warn(f"{props.where}: bitmap texture '{Path(self.filename).name}' "
                          "holds values outside [0, 1]", stacklevel=2)

    def _spectral_texels(self, image, fmt: str, modes: dict) -> None:
        """Each texel's coefficients, fitted at load (Mitsuba's ``convert_spectral``): of
        the float32 linear colour (``auto`` is ``variant`` in spectral variants), clamped
        to [0, 1]; ``fp16`` rounds the colour and the coefficients to half floats. The
        mean is that of the texels' model spectra (``srgb_model_mean``)."""
        values = image.linear(False)
        if fmt == "fp16":
            values = values.astype(np.float16).astype(np.float32)
        coeff = spectral_value.texel_coefficients(values)
        if fmt == "fp16":
            coeff = coeff.astype(np.float16).astype(np.float32)
        self.texture = _device.Texture2f(_device.TensorXf(np.ascontiguousarray(coeff)),
                                         **modes)
        self.channels = 3
        self._mean = float(spectral_value.model_mean(coeff.reshape(-1, 3)).mean())

    def _uv(self, si) -> Array2f:
        """``to_uv (uv)``, its terms summed in the order of Mitsuba's ``transform_affine``
        (which makes the lookups bit-identical)."""
        m = self.to_uv
        return Array2f(dr.fma(m[0][1], si.uv.y, dr.fma(m[0][0], si.uv.x, m[0][2])),
                       dr.fma(m[1][1], si.uv.y, dr.fma(m[1][0], si.uv.x, m[1][2])))

    def _lookup(self, si, active) -> list:
        return self.texture.eval(self._uv(si), Bool(active))

    def _single(self, channels) -> Float:
        """The one value of a texel's channels: itself, or the luminance of three."""
        if self.channels == 1:
            return channels[0]
        r, g, b = LUMINANCE
        return channels[0] * r + channels[1] * g + channels[2] * b

    def eval(self, si, active=True) -> Array3f:
        if variant.is_spectral():
            return self._eval_spectral(si, active)
        c = self._lookup(si, active)
        if variant.is_mono():   # Mitsuba converts the texels to luminance (Y) at load
            return Array1f(c[0] if self.channels == 1 else luminance(Array3f(c[0], c[1], c[2])))
        return Array3f(c[0], c[0], c[0]) if self.channels == 1 else Array3f(c[0], c[1], c[2])

    def _eval_spectral(self, si, active) -> Array4f:
        """The spectrum at ``si.wavelengths``: a grey image's value; a colour image's model
        spectra of the texels, bilinearly interpolated as spectra or the nearest's (Mitsuba's
        ``interpolate_spectral``); a ``raw`` colour image has none (Mitsuba refuses it)."""
        if not self.spectral and self.channels == 3:
            raise ValueError(f"{self.where}: bitmap '{Path(self.filename).name}' is raw "
                             "and has three channels: it has no spectrum to evaluate "
                             "in the spectral variant (as in Mitsuba)")
        if not self.spectral:
            v = self._lookup(si, active)[0]
            return Array4f(v, v, v, v)
        if self.filter == "nearest":
            c = self._lookup(si, active)
            return srgb_model_eval(Array3f(c[0], c[1], c[2]), si.wavelengths)
        value, _ = spectral_value.bilinear_spectrum(self.texture, self._uv(si),
                                                    self.resolution, si.wavelengths,
                                                    Bool(active))
        return value

    def eval_1(self, si, active=True) -> Float:
        self._refuse_single()
        return self._single(self._lookup(si, active))

    def eval_1_grad(self, si, active=True):
        """(eval_1, its gradient (d/du, d/dv)): Mitsuba's derivative of the bilinear
        interpolant of the four texels around the point (zero for ``nearest``)."""
        self._refuse_single()
        value = self.eval_1(si, active)
        if self.filter == "nearest":
            return value, dr.zeros(Array2f, dr.width(value))
        uv = self._uv(si)
        f00, f10, f01, f11 = (self._single(c) for c in self.texture.eval_fetch(uv, Bool(active)))
        w, h = self.resolution
        x = dr.fma(uv.x, w, -0.5)
        y = dr.fma(uv.y, h, -0.5)
        w1x, w1y = x - dr.floor(x), y - dr.floor(y)
        w0x, w0y = 1.0 - w1x, 1.0 - w1y
        # Partials with respect to the texel coordinates, then through to_uv (its
        # transposed linear part) to (u, v).
        dfx = dr.fma(w0y, f10 - f00, w1y * (f11 - f01))
        dfy = dr.fma(w0x, f01 - f00, w1x * (f11 - f10))
        m = self.to_uv
        return value, Array2f(w * (m[0][0] * dfx + m[1][0] * dfy),
                              h * (m[0][1] * dfx + m[1][1] * dfy))

    def _refuse_single(self) -> None:
        if self.spectral and variant.is_spectral():
            raise ValueError(f"{self.where}: bitmap '{Path(self.filename).name}' holds "
                             "colours, which have no single value in the spectral "
                             "variant (Mitsuba's eval_1 refuses it: give raw=true)")

    def mean(self) -> np.ndarray:
        return np.full(3, self._mean)

    def __repr__(self) -> str:
        return (f"Bitmap('{Path(self.filename).name}', {self.resolution[0]}x"
                f"{self.resolution[1]}, {self.filter}, {self.wrap}, raw={self.raw})")
