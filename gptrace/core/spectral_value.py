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
