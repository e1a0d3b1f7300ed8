r"""``blackbody``: the spectral radiance of a black body at ``temperature`` kelvin, in
W m⁻² sr⁻¹ nm⁻¹ (Mitsuba 3.9.1's ``src/spectra/blackbody.cpp``), a spectrum of the
spectral variant only (Mitsuba's RGB variants cannot evaluate it: gptrace refuses it
there, :data:`gptrace.core.spectrum.NOT_IN_RGB`).

Planck's law, ``B(λ) = 10⁻⁹ c₀ / (λ⁵ (exp(c₁ / (λ T)) − 1))`` with λ in metres,
``c₀ = 2 h c²`` and ``c₁ = h c / k``, evaluated in float32 with Mitsuba's constants, and
0 outside 360..830 nm. Its ``mean`` is Mitsuba's: the integral over that range of Wien's
approximation (the closed form Mitsuba samples wavelengths by) over 470 nm.
"""
from __future__ import annotations

import numpy as np

from gptrace.backend import Array4f, Bool, Float, dr
from gptrace.core.spectrum import CIE_MAX, CIE_MIN

from .sampled_spectrum import SpectrumTexture

_F = np.float32
C, H, K = _F(2.99792458e+8), _F(6.62607004e-34), _F(1.38064852e-23)
C0 = float(_F(2) * H * C * C)
C1 = float(H * C / K)
_C0_NM = float(_F(1e-9) * _F(C0))   # 1e-9f · c₀, per nm, as Mitsuba rounds it


def wien_integral(temperature: float, lam_nm: float) -> float:
    """∫ of Wien's approximation 10⁻⁹ c₀ exp(−c₁ / (λ T)) / λ⁵ up to ``lam_nm`` (Mitsuba's
    ``cdf_and_pdf``), in float64."""
    t, lam = float(temperature), lam_nm * 1e-9
    return (C0 * t * np.exp(-C1 / (t * lam)) * (C1 ** 3 + 3 * C1 ** 2 * t * lam
            + 6 * C1 * t * t * lam ** 2 + 6 * t ** 3 * lam ** 3) / (C1 ** 4 * lam ** 3))


class Blackbody(SpectrumTexture):
    name = "blackbody"

    def __init__(self, temperature: float):
        if not (np.isfinite(temperature) and temperature > 0):
            raise ValueError(f"a blackbody's temperature must be positive (got {temperature})")
        self.temperature = float(_F(temperature))
        integral = wien_integral(self.temperature, CIE_MAX) - \
            wien_integral(self.temperature, CIE_MIN)
        self._mean = integral / (CIE_MAX - CIE_MIN)

    def _at(self, wavelength: Float, active) -> Float:
        lam = wavelength * 1e-9
        lam2 = dr.square(lam)
        lam5 = dr.square(lam2) * lam
        p = _C0_NM / (lam5 * (dr.exp(C1 / (lam * self.temperature)) - 1.0))
        inside = Bool(active) & (wavelength >= CIE_MIN) & (wavelength <= CIE_MAX)
        return dr.select(inside, p, 0.0)

    def eval(self, si, active=True) -> Array4f:
        return Array4f(*(self._at(si.wavelengths[k], active) for k in range(4)))

    def mean(self) -> np.ndarray:
        return np.full(3, self._mean)

    @dr.syntax
    def sample_spectrum(self, si, u, active=True):
        """Wavelengths drawn by Wien's approximation to Planck's law, each the root of its
        CDF ``(F(λ) - F(360)) / (F(830) - F(360)) = u``, found by Newton steps that fall
        back to bisection until within 1e-5 of the integral or of the range, weight
        ``B(λ) / p(λ)`` (Mitsuba's ``sample_spectrum`` and ``cdf_and_pdf``, in float32)."""
        f = _F
        K = f(self.temperature)
        c1 = f(C1)
        c1_2 = c1 * c1
        c1_3, c1_4 = c1_2 * c1, c1_2 * c1_2
        # The constant factors of F's terms, grouped as Mitsuba's expression groups them.
        c0k, k1 = f(C0) * K, f(3) * c1_2 * K
        k2, k3 = f(6) * c1 * (K * K), f(6) * (K * K * K)

        def cdf_pdf(lam):
            lam = lam * 1e-9
            lam2 = dr.square(lam)
            lam3 = lam2 * lam
            expval = dr.exp(-float(c1) / (float(K) * lam))
            poly = float(c1_3) + float(k1) * lam + float(k2) * lam2 + float(k3) * lam3
            cdf = float(c0k) * expval * poly / (float(c1_4) * lam3)
            return cdf, _C0_NM * expval / (lam2 * lam3)

        lo_cdf, _ = cdf_pdf(Float(CIE_MIN))
        hi_cdf, _ = cdf_pdf(Float(CIE_MAX))
        integral = hi_cdf - lo_cdf
        n = dr.width(u)
        lams, weights = [], []
        for k in range(4):
            sample = dr.fma(u[k], integral, lo_cdf)
            a, b = dr.full(Float, CIE_MIN, n), dr.full(Float, CIE_MAX, n)
            t = dr.full(Float, 0.5 * (CIE_MIN + CIE_MAX), n)
            deriv = dr.zeros(Float, n)
            going = dr.full(Bool, True, n)   # every lane evaluates once, as there
            searching = Bool(active) & going
            while going:
                t = dr.select((t > a) & (t < b), t, 0.5 * (a + b))
                value, deriv = cdf_pdf(t)
                value = value - sample
                searching &= (dr.abs(value) > 1e-5 * integral) \
                    & (b - a > float(f(1e-5) * f(CIE_MAX - CIE_MIN)))
                below = value <= 0.0
                a = dr.select(searching & below, t, a)
                b = dr.select(searching & ~below, t, b)
                t = dr.select(searching, t - value / deriv, t)
                going = searching
            lams.append(t)
            weights.append(self._at(t, active) / (deriv / integral))
        return Array4f(*lams), Array4f(*weights)
