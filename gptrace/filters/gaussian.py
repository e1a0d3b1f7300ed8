"""``gaussian``: a Gaussian of standard deviation ``stddev`` (default 0.5) truncated at 4σ
and shifted down so it reaches zero there: ``max(0, exp(-x²/2σ²) - exp(-r²/2σ²))``.

Mitsuba's CPU build evaluates the exponential with a polynomial approximation, an
absolute difference below 5e-4.
"""
from __future__ import annotations

import math

from gptrace.backend import dr
from gptrace.plugin import Plugin
from gptrace.registry import register


@register("rfilter", "gaussian")
class GaussianFilter(Plugin):
    def __init__(self, props):
        self.stddev = props.float("stddev", 0.5)
        if not self.stddev > 0:
            raise props.error(f"stddev must be positive (got {self.stddev})")
        self.radius = 4.0 * self.stddev
        self._alpha = -1.0 / (2.0 * self.stddev * self.stddev)
        self._bias = math.exp(self._alpha * self.radius * self.radius)

    def eval(self, x):
        return dr.maximum(0.0, dr.exp(self._alpha * dr.square(x)) - self._bias)
