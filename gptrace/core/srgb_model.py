r"""RGB colours as smooth spectra: the sigmoid-polynomial model of Jakob and Hanika, "A
Low-Dimensional Function Space for Efficient Spectral Upsampling" (2019), with which
Mitsuba 3's spectral variants upsample every RGB input (``include/mitsuba/render/srgb.h``,
the ``srgb`` spectrum plugin ``src/spectra/srgb.cpp``).

An sRGB reflectance ``rgb`` in [0, 1]³ becomes three coefficients ``c`` and the spectrum

    R(λ) = S(c₀ λ² + c₁ λ + c₂),   S(x) = 1/2 + x / (2 √(1 + x²)),   λ in nm,

a smooth spectrum in [0, 1] whose colour under D65 is ``rgb``. ``srgb_model_eval``
evaluates it in a kernel as Mitsuba does (an infinite ``c₂`` means the constant 0 or 1).

**Coefficients.** Mitsuba reads them from its precomputed 64³ table ``data/srgb.coeff``
(``rgb2spec_fetch``: trilinear interpolation between fitted colours). gptrace fits them
per colour with colour-science's ``find_coefficients_Jakob2019`` (``colour.recovery``): the
paper's objective, the CIE 1976 ΔE to the target, minimised from grey towards the colour
(L-BFGS-B there, Gauss-Newton in Mitsuba's ``rgb2spec_opt``), and set up as Mitsuba's
table was built: CIE 1931 2° and D65 tabulated at 360, 365, ..., 830 nm
(:mod:`gptrace.core.spectrum`'s tables) and the target ``srgb_to_xyz(rgb)`` with
Mitsuba's matrix. A fit costs about 0.5 s (it needs SciPy, colour-science's optimiser)
and is cached per colour: right for the constant colours of a scene. Greys are exact in
closed form (``c₀ = c₁ = 0``, ``c₂ = S⁻¹(g)``), with ±8192 for black and white, the
values Mitsuba's table holds there. The fits and Mitsuba's spectra differ by a few 1e-3
inside the cube and more at its saturated corners, where the sigmoid's edges are steep
(tests/test_srgb_model.py gives the measured figures).

*Textures* (to do): a bitmap's texels cannot each be fitted. They will go through a
coefficient table, built once with colour-science's ``LUT3D_Jakob2019.generate`` and
stored in the user's cache (``LUT3D_Jakob2019.write``/``read``, the ``.coeff`` format of
Mitsuba's table), each texel looked up with ``RGB_to_coefficients`` when the texture
loads, as Mitsuba fetches per texel at load time. ``generate`` fits ``3 n³`` colours at
about 0.26 s each (measured: n = 5 in 97 s): Mitsuba's n = 64 would take two days on
one core, n = 16 under an hour.

**Emission** uses Mitsuba's illuminant-scaled form (its ``d65`` plugin with a
``color``, ``src/spectra/d65.cpp``): the colour is divided by ``2 max(rgb)`` so that its largest
component is 1/2, upsampled as a reflectance, and multiplied by D65 scaled by that factor
(:class:`EmissionSpectrum`).
"""
from __future__ import annotations

from functools import lru_cache

import numpy as np

from gptrace.backend import Array3f, Array4f, dr
from gptrace.core.color import SRGB_TO_XYZ
from gptrace.core.distribution import ContinuousDistribution
from gptrace.core.spectrum import CIE_MAX, CIE_MIN, CIE_SAMPLES, cie1931_table, cie_d65
from gptrace.core.wavelengths import as_wavelengths, is_host

#: Mitsuba's coefficient table at black and white: c₂ = ∓8192 (c₀ = c₁ = 0).
GREY_LIMIT = 8192.0


def check_srgb(rgb, unbounded: bool = False) -> np.ndarray:
    """``rgb`` as three float64 values, after checking that they are finite and, unless
    ``unbounded``, in [0, 1] (Mitsuba's ``srgb`` plugin's rule); a ``ValueError`` says which
    is not."""
    c = np.asarray(rgb, np.float64).ravel()
    if c.size != 3:
        raise ValueError(f"an sRGB colour needs 3 values (got {np.round(c, 6).tolist()})")
    if not np.all(np.isfinite(c)):
        raise ValueError(f"an sRGB colour's values must be finite (got {c.tolist()})")
    if not unbounded and (np.any(c < 0) or np.any(c > 1)):
        raise ValueError(f"an sRGB reflectance must lie in [0, 1] (got "
                         f"{np.round(c, 6).tolist()})")
    return c


def _grey(g: float) -> float:
    """S⁻¹(g), the c₂ of the constant spectrum g, clamped as Mitsuba's table."""
    if g <= 0:
        return -GREY_LIMIT
    if g >= 1:
        return GREY_LIMIT
    return float(np.clip((2 * g - 1) / (2 * np.sqrt(g * (1 - g))), -GREY_LIMIT, GREY_LIMIT))


@lru_cache(maxsize=None)
def _observer():
    """colour-science's CIE 1931 2° and D65 on Mitsuba's 360..830 nm, 5 nm grid."""
    import colour  # noqa: PLC0415  (seconds to import; only a fit needs it)

    wl = np.linspace(CIE_MIN, CIE_MAX, CIE_SAMPLES)
    cmfs = colour.MultiSpectralDistributions(cie1931_table().astype(np.float64).T, wl,
                                             labels=("x_bar", "y_bar", "z_bar"))
    d65 = colour.SpectralDistribution(cie_d65(wl), wl)
    return cmfs, d65


@lru_cache(maxsize=4096)
def _fit(rgb: tuple[float, float, float]) -> np.ndarray:
    if rgb[0] == rgb[1] == rgb[2]:
        return np.array([0.0, 0.0, _grey(rgb[0])], np.float32)
    from colour.recovery import find_coefficients_Jakob2019  # noqa: PLC0415

    cmfs, d65 = _observer()
    xyz = np.asarray(SRGB_TO_XYZ, np.float64) @ np.asarray(rgb, np.float64)
    coeff, _ = find_coefficients_Jakob2019(xyz, cmfs, d65)
    return np.asarray(coeff, np.float32)


def srgb_model_fetch(rgb) -> np.ndarray:
    """The (3,) float32 coefficients ``c₀, c₁, c₂`` (per nm², per nm, 1) of the
    reflectance ``rgb`` in [0, 1]³ (Mitsuba's ``srgb_model_fetch``)."""
    c = check_srgb(rgb).astype(np.float32)
    return _fit(tuple(float(v) for v in c)).copy()


def srgb_model_eval(coeff, wavelengths):
    """``R(λ)`` of the coefficients ``coeff`` (an ``Array3f``, or three host floats) at
    ``wavelengths`` (a ``Float`` or an ``Array4f``; host wavelengths are checked to lie in
    Mitsuba's range): Mitsuba's ``srgb_model_eval``."""
    wavelengths = as_wavelengths(wavelengths)
    if is_host(coeff):
        coeff = Array3f(*(float(v) for v in np.asarray(coeff, np.float32).ravel()))
    c0, c1, c2 = coeff.x, coeff.y, coeff.z
    v = dr.fma(dr.fma(c0, wavelengths, c1), wavelengths, c2)
    smooth = dr.maximum(0.0, dr.fma(0.5 * v, dr.rsqrt(dr.fma(v, v, 1.0)), 0.5))
    return dr.select(dr.isinf(c2), dr.fma(dr.sign(c2), 0.5, 0.5), smooth)


class EmissionSpectrum:
    """An RGB emitter's spectrum in the spectral variant, Mitsuba's ``d65`` plugin with a
    ``color`` (what its loader makes of an emitter's ``rgb``): ``scale · D65(λ) · R(λ)``.

    The colour (unbounded, not negative) is divided by ``f = 2 max(rgb)``, so that its
    largest component is 1/2, where the model's spectra are smooth, and upsampled as a
    reflectance; D65 (Mitsuba's table times ``MI_CIE_D65_NORMALIZATION``, interpolated
    linearly, 0 outside [360, 830] nm) is scaled by ``scale · f``. Black has ``f = 0`` and
    emits nothing (Mitsuba 3.9.1's plugin fails to load it: its scaled D65 has no mass)."""

    def __init__(self, rgb, scale: float = 1.0):
        c = check_srgb(rgb, unbounded=True)
        if np.any(c < 0):
            raise ValueError(f"an emitter's sRGB colour must not be negative (got "
                             f"{np.round(c, 6).tolist()})")
        if not (np.isfinite(scale) and scale >= 0):
            raise ValueError(f"an emitter's scale must be finite and not negative (got {scale})")
        factor = np.float32(c.max()) * np.float32(2.0)
        if factor != 0:
            c = (c.astype(np.float32) / factor).astype(np.float64)
        self.coeff = srgb_model_fetch(c)
        self.scale = float(np.float32(scale) * factor)
        wl = np.linspace(CIE_MIN, CIE_MAX, CIE_SAMPLES)
        # Mitsuba's "regular" spectrum of the scaled D65 (interpolated as a continuous
        # distribution's density), the scale applied after it: black has none to hold.
        self.d65 = ContinuousDistribution(CIE_MIN, CIE_MAX, cie_d65(wl))

    def eval(self, wavelengths, active=True) -> Array4f:
        """The spectral radiance at ``wavelengths`` (an ``Array4f``; host values are
        checked to lie in Mitsuba's range)."""
        w = as_wavelengths(wavelengths)
        d65 = Array4f(*(self.d65.eval_pdf(w[i], active) for i in range(4)))
        return (d65 * self.scale) * srgb_model_eval(Array3f(*(float(v) for v in self.coeff)), w)
