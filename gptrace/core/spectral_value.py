r"""What a scene's values become in the spectral variant, as Mitsuba 3.9.1's
``Properties::get_texture_impl`` (``src/core/properties.cpp``) makes them:

==========================  =====================================  =====================
value                       on an emitter (``kind='emission'``)    elsewhere
==========================  =====================================  =====================
float ``f``                 ``d65`` with the colour ``(f, f, f)``  ``uniform`` ``f``
``rgb`` colour              ``d65`` with the colour                ``srgb`` (unbounded
                                                                   for unbounded kinds)
constant ``spectrum``       ``uniform``                            ``uniform``
sampled ``spectrum``        ``irregular`` / ``regular``            the same
absent (the default ``f``)  ``d65`` scaled by ``f``                ``uniform`` ``f``
==========================  =====================================  =====================

and the spectrum plugins ``uniform``, ``srgb`` and ``d65`` given as such are themselves.

Every one but the sampled spectra is a *record* of five numbers, evaluated at a path's
wavelengths λ as

    ``scale · S(c₀ λ² + c₁ λ + c₂) · (D65(λ) if illuminant else 1)``

(:func:`eval_record`; S the sigmoid of :mod:`gptrace.core.srgb_model`, ``c₂ = +∞`` the
constant 1):

- ``uniform v``: ``(0, 0, +∞, v, 0)``;
- ``srgb``: the colour's coefficients, scale 1. Unbounded (a conductor's ``eta`` as an
  ``rgb``), Mitsuba 3.9.1 only skips the range check: the fetch clamps the colour to
  [0, 1], so ``(3, 2, 1)`` is the constant 1 (measured against its plugin, where the RGB
  variant keeps ``(3, 2, 1)``);
- ``d65`` with a colour: :class:`~gptrace.core.srgb_model.EmissionSpectrum`'s
  coefficients and scale, illuminant 1; without one, ``(0, 0, +∞, scale, 1)``.

Sampled spectra stay tables of (wavelength, value), interpolated linearly, 0 outside
their range (Mitsuba's ``irregular`` spectrum; a ``regular`` one is the same on its
grid).
"""
from __future__ import annotations

import numpy as np

from gptrace.backend import Array3f, Array4f, Float, dr
from gptrace.core.distribution import ContinuousDistribution
from gptrace.core.spectrum import CIE_MAX, CIE_MIN, CIE_SAMPLES, cie_d65, read_spd
from gptrace.core.srgb_model import EmissionSpectrum, check_srgb, srgb_model_eval, \
    srgb_model_fetch

#: A record's length: c₀, c₁, c₂, scale, illuminant.
RECORD = 5
_INF = float("inf")


def uniform_record(v: float) -> np.ndarray:
    return np.array([0.0, 0.0, _INF, float(v), 0.0])


def srgb_record(rgb, unbounded: bool) -> np.ndarray:
    c = check_srgb(rgb, unbounded)
    return np.r_[srgb_model_fetch(np.clip(c, 0.0, 1.0)).astype(np.float64), 1.0, 0.0]


def d65_record(scale: float = 1.0, rgb=None) -> np.ndarray:
    if rgb is None:
        return np.array([0.0, 0.0, _INF, float(np.float32(scale)), 1.0])
    e = EmissionSpectrum(rgb, scale)
    return np.r_[e.coeff.astype(np.float64), e.scale, 1.0]


def sampled(v: dict):
    """(wavelengths, values) of a sampled ``spectrum`` value, or None for a constant one."""
    if "filename" in v:
        return read_spd(v["filename"])
    value = v.get("value")
    if np.ndim(value) == 0:
        return None
    pairs = np.asarray(value, np.float64).reshape(-1, 2)
    return pairs[:, 0], pairs[:, 1]


def d65_distribution() -> ContinuousDistribution:
    """D65 (Mitsuba's table times ``MI_CIE_D65_NORMALIZATION``) on 360..830 nm, linear
    between its 5 nm entries: the illuminant of emission records."""
    return ContinuousDistribution(CIE_MIN, CIE_MAX,
                                  cie_d65(np.linspace(CIE_MIN, CIE_MAX, CIE_SAMPLES)))


def eval_record(coeff_scale: Array4f, illuminant, d65: ContinuousDistribution | None,
                wavelengths: Array4f, active=True) -> Array4f:
    """A record ``(c₀, c₁, c₂, scale)`` with its ``illuminant`` flag (0 or 1) at
    ``wavelengths``; ``d65`` may be None where no record is an illuminant."""
    c = coeff_scale
    value = srgb_model_eval(Array3f(c[0], c[1], c[2]), wavelengths) * c[3]
    if d65 is None:
        return value
    spd = Array4f(*(d65.eval_pdf(wavelengths[i], active) for i in range(4)))
    return value * dr.select(Float(illuminant) > 0.5, spd, 1.0)


def texel_coefficients(rgb: np.ndarray) -> np.ndarray:
    """The sRGB model's coefficients (..., 3) of linear texels ``rgb`` (..., 3), clamped
    to [0, 1] first as Mitsuba's ``rgb2spec_fetch`` clamps them (a bitmap's texels in
    the spectral variant, ``BitmapTexture::convert_spectral``)."""
    rgb = np.asarray(rgb, np.float64)
    flat = np.clip(rgb.reshape(-1, 3), 0.0, 1.0)
    return srgb_model_fetch(flat).astype(np.float32).reshape(rgb.shape)


def bilinear_spectrum(texture, pos, resolution, wavelengths, active):
    """The model spectra of the four texels of ``texture`` (its first three channels
    coefficients) around ``pos``, interpolated bilinearly *as spectra*, and each further
    channel interpolated alike: (Spectrum, [Float, ...]). Mitsuba interpolates the
    spectra, not the coefficients (``BitmapTexture::interpolate_spectral``, envmap's
    ``eval_spectrum``); the weights are those of the texture's own bilinear lookup."""
    corners = texture.eval_fetch(pos, active)
    s = [srgb_model_eval(Array3f(c[0], c[1], c[2]), wavelengths) for c in corners]
    w, h = resolution
    x, y = dr.fma(pos.x, w, -0.5), dr.fma(pos.y, h, -0.5)
    w1x, w1y = x - dr.floor(x), y - dr.floor(y)
    w0x, w0y = 1.0 - w1x, 1.0 - w1y

    def lerp2(v00, v10, v01, v11):
        return dr.fma(w0y, dr.fma(w0x, v00, w1x * v10), w1y * dr.fma(w0x, v01, w1x * v11))

    extra = [lerp2(*(c[k] for c in corners)) for k in range(3, len(corners[0]))]
    return lerp2(*s), extra


def model_mean(coeff: np.ndarray) -> np.ndarray:
    """The mean of the model spectra of the coefficients ``coeff`` (N, 3) over 16
    wavelengths evenly spaced on 360..830 nm (Mitsuba's ``srgb_model_mean``), in float32
    with its fused multiply-adds (each one a float64 result rounded once)."""
    f32, f64 = np.float32, np.float64
    c = np.asarray(coeff, f32).astype(f64)

    def fma(a, b, d):
        return (np.asarray(a, f64) * b + d).astype(f32).astype(f64)

    step = f32((CIE_MAX - CIE_MIN) / 15)
    lam = fma(np.arange(16, dtype=f32), step, CIE_MIN)
    with np.errstate(invalid="ignore"):   # black and white: c2 = ∓∞, replaced below
        v = fma(fma(c[:, :1], lam, c[:, 1:2]), lam, c[:, 2:3])
        root = np.sqrt(fma(v, v, 1.0)).astype(f32).astype(f64)
        smooth = np.maximum(0.0, fma(0.5 * v, (1.0 / root).astype(f32), 0.5))
    smooth = np.where(np.isinf(c[:, 2:3]), 0.5 * np.sign(c[:, 2:3]) + 0.5, smooth).astype(f32)
    total = np.zeros(len(c), f32)
    for k in range(16):
        total = total + smooth[:, k]
    return total * f32(1 / 16)


def record_mean(records: np.ndarray) -> np.ndarray:
    """The single values (Mitsuba's ``eval_1`` and ``mean`` in the spectral variant) of
    records (N, 5): the model spectrum's mean times the scale (a ``uniform`` record's is
    its value; an illuminant's D65 factor is left out)."""
    r = np.atleast_2d(np.asarray(records, np.float64))
    return (model_mean(r[:, :3]) * r[:, 3].astype(np.float32)).astype(np.float32)
