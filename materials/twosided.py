"""``twosided``: one BSDF on both sides of a surface, or a front and a back BSDF.

Mitsuba's ``twosided`` (``src/bsdfs/twosided.cpp``): a hit on the back side (``wi.z < 0``)
is evaluated by the back BSDF with both directions mirrored through the tangent plane
(:func:`~gptrace.materials.bsdf.mirror`). A shape bound to a twosided BSDF has its two
sides resolved by the BSDF table (:class:`~gptrace.materials.bsdf.BSDFTable`, through
:meth:`sides`), so that each side is dispatched as a BSDF of its own; nested in another
BSDF (``mask``, ``blendbsdf``, ...), the plugin evaluates its sides itself.
"""
from __future__ import annotations

from dataclasses import replace

from gptrace import param
from gptrace.backend import Bool, dr
from gptrace.registry import register

from .bsdf import BSDF, mirror


@register("bsdf", "twosided")
class TwoSided(BSDF):
    variants = ("rgb", "spectral", "mono")
    front = param.plugin()
    back = param.plugin()

    def __init__(self, props):
        super().__init__(props)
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
        self.smooth = self.front.smooth or self.back.smooth

    def sides(self):
        return self.front, self.back

    def static_key(self):
        return (self.smooth,)

    def _below(self, si, active):
        """(front lanes, back lanes, the interaction the back BSDF sees)."""
        below = Bool(active) & (si.wi.z < 0)
        return Bool(active) & ~below, below, replace(si, wi=mirror(si.wi, -1.0))

    def eval_pdf(self, si, wo, active=True):
        above, below, si_back = self._below(si, active)
        value, pdf = self.front.eval_pdf(si, wo, above)
        value_b, pdf_b = self.back.eval_pdf(si_back, mirror(wo, -1.0), below)
        return dr.select(below, value_b, value), dr.select(below, pdf_b, pdf)

    def sample(self, si, u1, u2, active=True):
        above, below, si_back = self._below(si, active)
        bs, weight = self.front.sample(si, u1, u2, above)
        bs_b, weight_b = self.back.sample(si_back, u1, u2, below)
        bs_b.wo = mirror(bs_b.wo, -1.0)
        return dr.select(below, bs_b, bs), dr.select(below, weight_b, weight)
