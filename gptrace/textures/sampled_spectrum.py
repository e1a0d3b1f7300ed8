"""A sampled spectrum as a texture of the spectral variant: Mitsuba's ``irregular``
spectrum (``src/spectra/irregular.cpp``), what a ``spectrum`` of wavelength:value pairs
becomes there (``regular`` ones are the same on their grid).

The value at λ interpolates linearly between the two samples around it, and is 0 outside
the first and last wavelength (``IrregularContinuousDistribution::eval_pdf``). The
wavelengths must increase strictly (Mitsuba refuses them otherwise). In the RGB variant
the same value is the colour it integrates to, which the loader computes: this texture
exists in the spectral variant only.
"""
from __future__ import annotations

import numpy as np

from gptrace.backend import Array4f, Bool, Float, UInt32, device_array, dr

from .texture import Texture


class SampledSpectrum(Texture):
    name = "irregular"
    variants = ("spectral",)
    spatially_varying = False   # the same at every point, though not a packed constant

    def __init__(self, wavelengths, values, rgb=None):
        w = np.asarray(wavelengths, np.float64).ravel()
        v = np.asarray(values, np.float64).ravel()
        if w.size < 2 or w.size != v.size:
            raise ValueError(f"a sampled spectrum needs at least two wavelength:value pairs "
                             f"of equal count (got {w.size} wavelengths, {v.size} values)")
        if np.any(np.diff(w) <= 0):
            k = int(np.argmax(np.diff(w) <= 0))
            raise ValueError(f"a sampled spectrum's wavelengths must increase (got {w[k]:g} "
                             f"then {w[k + 1]:g} nm)")
        if not (np.all(np.isfinite(v)) and np.all(np.isfinite(w))):
            raise ValueError("a sampled spectrum's values must be finite")
        self.rgb = None if rgb is None else np.asarray(rgb, np.float64)
        self.n = w.size
        self.lo, self.hi = float(np.float32(w[0])), float(np.float32(w[-1]))
        self.wavelengths = device_array(Float, w)
        self.values = device_array(Float, v)

    def _at(self, lam: Float, active) -> Float:
        inside = Bool(active) & (lam >= self.lo) & (lam <= self.hi)
        # The interval holding λ: the first sample above it, less one.
        i = UInt32(dr.binary_search(1, self.n - 1, lambda k: dr.gather(
            Float, self.wavelengths, k, inside) <= lam)) - 1
        w0 = dr.gather(Float, self.wavelengths, i, inside)
        w1 = dr.gather(Float, self.wavelengths, i + 1, inside)
        v0 = dr.gather(Float, self.values, i, inside)
        v1 = dr.gather(Float, self.values, i + 1, inside)
        t = (lam - w0) / (w1 - w0)
        return dr.select(inside, dr.fma(t, v1 - v0, v0), 0.0)

    def eval(self, si, active=True) -> Array4f:
        lam = si.wavelengths
        return Array4f(*(self._at(lam[k], active) for k in range(4)))

    def eval_1(self, si, active=True) -> Float:
        v = self.eval(si, active)
        return (v[0] + v[1] + v[2] + v[3]) * 0.25

    def mean(self) -> np.ndarray:
        return self.rgb
