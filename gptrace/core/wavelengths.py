r"""A path's wavelengths in the spectral variant: how they are drawn and how a spectrum
carried at them becomes linear sRGB, as Mitsuba 3's ``llvm_ad_spectral`` does both.

A spectral path carries ``WAVELENGTH_SAMPLES = 4`` wavelengths (nm) at once, an
:class:`~gptrace.backend.Array4f` per lane, and every spectrum on it (a weight, a
radiance, a reflectance) is an ``Array4f`` at those four wavelengths (Mitsuba's
``Spectrum<Float, 4>``).

**Sampling.** One uniform number ``u`` per path gives its four wavelengths
(``sample_wavelength`` in ``include/mitsuba/core/spectrum.h``, which the sensor's
``sample_wavelengths`` calls when it has no spectral response function,
``src/render/sensor.cpp``): ``u`` is shifted by ``i / 4`` for wavelength ``i``, wrapping
past 1 (``math::sample_shifted``), and each shifted number is mapped through the
visible-range importance density of Radziszewski, Boryczko and Alda, "An Improved
Technique for Full Spectral Rendering" (``sample_rgb_spectrum``),

    λ(u) = 538 - 138.888... atanh(0.85691062547 - 1.82750197241 u),
    p(λ) = 0.0039398042293 / cosh²(0.0072 (λ - 538))   on [360, 830] nm, 0 outside,

which spans exactly ``[MI_CIE_MIN, MI_CIE_MAX] = [360, 830]`` nm for ``u`` in [0, 1].
Each wavelength comes with its weight ``1 / p(λ)`` (Mitsuba's formula
``253.82 cosh²(0.0072 (λ - 538))``), which the integrator multiplies into the path's
throughput: the four wavelengths are four stratified estimates of the same integral.

**Film.** The spectral film converts a sample's spectrum ``L`` (already divided by the
wavelengths' density through that weight) to linear sRGB with ``spectrum_to_srgb``
(``include/mitsuba/core/spectrum.h``, called by ``ImageBlock::put``): the mean over the
four wavelengths of ``L(λ_i)`` times the sRGB matching functions at ``λ_i``, scaled by
``MI_CIE_Y_NORMALIZATION``. Those sRGB matching functions are the CIE 1931 table mapped
through Mitsuba's XYZ-to-sRGB matrix entry by entry (``CIE1932Tables::initialize``) and
interpolated linearly like the CIE table (:func:`gptrace.core.spectrum.cie1931_xyz`), so
this is the CIE 1931 XYZ estimate mapped to sRGB. The film stores these sRGB sums; its
XYZ and luminance pixel formats are derived from them when it develops, as in the RGB
variant (``src/films/hdrfilm.cpp``).

**Input.** The kernels take Dr.Jit arrays and follow Mitsuba where a value is out of
range (a density and matching functions of 0 outside [360, 830] nm): a kernel cannot
raise. Host values (floats, lists, numpy arrays) are checked first: a wavelength outside
Mitsuba's range, or a sample outside [0, 1], is a ``ValueError`` naming it.
"""
from __future__ import annotations

from functools import lru_cache

import numpy as np

from gptrace.backend import Array3f, Array4f, Bool, Float, UInt32, device_array, dr
from gptrace.core.spectrum import (CIE_MAX, CIE_MIN, CIE_SAMPLES, CIE_Y_NORMALIZATION,
                                   XYZ_TO_SRGB, cie1931_table)

#: Wavelengths per path (Mitsuba's ``MI_WAVELENGTH_SAMPLES``).
WAVELENGTH_SAMPLES = 4


def check_wavelengths(wavelengths) -> np.ndarray:
    """Host wavelengths (nm) as float64, after checking that they are finite and lie in
    Mitsuba's range [360, 830] nm; a ``ValueError`` names the first that does not."""
    w = np.asarray(wavelengths, np.float64)
    bad = ~(np.isfinite(w) & (w >= CIE_MIN) & (w <= CIE_MAX))
    if bad.any():
        raise ValueError(f"wavelength {w[bad].ravel()[0]:g} nm lies outside Mitsuba's range "
                         f"[{CIE_MIN:g}, {CIE_MAX:g}] nm")
    return w


def is_host(x) -> bool:
    """Whether ``x`` is a host value (a number, list or numpy array), not a Dr.Jit array."""
    return isinstance(x, (float, int, list, tuple, np.ndarray, np.floating))


def as_wavelengths(w, kind=Array4f):
    """``w`` as a Dr.Jit array of ``kind`` (``Array4f`` or ``Float``): host values are
    checked with :func:`check_wavelengths` and converted, Dr.Jit arrays pass as they are."""
    if not is_host(w):
        return w
    w = check_wavelengths(w).astype(np.float32)
    if kind is Float:
        return Float(w.ravel())
    w = np.atleast_2d(w.reshape(-1, WAVELENGTH_SAMPLES))
    return Array4f(*(Float(np.ascontiguousarray(w[:, i])) for i in range(WAVELENGTH_SAMPLES)))


def _samples(u) -> Float:
    if not is_host(u):
        return u
    a = np.asarray(u, np.float64).ravel()
    bad = ~(np.isfinite(a) & (a >= 0) & (a <= 1))
    if bad.any():
        raise ValueError(f"wavelength sample {a[bad][0]:g} lies outside [0, 1]")
    return Float(a.astype(np.float32))


def sample_rgb_spectrum(u):
    """``(λ, 1 / p(λ))`` for uniform ``u`` in [0, 1], elementwise (a ``Float`` or an
    ``Array4f``): Mitsuba's ``sample_rgb_spectrum``, in its float32 constants."""
    u = _samples(u)
    lam = 538.0 - dr.atanh(0.8569106254698279 - 1.8275019724092267 * u) * 138.88888888888889
    tmp = dr.cosh(0.0072 * (lam - 538.0))
    return lam, 253.82 * tmp * tmp


def pdf_rgb_spectrum(wavelengths):
    """The density per nm of :func:`sample_rgb_spectrum` at ``wavelengths``, elementwise
    (0 outside [360, 830] nm): Mitsuba's ``pdf_rgb_spectrum``."""
    w = as_wavelengths(wavelengths, Float)
    tmp = dr.rcp(dr.cosh(0.0072 * (w - 538.0)))
    return dr.select((w >= CIE_MIN) & (w <= CIE_MAX), 0.003939804229326285 * tmp * tmp, 0.0)


def sample_shifted(u) -> Array4f:
    """``u + i / 4`` for ``i = 0..3``, less 1 where that exceeds 1 (Mitsuba's
    ``math::sample_shifted``): four stratified numbers from one."""
    u = _samples(u)
    out = []
    for i in range(WAVELENGTH_SAMPLES):
        v = u + i / WAVELENGTH_SAMPLES
        out.append(dr.select(v > 1.0, v - 1.0, v))
    return Array4f(*out)


def sample_uniform_spectrum(u):
    """``(λ, 1 / p(λ))`` for uniform ``u`` in [0, 1], elementwise: λ uniform on
    [360, 830] nm, the strategy of Mitsuba's ``uniform`` spectrum, ``d65`` with a colour
    and ``bitmap`` (``MI_CIE_MIN + (MI_CIE_MAX - MI_CIE_MIN) u``, weight 470 nm)."""
    u = _samples(u)
    return CIE_MIN + (CIE_MAX - CIE_MIN) * u, CIE_MAX - CIE_MIN


def sample_record(coeff_scale: Array4f, illuminant, d65, u: Array4f, active=True):
    """``(wavelengths, weight)`` drawn from the emission of a constant's record
    (:mod:`gptrace.core.spectral_value`, ``coeff_scale`` its first four numbers, per
    lane) at the four numbers ``u``: ``weight`` is the spectrum at λ over λ's density,
    as Mitsuba's ``Texture::sample_spectrum`` returns it. A ``d65`` without a colour
    (``c₂ = +∞`` and the illuminant flag: Mitsuba's ``regular`` spectrum of the D65
    table) is sampled by the D65 distribution ``d65`` (weight ``scale`` times its
    integral); every other record uniformly (``src/spectra/d65.cpp`` with a colour,
    ``uniform.cpp``: weight its value times 470 nm)."""
    # Imported here: spectral_value imports this module (through srgb_model).
    from gptrace.core.spectral_value import eval_record
    lam, width = sample_uniform_spectrum(u)
    weight = eval_record(coeff_scale, illuminant, d65, lam, active) * width
    if d65 is None:
        return lam, weight
    plain = (Float(illuminant) > 0.5) & dr.isinf(coeff_scale[2]) & (coeff_scale[2] > 0)
    lam_d65 = Array4f(*(d65.sample(u[i], active & plain)
                        for i in range(WAVELENGTH_SAMPLES)))
    return (dr.select(plain, lam_d65, lam),
            dr.select(plain, coeff_scale[3] * float(d65.integral), weight))


def sample_wavelengths(u):
    """A path's ``(wavelengths, weights)``, two ``Array4f``, from one uniform ``u`` per
    lane: Mitsuba's ``sample_wavelength`` (the sensor's ``sample_wavelengths``)."""
    return sample_rgb_spectrum(sample_shifted(u))


@lru_cache(maxsize=None)
def _srgb_tables() -> tuple[Float, Float, Float]:
    """The sRGB matching functions at 360, 365, ..., 830 nm, three device arrays:
    Mitsuba's ``xyz_to_srgb`` of its CIE 1931 table, in float32.

    Kept once per process; when the spectral film is wired in, it holds them as a
    ``param.Table`` of its own, as device tables on plugins are (docs/architecture.md)."""
    xyz = cie1931_table().astype(np.float32)
    m = XYZ_TO_SRGB.astype(np.float32)
    # Mitsuba's float32 matrix product, row by row: m[r, 0] x + m[r, 1] y + m[r, 2] z.
    rgb = [(m[r, 0] * xyz[0] + m[r, 1] * xyz[1] + m[r, 2] * xyz[2]).astype(np.float32)
           for r in range(3)]
    return tuple(device_array(Float, c) for c in rgb)


def linear_rgb_rec(wavelengths, active=True):
    """The Rec. 709 (linear sRGB) matching functions at ``wavelengths`` (an ``Array4f``),
    as three ``Array4f`` (r̄, ḡ, b̄): Mitsuba's ``linear_rgb_rec``, 0 outside
    [360, 830] nm."""
    w = as_wavelengths(wavelengths)
    tables = _srgb_tables()
    out = [[], [], []]
    for k in range(WAVELENGTH_SAMPLES):
        lam = w[k]
        t = (lam - CIE_MIN) * ((CIE_SAMPLES - 1) / (CIE_MAX - CIE_MIN))
        ok = Bool(active) & (lam >= CIE_MIN) & (lam <= CIE_MAX)
        i0 = dr.clip(UInt32(dr.select(ok, t, 0.0)), 0, CIE_SAMPLES - 2)
        w1 = t - Float(i0)
        w0 = 1.0 - w1
        for c in range(3):
            v0 = dr.gather(Float, tables[c], i0, ok)
            v1 = dr.gather(Float, tables[c], i0 + 1, ok)
            out[c].append(dr.select(ok, dr.fma(w0, v0, w1 * v1), 0.0))
    return tuple(Array4f(*o) for o in out)


def spectrum_to_srgb(value, wavelengths, active=True) -> Array3f:
    """Linear sRGB of the spectrum ``value`` (an ``Array4f``, already divided by the
    wavelengths' density) carried at ``wavelengths``: Mitsuba's ``spectrum_to_srgb``,
    with which its spectral film accumulates a sample."""
    if is_host(value):
        v = np.asarray(value, np.float32).reshape(-1, WAVELENGTH_SAMPLES)
        value = Array4f(*(Float(np.ascontiguousarray(v[:, i]))
                          for i in range(WAVELENGTH_SAMPLES)))
    r, g, b = linear_rgb_rec(wavelengths, active)

    def mean(c):
        return (c[0] * value[0] + c[1] * value[1] + c[2] * value[2] + c[3] * value[3]) \
            * (1.0 / WAVELENGTH_SAMPLES)

    return Array3f(mean(r), mean(g), mean(b)) * CIE_Y_NORMALIZATION
