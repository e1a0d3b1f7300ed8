"""``twosided``: one BSDF on both sides of a surface, or a front and a back BSDF.

Mitsuba's ``twosided`` (``src/bsdfs/twosided.cpp``): a hit on the back side (``wi.z < 0``)
is evaluated by the back BSDF with both directions mirrored through the tangent plane.
The BSDF table does the mirroring for every shape bound to a twosided BSDF
(:class:`~gptrace.materials.bsdf.BSDFTable`), so this plugin only names its two sides.
"""
from __future__ import annotations

from gptrace.registry import register

from .bsdf import BSDF


@register("bsdf", "twosided")
class TwoSided(BSDF):
    def __init__(self, props):
        nested = props.children()
        if len(nested) not in (1, 2):
            raise props.error(f"needs one or two nested BSDFs (got {len(nested)})")
        sides = []
        for key, child in nested:
            if child.get("type") == "twosided":
                raise props.error("a twosided BSDF cannot nest another twosided BSDF")
            sides.append(props.ctx.build(child, "bsdf", key))
        props.raw("allow_transmission")  # read, and as in Mitsuba's RGB variants, unused
        self.front, self.back = sides[0], sides[-1]

    def sides(self):
        return self.front, self.back
