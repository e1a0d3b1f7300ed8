"""``mitchell``: the Mitchell-Netravali cubic of radius 2, with parameters ``B`` and ``C``
(both 1/3 by default). For ``|x| < 1``::

    w = ((12 - 9B - 6C) |x|³ + (-18 + 12B + 6C) x² + (6 - 2B)) / 6

for ``1 <= |x| < 2``::

    w = ((-B - 6C) |x|³ + (6B + 30C) x² + (-12B - 48C) |x| + (8B + 24C)) / 6

and 0 beyond. Between 1 and 2 the weight is negative for ``C > 0``.
"""
from __future__ import annotations

from gptrace.backend import dr
from gptrace.plugin import Plugin
from gptrace.registry import register


def cubic(x, b: float, c: float):
    """The Mitchell-Netravali cubic of parameters ``b``, ``c`` at ``x`` (0 for |x| >= 2)."""
    x = dr.abs(x)
    x2 = dr.square(x)
    x3 = x2 * x
    inner = (12.0 - 9.0 * b - 6.0 * c) * x3 + (-18.0 + 12.0 * b + 6.0 * c) * x2 \
        + (6.0 - 2.0 * b)
    outer = (-b - 6.0 * c) * x3 + (6.0 * b + 30.0 * c) * x2 + (-12.0 * b - 48.0 * c) * x \
        + (8.0 * b + 24.0 * c)
    return dr.select(x < 2.0, dr.select(x < 1.0, inner, outer) * (1.0 / 6.0), 0.0)


@register("rfilter", "mitchell")
class MitchellFilter(Plugin):
    radius = 2.0

    def __init__(self, props):
        self.b, self.c = props.float("B", 1.0 / 3.0), props.float("C", 1.0 / 3.0)

    def eval(self, x):
        return cubic(x, self.b, self.c)
