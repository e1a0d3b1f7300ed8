"""The texture interface, and the constant texture every plain value becomes.

Every BSDF and emitter parameter that Mitsuba accepts as a texture is a :class:`Texture`
here, evaluated at a :class:`~gptrace.core.interaction.SurfaceInteraction` (its ``uv``).
A float, an ``rgb`` or a ``spectrum`` becomes a :class:`ConstantTexture`; a texture
plugin (``<texture type="...">``) is built by the registry. The per-lane dispatch packs
constant textures of many instances into one buffer (``Texture.constant``) and runs
varying ones on their own lanes (:class:`gptrace.param.GatheredTexture`).
"""
from __future__ import annotations

from dataclasses import replace

import numpy as np

from gptrace.backend import Array1f, Array2f, Array3f, Array4f, Float
from gptrace.core import spectral_value, variant, wavelengths
from gptrace.plugin import Plugin


class Texture(Plugin):
    """A spatially varying RGB (or float) value on a surface."""

    kind = "texture"
    variants = ("rgb",)   # each plugin lists those it renders in
    #: The value where it is the same everywhere (linear RGB, (3,)), else None.
    constant: np.ndarray | None = None

    def eval(self, si, active=True) -> Array3f:
        """Linear RGB at ``si``."""
        raise NotImplementedError

    def eval_1(self, si, active=True) -> Float:
        """A single value at ``si``, for parameters that take one: the average of the
        channels, as Mitsuba's RGB variants define it for RGB textures."""
        v = self.eval(si, active)
        return (v.x + v.y + v.z) * (1.0 / 3.0)

    #: The step ``h`` (in uv) of :meth:`eval_1_grad`'s central differences.
    GRAD_STEP = 2.0 ** -10

    def eval_1_grad(self, si, active=True) -> tuple[Float, Array2f]:
        """(``eval_1`` at ``si``, its gradient (∂/∂u, ∂/∂v) in uv), for bump maps.

        This default takes central differences of ``eval_1`` at ``uv ± h`` (``h =
        GRAD_STEP``) and divides by the float32 difference of the two uvs evaluated, not
        by 2h, so that their rounding does not enter the slope: the error is ``h² f‴ / 6``
        plus the cancellation of float32 values (~1e-7 |f| / h). A texture that knows its
        gradient exactly overrides it (``bitmap``, as Mitsuba's ``eval_1_grad``); a
        piecewise-constant one (``checkerboard``) gets 0 except within h of its edges.
        """
        value = self.eval_1(si, active)
        h = self.GRAD_STEP
        slopes = []
        for step in (Array2f(h, 0.0), Array2f(0.0, h)):
            hi, lo = si.uv + step, si.uv - step
            f_hi = self.eval_1(replace(si, uv=hi), active)
            f_lo = self.eval_1(replace(si, uv=lo), active)
            d = hi - lo
            slopes.append((f_hi - f_lo) / (d.x + d.y))  # the other component is 0
        return value, Array2f(*slopes)

    def mean(self) -> np.ndarray:
        """The average over the texture's domain (linear RGB)."""
        raise NotImplementedError

    def sample_spectrum(self, si, u, active=True):
        """``(wavelengths, value / density)`` drawn from the texture's spectrum at ``si``
        with the four numbers ``u`` (the spectral variant's emission sampling, Mitsuba's
        ``Texture::sample_spectrum``): here uniformly on [360, 830] nm, Mitsuba's
        ``bitmap``'s strategy; a light tracer refuses the textures Mitsuba has none for."""
        lam, width = wavelengths.sample_uniform_spectrum(u)
        return lam, self.eval(replace(si, wavelengths=lam), active) * width


class ConstantTexture(Texture):
    """The same value everywhere; it enters kernels as a literal."""

    name = "uniform"

    def __init__(self, value):
        self.constant = np.broadcast_to(np.asarray(value, np.float64), (3,)).copy()
        #: In the spectral variant, its record (:mod:`gptrace.core.spectral_value`);
        #: None otherwise (:meth:`set_spectral`).
        self.spectral: np.ndarray | None = None
        self.d65 = None   # the illuminant an emission record is scaled by

    def set_spectral(self, record: np.ndarray) -> None:
        """Give the texture its spectral variant's record (and, for an illuminant's,
        the D65 table it reads: device arrays live on the instance, made at load time)."""
        self.spectral = np.asarray(record, np.float64)
        self.d65 = spectral_value.d65_distribution() if self.spectral[4] else None

    def eval(self, si, active=True):
        """Linear RGB at ``si``; in the spectral variant, the spectrum at its wavelengths;
        in the mono variant, its luminance."""
        if self.spectral is not None and variant.is_spectral():
            r = [float(np.float32(c)) for c in self.spectral]
            return spectral_value.eval_record(Array4f(*r[:4]), r[4], self.d65,
                                              si.wavelengths, active)
        if variant.is_mono():
            return Array1f(variant.mono_value(self.constant))
        return Array3f(*[float(np.float32(c)) for c in self.constant])

    def sample_spectrum(self, si, u, active=True):
        """Wavelengths drawn from the record's spectrum
        (:func:`gptrace.core.wavelengths.sample_record`)."""
        r = [float(np.float32(c)) for c in self.spectral]
        return wavelengths.sample_record(Array4f(*r[:4]), r[4], self.d65, u, active)

    def eval_1(self, si, active=True) -> Float:
        """Its single value, as Mitsuba's: the RGB average; in the spectral variant the
        mean of its spectrum (``srgb_model_mean``); in mono, its luminance."""
        if variant.is_mono():
            return Float(variant.mono_value(self.constant))
        if self.spectral is not None and variant.is_spectral():
            return Float(float(spectral_value.record_mean(self.spectral)[0]))
        return Float(float(np.float32(self.constant.mean())))

    def mean(self) -> np.ndarray:
        return self.constant

    def __repr__(self) -> str:
        return f"ConstantTexture({self.constant.tolist()})"
