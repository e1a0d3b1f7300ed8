"""``tent``: ``max(0, 1 - |x| / radius)``, ``radius`` 1 by default."""
from __future__ import annotations

from gptrace.backend import dr
from gptrace.plugin import Plugin
from gptrace.registry import register


@register("rfilter", "tent")
class TentFilter(Plugin):
    def __init__(self, props):
        self.radius = props.float("radius", 1.0)
        if not self.radius > 0:
            raise props.error(f"radius must be positive (got {self.radius})")

    def eval(self, x):
        return dr.maximum(0.0, 1.0 - dr.abs(x) * (1.0 / self.radius))
