r"""A continuous 1D distribution: a density tabulated at evenly spaced points of an
interval and linearly interpolated between them (Mitsuba's ``ContinuousDistribution``,
``include/mitsuba/core/distr_1d.h``, built from host values as its scalar constructor
builds it).

With ``n ≥ 2`` non-negative values ``y_i`` at ``x_i = a + i h`` (``h = (b - a) / (n - 1)``),
the CDF at the end of interval ``i`` is the trapezoid sum
``c_i = Σ_{k ≤ i} h (y_k + y_{k+1}) / 2``, accumulated in double precision and stored
in float32; the integral is ``c`` at the last interval with mass, and the normalised
density ``y(x) / integral``. Sampling finds the interval whose CDF range holds ``u``
(a binary search over the intervals from the first to the last with mass) and inverts
the CDF's quadratic within it:
``t = (y₀ - √(y₀² + 2 s (y₁ - y₀))) / (y₀ - y₁)``, or ``s / y₀`` where ``y₀ = y₁``,
with ``s = (u integral - c_{i-1}) / h``; the result is ``a + (i + t) h``.
"""
from __future__ import annotations

import math

import numpy as np

from gptrace.backend import Bool, Float, UInt32, device_array, dr

F32 = np.float32


class ContinuousDistribution:
    """A piecewise-linear density on ``[a, b]`` from the host values ``values``."""

    def __init__(self, a: float, b: float, values):
        y = np.asarray(values, np.float64).ravel()
        if y.size < 2:
            raise ValueError(f"needs at least two values (got {y.size})")
        if not a < b:
            raise ValueError(f"invalid range [{a}, {b}]")
        y = y.astype(F32).astype(np.float64)   # float32 values, summed in double
        for i, v in enumerate(y):
            if not np.isfinite(v) or v < 0:
                raise ValueError(f"entry {i + 1} of {y.size} ({v:g}) is "
                                 f"{'negative' if v < 0 else 'not finite'}; a density's "
                                 "values are finite and non-negative")
        h = (float(b) - float(a)) / (y.size - 1)
        mass = 0.5 * h * (y[:-1] + y[1:])
        nonzero = np.flatnonzero(mass > 0)
        if nonzero.size == 0:
            raise ValueError("all values are zero: no probability mass")
        self.range = (F32(a), F32(b))
        self.size = y.size
        self.valid = (int(nonzero[0]), int(nonzero[-1]))
        cdf = np.cumsum(mass).astype(F32)
        self.integral = F32(cdf[self.valid[1]])
        self.normalization = F32(1) / self.integral
        self.interval = F32(h)
        self.inv_interval = F32(1) / self.interval
        self.pdf = device_array(Float, y.astype(F32))
        self.cdf = device_array(Float, cdf)

    def eval_pdf(self, x: Float, active=True) -> Float:
        """The unnormalised density at ``x`` (0 outside ``[a, b]``)."""
        a, b = self.range
        active = Bool(active) & (x >= float(a)) & (x <= float(b))
        x = (x - float(a)) * float(self.inv_interval)
        index = dr.clip(UInt32(x), 0, self.size - 2)
        y0 = dr.gather(Float, self.pdf, index, active)
        y1 = dr.gather(Float, self.pdf, index + 1, active)
        w1 = x - Float(index)
        return dr.fma(1.0 - w1, y0, w1 * y1)

    def eval_pdf_normalized(self, x: Float, active=True) -> Float:
        """The density at ``x``, integrating to 1 over ``[a, b]``."""
        return self.eval_pdf(x, active) * float(self.normalization)

    def _interval(self, s: Float, active) -> UInt32:
        """Mitsuba's search: the first interval in the valid range whose CDF is not below
        ``s`` (skipping empty ones), or the last valid one."""
        start, end = self.valid
        lo, hi = dr.full(UInt32, start, dr.width(s)), dr.full(UInt32, end, dr.width(s))
        steps = int(math.log2(end - start)) + 1 if start < end else 0
        for _ in range(steps):
            middle = (lo + hi) >> 1
            c = dr.gather(Float, self.cdf, middle, active)
            below = ((c < s) | (c == 0)) & (c != float(self.integral))
            lo = dr.select(below, dr.minimum(middle + 1, hi), lo)
            hi = dr.select(below, hi, middle)
        return lo

    def sample(self, u: Float, active=True) -> Float:
        """The point ``x`` in ``[a, b]`` whose normalised CDF is ``u``."""
        active = Bool(active)
        s = u * float(self.integral)
        index = self._interval(s, active)
        y0 = dr.gather(Float, self.pdf, index, active)
        y1 = dr.gather(Float, self.pdf, index + 1, active)
        c0 = dr.gather(Float, self.cdf, index - 1, active & (index > 0))
        s = (s - c0) * float(self.inv_interval)
        t_linear = (y0 - dr.safe_sqrt(dr.fma(y0, y0, 2.0 * s * (y1 - y0)))) * dr.rcp(y0 - y1)
        t = dr.select(y0 == y1, s * dr.rcp(y0), t_linear)
        return dr.fma(Float(index) + t, float(self.interval), float(self.range[0]))
