"""``lanczos``: the sinc windowed by a wider sinc, ``lobes`` (an integer, 3 by default) as
the radius: ``w = sinc(x) sinc(x / lobes)`` for ``|x| <= lobes``, with
``sinc(x) = sin(πx) / (πx)``, 1 at 0 and 0 beyond. Its odd lobes are negative."""
from __future__ import annotations

import math

from gptrace.backend import dr
from gptrace.plugin import Plugin
from gptrace.registry import register


@register("rfilter", "lanczos")
class LanczosFilter(Plugin):
    def __init__(self, props):
        lobes = props.int("lobes", 3)
        if lobes < 1:
            raise props.error(f"lobes must be >= 1 (got {lobes})")
        self.radius = float(lobes)

    def eval(self, x):
        x = dr.abs(x)
        x1 = math.pi * x
        x2 = x1 * (1.0 / self.radius)
        w = dr.sin(x1) * dr.sin(x2) / (x1 * x2)
        # Mitsuba's cut-off: 1 below float epsilon (2^-24), where the ratio is 0/0.
        return dr.select(x < 2.0 ** -24, 1.0, dr.select(x > self.radius, 0.0, w))
