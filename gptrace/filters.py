"""Reconstruction filters, as Mitsuba defines them (``src/rfilters``).

Each filter is a separable 1D weight ``w(x)`` of support ``[-radius, radius]``; a pixel's
2D weight for a sample at offset ``(dx, dy)`` from its centre is ``w(dx) w(dy)``.
"""
from __future__ import annotations

import math

from .backend import dr


class BoxFilter:
    """Weight 1 on [-0.5, 0.5): each sample lands in exactly the pixel that contains it."""

    name = "box"
    radius = 0.5

    def eval(self, x):
        return dr.select(dr.abs(x) <= 0.5, 1.0, 0.0)


class TentFilter:
    """``max(0, 1 - |x| / radius)``, radius 1 by default."""

    name = "tent"

    def __init__(self, radius: float = 1.0):
        if not radius > 0:
            raise ValueError(f"tent: radius must be positive (got {radius})")
        self.radius = float(radius)

    def eval(self, x):
        return dr.maximum(0.0, 1.0 - dr.abs(x) * (1.0 / self.radius))


class GaussianFilter:
    """A Gaussian of standard deviation ``stddev`` (default 0.5) truncated at 4σ and
    shifted down so it reaches zero there: ``max(0, exp(-x²/2σ²) - exp(-r²/2σ²))``.
    (Mitsuba's CPU build evaluates the exponential with a polynomial approximation, an
    absolute difference below 5e-4.)"""

    name = "gaussian"

    def __init__(self, stddev: float = 0.5):
        if not stddev > 0:
            raise ValueError(f"gaussian: stddev must be positive (got {stddev})")
        self.stddev = float(stddev)
        self.radius = 4.0 * self.stddev
        self._alpha = -1.0 / (2.0 * self.stddev * self.stddev)
        self._bias = math.exp(self._alpha * self.radius * self.radius)

    def eval(self, x):
        return dr.maximum(0.0, dr.exp(self._alpha * dr.square(x)) - self._bias)


FILTERS = {"box": BoxFilter, "tent": TentFilter, "gaussian": GaussianFilter}
