"""``box``: weight 1 on [-0.5, 0.5) (Mitsuba's half-open interval): each sample lands in
exactly the pixel that holds it."""
from __future__ import annotations

from gptrace.backend import dr
from gptrace.plugin import Plugin
from gptrace.registry import register


@register("rfilter", "box")
class BoxFilter(Plugin):
    radius = 0.5

    def __init__(self, props=None):
        pass

    def eval(self, x):
        return dr.select((x >= -0.5) & (x < 0.5), 1.0, 0.0)
