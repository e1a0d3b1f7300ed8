"""``catmullrom``: the Mitchell-Netravali cubic with ``B = 0``, ``C = 1/2`` (the
Catmull-Rom spline), radius 2; negative between 1 and 2."""
from __future__ import annotations

from gptrace.filters.mitchell import cubic
from gptrace.plugin import Plugin
from gptrace.registry import register


@register("rfilter", "catmullrom")
class CatmullRomFilter(Plugin):
    radius = 2.0

    def __init__(self, props=None):
        pass

    def eval(self, x):
        return cubic(x, 0.0, 0.5)
