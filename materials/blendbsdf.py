"""``blendbsdf``: a linear blend of two BSDFs (Mitsuba's ``src/bsdfs/blendbsdf.cpp``).

With ``w = clamp(weight, 0, 1)`` (``weight``: a float texture, required; its channel
average) and the nested BSDFs in the order given::

    f = (1 - w) f₀ + w f₁,    pdf = (1 - w) pdf₀ + w pdf₁

``sample`` picks ``f₁`` where ``u1 <= w`` (reusing ``u1 / w``), else ``f₀`` (with
``(u1 - w) / (1 - w)``), as Mitsuba does, so both draw the same directions. What it
reports is the density with which the blend generated the direction:

- a direction from a non-delta lobe could have come from either BSDF's continuous part:
  its pdf is the mixture pdf above (the other BSDF evaluated there) and its weight
  ``f |cos θo| / pdf`` with ``f`` the blend, which is the one-sample balance heuristic
  over the two BSDFs (Veach 1997, §9.2.4). Mitsuba 3.9.1 does the same.
- a direction from a delta lobe only its own BSDF generates: its probability is the
  selection probability times the lobe's (``(1 - w) pdf₀`` or ``w pdf₁``) and its weight
  the chosen BSDF's own. Mitsuba 3.9.1 instead adds the other BSDF's density and value
  at that direction, as if the delta lobe had a density there, which biases the delta
  lobe's contribution (``docs/validation.md``, "Disagreements found").
- a sample the chosen BSDF fails to draw (weight 0) stays a failed sample.
"""
from __future__ import annotations

from gptrace import param
from gptrace.backend import Bool, dr
from gptrace.registry import register

from .composite import Composite, fraction, read_nested


@register("bsdf", "blendbsdf")
class BlendBSDF(Composite):
    variants = ("rgb", "spectral", "mono")
    weight = param.texture()
    bsdf_0 = param.plugin()
    bsdf_1 = param.plugin()

    def __init__(self, props):
        super().__init__(props)
        if not props.has("weight"):
            raise props.error("missing required parameter 'weight' (a float or a texture)")
        self.weight = props.texture("weight", None, "unbounded")  # clamped where used
        (self.bsdf_0, self.bsdf_1), _ = read_nested(props, 2, skip=("weight",))
        self.smooth = self.bsdf_0.smooth or self.bsdf_1.smooth

    def eval_pdf(self, si, wo, active=True):
        w = fraction(self.weight, si, active)
        value_0, pdf_0 = self.bsdf_0.eval_pdf(si, wo, active)
        value_1, pdf_1 = self.bsdf_1.eval_pdf(si, wo, active)
        return (value_0 * (1.0 - w) + value_1 * w,
                pdf_0 * (1.0 - w) + pdf_1 * w)

    def eval_null_transmission(self, si, active=True):
        w = fraction(self.weight, si, active)
        return (self.bsdf_0.eval_null_transmission(si, active) * (1.0 - w) +
                self.bsdf_1.eval_null_transmission(si, active) * w)

    def sample(self, si, u1, u2, active=True):
        active = Bool(active)
        w = fraction(self.weight, si, active)
        first = active & (u1 <= w)   # f₁, Mitsuba's choice
        zeroth = active & ~first
        bs_0, weight_0 = self.bsdf_0.sample(si, dr.select(w < 1, (u1 - w) / (1.0 - w), 0.0),
                                            u2, zeroth)
        bs_1, weight_1 = self.bsdf_1.sample(si, dr.select(w > 0, u1 / w, 0.0), u2, first)
        bs = dr.select(first, bs_1, bs_0)
        weight = dr.select(first, weight_1, weight_0)
        chosen = dr.select(first, w, 1.0 - w)   # the selection probability

        # The other BSDF, where it could have drawn the same direction.
        drawn = active & dr.any(weight != 0)
        smooth = drawn & ~bs.delta
        value_o0, pdf_o0 = self.bsdf_0.eval_pdf(si, bs.wo, smooth & first)
        value_o1, pdf_o1 = self.bsdf_1.eval_pdf(si, bs.wo, smooth & zeroth)
        other = 1.0 - chosen
        pdf = chosen * bs.pdf + other * dr.select(first, pdf_o0, pdf_o1)
        value = chosen * bs.pdf * weight + other * dr.select(first, value_o0, value_o1)

        bs.pdf = dr.select(drawn, dr.select(smooth, pdf, chosen * bs.pdf), 0.0)
        weight = dr.select(smooth, value / pdf, weight)
        return bs, dr.select(drawn & (bs.pdf > 0), weight, 0.0)
